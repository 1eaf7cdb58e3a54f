//! `uav-handover demo` and `bench`: the xApp and the emulator in one process on loopback.
//! `demo` runs each policy in turn and checks the closed loop against the emulator's ground
//! truth and against the offline evaluator flying the same UAVs ([`emulator::offline_kpis`]);
//! `bench` measures decisions per second and decision latency under load.

use std::path::PathBuf;
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use clap::Args;
use serde::Serialize;
use tokio_util::sync::CancellationToken;

use uav_handover::emulator::{self, EmulatorOptions, EmulatorReport, Speed};
use uav_handover::policy::{Artefacts, PolicyKind};
use uav_handover::radio::map::MapView;
use uav_handover::scenario::Scenario;
use uav_handover::sim::kpis::Kpis;
use uav_handover::wire::metric_names as names;
use uav_handover::xapp;

use super::common::write_file;
use super::emulate::{FlightArgs, bind_e2t, bind_oransc, fly, summary, write_json};
use super::serve::{loopback, named_runtime, runtime, start};

/// `demo` flags.
#[derive(Args, Debug, Clone)]
pub struct DemoArgs {
    /// The RIC the loop runs through: `e2t` (SD-RAN's E2T northbound gRPC, the default) or
    /// `oran-sc` (O-RAN SC: RMR with E2AP, the subscription and E2 managers' REST).
    #[arg(long, value_parser = ["e2t", "oran-sc"], default_value = "e2t")]
    pub ric: String,
    /// Policies to run the closed loop with, in turn (each in its own xApp, which keeps its
    /// radio map across the rounds). Default: map-planner, map-ddqn (where a model is shipped
    /// for the preset), ddqn, greedy, greedy-tuned. The oracle is flown offline only, as the
    /// table's floor.
    #[arg(long, value_delimiter = ',')]
    pub policies: Option<Vec<String>>,
    /// ONNX model for ddqn; default: the shipped one (embedded).
    #[arg(long, value_name = "FILE")]
    pub model: Option<PathBuf>,
    /// Rounds: the same UAVs fly their missions again, each round a new realisation. Round 1
    /// is unfamiliar (the xApp's map starts empty); later rounds fly on the map the earlier
    /// rounds' reports built.
    #[arg(long, default_value_t = 2)]
    pub rounds: usize,
    /// Write the table (per policy: closed loop, offline evaluator, agreement) as JSON.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// What to fly, and how.
    #[command(flatten)]
    pub flight: FlightArgs,
}

/// One policy's closed loop beside its offline twin, in one round.
#[derive(Debug, Clone, Serialize)]
pub struct DemoRow {
    /// The round (1: the first flight of every mission).
    pub round: usize,
    /// The policy.
    pub policy: String,
    /// Mean handovers per UAV, closed loop.
    pub handovers: f64,
    /// Mean outage, % of steps, closed loop.
    pub outage_pct: f64,
    /// Mean cost, closed loop.
    pub cost: f64,
    /// Mean handovers per UAV, offline evaluator.
    pub offline_handovers: f64,
    /// Mean cost, offline evaluator.
    pub offline_cost: f64,
    /// UAVs whose handovers and outage steps equal the offline evaluator's.
    pub agreeing: usize,
    /// UAVs flown.
    pub uavs: usize,
    /// Whether the xApp's acknowledged handovers equal the emulator's ground truth.
    pub ground_truth_match: bool,
}

/// One round's outcome: the closed loop, its offline twin, and whether the xApp subscribed to
/// a report every step (what the offline twin assumes; `UAV_HANDOVER_REPORT_PERIOD_MS` or a
/// `CONFIG_FILE` can change it).
type Round = (EmulatorReport, Vec<Kpis>, bool);

/// The emulator options of round `r` (0-based): the same UAVs and paths, realisations after
/// the earlier rounds' (`ceil(uavs / paths)` episodes a round).
fn round_options(o: &EmulatorOptions, r: usize) -> EmulatorOptions {
    let per_round = o.uavs.div_ceil(o.paths.len().max(1)) as u64;
    EmulatorOptions {
        episode: o.episode + r as u64 * per_round,
        ..o.clone()
    }
}

