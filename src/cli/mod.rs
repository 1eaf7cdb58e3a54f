//! Subcommands of the binary that grew past a few lines.

pub mod inspect;
pub mod train;
pub mod xapp;
