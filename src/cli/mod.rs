//! The subcommands, one file each, and what they share ([`common`]).

pub mod common;
pub mod demo;
pub mod e2sm;
pub mod emulate;
pub mod evaluate;
pub mod inspect;
pub mod paths;
pub mod realism;
pub mod reproduce;
pub mod reproduce_report;
pub mod rmr;
pub mod serve;
pub mod train;
