//! The evaluator: [`runner`] flies paths x episodes x policies in parallel on shared
//! realisations; [`report`] reduces them to the JSON schema and the table; [`plots`] draws the
//! figures; [`stats`] holds the summary statistics.

pub mod plots;
pub mod report;
pub mod runner;
pub mod stats;

pub use report::Report;
pub use runner::{EvalOptions, EvalRun, run};
pub use stats::Stat;
