//! PPO and A2C, the two policy-gradient learners the paper tried first and set aside ("Initial
//! experiments explored ... PPO and A2C ... converge prematurely to near-deterministic
//! no-handover policies"), read top to bottom.
//!
//! Two networks on the DQN's observation and hidden layers (three of 128, [`super::qnet`]): an
//! **actor** whose three outputs are the logits of a categorical policy over the DQN's actions,
//! and a **critic** with one output, the state value. Per rollout of `n_steps` transitions
//! (spanning episodes, as with one environment in Stable-Baselines3):
//!
//! - act by sampling the actor's softmax; store `(s, a, log pi(a|s), V(s), r, terminal)`;
//! - **GAE** (Schulman et al. 2016): `delta_t = r_t + gamma V(s_t+1) (1 - d_t) - V(s_t)`,
//!   `A_t = delta_t + gamma lambda (1 - d_t) A_t+1`, returns `R_t = A_t + V(s_t)`, bootstrapped
//!   from the critic at the rollout's cut;
//! - `n_epochs` passes over shuffled minibatches of the rollout, each one gradient step of
//!   `L = L_pi + vf_coef mean((V - R)^2) - ent_coef mean(H)`, where `L_pi` is PPO's clipped
//!   surrogate `-mean(min(rho A, clip(rho, 1 - eps, 1 + eps) A))` with `rho = exp(log pi -
//!   log pi_old)` (Schulman et al. 2017), or A2C's `-mean(A log pi)` (Mnih et al. 2016, its
//!   synchronous single-environment form); the global gradient norm of both networks clipped
//!   to `max_grad_norm`; Adam on each.
//!
//! Every value is in [`PgHyper`] (with the learning rate, discount and clip in
//! [`super::trainer::Hyper`]); where the paper is silent they are Stable-Baselines3's published
//! defaults, named on each field. The greedy policy (argmax of the logits) is what evaluation
//! and the xApp run: the actor exports to ONNX as the Q-networks do and is served by the same
//! code. Deterministic: one run is one thread and one seeded stream.

use rand::Rng;
use serde::{Deserialize, Serialize};

use super::env::Env;
use super::qnet::{Adam, Grads, QNet, Workspace};
use super::trainer::{EpisodeLog, Hyper, RunSpec};
use crate::policy::observation::{N_ACTIONS, Observation};
use crate::rng::{Purpose, stream};

/// Hyperparameters of PPO and A2C beyond [`Hyper`]'s learning rate (`lr`: SB3 PPO 3e-4, A2C
/// 7e-4), discount (`gamma`: 0.99) and gradient clip (`max_grad_norm`: SB3 0.5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PgHyper {
    /// Transitions per rollout (SB3: PPO 2048, A2C 5).
    pub n_steps: usize,
    /// Passes over each rollout (SB3: PPO 10, A2C 1).
    pub n_epochs: usize,
    /// Minibatch size (SB3: PPO 64; A2C the whole rollout).
    pub minibatch: usize,
    /// GAE lambda (SB3: PPO 0.95, A2C 1.0, i.e. n-step returns).
    pub gae_lambda: f32,
    /// PPO's clip range epsilon (SB3: 0.2); `None`: A2C's unclipped objective.
    pub clip_range: Option<f32>,
    /// Entropy-bonus coefficient at the start (SB3: 0.0 for both).
    pub ent_coef: f32,
    /// Entropy coefficient at the end of training, reached linearly (equal to `ent_coef`: no
    /// schedule, SB3's default).
    pub ent_coef_end: f32,
    /// Value-loss coefficient (SB3: 0.5).
    pub vf_coef: f32,
    /// Advantages normalised per minibatch (SB3: PPO yes, A2C no).
    pub normalize_advantage: bool,
    /// Rewards divided by the running standard deviation of the discounted return and clipped
    /// to +-10, as SB3's `VecNormalize(norm_reward=True)` does (SB3 default: off).
    pub normalize_reward: bool,
    /// Adam's epsilon (SB3's actor-critic policies: 1e-5).
    pub adam_eps: f32,
    /// Scale of the actor's output layer at initialisation, so the first policy is near
    /// uniform (SB3 initialises the policy head orthogonally with gain 0.01; ours: PyTorch's
    /// default initialisation scaled by 0.01).
    pub policy_head_scale: f32,
}

