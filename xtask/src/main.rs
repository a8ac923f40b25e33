//! Developer tasks: `cargo xtask <command>` (see `cargo xtask --help`).

use anyhow::Result;
use clap::{Parser, Subcommand};

mod fixtures;
mod golden;
#[allow(dead_code)] // Until bench-psb calls it.
mod report;

/// meshseg developer tasks.
#[derive(Parser)]
#[command(name = "cargo xtask")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Generate the test meshes in `fixtures/` (`--check`: fail if the committed ones are stale).
    Fixtures(fixtures::Args),
    /// Regenerate the golden preview images of `crates/mesh-render/tests/golden/`
    /// (`--check`: fail if they are stale).
    Golden(golden::Args),
}

fn main() -> Result<()> {
    match Cli::parse().command {
        Command::Fixtures(a) => fixtures::run(a),
        Command::Golden(a) => golden::run(a),
    }
}
