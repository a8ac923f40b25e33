//! Developer tasks: `cargo xtask <command>` (see `cargo xtask --help`).

use anyhow::Result;
use clap::{Parser, Subcommand};

/// meshseg developer tasks.
#[derive(Parser)]
#[command(name = "cargo xtask")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {}

#[allow(unreachable_code)] // Until the first task lands.
fn main() -> Result<()> {
    match Cli::parse().command {}
}