/// Runs `policy` in the closed loop for every round in one xApp (its radio map carries over),
/// each round beside its offline twin (for a map policy, on the map the earlier rounds' reports
/// build offline).
fn closed_loop(
    rt: &tokio::runtime::Runtime,
    s: &Scenario,
    a: &DemoArgs,
    policy: &str,
) -> Result<Vec<Round>> {
    // --model is the ddqn's file; the other learned kinds use their shipped model.
    let model = (policy == PolicyKind::Ddqn.as_str())
        .then(|| a.model.clone())
        .flatten();
    let mut serve = loopback(&a.flight, policy, model);
    rt.block_on(async {
        // The emulator serves its RIC on loopback ports, bound anew each round.
        let oran_sc = a.ric == "oran-sc";
        let mut first: Option<emulator::RicEndpoint>;
        let (mut e2t_addr, mut rmr_addr, mut rest_addr) =
            (String::new(), String::new(), String::new());
        let topology_dir = tempfile_dir()?;
        if oran_sc {
            let ep = bind_oransc("127.0.0.1:0", "127.0.0.1:0").await?;
            rmr_addr = ep.rmr_addr().to_string();
            rest_addr = ep.http_addr()?.to_string();
            point_at_oran_sc(&mut serve, &ep, s, &a.flight, &topology_dir)?;
            first = Some(ep.into());
        } else {
            let ep = bind_e2t("127.0.0.1:0").await?;
            e2t_addr = ep.local_addr()?.to_string();
            first = Some(ep.into());
            serve.e2t = Some(e2t_addr.clone());
        }
        let (shared, listeners) = start(&serve).await?;
        let http = listeners.http.local_addr()?.to_string();
        let cancel = CancellationToken::new();
        let server = tokio::spawn(xapp::run(shared.clone(), listeners, cancel.clone()));
        let base = a.flight.options(s, http)?;
        let every_step =
            (f64::from(shared.config.report_period_ms) - s.uav.step_s * 1000.0).abs() < 0.5;
        let mut out = Vec::new();
        let mut flown = Vec::new();
        for r in 0..a.rounds {
            let o = round_options(&base, r);
            let endpoint: emulator::RicEndpoint = match first.take() {
                Some(ep) => ep,
                None if oran_sc => bind_oransc(&rmr_addr, &rest_addr).await?.into(),
                None => bind_e2t(&e2t_addr).await?.into(),
            };
            let mut artefacts = shared.artefacts().clone();
            if shared.policy.uses_map() {
                let map = emulator::flown_map(s, &flown, shared.params.l3_filter_k)?;
                artefacts.radio_map = Some(Arc::new(map) as Arc<dyn MapView>);
            }
            let offline = emulator::offline_kpis(s, &o, shared.policy, &artefacts)
                .context("the offline evaluator's twin of the fleet")?;
            let report = fly(s, o.clone(), endpoint, a.flight.quiet).await;
            match report {
                Ok(rep) => out.push((rep, offline, every_step)),
                Err(e) => {
                    cancel.cancel();
                    let _ = server.await;
                    return Err(e);
                }
            }
            flown.push(o);
        }
        cancel.cancel();
        let _ = server.await;
        anyhow::Ok(out)
    })
}

