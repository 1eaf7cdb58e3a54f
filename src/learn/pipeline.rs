//! The transfer-learning pipeline (paper Algorithm "Centralised Weight Averaging and Transfer
//! Learning"), in the order it runs:
//!
//! 1. **individual**: one model per training path, trained in parallel (rayon over paths), all
//!    from the same initial weights;
//! 2. **average**: the global model is their element-wise mean;
//! 3. **fine-tune**: the global model trained further on the held-out paths with the lower
//!    `frozen` layers fixed (default: the first two hidden layers) and a reduced learning rate;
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
use super::qnet::QNet;
use super::trainer::{EpisodeLog, Hyper, RunSpec, Trainer, greedy_cost, train};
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
    /// Held-out paths to fine-tune on (8, 9); empty: no fine-tuning.
    pub fine_tune: Vec<usize>,
    /// Fine-tuning episodes in all (cycling through `fine_tune`).
    pub fine_tune_episodes: usize,
    /// Learning-rate factor of fine-tuning (paper: "reduced").
    pub fine_tune_lr_factor: f32,
    /// Layers frozen during fine-tuning.
    pub frozen: usize,
    /// The reward's handover penalty.
    pub reward: RewardKind,
    /// World the agents train in.
    pub world_seed: u64,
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
    /// Similarities (paper Fig. "Transfer Learning Effectiveness Analysis").
    pub similarity: Vec<Similarity>,
    /// Wall time of each phase, seconds: individual, fine-tune.
    pub wall_s: (f64, f64),
    /// Checkpoints scored by selection (empty when off).
    pub checkpoints: Vec<Checkpoint>,
}

/// The radio map (for `rem-planner`) from the reports of `flights` training flights per
/// training path: the first flights the agents train on, so both learn from the same data.
pub fn build_radio_map(o: &TrainOptions, flights: usize) -> crate::policy::rem_planner::RadioMap {
    let plans = flight::generate(&o.scenario, o.flight_seed);
    let channel = Channel::new(&o.scenario, o.world_seed);
    let mut b = crate::policy::rem_planner::RadioMapBuilder::new(10.0, channel.n_cells());
    for &p in o.paths.iter().filter(|&&p| p < plans.len()) {
        let prep = PreparedPath::new(&channel, &plans[p], o.scenario.uav.step_s);
        for e in 0..flights as u64 {
            let real = prep.realise(&channel, o.seed, TRAIN_EPISODE_OFFSET + e, 0);
            b.add_flight(&prep.positions, &real.reported_sinr_db, &prep.predicted);
        }
    }
    b.finish(o.scenario.network_hash())
}

/// The run of the individual model of path `id`: fresh common initialisation, its own stream.
fn individual_spec(id: usize) -> RunSpec {
    RunSpec {
        init: None,
        frozen: 0,
        episode_offset: TRAIN_EPISODE_OFFSET,
        stream: id as u64,
    }
}

