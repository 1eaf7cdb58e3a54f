//! The transfer-learning pipeline (paper Algorithm "Centralised Weight Averaging and Transfer
//! Learning"), one function per phase, in the order [`run`] calls them:
//!
//! 1. **individual** ([`individual_and_average`]): one model per training path, trained in
//!    parallel (rayon over paths), all from the same initial weights;
//! 2. **averaging rounds** (same function): the global model is their element-wise mean, taken
//!    once at the end (the paper) or every `sync_every` episodes and handed back to every path
//!    (multi-round FedAvg); with **selection** (`select_every`), the average that acts best on
//!    validation flights of the training paths is kept;
//! 3. **fine-tune** ([`fine_tune`]): the global model trained further on the held-out paths
//!    with the lower layers frozen and a reduced learning rate ([`FineTune`], every value
//!    recorded with the model); with selection, the checkpoint best on validation flights of
//!    the fine-tuning paths is kept;
//! 4. **similarity**: cosine similarity and Euclidean distance between each individual model
//!    and the global model, before and after fine-tuning (paper Fig. "Transfer Learning
//!    Effectiveness Analysis").
//!
//! Every flight the trainer draws uses episode indices from [`TRAIN_EPISODE_OFFSET`] on, so no
//! training flight is an evaluation flight (the evaluator's episodes are 0..N).

use rayon::prelude::*;
use serde::Serialize;

use super::averaging::{average, cosine_similarity, euclidean_distance};
use super::env::{Env, RewardConfig, RewardKind};
use super::learner::Learner;
use super::qnet::QNet;
use super::trainer::{EpisodeLog, Hyper, RunSpec, greedy_cost};
use crate::flight;
use crate::radio::Channel;
use crate::scenario::Scenario;
use crate::sim::PreparedPath;

/// Training flights use episode indices from here on.
pub const TRAIN_EPISODE_OFFSET: u64 = 1_000_000;
/// Fine-tuning flights use episode indices from here on.
pub const FINE_TUNE_EPISODE_OFFSET: u64 = 2_000_000;
/// First episode index of the validation flights checkpoint selection scores on (never a
/// training or an evaluation flight).
pub const VALIDATION_EPISODE_OFFSET: u64 = 3_000_000;
/// Validation flights per path and checkpoint.
pub const VALIDATION_FLIGHTS: u64 = 2;

/// What to train.
#[derive(Debug, Clone)]
pub struct TrainOptions {
    /// The scenario.
    pub scenario: Scenario,
    /// Hyperparameters (algorithm, episodes per path, seed, ...).
    pub hyper: Hyper,
    /// Training paths (paper: 0-7).
    pub paths: Vec<usize>,
    /// Fine-tuning on the held-out paths.
    pub fine_tune: FineTune,
    /// The reward's handover penalty.
    pub reward: RewardKind,
    /// First world the agents train in.
    pub world_seed: u64,
    /// Worlds trained in: `world_seed`, `world_seed + 1`, ... (at least 1). Each path's agent
    /// flies episode `e` in world `e mod worlds`, so more worlds cost no more episodes; checkpoint
    /// selection scores every world, fine-tuning uses the first.
    pub worlds: usize,
    /// Flight-plan generator seed.
    pub flight_seed: u64,
    /// Per-flight seed of the training flights.
    pub seed: u64,
    /// Average the individual models every this many episodes and restart each from the
    /// average (multi-round FedAvg); 0 averages once at the end (the paper's single round).
    pub sync_every: usize,
    /// Checkpoint selection: every this many episodes (a multiple of `sync_every`), score the
    /// averaged model greedily on validation flights of the *training* paths and keep the best
    /// as the global model; while fine-tuning, score on validation flights of the fine-tuning
    /// paths. 0: off (the last model is kept).
    pub select_every: usize,
    /// Familiarity levels of map training (`--observation map`): before each episode the map
    /// holds `K` earlier flights of the path, `K` drawn uniformly from this list per episode
    /// (repeat a level to weight it up), the same for checkpoint selection's flights.
    pub familiarity: Vec<usize>,
}

/// The default familiarity levels of map training: never flown, once, twice, five times.
pub const DEFAULT_FAMILIARITY: [usize; 4] = [0, 1, 2, 5];

