//! `uav-handover evaluate`: paths x episodes x policies on shared realisations; the table,
//! JSON, per-episode CSV and plots.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Args;

use uav_handover::eval::{self, EvalOptions, Report};
use uav_handover::models;
use uav_handover::policy::ddqn::QModel;
use uav_handover::policy::{Artefacts, PolicyKind};
use uav_handover::radio::map::{MapView, RadioMap};

use super::common::{ScenarioArgs, load_model, parse_paths, parse_range, progress_bar, write_file};

/// Flags of `evaluate`.
#[derive(Args, Debug)]
pub struct EvaluateArgs {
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
    /// Policies, comma separated: greedy, greedy-tuned, a3, mop, planner, oracle, and the
    /// learned map-planner (alias rem-planner), ddqn, dqn, ddqn-ft, dqn-ft, ppo, a2c, ppo-ft,
    /// a2c-ft. Default: the
    /// baselines, map-planner (its maps are built in the run, see --prior-flights), ddqn when
    /// its model exists for the preset, and any policy named by --model.
    #[arg(long, value_delimiter = ',')]
    policies: Option<Vec<String>>,
    /// A learned policy's ONNX model, `NAME=FILE` (repeatable) or just `FILE` for ddqn. Default:
    /// `MODELS_DIR/<preset>/ddqn-global.onnx`, `dqn-global.onnx`, `ddqn-finetuned.onnx` (ddqn-ft),
    /// `dqn-finetuned.onnx` (dqn-ft), and likewise `ppo-*`, `a2c-*`.
    #[arg(long, value_name = "[NAME=]FILE")]
    model: Vec<String>,
    /// Where the shipped models and radio maps live. The default `models` is looked up in the
    /// working directory, then in the source tree the binary was built from, and the global
    /// DDQN falls back to the one embedded in the binary (each said in the log); a directory
    /// given here is used as it is.
    #[arg(long, value_name = "DIR", default_value = models::MODELS_DIR)]
    models_dir: PathBuf,
    /// A fixed radio map for map-planner (e.g. an xApp's saved map), instead of the maps built
    /// in the run from earlier flights.
    #[arg(long, value_name = "FILE")]
    radio_map: Option<PathBuf>,
    /// Familiarity: before each evaluated flight of a path, its map holds the reports of K
    /// earlier flights of that path (plus the mapping flights of --map-paths). A list gives one
    /// column each: `0,1,2,5`. 0 is the never-flown case; the main table uses the first.
    #[arg(long, value_delimiter = ',', default_value = "0", value_name = "K,...")]
    prior_flights: Vec<usize>,
    /// Paths whose mapping flights every map holds (the training paths).
    #[arg(long, default_value = "0-7")]
    map_paths: String,
    /// Mapping flights per path of --map-paths (their first training flights).
    #[arg(long, default_value_t = 1)]
    map_flights: usize,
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
    pub quiet: bool,
}

/// `dir`, or, when it is the default and absent from the working directory, the `models`
/// directory of the source tree this binary was built from (if it still exists).
fn models_dir(dir: &Path) -> PathBuf {
    if dir == Path::new(models::MODELS_DIR) && !dir.exists() {
        let built = Path::new(env!("CARGO_MANIFEST_DIR")).join(models::MODELS_DIR);
        if built.exists() {
            tracing::info!(
                "no {} here: reading the shipped artefacts from {}",
                models::MODELS_DIR,
                built.display()
            );
            return built;
        }
    }
    dir.to_path_buf()
}