impl PgHyper {
    /// PPO with Stable-Baselines3's defaults.
    pub fn ppo() -> Self {
        PgHyper {
            n_steps: 2048,
            n_epochs: 10,
            minibatch: 64,
            gae_lambda: 0.95,
            clip_range: Some(0.2),
            ent_coef: 0.0,
            ent_coef_end: 0.0,
            vf_coef: 0.5,
            normalize_advantage: true,
            normalize_reward: false,
            adam_eps: 1e-5,
            policy_head_scale: 0.01,
        }
    }

    /// A2C with Stable-Baselines3's defaults (SB3 uses RMSprop; ours Adam, as every learner
    /// here).
    pub fn a2c() -> Self {
        PgHyper {
            n_steps: 5,
            n_epochs: 1,
            minibatch: 5,
            gae_lambda: 1.0,
            clip_range: None,
            ent_coef: 0.0,
            ent_coef_end: 0.0,
            vf_coef: 0.5,
            normalize_advantage: false,
            normalize_reward: false,
            adam_eps: 1e-5,
            policy_head_scale: 0.01,
        }
    }

    /// What the policy-gradient literature does against premature collapse, on top of the
    /// defaults (ours, `train --pg-recipe tuned`): rewards and advantages normalised, an
    /// entropy bonus from 0.05 decaying linearly to 0.005, and A2C rollouts of 128 steps.
    pub fn tuned(mut self) -> Self {
        self.normalize_reward = true;
        self.normalize_advantage = true;
        self.ent_coef = 0.05;
        self.ent_coef_end = 0.005;
        if self.clip_range.is_none() {
            self.n_steps = 128;
            self.minibatch = 128;
        }
        self
    }

    /// The entropy coefficient at `progress` (0 at the start of training, 1 at its end).
    pub fn ent_coef_at(&self, progress: f32) -> f32 {
        let p = progress.clamp(0.0, 1.0);
        self.ent_coef + (self.ent_coef_end - self.ent_coef) * p
    }
}

/// What a policy-gradient learner needs of an environment: the current state, one action at a
/// time, and the episode's handovers and outage for the curve. [`EnvTask`] adapts [`Env`];
/// tests use tiny tasks whose optimum is known.
pub trait Task {
    /// Starts episode `episode`.
    fn begin(&mut self, episode: u64);
    /// The current observation's features.
    fn state(&self) -> &[f32];
    /// Applies `action`; returns the reward and whether the episode ended (a real end).
    fn act(&mut self, action: usize) -> (f32, bool);
    /// Handovers and outage (% of steps) of the episode so far.
    fn handovers_and_outage(&self) -> (u32, f64);
}

/// [`Env`] as a [`Task`]: the simulator's environment holding its current observation.
pub struct EnvTask<'x, 'e> {
    env: &'x mut Env<'e>,
    obs: Option<Observation>,
}

impl<'x, 'e> EnvTask<'x, 'e> {
    /// Wraps `env` (call [`Task::begin`] before the first action).
    pub fn new(env: &'x mut Env<'e>) -> Self {
        EnvTask { env, obs: None }
    }
}

impl Task for EnvTask<'_, '_> {
    fn begin(&mut self, episode: u64) {
        self.obs = Some(self.env.reset(episode));
    }
    fn state(&self) -> &[f32] {
        self.obs.as_ref().map_or(&[], |o| o.state())
    }
    fn act(&mut self, action: usize) -> (f32, bool) {
        let Some(obs) = self.obs.as_ref() else {
            return (0.0, true);
        };
        let r = self.env.step(obs, action);
        self.obs = Some(r.obs);
        (r.reward, r.done)
    }
    fn handovers_and_outage(&self) -> (u32, f64) {
        let k = self.env.kpis();
        (k.handovers, k.outage_pct)
    }
}

