//! Where the heap goes: the stages of [`meshseg::segment`] run one after the other under a
//! counting global allocator, with the peak heap of each stage and what it leaves allocated,
//! in bytes per face of the input mesh.
//!
//! ```text
//! cargo run --release -p meshseg --example memory -- MESH [--preset paper|default] [--without NAME,...]
//! ```
//!
//! The stages are the public steps of the facade ([`meshseg::segment::topology`], the
//! proxy or full-mesh feature stage of [`meshseg::segment::global_stages`],
//! [`meshseg::march_feature`] per feature point, [`meshseg::assign_labels`]), so the sum is
//! what `meshseg segment` allocates, without the file reader's buffers. The marches run one
//! after another here (one thread), so the march row's peak is one feature point's, not
//! the parallel run's.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static CURRENT: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call is forwarded to `System` unchanged; the counters only observe sizes.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let now = CURRENT.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
            PEAK.fetch_max(now, Ordering::Relaxed);
        }
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) };
        CURRENT.fetch_sub(layout.size(), Ordering::Relaxed);
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            if new_size >= layout.size() {
                let now = CURRENT.fetch_add(new_size - layout.size(), Ordering::Relaxed)
                    + (new_size - layout.size());
                PEAK.fetch_max(now, Ordering::Relaxed);
            } else {
                CURRENT.fetch_sub(layout.size() - new_size, Ordering::Relaxed);
            }
        }
        p
    }
}

#[global_allocator]
static ALLOC: Counting = Counting;

/// Peak and retained heap of one stage.
struct Stage {
    name: &'static str,
    before: usize,
    peak: usize,
    after: usize,
}

fn stage<T>(rows: &mut Vec<Stage>, name: &'static str, f: impl FnOnce() -> T) -> T {
    let before = CURRENT.load(Ordering::Relaxed);
    PEAK.store(before, Ordering::Relaxed);
    let out = f();
    rows.push(Stage {
        name,
        before,
        peak: PEAK.load(Ordering::Relaxed),
        after: CURRENT.load(Ordering::Relaxed),
    });
    out
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(path) = args.first() else {
        return Err("usage: memory MESH [--preset paper|default] [--without NAME,...]".into());
    };
    let preset: meshseg::Preset = match args.iter().position(|a| a == "--preset") {
        Some(i) => args.get(i + 1).ok_or("--preset needs a value")?.parse()?,
        None => meshseg::Preset::Default,
    };
    let without = match args.iter().position(|a| a == "--without") {
        Some(i) => {
            meshseg::Extension::parse_list(args.get(i + 1).ok_or("--without needs a list")?)?
        }
        None => Vec::new(),
    };
    let params = preset.params_without(&without)?;
    // One thread, so that the stages' peaks are those of one feature point at a time.
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build_global()?;
    let mut rows = Vec::new();
    let mesh = stage(&mut rows, "read mesh", || meshseg::mesh::read_mesh(path))?;
    let nf = mesh.num_faces();
    let topo = stage(&mut rows, "topology", || meshseg::segment::topology(&mesh))?;
    let features = stage(&mut rows, "feature points", || {
        meshseg::segment::global_stages(&mesh, &topo, &params)
    })?;
    let solver = stage(&mut rows, "fmm solver", || {
        meshseg::geodesic::FmmSolver::new(&mesh, &topo)
    });
    // In the order `meshseg::segment` runs them: the handles, the crease loops, the marches.
    let mut handles = stage(&mut rows, "handles", || {
        meshseg::segment::find_handles(&mesh, &topo, &solver, &params)
    });
    let mut creases = stage(&mut rows, "crease parts", || {
        meshseg::segment::find_creases(&mesh, &topo, &params)
    });
    let mut results = stage(&mut rows, "marches (all features)", || {
        (0..features.features.len())
            .map(|i| {
                meshseg::segment::march_feature_with(&mesh, &topo, &solver, &features, i, &params)
            })
            .collect::<Vec<_>>()
    });
    drop(solver);
    breakdown(&results, nf);
    let labels = stage(&mut rows, "labels", || {
        meshseg::assign_labels(
            &mesh,
            &topo,
            &mut results,
            &mut handles,
            &mut creases,
            &params,
        )
    });
    println!(
        "{path}: {nf} faces, {} vertices, {} feature points, {} labels",
        mesh.num_vertices(),
        features.features.len(),
        labels.num_labels
    );
    println!(
        "| stage | heap before (B/face) | peak (B/face) | stage's own peak (B/face) | after (B/face) |"
    );
    println!("|---|---:|---:|---:|---:|");
    let per = |b: usize| b as f64 / nf as f64;
    for r in &rows {
        println!(
            "| {} | {:.1} | {:.1} | {:.1} | {:.1} |",
            r.name,
            per(r.before),
            per(r.peak),
            per(r.peak - r.before),
            per(r.after)
        );
    }
    Ok(())
}

/// What the feature points' results hold, by kind, in bytes per face (lengths times element
/// sizes; allocator slack not counted).
fn breakdown(results: &[meshseg::segment::FeatureResult], nf: usize) {
    use std::mem::size_of;
    let (mut masks, mut faces, mut contours, mut samples, mut paths) = (0, 0, 0, 0, 0);
    let (mut used, mut count) = (0, 0);
    let section = |c: &meshseg::plane_march::CrossSection| {
        c.points.capacity() * size_of::<meshseg::mesh::DVec3>()
            + (c.edges.capacity() + c.faces.capacity()) * 4
    };
    let mut part = |p: &meshseg::plane_march::Part| {
        masks += p.mask.capacity();
        faces += p.faces.capacity() * 4;
        used += p.faces.len() * 4;
        count += 1;
    };
    for r in results {
        for o in &r.outer {
            part(&o.part);
        }
        let Some(ex) = &r.extraction else { continue };
        if let Some(p) = &ex.part {
            part(p);
        }
        for m in &ex.marches {
            paths += m.path.capacity() * size_of::<meshseg::mesh::DVec3>();
            samples += m.march.samples.capacity() * size_of::<meshseg::plane_march::Sample>();
            contours += m
                .march
                .samples
                .iter()
                .filter_map(|s| s.section.as_ref())
                .map(section)
                .sum::<usize>();
        }
        if let Some(t) = &ex.tilt {
            contours += section(&t.section);
        }
    }
    let per = |b: usize| b as f64 / nf as f64;
    println!(
        "{count} parts, their face lists' lengths {:.1} B/face",
        per(used)
    );
    println!(
        "results hold (B/face): part masks {:.1}, part faces {:.1}, section contours {:.1}, samples {:.1}, paths {:.1}",
        per(masks),
        per(faces),
        per(contours),
        per(samples),
        per(paths)
    );
}
