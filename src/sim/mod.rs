//! Simulation: one UAV, one path, one policy ([`episode`]) and the KPIs ([`kpis`]). Pure.

pub mod episode;
pub mod kpis;

pub use episode::{EpisodeOutcome, SimError, initial_cell, run};
pub use kpis::{KpiCounter, Kpis, soft_handover_penalty};