/// Softmax of `logits` into `p`, returning the entropy `-sum p ln p` (nats).
fn softmax(logits: &[f32], p: &mut [f32]) -> f32 {
    let m = logits.iter().copied().fold(f32::NEG_INFINITY, f32::max);
    let mut s = 0.0;
    for (pi, &z) in p.iter_mut().zip(logits) {
        *pi = (z - m).exp();
        s += *pi;
    }
    let mut h = 0.0;
    for pi in p.iter_mut() {
        *pi /= s;
        if *pi > 0.0 {
            h -= *pi * pi.ln();
        }
    }
    h
}

/// The policy loss of a minibatch and its gradient with respect to the logits.
///
/// Rows `j` of `logits` (`[B, N_ACTIONS]`) with taken action `a[j]`, behaviour log-probability
/// `logp_old[j]` and advantage `adv[j]`. Loss `-mean(min(rho A, clip(rho) A)) - ent_coef
/// mean(H)` with `clip` (PPO), or `-mean(A log pi) - ent_coef mean(H)` without (A2C). Returns
/// `(loss, mean entropy, approximate KL mean((rho - 1) - ln rho))`, and writes `dL/dlogits`.
pub fn policy_loss(
    logits: &[f32],
    a: &[usize],
    logp_old: &[f32],
    adv: &[f32],
    clip: Option<f32>,
    ent_coef: f32,
    d_logits: &mut Vec<f32>,
) -> (f32, f32, f32) {
    let b = a.len();
    let inv = 1.0 / b.max(1) as f32;
    d_logits.clear();
    d_logits.resize(b * N_ACTIONS, 0.0);
    let (mut loss, mut ent, mut kl) = (0.0f32, 0.0f32, 0.0f32);
    let mut p = [0.0f32; N_ACTIONS];
    for j in 0..b {
        let row = &logits[j * N_ACTIONS..(j + 1) * N_ACTIONS];
        let h = softmax(row, &mut p);
        let logp = p[a[j]].max(1e-30).ln();
        let ratio = (logp - logp_old[j]).exp();
        let aj = adv[j];
        // dL/dlog pi(a): the surrogate's, per row.
        let g_logp = match clip {
            Some(eps) => {
                let surr1 = ratio * aj;
                let surr2 = ratio.clamp(1.0 - eps, 1.0 + eps) * aj;
                loss -= surr1.min(surr2);
                if surr1 <= surr2 { -aj * ratio } else { 0.0 }
            }
            None => {
                loss -= aj * logp;
                -aj
            }
        };
        loss -= ent_coef * h;
        ent += h;
        kl += (ratio - 1.0) - (logp - logp_old[j]);
        let d = &mut d_logits[j * N_ACTIONS..(j + 1) * N_ACTIONS];
        for k in 0..N_ACTIONS {
            // d log pi(a) / dz_k = 1[k = a] - p_k; dH/dz_k = -p_k (ln p_k + H).
            let dlogp = if k == a[j] { 1.0 } else { 0.0 } - p[k];
            let dh = -p[k] * (p[k].max(1e-30).ln() + h);
            d[k] = (g_logp * dlogp - ent_coef * dh) * inv;
        }
    }
    (loss * inv, ent * inv, kl * inv)
}

/// GAE advantages and returns of one rollout (`values[t] = V(s_t)`, `dones[t]` whether `t`
/// ended its episode), bootstrapped from `last_value = V(s_n)` at the cut.
pub fn gae(
    rewards: &[f32],
    values: &[f32],
    dones: &[bool],
    last_value: f32,
    gamma: f32,
    lambda: f32,
) -> (Vec<f32>, Vec<f32>) {
    let n = rewards.len();
    let mut adv = vec![0.0; n];
    let mut next_adv = 0.0;
    for t in (0..n).rev() {
        let next_value = if t + 1 < n { values[t + 1] } else { last_value };
        let live = if dones[t] { 0.0 } else { 1.0 };
        let delta = rewards[t] + gamma * next_value * live - values[t];
        next_adv = delta + gamma * lambda * live * next_adv;
        adv[t] = next_adv;
    }
    let ret = adv.iter().zip(values).map(|(a, v)| a + v).collect();
    (adv, ret)
}

