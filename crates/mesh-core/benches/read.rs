//! Reading the benchmark's largest mesh (by face count) from `$PSB_DIR/off` (default
//! `../shared/psb/off`): the raw file read, OFF parsing from memory, parsing plus
//! [`Topology`], and the whole `read_mesh` + topology. The target is parse + topology within
//! 10x the raw read. Skips (with a message) when the data is absent.
//!
//! The machine is shared, so each benchmark runs twice: with wall-clock time (criterion's
//! default) and with this thread's CPU time (`CLOCK_THREAD_CPUTIME_ID`, which counts the
//! kernel's copying in `std::fs::read` too), which other processes' load does not inflate.
//!
//! `cargo bench -p meshseg-mesh-core --bench read`

use std::hint::black_box;
use std::path::{Path, PathBuf};

use criterion::measurement::{Measurement, ValueFormatter};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use meshseg_mesh_core::io::parse_off;
use meshseg_mesh_core::{Topology, read_mesh};

fn largest_psb_mesh() -> Option<(PathBuf, usize)> {
    let root = match std::env::var_os("PSB_DIR") {
        Some(d) => PathBuf::from(d),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/psb"),
    };
    let mut best: Option<(PathBuf, usize)> = None;
    for e in std::fs::read_dir(root.join("off")).ok()? {
        let p = e.ok()?.path();
        if p.extension().is_none_or(|x| x != "off") {
            continue;
        }
        // The header: "OFF" then "nv nf ne" (the first 200 bytes hold it).
        let head = std::fs::read(&p).ok()?;
        let text = String::from_utf8_lossy(&head[..head.len().min(200)]).into_owned();
        let nf: usize = text.split_whitespace().nth(2)?.parse().ok()?;
        if best.as_ref().is_none_or(|(_, n)| nf > *n) {
            best = Some((p, nf));
        }
    }
    best
}

/// This thread's CPU time, in nanoseconds.
struct CpuTime;

fn thread_cpu_ns() -> u64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec; the clock id is a constant.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as u64 * 1_000_000_000 + ts.tv_nsec as u64
}

impl Measurement for CpuTime {
    type Intermediate = u64;
    type Value = u64;
    fn start(&self) -> u64 {
        thread_cpu_ns()
    }
    fn end(&self, i: u64) -> u64 {
        thread_cpu_ns() - i
    }
    fn add(&self, a: &u64, b: &u64) -> u64 {
        a + b
    }
    fn zero(&self) -> u64 {
        0
    }
    fn to_f64(&self, v: &u64) -> f64 {
        *v as f64
    }
    fn formatter(&self) -> &dyn ValueFormatter {
        &CpuFormatter
    }
}

struct CpuFormatter;

impl ValueFormatter for CpuFormatter {
    fn scale_values(&self, typical: f64, values: &mut [f64]) -> &'static str {
        let (div, unit) = if typical < 1e3 {
            (1.0, "ns cpu")
        } else if typical < 1e6 {
            (1e3, "µs cpu")
        } else if typical < 1e9 {
            (1e6, "ms cpu")
        } else {
            (1e9, "s cpu")
        };
        values.iter_mut().for_each(|v| *v /= div);
        unit
    }
    fn scale_throughputs(&self, _: f64, _: &Throughput, values: &mut [f64]) -> &'static str {
        values.iter_mut().for_each(|v| *v = 0.0);
        "n/a"
    }
    fn scale_for_machines(&self, _: &mut [f64]) -> &'static str {
        "ns"
    }
}

fn bench(c: &mut Criterion) {
    run(c, "psb_largest_wall");
}

fn bench_cpu(c: &mut Criterion<CpuTime>) {
    run(c, "psb_largest_cpu");
}

fn run<M: Measurement>(c: &mut Criterion<M>, group: &str) {
    let Some((path, nf)) = largest_psb_mesh() else {
        eprintln!("SKIPPED read bench: no benchmark meshes (set PSB_DIR or provide ../shared/psb)");
        return;
    };
    eprintln!("largest PSB mesh: {} ({nf} faces)", path.display());
    let bytes = std::fs::read(&path).unwrap();
    let mut g = c.benchmark_group(group);
    g.sample_size(30);
    g.bench_function("raw_read", |b| {
        b.iter(|| black_box(std::fs::read(black_box(&path)).unwrap()))
    });
    g.bench_function("parse", |b| {
        b.iter(|| black_box(parse_off(black_box(&bytes)).unwrap()))
    });
    let mesh = parse_off(&bytes).unwrap();
    g.bench_function("topology", |b| {
        b.iter(|| black_box(Topology::new(black_box(&mesh)).unwrap()))
    });
    g.bench_function("parse_topology", |b| {
        b.iter(|| {
            let m = parse_off(black_box(&bytes)).unwrap();
            black_box(Topology::new(&m).unwrap())
        })
    });
    g.bench_function("read_mesh_topology", |b| {
        b.iter(|| {
            let m = read_mesh(black_box(&path)).unwrap();
            black_box(Topology::new(&m).unwrap())
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_group! {
    name = benches_cpu;
    config = Criterion::default().with_measurement(CpuTime);
    targets = bench_cpu
}
criterion_main!(benches, benches_cpu);
