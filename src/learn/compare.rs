//! The paper's "RL Methods Comparison" (its Fig. `rl_comparison`): DQN, DDQN, PPO and A2C
//! trained on the same paths, flights and episode budget, from several seeds; per episode the
//! training reward and the behaviour policy's entropy, averaged over the paths; and the question
//! the paper answers from that figure, "do PPO and A2C collapse to a near-deterministic
//! no-handover policy?", asked of the trained models directly: the greedy model of every run
//! through the evaluator on held-out flights, beside the tuned rules, the oracle bound and the
//! rule that never hands over, on the same realisations.
//!
//! Every run is [`super::pipeline::run`] without fine-tuning (so the curve of each path is the
//! individual curve the paper plots), one per `(algorithm, seed)`; the learner's seed varies,
//! the training flights do not.

use rayon::prelude::*;
use serde::Serialize;

use super::env::{Env, RewardConfig};
use super::onnx;
use super::pipeline::{self, FineTune, TrainOptions};
use super::qnet::QNet;
use super::trainer::{Algo, EpisodeLog, Hyper};
use crate::eval::stats::Stat;
use crate::eval::{EvalOptions, Report};
use crate::flight;
use crate::policy::PolicyKind;
use crate::policy::ddqn::QModel;
use crate::policy::observation::Layout;
use crate::policy::registry::Artefacts;
use crate::radio::Channel;
use crate::sim::{Kpis, PreparedPath};

/// What to compare.
#[derive(Debug, Clone)]
pub struct CompareOptions {
    /// Scenario, training paths, reward, worlds and flight seeds (its `hyper` gives the episode
    /// budget and observation; the algorithm and learner seed are set per run, fine-tuning and
    /// averaging rounds are off).
    pub base: TrainOptions,
    /// The learners.
    pub algos: Vec<Algo>,
    /// Learner seeds (initialisation, exploration, minibatches).
    pub seeds: Vec<u64>,
    /// PPO and A2C with [`super::actor_critic::PgHyper::tuned`] instead of SB3's defaults.
    pub tuned: bool,
    /// Paths the trained models are flown on greedily (held out from training).
    pub held_out: Vec<usize>,
    /// Flights per held-out path: the evaluator's episodes `0..n` (its own realisations, never a
    /// training flight), so `evaluate --paths ... --episodes n` flies the same ones.
    pub held_out_flights: u64,
}

/// One episode of a run, averaged over its training paths.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct EpisodeMean {
    /// Episode index.
    pub episode: usize,
    /// Mean episode reward.
    pub reward: f64,
    /// Mean behaviour-policy entropy, nats.
    pub entropy: f64,
    /// Mean handovers per episode.
    pub handovers: f64,
    /// Mean outage, % of steps.
    pub outage_pct: f64,
}

/// KPIs of a policy flown on the held-out flights, per flight (the evaluator's numbers).
#[derive(Debug, Clone, Copy, Serialize, Default)]
pub struct HeldOut {
    /// Handovers per flight.
    pub handovers: f64,
    /// Outage, % of steps.
    pub outage_pct: f64,
    /// Episode cost (`alpha * outage steps + beta * handovers`).
    pub cost: f64,
    /// 95 % confidence half-width of the cost over the flights.
    pub cost_ci95: f64,
}

/// One `(algorithm, seed)` run.
#[derive(Debug, Clone, Serialize)]
pub struct Run {
    /// The learner.
    pub algo: Algo,
    /// Its seed.
    pub seed: u64,
    /// The training curve, averaged over paths (in the CSV, [`to_csv`], not the JSON).
    #[serde(skip)]
    pub curve: Vec<EpisodeMean>,
    /// The weight-averaged model acting greedily on the held-out flights.
    pub held_out: HeldOut,
    /// Wall time, seconds.
    pub wall_s: f64,
}

/// One learner over its seeds: the numbers the verdict rests on.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// The learner.
    pub algo: Algo,
    /// Mean training reward over the last tenth of the episodes, across seeds.
    pub final_reward: Stat,
    /// Mean behaviour entropy over the last tenth, across seeds (nats; uniform over three
    /// actions is ln 3 = 1.099).
    pub final_entropy: Stat,
    /// Handovers per flight of the greedy model on the held-out flights, across seeds.
    pub held_out_handovers: Stat,
    /// Episode cost of the greedy model on the held-out flights, across seeds.
    pub held_out_cost: Stat,
    /// The paper's claim, tested on every seed: the greedy model makes at most one handover per
    /// held-out flight (it behaves as "never hand over") and the final behaviour entropy is
    /// below 0.1 nats (near deterministic).
    pub collapsed_to_no_handover: bool,
}

