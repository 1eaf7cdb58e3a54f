//! `uav-handover train`: individual models per path -> global model -> fine-tuning -> ONNX, with
//! curves (CSV), similarity (JSON), plots, and a summary beside the models.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use clap::Args;
use serde_json::json;

use uav_handover::learn::env::RewardKind;
use uav_handover::learn::onnx;
use uav_handover::learn::pipeline::{self, FineTune, TrainOptions, TrainOutput};
use uav_handover::learn::qnet::QNet;
use uav_handover::learn::trainer::{Algo, EpisodeLog, Hyper};
use uav_handover::policy::observation::Layout;
use uav_handover::{models, plot};

use super::common::{ScenarioArgs, parse_paths, progress_bar, write_file};

/// Flags of `train`.
#[derive(Args, Debug)]
pub struct TrainArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Algorithms, comma separated: ddqn, dqn, ppo, a2c (several: the comparison plots).
    #[arg(long, default_value = "ddqn", value_delimiter = ',')]
    algo: Vec<String>,
    /// Training paths (paper: the eight training paths 0-7).
    #[arg(long, default_value = "0-7")]
    paths: String,
    /// Training episodes per path (paper: 500).
    #[arg(long, default_value_t = 500)]
    episodes: usize,
    /// Held-out paths to fine-tune the global model on (empty string: none).
    #[arg(long, default_value = "8,9")]
    fine_tune: String,
    /// Fine-tuning episodes in all, cycling through the fine-tune paths.
    #[arg(long, default_value_t = 100)]
    fine_tune_episodes: usize,
    /// Learning-rate factor for fine-tuning.
    #[arg(long, default_value_t = 0.1)]
    fine_tune_lr_factor: f32,
    /// Layers frozen while fine-tuning (2: the first two hidden layers).
    #[arg(long, default_value_t = 2)]
    frozen: usize,
    /// Environment steps per gradient step (paper: 1).
    #[arg(long, default_value_t = 4)]
    train_freq: usize,
    /// Replay buffer capacity, transitions (paper: 10 000).
    #[arg(long, default_value_t = 10_000)]
    buffer: usize,
    /// PPO and A2C: `default` (Stable-Baselines3's published defaults) or `tuned` (rewards and
    /// advantages normalised, an entropy bonus 0.05 decaying to 0.005, A2C rollouts of 128).
    #[arg(long, default_value = "default")]
    pg_recipe: String,
    /// Handover penalty of the reward: paper (Eq. soft_HO) or cost (beta per handover).
    #[arg(long, default_value = "paper")]
    reward: String,
    /// Seed of initialisation, exploration, replay and training flights.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// World the agents train in; default: the scenario's `seeds.world_seed`.
    #[arg(long)]
    world_seed: Option<u64>,
    /// Train in this many worlds, `--world-seed` and the next ones (episode `e` of a path flies
    /// in world `e mod N`; selection scores every world). Keep the worlds you evaluate on
    /// "unseen" out of this range.
    #[arg(long, default_value_t = 1)]
    worlds: usize,
    /// Average the per-path models every N episodes and restart each from the average
    /// (multi-round FedAvg); 0 averages once at the end, as the paper does.
    #[arg(long, default_value_t = 0)]
    sync_every: usize,
    /// Checkpoint selection every N episodes (a multiple of --sync-every): keep the averaged
    /// model that acts best greedily on validation flights of the training paths, and the
    /// fine-tuned model that acts best on validation flights of the fine-tuning paths. 0: off.
    #[arg(long, default_value_t = 0)]
    select_every: usize,
    /// Familiarity levels of `--observation map` training, comma separated: each episode's map
    /// holds K earlier flights of its path, K drawn uniformly from the list (repeat a level to
    /// weight it up, e.g. `0,0,1,2,5` for more never-flown episodes). At most 8.
    #[arg(long, value_delimiter = ',', default_values_t = pipeline::DEFAULT_FAMILIARITY)]
    familiarity: Vec<usize>,
    /// The observation: `paper` (the paper's 13-float state) or `predicted` (plus, per
    /// candidate, the predicted good run and next-step SINR along the flight plan; see
    /// `policy::observation`).
    #[arg(long, default_value = "paper")]
    observation: String,
    /// Look-ahead horizon of `--observation predicted`, steps.
    #[arg(long, default_value_t = uav_handover::policy::observation::DEFAULT_HORIZON_STEPS)]
    horizon_steps: usize,
    /// Training flights per path whose reports build `radio_map.json` (the map
    /// `evaluate --radio-map` reads; the evaluator builds its own maps, see `--prior-flights`).
    #[arg(long, default_value_t = 1)]
    map_flights: usize,
    /// Output directory; models go to `OUT/<preset>/`.
    #[arg(long, default_value = "models")]
    out: PathBuf,
    /// No progress bar.
    #[arg(long)]
    pub(crate) quiet: bool,
}

