//! The parameters of [`crate::segment()`]: one options struct per stage, side by side, and the
//! presets.
//!
//! Every stage's options have `PAPER` (the paper as faithfully as its text allows) and
//! `DEFAULT` (the recommended values, beyond the paper where its reading fails on real
//! meshes). [`Params::PAPER`] and [`Params::DEFAULT`] are each stage's `PAPER` and `DEFAULT`.
//! Each way the default goes beyond the paper is an [`Extension`] that
//! [`Params::without`] switches off; [`Preset`] names the two presets for command lines.

use meshseg_mds_features::FeatureOptions;
use meshseg_mesh_core::labels::CrumbOptions;
use meshseg_part_labels::{CreaseOptions, LabelOptions};
use meshseg_plane_march::{AxisMarch, NeckCandidates, OuterOptions, TargetOptions};
use meshseg_ring_parts::RingOptions;
use meshseg_ring_parts::handles::HandleOptions;

/// Parameters of [`crate::segment()`]: one options struct per stage.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct Params {
    /// The prominent feature points (§3.1, `mds-features`).
    pub features: FeatureOptions,
    /// The choice of marching targets (§3.2, `plane-march`'s path module).
    pub targets: TargetOptions,
    /// Marching, cutting and the ring-like part loop (§3.3–3.6, `plane-march`, `ring-parts`).
    pub ring: RingOptions,
    /// Outer parts: later boundaries along a march (`plane-march`'s outer module).
    pub outer: OuterOptions,
    /// Neck candidates of the part tree along each march (`plane-march`'s outer module).
    pub necks: NeckCandidates,
    /// The label rules and the boundary refinement (`part-labels`).
    pub labels: LabelOptions,
    /// Axis marches (`plane-march`'s axis module): once the parts are laid down, every segment
    /// is marched along its own principal axis and split where its section steps (a shaft's
    /// shoulders, a goblet's stem and foot). `None` in the paper, which marches only from
    /// feature points.
    pub axis: Option<AxisMarch>,
    /// Handles found from the topology (`ring-parts`' handles module): on a component of
    /// genus above 0, a short loop around each handle starts the §3.6 loop without a feature
    /// point (a vase's handle on a coarse mesh, a chair's frame). `None` in the paper, which
    /// starts the §3.6 loop only from feature points.
    pub handles: Option<HandleOptions>,
    /// Crease-loop parts (`part-labels`' creases module): the pieces closed loops of sharp
    /// concave creases cut off, found beside the handles without a feature point and laid with
    /// them. `None` in the paper, whose parts all start from feature points.
    pub creases: Option<CreaseOptions>,
    /// Crumbs (`mesh-core`'s labels module): segments too small to be parts join the neighbour
    /// they share the longest boundary with, in the last label step on the given mesh.
    pub crumbs: CrumbOptions,
    /// The global stages (feature points, marching targets) on a simplified proxy of meshes
    /// above a size bound ([`crate::proxy`]); `None` computes them on the full mesh whatever
    /// its size, as the paper's parameters do.
    pub proxy: Option<ProxyOptions>,
}

impl Params {
    /// The paper's parameters (§4): step `0.25 * sqrt(0.005 * area)`, `t = 3`, `T_c = 1`,
    /// first-area limit 0.03, boundary tested from the second section, ring-like parts on.
    pub const PAPER: Self = Self {
        features: FeatureOptions::PAPER,
        targets: TargetOptions::PAPER,
        ring: RingOptions::PAPER,
        outer: OuterOptions::PAPER,
        necks: NeckCandidates::PAPER,
        labels: LabelOptions::PAPER,
        axis: None,
        handles: None,
        creases: None,
        crumbs: CrumbOptions::PAPER,
        proxy: None,
    };

    /// The recommended parameters: every stage's `DEFAULT`.
    pub const DEFAULT: Self = Self {
        features: FeatureOptions::DEFAULT,
        targets: TargetOptions::DEFAULT,
        ring: RingOptions::DEFAULT,
        outer: OuterOptions::DEFAULT,
        necks: NeckCandidates::DEFAULT,
        labels: LabelOptions::DEFAULT,
        axis: Some(AxisMarch::DEFAULT),
        handles: Some(HandleOptions::DEFAULT),
        creases: Some(CreaseOptions::DEFAULT),
        crumbs: CrumbOptions::DEFAULT,
        proxy: Some(ProxyOptions::DEFAULT),
    };

