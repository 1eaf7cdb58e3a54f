//! `uav-handover emulate`: E2 nodes behind an emulated SD-RAN E2T, and UTM, flying UAVs
//! against a running xApp, and the flags `demo` and `bench` share with it.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::Args;
use tokio_util::sync::CancellationToken;

use uav_handover::emulator::{self, EmulatorOptions, EmulatorReport, Faults, NodeLayout, Speed};
use uav_handover::scenario::Scenario;
use uav_handover::wire::plan::PlanFrame;

use super::common::{ScenarioArgs, parse_paths, progress_bar, write_file};

/// `emulate` flags.
#[derive(Args, Debug, Clone)]
pub struct EmulateArgs {
    /// Where the emulator serves SD-RAN's E2T and topology APIs (it plays onos-e2t and
    /// onos-topo, ASN.1 APER payloads); start the xApp with `e2t_address` and `topo_address`
    /// set to it (`serve --e2t HOST:PORT`).
    #[arg(long, value_name = "HOST:PORT", default_value = "127.0.0.1:5150")]
    pub e2t_listen: String,
    /// The xApp's HTTP (A1-EI, metrics) endpoint; several replicas' separated by commas (the
    /// plans are posted to them in turn, each must hold them all before take-off, and their
    /// counters are summed).
    #[arg(long, value_name = "HOST:PORT[,...]", default_value = "127.0.0.1:8080")]
    pub http: String,
    /// The RIC to play: `e2t` (SD-RAN, on --e2t-listen) or `oran-sc` (e2term's RMR on
    /// --rmr-listen, the subscription and E2 managers on --oran-sc-listen).
    #[arg(long, value_parser = ["e2t", "oran-sc"], default_value = "e2t")]
    pub ric: String,
    /// O-RAN SC: where the subscription manager and the E2 manager serve (`serve --oran-sc`).
    #[arg(long, value_name = "HOST:PORT", default_value = "127.0.0.1:3800")]
    pub oran_sc_listen: String,
    /// O-RAN SC: e2term's RMR data port (`serve --rmr-e2term`).
    #[arg(long, value_name = "HOST:PORT", default_value = "127.0.0.1:38000")]
    pub rmr_listen: String,
    /// O-RAN SC: write the emulated nodes' topology (by inventory name) here, for the xApp's
    /// `--topology-file`, and exit.
    #[arg(long, value_name = "FILE")]
    pub topology_out: Option<PathBuf>,
    /// What to fly, and how.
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
    pub scenario: ScenarioArgs,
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
    /// Fault: drop node N at step S (E2T ends the xApp's subscription to it, UNAVAILABLE) and
    /// bring it back at once, `N@S`.
    #[arg(long, value_name = "N@S")]
    pub drop_node: Option<String>,
    /// Chaos: every N steps, drop the next node (in turn) and bring it back.
    #[arg(long, value_name = "N")]
    pub drop_every: Option<usize>,
    /// Split each node's reports of a step into indications of at most N UEs (0: one
    /// indication per node and step).
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub ues_per_indication: usize,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

impl FlightArgs {
    /// The scenario the flights are flown in.
    pub fn scenario(&self) -> Result<Scenario> {
        self.scenario.load()
    }

    /// The emulator options, against the xApp whose HTTP endpoint is `xapp_http`.
    pub fn options(&self, s: &Scenario, xapp_http: String) -> Result<EmulatorOptions> {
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
            xapp_http,
            uavs: self.uavs,
            paths: parse_paths(&self.paths)?,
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
                drop_every: self.drop_every,
                unknown_ue: None,
            },
            flight_seed: self.scenario.flight_seed,
            ues_per_indication: self.ues_per_indication,
        })
    }
}

/// Flies `o` against the xApp, the emulator serving E2T on `e2t`, with a progress bar unless
/// `quiet`.
pub async fn fly(
    s: &Scenario,
    o: EmulatorOptions,
    ric: impl Into<emulator::RicEndpoint>,
    quiet: bool,
) -> Result<EmulatorReport> {
    let bar = progress_bar(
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
    let r = emulator::run(s, o, ric, CancellationToken::new(), &progress).await;
    bar.finish_and_clear();
    Ok(r?)
}

/// Binds the emulator's E2T endpoint at `addr`, retrying for a second while a previous run's
/// listener on the same port is closing.
pub async fn bind_e2t(addr: &str) -> Result<emulator::e2t::E2tEndpoint> {
    let mut tries = 0;
    loop {
        match emulator::e2t::E2tEndpoint::bind(addr).await {
            Ok(ep) => return Ok(ep),
            Err(e) if tries < 50 && e.kind() == std::io::ErrorKind::AddrInUse => {
                tries += 1;
                tokio::time::sleep(std::time::Duration::from_millis(20)).await;
            }
            Err(e) => return Err(e).with_context(|| format!("--e2t-listen: cannot bind {addr}")),
        }
    }
}

/// Binds the emulator's O-RAN SC endpoints (e2term's RMR port `rmr`, the managers' REST port
/// `http`), retrying for a second while a previous run's listeners are closing.
pub async fn bind_oransc(rmr: &str, http: &str) -> Result<emulator::oransc::OranScEndpoint> {
    let mut tries = 0;
    loop {
        match emulator::oransc::OranScEndpoint::bind(rmr, http).await {
            Ok(ep) => return Ok(ep),
            Err(e) if tries < 50 && e.kind() == std::io::ErrorKind::AddrInUse => {
                tries += 1;
                tokio::time::sleep(std::time::Duration::from_millis(20)).await;
            }
            Err(e) => {
                return Err(e)
                    .with_context(|| format!("O-RAN SC endpoints: cannot bind {rmr}, {http}"));
            }
        }
    }
}

/// The ground-truth table and the run's figures.
pub fn summary(r: &EmulatorReport) -> String {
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
    s += &r.cpu.lines();
    s
}

/// Writes the run's figures and per-UAV ground truth as JSON.
pub fn write_json(path: &std::path::Path, r: &EmulatorReport) -> Result<()> {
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
        "cpu": r.cpu.per_decision_json(),
        "options": r.options,
        "per_uav": r.uavs,
    });
    write_file(path, serde_json::to_string_pretty(&v)?.as_bytes())
}

/// `uav-handover emulate`.
pub fn run(a: EmulateArgs) -> Result<()> {
    let s = a.flight.scenario()?;
    if let Some(p) = &a.topology_out {
        let layout = emulator::node_cells(a.flight.e2_nodes, s.cells.len());
        let topo = emulator::oransc::topology(&layout, &uav_handover::e2::CellTable::new(&s));
        std::fs::write(p, serde_json::to_vec_pretty(&topo)?)
            .with_context(|| format!("--topology-out: cannot write {}", p.display()))?;
        println!(
            "wrote the O-RAN SC topology of {} nodes to {}",
            topo.nodes.len(),
            p.display()
        );
        return Ok(());
    }
    let o = a.flight.options(&s, a.http.clone())?;
    let r = super::serve::runtime()?.block_on(async {
        if a.ric == "oran-sc" {
            let ep = bind_oransc(&a.rmr_listen, &a.oran_sc_listen).await?;
            fly(&s, o, ep, a.flight.quiet).await
        } else {
            let e2t = bind_e2t(&a.e2t_listen).await?;
            fly(&s, o, e2t, a.flight.quiet).await
        }
    })?;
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
