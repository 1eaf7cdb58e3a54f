//! `uav-handover`: the command-line entry point. Parses arguments, loads the scenario, calls the
//! library, writes files. No simulation logic lives here.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::{Args, Parser, Subcommand};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use std::sync::Arc;
use uav_handover::eval::{self, EvalOptions, Report};
use uav_handover::flight::{self, geojson};
use uav_handover::plot;

use uav_handover::policy;
use uav_handover::policy::ddqn::QModel;
use uav_handover::policy::rem_planner::RadioMap;
use uav_handover::scenario::{Preset, Scenario};

mod cli;

/// Proactive UAV handover management for O-RAN: the offline simulator, baselines and evaluator.
#[derive(Parser, Debug)]
#[command(name = "uav-handover", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Evaluate handover policies over paths x episodes (the paper's "Performance Summary").
    Evaluate(Box<EvaluateArgs>),
    /// Write the generated flight plans as JSON and GeoJSON, and a PNG map.
    Paths(PathsArgs),
    /// Train DQN/DDQN agents per path, average them, fine-tune on held-out paths, export ONNX.
    Train(Box<cli::train::TrainArgs>),
    /// Show a model's metadata; optionally its Q-values on random states (for cross-checks).
    Inspect(cli::inspect::InspectArgs),
    /// Run the xApp: E2 (gRPC) for E2 nodes, HTTP for A1-EI flight plans, REST and /metrics.
    Serve(Box<cli::xapp::ServeArgs>),
    /// Run E2 nodes and UTM against an xApp, flying UAVs through the channel simulator.
    Emulate(Box<cli::xapp::EmulateArgs>),
    /// The closed loop in one process on loopback: xApp + emulator, once per policy.
    Demo(Box<cli::xapp::DemoArgs>),
    /// Load benchmark: many UAVs through xApp + emulator in one process; decisions/s, latency.
    Bench(Box<cli::xapp::BenchArgs>),
}

/// Scenario selection shared by the subcommands.
#[derive(Args, Debug, Clone)]
pub(crate) struct ScenarioArgs {
    /// Scenario TOML overriding the embedded `config/default.toml` key by key.
    #[arg(long, value_name = "FILE")]
    pub(crate) scenario: Option<PathBuf>,
    /// Channel preset: paper (deterministic, the paper's equations), 3gpp-umi (default) or
    /// 3gpp-uma.
    #[arg(long)]
    pub(crate) preset: Option<Preset>,
    /// Seed of the flight-plan generator.
    #[arg(long, default_value_t = 0)]
    pub(crate) flight_seed: u64,
}

impl ScenarioArgs {
    pub(crate) fn load(&self) -> Result<Scenario> {
        let mut s = match &self.scenario {
            Some(p) => Scenario::load(p)?,
            None => Scenario::default_scenario(),
        };
        if let Some(p) = self.preset {
            s.radio.preset = p;
        }
        Ok(s)
    }
}