    /// These parameters with `extension` switched off: the fields it concerns take their
    /// [`Params::PAPER`] values (see [`Extension`]).
    pub fn without(mut self, extension: Extension) -> Self {
        let paper = Params::PAPER;
        let march = &mut self.ring.march;
        let labels = &mut self.labels;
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
            Extension::MergeFragments => {
                labels.merge_fragments = paper.labels.merge_fragments;
                self.crumbs = paper.crumbs;
            }
            Extension::OuterParts => self.outer.max_parts = paper.outer.max_parts,
            Extension::OuterNecks => self.outer.neck = paper.outer.neck,
            Extension::LoneTarget => self.targets.lone_target = paper.targets.lone_target,
            Extension::FarTargets => self.targets.min_fraction = paper.targets.min_fraction,
            Extension::LargeParts => {
                labels.large_part_fraction = paper.labels.large_part_fraction;
                labels.large_part_section = paper.labels.large_part_section;
            }
            Extension::FirstPartFraction => {
                labels.max_first_part_fraction = paper.labels.max_first_part_fraction;
            }
            Extension::OwnFraction => labels.min_own_fraction = paper.labels.min_own_fraction,
            Extension::FlatSections => labels.min_compactness = paper.labels.min_compactness,
            Extension::Refine => labels.refine = paper.labels.refine,
            Extension::AxisMarch => self.axis = paper.axis,
            Extension::Handles => self.handles = paper.handles,
            Extension::CreaseParts => self.creases = paper.creases,
            Extension::Proxy => self.proxy = paper.proxy,
            Extension::Profile => march.profile = paper.ring.march.profile,
        }
        self
    }

    /// These parameters with an extension of [`Extension::OPTIONAL`] (off in both presets)
    /// switched on with its recommended values; an extension of [`Extension::ALL`] is already
    /// the default's, and these parameters are returned as they are.
    pub fn with(mut self, extension: Extension) -> Self {
        if extension == Extension::Profile {
            self.ring.march.profile = Some(meshseg_plane_march::ProfileOptions::DEFAULT);
        }
        self
    }
}

impl Default for Params {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// One of the ways [`Params::DEFAULT`] goes beyond the paper, to switch off with
/// [`Params::without`] (an ablation: `cargo xtask ablate` measures what each one brings).
/// Switching one off sets the fields it concerns to their [`Params::PAPER`] values and
/// leaves everything else as it is.
///
/// ```
/// use meshseg::{Extension, Params};
///
/// let p = Params::DEFAULT.without(Extension::Refine).without(Extension::Tilt);
/// assert!(p.labels.refine.is_none() && p.ring.tilt.is_none());
/// assert_eq!(p.outer, Params::DEFAULT.outer);
/// assert_eq!("tilt".parse::<Extension>().unwrap(), Extension::Tilt);
/// // Every extension off: the paper's method.
/// let all = Extension::ALL.iter().fold(Params::DEFAULT, |p, &e| p.without(e));
/// assert_eq!(all, Params::PAPER);
/// ```
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[non_exhaustive]
pub enum Extension {
    /// The feature stage's filter: snapping to the score's maximum, edge-path distances and
    /// topographic prominence at least 0.025 instead of the paper's radius maximum
    /// ([`FeatureOptions`]'s `snap_to_maximum`, `metric`, `selection`, `min_protrusion`).
    FeatureFilter,
    /// The score's local maxima as feature candidates beside the MDS hull's corners
    /// ([`meshseg_mds_features::Candidates::HullAndMaxima`]).
    MaximaCandidates,
    /// Backward plane normals ([`meshseg_plane_march::NormalMode::Backward`]).
    BackwardNormals,
    /// The boundary tested from the 5th section (`first_k = 4`).
    FirstK,
    /// The first-area rule on the smallest of the first 8 sections, with the limit 0.05
    /// instead of 0.03 (`first_area_samples`, `max_first_area`).
    FirstArea,
    /// The growth rule beside eq. (3) ([`meshseg_plane_march::Growth`]), for the first boundary and
    /// the outer parts.
    Growth,
    /// A neck where no other rule finds a boundary ([`meshseg_plane_march::Neck`]).
    Neck,
    /// Circle normals at blunt tips ([`meshseg_plane_march::CircleNormals`]).
    CircleNormals,
    /// Cuts tilted along slanted boundaries ([`meshseg_ring_parts::Tilt`]).
    Tilt,
    /// Fragments merged into their neighbours ([`LabelOptions::merge_fragments`]), and crumbs
    /// into theirs on the given mesh ([`Params::crumbs`]).
    MergeFragments,
    /// Outer parts ([`OuterOptions::max_parts`]).
    OuterParts,
    /// Outer parts cut at necks too ([`OuterOptions::neck`]).
    OuterNecks,
    /// A lone feature point marching to the farthest vertex ([`TargetOptions::lone_target`]).
    LoneTarget,
    /// Far targets only ([`TargetOptions::min_fraction`]).
    FarTargets,
    /// Large parts with thin sections kept ([`LabelOptions::large_part_fraction`],
    /// [`LabelOptions::large_part_section`]).
    LargeParts,
    /// A feature point's own part kept up to 0.7 of its component
    /// ([`LabelOptions::max_first_part_fraction`]).
    FirstPartFraction,
    /// Parts kept with 0.15 of their area their own instead of 0.3
    /// ([`LabelOptions::min_own_fraction`]).
    OwnFraction,
    /// Parts cut along flat sections dropped ([`LabelOptions::min_compactness`]).
    FlatSections,
    /// Boundaries refined onto concave creases ([`LabelOptions::refine`]).
    Refine,
    /// Segments split where their sections step along their own axis ([`Params::axis`]).
    AxisMarch,
    /// Handles found from the topology and cut at both ends ([`Params::handles`]).
    Handles,
    /// Pieces cut off by closed loops of sharp concave edges laid as parts
    /// ([`Params::creases`], `meshseg_part_labels::creases`).
    CreaseParts,
    /// Feature points and marching targets of meshes above 100,000 faces computed on a
    /// simplified proxy of 40,000 ([`Params::proxy`], [`crate::proxy`]).
    Proxy,
    /// Off in both presets ([`Extension::OPTIONAL`], [`Params::with`]): each march's boundary
    /// at the most persistent neck or jump of its whole profile, sampled at several phases of
    /// the step ([`meshseg_plane_march::MarchOptions::profile`], [`meshseg_plane_march::profile`]).
    Profile,
}

impl Extension {
    /// The extensions that neither preset switches on, measured and not taken
    /// ([`Params::with`] switches one on).
    pub const OPTIONAL: &'static [Extension] = &[Extension::Profile];