/// `uav-handover evaluate`.
pub fn run(a: EvaluateArgs) -> Result<()> {
    let mut scenario = a.scenario.load()?;
    if let Some(th) = a.sinr_threshold {
        scenario.handover.sinr_threshold_db = th;
        let problems = scenario.validate();
        if !problems.is_empty() {
            bail!("--sinr-threshold: {}", problems.join("; "));
        }
    }
    let preset_dir = models_dir(&a.models_dir).join(scenario.radio.preset.as_str());
    // The embedded model stands in only for the default directory: a directory given with
    // --models-dir (e.g. a fresh training output) must hold its own models.
    let default_dir = a.models_dir == Path::new(models::MODELS_DIR);
    let embedded = |k: PolicyKind| {
        default_dir
            .then(|| models::embedded(k, scenario.radio.preset))
            .flatten()
    };
    let default_file = |k: PolicyKind| -> PathBuf {
        preset_dir.join(models::artefact_file(k).unwrap_or_default())
    };
    let mut model_files: Vec<(PolicyKind, PathBuf)> = Vec::new();
    for m in &a.model {
        let (name, file) = m
            .split_once('=')
            .map_or((PolicyKind::Ddqn.as_str(), m.as_str()), |(n, f)| (n, f));
        let kind = name
            .parse::<PolicyKind>()
            .ok()
            .filter(|k| k.uses_model())
            .with_context(|| {
                format!(
                    "--model {m}: `{name}` is not a model policy (ddqn, map-ddqn, dqn, ddqn-ft, \
                     dqn-ft, ppo, a2c, ppo-ft, a2c-ft)"
                )
            })?;
        model_files.push((kind, PathBuf::from(file)));
    }
    let policies: Vec<PolicyKind> = match &a.policies {
        Some(p) => p
            .iter()
            .map(|n| n.parse::<PolicyKind>())
            .collect::<Result<_, _>>()
            .context("--policies")?,
        None => {
            let mut p: Vec<PolicyKind> = PolicyKind::baselines().collect();
            for k in PolicyKind::ALL.into_iter().filter(|k| k.learned()) {
                let given = model_files.iter().any(|(n, _)| *n == k);
                let shipped = matches!(k, PolicyKind::Ddqn | PolicyKind::MapDdqn)
                    && (default_file(k).exists() || embedded(k).is_some());
                if given || shipped || k == PolicyKind::MapPlanner {
                    p.push(k);
                }
            }
            p
        }
    };
    let mut learned = Artefacts::none();
    if let Some(map_file) = a
        .radio_map
        .as_ref()
        .filter(|_| policies.iter().any(|k| k.uses_map()))
    {
        let text = std::fs::read_to_string(map_file)
            .with_context(|| format!("--radio-map: reading {}", map_file.display()))?;
        let map = RadioMap::from_json(&text, Some(&scenario.network_hash()))
            .with_context(|| format!("--radio-map {}", map_file.display()))?;
        learned.radio_map = Some(Arc::new(map) as Arc<dyn MapView>);
    }
    for &kind in policies.iter().filter(|k| k.uses_model()) {
        let given = model_files.iter().find(|(n, _)| *n == kind).map(|(_, f)| f);
        let file = given.cloned().unwrap_or_else(|| default_file(kind));
        let model = match embedded(kind) {
            Some((bytes, label)) if given.is_none() && !file.exists() => {
                tracing::info!("{kind}: no {} here, using the {label}", file.display());
                QModel::from_bytes(bytes, &scenario, label)?
            }
            _ => load_model(&file, &scenario).with_context(|| {
                format!(
                    "{kind}: loading the model (train one with `uav-handover train`, or pass \
                     --model {kind}=FILE, or --models-dir DIR holding <preset>/{})",
                    models::artefact_file(kind).unwrap_or_default()
                )
            })?,
        };
        learned.models.push((kind, Arc::new(model)));
    }
    let paths = parse_paths(&a.paths).context("--paths")?;
    let map_paths = parse_paths(&a.map_paths).context("--map-paths")?;
    if a.prior_flights.is_empty() {
        bail!("--prior-flights: give at least one level, e.g. 0 or 0,1,2,5");
    }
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
        prior_flights: a.prior_flights.clone(),
        map_paths,
        map_flights: a.map_flights,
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
