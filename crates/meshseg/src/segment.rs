//! The whole marching-plane segmentation: feature points (§3.1), marching paths (§3.2),
//! marches and cuts (§3.3–3.5), ring-like parts (§3.6) and labels.
//!
//! [`segment`] runs everything from a mesh; [`segment_with_features`] starts from feature
//! points computed (or chosen) elsewhere, so the expensive feature stage can be kept while the
//! marching parameters change.
//!
//! ## Per feature point
//! 1. A geodesic distance field from the feature point; a geodesic path from it to every other
//!    feature point of its connected component; the straightest by eq. (1) (evaluated on the
//!    paths sampled every step) is the marching path.
//! 2. [`ring_parts::extract_part`] marches along it, cuts at the boundary, and repeats along
//!    any path left after removing the boundary faces.
//!
//! Feature points are processed independently (in parallel); the result does not depend on the
//! thread count.
//!
//! ## Presets: `PAPER` and `DEFAULT`
//! [`Params::PAPER`] is the paper as faithfully as the text allows (§3.2–3.6 with the readings
//! documented in `plane-march`: eq. 2 as the difference of the next and previous `t = 3`
//! points' means, eq. 3 with numerator and denominator swapped, `T_c = 1`, first-area limit
//! 0.03 on the first section, step `0.25 * sqrt(0.005 * area)`).
//!
//! [`Params::DEFAULT`] changes these things where the paper's reading fails on real meshes.
//! Effect on the benchmark's development half (190 meshes, Rand Index error averaged over
//! the meshes, plain face-count RI against every human segmentation; each line adds one
//! change to the previous):
//!
//! | change | RI error |
//! |---|---:|
//! | `PAPER` | 0.304 |
//! | + backward plane normals ([`NormalMode::Backward`]): at the last section before the body the plane stays perpendicular to the part instead of tilting towards where the path turns | 0.279 |
//! | + boundary tested from the 5th section (`first_k = 4`): at a pointed tip the areas start near 0, so the relative jump is large right at the tip | 0.265 |
//! | + first-area rule on the smallest of the first 8 sections (`first_area_samples = 8`): at a flat or round tip (teddy limbs, heads) the first planes lie along the surface and cut the whole tip lengthwise, so the first section is large although a part is there | 0.235 |
//! | the same, re-measured with the feature stage's later defaults (prominence filter) | 0.242 |
//! | + the growth rule ([`plane_march::Growth`], at first with window 4, factor 2.5, cone discount, two sections in a row) where eq. (3) finds no earlier boundary: parts that widen into the body over a few sections (glasses' arms: Glasses 0.399 to 0.215; bird wings: Bird 0.208 to 0.157); no category worse by more than 0.007 (Fourleg 0.294 to 0.300) | 0.230 |
//! | + fragments merged into their neighbours ([`Params::merge_fragments`]): a cut that grazes the surface leaves strips of single faces, each a segment for the benchmark (Cup 25: 180 pieces) | 0.230 |
//! | + one outer part per march ([`Params::outer_parts`]): the next boundary by the growth rule past the first cut (an arm beyond its hand), a part nested around the first (Armadillo 0.374 to 0.269, Fourleg 0.300 to 0.270, Bird 0.157 to 0.136, Human 0.227 to 0.214; no category worse by more than 0.001) | 0.220 |
//! | + a feature point alone on its component marches to the farthest vertex ([`Params::lone_target`]; Vase 0.319 to 0.311) | 0.219 |
//! | + growth window 6 and factor 1.75 instead of 4 and 2.5 (for the first cut and the outer parts), with the cone discount taken exactly for the mean base (see [`plane_march::Growth`]): Bird 0.136 to 0.073, Ant 0.226 to 0.210, Vase 0.311 to 0.284, Armadillo 0.269 to 0.240, Fourleg 0.270 to 0.268; Glasses 0.199 to 0.203 | 0.212 |
//! | + circle normals at blunt tips where path normals would be skipped ([`plane_march::CircleNormals`], see `plane-march`): Bust 0.602 to 0.559, Mech 0.312 to 0.269, Ant 0.210 to 0.173, Human 0.214 to 0.200; Hand 0.145 to 0.147 | 0.205 |
//! | + adaptive growth discount ([`plane_march::Discount::Adaptive`]): the exponent the areas have shown so far instead of a cone's 2, so a head whose sections stopped growing is not discounted like a cone (Bust 0.559 to 0.477, Ant 0.173 to 0.110, Fish 0.289 to 0.232, Bearing 0.343 to 0.301; Chair 0.115 to 0.142, Glasses 0.203 to 0.227) | 0.196 |
//! | + up to 4 outer parts per march instead of 1 (1: 0.196, 2: 0.194, 3: 0.194, 4: 0.193; Human 0.199 to 0.178) | 0.193 |
//! | + feature prominence at least 0.15 instead of 0.1 (`min_protrusion`; 0.05: 0.213, 0.075: 0.201, 0.15: 0.190, 0.2: 0.190, 0.25: 0.191, 0.3: 0.192): with the cuts above, weak feature points cost more in wrong parts than they bring (Armadillo 0.236 to 0.229, Bust 0.477 to 0.433, Fourleg 0.262 to 0.250) | 0.190 |
//! | + the growth cut at the steepest step of the whole window rather than of the part of it seen when the factor was first exceeded | 0.189 |
//! | + large parts ([`Params::large_part_fraction`] 0.6, [`Params::large_part_section`] 0.02): a part over half its component is kept when its boundary section is small, since a thin cut between two large pieces is a cut whichever side is called the part (Glasses 0.190 to 0.102, Ant 0.109 to 0.090); (0.6, 0.005) 0.186, (0.6, 0.01) 0.185, (0.6, 0.03) 0.184, (0.6, 0.05) 0.187 (Cup 0.120 to 0.182: cuts through a cup's body), (0.7, 0.02) 0.184; without the section test, 0.6: 0.185, 0.7: 0.187 | 0.183 |
//! | a bug fix in [`plane_march::locate`]: the walk from the previous sample's vertex could stop in a local minimum of the distance and place every later sample on the same face, so no plane crossed it (7 of 202 marches on 40 models had over a quarter of their sections missing; Human 0.182 to 0.154, Armadillo 0.228 to 0.201) | 0.180 |
//! | + first-area limit 0.05 instead of the paper's 0.03: with circle normals the first sections of blunt tips are true cross-sections, and a box's can exceed 0.03 (0.04: 0.1793, 0.05: 0.1785, 0.07: 0.1785; Mech 0.269 to 0.223, Fish 0.240 to 0.253) | 0.179 |
//! | + far targets only ([`Params::min_target_fraction`] 0.75): two tips of one part (a fish tail's lobes, two fingers, a teddy's ear and head) marched to each other along a short straight path that never reaches the body (0.3: 0.1782, 0.5: 0.1772, 0.6: 0.1768, 0.7: 0.1736, 0.8: 0.1740, 0.9: 0.1747, 1: 0.1766; at 0.7: Teddy 0.181 to 0.124, Fourleg 0.245 to 0.210, Human 0.154 to 0.135, Mech 0.223 to 0.193, Cup 0.121 to 0.139) | 0.174 |
//! | + necks as outer boundaries ([`Params::outer_necks`]; alone, before the line above: 0.1778; with the target fraction at 0.7, 0.75 and 0.8: 0.1706, 0.1702, 0.1711; Fish 0.254 to 0.227, Bust 0.435 to 0.413, Ant 0.091 to 0.080) | 0.170 |
//! | + growth factor 1.6 instead of 1.75, re-swept with everything above (1.4: 0.1752, 1.5: 0.1683, 1.6: 0.1688, 1.65: 0.1688, 1.75: 0.1702, 2: 0.1781; at 1.6: Bearing 0.301 to 0.211, Fish 0.227 to 0.217; Chair 0.195 to 0.214, Table 0.109 to 0.133, Glasses 0.107 to 0.131; on the fixtures the starfish arms are cut earlier: starfish-pose 0.097 to 0.130) | 0.169 |
//! | + the growth cut searched among the steps up to the sections that showed the growth (`a_{k+j+1}`) rather than the window's first `window - 1` steps, which could stop one step short of the jump | 0.168 |
//! | + taper discount ([`plane_march::Discount::Taper`]) instead of the adaptive one: the radius goes on at the slope it showed over the last 4 sections. Over a rounded tip the first planes cut obliquely, so the first sections are too large, the adaptive exponent came out 0, and a tapered arm's own widening was cut near its tip (fixtures: starfish 0.055 to 0.047, starfish-pose 0.130 to 0.095). Chair 0.212 to 0.164, Bearing 0.211 to 0.173, Glasses 0.129 to 0.101, Vase 0.317 to 0.295; Table 0.133 to 0.149, Fish 0.216 to 0.229, Plier 0.051 to 0.059, Human 0.130 to 0.137, Ant 0.084 to 0.093. Factor sweep with it (and the earlier cut search): 1.5: 0.1642, 1.6: 0.1650, 1.75: 0.1733, 2: 0.1802 | 0.164 |
//! | + boundary refinement ([`Params::refine`], [`plane_march::refine`]): every boundary between two labels moves, within a band of half the boundary's radius, onto the cheapest cut by a minimum cut where concave edges are cheap. Every category better: Teddy 0.127 to 0.089, Vase 0.295 to 0.250, Bearing 0.173 to 0.148, Hand 0.145 to 0.125, Bird 0.081 to 0.064, Cup 0.126 to 0.114, Table 0.149 to 0.137, Mech 0.191 to 0.179, Bust 0.411 to 0.398. Sweeps (band, convex weight, max change, stay): band 0.75: 0.1515, 1: 0.1529; convex 0.05: 0.1509, 0.2: 0.1531; max change 1: 0.1512; stay 0.05: 0.1561, 0.2: 0.1619. Fixtures: mug 0.023-0.041 to 0.001-0.015, stick 0.063-0.082 to 0.053-0.067, plier 0.029-0.054 to 0.031-0.038, starfish 0.046-0.095 to 0.041-0.077 (starfish-coarse 0.055 to 0.076). The whole run stays at 17 s | 0.151 |
//! | + a wider band on the body's side ([`plane_march::Refine::body_band`] 1 against 0.5 on the part's): the plane cuts where the widening starts, so the crease lies towards the body (body band 1.25: 0.1467; part band 0.25 with body band 1: 0.1465, with 1.25: 0.1500). Chair 0.161 to 0.142, Mech 0.179 to 0.167, Airplane 0.151 to 0.140, Fourleg 0.203 to 0.192, Human 0.130 to 0.121, Armadillo 0.170 to 0.161; Bust 0.398 to 0.404, Hand 0.125 to 0.127, Table 0.137 to 0.139. Fixtures: starfish-pose 0.077 to 0.044, stick 0.053-0.067 to 0.036-0.064, mug to 0.001-0.011. Tried and not taken: a stronger concave weight (`1 + s d / mean(d)`, s = 2: 0.1517, 4: 0.1532, before this line), face normals smoothed over 2 or 5 rings (0.1468, 0.1484) and edge costs divided by their distance from the boundary's axis (0.1453, but starfish-noise 0.058 to 0.081) | 0.146 |
//! | + parts cut along flat sections dropped ([`Params::min_compactness`] 0.2): the section's isoperimetric quotient below 0.2 means the plane crossed a slab (a cup's wall: Cup 0.110 to 0.096). Sweep: 0.05: 0.1459 (no change), 0.1: 0.1450, 0.2: 0.1450, 0.25: 0.1436 (Table 0.139 to 0.108: table tops cut at their corners), 0.3: 0.1445 (Bird 0.058 to 0.077: wings are flat), 0.4: 0.1507. 0.2 is the middle of the range where no category loses, rather than the best value, whose margin to the birds' wings is small | 0.145 |
//! | + feature prominence 0.025 instead of 0.15, re-swept with the refinement and the flat-section rule, which make the parts of weaker feature points good ones (0: 0.1334, but 658 feature points on a vase and a 2-minute run; 0.01: 0.1372, 0.025: 0.1372, 0.05: 0.1392, 0.075: 0.1410, 0.1: 0.1438, 0.125: 0.1438, 0.15: 0.1450). Bust 0.404 to 0.348, Teddy 0.085 to 0.059, Cup 0.096 to 0.073, Mech 0.167 to 0.145, Human 0.121 to 0.108, Fish 0.218 to 0.208; Chair 0.142 to 0.165. The whole run goes from 18 s to 26 s | 0.137 |
//! | + the flat-section rule for outer parts too, on their own boundary section (a leg's outer part took a slice of the table top: Table 0.136 to 0.092, no other category changed). Re-swept: 0.15: 0.1373, 0.25: 0.1341, 0.3: 0.1357 (Bird 0.059 to 0.099) | 0.135 |
//! | + a neck as the first boundary where no other rule finds one ([`plane_march::Neck::fallback`], with a window of 12 sections instead of 8): a fish's tail fin narrows to the peduncle before the body widens smoothly, a vase's handle narrows before it meets the vase. Fish 0.208 to 0.192, Vase 0.240 to 0.210, Ant 0.078 to 0.075; no category worse. Window 8: 0.1333, 16: 0.1323, 24: 0.1323; before 1.25: 0.1333 (window 8), after 2: 0.1333 (window 8); the neck as the earliest boundary instead of a fallback: 0.1395 (Bearing 0.146 to 0.195) | 0.132 |
//! | + parts kept with 0.15 of their area their own instead of 0.3 ([`Params::min_own_fraction`]; 0.1: 0.1304, 0.2: 0.1308, 0.4: 0.1328; Armadillo 0.153 to 0.134: an outer part mostly covered by its hand and fingers is still the forearm) and large parts up to 0.7 instead of 0.6 with thin sections (Ant 0.074 to 0.064; 0.6: 0.1306). Not taken: parts up to 0.6 of their component instead of 0.5 ([`Params::max_part_fraction`]; 0.1277 with these two, Bust 0.348 to 0.300, since a bust's head is more than half of it; 0.4: 0.1456, 0.7: 0.1295), because on the fixtures it keeps a leg's outer part that holds most of the stick figure's torso (stick 0.036 to 0.066, stick-fine 0.038 to 0.063) | 0.130 |
//! | + the refinement's edge angles taken on the mesh smoothed at 0.03 of `sqrt(area)` ([`plane_march::Refine::smoothing`]; Taubin's lambda|mu smoothing, about 2 passes on the 4,658-face starfish): noise of the size of an edge made every edge look like a crease. Overall 0.1300 to 0.1298 (0.02: 0.1301, 0.04: 0.1297 but starfish-pose 0.044 to 0.053); Mech 0.145 to 0.143, Armadillo 0.134 to 0.131, Human 0.107 to 0.110. Fixtures: starfish-noise 0.058 to 0.039, stick-noise 0.064 to 0.055, the others within 0.005. A fixed 2 passes measured 0.1301 but starfish-coarse 0.082; bilateral normal filtering (2 to 10 passes) blurred the fillets: starfish 0.041 to 0.051-0.080 | 0.1298 |
//! | + a neck on a plateau moves to the plateau's end ([`plane_march::Neck::flat`] 0.01: sections within 1.01 times the minimum are one minimum), and then the body band 1.25 instead of 1. Every section of a cylinder was a local minimum, so an outer part was cut at the first of them within the neck's window of the body, leaving a sliver of the arm to a part of its own (`outer_part_is_cut_at_the_next_boundary` sees it at z = 1.1). The flat rule alone: 0 (off): 0.1298, 0.02: 0.1298, 0.05: 0.1303 (Ant 0.064 to 0.070), 0.1: 0.1304; with the band 1.25: off 0.1282 (but the sliver), 1e-6: 0.1282, 0.01: 0.1283, 0.05: 0.1288. With 0.01 and 1.25: Bust 0.344 to 0.326, Human 0.110 to 0.105, Fourleg 0.182 to 0.179, Airplane 0.139 to 0.137; Mech 0.143 to 0.150. Fixtures: stick 0.037 to 0.033, stick-noise 0.055 to 0.053, plier-fine 0.030 to 0.022, starfish 0.040 to 0.042 | 0.1283 |
//! | + a feature point's own part kept up to 0.7 of its component ([`Params::max_first_part_fraction`]), outer parts still up to 0.5: a bust's head cut at the neck is more than half the bust (PSB 306: 0.589 to 0.180), as is a bearing's ring (341: 0.287 to 0.114); 301, 303 and 307 move by at most 0.016, no other model changes. Bust 0.326 to 0.288, Bearing 0.147 to 0.130. Sweep: 0.6: 0.1262, 0.65: 0.1253, 0.7: 0.1253, 0.75: 0.1257, 0.8: 0.1261, 0.9: 0.1276 (Mech 0.150 to 0.179). Halves of the run (`bench-psb`): 0.1292 / 0.1273 to 0.1275 / 0.1231. The same limit for outer parts too (`max_part_fraction` 0.6, measured in session 3 and again here: 0.1262) keeps a leg's outer part holding most of the stick figure's torso (stick 0.033 to 0.063); this one leaves every fixture as it was | 0.1253 |
//! | + feature candidates: every local maximum of the mean geodesic distance beside the MDS hull's corners ([`mds_features::Candidates::HullAndMaxima`]). The hull of the 3-dimensional embedding left 3 of the octopus PSB 121's 8 arm tips more than 2 filter radii from any of its 11 corners, and those arms were never cut. Octopus 0.081 to 0.030 (121: 0.195 to 0.022), Armadillo 0.130 to 0.101, Vase 0.212 to 0.186 (361: 0.374 to 0.122), Fish 0.192 to 0.189; Ant 0.062 to 0.065, Bust 0.288 to 0.290. 44 models change, none by more than 0.025 for the worse (Airplane 65). Halves: 0.1275 / 0.1231 to 0.1198 / 0.1196. Fixtures: no change | 0.1197 |
//! | + cuts tilted along slanted boundaries ([`ring_parts::Tilt`], [`ring_parts::tilt_cut`]): a part cut by one march has its plane turned about the contour's extreme point on one side, by up to 35 degrees towards the body on the other, as long as the section stays that of the same limb cut at a slant; a leg's boundary climbs the outside of the hip, a wing's and a chair leg's run along the body at a slant. Airplane 0.137 to 0.117 (66: 0.117 better), Chair 0.162 to 0.151, Fourleg 0.179 to 0.172, Bust 0.290 to 0.281, Fish 0.189 to 0.183; Teddy 0.060 to 0.070 (164: 0.100 worse, where tilted arms close round the neck and the head's outer part can no longer be refined against the body), Bearing 0.130 to 0.135, Table 0.089 to 0.093, Plier 0.049 to 0.052, Human 0.104 to 0.106. Halves: 0.1198 / 0.1196 to 0.1204 / 0.1153. Sweep (one value changed at a time): largest tilt 25: 0.1183, 30: 0.1182, 40: 0.1180, 45: 0.1182; area slack 0.1: 0.1181, 0.3: 0.1182; width slack 0.1: 0.1184, 0.3: 0.1184; growth 0.2: 0.1189, 0.5: 0.1175; largest part 0.15: 0.1191, 0.5: 0.1180; without the width and part-size tests (45 degrees, growth without limit): 0.1199 (Bearing 0.130 to 0.171: a tilted plane through the wider ring below). Fixtures: stick-noise 0.053 to 0.035, stick-coarse 0.058 to 0.048, plier-coarse 0.044 to 0.036, starfish-coarse 0.076 to 0.078 | 0.1179 |
//! | + the refinement's guard ([`plane_march::Refine::max_change`]) at 1 instead of 0.5 of the lower label's area: with tilted arms the body of the teddy PSB 164 is smaller, and 0.5 stopped its head's outer part, cut diagonally through the chest, from being pulled back up to the neck (164: 0.144 to 0.047). Teddy 0.070 to 0.060, Fourleg 0.172 to 0.170, Human 0.106 to 0.104, Hand 0.122 to 0.121, Armadillo 0.101 to 0.099, Bust 0.281 to 0.280; 17 models change, none for the worse by more than 0.001. Sweep: 0.6: 0.1173, 0.75: 0.1171, 2: 0.1169 (the same as 1). Halves: 0.1204 / 0.1153 to 0.1192 / 0.1147. Fixtures: no change | **0.1169** |
//!
//! Growth rule sweep (window, factor: RI error), first with the earlier, approximate cone
//! discount `((k + j) / k)^2`: (4, 2.5) 0.219, (6, 2.5) 0.217, (8, 2.5) 0.217, (10, 2.5)
//! 0.218, (6, 3) 0.220, (6, 2) 0.216, (6, 1.75) 0.212, (6, 1.5) 0.210; then with the exact
//! one: (6, 2) 0.216, (6, 1.75) 0.212, (6, 1.5) 0.213. Below 2 the gains come and go per
//! category (1.5: Ant 0.195 but Glasses 0.220), so the middle of the plateau was taken.
//!
//! The growth rule alone, replacing eq. (3) (window 4, factor 2.5) gave 0.244 and with factor
//! 2 0.234: it keeps Glasses' and Birds' gains and cuts Armadillo's limbs at the torso rather
//! than at the fingers (0.374 to 0.310), but misses the legs of people (a 2.1-fold jump at the
//! hip; factor 2.5: Human 0.227 to 0.407) and the single-section jump that cuts some chair
//! backs (Chair 0.118 to 0.172).
//!
//! The neck rule ([`plane_march::Neck`]: cut at a local minimum of the area with a section
//! 1.5 times wider before it and 2.5 times wider within 8 sections after it, whichever
//! boundary comes first) on top of the whole `DEFAULT`: 0.230 instead of 0.219 (Fish 0.289 to
//! 0.270 and Armadillo 0.269 to 0.254, but Human 0.214 to 0.266 and Vase 0.311 to 0.371:
//! knees, elbows and handles have minima too); stricter (2 and 3 times, within 6 sections):
//! 0.224. Left off. As a fallback only where no other rule finds a boundary
//! ([`plane_march::Neck::fallback`]): 0.2034 instead of 0.2048 before the adaptive growth
//! discount, no change after it; left off then, and taken later with a longer window (see the
//! table).
//!
//! The running median of three sections before boundary detection
//! ([`plane_march::BoundaryOptions::median`]): 0.212 instead of 0.205 (Chair 0.115 to 0.168:
//! some chair backs are cut at a single odd section). Left off.
//! Tried and left out (switchable, off): a smaller threshold (`T_c = 0.5` with the first two
//! changes: 0.287; `T_c = 0.7` with all three but the last: 0.271), measuring the jump over 3
//! sections ([`plane_march::BoundaryOptions::lag`]; on the fixtures the mean RI error went
//! from 0.119 to 0.172, cutting early on tapered arms), the first-area rule over 16 sections
//! (0.235, no change) and level-set normals
//! ([`plane_march::MarchOptions::level_set_normals`]; fixtures 0.12 to 0.42: the bands lean
//! onto the body and smear the jump). None of these was tuned on single meshes.
//!
//! ## Each extension on its own: what switching it off costs
//! Every way [`Params::DEFAULT`] goes beyond the paper is an [`Extension`], and
//! [`Params::without`] switches one off (its fields take their [`Params::PAPER`] values; with
//! all of them off the parameters are the paper's). The table above adds them one after the
//! other, in the order they were found; this one takes one at a time out of the final
//! default, on the development half (`cargo xtask ablate`, which also draws the change per
//! category as a heat map, or `cargo xtask bench-psb --without NAME` for one line; the
//! default scores 0.1169, halves 0.1192 / 0.1147):
//!
//! | without | RI error | against the default | halves | most worse without it | most better without it |
//! |---|---:|---:|---|---|---|
//! | `feature-filter` | 0.1245 | +0.0076 | 0.1278 / 0.1212 | Vase +0.0505 | Chair -0.0275 |
//! | `maxima-candidates` | 0.1228 | +0.0059 | 0.1272 / 0.1185 | Octopus +0.0502 | Ant -0.0027 |
//! | `backward-normals` | 0.1296 | +0.0127 | 0.1324 / 0.1269 | Bearing +0.1892 | Chair -0.0549 |
//! | `first-k` | 0.1189 | +0.0020 | 0.1228 / 0.1150 | Fourleg +0.0110 | Chair -0.0105 |
//! | `first-area` | 0.1238 | +0.0069 | 0.1252 / 0.1224 | Mech +0.0635 | Hand -0.0014 |
//! | `growth` | 0.1508 | +0.0338 | 0.1490 / 0.1526 | Bearing +0.1953 | Chair -0.0234 |
//! | `neck` | 0.1194 | +0.0025 | 0.1210 / 0.1179 | Vase +0.0310 |  |
//! | `circle-normals` | 0.1358 | +0.0188 | 0.1371 / 0.1344 | Bearing +0.1357 |  |
//! | `tilt` | 0.1194 | +0.0025 | 0.1197 / 0.1191 | Airplane +0.0189 | Bearing -0.0047 |
//! | `merge-fragments` | 0.1198 | +0.0028 | 0.1223 / 0.1173 | Vase +0.0463 | Bust -0.0053 |
//! | `outer-parts` | 0.1473 | +0.0304 | 0.1555 / 0.1391 | Human +0.1569 | Airplane -0.0111 |
//! | `outer-necks` | 0.1180 | +0.0011 | 0.1196 / 0.1165 | Bust +0.0134 | Armadillo -0.0062 |
//! | `lone-target` | 0.1169 | +0.0000 | 0.1192 / 0.1147 |  |  |
//! | `far-targets` | 0.1854 | +0.0685 | 0.1978 / 0.1731 | Armadillo +0.4604 | Chair -0.0178 |
//! | `large-parts` | 0.1177 | +0.0008 | 0.1204 / 0.1151 | Glasses +0.0190 | Ant -0.0039 |
//! | `first-part-fraction` | 0.1198 | +0.0028 | 0.1206 / 0.1189 | Bust +0.0414 | Armadillo -0.0002 |
//! | `own-fraction` | 0.1189 | +0.0020 | 0.1216 / 0.1162 | Armadillo +0.0138 | Bird -0.0021 |
//! | `flat-sections` | 0.1343 | +0.0173 | 0.1366 / 0.1319 | Cup +0.2786 |  |
//! | `refine` | 0.1345 | +0.0175 | 0.1362 / 0.1328 | Vase +0.0665 | Mech -0.0075 |
//!
//! Every one but `lone-target` costs on both halves. `lone-target` changes no model of the
//! development half any more: since the score's local maxima are candidates too
//! (`maxima-candidates`), no vase is left with a single feature point on its component. It
//! stays on for meshes that have one.
//!
//! Chair is the category most often better without an extension (backward normals -0.055,
//! feature filter -0.028, growth -0.023, far targets -0.018, first-k -0.011): chairs are
//! seats, backs and legs meeting at right angles rather than salient parts narrowing into a
//! body. Each of those extensions costs several times more in other categories.
//!
//! ## Labels (the paper is silent here; these are this crate's rules)
//! - The body (every face in no part) is label 0. Where the parts cover the whole mesh (on
//!   15 of the benchmark's 190 development meshes: a pair of glasses cut in two halves, an
//!   ant whose antenna's outer part takes the head and the thorax), the largest segment
//!   becomes label 0 and the labels above it move down by one, so labels are always `0..n`
//!   with 0 the body; the part that became the body has label 0 in
//!   [`FeatureResult::label`].
//! - Outer parts ([`Params::outer_parts`]) are parts like the others, holding the part of the
//!   same feature point (which, being smaller, keeps its faces and label).
//! - A part larger than [`Params::max_part_fraction`] of its component's area is not a salient
//!   part (the cut was on the wrong side of the body) and is dropped, unless it is within
//!   [`Params::large_part_fraction`] and cut along a section of at most
//!   [`Params::large_part_section`] of the component's area, or it is a feature point's own
//!   part (not an outer part) within [`Params::max_first_part_fraction`].
//! - **Nesting and overlap.** Parts are laid down from the smallest to the largest: a face in
//!   several parts belongs to the smallest. So a part found from one feature point that holds
//!   another feature point's smaller part (a hand inside an arm) keeps the rest (the forearm),
//!   and the smaller part keeps its own label.
//! - A part left with less than [`Params::min_own_fraction`] of its area after smaller parts
//!   took theirs (two feature points on the same part, cut at nearly the same place) is merged:
//!   its remaining faces join the part that took most of its area.
//! - The kept parts are numbered `1..=n` in the order of their feature points (features come
//!   sorted by descending score, then vertex id).
//! - On a mesh with several connected components, the body of the component holding the
//!   lowest-numbered body face is 0 and the body of every other component gets its own label
//!   after the parts (`n + 1, ...`, in order of their lowest face): bodies of separate objects
//!   are separate segments.