    /// Every extension of the default, in the order of the pipeline.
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
        Extension::Handles,
        Extension::CreaseParts,
        Extension::Proxy,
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
            Extension::Handles => "handles",
            Extension::CreaseParts => "crease-parts",
            Extension::Proxy => "proxy",
            Extension::Profile => "profile",
        }
    }

    /// Parses a comma-separated list of names (`refine,tilt`; empty items are skipped).
    ///
    /// # Errors
    /// [`UnknownExtension`] for the first name that is no extension's.
    pub fn parse_list(list: &str) -> Result<Vec<Extension>, UnknownExtension> {
        list.split(',')
            .map(str::trim)
            .filter(|s| !s.is_empty())
            .map(str::parse)
            .collect()
    }
}

impl std::fmt::Display for Extension {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A name that is no [`Extension`]'s.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown extension `{name}` (known: {})", Extension::ALL.iter().chain(Extension::OPTIONAL).map(|e| e.name()).collect::<Vec<_>>().join(", "))]
pub struct UnknownExtension {
    /// The name given.
    pub name: String,
}

impl std::str::FromStr for Extension {
    type Err = UnknownExtension;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Extension::ALL
            .iter()
            .chain(Extension::OPTIONAL)
            .copied()
            .find(|e| e.name() == s)
            .ok_or_else(|| UnknownExtension { name: s.to_owned() })
    }
}

/// A parameter preset, by name: `paper` ([`Params::PAPER`]) or `default`
/// ([`Params::DEFAULT`]).
///
/// ```
/// use meshseg::{Extension, Params, Preset};
///
/// let preset: Preset = "default".parse().unwrap();
/// let p = preset.params_without(&[Extension::Refine]).unwrap();
/// assert_eq!(p, Params::DEFAULT.without(Extension::Refine));
/// assert!(Preset::Paper.params_without(&[Extension::Refine]).is_err());
/// ```
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub enum Preset {
    /// The paper's parameters and readings ([`Params::PAPER`]).
    Paper,
    /// The recommended parameters ([`Params::DEFAULT`]).
    Default,
}

impl Preset {
    /// Both presets.
    pub const ALL: &'static [Preset] = &[Preset::Paper, Preset::Default];

