//! The learning environment over the simulator: `reset(episode)` and `step(action)`, on the
//! same worlds and flight realisations the evaluator draws.
//!
//! At step `t` the agent observes the report of `t` ([`crate::policy::observation`]); its action
//! sets the serving cell of `t + 1`, and the reward is judged there (paper Eq. reward):
//! `r_t = -alpha_o * O(t + 1) - beta_h * HO~(t)`, with the soft handover penalty of Eq. soft_HO
//! on the reported SINRs at `t` ([`RewardKind::Paper`]), or the evaluator's own cost
//! (`beta` per handover, [`RewardKind::Cost`]). The flight ends when the plan does: a real end,
//! stored as terminal.

use serde::{Deserialize, Serialize};

use crate::policy::observation::{self, Lookahead, Normalisation, Observation};
use crate::policy::{CellId, Decision, Measurement, StepContext};
use crate::radio::{Channel, Realisation};
use crate::scenario::{HandoverParams, Scenario};
use crate::sim::{KpiCounter, Kpis, PreparedPath, initial_cell, soft_handover_penalty};

/// Which handover penalty the reward uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RewardKind {
    /// The paper's soft penalty, Eq. soft_HO.
    Paper,
    /// The evaluation cost: `beta` per handover.
    Cost,
}

/// Reward settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RewardConfig {
    /// Which penalty.
    pub kind: RewardKind,
    /// Outage weight `alpha_o`.
    pub alpha_o: f64,
    /// Handover weight `beta_h` (paper: `alpha_o = beta_h`).
    pub beta_h: f64,
    /// Soft penalty scale `eta`.
    pub eta: f64,
    /// Soft penalty sharpness `tau`, dB.
    pub tau_db: f64,
    /// Soft penalty margin, dB.
    pub margin_db: f64,
}

impl RewardConfig {
    /// The scenario's reward settings (`alpha_o = cost.alpha`, `beta_h = cost.beta`).
    pub fn from_scenario(s: &Scenario, kind: RewardKind) -> Self {
        RewardConfig {
            kind,
            alpha_o: s.cost.alpha,
            beta_h: s.cost.beta,
            eta: s.reward.eta,
            tau_db: s.reward.tau_db,
            margin_db: s.handover.margin_db,
        }
    }
}

/// What one step did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepResult {
    /// The next observation.
    pub obs: Observation,
    /// The reward.
    pub reward: f32,
    /// Whether the flight ended (a real end).
    pub done: bool,
}

/// The environment of one prepared path.
pub struct Env<'a> {
    channel: &'a Channel,
    path: &'a PreparedPath,
    params: HandoverParams,
    reward: RewardConfig,
    norm: Normalisation,
    ahead: Option<Lookahead>,
    seed: u64,
    real: Option<Realisation>,
    t: usize,
    serving: CellId,
    kpis: KpiCounter,
}

impl<'a> Env<'a> {
    /// An environment flying `path` in `channel`'s world; flights come from stream `seed`.
    pub fn new(
        channel: &'a Channel,
        path: &'a PreparedPath,
        params: HandoverParams,
        reward: RewardConfig,
        norm: Normalisation,
        seed: u64,
    ) -> Self {
        let kpis = KpiCounter::new(&params);
        let ahead = Lookahead::when_needed(&path.predicted, &norm);
        Env {
            channel,
            path,
            params,
            reward,
            norm,
            ahead,
            seed,
            real: None,
            t: 0,
            serving: 0,
            kpis,
        }
    }

    /// Steps per episode (decisions = steps - 1).
    pub fn steps(&self) -> usize {
        self.path.positions.len()
    }

    fn observe(&self) -> Observation {
        let real = self.real.as_ref().expect("reset before observe");
        let pos = &self.path.positions;
        let m = Measurement {
            step: self.t,
            serving: self.serving,
            sinr_db: real.reported_sinr_db.row(self.t),
        };
        let ctx = StepContext {
            step: self.t,
            position: pos[self.t],
            next_position: pos[(self.t + 1).min(pos.len() - 1)],
        };
        observation::observe(&m, &ctx, &self.norm, self.ahead.as_ref())
    }

    /// Starts episode `episode` (the flight `(seed, path, episode, 0)`).
    pub fn reset(&mut self, episode: u64) -> Observation {
        let real = self.path.realise(self.channel, self.seed, episode, 0);
        self.serving = initial_cell(&real.reported_sinr_db);
        self.kpis = KpiCounter::new(&self.params);
        self.kpis.step(real.true_sinr_db.at(0, self.serving));
        self.real = Some(real);
        self.t = 0;
        self.observe()
    }

    /// Applies `action` to the observation `obs` of the current step.
    pub fn step(&mut self, obs: &Observation, action: usize) -> StepResult {
        let real = self.real.as_ref().expect("reset before step");
        let rep = real.reported_sinr_db.row(self.t);
        let from = self.serving;
        let to = match observation::decision(action, obs) {
            Decision::HandoverTo(k) => k,
            Decision::Stay => from,
        };
        let handed_over = to != from;
        let r = &self.reward;
        let penalty = match r.kind {
            RewardKind::Paper => soft_handover_penalty(
                handed_over,
                rep[to],
                rep[from],
                r.margin_db,
                r.eta,
                r.tau_db,
            ),
            RewardKind::Cost => {
                if handed_over {
                    1.0
                } else {
                    0.0
                }
            }
        };
        self.t += 1;
        if handed_over {
            self.kpis.handover(self.t, from, to);
        }
        self.serving = to;
        let sinr = real.true_sinr_db.at(self.t, to);
        self.kpis.step(sinr);
        let outage = if sinr < self.params.sinr_threshold_db {
            1.0
        } else {
            0.0
        };
        let reward = (-r.alpha_o * outage - r.beta_h * penalty) as f32;
        let done = self.t + 1 >= self.steps();
        StepResult {
            obs: self.observe(),
            reward,
            done,
        }
    }

    /// The KPIs of the episode so far (same counter as the evaluator).
    pub fn kpis(&self) -> Kpis {
        self.kpis.finish()
    }
}