/// The running standard deviation of the discounted return (SB3's `VecNormalize` reward
/// scaling): `R <- gamma R + r` (reset at an episode's end), Welford's variance of `R`.
#[derive(Debug, Clone, Default)]
struct ReturnScale {
    ret: f64,
    n: f64,
    mean: f64,
    m2: f64,
}

impl ReturnScale {
    /// Scales `r` (and updates the statistics with it).
    fn scale(&mut self, r: f32, gamma: f32, done: bool) -> f32 {
        self.ret = self.ret * gamma as f64 + r as f64;
        self.n += 1.0;
        let d = self.ret - self.mean;
        self.mean += d / self.n;
        self.m2 += d * (self.ret - self.mean);
        let var = if self.n > 1.0 { self.m2 / self.n } else { 1.0 };
        if done {
            self.ret = 0.0;
        }
        ((r as f64) / (var + 1e-8).sqrt()).clamp(-10.0, 10.0) as f32
    }
}

/// One rollout's transitions.
#[derive(Debug, Clone, Default)]
struct Rollout {
    s: Vec<f32>,
    a: Vec<usize>,
    logp: Vec<f32>,
    v: Vec<f32>,
    r: Vec<f32>,
    done: Vec<bool>,
}

impl Rollout {
    fn len(&self) -> usize {
        self.a.len()
    }
    fn clear(&mut self) {
        self.s.clear();
        self.a.clear();
        self.logp.clear();
        self.v.clear();
        self.r.clear();
        self.done.clear();
    }
}

/// The critic's layer widths: the actor's with one output.
fn critic_sizes(h: &Hyper) -> Vec<usize> {
    let mut s = h.sizes();
    if let Some(last) = s.last_mut() {
        *last = 1;
    }
    s
}

/// A PPO or A2C run in progress: actor, critic, their Adams, the rollout and the schedule.
/// Driven as [`super::trainer::Trainer`] is ([`super::learner::Learner`] wraps both).
pub struct PgTrainer {
    h: Hyper,
    pg: PgHyper,
    frozen: usize,
    episode_offset: u64,
    rng: crate::rng::Stream,
    actor: QNet,
    critic: QNet,
    adam_actor: Adam,
    adam_critic: Adam,
    roll: Rollout,
    scale: ReturnScale,
    step: usize,
    total_steps: usize,
    episode: usize,
    ws_a: Workspace,
    ws_c: Workspace,
    g_a: Grads,
    g_c: Grads,
    d_logits: Vec<f32>,
    /// Value losses and KLs of the updates of the current episode.
    ep_updates: (f64, f64, usize),
    curve: Vec<EpisodeLog>,
}

impl PgTrainer {
    /// A run of `h` (whose `pg` must be set) with `spec` over `total_steps` environment steps
    /// (the entropy schedule's length).
    pub fn new(h: &Hyper, spec: &RunSpec, total_steps: usize) -> Self {
        let pg = h.pg.clone().unwrap_or_else(PgHyper::ppo);
        let actor = match &spec.init {
            Some(n) => n.clone(),
            // A common initialisation for every path of one seed (FedAvg), as the DQN's.
            None => {
                let mut n = QNet::new(
                    &h.sizes(),
                    &mut stream(Purpose::Other, &[h.seed, 0x0061_6374_6f72]),
                );
                if let Some(last) = n.layers.last_mut() {
                    last.w.iter_mut().for_each(|w| *w *= pg.policy_head_scale);
                    last.b.iter_mut().for_each(|b| *b = 0.0);
                }
                n
            }
        };
        let critic = match &spec.init_critic {
            Some(n) => n.clone(),
            None => QNet::new(
                &critic_sizes(h),
                &mut stream(Purpose::Other, &[h.seed, 0x6372_6974_6963]),
            ),
        };
        PgTrainer {
            rng: stream(
                Purpose::Other,
                &[h.seed, 0x0070_6774_7261_696e, spec.stream],
            ),
            adam_actor: Adam::new(&actor, h.lr).with_eps(pg.adam_eps),
            adam_critic: Adam::new(&critic, h.lr).with_eps(pg.adam_eps),
            actor,
            critic,
            h: h.clone(),
            pg,
            frozen: spec.frozen,
            episode_offset: spec.episode_offset,
            roll: Rollout::default(),
            scale: ReturnScale::default(),
            step: 0,
            total_steps: total_steps.max(1),
            episode: 0,
            ws_a: Workspace::default(),
            ws_c: Workspace::default(),
            g_a: Grads::default(),
            g_c: Grads::default(),
            d_logits: Vec::new(),
            ep_updates: (0.0, 0.0, 0),
            curve: Vec::with_capacity(h.episodes),
        }
    }