use mesh_core::{DVec3, FaceId, Topology, TopologyOptions, TriMesh, VertexId};
use plane_march::{
    BoundaryOptions, CircleNormals, Growth, MarchOptions, Neck, NormalMode, Refine, select_path,
};
use rayon::prelude::*;
use ring_parts::{Extraction, Outcome, RingOptions, extract_part_in_field};

/// Errors of [`segment`].
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SegmentError {
    /// The mesh's connectivity could not be built.
    #[error(transparent)]
    Mesh(#[from] mesh_core::MeshError),
    /// A feature point names no vertex of the mesh.
    #[error("feature point {index}: vertex {vertex} is out of range ({num_vertices} vertices)")]
    FeatureOutOfRange {
        /// Index in the feature list.
        index: usize,
        /// The bad vertex.
        vertex: VertexId,
        /// The mesh's vertex count.
        num_vertices: usize,
    },
    /// The feature stage failed.
    #[error(transparent)]
    Features(#[from] mds_features::FeatureError),
    /// The mesh has no face: there is nothing to segment.
    #[error("the mesh has no faces")]
    EmptyMesh,
}

/// Parameters of [`segment`]: one options struct per stage.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct Params {
    /// The prominent feature points (§3.1, `mds-features`).
    ///
    /// Default value: [`mds_features::FeatureOptions::DEFAULT`] with a prominence of at least
    /// 0.025 (`min_protrusion`; see the module docs) (in [`Params::PAPER`]:
    /// [`mds_features::FeatureOptions::PAPER`]).
    pub features: mds_features::FeatureOptions,
    /// Marching and the ring-like part loop (§3.2–3.6).
    ///
    /// Default value: [`Params::DEFAULT`]'s (see there).
    pub ring: RingOptions,
    /// A part larger than this fraction of its connected component's area is dropped (but
    /// see [`Params::max_first_part_fraction`] and [`Params::large_part_fraction`]).
    ///
    /// Default value: `0.5`.
    pub max_part_fraction: f64,
    /// A feature point's own part (cut at the first boundary of its march, not an outer
    /// part) is kept up to this fraction of its component, whatever its section. Cut right
    /// behind the tip, it is a part on its own side even when it is the larger one (a bust's
    /// head, a bearing's ring); an outer part that large is cut where the march has crossed
    /// the body (a leg's outer part holding the stick figure's torso).
    ///
    /// Default value: `0.7` (in [`Params::PAPER`]: `0.5`, as [`Params::max_part_fraction`]).
    pub max_first_part_fraction: f64,
    /// A part keeps its own label only if at least this fraction of its area is not inside a
    /// smaller part; otherwise it merges into the part that covers most of it.
    ///
    /// Default value: `0.15` (in [`Params::PAPER`]: `0.3`).
    pub min_own_fraction: f64,
    /// Merge fragments: every edge-connected piece of a label other than the label's largest
    /// piece joins the neighbouring label it shares most edges with (smallest pieces first).
    /// The paper is silent; cuts along contours that graze the surface leave single faces or
    /// strips on the wrong side, and the benchmark counts every piece as a segment.
    ///
    /// Default value: `true` (in [`Params::PAPER`]: `false`).
    pub merge_fragments: bool,
    /// Outer parts: after the boundary, the march is searched on for the next boundary by the
    /// [`Growth`] rule (the body's junction beyond a hand's wrist); the faces between the two
    /// cuts become a part of their own (an arm without its hand), nested around the first.
    /// Up to this many outer parts are cut along a march, each at the next boundary; they
    /// obey [`Params::max_part_fraction`] like any part. The paper cuts once per feature
    /// point (`0`); people segment limbs into several pieces.
    ///
    /// Default value: `4` (in [`Params::PAPER`]: `0`).
    pub outer_parts: usize,
    /// Outer parts are also cut at a neck ([`plane_march::Neck`], its default values) when
    /// one comes before the next growth boundary: a fish's tail narrows to the peduncle
    /// before the body widens smoothly, without a jump.
    ///
    /// Default value: `true` (in [`Params::PAPER`]: `false`).
    pub outer_necks: bool,
    /// A feature point alone on its connected component marches towards the vertex farthest
    /// from it. The paper marches only towards other feature points, so such a part (a vase
    /// whose only feature point is on its handle) is never cut.
    ///
    /// Default value: `true` (in [`Params::PAPER`]: `false`).
    pub lone_target: bool,
    /// Only feature points at least this fraction of the farthest one's geodesic distance
    /// are marching targets (eq. 1 chooses among them). The paper takes every other feature
    /// point; the straightest path is then often the short one to a second tip of the same
    /// part (a fish tail's two lobes), which never reaches the body.
    ///
    /// Default value: `0.75` (in [`Params::PAPER`]: `0`).
    pub min_target_fraction: f64,
    /// A part larger than [`Params::max_part_fraction`] is kept if it is at most this
    /// fraction of its component and its boundary section at most
    /// [`Params::large_part_section`] of the component's area: a thin cut between two large
    /// pieces (a pair of glasses' arm and lens against the other side) is a cut, whichever
    /// side is called the part.
    ///
    /// Default value: `0.7` (in [`Params::PAPER`]: `0.5`, no large parts).
    pub large_part_fraction: f64,
    /// See [`Params::large_part_fraction`].
    ///
    /// Default value: `0.02`.
    pub large_part_section: f64,
    /// A feature point's part is dropped when a section it was cut along has an isoperimetric
    /// quotient (`4 pi area / perimeter^2`, [`plane_march::CrossSection::compactness`]) below
    /// this: a long thin section crosses a slab (a table top cut off at its corner, a cup's
    /// wall), not the root of a salient part. Outer parts are tested on their own boundary
    /// section. The paper has no such rule (`0`).
    ///
    /// Default value: `0.2` (in [`Params::PAPER`]: `0`).
    pub min_compactness: f64,
    /// Move every boundary between two labels onto the concave crease next to it
    /// ([`plane_march::refine`], a minimum cut in a band around the planar cut). The paper
    /// keeps the planar cut.
    ///
    /// Default value: `Some(Refine::DEFAULT)` (in [`Params::PAPER`]: `None`).
    pub refine: Option<Refine>,
    /// Axis marches ([`plane_march::axis`], issue 17): every segment, once the feature points'
    /// parts are laid down (the bodies and the parts, before fragments are merged and
    /// boundaries refined), is marched along its own principal axis and split where its
    /// section steps (a shaft's shoulders, a goblet's stem and foot). The paper marches only
    /// from feature points.
    ///
    /// Default value: `Some(AxisMarch::DEFAULT)` (in [`Params::PAPER`]: `None`).
    pub axis_march: Option<plane_march::AxisMarch>,
}

impl Params {
    /// The paper's parameters (§4): step `0.25 * sqrt(0.005 * area)`, `t = 3`, `T_c = 1`,
    /// first-area limit 0.03, boundary tested from the second section, ring-like parts on.
    pub const PAPER: Self = Self {
        features: mds_features::FeatureOptions::PAPER,
        ring: RingOptions::PAPER,
        max_part_fraction: 0.5,
        max_first_part_fraction: 0.5,
        min_own_fraction: 0.3,
        merge_fragments: false,
        outer_parts: 0,
        outer_necks: false,
        lone_target: false,
        min_target_fraction: 0.0,
        large_part_fraction: 0.5,
        large_part_section: 0.01,
        min_compactness: 0.0,
        refine: None,
        axis_march: None,
    };

    /// The recommended parameters: the paper's, with backward normals, the boundary tested
    /// from the 5th section, the first-area rule (limit 0.05) on the smallest of the first 8
    /// sections,
    /// the growth rule beside eq. (3), circle normals at blunt tips, merged fragments, outer
    /// parts cut at growth boundaries and necks, far targets only, lone feature points
    /// marching to the farthest vertex, a lower feature prominence (0.025), a neck where no
    /// other rule finds a boundary, parts cut along flat sections dropped, cuts tilted along
    /// slanted boundaries and boundaries refined onto concave creases (see the module docs
    /// for why and the measured effect of each).
    pub const DEFAULT: Self = Self {
        features: mds_features::FeatureOptions::DEFAULT.with_min_protrusion(0.025),
        ring: RingOptions::PAPER
            .with_march(
                MarchOptions::PAPER
                    .with_normal_mode(NormalMode::Backward)
                    .with_boundary(
                        BoundaryOptions::PAPER
                            .with_first_k(4)
                            .with_growth(Some(Growth::DEFAULT))
                            .with_neck(Some(Neck::DEFAULT.with_window(12).with_fallback(true))),
                    )
                    .with_first_area_samples(8)
                    .with_max_first_area(0.05)
                    .with_circle_normals(Some(CircleNormals::DEFAULT)),
            )
            .with_tilt(Some(ring_parts::Tilt::DEFAULT)),
        max_part_fraction: 0.5,
        max_first_part_fraction: 0.7,
        min_own_fraction: 0.15,
        merge_fragments: true,
        outer_parts: 4,
        outer_necks: true,
        lone_target: true,
        min_target_fraction: 0.75,
        large_part_fraction: 0.7,
        large_part_section: 0.02,
        min_compactness: 0.2,
        refine: Some(Refine::DEFAULT),
        axis_march: Some(plane_march::AxisMarch::DEFAULT),
    };

    /// Sets [`Self::features`].
    pub const fn with_features(mut self, features: mds_features::FeatureOptions) -> Self {
        self.features = features;
        self
    }
    /// Sets [`Self::ring`].
    pub const fn with_ring(mut self, ring: RingOptions) -> Self {
        self.ring = ring;
        self
    }
    /// Sets the marching options inside [`Self::ring`].
    pub const fn with_march(mut self, march: MarchOptions) -> Self {
        self.ring = self.ring.with_march(march);
        self
    }
    /// Sets [`Self::max_part_fraction`].
    pub const fn with_max_part_fraction(mut self, f: f64) -> Self {
        self.max_part_fraction = f;
        self
    }
    /// Sets [`Self::max_first_part_fraction`].
    pub const fn with_max_first_part_fraction(mut self, f: f64) -> Self {
        self.max_first_part_fraction = f;
        self
    }
    /// Sets [`Self::merge_fragments`].
    pub const fn with_merge_fragments(mut self, on: bool) -> Self {
        self.merge_fragments = on;
        self
    }
    /// Sets [`Self::large_part_fraction`] and [`Self::large_part_section`].
    pub const fn with_large_parts(mut self, fraction: f64, section: f64) -> Self {
        self.large_part_fraction = fraction;
        self.large_part_section = section;
        self
    }
    /// Sets [`Self::min_target_fraction`].
    pub const fn with_min_target_fraction(mut self, f: f64) -> Self {
        self.min_target_fraction = f;
        self
    }
    /// Sets [`Self::lone_target`].
    pub const fn with_lone_target(mut self, on: bool) -> Self {
        self.lone_target = on;
        self
    }
    /// Sets [`Self::outer_necks`].
    pub const fn with_outer_necks(mut self, on: bool) -> Self {
        self.outer_necks = on;
        self
    }
    /// Sets [`Self::outer_parts`].
    pub const fn with_outer_parts(mut self, n: usize) -> Self {
        self.outer_parts = n;
        self
    }
    /// Sets [`Self::min_own_fraction`].
    pub const fn with_min_own_fraction(mut self, f: f64) -> Self {
        self.min_own_fraction = f;
        self
    }
    /// Sets [`Self::min_compactness`].
    pub const fn with_min_compactness(mut self, c: f64) -> Self {
        self.min_compactness = c;
        self
    }
    /// Sets [`Self::axis_march`].
    pub const fn with_axis_march(mut self, axis: Option<plane_march::AxisMarch>) -> Self {
        self.axis_march = axis;
        self
    }
    /// Sets [`Self::refine`].
    pub const fn with_refine(mut self, refine: Option<Refine>) -> Self {
        self.refine = refine;
        self
    }
}

impl Default for Params {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// One of the ways [`Params::DEFAULT`] goes beyond the paper, to switch off with
/// [`Params::without`] (an ablation: what each one brings, as the module docs' table
/// measures). Switching one off sets the fields it concerns to their [`Params::PAPER`]
/// values and leaves everything else as it is.
///
/// ```
/// use meshseg::{Extension, Params};
///
/// let p = Params::DEFAULT.without(Extension::Refine).without(Extension::Tilt);
/// assert!(p.refine.is_none() && p.ring.tilt.is_none());
/// assert_eq!(p.outer_parts, Params::DEFAULT.outer_parts);
/// assert_eq!("tilt".parse::<Extension>().unwrap(), Extension::Tilt);
/// // Every extension off: the paper's method with the default's other values.
/// let all = Extension::ALL.iter().fold(Params::DEFAULT, |p, &e| p.without(e));
/// assert_eq!(all.refine, Params::PAPER.refine);
/// ```
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[non_exhaustive]
pub enum Extension {
    /// The feature stage's filter: snapping to the score's maximum, edge-path distances and
    /// topographic prominence at least 0.025 instead of the paper's radius maximum
    /// ([`mds_features::FeatureOptions`]'s `snap_to_maximum`, `metric`, `selection`,
    /// `min_protrusion`).
    FeatureFilter,
    /// The score's local maxima as feature candidates beside the MDS hull's corners
    /// ([`mds_features::Candidates::HullAndMaxima`]).
    MaximaCandidates,
    /// Backward plane normals ([`NormalMode::Backward`]).
    BackwardNormals,
    /// The boundary tested from the 5th section (`first_k = 4`).
    FirstK,
    /// The first-area rule on the smallest of the first 8 sections, with the limit 0.05
    /// instead of 0.03 (`first_area_samples`, `max_first_area`).
    FirstArea,
    /// The growth rule beside eq. (3) ([`Growth`]).
    Growth,
    /// A neck where no other rule finds a boundary ([`Neck`]).
    Neck,
    /// Circle normals at blunt tips ([`CircleNormals`]).
    CircleNormals,
    /// Cuts tilted along slanted boundaries ([`ring_parts::Tilt`]).
    Tilt,
    /// Fragments merged into their neighbours ([`Params::merge_fragments`]).
    MergeFragments,
    /// Outer parts ([`Params::outer_parts`]).
    OuterParts,
    /// Outer parts cut at necks too ([`Params::outer_necks`]).
    OuterNecks,
    /// A lone feature point marching to the farthest vertex ([`Params::lone_target`]).
    LoneTarget,
    /// Far targets only ([`Params::min_target_fraction`]).
    FarTargets,
    /// Large parts with thin sections kept ([`Params::large_part_fraction`],
    /// [`Params::large_part_section`]).
    LargeParts,
    /// A feature point's own part kept up to 0.7 of its component
    /// ([`Params::max_first_part_fraction`]).
    FirstPartFraction,
    /// Parts kept with 0.15 of their area their own instead of 0.3
    /// ([`Params::min_own_fraction`]).
    OwnFraction,
    /// Parts cut along flat sections dropped ([`Params::min_compactness`]).
    FlatSections,
    /// Boundaries refined onto concave creases ([`Params::refine`]).
    Refine,
    /// Axis marches: segments split where their sections step along their own axis
    /// ([`Params::axis_march`], [`plane_march::axis`]).
    AxisMarch,
}

impl Extension {
    /// Every extension, in the order of the pipeline.
    pub const ALL: &'static [Extension] = &[
        Extension::FeatureFilter,
        Extension::MaximaCandidates,
        Extension::BackwardNormals,
        Extension::FirstK,
        Extension::FirstArea,
        Extension::Growth,
        Extension::Neck,
        Extension::CircleNormals,
        Extension::Tilt,
        Extension::MergeFragments,
        Extension::OuterParts,
        Extension::OuterNecks,
        Extension::LoneTarget,
        Extension::FarTargets,
        Extension::LargeParts,
        Extension::FirstPartFraction,
        Extension::OwnFraction,
        Extension::FlatSections,
        Extension::Refine,
        Extension::AxisMarch,
    ];

    /// The name used on the command line (`--without NAME`) and in reports.
    pub const fn name(self) -> &'static str {
        match self {
            Extension::FeatureFilter => "feature-filter",
            Extension::MaximaCandidates => "maxima-candidates",
            Extension::BackwardNormals => "backward-normals",
            Extension::FirstK => "first-k",
            Extension::FirstArea => "first-area",
            Extension::Growth => "growth",
            Extension::Neck => "neck",
            Extension::CircleNormals => "circle-normals",
            Extension::Tilt => "tilt",
            Extension::MergeFragments => "merge-fragments",
            Extension::OuterParts => "outer-parts",
            Extension::OuterNecks => "outer-necks",
            Extension::LoneTarget => "lone-target",
            Extension::FarTargets => "far-targets",
            Extension::LargeParts => "large-parts",
            Extension::FirstPartFraction => "first-part-fraction",
            Extension::OwnFraction => "own-fraction",
            Extension::FlatSections => "flat-sections",
            Extension::Refine => "refine",
            Extension::AxisMarch => "axis-march",
        }
    }
}

