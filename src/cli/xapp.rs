//! `serve`, `emulate` and `demo`: the xApp, the E2 node emulator, and both in one process.

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use clap::Args;
use tokio_util::sync::CancellationToken;

use uav_handover::emulator::{
    self, EmulatorOptions, EmulatorReport, Faults, NodeLayout, PlanFrame, Speed,
};
use uav_handover::policy::a3::A3;
use uav_handover::policy::ddqn::{QModel, QPolicy};
use uav_handover::policy::{self, Policy};
use uav_handover::radio::Channel;
use uav_handover::scenario::{Preset, Scenario};
use uav_handover::sim::kpis::Kpis;
use uav_handover::sim::{episode, prepared::PreparedPath};
use uav_handover::xapp::{self, Listeners, Shared, XappConfig};

/// `serve` flags; each overrides its configuration key.
#[derive(Args, Debug, Default, Clone)]
pub struct ServeArgs {
    /// xApp configuration TOML (keys in `config/xapp.toml`); `UAV_HANDOVER_<KEY>` environment
    /// variables and `CONFIG_FILE` (an O-RAN SC descriptor config with `controls`) also apply.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Scenario TOML (the network); default: the embedded `config/default.toml`.
    #[arg(long, value_name = "FILE")]
    pub scenario: Option<PathBuf>,
    /// Channel preset override: paper, 3gpp-umi, 3gpp-uma.
    #[arg(long)]
    pub preset: Option<Preset>,
    /// ONNX model for ddqn/dqn; default: the model shipped for the preset (embedded).
    #[arg(long, value_name = "FILE")]
    pub model: Option<PathBuf>,
    /// Policy: ddqn, dqn, a3, greedy, mop, planner.
    #[arg(long)]
    pub policy: Option<String>,
    /// E2 (gRPC) listen address (default 0.0.0.0:36421; port 0 = any free port).
    #[arg(long, value_name = "ADDR")]
    pub e2_listen: Option<String>,
    /// HTTP listen address (default 0.0.0.0:8080; port 0 = any free port).
    #[arg(long, value_name = "ADDR")]
    pub http_listen: Option<String>,
}

impl ServeArgs {
    /// The effective configuration and scenario.
    fn resolve(&self) -> Result<(XappConfig, Scenario)> {
        let descriptor = std::env::var_os("CONFIG_FILE").map(PathBuf::from);
        let mut c = XappConfig::load(self.config.as_deref(), descriptor.as_deref())?;
        if let Some(v) = &self.scenario {
            c.scenario = Some(v.clone());
        }
        if let Some(v) = self.preset {
            c.preset = Some(v);
        }
        if let Some(v) = &self.model {
            c.model = Some(v.clone());
        }
        if let Some(v) = &self.policy {
            c.policy = v.clone();
        }
        if let Some(v) = &self.e2_listen {
            c.e2_listen = v.clone();
        }
        if let Some(v) = &self.http_listen {
            c.http_listen = v.clone();
        }
        let mut s = match &c.scenario {
            Some(p) => Scenario::load(p)?,
            None => Scenario::default_scenario(),
        };
        if let Some(p) = c.preset {
            s.radio.preset = p;
        }
        Ok((c, s))
    }
}

/// The model for `config` (file, or embedded for the preset), when the policy needs one.
fn model_for(c: &XappConfig, s: &Scenario) -> Result<Option<QModel>> {
    if !matches!(c.policy.as_str(), "ddqn" | "dqn") {
        return Ok(None);
    }
    if let Some(p) = &c.model {
        return Ok(Some(crate::load_model(p, s)?));
    }
    match uav_handover::models::embedded_ddqn(s.radio.preset) {
        Some((bytes, label)) => Ok(Some(QModel::from_bytes(bytes, s, label)?)),
        None => bail!(
            "no model is shipped for preset {}: pass --model FILE (see `uav-handover train`)",
            s.radio.preset
        ),
    }
}