/// Points the loopback xApp at the emulator's O-RAN SC endpoints `ep`: its subscription and E2
/// managers, e2term's RMR port, and a topology file (written in `dir`) naming the emulated
/// nodes by inventory name; paced (and audited every 100 ms) at `--speed max`.
fn point_at_oran_sc(
    serve: &mut super::serve::ServeArgs,
    ep: &emulator::oransc::OranScEndpoint,
    s: &Scenario,
    flight: &FlightArgs,
    dir: &std::path::Path,
) -> Result<()> {
    let layout = emulator::node_cells(flight.e2_nodes, s.cells.len());
    let topo = emulator::oransc::topology(&layout, &uav_handover::e2::CellTable::new(s));
    let path = dir.join("topology.json");
    std::fs::write(&path, serde_json::to_vec_pretty(&topo)?)
        .with_context(|| format!("writing {}", path.display()))?;
    serve.oran_sc = Some(ep.http_addr()?.to_string());
    serve.rmr_e2term = Some(ep.rmr_addr().to_string());
    serve.rmr_listen = Some("127.0.0.1:0".into());
    serve.topology_file = Some(path);
    serve.oran_sc_client_host = Some("127.0.0.1".into());
    serve.oran_sc_notify_listen = Some("127.0.0.1:0".into());
    serve.oran_sc_emulated = flight.speed == uav_handover::emulator::options::Speed::Max;
    Ok(())
}

/// A fresh directory for the demo's generated files (the O-RAN SC topology), removed at exit
/// of the process's temporary area by the OS.
fn tempfile_dir() -> Result<std::path::PathBuf> {
    let d = std::env::temp_dir().join(format!("uav-handover-demo-{}", std::process::id()));
    std::fs::create_dir_all(&d).with_context(|| format!("creating {}", d.display()))?;
    Ok(d)
}