/// The comparison's result.
#[derive(Debug, Clone, Serialize)]
pub struct Comparison {
    /// Preset name.
    pub preset: String,
    /// `default` (SB3's) or `tuned`.
    pub recipe: &'static str,
    /// The reward's handover penalty.
    pub reward: super::env::RewardKind,
    /// Training paths.
    pub paths: Vec<usize>,
    /// Episodes per path.
    pub episodes: usize,
    /// Held-out paths.
    pub held_out_paths: Vec<usize>,
    /// Mean training reward of the policy that never hands over, on the training paths'
    /// first training flights (the level a collapsed learner converges to).
    pub stay_reward: f64,
    /// The policy that never hands over, on the held-out flights.
    pub stay_held_out: HeldOut,
    /// The baselines on the same held-out flights (the evaluator's): greedy, the tuned greedy,
    /// A3, MOP and the oracle bound.
    pub baselines: Vec<(String, HeldOut)>,
    /// Every run.
    pub runs: Vec<Run>,
    /// Per learner.
    pub summary: Vec<Summary>,
}

/// The hyperparameters of `algo` for this comparison.
pub fn hyper_for(o: &CompareOptions, algo: Algo, seed: u64) -> Hyper {
    let mut h = Hyper::defaults(algo);
    h.episodes = o.base.hyper.episodes;
    h.observation = o.base.hyper.observation;
    h.horizon_steps = o.base.hyper.horizon_steps;
    h.seed = seed;
    if o.tuned {
        h.pg = h.pg.map(|pg| pg.tuned());
    }
    h
}

/// Means over paths, episode by episode, of the individual curves.
fn mean_curve(individual: &[(usize, QNet, Vec<EpisodeLog>)]) -> Vec<EpisodeMean> {
    let episodes = individual
        .iter()
        .map(|(_, _, c)| c.len())
        .min()
        .unwrap_or(0);
    let n = individual.len().max(1) as f64;
    (0..episodes)
        .map(|e| {
            let sum = |f: &dyn Fn(&EpisodeLog) -> f64| {
                individual.iter().map(|(_, _, c)| f(&c[e])).sum::<f64>() / n
            };
            EpisodeMean {
                episode: e,
                reward: sum(&|l| l.reward),
                entropy: sum(&|l| l.entropy),
                handovers: sum(&|l| l.handovers as f64),
                outage_pct: sum(&|l| l.outage_pct),
            }
        })
        .collect()
}

/// The prepared paths `ids` in the first training world, and their channel.
fn prepared(o: &TrainOptions, ids: &[usize]) -> anyhow::Result<(Channel, Vec<PreparedPath>)> {
    let plans = flight::generate(&o.scenario, o.flight_seed);
    let channel = Channel::new(&o.scenario, o.world_seed);
    let mut out = Vec::new();
    for &p in ids {
        let plan = plans
            .get(p)
            .ok_or_else(|| anyhow::anyhow!("path {p} does not exist (0..{})", plans.len()))?;
        out.push(PreparedPath::new(&channel, plan, o.scenario.uav.step_s));
    }
    Ok((channel, out))
}