/// Fine-tuning (paper Algorithm "Transfer Learning Adaptation"): the global model trained
/// further on held-out paths. Every value here is saved in the training summary
/// (`<algo>-train.json`, `fine_tune_settings`), and the run's resulting hyperparameters
/// ([`FineTune::hyper`]) in the fine-tuned model's ONNX metadata.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FineTune {
    /// Held-out paths to fine-tune on (paper: two unseen paths; ours 8, 9); empty: none.
    pub paths: Vec<usize>,
    /// Episodes in all, cycling through `paths` (ours: 100).
    pub episodes: usize,
    /// Learning-rate factor (paper: "a reduced learning rate"; ours: 0.1).
    pub lr_factor: f32,
    /// Layers `0..frozen` fixed (paper: "lower-layer parameters"; ours: 2, the first two hidden
    /// layers).
    pub frozen: usize,
    /// Initial exploration rate: the model starts trained, so it explores little (ours: 0.1).
    pub eps_start: f32,
    /// Warm-up cap in minibatches: learning starts after at most `warmup_batches x batch`
    /// steps, not the fresh run's `learning_starts` (ours: 4).
    pub warmup_batches: usize,
    /// The run's random stream (individual runs use their path index; ours: 1000).
    pub stream: u64,
}

impl FineTune {
    /// Our defaults on `paths` for `episodes` episodes.
    pub fn new(paths: Vec<usize>, episodes: usize) -> Self {
        FineTune {
            paths,
            episodes,
            lr_factor: 0.1,
            frozen: 2,
            eps_start: 0.1,
            warmup_batches: 4,
            stream: 1000,
        }
    }

    /// No fine-tuning.
    pub fn none() -> Self {
        Self::new(Vec::new(), 0)
    }

    /// The hyperparameters of the fine-tuning run, from the individual runs' `base`.
    pub fn hyper(&self, base: &Hyper) -> Hyper {
        let mut h = base.clone();
        h.episodes = self.episodes;
        h.lr *= self.lr_factor;
        h.eps_start = self.eps_start;
        h.learning_starts = h.learning_starts.min(h.batch * self.warmup_batches);
        h
    }
}

/// One scored checkpoint.
#[derive(Debug, Clone, Serialize)]
pub struct Checkpoint {
    /// `global` or `finetune`.
    pub phase: &'static str,
    /// Episodes per path (global) or fine-tuning episodes in all so far.
    pub episode: usize,
    /// Mean greedy episode cost over the validation flights.
    pub cost: f64,
    /// Whether this checkpoint was kept.
    pub kept: bool,
}

/// Similarity of one individual model to the global model.
#[derive(Debug, Clone, Serialize)]
pub struct Similarity {
    /// The individual model's path.
    pub path: usize,
    /// Cosine similarity to the global model before fine-tuning.
    pub cosine_before: f64,
    /// Cosine similarity to the fine-tuned model.
    pub cosine_after: Option<f64>,
    /// Euclidean distance to the global model before fine-tuning.
    pub euclidean_before: f64,
    /// Euclidean distance to the fine-tuned model.
    pub euclidean_after: Option<f64>,
}

/// What the pipeline produced.
#[derive(Debug, Clone)]
pub struct TrainOutput {
    /// Individual models and their curves, in `paths` order.
    pub individual: Vec<(usize, QNet, Vec<EpisodeLog>)>,
    /// The averaged global model.
    pub global: QNet,
    /// The fine-tuned global model and its curve.
    pub finetuned: Option<(QNet, Vec<EpisodeLog>)>,
    /// The hyperparameters of the fine-tuning run (saved with the fine-tuned model).
    pub fine_tune_hyper: Option<Hyper>,
    /// Similarities (paper Fig. "Transfer Learning Effectiveness Analysis").
    pub similarity: Vec<Similarity>,
    /// Wall time of each phase, seconds: individual, fine-tune.
    pub wall_s: (f64, f64),
    /// Checkpoints scored by selection (empty when off).
    pub checkpoints: Vec<Checkpoint>,
}