    /// The actor (what acts greedily, is averaged and exported).
    pub fn actor(&self) -> &QNet {
        &self.actor
    }

    /// The critic.
    pub fn critic(&self) -> &QNet {
        &self.critic
    }

    /// Replaces both networks (a synchronisation round). The partial rollout was collected by
    /// the old actor, so it is dropped; Adam's moments and the schedule carry on.
    pub fn set_weights(&mut self, actor: &QNet, critic: Option<&QNet>) {
        self.actor = actor.clone();
        if let Some(c) = critic {
            self.critic = c.clone();
        }
        self.roll.clear();
    }

    /// Flies one training episode on `env` (path `path`).
    pub fn run_episode(
        &mut self,
        env: &mut Env<'_>,
        path: usize,
        on_episode: &dyn Fn(&EpisodeLog),
    ) {
        self.run_task(&mut EnvTask::new(env), path, on_episode);
    }

    /// Flies one training episode of `task`, learning after every full rollout.
    pub fn run_task(&mut self, task: &mut dyn Task, path: usize, on_episode: &dyn Fn(&EpisodeLog)) {
        task.begin(self.episode_offset + self.episode as u64);
        self.ep_updates = (0.0, 0.0, 0);
        let (mut ret, mut ent_sum, mut steps) = (0.0f64, 0.0f64, 0usize);
        let mut p = [0.0f32; N_ACTIONS];
        loop {
            // 1. Act: sample the actor's policy; the critic values the state.
            let s = task.state().to_vec();
            let h = softmax(self.actor.forward(&s, 1, &mut self.ws_a), &mut p);
            let action = sample(&p, self.rng.random::<f32>());
            let value = self.critic.forward(&s, 1, &mut self.ws_c)[0];
            let (reward, done) = task.act(action);
            ret += reward as f64;
            ent_sum += h as f64;
            steps += 1;
            self.step += 1;
            let r = if self.pg.normalize_reward {
                self.scale.scale(reward, self.h.gamma, done)
            } else {
                reward
            };
            let roll = &mut self.roll;
            roll.s.extend_from_slice(&s);
            roll.a.push(action);
            roll.logp.push(p[action].max(1e-30).ln());
            roll.v.push(value);
            roll.r.push(r);
            roll.done.push(done);
            // 2. Learn when the rollout is full.
            if self.roll.len() >= self.pg.n_steps {
                let last = if done {
                    0.0
                } else {
                    let s2 = task.state().to_vec();
                    self.critic.forward(&s2, 1, &mut self.ws_c)[0]
                };
                self.update(last);
            }
            if done {
                break;
            }
        }
        let (handovers, outage_pct) = task.handovers_and_outage();
        let (vl, kl, n) = self.ep_updates;
        let mean = |x: f64| if n > 0 { x / n as f64 } else { f64::NAN };
        let log = EpisodeLog {
            path,
            episode: self.episode,
            reward: ret,
            handovers,
            outage_pct,
            epsilon: f32::NAN,
            td_loss: f64::NAN,
            entropy: ent_sum / steps.max(1) as f64,
            value_loss: mean(vl),
            approx_kl: mean(kl),
        };
        on_episode(&log);
        self.curve.push(log);
        self.episode += 1;
    }