/// Flies `act` (state -> action) on flights `first..first + n` of every path; mean KPIs and
/// mean reward per flight.
fn fly(
    o: &TrainOptions,
    channel: &Channel,
    paths: &[PreparedPath],
    first: u64,
    n: u64,
    act: &(dyn Fn(&[f32]) -> usize + Sync),
) -> (HeldOut, f64) {
    let s = &o.scenario;
    let reward = RewardConfig::from_scenario(s, o.reward);
    let per: Vec<(Kpis, f64)> = paths
        .par_iter()
        .flat_map_iter(|p| {
            let mut env = Env::new(
                channel,
                p,
                s.handover_params(),
                reward,
                o.hyper.normalisation(s),
                o.seed,
                None,
            );
            (first..first + n)
                .map(|ep| {
                    let mut obs = env.reset(ep);
                    let mut ret = 0.0f64;
                    if env.steps() >= 2 {
                        loop {
                            let r = env.step(&obs, act(obs.state()));
                            ret += r.reward as f64;
                            obs = r.obs;
                            if r.done {
                                break;
                            }
                        }
                    }
                    (env.kpis(), ret)
                })
                .collect::<Vec<_>>()
        })
        .collect();
    let k = per.len().max(1) as f64;
    let costs: Vec<f64> = per.iter().map(|(x, _)| x.cost).collect();
    let held = HeldOut {
        handovers: per.iter().map(|(x, _)| x.handovers as f64).sum::<f64>() / k,
        outage_pct: per.iter().map(|(x, _)| x.outage_pct).sum::<f64>() / k,
        cost: costs.iter().sum::<f64>() / k,
        cost_ci95: Stat::of(&costs).ci95,
    };
    (held, per.iter().map(|(_, r)| r).sum::<f64>() / k)
}

/// The registry's kind serving `algo`'s global model.
fn policy_kind(algo: Algo) -> PolicyKind {
    match algo {
        Algo::Dqn => PolicyKind::Dqn,
        Algo::Ddqn => PolicyKind::Ddqn,
        Algo::Ppo => PolicyKind::Ppo,
        Algo::A2c => PolicyKind::A2c,
    }
}

/// `kinds` through the evaluator on the held-out paths' first `held_out_flights` episodes, in
/// the training world with the training flights' seed.
fn held_out_eval(
    o: &CompareOptions,
    kinds: &[PolicyKind],
    learned: Artefacts,
) -> anyhow::Result<Vec<(String, HeldOut)>> {
    let b = &o.base;
    let e = EvalOptions {
        scenario: b.scenario.clone(),
        world_seed: b.world_seed,
        worlds: 1,
        flight_seed: b.flight_seed,
        seed: b.seed,
        paths: o.held_out.clone(),
        episodes: o.held_out_flights as usize,
        policies: kinds.to_vec(),
        sweep_threshold_db: vec![],
        sweep_margin_db: vec![],
        sweep_ttt_ms: vec![],
        plot_path: None,
        learned,
        prior_flights: vec![0],
        map_paths: vec![],
        map_flights: 0,
    };
    let report = Report::from_run(&crate::eval::run(&e, &|_| {})?);
    Ok(report
        .results
        .into_iter()
        .map(|r| {
            let h = HeldOut {
                handovers: r.stats.handovers.mean,
                outage_pct: r.stats.outage_pct.mean,
                cost: r.stats.cost.mean,
                cost_ci95: r.stats.cost.ci95,
            };
            (r.policy, h)
        })
        .collect())
}

/// Runs the comparison; `on_episode` after every training episode of every run.
pub fn run(
    o: &CompareOptions,
    on_episode: &(dyn Fn(Algo, u64, &EpisodeLog) + Sync),
) -> anyhow::Result<Comparison> {
    anyhow::ensure!(
        o.base.hyper.observation != Layout::Map,
        "the comparison trains on the paper's or the predicted observation, not the map's"
    );
    anyhow::ensure!(
        !o.algos.is_empty() && !o.seeds.is_empty(),
        "no learner or no seed"
    );
    let (channel, held) = prepared(&o.base, &o.held_out)?;
    let (_, train) = prepared(&o.base, &o.base.paths)?;
    let stay = |_: &[f32]| 0usize;
    let (_, stay_reward) = fly(
        &o.base,
        &channel,
        &train,
        pipeline::TRAIN_EPISODE_OFFSET,
        2,
        &stay,
    );
    let (stay_held_out, _) = fly(&o.base, &channel, &held, 0, o.held_out_flights, &stay);
    let baselines = held_out_eval(
        o,
        &[
            PolicyKind::Greedy,
            PolicyKind::GreedyTuned,
            PolicyKind::A3,
            PolicyKind::Mop,
            PolicyKind::Oracle,
        ],
        Artefacts::none(),
    )?;
    let mut runs = Vec::new();
    for &algo in &o.algos {
        for &seed in &o.seeds {
            let t0 = std::time::Instant::now();
            let opts = TrainOptions {
                hyper: hyper_for(o, algo, seed),
                fine_tune: FineTune::none(),
                sync_every: 0,
                select_every: 0,
                ..o.base.clone()
            };
            let out = pipeline::run(&opts, &|l| on_episode(algo, seed, l))?;
            let kind = policy_kind(algo);
            let md = onnx::metadata(
                &opts.scenario,
                algo,
                "compare",
                &opts.hyper,
                "uav-handover reproduce --parts rl",
                "",
            );
            let model = QModel::from_bytes(
                &onnx::to_onnx_bytes(&out.global, &md),
                &opts.scenario,
                "compare",
            )?;
            let held_out = held_out_eval(
                o,
                &[kind],
                Artefacts::with_model(kind, std::sync::Arc::new(model)),
            )?
            .pop()
            .map(|(_, h)| h)
            .unwrap_or_default();
            runs.push(Run {
                algo,
                seed,
                curve: mean_curve(&out.individual),
                held_out,
                wall_s: t0.elapsed().as_secs_f64(),
            });
        }
    }
    let summary = o.algos.iter().map(|&a| summarise(a, &runs)).collect();
    Ok(Comparison {
        preset: o.base.scenario.radio.preset.to_string(),
        recipe: if o.tuned { "tuned" } else { "default" },
        reward: o.base.reward,
        paths: o.base.paths.clone(),
        episodes: o.base.hyper.episodes,
        held_out_paths: o.held_out.clone(),
        stay_reward,
        stay_held_out,
        baselines,
        runs,
        summary,
    })
}