/// The short commit of the working tree, `-dirty` when it has changes.
pub(crate) fn git_commit() -> String {
    let run = |args: &[&str]| {
        std::process::Command::new("git")
            .args(args)
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
    };
    match run(&["rev-parse", "--short=12", "HEAD"]) {
        Some(c) => {
            let dirty = run(&["status", "--porcelain", "--untracked-files=no"])
                .is_some_and(|s| !s.is_empty());
            if dirty { format!("{c}-dirty") } else { c }
        }
        None => "unknown".into(),
    }
}

/// The columns of `<algo>-training.csv`; `epsilon` and `td_loss` are the DQN's, `value_loss`
/// and `approx_kl` PPO's and A2C's (`NaN` where a learner has none).
pub(crate) const TRAINING_CSV_HEADER: &str = "phase,path,episode,reward,handovers,outage_pct,\
                                              epsilon,td_loss,entropy,value_loss,approx_kl\n";

/// One row of `<algo>-training.csv`.
pub(crate) fn training_csv_row(phase: &str, l: &EpisodeLog) -> String {
    format!(
        "{phase},{},{},{:.4},{},{:.4},{:.4},{:.6},{:.5},{:.6},{:.6}\n",
        l.path,
        l.episode,
        l.reward,
        l.handovers,
        l.outage_pct,
        l.epsilon,
        l.td_loss,
        l.entropy,
        l.value_loss,
        l.approx_kl
    )
}

/// Episode reward against episode, as a 10-episode moving average.
fn reward_curve(c: &[EpisodeLog]) -> Vec<(f64, f64)> {
    let r: Vec<f64> = c.iter().map(|l| l.reward).collect();
    plot::smooth(&r, 10)
        .into_iter()
        .enumerate()
        .map(|(i, y)| (i as f64, y))
        .collect()
}

/// Runs `train`, recording the command line it was started with.
pub fn run(a: TrainArgs) -> Result<()> {
    // The command as a user would type it, whatever the binary's path.
    let command = std::iter::once("uav-handover".to_string())
        .chain(std::env::args().skip(1))
        .collect::<Vec<_>>()
        .join(" ");
    run_as(a, command)
}