impl std::fmt::Display for Extension {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A name that is no [`Extension`]'s.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown extension `{name}` (known: {})", Extension::ALL.iter().map(|e| e.name()).collect::<Vec<_>>().join(", "))]
pub struct UnknownExtension {
    /// The name given.
    pub name: String,
}

impl std::str::FromStr for Extension {
    type Err = UnknownExtension;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Extension::ALL
            .iter()
            .copied()
            .find(|e| e.name() == s)
            .ok_or_else(|| UnknownExtension { name: s.to_owned() })
    }
}

impl Params {
    /// These parameters with `extension` switched off: the fields it concerns take their
    /// [`Params::PAPER`] values (see [`Extension`]).
    pub fn without(mut self, extension: Extension) -> Self {
        let paper = Params::PAPER;
        let march = &mut self.ring.march;
        match extension {
            Extension::FeatureFilter => {
                let f = &mut self.features;
                f.snap_to_maximum = paper.features.snap_to_maximum;
                f.metric = paper.features.metric;
                f.selection = paper.features.selection;
                f.min_protrusion = paper.features.min_protrusion;
            }
            Extension::MaximaCandidates => self.features.candidates = paper.features.candidates,
            Extension::BackwardNormals => march.normal_mode = paper.ring.march.normal_mode,
            Extension::FirstK => march.boundary.first_k = paper.ring.march.boundary.first_k,
            Extension::FirstArea => {
                march.first_area_samples = paper.ring.march.first_area_samples;
                march.max_first_area = paper.ring.march.max_first_area;
            }
            Extension::Growth => march.boundary.growth = paper.ring.march.boundary.growth,
            Extension::Neck => march.boundary.neck = paper.ring.march.boundary.neck,
            Extension::CircleNormals => march.circle_normals = paper.ring.march.circle_normals,
            Extension::Tilt => self.ring.tilt = paper.ring.tilt,
            Extension::MergeFragments => self.merge_fragments = paper.merge_fragments,
            Extension::OuterParts => self.outer_parts = paper.outer_parts,
            Extension::OuterNecks => self.outer_necks = paper.outer_necks,
            Extension::LoneTarget => self.lone_target = paper.lone_target,
            Extension::FarTargets => self.min_target_fraction = paper.min_target_fraction,
            Extension::LargeParts => {
                self.large_part_fraction = paper.large_part_fraction;
                self.large_part_section = paper.large_part_section;
            }
            Extension::FirstPartFraction => {
                self.max_first_part_fraction = paper.max_first_part_fraction;
            }
            Extension::OwnFraction => self.min_own_fraction = paper.min_own_fraction,
            Extension::FlatSections => self.min_compactness = paper.min_compactness,
            Extension::Refine => self.refine = paper.refine,
            Extension::AxisMarch => self.axis_march = paper.axis_march,
        }
        self
    }
}

