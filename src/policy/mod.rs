//! Handover policies behind one trait, used unchanged by the evaluator, the demo and the xApp.
//!
//! Where to add a policy: its own file here, and one row in [`registry`] (its [`PolicyKind`],
//! its name, what it needs, and its line in [`registry::build`]). Nothing else names policies.
//!
//! - [`greedy`]: hand over as soon as a neighbour beats the serving cell by the margin (paper);
//!   `greedy-tuned` is the same rule at the margin tuned on the training paths.
//! - [`a3`]: TS 38.331 event A3 with hysteresis, offset and time-to-trigger (paper: 3 dB, 2 s).
//! - [`mop`]: minimum predicted outage over a horizon (paper: H = 5 steps), predicted from the
//!   flight plan and the channel model's expected values, anchored on the current reports.
//! - [`planner`]: dynamic programme over the whole flight plan on *predicted* SINR (deployable).
//! - [`map_planner`]: the programme on the probability of outage under the radio map
//!   ([`crate::radio::map`]), tuned greedy where the plan is unmapped.
//! - [`oracle`]: the same programme on the episode's *realised* SINR: the lowest achievable
//!   cost, an offline bound that needs the future and is flagged as not deployable.
//!
//! Timing convention shared by all: a policy sees the L3-filtered report of step `t` and its
//! decision takes effect from step `t + 1`.

use std::sync::Arc;

use crate::geometry::Position;
use crate::scenario::HandoverParams;
use crate::series::Series;

pub mod a3;
pub mod ddqn;
pub mod dp;
pub mod greedy;
pub mod map_planner;
pub mod mop;
pub mod observation;
pub mod oracle;
pub mod planner;
pub mod registry;

pub use registry::{Artefacts, PolicyKind, build, build_named};

/// A cell, by its index in the scenario's cell list.
pub type CellId = usize;

/// What a policy decides at one step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Decision {
    /// Keep the serving cell.
    Stay,
    /// Hand over to this cell from the next step. Naming the serving cell is an error.
    HandoverTo(CellId),
}

/// What a policy may know about an episode before it starts.
#[derive(Debug, Clone)]
pub struct EpisodeContext {
    /// Number of cells.
    pub n_cells: usize,
    /// Thresholds, margins, timers and cost weights.
    pub params: HandoverParams,
    /// The filed flight plan sampled at every step (what UTM provides).
    pub plan: Arc<[Position]>,
    /// The channel model's expected SINR of every cell along the plan, dB (no knowledge of the
    /// city's shadowing or LoS state, nor of this flight's noise).
    pub predicted_sinr_db: Arc<Series>,
    /// The episode's realised true SINR, dB. Only the simulator fills it, and only for policies
    /// whose [`Policy::needs_future`] is true; the xApp never does.
    pub realised_sinr_db: Option<Arc<Series>>,
}

/// One report, as the policy sees it.
#[derive(Debug, Clone, Copy)]
pub struct Measurement<'a> {
    /// Step index since take-off.
    pub step: usize,
    /// The serving cell.
    pub serving: CellId,
    /// The UE's L3-filtered SINR report of every cell, dB.
    pub sinr_db: &'a [f64],
}

/// Where the UAV is when it reports.
#[derive(Debug, Clone, Copy)]
pub struct StepContext {
    /// Step index since take-off.
    pub step: usize,
    /// Position now (plan or telemetry).
    pub position: Position,
    /// Planned position at the next step.
    pub next_position: Position,
}

/// Why a policy cannot run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PolicyError {
    /// No policy by that name.
    #[error(
        "unknown policy `{0}`: expected one of {names}",
        names = PolicyKind::all_names()
    )]
    Unknown(String),
    /// The policy needs the realised future, which this context does not give.
    #[error(
        "policy `{0}` needs the episode's realised future SINR: it is an offline bound, not deployable"
    )]
    NeedsFuture(&'static str),
    /// The context does not match what the policy needs.
    #[error("policy `{policy}`: {message}")]
    BadContext {
        /// Policy name.
        policy: &'static str,
        /// What is wrong.
        message: String,
    },
}