/// `uav-handover demo`: the xApp and the emulator in one process on loopback, once per policy
/// and round, each run checked against the emulator's ground truth and, where the loop is
/// deterministic (`--speed max`, no handover delay, a report every step, no faults), against
/// the offline evaluator on the same realisations. The oracle, flown offline on the same
/// realisations, is the floor.
pub fn demo(a: DemoArgs) -> Result<()> {
    let s = a.flight.scenario()?;
    if a.rounds == 0 {
        bail!("--rounds: at least 1");
    }
    let rt = runtime()?;
    let mut rows = Vec::new();
    let mut last_metrics = String::new();
    let mut every_step = true;
    let policies = a.policies.clone().unwrap_or_else(|| {
        let mut p = vec![PolicyKind::MapPlanner];
        if uav_handover::models::embedded(PolicyKind::MapDdqn, s.radio.preset).is_some() {
            p.push(PolicyKind::MapDdqn);
        }
        p.extend([
            PolicyKind::Ddqn,
            PolicyKind::Greedy,
            PolicyKind::GreedyTuned,
        ]);
        p.into_iter().map(|k| k.as_str().to_string()).collect()
    });
    for p in &policies {
        for (r, (report, offline, each)) in closed_loop(&rt, &s, &a, p)?.into_iter().enumerate() {
            every_step &= each;
            let closed: Vec<&Kpis> = report.uavs.iter().map(|u| &u.kpis).collect();
            let open: Vec<&Kpis> = offline.iter().collect();
            rows.push(DemoRow {
                round: r + 1,
                policy: p.clone(),
                handovers: mean(&closed, |k| k.handovers as f64),
                outage_pct: mean(&closed, |k| k.outage_pct),
                cost: mean(&closed, |k| k.cost),
                offline_handovers: mean(&open, |k| k.handovers as f64),
                offline_cost: mean(&open, |k| k.cost),
                agreeing: emulator::report::agreeing(&report.uavs, &offline),
                uavs: report.uavs.len(),
                ground_truth_match: report.ground_truth_match,
            });
            eprintln!(
                "{p} round {}: {}",
                r + 1,
                summary(&report)
                    .lines()
                    .find(|l| l.contains(" UE decisions in "))
                    .unwrap_or("")
            );
            last_metrics = report.metrics_text.clone();
        }
    }
    // The floor: the oracle on the same realisations, offline (it needs the future).
    let floor: Vec<(usize, f64, f64)> = (0..a.rounds)
        .map(|r| {
            let o = round_options(&a.flight.options(&s, String::new())?, r);
            let k = emulator::offline_kpis(&s, &o, PolicyKind::Oracle, &Artefacts::none())?;
            let ks: Vec<&Kpis> = k.iter().collect();
            anyhow::Ok((
                r + 1,
                mean(&ks, |k| k.handovers as f64),
                mean(&ks, |k| k.cost),
            ))
        })
        .collect::<Result<_>>()?;
    println!(
        "closed loop over loopback gRPC/HTTP, preset {}, {} UAVs, paths {}, realisation {}, {} round(s):",
        s.radio.preset, a.flight.uavs, a.flight.paths, a.flight.episode, a.rounds
    );
    println!(
        "                                 closed loop            |  offline evaluator  | UAVs    | xApp counters"
    );
    println!(
        "round policy        handovers  outage %      cost   | handovers      cost | agreeing| = ground truth"
    );
    for r in &rows {
        println!(
            "{:>5} {:<13} {:>9.2} {:>9.2} {:>9.1} | {:>9.2} {:>9.1} | {:>3}/{:<3} | {}",
            r.round,
            r.policy,
            r.handovers,
            r.outage_pct,
            r.cost,
            r.offline_handovers,
            r.offline_cost,
            r.agreeing,
            r.uavs,
            if r.ground_truth_match { "yes" } else { "NO" },
        );
    }
    for (round, ho, cost) in &floor {
        println!(
            "{round:>5} {:<13} {:>9} {:>9} {:>9} | {ho:>9.2} {cost:>9.1} | (floor: offline, needs the future)",
            "oracle", "", "", ""
        );
    }
    println!("\n/metrics excerpt (last run):");
    let shown = [
        names::HANDOVER_COMMANDS_SENT_TOTAL,
        names::HANDOVER_COMMANDS_ACKNOWLEDGED_TOTAL,
        names::HANDOVER_COMMANDS_FAILED_TOTAL,
        names::OUTAGE_REPORTS_TOTAL,
        names::FALLBACK_DECISIONS_TOTAL,
        names::UE_DECISIONS_TOTAL,
        names::CONNECTED_E2_NODES_SAMPLE,
        names::ACTIVE_UAVS_SAMPLE,
        names::MAP_SQUARES_SAMPLE,
        names::MAP_REPORTS_TOTAL,
        names::MAP_DECISIONS_TOTAL,
    ];
    for line in last_metrics.lines().filter(|l| {
        !l.starts_with('#') && shown.iter().any(|n| l.split([' ', '{']).next() == Some(n))
    }) {
        println!("  {line}");
    }
    if let Some(p) = &a.json {
        write_file(p, serde_json::to_string_pretty(&rows)?.as_bytes())?;
    }
    if let Some(r) = rows.iter().find(|r| !r.ground_truth_match) {
        bail!(
            "{} round {}: the xApp's counters disagree with the emulator's ground truth",
            r.policy,
            r.round
        );
    }
    let deterministic = a.flight.speed == Speed::Max && a.flight.ho_delay_steps == 0;
    let faults = a.flight.reject_every.is_some()
        || a.flight.drop_node.is_some()
        || a.flight.drop_every.is_some();
    if deterministic && every_step && !faults {
        if let Some(r) = rows.iter().find(|r| r.agreeing != r.uavs) {
            bail!(
                "{} round {}: only {}/{} UAVs of the closed loop equal the offline evaluator's \
                 episode",
                r.policy,
                r.round,
                r.agreeing,
                r.uavs
            );
        }
    }
    Ok(())
}

/// The mean of `f` over `ks`.
fn mean(ks: &[&Kpis], f: impl Fn(&Kpis) -> f64) -> f64 {
    ks.iter().map(|k| f(k)).sum::<f64>() / ks.len().max(1) as f64
}