/// A feature point given to [`segment_with_features`].
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Feature {
    /// The mesh vertex.
    pub vertex: VertexId,
    /// Its position.
    pub position: DVec3,
    /// Its prominence score (from the feature stage; only reported).
    pub score: f64,
}

/// What happened at one feature point.
#[derive(Clone, Debug, PartialEq)]
pub struct FeatureResult {
    /// Index of the feature point in [`Segmentation::features`].
    pub feature: usize,
    /// The other feature point the marching path leads to, if there was one.
    pub target: Option<usize>,
    /// The vertex the marching path leads to: the target feature point's, or the vertex
    /// farthest from a feature point alone on its component ([`Params::lone_target`]).
    pub target_vertex: Option<VertexId>,
    /// Eq. (1) straightness `D` of the path to each other feature point of the component
    /// (`(feature index, D)`), in feature order.
    pub candidates: Vec<(usize, f64)>,
    /// The marches and the cut (absent when the component has no other feature point).
    pub extraction: Option<Extraction>,
    /// Why this feature point gave no label of its own, if it did not.
    pub dropped: Option<Dropped>,
    /// The label of the part in the final labelling (`None` if it has none).
    pub label: Option<u32>,
    /// The outer parts ([`Params::outer_parts`]), innermost first.
    pub outer: Vec<OuterPart>,
}