#[derive(Args, Debug)]
struct EvaluateArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// First world seed (the city); default: the scenario's `seeds.world_seed`.
    #[arg(long)]
    world_seed: Option<u64>,
    /// Number of worlds to average over: world_seed .. world_seed + N - 1.
    #[arg(long, default_value_t = 1)]
    worlds: u64,
    /// Per-flight seed; default: the scenario's `seeds.seed`.
    #[arg(long)]
    seed: Option<u64>,
    /// Paths to fly: `all`, a list `8,9`, a range `0-7`, or a mix `0-3,8`.
    #[arg(long, default_value = "all")]
    paths: String,
    /// Episodes per path and world.
    #[arg(long, default_value_t = 500)]
    episodes: usize,
    /// Policies, comma separated: greedy, a3, mop, planner, oracle, and the learned rem-planner,
    /// ddqn, dqn, ddqn-ft, dqn-ft. Default: the five baselines, plus rem-planner and ddqn when
    /// their radio map and model exist for the preset (or are given), plus any policy named by
    /// --model.
    #[arg(long, value_delimiter = ',')]
    policies: Option<Vec<String>>,
    /// A learned policy's ONNX model, `NAME=FILE` (repeatable) or just `FILE` for ddqn. Default:
    /// `MODELS_DIR/<preset>/ddqn-global.onnx`, `dqn-global.onnx`, `ddqn-finetuned.onnx` (ddqn-ft),
    /// `dqn-finetuned.onnx` (dqn-ft).
    #[arg(long, value_name = "[NAME=]FILE")]
    model: Vec<String>,
    /// Where the shipped models and radio maps live.
    #[arg(long, value_name = "DIR", default_value = "models")]
    models_dir: PathBuf,
    /// The rem-planner's radio map; default `MODELS_DIR/<preset>/radio_map.json`.
    #[arg(long, value_name = "FILE")]
    radio_map: Option<PathBuf>,
    /// Outage threshold in dB; default: the scenario's `handover.sinr_threshold_db`.
    #[arg(long, allow_hyphen_values = true)]
    sinr_threshold: Option<f64>,
    /// Sweep the outage threshold, `FROM:TO:STEP` in dB (e.g. -10:5:1).
    #[arg(long, allow_hyphen_values = true, value_name = "FROM:TO:STEP")]
    sweep_threshold: Option<String>,
    /// Sweep the greedy margin, `FROM:TO:STEP` in dB (e.g. 0:6:1): a tuned-baseline frontier.
    #[arg(long, allow_hyphen_values = true, value_name = "FROM:TO:STEP")]
    sweep_margin: Option<String>,
    /// Sweep the A3 time-to-trigger, a list in ms (e.g. 0,40,80,160,320,640,1280,2560).
    #[arg(long, value_delimiter = ',', value_name = "MS,...")]
    sweep_ttt: Vec<f64>,
    /// Path recorded for the map and SINR-vs-time plots; default: the first path flown.
    #[arg(long)]
    plot_path: Option<usize>,
    /// Write the report as JSON to this file.
    #[arg(long, value_name = "FILE")]
    json: Option<PathBuf>,
    /// Write plots, `report.json` and `episodes.csv` into this directory.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// No progress bar and no log lines; only the table.
    #[arg(long)]
    quiet: bool,
}