/// `bench` flags.
#[derive(Args, Debug, Clone)]
pub struct BenchArgs {
    /// The RIC the load runs through: `e2t` (SD-RAN, the default) or `oran-sc` (RMR, E2AP).
    #[arg(long, value_parser = ["e2t", "oran-sc"], default_value = "e2t")]
    pub ric: String,
    /// Policy the xApp runs.
    #[arg(long, default_value = "ddqn")]
    pub policy: String,
    /// Also fly every UAV through the offline evaluator and report how many agree with the
    /// closed loop (off by default: at 10,000 UAVs it adds seconds before the flight).
    #[arg(long)]
    pub check_offline: bool,
    /// ONNX model for ddqn; default: the shipped one (embedded).
    #[arg(long, value_name = "FILE")]
    pub model: Option<PathBuf>,
    /// Write `{"uavs", "ue_decisions_per_s", "decision_latency_p50_ms",
    /// "decision_latency_p99_ms", "handovers", "ground_truth_match", ...}` here.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// What to fly, and how.
    #[command(flatten)]
    pub flight: FlightArgs,
}

/// `uav-handover bench`: the xApp and the emulator in one process on loopback, many UAVs, as
/// fast as the xApp keeps up; prints sustained UE decisions per second and the xApp's decision
/// latency quantiles. A measurement, not a test: it fails only if the ground truth disagrees.
pub fn bench(a: BenchArgs) -> Result<()> {
    let s = a.flight.scenario()?;
    let mut serve = loopback(&a.flight, &a.policy, a.model.clone());
    // Each side on its own runtime, its threads named, so that each side's CPU time is its
    // threads' (`uav_handover::cpu`): the xApp's tasks (its streams, decoding, deciding,
    // controls) run on the xApp's workers, the emulator's on its own.
    const XAPP_THREADS: &str = "uav-xapp";
    const EMULATOR_THREADS: &str = "uav-emulator";
    uav_handover::cpu::split_by_threads(XAPP_THREADS, EMULATOR_THREADS);
    let xrt = named_runtime(XAPP_THREADS)?;
    let ert = named_runtime(EMULATOR_THREADS)?;
    let topology_dir = tempfile_dir()?;
    let ric: emulator::RicEndpoint = if a.ric == "oran-sc" {
        let ep = ert.block_on(bind_oransc("127.0.0.1:0", "127.0.0.1:0"))?;
        point_at_oran_sc(&mut serve, &ep, &s, &a.flight, &topology_dir)?;
        ep.into()
    } else {
        let e2t = ert.block_on(bind_e2t("127.0.0.1:0"))?;
        serve.e2t = Some(e2t.local_addr()?.to_string());
        e2t.into()
    };
    let (shared, listeners) = xrt.block_on(start(&serve))?;
    let http = listeners.http.local_addr()?.to_string();
    let cancel = CancellationToken::new();
    let server = xrt.spawn(xapp::run(shared.clone(), listeners, cancel.clone()));
    let o = a.flight.options(&s, http)?;
    let offline = if a.check_offline {
        Some(emulator::offline_kpis(
            &s,
            &o,
            shared.policy,
            shared.artefacts(),
        )?)
    } else {
        None
    };
    let (scenario, quiet) = (s.clone(), a.flight.quiet);
    // Spawned, not driven by `block_on`: on the emulator's workers, not this thread.
    let r = ert.block_on(async move {
        tokio::spawn(async move { fly(&scenario, o, ric, quiet).await }).await
    });
    cancel.cancel();
    let _ = xrt.block_on(server);
    let r = r.context("the emulator's flight task")??;
    println!(
        "bench: policy {}, {} UAVs, {} steps, {:?} speed, {:?} E2 nodes, RIC {}",
        a.policy, a.flight.uavs, r.steps, a.flight.speed, a.flight.e2_nodes, a.ric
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
    if let Some(k) = &offline {
        println!(
            "offline evaluator: {}/{} UAVs agree with the closed loop",
            emulator::report::agreeing(&r.uavs, k),
            r.uavs.len()
        );
    }
    if let Some(p) = &a.json {
        write_json(p, &r)?;
    }
    if !r.ground_truth_match {
        bail!("the xApp's counters disagree with the emulator's ground truth");
    }
    Ok(())
}