/// Runs `train` and records `command` as the command behind its models (for callers such as
/// `reproduce`, whose own command line is not the training's).
pub fn run_as(a: TrainArgs, command: String) -> Result<()> {
    let scenario = a.scenario.load()?;
    let algos: Vec<Algo> = a
        .algo
        .iter()
        .map(|s| s.parse().map_err(anyhow::Error::msg))
        .collect::<Result<_>>()
        .context("--algo")?;
    let reward = match a.reward.as_str() {
        "paper" => RewardKind::Paper,
        "cost" => RewardKind::Cost,
        other => anyhow::bail!("--reward: `{other}` is not paper or cost"),
    };
    let paths = parse_paths(&a.paths).context("--paths")?;
    let fine_tune = if a.fine_tune.trim().is_empty() {
        vec![]
    } else {
        parse_paths(&a.fine_tune).context("--fine-tune")?
    };
    anyhow::ensure!(a.train_freq >= 1, "--train-freq: must be at least 1");
    anyhow::ensure!(
        (64..=10_000_000).contains(&a.buffer),
        "--buffer: {} is not 64..10000000 (at least one minibatch)",
        a.buffer
    );
    anyhow::ensure!(
        !a.familiarity.is_empty() && a.familiarity.iter().all(|&k| k <= 8),
        "--familiarity: give at least one level, each 0..=8 (a training episode's map holds at \
         most 8 earlier flights of its path), got {:?}",
        a.familiarity
    );
    let tuned = match a.pg_recipe.as_str() {
        "default" => false,
        "tuned" => true,
        other => anyhow::bail!("--pg-recipe: `{other}` is not default or tuned"),
    };
    let observation: Layout = a
        .observation
        .parse()
        .map_err(anyhow::Error::msg)
        .context("--observation")?;
    let max_h = uav_handover::policy::observation::MAX_HORIZON_STEPS;
    anyhow::ensure!(
        (1..=max_h).contains(&a.horizon_steps),
        "--horizon-steps: {} is not 1..{max_h}",
        a.horizon_steps
    );
    let dir = a.out.join(scenario.radio.preset.as_str());
    std::fs::create_dir_all(dir.join("per-path"))
        .with_context(|| format!("creating {}", dir.display()))?;
    let commit = git_commit();
    let mut results: Vec<(Algo, TrainOutput)> = Vec::new();
    let base = TrainOptions {
        world_seed: a.world_seed.unwrap_or(scenario.seeds.world_seed),
        worlds: a.worlds,
        scenario: scenario.clone(),
        hyper: Hyper::defaults(Algo::Ddqn),
        paths: paths.clone(),
        fine_tune: FineTune {
            lr_factor: a.fine_tune_lr_factor,
            frozen: a.frozen,
            ..FineTune::new(
                fine_tune.clone(),
                if fine_tune.is_empty() {
                    0
                } else {
                    a.fine_tune_episodes
                },
            )
        },
        reward,
        flight_seed: a.scenario.flight_seed,
        seed: a.seed,
        sync_every: a.sync_every,
        select_every: a.select_every,
        familiarity: a.familiarity.clone(),
    };
    let map = pipeline::build_radio_map(&base, a.map_flights);
    write_file(&dir.join(models::RADIO_MAP_FILE), map.to_json().as_bytes())?;
    tracing::info!(
        "radio map: {} squares of {} m ({} B each) from {} flights per training path",
        map.squares(),
        map.config().square_m,
        map.bytes_per_square(),
        a.map_flights
    );
    for &algo in &algos {
        let mut hyper = Hyper::defaults(algo);
        hyper.episodes = a.episodes;
        hyper.seed = a.seed;
        hyper.train_freq = a.train_freq;
        hyper.buffer = a.buffer;
        hyper.observation = observation;
        hyper.horizon_steps = a.horizon_steps;
        if tuned {
            hyper.pg = hyper.pg.map(|pg| pg.tuned());
        }
        let opts = TrainOptions {
            hyper: hyper.clone(),
            ..base.clone()
        };
        let total = (paths.len() * a.episodes + opts.fine_tune.episodes) as u64;
        let bar = progress_bar(
            total,
            a.quiet,
            "{spinner} train {prefix} [{elapsed_precise}] {wide_bar} {pos}/{len} episodes (eta {eta}) {msg}",
        );
        bar.set_prefix(algo.as_str());
        let started = Instant::now();
        let on_episode = |l: &EpisodeLog| {
            bar.inc(1);
            bar.set_message(format!(
                "path {} ep {} reward {:.1} HO {} outage {:.2} % entropy {:.2}",
                l.path, l.episode, l.reward, l.handovers, l.outage_pct, l.entropy
            ));
        };
        let out = pipeline::run(&opts, &on_episode)?;
        bar.finish_and_clear();
        let wall = started.elapsed().as_secs_f64();
        tracing::info!(
            "{}: {} paths x {} episodes in {:.0} s (individual {:.0} s, fine-tune {:.0} s)",
            algo.as_str(),
            paths.len(),
            a.episodes,
            wall,
            out.wall_s.0,
            out.wall_s.1
        );
        let save = |net: &QNet, kind: &str, h: &Hyper, file: PathBuf| -> Result<()> {
            let md = onnx::metadata(&scenario, algo, kind, h, &command, &commit);
            write_file(&file, &onnx::to_onnx_bytes(net, &md))
        };
        let name = algo.as_str();
        save(
            &out.global,
            "global",
            &hyper,
            dir.join(models::global_model_file(name)),
        )?;
        if let (Some((ft, _)), Some(h)) = (&out.finetuned, &out.fine_tune_hyper) {
            save(
                ft,
                "finetuned",
                h,
                dir.join(models::finetuned_model_file(name)),
            )?;
        }
        for (p, net, _) in &out.individual {
            save(
                net,
                &format!("path-{p}"),
                &hyper,
                dir.join(models::per_path_model_file(name, *p)),
            )?;
        }
        let mut csv = String::from(TRAINING_CSV_HEADER);
        let rows = out
            .individual
            .iter()
            .flat_map(|(_, _, c)| c.iter().map(|l| ("individual", l)))
            .chain(
                out.finetuned
                    .iter()
                    .flat_map(|(_, c)| c.iter().map(|l| ("finetune", l))),
            );
        for (phase, l) in rows {
            csv.push_str(&training_csv_row(phase, l));
        }
        write_file(&dir.join(models::training_log_file(name)), csv.as_bytes())?;
        let summary = json!({
            "algo": name,
            "preset": scenario.radio.preset.as_str(),
            "network_hash": scenario.network_hash(),
            "hyperparameters": hyper,
            "reward": reward,
            "paths": paths,
            "fine_tune": fine_tune,
            "fine_tune_episodes": opts.fine_tune.episodes,
            "fine_tune_settings": opts.fine_tune,
            "fine_tune_hyperparameters": out.fine_tune_hyper,
            "fine_tune_lr_factor": a.fine_tune_lr_factor,
            "pg_recipe": algo.policy_gradient().then_some(a.pg_recipe.as_str()),
            "frozen_layers": a.frozen,
            "sync_every": a.sync_every,
            "select_every": a.select_every,
            "familiarity": opts.familiarity,
            "checkpoints": out.checkpoints,
            "world_seed": opts.world_seed,
            "worlds": opts.worlds,
            "flight_seed": opts.flight_seed,
            "seed": a.seed,
            "wall_s": {"total": wall, "individual": out.wall_s.0, "fine_tune": out.wall_s.1},
            "threads": rayon::current_num_threads(),
            "similarity": out.similarity,
            "command": command,
            "git_commit": commit,
        });
        write_file(
            &dir.join(models::training_summary_file(name)),
            serde_json::to_string_pretty(&summary)?.as_bytes(),
        )?;
        results.push((algo, out));
    }
    // Plots: individual training rewards per path (one file per algorithm), fine-tuning of the
    // global models (DQN vs DDQN), similarity before/after fine-tuning.
    for (algo, out) in &results {
        let series: Vec<(String, Vec<(f64, f64)>)> = out
            .individual
            .iter()
            .map(|(p, _, c)| (format!("path {p}"), reward_curve(c)))
            .collect();
        plot::lines(
            &dir.join(format!("{}-training-individual.png", algo.as_str())),
            &format!(
                "{} training reward per path (10-episode mean)",
                algo.as_str().to_uppercase()
            ),
            "episode",
            "episode reward",
            &series,
        )?;
    }
    let ft: Vec<(String, Vec<(f64, f64)>)> = results
        .iter()
        .filter_map(|(algo, out)| {
            out.finetuned.as_ref().map(|(_, c)| {
                (
                    format!("{} global model", algo.as_str().to_uppercase()),
                    reward_curve(c),
                )
            })
        })
        .collect();
    if !ft.is_empty() {
        plot::lines(
            &dir.join("training-global-finetune.png"),
            "Fine-tuning the global model on held-out paths (10-episode mean)",
            "episode",
            "episode reward",
            &ft,
        )?;
    }
    tracing::info!("wrote models, curves and plots to {}", dir.display());
    Ok(())
}