/// Builds the xApp's state and binds its listeners.
async fn start(args: &ServeArgs) -> Result<(Arc<Shared>, Listeners)> {
    let (c, s) = args.resolve()?;
    let model = model_for(&c, &s)?;
    let shared = Shared::new(c.clone(), s, model)?;
    let e2 = tokio::net::TcpListener::bind(&c.e2_listen)
        .await
        .with_context(|| format!("e2_listen: cannot bind {}", c.e2_listen))?;
    let http = tokio::net::TcpListener::bind(&c.http_listen)
        .await
        .with_context(|| format!("http_listen: cannot bind {}", c.http_listen))?;
    Ok((shared, Listeners { e2, http }))
}

fn runtime() -> Result<tokio::runtime::Runtime> {
    tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .context("starting the async runtime")
}

/// `uav-handover serve`.
pub fn serve(args: ServeArgs) -> Result<()> {
    runtime()?.block_on(async {
        let (shared, listeners) = start(&args).await?;
        let cancel = CancellationToken::new();
        let c = cancel.clone();
        tokio::spawn(async move {
            let _ = tokio::signal::ctrl_c().await;
            tracing::info!("Ctrl-C: shutting down");
            c.cancel();
        });
        xapp::run(shared, listeners, cancel).await?;
        Ok(())
    })
}

/// `emulate` flags.
#[derive(Args, Debug, Clone)]
pub struct EmulateArgs {
    /// The xApp's E2 endpoint.
    #[arg(long, value_name = "HOST:PORT", default_value = "127.0.0.1:36421")]
    pub xapp: String,
    /// The xApp's HTTP (A1-EI, metrics) endpoint.
    #[arg(long, value_name = "HOST:PORT", default_value = "127.0.0.1:8080")]
    pub http: String,
    #[command(flatten)]
    pub flight: FlightArgs,
    /// Write the report (figures, per-UAV ground truth) as JSON.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
}

/// What to fly, shared by `emulate` and `demo`.
#[derive(Args, Debug, Clone)]
pub struct FlightArgs {
    /// Scenario, preset and flight-plan seed (must match the xApp's network).
    #[command(flatten)]
    pub scenario: crate::ScenarioArgs,
    /// Number of UAVs; UAV u flies path u mod (number of paths).
    #[arg(long, default_value_t = 10)]
    pub uavs: usize,
    /// Paths: `all`, `8,9`, `0-7`.
    #[arg(long, default_value = "all")]
    pub paths: String,
    /// realtime (one report period per step) or max (paced by the xApp, deterministic).
    #[arg(long, value_enum, default_value_t = Speed::Max)]
    pub speed: Speed,
    /// One E2 node per cell, or one for all.
    #[arg(long, value_enum, default_value_t = NodeLayout::PerCell)]
    pub e2_nodes: NodeLayout,
    /// Steps between a handover command and its execution (0: from the next step).
    #[arg(long, default_value_t = 0)]
    pub ho_delay_steps: usize,
    /// Stop each flight after this many steps.
    #[arg(long)]
    pub max_steps: Option<usize>,
    /// First realisation (episode) index.
    #[arg(long, default_value_t = 0)]
    pub episode: u64,
    /// World seed; default: the scenario's.
    #[arg(long)]
    pub world_seed: Option<u64>,
    /// Per-flight seed; default: the scenario's.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Frame of the posted flight plans.
    #[arg(long, value_enum, default_value_t = PlanFrame::Wgs84)]
    pub plan_frame: PlanFrame,
    /// Fault: refuse every N-th valid handover command (E2 node overload).
    #[arg(long, value_name = "N")]
    pub reject_every: Option<u32>,
    /// Fault: drop node N's stream at step S and reconnect it, `N@S`.
    #[arg(long, value_name = "N@S")]
    pub drop_node: Option<String>,
    /// Split each node's reports of a step into indications of at most N UEs (0: one
    /// indication per node and step).
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub ues_per_indication: usize,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

impl FlightArgs {
    fn scenario(&self) -> Result<Scenario> {
        self.scenario.load()
    }

