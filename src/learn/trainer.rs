//! DQN and DDQN (paper Algorithm "DDQN Training"), read top to bottom.
//!
//! Per step: epsilon-greedy action on the online network; store `(s, a, r, s', terminal)`;
//! every `train_freq` steps after `learning_starts`, one gradient step on a minibatch:
//!
//! - DQN target: `y = r + gamma (1 - terminal) max_a' Q_target(s', a')`;
//! - DDQN target: `y = r + gamma (1 - terminal) Q_target(s', argmax_a' Q_online(s', a'))`;
//! - loss: Huber (delta 1) on `Q_online(s, a) - y`, mean over the batch; gradient clipped to a
//!   global norm of `max_grad_norm` (both as Stable-Baselines3's DQN does); Adam.
//!
//! The target network is copied from the online one every `target_update` steps. DQN and DDQN
//! differ only in the target. Only real ends of a flight are terminal.

use rand::Rng;
use serde::{Deserialize, Serialize};

use super::actor_critic::PgHyper;
use super::env::Env;
use super::qnet::{Adam, Grads, QNet, Workspace, huber};
use super::replay::{Batch, Replay};
use crate::policy::observation::{DEFAULT_HORIZON_STEPS, Layout, N_ACTIONS, Normalisation, argmax};
use crate::rng::{Purpose, stream};

/// The algorithm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Algo {
    /// Deep Q-network (Mnih et al. 2015).
    Dqn,
    /// Double DQN (van Hasselt et al. 2016).
    Ddqn,
    /// Proximal policy optimisation (Schulman et al. 2017), [`super::actor_critic`].
    Ppo,
    /// Synchronous advantage actor-critic (Mnih et al. 2016), [`super::actor_critic`].
    A2c,
}

impl Algo {
    /// `dqn`, `ddqn`, `ppo` or `a2c`.
    pub fn as_str(self) -> &'static str {
        match self {
            Algo::Dqn => "dqn",
            Algo::Ddqn => "ddqn",
            Algo::Ppo => "ppo",
            Algo::A2c => "a2c",
        }
    }

    /// Whether it is a policy-gradient learner (an actor and a critic, [`super::actor_critic`]).
    pub fn policy_gradient(self) -> bool {
        matches!(self, Algo::Ppo | Algo::A2c)
    }
}

impl std::str::FromStr for Algo {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "dqn" => Ok(Algo::Dqn),
            "ddqn" => Ok(Algo::Ddqn),
            "ppo" => Ok(Algo::Ppo),
            "a2c" => Ok(Algo::A2c),
            _ => Err(format!(
                "unknown algorithm `{s}`: expected dqn, ddqn, ppo or a2c"
            )),
        }
    }
}

/// Hyperparameters; paper Table "DDQN Training Hyperparameters" where it gives them. The
/// exploration, target-network and replay fields are the DQN's; PPO and A2C read `hidden`,
/// `lr`, `gamma`, `max_grad_norm`, `episodes`, `seed`, the observation, and [`PgHyper`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Hyper {
    /// DQN or DDQN.
    pub algo: Algo,
    /// Hidden layer widths (paper: three of 128).
    pub hidden: Vec<usize>,
    /// Adam learning rate (paper: 1e-3).
    pub lr: f32,
    /// Discount factor (paper: 0.99).
    pub gamma: f32,
    /// Initial exploration rate (paper: 1.0).
    pub eps_start: f32,
    /// Final exploration rate (paper: 0.01).
    pub eps_end: f32,
    /// Fraction of all training steps over which epsilon decays linearly (ours; SB3 uses 0.1).
    pub exploration_fraction: f32,
    /// Steps between target-network copies (paper: 1000).
    pub target_update: usize,
    /// Replay capacity (paper: 10,000).
    pub buffer: usize,
    /// Minibatch size (paper: 64).
    pub batch: usize,
    /// Steps before learning starts (SB3-style warm-up; ours: 1000).
    pub learning_starts: usize,
    /// Environment steps per gradient step (paper: 1; ours: 4, see MODEL_CARD.md).
    pub train_freq: usize,
    /// Global gradient-norm clip (SB3 DQN default: 10).
    pub max_grad_norm: f32,
    /// Training episodes per path (paper: 500).
    pub episodes: usize,
    /// Seed of initialisation, exploration and replay sampling.
    pub seed: u64,
    /// The observation the network reads (paper: [`Layout::Paper`]).
    #[serde(default)]
    pub observation: Layout,
    /// Look-ahead horizon of [`Layout::Predicted`], steps (ours: 300, 30 s).
    #[serde(default = "default_horizon")]
    pub horizon_steps: usize,
    /// PPO's and A2C's own hyperparameters (`None` for DQN and DDQN).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pg: Option<PgHyper>,
}

