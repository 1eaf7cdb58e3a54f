//! What to emulate: the options, their validation, and the faults to inject.

use serde::Serialize;

use super::EmulatorError;
use crate::wire::plan::PlanFrame;

/// How fast simulated time runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Serialize)]
pub enum Speed {
    /// One report period of wall time per step.
    Realtime,
    /// As fast as the xApp keeps up: each step waits for the xApp to have handled it.
    Max,
}

/// How the cells map onto E2 nodes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Serialize)]
pub enum NodeLayout {
    /// One E2 node (gNB) per cell, each declaring the others as neighbours.
    PerCell,
    /// One E2 node serving every cell.
    Single,
}

/// Faults to inject, for tests and demonstrations.
#[derive(Debug, Clone, Default, Serialize)]
pub struct Faults {
    /// Refuse every n-th valid handover command with `e2-node/control-processing-overload`.
    pub reject_every: Option<u32>,
    /// Drop node `.0` at step `.1` (E2T ends the xApp's subscription) and bring it back at
    /// once (the xApp subscribes again).
    pub drop_node_at: Option<(usize, usize)>,
    /// Chaos: every this many steps, drop the next node (in turn) and bring it back.
    pub drop_every: Option<usize>,
    /// Before take-off, send one indication with a report of this unknown UE (AMF UE NGAP
    /// ID).
    pub unknown_ue: Option<u64>,
}

/// What to emulate.
#[derive(Debug, Clone, Serialize)]
pub struct EmulatorOptions {
    /// The xApp's HTTP endpoint, HOST:PORT; several replicas' separated by commas (plans are
    /// posted to them in turn, and their counters summed).
    pub xapp_http: String,
    /// Number of UAVs.
    pub uavs: usize,
    /// Paths flown, in turn.
    pub paths: Vec<usize>,
    /// Simulated-time speed.
    pub speed: Speed,
    /// Cells to nodes.
    pub layout: NodeLayout,
    /// Steps between a command's arrival and its execution (0: from the next step).
    pub ho_delay_steps: usize,
    /// Stop every flight after this many steps.
    pub max_steps: Option<usize>,
    /// First realisation index.
    pub episode: u64,
    /// World seed (the city).
    pub world_seed: u64,
    /// Per-flight seed.
    pub seed: u64,
    /// Frame of the posted plans.
    pub plan_frame: PlanFrame,
    /// Faults.
    pub faults: Faults,
    /// Seed of the flight-plan generator (the evaluator's `--flight-seed`).
    pub flight_seed: u64,
    /// Split a node's reports of one step into indications of at most this many UEs (0: one
    /// indication per node and step).
    pub ues_per_indication: usize,
}

impl EmulatorOptions {
    /// The xApp endpoints `xapp_http` names (at least one: an empty value is one empty
    /// endpoint, refused when it is used).
    pub fn xapp_endpoints(&self) -> impl Iterator<Item = &str> {
        let mut v: Vec<&str> = self
            .xapp_http
            .split(',')
            .map(str::trim)
            .filter(|s| !s.is_empty())
            .collect();
        if v.is_empty() {
            v.push("");
        }
        v.into_iter()
    }

    /// Checks what can be checked before anything starts, against `n_paths` generated plans.
    pub fn validate(&self, n_paths: usize) -> Result<(), EmulatorError> {
        if self.uavs == 0 || self.paths.is_empty() {
            return Err(EmulatorError::Options(
                "at least one UAV and one path are needed".into(),
            ));
        }
        if let Some(p) = self.paths.iter().find(|&&p| p >= n_paths) {
            return Err(EmulatorError::Options(format!(
                "path {p} does not exist (paths 0-{})",
                n_paths.saturating_sub(1)
            )));
        }
        if self.faults.drop_every == Some(0) {
            return Err(EmulatorError::Options(
                "drop_every 0: give N >= 1 steps between drops".into(),
            ));
        }
        if self.max_steps == Some(0) {
            return Err(EmulatorError::Options(
                "--max-steps 0: a flight needs at least one step".into(),
            ));
        }
        if self.faults.reject_every == Some(0) {
            return Err(EmulatorError::Options(
                "--reject-every 0: give N >= 1 (every N-th command is refused)".into(),
            ));
        }
        Ok(())
    }
}
