//! Subcommands of the binary that grew past a few lines.

pub mod train;
