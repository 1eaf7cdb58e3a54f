//! Handover policies behind one trait, used unchanged by the evaluator and (later) the xApp.
//!
//! - [`greedy`]: hand over as soon as a neighbour beats the serving cell by the margin (paper).
//! - [`a3`]: TS 38.331 event A3 with hysteresis, offset and time-to-trigger (paper: 3 dB, 2 s).
//! - [`mop`]: minimum predicted outage over a horizon (paper: H = 5 steps), predicted from the
//!   flight plan and the channel model's expected values, anchored on the current reports.
//! - [`planner`]: dynamic programme over the whole flight plan on *predicted* SINR (deployable).
//! - [`oracle`]: the same programme on the episode's *realised* SINR: the lowest achievable
//!   cost, an offline bound that needs the future and is flagged as not deployable.
//!
//! Timing convention shared by all: a policy sees the L3-filtered report of step `t` and its
//! decision takes effect from step `t + 1`.

use std::sync::Arc;

use crate::radio::{Position, Series};
use crate::scenario::HandoverParams;

pub mod a3;
pub mod ddqn;
pub mod dp;
pub mod greedy;
pub mod mop;
pub mod observation;
pub mod oracle;
pub mod planner;
pub mod rem_planner;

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
        "unknown policy `{0}`: expected one of {names}, {learned}",
        names = NAMES.join(", "),
        learned = LEARNED.join(", ")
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
    /// The policy's name, as in [`NAMES`].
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
    /// Prepares for a new episode.
    fn reset(&mut self, ctx: &EpisodeContext) -> Result<(), PolicyError>;
    /// Decides, from the report of step `m.step`, what happens from the next step.
    fn decide(&mut self, m: &Measurement<'_>, ctx: &StepContext) -> Decision;
}

/// The names [`build`] knows, in the evaluator's default order.
pub const NAMES: [&str; 5] = ["greedy", "a3", "mop", "planner", "oracle"];

/// Policies that need a learned artefact: the radio map (`rem-planner`) or an ONNX model
/// (global DDQN and DQN, and the models fine-tuned on the held-out paths).
pub const LEARNED: [&str; 5] = ["rem-planner", "ddqn", "dqn", "ddqn-ft", "dqn-ft"];

/// The `&'static` name of a learned policy, if `name` is one.
pub fn learned_name(name: &str) -> Option<&'static str> {
    LEARNED.iter().copied().find(|n| *n == name)
}

/// Builds the policy called `name` with `params`.
pub fn build(name: &str, params: &HandoverParams) -> Result<Box<dyn Policy>, PolicyError> {
    Ok(match name {
        "greedy" => Box::new(greedy::Greedy::new(params.margin_db)),
        "a3" => Box::new(a3::A3::new(
            params.a3_offset_db,
            params.margin_db,
            params.timer_steps(params.ttt_s),
        )),
        "mop" => Box::new(mop::Mop::new()),
        "planner" => Box::new(planner::Planner::new()),
        "oracle" => Box::new(oracle::Oracle::new()),
        other => {
            return Err(match learned_name(other) {
                Some(n) => PolicyError::BadContext {
                    policy: n,
                    message: "needs a learned model or radio map (see `uav-handover train`)".into(),
                },
                None => PolicyError::Unknown(other.to_string()),
            });
        }
    })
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