/// A part cut at the second boundary along the same march ([`Params::outer_parts`]); it
/// holds the first part, which keeps its own label.
#[derive(Clone, Debug, PartialEq)]
pub struct OuterPart {
    /// The section index of the second boundary on the first march.
    pub boundary: usize,
    /// Everything on the feature point's side of the second boundary.
    pub part: plane_march::Part,
    /// The area of the boundary's cross-section.
    pub section_area: f64,
    /// The isoperimetric quotient of the boundary's cross-section
    /// ([`plane_march::CrossSection::compactness`]).
    pub section_compactness: f64,
    /// Why it is not in the labelling, if it is not.
    pub dropped: Option<Dropped>,
    /// Its label (of the faces outside the first part), if it has one.
    pub label: Option<u32>,
}

/// Why a feature point's part is not in the final labelling.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Dropped {
    /// No other feature point on its component: no marching path.
    NoTarget,
    /// The march or cut gave no part (see the extraction's outcome).
    NoPart(Outcome),
    /// The part is larger than [`Params::max_part_fraction`] of the component.
    TooLarge,
    /// Most of the part lies in smaller parts; it merged into one of them.
    Merged,
    /// It was cut along a long thin section ([`Params::min_compactness`]).
    FlatSection,
}

impl Dropped {
    /// A short lowercase name for reports.
    pub fn name(self) -> &'static str {
        match self {
            Dropped::NoTarget => "no-target",
            Dropped::NoPart(o) => o.name(),
            Dropped::TooLarge => "part-too-large",
            Dropped::Merged => "merged",
            Dropped::FlatSection => "flat-section",
        }
    }
}