/// The radio map (for `map-planner`, `evaluate --radio-map`) from the reports of `flights` mapping
/// flights per training path: their first training flights, so map and agents learn from the
/// same data ([`crate::sim::mapping`]).
pub fn build_radio_map(o: &TrainOptions, flights: usize) -> crate::radio::map::RadioMap {
    let plans = flight::generate(&o.scenario, o.flight_seed);
    let channel = Channel::new(&o.scenario, o.world_seed);
    let mut map = crate::radio::map::RadioMap::new(
        o.scenario.map.clone(),
        channel.n_cells(),
        o.scenario.network_hash(),
    );
    for &p in o.paths.iter().filter(|&&p| p < plans.len()) {
        let prep = PreparedPath::new(&channel, &plans[p], o.scenario.uav.step_s);
        crate::sim::mapping::map_flights(
            &mut map,
            &channel,
            &prep,
            o.seed,
            TRAIN_EPISODE_OFFSET,
            flights,
            o.scenario.radio.l3_filter_k,
        );
    }
    map
}

/// The run of the individual model of path `id`: fresh common initialisation, its own stream.
fn individual_spec(id: usize) -> RunSpec {
    RunSpec {
        init: None,
        init_critic: None,
        frozen: 0,
        episode_offset: TRAIN_EPISODE_OFFSET,
        stream: id as u64,
    }
}

/// What every phase shares: the worlds, the prepared paths, the reward, the options.
struct Setup<'a> {
    o: &'a TrainOptions,
    /// One channel per training world (the first is `world_seed`'s).
    channels: Vec<Channel>,
    /// The training paths, per world (`train_paths[w][i]` flies `o.paths[i]` in world `w`).
    train_paths: Vec<Vec<PreparedPath>>,
    /// The fine-tuning paths, in the first world.
    tune_paths: Vec<PreparedPath>,
    reward: RewardConfig,
}

impl Setup<'_> {
    /// A training environment on `p`, prepared in world `w`.
    fn env<'e>(&'e self, w: usize, p: &'e PreparedPath) -> Env<'e> {
        let s = &self.o.scenario;
        Env::new(
            &self.channels[w],
            p,
            s.handover_params(),
            self.reward,
            self.o.hyper.normalisation(s),
            self.o.seed,
            (self.o.hyper.observation == crate::policy::observation::Layout::Map).then(|| {
                super::env::MapTraining {
                    config: s.map.clone(),
                    network_hash: s.network_hash(),
                    levels: self.o.familiarity.clone(),
                }
            }),
        )
    }

    /// One environment per path of `paths`, prepared in world `w`.
    fn envs<'e>(&'e self, w: usize, paths: &'e [PreparedPath]) -> Vec<Env<'e>> {
        paths.iter().map(|p| self.env(w, p)).collect()
    }

    /// One environment per training path and world (what checkpoint selection scores).
    fn train_envs(&self) -> Vec<Env<'_>> {
        (0..self.train_paths.len())
            .flat_map(|w| self.envs(w, &self.train_paths[w]))
            .collect()
    }
}