#[derive(Args, Debug)]
struct PathsArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Output directory.
    #[arg(long, value_name = "DIR", default_value = "out/paths")]
    out: PathBuf,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let quiet = match &cli.command {
        Command::Evaluate(a) => a.quiet,
        Command::Train(a) => a.quiet,
        Command::Emulate(a) => a.flight.quiet,
        Command::Demo(a) => a.flight.quiet,
        Command::Bench(a) => a.flight.quiet,
        Command::Paths(_) | Command::Inspect(_) | Command::Serve(_) => false,
    };
    init_logging(quiet);
    let result = match cli.command {
        Command::Evaluate(a) => evaluate(*a),
        Command::Paths(a) => paths(a),
        Command::Train(a) => cli::train::run(*a),
        Command::Inspect(a) => cli::inspect::run(a),
        Command::Serve(a) => cli::xapp::serve(*a),
        Command::Emulate(a) => cli::xapp::emulate(*a),
        Command::Demo(a) => cli::xapp::demo(*a),
        Command::Bench(a) => cli::xapp::bench(*a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

fn init_logging(quiet: bool) {
    let filter = tracing_subscriber::EnvFilter::try_from_default_env().unwrap_or_else(|_| {
        tracing_subscriber::EnvFilter::new(if quiet { "warn" } else { "info" })
    });
    tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_writer(std::io::stderr)
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
        .with_target(false)
        .init();
}

fn evaluate(a: EvaluateArgs) -> Result<()> {
    let mut scenario = a.scenario.load()?;
    if let Some(th) = a.sinr_threshold {
        scenario.handover.sinr_threshold_db = th;
        let problems = scenario.validate();
        if !problems.is_empty() {
            bail!("--sinr-threshold: {}", problems.join("; "));
        }
    }
    let preset_dir = a.models_dir.join(scenario.radio.preset.as_str());
    let default_file = |name: &str| -> PathBuf {
        match name {
            "rem-planner" => preset_dir.join("radio_map.json"),
            "ddqn-ft" => preset_dir.join("ddqn-finetuned.onnx"),
            "dqn-ft" => preset_dir.join("dqn-finetuned.onnx"),
            other => preset_dir.join(format!("{other}-global.onnx")),
        }
    };
    let mut model_files: Vec<(String, PathBuf)> = Vec::new();
    for m in &a.model {
        let (name, file) = m
            .split_once('=')
            .map_or(("ddqn", m.as_str()), |(n, f)| (n, f));
        if policy::learned_name(name).is_none_or(|n| n == "rem-planner") {
            bail!("--model {m}: `{name}` is not a model policy (ddqn, dqn, ddqn-ft, dqn-ft)");
        }
        model_files.push((name.to_string(), PathBuf::from(file)));
    }
    let map_file = a
        .radio_map
        .clone()
        .unwrap_or_else(|| default_file("rem-planner"));
    let policies: Vec<String> = match &a.policies {
        Some(p) => p.clone(),
        None => {
            let mut p: Vec<String> = policy::NAMES.iter().map(|s| s.to_string()).collect();
            for l in policy::LEARNED {
                let given = model_files.iter().any(|(n, _)| n == l)
                    || (l == "rem-planner" && a.radio_map.is_some());
                let shipped = matches!(l, "rem-planner" | "ddqn") && default_file(l).exists();
                if given || shipped {
                    p.push(l.to_string());
                }
            }
            p
        }
    };
    let mut learned = eval::runner::Learned::default();
    for name in policies.iter().filter_map(|p| policy::learned_name(p)) {
        if name == "rem-planner" {
            let text = std::fs::read_to_string(&map_file).with_context(|| {
                format!("rem-planner: reading {} (train one with `uav-handover train`, or pass --radio-map)", map_file.display())
            })?;
            let map = RadioMap::from_json(&text)
                .with_context(|| format!("rem-planner: {}", map_file.display()))?;
            if map.network_hash != scenario.network_hash() {
                bail!(
                    "rem-planner: {} was built for network {}, the scenario is {}",
                    map_file.display(),
                    map.network_hash,
                    scenario.network_hash()
                );
            }
            learned.radio_map = Some(Arc::new(map));
        } else {
            let file = model_files
                .iter()
                .find(|(n, _)| n == name)
                .map(|(_, f)| f.clone())
                .unwrap_or_else(|| default_file(name));
            let model = load_model(&file, &scenario)
                .with_context(|| format!("{name}: loading the model (train one with `uav-handover train`, or pass --model {name}=FILE)"))?;
            learned.models.push((name.to_string(), Arc::new(model)));
        }
    }
    for p in &policies {
        learned
            .build(p, &scenario.handover_params())
            .context("--policies")?;
    }
    let paths = parse_paths(&a.paths).context("--paths")?;
    let options = EvalOptions {
        world_seed: a.world_seed.unwrap_or(scenario.seeds.world_seed),
        seed: a.seed.unwrap_or(scenario.seeds.seed),
        worlds: a.worlds,
        flight_seed: a.scenario.flight_seed,
        plot_path: Some(a.plot_path.unwrap_or(paths[0])),
        paths,
        episodes: a.episodes,
        policies,
        learned,
        sweep_threshold_db: a
            .sweep_threshold
            .as_deref()
            .map(parse_range)
            .transpose()
            .context("--sweep-threshold")?
            .unwrap_or_default(),
        sweep_margin_db: a
            .sweep_margin
            .as_deref()
            .map(parse_range)
            .transpose()
            .context("--sweep-margin")?
            .unwrap_or_default(),
        sweep_ttt_ms: a.sweep_ttt.clone(),
        scenario,
    };
    let total = options.worlds * options.paths.len() as u64 * options.episodes as u64;
    let bar = progress_bar(
        total,
        a.quiet,
        "{spinner} evaluate [{elapsed_precise}] {wide_bar} {pos}/{len} episodes ({per_sec}, eta {eta})",
    );
    let started = Instant::now();
    let run = eval::run(&options, &|done| {
        if done % 16 == 0 || done == total {
            bar.set_position(done);
        }
    })?;
    bar.finish_and_clear();
    let elapsed = started.elapsed().as_secs_f64();
    let report = Report::from_run(&run);
    println!("{}", report.table());
    if !a.quiet {
        tracing::info!(
            "{} episodes x {} policy variants in {:.1} s ({} threads)",
            total,
            run.variants.len(),
            elapsed,
            rayon::current_num_threads()
        );
    }
    let json = serde_json::to_string_pretty(&report)?;
    if let Some(p) = &a.json {
        write_file(p, json.as_bytes())?;
        if !a.quiet {
            tracing::info!("wrote {}", p.display());
        }
    }
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        write_file(&dir.join("report.json"), json.as_bytes())?;
        write_file(&dir.join("episodes.csv"), episodes_csv(&run).as_bytes())?;
        let files = eval::plots::write_all(&run, &report, dir)?;
        if !a.quiet {
            tracing::info!(
                "wrote report.json, episodes.csv and {} plots to {}",
                files.len(),
                dir.display()
            );
        }
    }
    Ok(())
}

fn episodes_csv(run: &eval::EvalRun) -> String {
    use std::fmt::Write as _;
    let mut s = String::from(
        "world_seed,path,episode,policy,handovers,outage_steps,steps,outage_pct,ping_pongs,rlf,mean_serving_sinr_db,cost\n",
    );
    let eps = run.options.episodes;
    for (ti, (k, (w, p))) in run.kpis.iter().zip(&run.tasks).enumerate() {
        for (vi, v) in run.variants.iter().enumerate() {
            if v.group != eval::runner::Group::Main {
                continue;
            }
            let x = &k[vi];
            let _ = writeln!(
                s,
                "{},{},{},{},{},{},{},{:.4},{},{},{:.3},{}",
                run.options.world_seed + w,
                p,
                ti % eps,
                v.policy,
                x.handovers,
                x.outage_steps,
                x.steps,
                x.outage_pct,
                x.ping_pongs,
                x.rlf,
                x.mean_serving_sinr_db,
                x.cost
            );
        }
    }
    s
}

fn paths(a: PathsArgs) -> Result<()> {
    let scenario = a.scenario.load()?;
    let plans = flight::generate(&scenario, a.scenario.flight_seed);
    std::fs::create_dir_all(&a.out).with_context(|| format!("creating {}", a.out.display()))?;
    println!("| path | mission | length (m) | duration (s) | steps | set |");
    println!("|---:|---|---:|---:|---:|---|");
    for p in &plans {
        write_file(
            &a.out.join(format!("path-{}.json", p.id)),
            serde_json::to_string_pretty(p)?.as_bytes(),
        )?;
        let gj = geojson::plan_feature_collection(p, &scenario);
        write_file(
            &a.out.join(format!("path-{}.geojson", p.id)),
            serde_json::to_string_pretty(&gj)?.as_bytes(),
        )?;
        println!(
            "| {} | {} | {:.0} | {:.1} | {} | {} |",
            p.id,
            p.name.trim_start_matches(&format!("path-{}-", p.id)),
            p.length_m(),
            p.duration_s(),
            p.sample(scenario.uav.step_s).len(),
            if p.held_out { "held out" } else { "training" }
        );
    }
    plot::paths_map(&scenario, &plans, &a.out.join("paths.png"))?;
    plot::channel_vs_height(&scenario, &a.out.join("channel_vs_height.png"))?;
    tracing::info!(
        "wrote {} plans (JSON, GeoJSON), paths.png and channel_vs_height.png to {}",
        plans.len(),
        a.out.display()
    );
    Ok(())
}

/// A progress bar on stderr for `total` steps (hidden with `--quiet` or off a terminal).
pub(crate) fn progress_bar(total: u64, quiet: bool, template: &str) -> ProgressBar {
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr())
    };
    bar.set_style(
        ProgressStyle::with_template(template).unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    bar
}