fn default_horizon() -> usize {
    DEFAULT_HORIZON_STEPS
}

impl Hyper {
    /// Our defaults for `algo`: the paper's values where its Table "DDQN Training
    /// Hyperparameters" gives them (widths, lr, gamma, epsilon range, target copy, replay,
    /// batch, episodes); ours where it is silent or where we measured better (marked "ours" on
    /// each field: exploration schedule, warm-up, gradient clip, and `train_freq` 4 where the
    /// paper's Algorithm trains every step, see MODEL_CARD.md). `train --train-freq 1` gives
    /// the paper's. PPO and A2C: Stable-Baselines3's published defaults ([`PgHyper::ppo`],
    /// [`PgHyper::a2c`]; learning rate 3e-4 and 7e-4, gradient clip 0.5) on the same network.
    pub fn defaults(algo: Algo) -> Self {
        let dqn = Hyper {
            algo,
            hidden: vec![128, 128, 128],
            lr: 1e-3,
            gamma: 0.99,
            eps_start: 1.0,
            eps_end: 0.01,
            exploration_fraction: 0.3,
            target_update: 1000,
            buffer: 10_000,
            batch: 64,
            learning_starts: 1000,
            train_freq: 4,
            max_grad_norm: 10.0,
            episodes: 500,
            seed: 0,
            observation: Layout::Paper,
            horizon_steps: DEFAULT_HORIZON_STEPS,
            pg: None,
        };
        match algo {
            Algo::Dqn | Algo::Ddqn => dqn,
            Algo::Ppo => Hyper {
                lr: 3e-4,
                max_grad_norm: 0.5,
                pg: Some(PgHyper::ppo()),
                ..dqn
            },
            Algo::A2c => Hyper {
                lr: 7e-4,
                max_grad_norm: 0.5,
                pg: Some(PgHyper::a2c()),
                ..dqn
            },
        }
    }

    /// The observation's constants for `scenario` under these hyperparameters.
    pub fn normalisation(&self, scenario: &crate::scenario::Scenario) -> Normalisation {
        let mut n = Normalisation::for_scenario(scenario, self.observation);
        n.horizon_steps = self.horizon_steps;
        n
    }

    /// Layer widths of the network, input to output.
    pub fn sizes(&self) -> Vec<usize> {
        let mut s = vec![self.observation.dim()];
        s.extend(&self.hidden);
        s.push(N_ACTIONS);
        s
    }
}

/// One episode of the training curve (names as in the paper's figures).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EpisodeLog {
    /// Path trained on.
    pub path: usize,
    /// Episode index.
    pub episode: usize,
    /// Sum of rewards (`charts/episodic_return`).
    pub reward: f64,
    /// Handovers in the episode.
    pub handovers: u32,
    /// Outage, % of steps.
    pub outage_pct: f64,
    /// Exploration rate at the episode's end.
    pub epsilon: f32,
    /// Mean TD loss over the episode's gradient steps (`losses/td_loss`; DQN and DDQN).
    pub td_loss: f64,
    /// Mean entropy of the behaviour policy over the episode's steps, nats (paper Fig. "RL
    /// Methods Comparison" (b)): the actor's softmax for PPO and A2C, the epsilon-greedy
    /// distribution over the three actions for DQN and DDQN.
    pub entropy: f64,
    /// Mean value loss over the episode's updates (PPO, A2C; `losses/value_loss`).
    pub value_loss: f64,
    /// Mean approximate KL of each update's policy to the rollout's (PPO, A2C;
    /// `train/approx_kl`).
    pub approx_kl: f64,
}