    fn options(&self, s: &Scenario, xapp_e2: String, xapp_http: String) -> Result<EmulatorOptions> {
        let drop_node_at = match &self.drop_node {
            None => None,
            Some(v) => {
                let (n, t) = v.split_once('@').with_context(|| {
                    format!("--drop-node `{v}`: expected NODE@STEP, e.g. 0@100")
                })?;
                Some((
                    n.trim()
                        .parse()
                        .with_context(|| format!("--drop-node `{v}`: bad node"))?,
                    t.trim()
                        .parse()
                        .with_context(|| format!("--drop-node `{v}`: bad step"))?,
                ))
            }
        };
        Ok(EmulatorOptions {
            xapp_e2,
            xapp_http,
            uavs: self.uavs,
            paths: crate::parse_paths(&self.paths)?,
            speed: self.speed,
            layout: self.e2_nodes,
            ho_delay_steps: self.ho_delay_steps,
            max_steps: self.max_steps,
            episode: self.episode,
            world_seed: self.world_seed.unwrap_or(s.seeds.world_seed),
            seed: self.seed.unwrap_or(s.seeds.seed),
            plan_frame: self.plan_frame,
            faults: Faults {
                reject_every: self.reject_every,
                drop_node_at,
                unknown_ue: None,
            },
            ue_prefix: "uav-".into(),
            flight_seed: self.scenario.flight_seed,
            ues_per_indication: self.ues_per_indication,
        })
    }
}

async fn fly(s: &Scenario, o: EmulatorOptions, quiet: bool) -> Result<EmulatorReport> {
    let bar = crate::progress_bar(
        1,
        quiet,
        "{prefix} [{elapsed_precise}] {bar:30} step {pos}/{len} {per_sec}",
    );
    bar.set_prefix(format!("{} UAVs", o.uavs));
    let b = bar.clone();
    let progress = move |t: usize, total: usize| {
        b.set_length(total as u64);
        b.set_position(t as u64);
    };
    let r = emulator::run(s, o, CancellationToken::new(), &progress).await;
    bar.finish_and_clear();
    Ok(r?)
}

fn summary(r: &EmulatorReport) -> String {
    let mut s = emulator::table(r);
    let refused: u64 = r.commands_refused.values().sum();
    s += &format!(
        "handovers applied {} | xApp acknowledged {} | refused {} (xApp failed {}) | ground truth {}\n",
        r.handovers_applied,
        r.xapp_acknowledged,
        refused,
        r.xapp_failed,
        if r.ground_truth_match {
            "MATCHES"
        } else {
            "DOES NOT MATCH"
        }
    );
    s += &format!(
        "{} UE decisions in {:.2} s: {:.0} decisions/s; decision latency p50 {} ms, p99 {} ms\n",
        r.xapp_ue_decisions,
        r.flight_wall_s,
        r.ue_decisions_per_s,
        r.decision_latency_p50_ms
            .map_or("-".into(), |v| format!("{v:.3}")),
        r.decision_latency_p99_ms
            .map_or("-".into(), |v| format!("{v:.3}")),
    );
    s
}

fn write_json(path: &std::path::Path, r: &EmulatorReport) -> Result<()> {
    let v = serde_json::json!({
        "uavs": r.options.uavs,
        "ue_decisions_per_s": r.ue_decisions_per_s,
        "decision_latency_p50_ms": r.decision_latency_p50_ms,
        "decision_latency_p99_ms": r.decision_latency_p99_ms,
        "handovers": r.handovers_applied,
        "ground_truth_match": r.ground_truth_match,
        "steps": r.steps,
        "flight_wall_s": r.flight_wall_s,
        "xapp_acknowledged": r.xapp_acknowledged,
        "commands_refused": r.commands_refused,
        "options": r.options,
        "per_uav": r.uavs,
    });
    crate::write_file(path, serde_json::to_string_pretty(&v)?.as_bytes())
}

/// `uav-handover emulate`.
pub fn emulate(a: EmulateArgs) -> Result<()> {
    let s = a.flight.scenario()?;
    let o = a.flight.options(&s, a.xapp.clone(), a.http.clone())?;
    let r = runtime()?.block_on(fly(&s, o, a.flight.quiet))?;
    print!("{}", summary(&r));
    if let Some(p) = &a.json {
        write_json(p, &r)?;
    }
    if !r.ground_truth_match {
        bail!(
            "the xApp acknowledged {} handovers, the emulator executed {}",
            r.xapp_acknowledged,
            r.handovers_applied
        );
    }
    Ok(())
}

/// `demo` flags.
#[derive(Args, Debug, Clone)]
pub struct DemoArgs {
    /// Policies to run the closed loop with, in turn.
    #[arg(long, value_delimiter = ',', default_value = "ddqn,a3")]
    pub policies: Vec<String>,
    /// ONNX model for ddqn; default: the shipped one (embedded).
    #[arg(long, value_name = "FILE")]
    pub model: Option<PathBuf>,
    #[command(flatten)]
    pub flight: FlightArgs,
}

/// `uav-handover demo`: the xApp and the emulator in one process on loopback, once per policy,
/// each run checked against the emulator's ground truth and against the offline evaluator on
/// the same realisations.
pub fn demo(a: DemoArgs) -> Result<()> {
    let s = a.flight.scenario()?;
    let rt = runtime()?;
    let mut rows = Vec::new();
    let mut last_metrics = String::new();
    let mut all_ok = true;
    for p in &a.policies {
        let serve = ServeArgs {
            scenario: a.flight.scenario.scenario.clone(),
            preset: a.flight.scenario.preset,
            model: a.model.clone(),
            policy: Some(p.clone()),
            e2_listen: Some("127.0.0.1:0".into()),
            http_listen: Some("127.0.0.1:0".into()),
            config: None,
        };
        let (report, offline) = rt.block_on(async {
            let (shared, listeners) = start(&serve).await?;
            let e2 = listeners.e2.local_addr()?.to_string();
            let http = listeners.http.local_addr()?.to_string();
            let cancel = CancellationToken::new();
            let server = tokio::spawn(xapp::run(shared.clone(), listeners, cancel.clone()));
            let o = a.flight.options(&s, e2, http)?;
            let offline = offline_kpis(&s, &o, p, shared.model.clone())?;
            let r = fly(&s, o, a.flight.quiet).await;
            cancel.cancel();
            let _ = server.await;
            anyhow::Ok((r?, offline))
        })?;
        let agree = report
            .uavs
            .iter()
            .zip(&offline)
            .filter(|(u, k)| {
                u.kpis.handovers == k.handovers && u.kpis.outage_steps == k.outage_steps
            })
            .count();
        let closed: Vec<&Kpis> = report.uavs.iter().map(|u| &u.kpis).collect();
        let open: Vec<&Kpis> = offline.iter().collect();
        rows.push(format!(
            "{p:<8} {:>9.2} {:>9.2} {:>9.1} | {:>9.2} {:>9.1} | {:>3}/{:<3} | {}",
            mean(&closed, |k| k.handovers as f64),
            mean(&closed, |k| k.outage_pct),
            mean(&closed, |k| k.cost),
            mean(&open, |k| k.handovers as f64),
            mean(&open, |k| k.cost),
            agree,
            report.uavs.len(),
            if report.ground_truth_match {
                "yes"
            } else {
                "NO"
            },
        ));
        all_ok &= report.ground_truth_match;
        eprintln!("{p}: {}", summary(&report).lines().last().unwrap_or(""));
        last_metrics = report.metrics_text.clone();
    }
    println!(
        "closed loop over loopback gRPC/HTTP, preset {}, {} UAVs, paths {}, realisation {}:",
        s.radio.preset, a.flight.uavs, a.flight.paths, a.flight.episode
    );
    println!(
        "                    closed loop            |  offline evaluator  | UAVs    | xApp counters"
    );
    println!(
        "policy   handovers  outage %      cost   | handovers      cost | agreeing| = ground truth"
    );
    for r in rows {
        println!("{r}");
    }
    println!("\n/metrics excerpt (last run):");
    for line in last_metrics.lines().filter(|l| {
        !l.starts_with('#')
            && !l.contains("_bucket")
            && (l.contains("handover_commands")
                || l.contains("outage_reports")
                || l.contains("fallback")
                || l.contains("ue_decisions")
                || l.contains("connected_e2")
                || l.contains("active_uavs"))
    }) {
        println!("  {line}");
    }
    if !all_ok {
        bail!("the xApp's counters disagree with the emulator's ground truth");
    }
    Ok(())
}

/// The mean of `f` over `ks`.
fn mean(ks: &[&Kpis], f: impl Fn(&Kpis) -> f64) -> f64 {
    ks.iter().map(|k| f(k)).sum::<f64>() / ks.len().max(1) as f64
}

/// The offline evaluator's KPIs for every UAV of `o`, with the same policy and realisation.
fn offline_kpis(
    s: &Scenario,
    o: &EmulatorOptions,
    name: &str,
    model: Option<Arc<QModel>>,
) -> Result<Vec<Kpis>> {
    let params = s.handover_params();
    let channel = Channel::new(s, o.world_seed);
    let plans = uav_handover::flight::generator::generate(s, o.flight_seed);
    let mut prepared: HashMap<usize, PreparedPath> = HashMap::new();
    let mut out = Vec::with_capacity(o.uavs);
    for u in 0..o.uavs {
        let path = o.paths[u % o.paths.len()];
        let ep = o.episode + (u / o.paths.len()) as u64;
        let pp = prepared.entry(path).or_insert_with(|| {
            let mut pp = PreparedPath::new(&channel, &plans[path], params.step_s);
            if let Some(m) = o.max_steps {
                pp.world = pp.world.truncated(m);
                pp.positions = pp.positions[..m.min(pp.positions.len())].into();
            }
            pp
        });
        let real = pp.realise(&channel, o.seed, ep, 0);
        let mut pol: Box<dyn Policy> = match (&model, name) {
            (Some(m), "ddqn" | "dqn") => {
                let a3 = A3::new(
                    params.a3_offset_db,
                    params.margin_db,
                    params.timer_steps(params.ttt_s),
                );
                let n = if name == "ddqn" { "ddqn" } else { "dqn" };
                Box::new(QPolicy::new(n, m, a3)?)
            }
            _ => policy::build(name, &params)?,
        };
        let ctx = pp.context(s.cells.len(), &params, None);
        let r = episode::run(
            pol.as_mut(),
            &ctx,
            &real.true_sinr_db,
            &real.reported_sinr_db,
            false,
        )?;
        out.push(r.kpis);
    }
    Ok(out)
}

/// `bench` flags.
#[derive(Args, Debug, Clone)]
pub struct BenchArgs {
    /// Policy the xApp runs.
    #[arg(long, default_value = "ddqn")]
    pub policy: String,
    /// ONNX model for ddqn; default: the shipped one (embedded).
    #[arg(long, value_name = "FILE")]
    pub model: Option<PathBuf>,
    /// Write `{"uavs", "ue_decisions_per_s", "decision_latency_p50_ms",
    /// "decision_latency_p99_ms", "handovers", "ground_truth_match", ...}` here.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    #[command(flatten)]
    pub flight: FlightArgs,
}

/// `uav-handover bench`: the xApp and the emulator in one process on loopback, many UAVs, as
/// fast as the xApp keeps up; prints sustained UE decisions per second and the xApp's decision
/// latency quantiles. A measurement, not a test: it fails only if the ground truth disagrees.
pub fn bench(a: BenchArgs) -> Result<()> {
    let s = a.flight.scenario()?;
    let serve = ServeArgs {
        scenario: a.flight.scenario.scenario.clone(),
        preset: a.flight.scenario.preset,
        model: a.model.clone(),
        policy: Some(a.policy.clone()),
        e2_listen: Some("127.0.0.1:0".into()),
        http_listen: Some("127.0.0.1:0".into()),
        config: None,
    };
    let r = runtime()?.block_on(async {
        let (shared, listeners) = start(&serve).await?;
        let e2 = listeners.e2.local_addr()?.to_string();
        let http = listeners.http.local_addr()?.to_string();
        let cancel = CancellationToken::new();
        let server = tokio::spawn(xapp::run(shared, listeners, cancel.clone()));
        let o = a.flight.options(&s, e2, http)?;
        let r = fly(&s, o, a.flight.quiet).await;
        cancel.cancel();
        let _ = server.await;
        r
    })?;
    println!(
        "bench: policy {}, {} UAVs, {} steps, {:?} speed, {:?} E2 nodes",
        a.policy, a.flight.uavs, r.steps, a.flight.speed, a.flight.e2_nodes
    );
    print!(
        "{}",
        summary(&r)
            .lines()
            .skip_while(|l| !l.starts_with("handovers applied"))
            .collect::<Vec<_>>()
            .join("\n")
    );
    println!();
    if let Some(p) = &a.json {
        write_json(p, &r)?;
    }
    if !r.ground_truth_match {
        bail!("the xApp's counters disagree with the emulator's ground truth");
    }
    Ok(())
}