/// A segmentation: one label per face and how it was found.
#[derive(Clone, Debug, PartialEq)]
pub struct Segmentation {
    /// One label per face: 0 for the body, `1..num_labels` for the parts.
    pub labels: Vec<u32>,
    /// Number of distinct labels (the body and the parts).
    pub num_labels: u32,
    /// The mesh's total area.
    pub area: f64,
    /// The feature points used.
    pub features: Vec<Feature>,
    /// One entry per feature point, in feature order.
    pub results: Vec<FeatureResult>,
}

/// Segments a mesh: feature points by `mds-features`, then [`segment_with_features`].
///
/// # Errors
/// [`SegmentError::EmptyMesh`] for a mesh without faces, [`SegmentError::Mesh`] when the
/// topology cannot be built, [`SegmentError::Features`] when the feature stage fails.
pub fn segment(mesh: &TriMesh, params: &Params) -> Result<Segmentation, SegmentError> {
    let topo = topology(mesh)?;
    let found = mds_features::feature_points(mesh, &topo, &params.features)?;
    let features: Vec<Feature> = found
        .points
        .iter()
        .map(|p| Feature {
            vertex: p.vertex,
            position: p.position,
            score: p.score,
        })
        .collect();
    segment_with_features(mesh, &topo, &features, params)
}

/// The topology [`segment`] uses: non-manifold edges are accepted (their extra faces are not
/// adjacent across them).
///
/// # Errors
/// [`SegmentError::EmptyMesh`], [`SegmentError::Mesh`].
pub fn topology(mesh: &TriMesh) -> Result<Topology, SegmentError> {
    if mesh.num_faces() == 0 {
        return Err(SegmentError::EmptyMesh);
    }
    Ok(Topology::with_options(
        mesh,
        TopologyOptions::DEFAULT.with_allow_non_manifold(true),
    )?)
}

/// Segments a mesh from given feature points (§3.2–3.6 and the label rules of this module).
///
/// # Errors
/// [`SegmentError::FeatureOutOfRange`] for a feature vertex that is not in the mesh,
/// [`SegmentError::EmptyMesh`] for a mesh without faces.
pub fn segment_with_features(
    mesh: &TriMesh,
    topo: &Topology,
    features: &[Feature],
    params: &Params,
) -> Result<Segmentation, SegmentError> {
    if mesh.num_faces() == 0 {
        return Err(SegmentError::EmptyMesh);
    }
    for (index, f) in features.iter().enumerate() {
        if f.vertex.to_usize() >= mesh.num_vertices() {
            return Err(SegmentError::FeatureOutOfRange {
                index,
                vertex: f.vertex,
                num_vertices: mesh.num_vertices(),
            });
        }
    }
    let area = mesh.total_area();
    let step = params.ring.march.step_factor * (0.005 * area).sqrt();
    let solver = geodesic::FmmSolver::new(mesh, topo);
    let mut results: Vec<FeatureResult> = (0..features.len())
        .into_par_iter()
        .map(|i| feature_part(mesh, topo, &solver, features, i, step, params))
        .collect();
    let (labels, num_labels) = assign_labels(mesh, topo, &mut results, params);
    Ok(Segmentation {
        labels,
        num_labels,
        area,
        features: features.to_vec(),
        results,
    })
}