/// Options of one training run beyond the hyperparameters.
#[derive(Debug, Clone)]
pub struct RunSpec {
    /// Start from these weights (fine-tuning) instead of a fresh initialisation (the Q-network,
    /// or the actor).
    pub init: Option<QNet>,
    /// The critic to start from (PPO, A2C).
    pub init_critic: Option<QNet>,
    /// Layers `0..frozen` are not updated (fine-tuning).
    pub frozen: usize,
    /// Episode indices of the flights, from `episode_offset` on (kept apart from the
    /// evaluator's episodes 0..N).
    pub episode_offset: u64,
    /// Stream index of this run (per path), so runs in parallel do not share randomness.
    pub stream: u64,
}

/// A training run in progress: the online and target networks, Adam, the replay buffer and
/// the schedule. [`train`] drives one from start to end; the pipeline's synchronised averaging
/// drives several in rounds and replaces their weights between rounds.
pub struct Trainer {
    h: Hyper,
    frozen: usize,
    episode_offset: u64,
    rng: crate::rng::Stream,
    online: QNet,
    target: QNet,
    adam: Adam,
    replay: Replay,
    step: usize,
    episode: usize,
    decay_steps: f32,
    ws: Workspace,
    ws2: Workspace,
    g: Grads,
    batch: Batch,
    dl: Vec<f32>,
    curve: Vec<EpisodeLog>,
}

impl Trainer {
    /// A run of `h` with `spec`, whose epsilon decays over `h.exploration_fraction` of
    /// `total_steps`.
    pub fn new(h: &Hyper, spec: &RunSpec, total_steps: usize) -> Self {
        let online = match &spec.init {
            Some(n) => n.clone(),
            // All runs of one seed start from the same weights, so that averaging them is
            // meaningful (FedAvg from a common initialisation).
            None => QNet::new(
                &h.sizes(),
                &mut stream(Purpose::Other, &[h.seed, 0x696e_6974]),
            ),
        };
        Trainer {
            h: h.clone(),
            frozen: spec.frozen,
            episode_offset: spec.episode_offset,
            rng: stream(Purpose::Other, &[h.seed, 0x0074_7261_696e, spec.stream]),
            target: online.clone(),
            adam: Adam::new(&online, h.lr),
            online,
            replay: Replay::new(h.buffer, h.observation.dim()),
            step: 0,
            episode: 0,
            decay_steps: ((total_steps as f32) * h.exploration_fraction).max(1.0),
            ws: Workspace::default(),
            ws2: Workspace::default(),
            g: Grads::default(),
            batch: Batch::default(),
            dl: Vec::new(),
            curve: Vec::with_capacity(h.episodes),
        }
    }

    fn epsilon(&self) -> f32 {
        let h = &self.h;
        h.eps_start + (h.eps_end - h.eps_start) * (self.step as f32 / self.decay_steps).min(1.0)
    }

    /// The online network.
    pub fn online(&self) -> &QNet {
        &self.online
    }

    /// Replaces the online and target weights (a synchronisation round); Adam's moments, the
    /// replay buffer and the schedule carry on.
    pub fn set_weights(&mut self, net: &QNet) {
        self.online = net.clone();
        self.target = net.clone();
    }

