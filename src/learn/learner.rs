//! One interface over the two kinds of learner, so the pipeline (per-path runs, averaging,
//! fine-tuning, selection) is written once: DQN/DDQN ([`Trainer`]) and PPO/A2C
//! ([`PgTrainer`]). The *acting network* of either (the Q-network, or the actor) is what is
//! averaged, scored, exported and served; a PPO/A2C critic is averaged beside it and handed on
//! to fine-tuning, never exported.

use super::actor_critic::PgTrainer;
use super::env::Env;
use super::qnet::QNet;
use super::trainer::{EpisodeLog, Hyper, RunSpec, Trainer};

/// A training run of any algorithm.
pub enum Learner {
    /// DQN or DDQN.
    Q(Box<Trainer>),
    /// PPO or A2C.
    Pg(Box<PgTrainer>),
}

impl Learner {
    /// A run of `h.algo` with `spec` over `total_steps` environment steps (the exploration or
    /// entropy schedule's length).
    pub fn new(h: &Hyper, spec: &RunSpec, total_steps: usize) -> Self {
        if h.algo.policy_gradient() {
            Learner::Pg(Box::new(PgTrainer::new(h, spec, total_steps)))
        } else {
            Learner::Q(Box::new(Trainer::new(h, spec, total_steps)))
        }
    }

    /// The acting network: the Q-network or the actor.
    pub fn online(&self) -> &QNet {
        match self {
            Learner::Q(t) => t.online(),
            Learner::Pg(t) => t.actor(),
        }
    }

    /// The critic, for PPO and A2C.
    pub fn critic(&self) -> Option<&QNet> {
        match self {
            Learner::Q(_) => None,
            Learner::Pg(t) => Some(t.critic()),
        }
    }

    /// Replaces the weights (a synchronisation round).
    pub fn set_weights(&mut self, net: &QNet, critic: Option<&QNet>) {
        match self {
            Learner::Q(t) => t.set_weights(net),
            Learner::Pg(t) => t.set_weights(net, critic),
        }
    }

    /// Flies one training episode on `env` (path `path`).
    pub fn run_episode(
        &mut self,
        env: &mut Env<'_>,
        path: usize,
        on_episode: &dyn Fn(&EpisodeLog),
    ) {
        match self {
            Learner::Q(t) => t.run_episode(env, path, on_episode),
            Learner::Pg(t) => t.run_episode(env, path, on_episode),
        }
    }

    /// The acting network, the critic (PPO, A2C) and the curve.
    pub fn finish(self) -> (QNet, Option<QNet>, Vec<EpisodeLog>) {
        match self {
            Learner::Q(t) => {
                let (n, c) = t.finish();
                (n, None, c)
            }
            Learner::Pg(t) => {
                let (a, c, curve) = t.finish();
                (a, Some(c), curve)
            }
        }
    }
}