/// Steps 1–2 of the module docs for feature `i`.
fn feature_part(
    mesh: &TriMesh,
    topo: &Topology,
    solver: &geodesic::FmmSolver<'_>,
    features: &[Feature],
    i: usize,
    step: f64,
    params: &Params,
) -> FeatureResult {
    let src = features[i].vertex;
    let dist = crate::paths::field(solver, src);
    let mut cands: Vec<(usize, Vec<DVec3>)> = Vec::new();
    for (j, g) in features.iter().enumerate() {
        if j == i || g.vertex == src || !dist[g.vertex.to_usize()].is_finite() {
            continue;
        }
        if let Some(p) = crate::paths::path_from(mesh, topo, &dist, g.vertex) {
            cands.push((j, p));
        }
    }
    // Near feature points (two tips of one part: a fish tail's lobes, two fingers) are no
    // targets: the path between them never enters the body.
    if params.min_target_fraction > 0.0 {
        let far = cands
            .iter()
            .map(|(j, _)| dist[features[*j].vertex.to_usize()])
            .fold(0.0, f64::max);
        cands.retain(|(j, _)| {
            dist[features[*j].vertex.to_usize()] >= params.min_target_fraction * far
        });
    }
    let paths: Vec<&[DVec3]> = cands.iter().map(|(_, p)| p.as_slice()).collect();
    let candidates: Vec<(usize, f64)> = cands
        .iter()
        .map(|(j, p)| {
            (
                *j,
                plane_march::straightness(&plane_march::resample(p, step)),
            )
        })
        .collect();
    let Some(best) = select_path(&paths, step) else {
        if params.lone_target
            && cands.is_empty()
            && let Some(far) = farthest(&dist, src)
            && let Some(p) = crate::paths::path_from(mesh, topo, &dist, far)
            && p.len() >= 2
        {
            return march_to(mesh, topo, src, far, None, &p, &dist, i, candidates, params);
        }
        return FeatureResult {
            feature: i,
            target: None,
            target_vertex: None,
            candidates,
            extraction: None,
            dropped: Some(Dropped::NoTarget),
            label: None,
            outer: Vec::new(),
        };
    };
    let (j, path) = &cands[best];
    let (target, target_feature) = (features[*j].vertex, Some(*j));
    march_to(
        mesh,
        topo,
        src,
        target,
        target_feature,
        path,
        &dist,
        i,
        candidates,
        params,
    )
}

/// Marches from `src` along `path` to `target` and cuts (ring-parts and outer parts).
#[allow(clippy::too_many_arguments)]
fn march_to(
    mesh: &TriMesh,
    topo: &Topology,
    src: VertexId,
    target: VertexId,
    target_feature: Option<usize>,
    path: &[DVec3],
    dist: &[f64],
    i: usize,
    candidates: Vec<(usize, f64)>,
    params: &Params,
) -> FeatureResult {
    let mut find = |m: &TriMesh, t: &Topology, from: VertexId, to: VertexId| {
        crate::paths::path_between(m, t, from, to)
    };
    let ex = extract_part_in_field(
        mesh,
        topo,
        src,
        target,
        path,
        Some(dist),
        &mut find,
        &params.ring,
    );
    let dropped = ex.part.is_none().then_some(Dropped::NoPart(ex.outcome));
    let outer = outer_parts(mesh, topo, src, target, &ex, params);
    FeatureResult {
        feature: i,
        target: target_feature,
        target_vertex: Some(target),
        candidates,
        extraction: Some(ex),
        dropped,
        label: None,
        outer,
    }
}

/// The vertex farthest from `src` by `dist` (ties: lowest id), other than `src`.
fn farthest(dist: &[f64], src: VertexId) -> Option<VertexId> {
    let mut best: Option<(f64, usize)> = None;
    for (v, &d) in dist.iter().enumerate() {
        if v != src.to_usize() && d.is_finite() && best.is_none_or(|(b, _)| d > b) {
            best = Some((d, v));
        }
    }
    best.map(|(_, v)| VertexId::new(v))
}

/// [`Params::outer_parts`]: the next boundaries along a single-cut march, and their parts.
fn outer_parts(
    mesh: &TriMesh,
    topo: &Topology,
    src: VertexId,
    target: VertexId,
    ex: &Extraction,
    params: &Params,
) -> Vec<OuterPart> {
    let mut out: Vec<OuterPart> = Vec::new();
    if ex.outcome != Outcome::Separated || ex.marches.len() != 1 {
        return out;
    }
    let (Some(inner), Some(mut b)) = (ex.part.as_ref(), ex.marches[0].march.boundary) else {
        return out;
    };
    let m = &ex.marches[0].march;
    let bo = &params.ring.march.boundary;
    let areas = if bo.median {
        plane_march::boundary::median3(&m.areas())
    } else {
        m.areas()
    };
    let growth = bo.growth.unwrap_or(Growth::DEFAULT);
    let mut prev_area = inner.area;
    while out.len() < params.outer_parts {
        // The growth base (the `t + 1` sections before k) must lie past the last jump.
        let g = plane_march::growth_boundary(&areas, bo.t, b + bo.t + 2, &growth);
        let n = params
            .outer_necks
            .then(|| plane_march::neck_boundary(&areas, b + 2, &plane_march::Neck::DEFAULT))
            .flatten();
        let Some(k) = g.into_iter().chain(n).min() else {
            break;
        };
        b = k;
        let s = &m.samples[k];
        let Some(section) = s.section.as_ref() else {
            continue;
        };
        let part = plane_march::cut_part(
            mesh,
            topo,
            src,
            &[plane_march::Cut {
                plane: s.plane(),
                section,
            }],
        );
        let holds_target = topo
            .vertex_faces(target)
            .iter()
            .any(|&f| part.mask[f as usize]);
        if holds_target {
            break;
        }
        if part.area > prev_area {
            prev_area = part.area;
            out.push(OuterPart {
                boundary: k,
                section_area: section.area,
                section_compactness: section.compactness(),
                part,
                dropped: None,
                label: None,
            });
        }
    }
    out
}

/// The label rules of the module docs.
fn assign_labels(
    mesh: &TriMesh,
    topo: &Topology,
    results: &mut [FeatureResult],
    params: &Params,
) -> (Vec<u32>, u32) {
    let nf = mesh.num_faces();
    let face_area = mesh.face_areas();
    let comp = topo.face_components();
    let mut comp_area = vec![0.0; topo.num_components()];
    for f in 0..nf {
        comp_area[comp[f] as usize] += face_area[f];
    }
    // Candidate parts: (result index, 0 for the own part or 1 + outer index, area).
    let mut parts: Vec<(usize, usize, f64)> = Vec::new();
    for (r, res) in results.iter_mut().enumerate() {
        let Some(part) = res.extraction.as_ref().and_then(|e| e.part.as_ref()) else {
            continue;
        };
        let c = part
            .faces
            .first()
            .map_or(0, |f| comp[f.to_usize()] as usize);
        let ca = comp_area[c];
        let fits = |area: f64, section: f64| {
            area <= params.max_part_fraction * ca
                || (area <= params.large_part_fraction * ca
                    && section <= params.large_part_section * ca)
        };
        // The sections the part was cut along (one per march of a ring-like part).
        let sections: Vec<&plane_march::CrossSection> =
            res.extraction.as_ref().map_or_else(Vec::new, |e| {
                e.marches
                    .iter()
                    .filter_map(|m| m.march.boundary_sample()?.section.as_ref())
                    .collect()
            });
        let section = sections.iter().map(|s| s.area).fold(0.0, f64::max);
        if !(fits(part.area, section) || part.area <= params.max_first_part_fraction * ca) {
            res.dropped = Some(Dropped::TooLarge);
            continue;
        }
        if sections
            .iter()
            .any(|s| s.compactness() < params.min_compactness)
        {
            res.dropped = Some(Dropped::FlatSection);
            continue;
        }
        parts.push((r, 0, part.area));
        for (i, o) in res.outer.iter_mut().enumerate() {
            if !fits(o.part.area, o.section_area) {
                o.dropped = Some(Dropped::TooLarge);
            } else if o.section_compactness < params.min_compactness {
                o.dropped = Some(Dropped::FlatSection);
            } else {
                parts.push((r, i + 1, o.part.area));
            }
        }
    }
    // Smallest first; ties by feature order.
    parts.sort_by(|a, b| a.2.total_cmp(&b.2).then(a.0.cmp(&b.0)).then(a.1.cmp(&b.1)));
    // owner[f]: index into `parts` of the smallest part holding f.
    const FREE: u32 = u32::MAX;
    let mut owner = vec![FREE; nf];
    let mut merged_into: Vec<Option<usize>> = vec![None; parts.len()];
    for (pi, &(r, outer, area)) in parts.iter().enumerate() {
        let Some(part) = part_of(results, r, outer) else {
            continue;
        };
        let own: f64 = part
            .faces
            .iter()
            .filter(|f| owner[f.to_usize()] == FREE)
            .map(|f| face_area[f.to_usize()])
            .sum();
        let merged = own < params.min_own_fraction * area;
        if merged {
            // Merge: the remaining faces join the part covering most of this one.
            let mut cover: std::collections::BTreeMap<u32, f64> = Default::default();
            for f in &part.faces {
                let o = owner[f.to_usize()];
                if o != FREE {
                    *cover.entry(o).or_default() += face_area[f.to_usize()];
                }
            }
            let into = cover
                .iter()
                .max_by(|a, b| a.1.total_cmp(b.1).then(b.0.cmp(a.0)))
                .map(|(&o, _)| o as usize);
            if let Some(into) = into {
                let into = resolve(&merged_into, into);
                merged_into[pi] = Some(into);
                for f in &part.faces {
                    if owner[f.to_usize()] == FREE {
                        owner[f.to_usize()] = into as u32;
                    }
                }
            }
        } else {
            for f in &part.faces {
                if owner[f.to_usize()] == FREE {
                    owner[f.to_usize()] = pi as u32;
                }
            }
        }
        if merged {
            set_dropped(&mut results[r], outer, Dropped::Merged);
        }
    }
    // Labels 1..=n in feature order among the kept parts.
    // (result, outer, part index): a feature's own part before its outer part.
    let mut kept: Vec<(usize, usize, usize)> = parts
        .iter()
        .enumerate()
        .filter(|(pi, _)| merged_into[*pi].is_none())
        .map(|(pi, &(r, outer, _))| (r, outer, pi))
        .collect();
    kept.sort();
    let mut label_of_part = vec![0u32; parts.len()];
    let mut next = 1u32;
    for &(r, outer, pi) in &kept {
        // A kept part may have lost every face to smaller ones only if min_own_fraction is 0.
        if !owner.contains(&(pi as u32)) {
            set_dropped(&mut results[r], outer, Dropped::Merged);
            continue;
        }
        label_of_part[pi] = next;
        match outer {
            0 => results[r].label = Some(next),
            o => results[r].outer[o - 1].label = Some(next),
        }
        next += 1;
    }
    for (pi, m) in merged_into.iter().enumerate() {
        if let Some(into) = m {
            label_of_part[pi] = label_of_part[*into];
        }
    }
    let mut labels: Vec<u32> = owner
        .iter()
        .map(|&o| {
            if o == FREE {
                0
            } else {
                label_of_part[o as usize]
            }
        })
        .collect();
    // The body of every connected component after the first with a body face gets its own
    // label, after the parts' labels, in component order.
    let mut body_label: Vec<Option<u32>> = vec![None; topo.num_components()];
    let mut first_body = None;
    for f in 0..nf {
        if labels[f] != 0 {
            continue;
        }
        let c = comp[f] as usize;
        match first_body {
            None => first_body = Some(c),
            Some(b) if b == c => {}
            Some(_) => {
                if body_label[c].is_none() {
                    body_label[c] = Some(next);
                    next += 1;
                }
            }
        }
        if let Some(l) = body_label[c] {
            labels[f] = l;
        }
    }
    // Axis marches (issue 17): segments split where their sections step along their own axis.
    if let Some(a) = &params.axis_march {
        let segments: Vec<u32> = (0..next).collect();
        next = plane_march::axis_split(mesh, &mut labels, &segments, next, a);
    }
    if params.merge_fragments {
        merge_fragments(topo, &face_area, &mut labels);
    }
    if let Some(r) = &params.refine {
        plane_march::refine_labels(mesh, topo, &mut labels, r);
        if params.merge_fragments {
            merge_fragments(topo, &face_area, &mut labels);
        }
    }
    if nf > 0 && !labels.contains(&0) {
        next = largest_segment_is_zero(&mut labels, &face_area, results, next);
    }
    (labels, next)
}