/// Runs the pipeline; `on_episode` is called after every training episode of every run.
pub fn run(
    o: &TrainOptions,
    on_episode: &(dyn Fn(&EpisodeLog) + Sync),
) -> anyhow::Result<TrainOutput> {
    anyhow::ensure!(!o.paths.is_empty(), "--paths: nothing to train on");
    if let Some(p) = o.paths.iter().find(|p| o.fine_tune.contains(p)) {
        anyhow::bail!("path {p} is both a training and a fine-tuning (held-out) path");
    }
    let plans = flight::generate(&o.scenario, o.flight_seed);
    for &p in o.paths.iter().chain(&o.fine_tune) {
        anyhow::ensure!(
            p < plans.len(),
            "path {p} does not exist (paths are 0..{})",
            plans.len() - 1
        );
    }
    let channel = Channel::new(&o.scenario, o.world_seed);
    let step_s = o.scenario.uav.step_s;
    let prepare = |ids: &[usize]| -> Vec<PreparedPath> {
        ids.par_iter()
            .map(|&p| PreparedPath::new(&channel, &plans[p], step_s))
            .collect()
    };
    let train_paths = prepare(&o.paths);
    let tune_paths = prepare(&o.fine_tune);
    let reward = RewardConfig::from_scenario(&o.scenario, o.reward);
    fn env<'a>(
        c: &'a Channel,
        p: &'a PreparedPath,
        o: &TrainOptions,
        reward: RewardConfig,
    ) -> Env<'a> {
        let s = &o.scenario;
        Env::new(
            c,
            p,
            s.handover_params(),
            reward,
            o.hyper.normalisation(s),
            o.seed,
        )
    }

    anyhow::ensure!(
        o.select_every == 0 || (o.sync_every > 0 && o.select_every % o.sync_every == 0),
        "--select-every needs --sync-every and must be a multiple of it"
    );
    // Greedy mean cost of `net` over the validation flights of `envs`.
    let score = |net: &QNet, envs: &mut [Env<'_>]| -> f64 {
        let costs: Vec<f64> = envs
            .par_iter_mut()
            .map(|e| {
                (0..VALIDATION_FLIGHTS)
                    .map(|k| greedy_cost(net, e, VALIDATION_EPISODE_OFFSET + k))
                    .sum::<f64>()
            })
            .collect();
        costs.iter().sum::<f64>() / (envs.len().max(1) as u64 * VALIDATION_FLIGHTS) as f64
    };
    let mut checkpoints: Vec<Checkpoint> = Vec::new();
    let mut best_global: Option<(f64, QNet)> = None;
    let t0 = std::time::Instant::now();
    let individual: Vec<(usize, QNet, Vec<EpisodeLog>)> = if o.sync_every == 0 {
        train_paths
            .par_iter()
            .map(|p| {
                let spec = individual_spec(p.id);
                let (net, curve) = train(
                    &mut [env(&channel, p, o, reward)],
                    &[p.id],
                    &o.hyper,
                    &spec,
                    on_episode,
                );
                (p.id, net, curve)
            })
            .collect()
    } else {
        // Synchronised rounds: every path trains `sync_every` episodes from the current
        // average, then the average is taken again and handed back to all.
        let mut runs: Vec<(usize, Trainer, Env<'_>)> = train_paths
            .iter()
            .map(|p| {
                let spec = individual_spec(p.id);
                let total = o.hyper.episodes * p.positions.len().saturating_sub(1);
                (
                    p.id,
                    Trainer::new(&o.hyper, &spec, total),
                    env(&channel, p, o, reward),
                )
            })
            .collect();
        let mut val: Vec<Env<'_>> = if o.select_every > 0 {
            train_paths
                .iter()
                .map(|p| env(&channel, p, o, reward))
                .collect()
        } else {
            Vec::new()
        };
        let mut done = 0;
        while done < o.hyper.episodes {
            let n = o.sync_every.min(o.hyper.episodes - done);
            runs.par_iter_mut().for_each(|(id, t, e)| {
                for _ in 0..n {
                    t.run_episode(e, *id, on_episode);
                }
            });
            done += n;
            let models: Vec<QNet> = runs.iter().map(|(_, t, _)| t.online().clone()).collect();
            let avg = average(&models)
                .ok_or_else(|| anyhow::anyhow!("individual models differ in shape"))?;
            if o.select_every > 0 && (done % o.select_every == 0 || done == o.hyper.episodes) {
                let cost = score(&avg, &mut val);
                let kept = best_global.as_ref().is_none_or(|(c, _)| cost < *c);
                if kept {
                    best_global = Some((cost, avg.clone()));
                    checkpoints
                        .iter_mut()
                        .filter(|c| c.phase == "global")
                        .for_each(|c| c.kept = false);
                }
                checkpoints.push(Checkpoint {
                    phase: "global",
                    episode: done,
                    cost,
                    kept,
                });
            }
            if done < o.hyper.episodes {
                for (_, t, _) in &mut runs {
                    t.set_weights(&avg);
                }
            }
        }
        runs.into_iter()
            .map(|(id, t, _)| {
                let (net, curve) = t.finish();
                (id, net, curve)
            })
            .collect()
    };
    let wall_individual = t0.elapsed().as_secs_f64();
    let models: Vec<QNet> = individual.iter().map(|(_, n, _)| n.clone()).collect();
    let global = match best_global {
        Some((_, net)) => net,
        None => {
            average(&models).ok_or_else(|| anyhow::anyhow!("individual models differ in shape"))?
        }
    };

    let t1 = std::time::Instant::now();
    let finetuned = if tune_paths.is_empty() || o.fine_tune_episodes == 0 {
        None
    } else {
        let mut h = o.hyper.clone();
        h.episodes = o.fine_tune_episodes;
        h.lr *= o.fine_tune_lr_factor;
        // Start from a trained policy: explore little.
        h.eps_start = 0.1;
        h.learning_starts = h.learning_starts.min(h.batch * 4);
        let spec = RunSpec {
            init: Some(global.clone()),
            frozen: o.frozen,
            episode_offset: FINE_TUNE_EPISODE_OFFSET,
            stream: 1000,
        };
        let mut envs: Vec<Env<'_>> = tune_paths
            .iter()
            .map(|p| env(&channel, p, o, reward))
            .collect();
        if o.select_every == 0 {
            Some(train(&mut envs, &o.fine_tune, &h, &spec, on_episode))
        } else {
            // The same loop as `train`, scoring the online model every `select_every` episodes
            // (the global model itself is checkpoint 0).
            let mut val: Vec<Env<'_>> = tune_paths
                .iter()
                .map(|p| env(&channel, p, o, reward))
                .collect();
            let total_steps: usize = (0..h.episodes)
                .map(|e| envs[e % envs.len()].steps().saturating_sub(1))
                .sum();
            let mut t = Trainer::new(&h, &spec, total_steps);
            let mut best = (score(&global, &mut val), global.clone());
            checkpoints.push(Checkpoint {
                phase: "finetune",
                episode: 0,
                cost: best.0,
                kept: true,
            });
            for e in 0..h.episodes {
                let which = e % envs.len();
                t.run_episode(&mut envs[which], o.fine_tune[which], on_episode);
                if (e + 1) % o.select_every == 0 || e + 1 == h.episodes {
                    let cost = score(t.online(), &mut val);
                    let kept = cost < best.0;
                    if kept {
                        best = (cost, t.online().clone());
                        checkpoints
                            .iter_mut()
                            .filter(|c| c.phase == "finetune")
                            .for_each(|c| c.kept = false);
                    }
                    checkpoints.push(Checkpoint {
                        phase: "finetune",
                        episode: e + 1,
                        cost,
                        kept,
                    });
                }
            }
            let (_, curve) = t.finish();
            Some((best.1, curve))
        }
    };
    let wall_tune = t1.elapsed().as_secs_f64();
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
        individual,
        global,
        finetuned,
        similarity,
        checkpoints,
        wall_s: (wall_individual, wall_tune),
    })
}
