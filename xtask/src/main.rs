//! Developer tasks: `cargo xtask <command>` (see `cargo xtask --help`).

use anyhow::Result;
use clap::{Parser, Subcommand};

mod fixtures;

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
}

fn main() -> Result<()> {
    match Cli::parse().command {
        Command::Fixtures(a) => fixtures::run(a),
    }
}
