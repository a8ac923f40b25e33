//! Developer tasks: `cargo xtask <command>` (see `cargo xtask --help`).

use anyhow::Result;
use clap::{Parser, Subcommand};

mod bench_psb;

/// meshseg developer tasks.
#[derive(Parser)]
#[command(name = "cargo xtask")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Score a method or a baseline on the Princeton Segmentation Benchmark (per category and
    /// overall; writes summary.json, summary.md and CSV).
    BenchPsb(bench_psb::Args),
}

fn main() -> Result<()> {
    match Cli::parse().command {
        Command::BenchPsb(a) => bench_psb::run(a),
    }
}