/// A handover scheme.
pub trait Policy: Send {
    /// The policy's name, as [`PolicyKind::as_str`] spells it.
    fn name(&self) -> &'static str;
    /// Whether the policy needs the realised future (only the oracle). Such a policy is an
    /// offline bound; the xApp refuses it.
    fn needs_future(&self) -> bool {
        false
    }
    /// Whether the policy reads [`EpisodeContext::predicted_sinr_db`] (MOP and the planners);
    /// the xApp computes the prediction along a received plan only for those.
    fn needs_prediction(&self) -> bool {
        false
    }
    /// Whether the last decision was taken on a step the radio map knows (map policies only;
    /// `None` for the others): what the xApp's mapped/unmapped decision counters read.
    fn used_map(&self) -> Option<bool> {
        None
    }
    /// Prepares for a new episode.
    fn reset(&mut self, ctx: &EpisodeContext) -> Result<(), PolicyError>;
    /// Decides, from the report of step `m.step`, what happens from the next step.
    fn decide(&mut self, m: &Measurement<'_>, ctx: &StepContext) -> Decision;
    /// The batched form of [`Policy::decide`], for a caller deciding many UEs at once (the
    /// xApp, one indication at a time): a rule decides at once; a learned policy returns its
    /// observation, for one model call over the batch ([`ddqn::QBatch`]). The default decides.
    fn propose(&mut self, m: &Measurement<'_>, ctx: &StepContext) -> Proposal {
        Proposal::Decided(self.decide(m, ctx))
    }
    /// What the policy remembers of the episode's earlier steps beyond [`Policy::reset`]'s
    /// context, for the xApp to carry a UAV's session to another replica (`None`: nothing, the
    /// policy decides from the step alone).
    fn memory(&self) -> Option<Memory> {
        None
    }
    /// Takes up `memory`, written by [`Policy::memory`] of the same policy on another replica,
    /// in place of its own. A policy without memory ignores it.
    fn recall(&mut self, _memory: &Memory) {}
}

/// A policy's memory of earlier steps ([`Policy::memory`]): what a UAV's session carries to
/// another replica. Only A3 has one today (its time-to-trigger timer); the map planner's
/// filter state and re-plans are rebuilt from its map, as after a restart.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Memory {
    /// A3's running timer: the neighbour it runs for, and the step it started at (on the
    /// clock the policy is stepped with).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub timer: Option<(CellId, usize)>,
}

/// What [`Policy::propose`] made of one report.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Proposal {
    /// Decided already.
    Decided(Decision),
    /// To be decided by the model from this observation, in a batch ([`ddqn::QBatch`]).
    Infer(observation::Observation),
}

/// The strongest cell other than `serving` in `sinr_db`, if any (ties: lowest index).
pub fn best_other(sinr_db: &[f64], serving: CellId) -> Option<CellId> {
    let mut best: Option<CellId> = None;
    for (k, &v) in sinr_db.iter().enumerate() {
        if k != serving && best.is_none_or(|b| v > sinr_db[b]) {
            best = Some(k);
        }
    }
    best
}

#[cfg(test)]
pub(crate) mod testutil {
    //! Helpers to drive a policy over a hand-made trace.
    use super::*;
    use crate::scenario::Scenario;

    /// Default parameters.
    pub fn params() -> HandoverParams {
        Scenario::default_scenario().handover_params()
    }

    /// A context for `reported` (used as both prediction and realisation).
    pub fn context(reported: &Series, params: HandoverParams) -> EpisodeContext {
        let plan: Arc<[Position]> = (0..reported.steps())
            .map(|i| Position::new(i as f64, 0.0, 25.0))
            .collect();
        EpisodeContext {
            n_cells: reported.n_cells(),
            params,
            plan,
            predicted_sinr_db: Arc::new(reported.clone()),
            realised_sinr_db: Some(Arc::new(reported.clone())),
        }
    }

    /// The step context of step `t`.
    pub fn step(t: usize) -> StepContext {
        StepContext {
            step: t,
            position: Position::new(t as f64, 0.0, 25.0),
            next_position: Position::new(t as f64 + 1.0, 0.0, 25.0),
        }
    }

    /// Runs `policy` over `reported` with the decision applied at the next step; returns the
    /// steps at which it handed over and the serving sequence.
    pub fn drive(
        policy: &mut dyn Policy,
        reported: &Series,
        start: CellId,
    ) -> (Vec<usize>, Vec<CellId>) {
        let mut serving = start;
        let mut hos = Vec::new();
        let mut seq = Vec::new();
        for t in 0..reported.steps() {
            seq.push(serving);
            let m = Measurement {
                step: t,
                serving,
                sinr_db: reported.row(t),
            };
            if let Decision::HandoverTo(k) = policy.decide(&m, &step(t)) {
                assert_ne!(
                    k,
                    serving,
                    "{} handed over to its serving cell",
                    policy.name()
                );
                hos.push(t);
                serving = k;
            }
        }
        (hos, seq)
    }
}