    /// Flies one training episode on `env` (path `path`).
    pub fn run_episode(
        &mut self,
        env: &mut Env<'_>,
        path: usize,
        on_episode: &dyn Fn(&EpisodeLog),
    ) {
        let h = self.h.clone();
        let mut obs = env.reset(self.episode_offset + self.episode as u64);
        let (mut ret, mut loss_sum, mut loss_n) = (0.0f64, 0.0f64, 0usize);
        let (mut ent_sum, mut steps) = (0.0f64, 0usize);
        loop {
            ent_sum += epsilon_greedy_entropy(self.epsilon()) as f64;
            steps += 1;
            // 1. Act, epsilon-greedy.
            let action = if self.rng.random::<f32>() < self.epsilon() {
                self.rng.random_range(0..N_ACTIONS)
            } else {
                argmax(&self.online.q_values(obs.state(), &mut self.ws))
            };
            let res = env.step(&obs, action);
            self.replay
                .push(obs.state(), action, res.reward, res.obs.state(), res.done);
            ret += res.reward as f64;
            obs = res.obs;
            self.step += 1;
            // 2. Learn.
            if self.step >= h.learning_starts
                && self.step % h.train_freq == 0
                && self.replay.len() >= h.batch
            {
                loss_sum += self.gradient_step() as f64;
                loss_n += 1;
            }
            // 3. Target network.
            if self.step % h.target_update == 0 {
                self.target = self.online.clone();
            }
            if res.done {
                break;
            }
        }
        let k = env.kpis();
        let log = EpisodeLog {
            path,
            episode: self.episode,
            reward: ret,
            handovers: k.handovers,
            outage_pct: k.outage_pct,
            epsilon: self.epsilon(),
            td_loss: if loss_n > 0 {
                loss_sum / loss_n as f64
            } else {
                f64::NAN
            },
            entropy: ent_sum / steps.max(1) as f64,
            value_loss: f64::NAN,
            approx_kl: f64::NAN,
        };
        on_episode(&log);
        self.curve.push(log);
        self.episode += 1;
    }

    /// One gradient step on a sampled minibatch; returns the TD loss.
    fn gradient_step(&mut self) -> f32 {
        let h = &self.h;
        self.replay.sample(h.batch, &mut self.rng, &mut self.batch);
        let b = &self.batch;
        let td_target = td_targets(
            &self.online,
            &self.target,
            b,
            h,
            &mut self.ws,
            &mut self.ws2,
        );
        let q_all = self.online.forward(&b.s, h.batch, &mut self.ws);
        let q_taken: Vec<f32> = (0..h.batch)
            .map(|j| q_all[j * N_ACTIONS + b.a[j]])
            .collect();
        let loss = huber(&q_taken, &td_target, &mut self.dl);
        let mut d_out = vec![0.0; h.batch * N_ACTIONS];
        for j in 0..h.batch {
            d_out[j * N_ACTIONS + b.a[j]] = self.dl[j];
        }
        self.online
            .backward(&b.s, h.batch, &d_out, &mut self.ws, &mut self.g);
        let norm = self.g.norm(self.frozen);
        if norm > h.max_grad_norm {
            self.g.scale(h.max_grad_norm / norm);
        }
        self.adam.step(&mut self.online, &self.g, self.frozen);
        loss
    }

    /// The online network and the curve.
    pub fn finish(self) -> (QNet, Vec<EpisodeLog>) {
        (self.online, self.curve)
    }
}