    /// The preset's parameters.
    pub const fn params(self) -> Params {
        match self {
            Preset::Paper => Params::PAPER,
            Preset::Default => Params::DEFAULT,
        }
    }

    /// The name on the command line and in reports.
    pub const fn name(self) -> &'static str {
        match self {
            Preset::Paper => "paper",
            Preset::Default => "default",
        }
    }

    /// What the preset is, in a line (for `--help`).
    pub const fn help(self) -> &'static str {
        match self {
            Preset::Paper => "The paper's parameters and readings (`meshseg::Params::PAPER`)",
            Preset::Default => "The recommended parameters (`meshseg::Params::DEFAULT`)",
        }
    }

    /// The preset's parameters with the extensions of `without` switched off.
    ///
    /// # Errors
    /// [`PresetError::PaperHasNoExtensions`] when extensions are given with the paper
    /// preset, which has none to switch off.
    pub fn params_without(self, without: &[Extension]) -> Result<Params, PresetError> {
        if self == Preset::Paper && !without.is_empty() {
            return Err(PresetError::PaperHasNoExtensions);
        }
        Ok(without.iter().fold(self.params(), |p, &e| p.without(e)))
    }

    /// The name in reports: the preset's, then `without` and the extensions switched off
    /// (`default without refine,tilt`).
    pub fn label(self, without: &[Extension]) -> String {
        if without.is_empty() {
            return self.name().to_owned();
        }
        let names: Vec<&str> = without.iter().map(|e| e.name()).collect();
        format!("{} without {}", self.name(), names.join(","))
    }
}

impl std::fmt::Display for Preset {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Errors of [`Preset`]'s parsing and [`Preset::params_without`].
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum PresetError {
    /// A name that is no preset's.
    #[error("unknown preset `{0}` (known: paper, default)")]
    Unknown(String),
    /// Extensions switched off with the paper preset.
    #[error("--without switches off extensions of the default preset; the paper preset has none")]
    PaperHasNoExtensions,
}

impl std::str::FromStr for Preset {
    type Err = PresetError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Preset::ALL
            .iter()
            .copied()
            .find(|p| p.name() == s)
            .ok_or_else(|| PresetError::Unknown(s.to_owned()))
    }
}

/// When and how much [`crate::segment()`] simplifies (module [`crate::proxy`]) for the global stages ([`crate::Params::proxy`]).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct ProxyOptions {
    /// Meshes of more faces than this use a proxy.
    ///
    /// Default value: 100,000 (no mesh of the Princeton benchmark has more than 56,000).
    pub max_faces: usize,
    /// The proxy's face count (the simplifier's target; it may stop a little above or below).
    ///
    /// Default value: 40,000.
    pub target_faces: usize,
}

impl ProxyOptions {
    /// The recommended bound and proxy size (module docs).
    pub const DEFAULT: Self = Self {
        max_faces: 100_000,
        target_faces: 40_000,
    };

    /// Whether a mesh of `num_faces` faces uses the proxy.
    pub const fn applies(&self, num_faces: usize) -> bool {
        num_faces > self.max_faces
    }
}

impl Default for ProxyOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
    fn an_optional_extension_is_off_in_both_presets_and_switched_on_by_with() {
        for &e in Extension::OPTIONAL {
            assert!(!Extension::ALL.contains(&e), "{e}");
            for base in [Params::PAPER, Params::DEFAULT] {
                let on = base.clone().with(e);
                assert_ne!(on, base, "{e}: with changes nothing");
                assert_eq!(on.clone().without(e), base, "{e}");
                assert_eq!(base.clone().without(e), base, "{e}");
            }
            assert_eq!(e.name().parse::<Extension>(), Ok(e));
        }
        assert!(
            Params::DEFAULT
                .with(Extension::Profile)
                .ring
                .march
                .profile
                .is_some()
        );
        // An extension of the default is on already.
        assert_eq!(Params::DEFAULT.with(Extension::Refine), Params::DEFAULT);
    }

    #[test]
    fn presets_and_lists_parse() {
        for &p in Preset::ALL {
            assert_eq!(p.name().parse::<Preset>(), Ok(p));
        }
        assert!("papers".parse::<Preset>().is_err());
        assert_eq!(
            Extension::parse_list("refine, tilt,"),
            Ok(vec![Extension::Refine, Extension::Tilt])
        );
        assert!(Extension::parse_list("refine,nope").is_err());
        assert_eq!(
            Preset::Default.label(&[Extension::Refine, Extension::Tilt]),
            "default without refine,tilt"
        );
    }
}
