//! The `meshseg` command-line tool: a thin layer over the `meshseg` library.
//!
//! Each subcommand lives in its own module with an `Args` struct and a `run` function.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod batch;
mod convert;
mod distance;
mod eval;
mod features;
mod info;
mod plot;
mod refine;
mod render;
mod segment;

/// Segment triangle meshes into their salient parts (marching-plane method) and score
/// segmentations against the Princeton Segmentation Benchmark.
#[derive(Parser)]
#[command(name = "meshseg", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print counts, area, bounding box, components, boundary loops and manifoldness.
    Info(info::Args),
    /// Print the prominent feature points (tips of salient parts; paper section 3.1).
    Features(features::Args),
    /// Convert a mesh between formats, optionally coloured by a segmentation (--seg).
    Convert(convert::Args),
    /// Segment a mesh into its body (label 0) and salient parts (marching-plane method).
    Segment(segment::Args),
    /// Segment many meshes (files or folders) into one output folder, in parallel; a mesh that
    /// fails is reported and the others go on.
    Batch(batch::Args),
    /// Move every boundary of a segmentation onto the cheapest cut near it (concave creases),
    /// as the default preset's last step does.
    Refine(refine::Args),
    /// Score a segmentation against reference segmentations with the Princeton Segmentation
    /// Benchmark's metrics (CD, HD, Rm, Rf, RI, GCE, LCE, GCEf, LCEf).
    Eval(eval::Args),
    /// Draw a PNG preview of a mesh coloured by segment, from several views.
    Render(render::Args),
    /// Plot cross-section areas and R_k along the marching paths of an explain file.
    Plot(plot::Args),
    /// Print the geodesic (fast marching) or edge-graph distance of every vertex to the
    /// nearest source, one value per line in vertex order (`inf` where unreachable).
    Distance(distance::Args),
}

fn main() -> ExitCode {
    // Behave like other command-line tools when stdout is closed early (`meshseg info m.off |
    // head`): end quietly instead of panicking in `println!`.
    #[cfg(unix)]
    // SAFETY: restoring the default SIGPIPE disposition before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    tracing_subscriber::fmt()
        .with_writer(std::io::stderr)
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_env("MESHSEG_LOG")
                .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("warn")),
        )
        .init();
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Info(a) => info::run(a),
        Command::Features(a) => features::run(a),
        Command::Distance(a) => distance::run(a),
        Command::Convert(a) => convert::run(a),
        Command::Segment(a) => segment::run(a),
        Command::Batch(a) => batch::run(a),
        Command::Eval(a) => eval::run(a),
        Command::Refine(a) => refine::run(a),
        Command::Render(a) => render::run(a),
        Command::Plot(a) => plot::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