/// Trains on the environments `envs` (episodes cycle through them) and returns the online
/// network and the curve. `on_episode` is called after every episode.
pub fn train(
    envs: &mut [Env<'_>],
    paths: &[usize],
    h: &Hyper,
    spec: &RunSpec,
    on_episode: &dyn Fn(&EpisodeLog),
) -> (QNet, Vec<EpisodeLog>) {
    let total_steps: usize = (0..h.episodes)
        .map(|e| envs[e % envs.len()].steps().saturating_sub(1))
        .sum();
    let mut t = Trainer::new(h, spec, total_steps);
    for e in 0..h.episodes {
        let which = e % envs.len();
        t.run_episode(&mut envs[which], paths[which], on_episode);
    }
    t.finish()
}

/// The episode cost of `net` acting greedily (no exploration, no learning) on `env`'s flight
/// `episode`: what checkpoint selection compares.
pub fn greedy_cost(net: &QNet, env: &mut Env<'_>, episode: u64) -> f64 {
    let mut ws = Workspace::default();
    let mut obs = env.reset(episode);
    if env.steps() >= 2 {
        loop {
            let a = argmax(&net.q_values(obs.state(), &mut ws));
            let r = env.step(&obs, a);
            obs = r.obs;
            if r.done {
                break;
            }
        }
    }
    env.kpis().cost
}

/// The entropy (nats) of epsilon-greedy over [`N_ACTIONS`] actions: the greedy one with
/// probability `1 - eps + eps / n`, each other with `eps / n`.
pub fn epsilon_greedy_entropy(eps: f32) -> f32 {
    let n = N_ACTIONS as f32;
    let term = |p: f32| if p > 0.0 { -p * p.ln() } else { 0.0 };
    let eps = eps.clamp(0.0, 1.0);
    term(1.0 - eps + eps / n) + (n - 1.0) * term(eps / n)
}

/// The TD targets of a minibatch: DQN maximises the target network over `s'`; DDQN evaluates
/// the target network at the online network's argmax.
fn td_targets(
    online: &QNet,
    target: &QNet,
    b: &Batch,
    h: &Hyper,
    ws: &mut Workspace,
    ws2: &mut Workspace,
) -> Vec<f32> {
    let n = b.r.len();
    let q_target = target.forward(&b.s2, n, ws2);
    let q_online_next: Option<&[f32]> = match h.algo {
        Algo::Ddqn => Some(online.forward(&b.s2, n, ws)),
        Algo::Dqn | Algo::Ppo | Algo::A2c => None,
    };
    (0..n)
        .map(|j| {
            let row = &q_target[j * N_ACTIONS..(j + 1) * N_ACTIONS];
            let next = match q_online_next {
                Some(qo) => row[argmax(&qo[j * N_ACTIONS..(j + 1) * N_ACTIONS])],
                None => row.iter().copied().fold(f32::NEG_INFINITY, f32::max),
            };
            b.r[j] + h.gamma * (1.0 - b.terminal[j]) * next
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::policy::observation::OBS_DIM;

    #[test]
    fn ddqn_and_dqn_targets_differ_only_in_action_selection() {
        let mut rng = stream(Purpose::Other, &[3]);
        let online = QNet::new(&[OBS_DIM, 8, N_ACTIONS], &mut rng);
        let target = QNet::new(&[OBS_DIM, 8, N_ACTIONS], &mut rng);
        let s2: Vec<f32> = (0..2 * OBS_DIM)
            .map(|_| rng.random_range(-1.0..1.0))
            .collect();
        let b = Batch {
            s: s2.clone(),
            a: vec![0, 1],
            r: vec![1.0, -1.0],
            s2: s2.clone(),
            terminal: vec![0.0, 1.0],
        };
        let (mut w1, mut w2) = (Workspace::default(), Workspace::default());
        let mut h = Hyper::defaults(Algo::Dqn);
        let dqn = td_targets(&online, &target, &b, &h, &mut w1, &mut w2);
        h.algo = Algo::Ddqn;
        let ddqn = td_targets(&online, &target, &b, &h, &mut w1, &mut w2);
        let qt = target.forward(&s2, 2, &mut w2).to_vec();
        let qo = online.forward(&s2, 2, &mut w1).to_vec();
        let max0 = qt[0..3].iter().copied().fold(f32::NEG_INFINITY, f32::max);
        assert!((dqn[0] - (1.0 + 0.99 * max0)).abs() < 1e-6);
        assert!((ddqn[0] - (1.0 + 0.99 * qt[argmax(&qo[0..3])])).abs() < 1e-6);
        // Terminal: no bootstrap in either.
        assert_eq!(dqn[1], -1.0);
        assert_eq!(ddqn[1], -1.0);
    }

    #[test]
    fn epsilon_greedy_entropy_runs_from_uniform_to_zero() {
        assert!((epsilon_greedy_entropy(1.0) - 3f32.ln()).abs() < 1e-6);
        assert_eq!(epsilon_greedy_entropy(0.0), 0.0);
        let mid = epsilon_greedy_entropy(0.3);
        assert!(mid > 0.0 && mid < 3f32.ln());
    }
}
