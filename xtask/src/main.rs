//! Developer tasks: `cargo xtask <command>` (see `cargo xtask --help`).

use anyhow::Result;
use clap::{Parser, Subcommand};

mod features;

/// meshseg developer tasks.
#[derive(Parser)]
#[command(name = "cargo xtask")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Feature points of every benchmark mesh, files to view them, and a per-category table.
    Features(features::Args),
}

fn main() -> Result<()> {
    match Cli::parse().command {
        Command::Features(a) => features::run(a),
    }
}
