//! Developer tasks: `cargo xtask <command>` (see `cargo xtask --help`).

use anyhow::Result;
use clap::{Parser, Subcommand};

mod ablate;
mod bench_psb;
mod damage;
mod features;
mod fixtures;
mod golden;
mod report;
mod results_page;
mod robust;
mod scale;

/// meshseg developer tasks.
#[derive(Parser)]
#[command(name = "cargo xtask")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// The default preset with each of its extensions switched off in turn, on the benchmark:
    /// a table, a CSV and a heat map (SVG) of what each one brings per category.
    Ablate(ablate::Args),
    /// Feature points of every benchmark mesh, files to view them, and a per-category table.
    Features(features::Args),
    /// Score a method or a baseline on the Princeton Segmentation Benchmark (per category and
    /// overall; writes summary.json, summary.md and CSV).
    BenchPsb(bench_psb::Args),
    /// Collapse a share of every fixture's and benchmark mesh's edges (the damage an editor
    /// leaves), segment each with both presets and report ok / typed error / panic.
    Damage(damage::Args),
    /// Generate the test meshes in `fixtures/` (`--check`: fail if the committed ones are stale).
    Fixtures(fixtures::Args),
    /// Regenerate the golden preview images of `crates/mesh-render/tests/golden/`
    /// (`--check`: fail if they are stale).
    Golden(golden::Args),
    /// Every benchmark model's labels against those of a seeded rigid motion, vertex noise
    /// and a midpoint subdivision: RI error per model and category, and the benchmark scores.
    Robust(robust::Args),
    /// The midpoint-subdivision series of a mesh, each level segmented by the release binary:
    /// wall time, peak memory and Rand Index error against level 0, as a table and an SVG.
    Scale(scale::Args),
}

fn main() -> Result<()> {
    match Cli::parse().command {
        Command::Ablate(a) => ablate::run(a),
        Command::Features(a) => features::run(a),
        Command::BenchPsb(a) => bench_psb::run(a),
        Command::Damage(a) => damage::run(a),
        Command::Fixtures(a) => fixtures::run(a),
        Command::Golden(a) => golden::run(a),
        Command::Robust(a) => robust::run(a),
        Command::Scale(a) => scale::run(a),
    }
}