impl Comparison {
    /// Adds `other`'s DQN and DDQN runs (which do not read the policy-gradient recipe, so one
    /// set serves both recipes) where this comparison has none, and their summaries.
    pub fn merge_value_based(&mut self, other: &Comparison) {
        for algo in [Algo::Dqn, Algo::Ddqn] {
            if self.runs.iter().any(|r| r.algo == algo) {
                continue;
            }
            let theirs: Vec<Run> = other
                .runs
                .iter()
                .filter(|r| r.algo == algo)
                .cloned()
                .collect();
            if theirs.is_empty() {
                continue;
            }
            self.runs.extend(theirs);
            self.summary.push(summarise(algo, &self.runs));
        }
        let order = |a: Algo| {
            [Algo::Dqn, Algo::Ddqn, Algo::Ppo, Algo::A2c]
                .iter()
                .position(|x| *x == a)
        };
        self.summary.sort_by_key(|s| order(s.algo));
    }
}

/// The verdict numbers of `algo` over its runs.
fn summarise(algo: Algo, runs: &[Run]) -> Summary {
    let mine: Vec<&Run> = runs.iter().filter(|r| r.algo == algo).collect();
    let tail = |r: &Run, f: &dyn Fn(&EpisodeMean) -> f64| {
        let n = r.curve.len();
        let from = n - (n / 10).max(1).min(n);
        let xs: Vec<f64> = r.curve[from..].iter().map(f).collect();
        xs.iter().sum::<f64>() / xs.len().max(1) as f64
    };
    let of = |f: &dyn Fn(&Run) -> f64| Stat::of(&mine.iter().map(|r| f(r)).collect::<Vec<_>>());
    let final_entropy = of(&|r| tail(r, &|e| e.entropy));
    let held_out_handovers = of(&|r| r.held_out.handovers);
    Summary {
        algo,
        final_reward: of(&|r| tail(r, &|e| e.reward)),
        collapsed_to_no_handover: !mine.is_empty()
            && mine
                .iter()
                .all(|r| r.held_out.handovers <= 1.0 && tail(r, &|e| e.entropy) < 0.1),
        final_entropy,
        held_out_handovers,
        held_out_cost: of(&|r| r.held_out.cost),
    }
}

/// The comparison as CSV: one row per run and episode.
pub fn to_csv(c: &Comparison) -> String {
    let mut s =
        String::from("preset,recipe,algo,seed,episode,reward,entropy,handovers,outage_pct\n");
    for r in &c.runs {
        for e in &r.curve {
            s.push_str(&format!(
                "{},{},{},{},{},{:.4},{:.5},{:.3},{:.4}\n",
                c.preset,
                c.recipe,
                r.algo.as_str(),
                r.seed,
                e.episode,
                e.reward,
                e.entropy,
                e.handovers,
                e.outage_pct
            ));
        }
    }
    s
}