/// Greedy mean cost of `net` over the validation flights of `envs` (what checkpoint selection
/// compares; the flights are never training or evaluation flights).
fn validation_cost(net: &QNet, envs: &mut [Env<'_>]) -> f64 {
    let costs: Vec<f64> = envs
        .par_iter_mut()
        .map(|e| {
            (0..VALIDATION_FLIGHTS)
                .map(|k| greedy_cost(net, e, VALIDATION_EPISODE_OFFSET + k))
                .sum::<f64>()
        })
        .collect();
    costs.iter().sum::<f64>() / (envs.len().max(1) as u64 * VALIDATION_FLIGHTS) as f64
}

/// The checkpoints of one phase and the best so far (lowest validation cost; ties keep the
/// earlier).
struct Selection {
    phase: &'static str,
    best: Option<(f64, QNet)>,
}

impl Selection {
    fn new(phase: &'static str) -> Self {
        Selection { phase, best: None }
    }

    /// Records `net`'s validation `cost` at `episode`, keeping it if it is the best so far.
    fn offer(&mut self, net: &QNet, cost: f64, episode: usize, log: &mut Vec<Checkpoint>) {
        let kept = self.best.as_ref().is_none_or(|(c, _)| cost < *c);
        if kept {
            self.best = Some((cost, net.clone()));
            log.iter_mut()
                .filter(|c| c.phase == self.phase)
                .for_each(|c| c.kept = false);
        }
        log.push(Checkpoint {
            phase: self.phase,
            episode,
            cost,
            kept,
        });
    }
}

/// Phases 1 and 2, individual models and averaging rounds: every path trains `sync_every`
/// episodes (all of them when 0, the paper's single round) from the current average, then the
/// average is taken and handed back to all. With selection on, the average is scored every
/// `select_every` episodes and the best one is the global model; otherwise the last average is.
/// Returns the individual models with their curves, the global model and (PPO, A2C) the
/// averaged critic, the last round's: selection scores the actor only.
#[allow(clippy::type_complexity)]
fn individual_and_average(
    st: &Setup<'_>,
    on_episode: &(dyn Fn(&EpisodeLog) + Sync),
    checkpoints: &mut Vec<Checkpoint>,
) -> anyhow::Result<(Vec<(usize, QNet, Vec<EpisodeLog>)>, QNet, Option<QNet>)> {
    let o = st.o;
    let episodes = o.hyper.episodes;
    let round = if o.sync_every == 0 {
        episodes.max(1)
    } else {
        o.sync_every
    };
    // Per training path: its trainer and one environment per world.
    let mut runs: Vec<(usize, Learner, Vec<Env<'_>>)> = (0..o.paths.len())
        .map(|i| {
            let p = &st.train_paths[0][i];
            let total = episodes * p.positions.len().saturating_sub(1);
            let envs = (0..st.train_paths.len())
                .map(|w| st.env(w, &st.train_paths[w][i]))
                .collect();
            (
                p.id,
                Learner::new(&o.hyper, &individual_spec(p.id), total),
                envs,
            )
        })
        .collect();
    let mut val = if o.select_every > 0 {
        st.train_envs()
    } else {
        Vec::new()
    };
    let mut selection = Selection::new("global");
    let average_of = |runs: &[(usize, Learner, Vec<Env<'_>>)]| {
        let models: Vec<QNet> = runs.iter().map(|(_, t, _)| t.online().clone()).collect();
        average(&models).ok_or_else(|| anyhow::anyhow!("individual models differ in shape"))
    };
    // PPO/A2C: the critics are averaged beside the actors (none for DQN/DDQN).
    let critic_average = |runs: &[(usize, Learner, Vec<Env<'_>>)]| {
        let critics: Vec<QNet> = runs
            .iter()
            .filter_map(|(_, t, _)| t.critic().cloned())
            .collect();
        average(&critics)
    };
    let mut done = 0;
    while done < episodes {
        let n = round.min(episodes - done);
        runs.par_iter_mut().for_each(|(id, t, envs)| {
            for i in 0..n {
                let w = (done + i) % envs.len();
                t.run_episode(&mut envs[w], *id, on_episode);
            }
        });
        done += n;
        let due = o.select_every > 0 && (done % o.select_every == 0 || done == episodes);
        if done < episodes || due {
            let avg = average_of(&runs)?;
            if due {
                selection.offer(&avg, validation_cost(&avg, &mut val), done, checkpoints);
            }
            if done < episodes {
                let critic = critic_average(&runs);
                for (_, t, _) in &mut runs {
                    t.set_weights(&avg, critic.as_ref());
                }
            }
        }
    }
    let global = match selection.best {
        Some((_, net)) => net,
        None => average_of(&runs)?,
    };
    let global_critic = critic_average(&runs);
    let individual = runs
        .into_iter()
        .map(|(id, t, _)| {
            let (net, _, curve) = t.finish();
            (id, net, curve)
        })
        .collect();
    Ok((individual, global, global_critic))
}

/// Phase 3, fine-tuning: `global` trained further on the held-out paths (cycling through
/// them) with [`FineTune`]'s hyperparameters. With selection on, the online model is scored
/// every `select_every` episodes on validation flights of the fine-tuning paths (the global
/// model itself is checkpoint 0) and the best is kept; otherwise the last is.
fn fine_tune(
    st: &Setup<'_>,
    global: &QNet,
    global_critic: Option<&QNet>,
    on_episode: &(dyn Fn(&EpisodeLog) + Sync),
    checkpoints: &mut Vec<Checkpoint>,
) -> Option<(QNet, Vec<EpisodeLog>)> {
    let o = st.o;
    let ft = &o.fine_tune;
    if st.tune_paths.is_empty() || ft.episodes == 0 {
        return None;
    }
    let h = ft.hyper(&o.hyper);
    let spec = RunSpec {
        init: Some(global.clone()),
        init_critic: global_critic.cloned(),
        frozen: ft.frozen,
        episode_offset: FINE_TUNE_EPISODE_OFFSET,
        stream: ft.stream,
    };
    let mut envs = st.envs(0, &st.tune_paths);
    let total_steps: usize = (0..h.episodes)
        .map(|e| envs[e % envs.len()].steps().saturating_sub(1))
        .sum();
    let mut t = Learner::new(&h, &spec, total_steps);
    let mut val = if o.select_every > 0 {
        st.envs(0, &st.tune_paths)
    } else {
        Vec::new()
    };
    let mut selection = Selection::new("finetune");
    if o.select_every > 0 {
        selection.offer(global, validation_cost(global, &mut val), 0, checkpoints);
    }
    for e in 0..h.episodes {
        let which = e % envs.len();
        t.run_episode(&mut envs[which], ft.paths[which], on_episode);
        if o.select_every > 0 && ((e + 1) % o.select_every == 0 || e + 1 == h.episodes) {
            let cost = validation_cost(t.online(), &mut val);
            selection.offer(t.online(), cost, e + 1, checkpoints);
        }
    }
    let (last, _, curve) = t.finish();
    Some((selection.best.map_or(last, |(_, net)| net), curve))
}

/// Runs the pipeline, phase by phase; `on_episode` is called after every training episode of
/// every run.
pub fn run(
    o: &TrainOptions,
    on_episode: &(dyn Fn(&EpisodeLog) + Sync),
) -> anyhow::Result<TrainOutput> {
    anyhow::ensure!(!o.paths.is_empty(), "--paths: nothing to train on");
    if let Some(p) = o.paths.iter().find(|p| o.fine_tune.paths.contains(p)) {
        anyhow::bail!("path {p} is both a training and a fine-tuning (held-out) path");
    }
    anyhow::ensure!(
        o.select_every == 0 || (o.sync_every > 0 && o.select_every % o.sync_every == 0),
        "--select-every needs --sync-every and must be a multiple of it"
    );
    let plans = flight::generate(&o.scenario, o.flight_seed);
    for &p in o.paths.iter().chain(&o.fine_tune.paths) {
        anyhow::ensure!(
            p < plans.len(),
            "path {p} does not exist (paths are 0..{})",
            plans.len() - 1
        );
    }
    anyhow::ensure!(o.worlds >= 1, "--worlds: at least one world");
    let channels: Vec<Channel> = (0..o.worlds as u64)
        .map(|w| Channel::new(&o.scenario, o.world_seed + w))
        .collect();
    let step_s = o.scenario.uav.step_s;
    let prepare = |channel: &Channel, ids: &[usize]| -> Vec<PreparedPath> {
        ids.par_iter()
            .map(|&p| PreparedPath::new(channel, &plans[p], step_s))
            .collect()
    };
    let train_paths = channels.iter().map(|c| prepare(c, &o.paths)).collect();
    let tune_paths = prepare(&channels[0], &o.fine_tune.paths);
    let st = Setup {
        o,
        reward: RewardConfig::from_scenario(&o.scenario, o.reward),
        channels,
        train_paths,
        tune_paths,
    };
    let mut checkpoints = Vec::new();

    let t0 = std::time::Instant::now();
    let (individual, global, critic) = individual_and_average(&st, on_episode, &mut checkpoints)?;
    let wall_individual = t0.elapsed().as_secs_f64();

    let t1 = std::time::Instant::now();
    let finetuned = fine_tune(&st, &global, critic.as_ref(), on_episode, &mut checkpoints);
    let wall_tune = t1.elapsed().as_secs_f64();

    // Phase 4, similarity of each individual model to the global and the fine-tuned model.
    let similarity = individual
        .iter()
        .map(|(p, m, _)| Similarity {
            path: *p,
            cosine_before: cosine_similarity(m, &global),
            cosine_after: finetuned.as_ref().map(|(f, _)| cosine_similarity(m, f)),
            euclidean_before: euclidean_distance(m, &global),
            euclidean_after: finetuned.as_ref().map(|(f, _)| euclidean_distance(m, f)),
        })
        .collect();
    Ok(TrainOutput {
        fine_tune_hyper: finetuned.as_ref().map(|_| o.fine_tune.hyper(&o.hyper)),
        individual,
        global,
        finetuned,
        similarity,
        checkpoints,
        wall_s: (wall_individual, wall_tune),
    })
}
