//! # meshseg-cli
//!
//! The `meshseg` command line (the binary of this package; see its `--help` and the
//! workspace README). The library holds what the binary shares with the workspace's
//! developer tasks (`xtask`): the options that choose the segmentation's parameters
//! ([`method::Method`], `--preset` and `--without`, and their parsers), so that every tool
//! spells, checks and documents them the same way.
//!
//! ```
//! use clap::Parser;
//! use meshseg_cli::method::Method;
//!
//! #[derive(Parser)]
//! struct Cli {
//!     #[command(flatten)]
//!     method: Method,
//! }
//!
//! let cli = Cli::try_parse_from(["tool", "--without", "refine,tilt"]).unwrap();
//! assert_eq!(cli.method.name(), "default without refine,tilt");
//! assert!(Cli::try_parse_from(["tool", "--preset", "paper", "--without", "refine"])
//!     .unwrap()
//!     .method
//!     .params()
//!     .is_err());
//! ```

pub mod method;