/// Where the parts cover the whole mesh (no face is left in label 0), the largest segment by
/// area (ties: the lowest label) becomes label 0 and the labels above it move down by one, so
/// that labels stay `0..n` with 0 the body. Updates the labels recorded in `results`; returns
/// the new label count.
fn largest_segment_is_zero(
    labels: &mut [u32],
    face_area: &[f64],
    results: &mut [FeatureResult],
    num_labels: u32,
) -> u32 {
    let mut area = vec![0.0; num_labels as usize];
    for (f, &l) in labels.iter().enumerate() {
        area[l as usize] += face_area[f];
    }
    let Some(big) = (0..num_labels).max_by(|&a, &b| {
        area[a as usize]
            .total_cmp(&area[b as usize])
            .then(b.cmp(&a))
    }) else {
        return num_labels;
    };
    let map = |l: u32| match l.cmp(&big) {
        std::cmp::Ordering::Equal => 0,
        std::cmp::Ordering::Greater => l - 1,
        std::cmp::Ordering::Less => l,
    };
    for l in labels.iter_mut() {
        *l = map(*l);
    }
    for r in results.iter_mut() {
        r.label = r.label.map(map);
        for o in &mut r.outer {
            o.label = o.label.map(map);
        }
    }
    num_labels - 1
}

/// [`Params::merge_fragments`]: every edge-connected piece of a label but the label's largest
/// joins the neighbouring label sharing most edges with it, smallest pieces first (ties by
/// lowest face). A piece without a differently labelled neighbour stays.
fn merge_fragments(topo: &Topology, face_area: &[f64], labels: &mut [u32]) {
    let nf = labels.len();
    const NONE: u32 = u32::MAX;
    let mut piece = vec![NONE; nf];
    // (label, area, faces)
    let mut pieces: Vec<(u32, f64, Vec<u32>)> = Vec::new();
    let mut stack = Vec::new();
    for start in 0..nf {
        if piece[start] != NONE {
            continue;
        }
        let id = pieces.len() as u32;
        let l = labels[start];
        let mut faces = Vec::new();
        let mut area = 0.0;
        piece[start] = id;
        stack.push(start as u32);
        while let Some(f) = stack.pop() {
            faces.push(f);
            area += face_area[f as usize];
            for g in topo.face_neighbors(FaceId(f)) {
                if g.is_some() && piece[g.to_usize()] == NONE && labels[g.to_usize()] == l {
                    piece[g.to_usize()] = id;
                    stack.push(g.0);
                }
            }
        }
        pieces.push((l, area, faces));
    }
    // The largest piece of each label stays (ties: the piece found first, i.e. lowest face).
    let mut largest: std::collections::BTreeMap<u32, usize> = Default::default();
    for (i, p) in pieces.iter().enumerate() {
        let e = largest.entry(p.0).or_insert(i);
        if p.1 > pieces[*e].1 {
            *e = i;
        }
    }
    let mut order: Vec<usize> = (0..pieces.len())
        .filter(|i| largest.get(&pieces[*i].0) != Some(i))
        .collect();
    order.sort_by(|&a, &b| pieces[a].1.total_cmp(&pieces[b].1).then(a.cmp(&b)));
    for i in order {
        let own = labels[pieces[i].2[0] as usize];
        let mut count: std::collections::BTreeMap<u32, usize> = Default::default();
        for &f in &pieces[i].2 {
            for g in topo.face_neighbors(FaceId(f)) {
                if g.is_some() && labels[g.to_usize()] != own {
                    *count.entry(labels[g.to_usize()]).or_default() += 1;
                }
            }
        }
        // Most shared edges; ties to the lowest label.
        let Some((&into, _)) = count.iter().max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(a.0))) else {
            continue;
        };
        for &f in &pieces[i].2 {
            labels[f as usize] = into;
        }
    }
}

/// A feature's own part (`outer == 0`) or its outer part `outer - 1`.
fn part_of(results: &[FeatureResult], r: usize, outer: usize) -> Option<&plane_march::Part> {
    let res = &results[r];
    match outer {
        0 => res.extraction.as_ref().and_then(|e| e.part.as_ref()),
        o => res.outer.get(o - 1).map(|o| &o.part),
    }
}

/// Records why a feature's own (or outer) part is not in the labelling.
fn set_dropped(res: &mut FeatureResult, outer: usize, why: Dropped) {
    match outer {
        0 => res.dropped = Some(why),
        o => res.outer[o - 1].dropped = Some(why),
    }
}

/// Follows merge links to the part that finally holds the faces.
fn resolve(merged_into: &[Option<usize>], mut p: usize) -> usize {
    while let Some(q) = merged_into[p] {
        p = q;
    }
    p
}

/// The faces with label `label`, ascending (a helper for splitting a segmentation).
pub fn faces_with_label(labels: &[u32], label: u32) -> Vec<FaceId> {
    labels
        .iter()
        .enumerate()
        .filter(|&(_, &l)| l == label)
        .map(|(f, _)| FaceId::new(f))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::{Extension, Params, largest_segment_is_zero};

    #[test]
    fn every_extension_changes_the_default_and_all_of_them_make_the_paper() {
        for &e in Extension::ALL {
            let p = Params::DEFAULT.without(e);
            assert_ne!(p, Params::DEFAULT, "{e}: the default does not use it");
            // Off twice is off once; off with the paper's values changes nothing.
            assert_eq!(p.clone().without(e), p, "{e}");
            assert_eq!(Params::PAPER.without(e), Params::PAPER, "{e}");
            assert_eq!(e.name().parse::<Extension>(), Ok(e));
            assert_eq!(e.to_string(), e.name());
        }
        // Every way the default goes beyond the paper is an extension: switching them all
        // off leaves the paper's parameters.
        let all = Extension::ALL
            .iter()
            .fold(Params::DEFAULT, |p, &e| p.without(e));
        assert_eq!(all, Params::PAPER);
        let err = "refined".parse::<Extension>().unwrap_err();
        assert!(
            err.to_string().contains("unknown extension `refined`"),
            "{err}"
        );
        assert!(err.to_string().contains("refine"), "{err}");
    }

    #[test]
    fn without_a_body_the_largest_segment_becomes_zero() {
        // Labels 1..=3 cover four faces; label 2 has the most area.
        let mut labels = vec![1, 2, 2, 3];
        let area = [1.0, 1.0, 1.5, 0.5];
        assert_eq!(largest_segment_is_zero(&mut labels, &area, &mut [], 4), 3);
        assert_eq!(labels, [1, 0, 0, 2]);
        // Equal areas: the lowest label.
        let mut labels = vec![2, 1];
        assert_eq!(
            largest_segment_is_zero(&mut labels, &[1.0, 1.0], &mut [], 3),
            2
        );
        assert_eq!(labels, [1, 0]);
    }
}