    /// Learns from the full rollout (GAE, then `n_epochs` of minibatch steps) and clears it.
    fn update(&mut self, last_value: f32) {
        let (pg, h) = (&self.pg, &self.h);
        let n = self.roll.len();
        let dim = self.roll.s.len() / n.max(1);
        let (adv, ret) = gae(
            &self.roll.r,
            &self.roll.v,
            &self.roll.done,
            last_value,
            h.gamma,
            pg.gae_lambda,
        );
        let ent_coef = pg.ent_coef_at(self.step as f32 / self.total_steps as f32);
        let mut idx: Vec<usize> = (0..n).collect();
        let (mut xb, mut ab, mut lb, mut advb, mut rb) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let mut dv = Vec::new();
        for _ in 0..pg.n_epochs {
            // Fisher-Yates on the run's stream.
            for i in (1..n).rev() {
                idx.swap(i, self.rng.random_range(0..=i));
            }
            for chunk in idx.chunks(pg.minibatch.max(1)) {
                let b = chunk.len();
                xb.clear();
                ab.clear();
                lb.clear();
                advb.clear();
                rb.clear();
                for &i in chunk {
                    xb.extend_from_slice(&self.roll.s[i * dim..(i + 1) * dim]);
                    ab.push(self.roll.a[i]);
                    lb.push(self.roll.logp[i]);
                    advb.push(adv[i]);
                    rb.push(ret[i]);
                }
                if pg.normalize_advantage && b > 1 {
                    normalise(&mut advb);
                }
                // Actor: the policy loss's gradient through the network.
                let logits = self.actor.forward(&xb, b, &mut self.ws_a).to_vec();
                let (_, _, kl) = policy_loss(
                    &logits,
                    &ab,
                    &lb,
                    &advb,
                    pg.clip_range,
                    ent_coef,
                    &mut self.d_logits,
                );
                self.actor
                    .backward(&xb, b, &self.d_logits, &mut self.ws_a, &mut self.g_a);
                // Critic: vf_coef mean((V - R)^2).
                let v = self.critic.forward(&xb, b, &mut self.ws_c);
                dv.clear();
                let mut vloss = 0.0f32;
                for (&vj, &rj) in v.iter().zip(&rb) {
                    let e = vj - rj;
                    vloss += e * e;
                    dv.push(pg.vf_coef * 2.0 * e / b as f32);
                }
                vloss /= b as f32;
                self.critic
                    .backward(&xb, b, &dv, &mut self.ws_c, &mut self.g_c);
                // One global gradient norm over both networks (SB3 clips the policy object's
                // parameters together).
                let (na, nc) = (self.g_a.norm(self.frozen), self.g_c.norm(0));
                let norm = (na * na + nc * nc).sqrt();
                if norm > h.max_grad_norm {
                    self.g_a.scale(h.max_grad_norm / norm);
                    self.g_c.scale(h.max_grad_norm / norm);
                }
                self.adam_actor
                    .step(&mut self.actor, &self.g_a, self.frozen);
                self.adam_critic.step(&mut self.critic, &self.g_c, 0);
                // KL of the policy before this step to the rollout's (SB3's estimator); with a
                // single pass (A2C) it is 0 by construction, so measure it after the step.
                let kl = if pg.n_epochs == 1 {
                    let new = self.actor.forward(&xb, b, &mut self.ws_a).to_vec();
                    policy_loss(&new, &ab, &lb, &advb, None, 0.0, &mut self.d_logits).2
                } else {
                    kl
                };
                self.ep_updates.0 += vloss as f64;
                self.ep_updates.1 += kl as f64;
                self.ep_updates.2 += 1;
            }
        }
        self.roll.clear();
    }

    /// The actor, the critic and the curve.
    pub fn finish(self) -> (QNet, QNet, Vec<EpisodeLog>) {
        (self.actor, self.critic, self.curve)
    }
}

/// The action at the cumulative probability `u` in `[0, 1)`.
fn sample(p: &[f32], u: f32) -> usize {
    let mut c = 0.0;
    for (k, &pk) in p.iter().enumerate() {
        c += pk;
        if u < c {
            return k;
        }
    }
    p.len() - 1
}