/// Reads an ONNX model file and loads it for `scenario`.
pub(crate) fn load_model(path: &Path, scenario: &Scenario) -> Result<QModel> {
    let bytes = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    Ok(QModel::from_bytes(
        &bytes,
        scenario,
        &path.display().to_string(),
    )?)
}

pub(crate) fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    std::fs::write(path, bytes).with_context(|| format!("writing {}", path.display()))
}

/// `all`, `8,9`, `0-7`, `0-3,8` -> path indices (sorted, unique).
pub(crate) fn parse_paths(s: &str) -> Result<Vec<usize>> {
    if s.trim() == "all" {
        return Ok((0..flight::N_PATHS).collect());
    }
    let mut out = Vec::new();
    for part in s.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        if let Some((a, b)) = part.split_once('-') {
            let (a, b): (usize, usize) = (
                a.trim()
                    .parse()
                    .with_context(|| format!("`{part}`: not a range like 0-7"))?,
                b.trim()
                    .parse()
                    .with_context(|| format!("`{part}`: not a range like 0-7"))?,
            );
            if a > b {
                bail!("`{part}`: range runs backwards");
            }
            out.extend(a..=b);
        } else {
            out.push(
                part.parse()
                    .with_context(|| format!("`{part}`: not a path index"))?,
            );
        }
    }
    out.sort_unstable();
    out.dedup();
    if out.is_empty() {
        bail!("no paths given (use `all`, `8,9` or `0-7`)");
    }
    if let Some(bad) = out.iter().find(|&&p| p >= flight::N_PATHS) {
        bail!(
            "path {bad} does not exist: paths are 0..{}",
            flight::N_PATHS - 1
        );
    }
    Ok(out)
}

/// `FROM:TO:STEP` -> the inclusive arithmetic sequence.
fn parse_range(s: &str) -> Result<Vec<f64>> {
    let parts: Vec<&str> = s.split(':').collect();
    let [a, b, step] = parts.as_slice() else {
        bail!("`{s}`: expected FROM:TO:STEP, e.g. -10:5:1");
    };
    let (a, b, step): (f64, f64, f64) = (
        a.trim()
            .parse()
            .with_context(|| format!("`{s}`: FROM is not a number"))?,
        b.trim()
            .parse()
            .with_context(|| format!("`{s}`: TO is not a number"))?,
        step.trim()
            .parse()
            .with_context(|| format!("`{s}`: STEP is not a number"))?,
    );
    if step.is_nan() || step <= 0.0 || !a.is_finite() || !b.is_finite() || b < a {
        bail!("`{s}`: need FROM <= TO and STEP > 0");
    }
    let n = ((b - a) / step + 1e-9).floor() as usize;
    if n > 1000 {
        bail!("`{s}`: more than 1000 values");
    }
    Ok((0..=n).map(|i| a + i as f64 * step).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn path_lists_and_ranges_parse() {
        assert_eq!(parse_paths("all").unwrap().len(), 10);
        assert_eq!(parse_paths("8,9").unwrap(), vec![8, 9]);
        assert_eq!(parse_paths("0-3,8").unwrap(), vec![0, 1, 2, 3, 8]);
        assert!(parse_paths("12").is_err());
        assert!(parse_paths("5-2").is_err());
    }

    #[test]
    fn sweep_ranges_are_inclusive() {
        assert_eq!(parse_range("-10:5:1").unwrap().len(), 16);
        assert_eq!(
            parse_range("0:6:1").unwrap(),
            vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
        );
        assert!(parse_range("3:1:1").is_err());
        assert!(parse_range("0:1").is_err());
    }
}