/// `(x - mean) / (std + 1e-8)` with the unbiased standard deviation (PyTorch's `std()`, as SB3).
fn normalise(x: &mut [f32]) {
    let n = x.len() as f32;
    let mean = x.iter().sum::<f32>() / n;
    let var = x.iter().map(|v| (v - mean) * (v - mean)).sum::<f32>() / (n - 1.0).max(1.0);
    let sd = var.sqrt() + 1e-8;
    x.iter_mut().for_each(|v| *v = (*v - mean) / sd);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learn::trainer::Algo;

    /// The two-state chain: in state 0, action 1 ("hand over") costs 1 and moves to state 1,
    /// anything else stays for 0; state 1 pays +1 a step whatever is done. Twenty steps. The
    /// optimum pays the cost at once: return 18; never moving returns 0. It is the paper's
    /// dilemma in miniature: a short-term penalty for a long-term gain.
    struct Chain {
        state: [f32; 2],
        t: usize,
        moved: u32,
    }

    impl Task for Chain {
        fn begin(&mut self, _episode: u64) {
            self.state = [1.0, 0.0];
            self.t = 0;
            self.moved = 0;
        }
        fn state(&self) -> &[f32] {
            &self.state
        }
        fn act(&mut self, action: usize) -> (f32, bool) {
            self.t += 1;
            let r = if self.state[1] > 0.5 {
                1.0
            } else if action == 1 {
                self.state = [0.0, 1.0];
                self.moved += 1;
                -1.0
            } else {
                0.0
            };
            (r, self.t >= 20)
        }
        fn handovers_and_outage(&self) -> (u32, f64) {
            (self.moved, 0.0)
        }
    }

    fn chain() -> Chain {
        Chain {
            state: [1.0, 0.0],
            t: 0,
            moved: 0,
        }
    }

    fn tiny(algo: Algo) -> Hyper {
        let mut h = Hyper::defaults(algo);
        h.hidden = vec![16];
        h.observation = crate::policy::observation::Layout::Paper;
        if let Some(pg) = h.pg.as_mut() {
            pg.n_steps = pg.n_steps.min(64);
            pg.minibatch = pg.minibatch.min(16);
        }
        h
    }

    /// Trains `h` on the chain for `episodes` and returns the actor's logits in state 0.
    fn learn_chain(h: &Hyper, episodes: usize) -> (Vec<f32>, Vec<EpisodeLog>) {
        let spec = RunSpec {
            init: None,
            init_critic: None,
            frozen: 0,
            episode_offset: 0,
            stream: 0,
        };
        // The chain's two features replace the observation (the sizes come from `hidden`).
        let mut h = h.clone();
        h.observation = crate::policy::observation::Layout::Paper;
        let mut t = PgTrainer::new(&h, &spec, episodes * 20);
        t.actor = QNet::new(&[2, 16, N_ACTIONS], &mut stream(Purpose::Other, &[1]));
        if let Some(l) = t.actor.layers.last_mut() {
            l.w.iter_mut().for_each(|w| *w *= 0.01);
        }
        t.critic = QNet::new(&[2, 16, 1], &mut stream(Purpose::Other, &[2]));
        t.adam_actor = Adam::new(&t.actor, h.lr).with_eps(1e-5);
        t.adam_critic = Adam::new(&t.critic, h.lr).with_eps(1e-5);
        let mut c = chain();
        for _ in 0..episodes {
            t.run_task(&mut c, 0, &|_| {});
        }
        let logits = t
            .actor
            .forward(&[1.0, 0.0], 1, &mut Workspace::default())
            .to_vec();
        (logits, t.curve)
    }

    #[test]
    fn ppo_learns_to_pay_the_handover_cost_for_the_long_term_gain() {
        let (logits, curve) = learn_chain(&tiny(Algo::Ppo), 300);
        assert_eq!(crate::policy::observation::argmax(&logits), 1, "{logits:?}");
        let last: f64 = curve[280..].iter().map(|l| l.reward).sum::<f64>() / 20.0;
        assert!(last > 15.0, "late mean return {last}, optimum 18");
    }

    #[test]
    fn a2c_learns_to_pay_the_handover_cost_for_the_long_term_gain() {
        let (logits, curve) = learn_chain(&tiny(Algo::A2c), 300);
        assert_eq!(crate::policy::observation::argmax(&logits), 1, "{logits:?}");
        let last: f64 = curve[280..].iter().map(|l| l.reward).sum::<f64>() / 20.0;
        assert!(last > 15.0, "late mean return {last}, optimum 18");
    }

    #[test]
    fn the_same_seed_gives_the_same_policy_and_another_seed_another() {
        let h = tiny(Algo::Ppo);
        let (a, ca) = learn_chain(&h, 30);
        let (b, cb) = learn_chain(&h, 30);
        assert_eq!(a, b);
        assert_eq!(
            ca.iter().map(|l| l.reward).collect::<Vec<_>>(),
            cb.iter().map(|l| l.reward).collect::<Vec<_>>()
        );
        let mut h2 = h.clone();
        h2.seed = 9;
        let (c, _) = learn_chain(&h2, 30);
        assert_ne!(a, c);
    }

    /// Finite differences of [`policy_loss`] against its analytic gradient, clipped and not,
    /// with an entropy bonus, including rows whose ratio is outside the clip range.
    #[test]
    fn the_policy_loss_gradient_matches_finite_differences() {
        let mut rng = stream(Purpose::Other, &[5]);
        let b = 6;
        let logits: Vec<f32> = (0..b * N_ACTIONS)
            .map(|_| rng.random_range(-2.0..2.0))
            .collect();
        let a: Vec<usize> = (0..b).map(|j| j % N_ACTIONS).collect();
        // Old log-probabilities far from the current ones on some rows (clipped there).
        let logp_old: Vec<f32> = (0..b).map(|j| -1.1 + 0.4 * (j as f32 - 2.5)).collect();
        let adv: Vec<f32> = (0..b)
            .map(|j| if j % 2 == 0 { 1.3 } else { -0.7 })
            .collect();
        for clip in [Some(0.2), None] {
            let mut d = Vec::new();
            policy_loss(&logits, &a, &logp_old, &adv, clip, 0.05, &mut d);
            for i in 0..logits.len() {
                let f = |delta: f64| {
                    let mut z: Vec<f64> = logits.iter().map(|&v| v as f64).collect();
                    z[i] += delta;
                    let z32: Vec<f32> = z.iter().map(|&v| v as f32).collect();
                    let mut scratch = Vec::new();
                    policy_loss(&z32, &a, &logp_old, &adv, clip, 0.05, &mut scratch).0 as f64
                };
                let eps = 1e-3;
                let num = (f(eps) - f(-eps)) / (2.0 * eps);
                assert!(
                    (num - d[i] as f64).abs() < 2e-3,
                    "clip {clip:?} logit {i}: numeric {num} analytic {}",
                    d[i]
                );
            }
        }
    }

    #[test]
    fn gae_with_lambda_one_is_the_discounted_return_and_stops_at_episode_ends() {
        let r = [1.0, 1.0, 1.0, 5.0];
        let v = [0.0; 4];
        let (adv, ret) = gae(&r, &v, &[false, true, false, false], 10.0, 0.5, 1.0);
        // Episode 1: steps 0-1; episode 2: steps 2-3, cut and bootstrapped from 10.
        assert_eq!(ret[1], 1.0);
        assert_eq!(ret[0], 1.0 + 0.5);
        assert_eq!(ret[3], 5.0 + 0.5 * 10.0);
        assert_eq!(ret[2], 1.0 + 0.5 * 10.0);
        assert_eq!(adv, ret);
    }

    #[test]
    fn the_entropy_schedule_runs_from_start_to_end() {
        let pg = PgHyper::ppo().tuned();
        assert_eq!(pg.ent_coef_at(0.0), 0.05);
        assert!((pg.ent_coef_at(1.0) - 0.005).abs() < 1e-7);
        assert!((pg.ent_coef_at(0.5) - 0.0275).abs() < 1e-6);
        assert_eq!(PgHyper::a2c().ent_coef_at(0.7), 0.0);
    }
}
