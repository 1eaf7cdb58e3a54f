//! The E2 node emulator: flies UAVs along flight plans through the channel simulator, plays the
//! E2 nodes (KPM indications every report period, handover commands applied after a delay and
//! acknowledged, or refused with a cause) and UTM (posts every plan as an A1-EI job result
//! before take-off), and keeps the ground truth with the evaluator's KPI code.
//!
//! UAV `u` flies path `paths[u % n]` in realisation `episode + u / n` (the evaluator's stream
//! `(seed, path, episode, 0)`), so with `--ho-delay-steps 0` and `--speed max` (paced: each
//! step waits until the xApp has handled its indications) a closed-loop run reproduces the
//! evaluator's episode exactly. At the end the emulator reads the xApp's `/metrics` and checks
//! that its acknowledged handovers equal the handovers applied here.

pub mod node;

use std::collections::HashMap;
use std::sync::Arc;
use std::time::{Duration, Instant};

use http_body_util::{BodyExt, Full};
use hyper::body::Bytes;
use serde::Serialize;
use tokio::sync::mpsc;
use tokio_util::sync::CancellationToken;

use crate::e2::{self, Cgi, pb};
use crate::flight::geo::LocalFrame;
use crate::flight::{self, FlightPlan};
use crate::radio::{Channel, Realisation};
use crate::scenario::Scenario;
use crate::sim::episode::initial_cell;
use crate::sim::kpis::{KpiCounter, Kpis};
use crate::sim::prepared::PreparedPath;
use crate::xapp::metrics::{histogram_quantile, sample};
use node::{NodeEvent, NodeHandle};

/// How fast simulated time runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Serialize)]
pub enum Speed {
    /// One report period of wall time per step.
    Realtime,
    /// As fast as the xApp keeps up: each step waits for the xApp to have handled it.
    Max,
}

/// How the cells map onto E2 nodes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Serialize)]
pub enum NodeLayout {
    /// One E2 node (gNB) per cell, each declaring the others as neighbours.
    PerCell,
    /// One E2 node serving every cell.
    Single,
}

/// Frame of the posted flight plans.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Serialize)]
pub enum PlanFrame {
    /// WGS84 latitude, longitude, altitude.
    Wgs84,
    /// The scenario's local frame, metres.
    Local,
}

/// Faults to inject, for tests and demonstrations.
#[derive(Debug, Clone, Default, Serialize)]
pub struct Faults {
    /// Refuse every n-th valid handover command with `e2-node/control-processing-overload`.
    pub reject_every: Option<u32>,
    /// Drop node `.0`'s stream at step `.1` and reconnect it (new E2 setup) at once.
    pub drop_node_at: Option<(usize, usize)>,
    /// Before take-off, send one indication with a report of this unknown UE id.
    pub unknown_ue: Option<String>,
}

/// What to emulate.
#[derive(Debug, Clone, Serialize)]
pub struct EmulatorOptions {
    /// The xApp's E2 endpoint, HOST:PORT.
    pub xapp_e2: String,
    /// The xApp's HTTP endpoint, HOST:PORT.
    pub xapp_http: String,
    /// Number of UAVs.
    pub uavs: usize,
    /// Paths flown, in turn.
    pub paths: Vec<usize>,
    /// Simulated-time speed.
    pub speed: Speed,
    /// Cells to nodes.
    pub layout: NodeLayout,
    /// Steps between a command's arrival and its execution (0: from the next step).
    pub ho_delay_steps: usize,
    /// Stop every flight after this many steps.
    pub max_steps: Option<usize>,
    /// First realisation index.
    pub episode: u64,
    /// World seed (the city).
    pub world_seed: u64,
    /// Per-flight seed.
    pub seed: u64,
    /// Frame of the posted plans.
    pub plan_frame: PlanFrame,
    /// Faults.
    pub faults: Faults,
    /// UE id prefix (`uav-0000`, ...).
    pub ue_prefix: String,
    /// Seed of the flight-plan generator (the evaluator's `--flight-seed`).
    pub flight_seed: u64,
    /// Split a node's reports of one step into indications of at most this many UEs (0: one
    /// indication per node and step).
    pub ues_per_indication: usize,
}

/// Why the emulation failed.
#[derive(Debug, thiserror::Error)]
pub enum EmulatorError {
    /// A node could not come up.
    #[error(transparent)]
    Node(#[from] node::NodeError),
    /// The xApp's HTTP endpoint failed.
    #[error("xApp HTTP at {addr}: {detail}")]
    Http {
        /// Address.
        addr: String,
        /// What happened.
        detail: String,
    },
    /// Bad options.
    #[error("{0}")]
    Options(String),
    /// The xApp stopped answering.
    #[error("{0}")]
    Stalled(String),
}

/// One UAV's ground truth.
#[derive(Debug, Clone, Serialize)]
pub struct UavOutcome {
    /// UE id.
    pub ue_id: String,
    /// Path flown.
    pub path: usize,
    /// Realisation index.
    pub episode: u64,
    /// KPIs, as the evaluator counts them.
    pub kpis: Kpis,
    /// Serving cell at every step.
    #[serde(skip)]
    pub serving: Vec<usize>,
}

/// The run's result.
#[derive(Debug, Clone, Serialize)]
pub struct EmulatorReport {
    /// The options.
    pub options: EmulatorOptions,
    /// Per UAV.
    pub uavs: Vec<UavOutcome>,
    /// Steps simulated.
    pub steps: usize,
    /// Handovers applied (sum over UAVs).
    pub handovers_applied: u64,
    /// Commands refused, by cause.
    pub commands_refused: HashMap<String, u64>,
    /// UE reports sent.
    pub ue_reports_sent: u64,
    /// Wall time of the flight loop, s.
    pub flight_wall_s: f64,
    /// The xApp's `uav_handover_handover_commands_acknowledged_total` gained during the run.
    pub xapp_acknowledged: f64,
    /// The xApp's failed commands (all causes).
    pub xapp_failed: f64,
    /// The xApp's UE decisions during the run.
    pub xapp_ue_decisions: f64,
    /// UE decisions per second of flight wall time.
    pub ue_decisions_per_s: f64,
    /// Decision latency p50 from the xApp's histogram (over the xApp's lifetime), ms.
    pub decision_latency_p50_ms: Option<f64>,
    /// Decision latency p99, ms.
    pub decision_latency_p99_ms: Option<f64>,
    /// Whether the xApp's counters equal the ground truth.
    pub ground_truth_match: bool,
    /// The `/metrics` text read at the end.
    #[serde(skip)]
    pub metrics_text: String,
}

/// One UAV in flight.
struct Uav {
    ue_id: String,
    path: usize,
    episode: u64,
    len: usize,
    real: Realisation,
    serving: usize,
    kpi: KpiCounter,
    /// A command accepted: (step it takes effect, target, node it came through, its request id).
    pending: Option<(usize, usize, usize, pb::RicRequestId)>,
    trace: Vec<usize>,
}

/// A minimal HTTP/1.1 client for the xApp's REST side.
struct Http {
    addr: String,
    client: hyper_util::client::legacy::Client<
        hyper_util::client::legacy::connect::HttpConnector,
        Full<Bytes>,
    >,
}

impl Http {
    fn new(addr: &str) -> Self {
        let client =
            hyper_util::client::legacy::Client::builder(hyper_util::rt::TokioExecutor::new())
                .build_http();
        Http {
            addr: addr.to_string(),
            client,
        }
    }

    async fn request(
        &self,
        method: hyper::Method,
        path: &str,
        body: Vec<u8>,
    ) -> Result<(u16, String), EmulatorError> {
        let err = |d: String| EmulatorError::Http {
            addr: self.addr.clone(),
            detail: d,
        };
        let req = hyper::Request::builder()
            .method(method)
            .uri(format!("http://{}{path}", self.addr))
            .header("content-type", "application/json")
            .body(Full::new(Bytes::from(body)))
            .map_err(|e| err(e.to_string()))?;
        let resp = self.client.request(req).await.map_err(|e| {
            err(format!(
                "{path}: {e} (is the xApp running? start it with `uav-handover serve`, \
                     or run both with `uav-handover demo`)"
            ))
        })?;
        let status = resp.status().as_u16();
        let bytes = resp
            .into_body()
            .collect()
            .await
            .map_err(|e| err(e.to_string()))?
            .to_bytes();
        Ok((status, String::from_utf8_lossy(&bytes).into_owned()))
    }

    async fn metrics(&self) -> Result<String, EmulatorError> {
        let (code, text) = self
            .request(hyper::Method::GET, "/metrics", Vec::new())
            .await?;
        if code != 200 {
            return Err(EmulatorError::Http {
                addr: self.addr.clone(),
                detail: format!("/metrics answered {code}"),
            });
        }
        Ok(text)
    }
}

/// The A1-EI `utm.flightplan.v1` body of `plan` for `ue_id`, starting at `t0_unix_ns`.
pub fn plan_message(
    plan: &FlightPlan,
    ue_id: &str,
    t0_unix_ns: i128,
    frame: PlanFrame,
    scenario: &Scenario,
) -> serde_json::Value {
    let lf = LocalFrame::new(scenario.area.origin_lat_deg, scenario.area.origin_lon_deg);
    let t_first = plan.waypoints.first().map_or(0.0, |w| w.t_s);
    let wps: Vec<serde_json::Value> = plan
        .waypoints
        .iter()
        .map(|w| {
            let t = crate::xapp::sessions::rfc3339(
                t0_unix_ns + ((w.t_s - t_first) * 1e9).round() as i128,
            );
            match frame {
                PlanFrame::Wgs84 => {
                    let (lat, lng, alt) = lf.to_wgs84(&w.position());
                    serde_json::json!({"lat": lat, "lng": lng, "alt_m": alt, "time": t})
                }
                PlanFrame::Local => {
                    serde_json::json!({"x": w.x_m, "y": w.y_m, "z": w.z_m, "time": t})
                }
            }
        })
        .collect();
    serde_json::json!({"ue_id": ue_id, "flight_id": format!("{}-path{}", ue_id, plan.id), "waypoints": wps})
}

/// Runs the emulation against the xApp at `o.xapp_e2` / `o.xapp_http`; `progress` is called
/// with (step, total steps) now and then.
pub async fn run(
    scenario: &Scenario,
    o: EmulatorOptions,
    cancel: CancellationToken,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<EmulatorReport, EmulatorError> {
    let n_cells = scenario.cells.len();
    if o.uavs == 0 || o.paths.is_empty() {
        return Err(EmulatorError::Options(
            "at least one UAV and one path are needed".into(),
        ));
    }
    let plans = flight::generator::generate(scenario, o.flight_seed);
    for &p in &o.paths {
        if p >= plans.len() {
            return Err(EmulatorError::Options(format!(
                "path {p} does not exist (paths 0-{})",
                plans.len() - 1
            )));
        }
    }
    if o.faults.reject_every == Some(0) {
        return Err(EmulatorError::Options(
            "--reject-every 0: give N >= 1 (every N-th command is refused)".into(),
        ));
    }
    let params = scenario.handover_params();
    let step_ms = (params.step_s * 1000.0).round() as i64;
    // Collection time of step t, ms after take-off (rounded per step: no drift).
    let at_ms = |t: usize| (t as f64 * params.step_s * 1000.0).round() as i64;

    // The world along every path, once; then each UAV's realisation.
    let channel = Channel::new(scenario, o.world_seed);
    let mut prepared: HashMap<usize, PreparedPath> = HashMap::new();
    for &p in &o.paths {
        if let std::collections::hash_map::Entry::Vacant(e) = prepared.entry(p) {
            let mut pp = PreparedPath::new(&channel, &plans[p], params.step_s);
            if let Some(m) = o.max_steps {
                pp.world = pp.world.truncated(m);
                pp.positions = pp.positions[..m.min(pp.positions.len())].into();
            }
            e.insert(pp);
        }
    }
    let mut uavs: Vec<Uav> = (0..o.uavs)
        .map(|u| {
            let path = o.paths[u % o.paths.len()];
            let episode = o.episode + (u / o.paths.len()) as u64;
            let pp = &prepared[&path];
            let real = pp.realise(&channel, o.seed, episode, 0);
            let len = real.true_sinr_db.steps();
            Uav {
                ue_id: format!("{}{u:04}", o.ue_prefix),
                path,
                episode,
                len,
                serving: initial_cell(&real.reported_sinr_db),
                real,
                kpi: KpiCounter::new(&params),
                pending: None,
                trace: Vec::with_capacity(len),
            }
        })
        .collect();
    let ue_index: HashMap<String, usize> = uavs
        .iter()
        .enumerate()
        .map(|(i, u)| (u.ue_id.clone(), i))
        .collect();
    let total_steps = uavs.iter().map(|u| u.len).max().unwrap_or(0);

    // UTM: every plan before take-off, in chunks below the xApp's body limit.
    let http = Http::new(&o.xapp_http);
    let epoch_ms = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_millis() as i64)
        .unwrap_or(0);
    let epoch_ns = epoch_ms as i128 * 1_000_000;
    for chunk in uavs.chunks(100) {
        let body: Vec<serde_json::Value> = chunk
            .iter()
            .map(|u| plan_message(&plans[u.path], &u.ue_id, epoch_ns, o.plan_frame, scenario))
            .collect();
        let bytes = serde_json::to_vec(&body).unwrap_or_default();
        let (code, text) = http
            .request(
                hyper::Method::POST,
                "/a1-ei/v1/ei-jobs/utm-emulator/results",
                bytes,
            )
            .await?;
        if code != 204 {
            return Err(EmulatorError::Http {
                addr: o.xapp_http.clone(),
                detail: format!("flight plans answered {code}: {text}"),
            });
        }
    }

    // E2 nodes.
    let node_cells: Vec<(Vec<usize>, Vec<usize>)> = match o.layout {
        NodeLayout::PerCell => (0..n_cells)
            .map(|c| (vec![c], (0..n_cells).filter(|&k| k != c).collect()))
            .collect(),
        NodeLayout::Single => vec![((0..n_cells).collect(), Vec::new())],
    };
    let node_of_cell: Vec<usize> = (0..n_cells)
        .map(|c| {
            node_cells
                .iter()
                .position(|(s, _)| s.contains(&c))
                .unwrap_or(0)
        })
        .collect();
    let pace = o.speed == Speed::Max;
    let (ev_tx, mut ev_rx) = mpsc::unbounded_channel();
    if let Some((n, at)) = o.faults.drop_node_at {
        if n >= node_cells.len() || at >= total_steps {
            return Err(EmulatorError::Options(format!(
                "--drop-node {n}@{at}: there are {} E2 nodes (0-{}) and {total_steps} steps",
                node_cells.len(),
                node_cells.len() - 1
            )));
        }
    }
    let mut nodes: Vec<NodeHandle> = Vec::with_capacity(node_cells.len());
    for (i, (served, neigh)) in node_cells.iter().enumerate() {
        nodes.push(
            node::connect(
                &o.xapp_e2,
                i,
                0,
                served.clone(),
                neigh.clone(),
                pace,
                ev_tx.clone(),
            )
            .await?,
        );
    }
    // Report at the period the xApp subscribed to, in whole simulation steps.
    let period_ms = nodes.first().map_or(step_ms, |n| n.report_period_ms as i64);
    let report_every = ((period_ms as f64 / step_ms as f64).round() as usize).max(1);
    if period_ms != step_ms * report_every as i64 {
        tracing::warn!(
            period_ms,
            step_ms,
            "report period rounded to {} steps",
            report_every
        );
    }
    let before = http.metrics().await?;
    // The xApp's counters live as long as it does: compare what changed during this run.
    let count = |text: &str, name: &str| sample(text, name).unwrap_or(0.0);
    const ACKED: &str = "uav_handover_handover_commands_acknowledged_total";
    const FAILED: &str = "uav_handover_handover_commands_failed_total";
    const DECISIONS: &str = "uav_handover_ue_decisions_total";
    let (acked_before, failed_before, decisions_before) = (
        count(&before, ACKED),
        count(&before, FAILED),
        count(&before, DECISIONS),
    );

    if let Some(ue) = &o.faults.unknown_ue {
        let n = &mut nodes[0];
        n.sequence += 1;
        let serving = n.served[0];
        let rep = pb::UeReport {
            ue_id: ue.clone(),
            serving: Some(e2::cell_cgi(serving).to_pb()),
            cells: (0..n_cells)
                .map(|k| pb::CellMeasurement {
                    cgi: Some(e2::cell_cgi(k).to_pb()),
                    ss_rsrp_dbm: -90.0,
                    ss_sinr_db: if k == serving { -3.0 } else { 6.0 },
                })
                .collect(),
        };
        let ind = pb::RicIndication {
            ric_request_id: Some(n.subscription),
            ran_function_id: e2::KPM_FUNCTION_ID,
            sequence_number: n.sequence,
            collection_time_ms: epoch_ms,
            ue_reports: vec![rep],
        };
        n.send(pb::e2_node_message::Msg::Indication(ind)).await;
        if pace {
            let mut fleet = Fleet {
                nodes: &mut nodes,
                uavs: &mut uavs,
                ue_index: &ue_index,
                o: &o,
                node_of_cell: &node_of_cell,
            };
            wait_processed(&mut ev_rx, &[0], &mut fleet, 0, &mut Default::default()).await?;
        }
    }

    let mut tally = Tally::default();
    let mut reports_sent = 0u64;
    let start = Instant::now();
    let mut by_node: Vec<Vec<pb::UeReport>> = vec![Vec::new(); nodes.len()];
    for t in 0..total_steps {
        if cancel.is_cancelled() {
            break;
        }
        if t % 50 == 0 {
            progress(t, total_steps);
        }
        if let Some((n, at)) = o.faults.drop_node_at {
            if at == t && n < nodes.len() {
                let generation = nodes[n].generation + 1;
                let (served, neigh) = node_cells[n].clone();
                // Dropping the sender ends the stream; a new one performs setup again.
                nodes[n] = node::connect(
                    &o.xapp_e2,
                    n,
                    generation,
                    served,
                    neigh,
                    pace,
                    ev_tx.clone(),
                )
                .await?;
                tracing::info!(node = n, step = t, "E2 node dropped and reconnected");
            }
        }
        // Ground truth, then reports of step t (none at a flight's last step: no decision there).
        for u in uavs.iter_mut() {
            if t >= u.len {
                continue;
            }
            u.kpi.step(u.real.true_sinr_db.at(t, u.serving));
            u.trace.push(u.serving);
            if t + 1 == u.len || t % report_every != 0 {
                continue;
            }
            let node = node_of_cell[u.serving];
            let rep = u.real.reported_sinr_db.row(t);
            let rx = u.real.rx_dbm.row(t);
            by_node[node].push(pb::UeReport {
                ue_id: u.ue_id.clone(),
                serving: Some(e2::cell_cgi(u.serving).to_pb()),
                cells: (0..n_cells)
                    .map(|k| pb::CellMeasurement {
                        cgi: Some(e2::cell_cgi(k).to_pb()),
                        ss_rsrp_dbm: rx[k],
                        ss_sinr_db: rep[k],
                    })
                    .collect(),
            });
        }
        let mut sent_to = Vec::new();
        let chunk = if o.ues_per_indication == 0 {
            usize::MAX
        } else {
            o.ues_per_indication
        };
        for (n, reports) in by_node.iter_mut().enumerate() {
            let h = &mut nodes[n];
            reports_sent += reports.len() as u64;
            let mut rest = std::mem::take(reports);
            while !rest.is_empty() {
                let tail = if rest.len() > chunk {
                    rest.split_off(chunk)
                } else {
                    Vec::new()
                };
                h.sequence += 1;
                let ind = pb::RicIndication {
                    ric_request_id: Some(h.subscription),
                    ran_function_id: e2::KPM_FUNCTION_ID,
                    sequence_number: h.sequence,
                    collection_time_ms: epoch_ms + at_ms(t),
                    ue_reports: std::mem::replace(&mut rest, tail),
                };
                if !h.send(pb::e2_node_message::Msg::Indication(ind)).await {
                    return Err(EmulatorError::Stalled(format!(
                        "node {n}: the xApp closed the stream"
                    )));
                }
                sent_to.push(n);
            }
        }
        tally.processed.clear();
        let mut fleet = Fleet {
            nodes: &mut nodes,
            uavs: &mut uavs,
            ue_index: &ue_index,
            o: &o,
            node_of_cell: &node_of_cell,
        };
        if pace {
            wait_processed(&mut ev_rx, &sent_to, &mut fleet, t, &mut tally).await?;
        } else {
            let due = start + Duration::from_millis(at_ms(t + 1) as u64);
            loop {
                tokio::select! {
                    _ = tokio::time::sleep_until(due.into()) => break,
                    ev = ev_rx.recv() => match ev {
                        Some((n, g, ev)) => handle_event(&mut fleet, n, g, ev, t, &mut tally, None),
                        None => break,
                    },
                }
            }
        }
        // Execute handovers due from step t + 1, and acknowledge them.
        for u in uavs.iter_mut() {
            if let Some((at, target, via, id)) = u.pending {
                if at <= t + 1 && t + 1 < u.len {
                    u.kpi.handover(t + 1, u.serving, target);
                    u.serving = target;
                    u.pending = None;
                    let ack = pb::RicControlAcknowledge {
                        ric_request_id: Some(id),
                        ran_function_id: e2::RC_FUNCTION_ID,
                        ue_id: u.ue_id.clone(),
                    };
                    nodes[via]
                        .send(pb::e2_node_message::Msg::ControlAcknowledge(ack))
                        .await;
                } else if t + 1 >= u.len {
                    // The flight ended first: the UE is gone.
                    let f = pb::RicControlFailure {
                        ric_request_id: Some(id),
                        ran_function_id: e2::RC_FUNCTION_ID,
                        ue_id: u.ue_id.clone(),
                        cause: Some(e2::cause(
                            pb::cause::Group::RicRequest,
                            "unknown-ue",
                            "flight ended",
                        )),
                    };
                    *tally
                        .refused
                        .entry("ric-request/unknown-ue".into())
                        .or_default() += 1;
                    nodes[via]
                        .send(pb::e2_node_message::Msg::ControlFailure(f))
                        .await;
                    u.pending = None;
                }
            }
        }
    }
    let flight_wall_s = start.elapsed().as_secs_f64();
    progress(total_steps, total_steps);
    let handovers_applied: u64 = uavs.iter().map(|u| u.kpi.finish().handovers as u64).sum();
    let refused = tally.refused;
    let refused_total: u64 = refused.values().sum();

    // Let the xApp see the last acknowledgements, then compare.
    let deadline = Instant::now() + Duration::from_secs(10);
    let text = loop {
        let text = http.metrics().await?;
        let acked = count(&text, ACKED) - acked_before;
        let failed = count(&text, FAILED) - failed_before;
        if (acked as u64 == handovers_applied && failed as u64 >= refused_total)
            || Instant::now() > deadline
        {
            break text;
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    };
    let xapp_acknowledged = count(&text, ACKED) - acked_before;
    let xapp_failed = count(&text, FAILED) - failed_before;
    let xapp_ue_decisions = count(&text, DECISIONS) - decisions_before;
    let q =
        |p| histogram_quantile(&text, "uav_handover_decision_latency_seconds", p).map(|s| s * 1e3);
    drop(nodes);
    let outcomes = uavs
        .into_iter()
        .map(|u| UavOutcome {
            ue_id: u.ue_id,
            path: u.path,
            episode: u.episode,
            kpis: u.kpi.finish(),
            serving: u.trace,
        })
        .collect();
    Ok(EmulatorReport {
        options: o,
        uavs: outcomes,
        steps: total_steps,
        handovers_applied,
        commands_refused: refused,
        ue_reports_sent: reports_sent,
        flight_wall_s,
        xapp_acknowledged,
        xapp_failed,
        xapp_ue_decisions,
        ue_decisions_per_s: xapp_ue_decisions / flight_wall_s.max(1e-9),
        decision_latency_p50_ms: q(0.5),
        decision_latency_p99_ms: q(0.99),
        ground_truth_match: xapp_acknowledged as u64 == handovers_applied,
        metrics_text: text,
    })
}

/// Commands seen so far.
#[derive(Default)]
struct Tally {
    accepted: u64,
    refused: HashMap<String, u64>,
    /// Nodes whose indication of the current step the xApp has handled.
    processed: Vec<usize>,
    /// Valid commands so far (for `reject_every`).
    valid_seen: u64,
}

/// What the handlers of the xApp's messages act on.
struct Fleet<'a> {
    nodes: &'a mut [NodeHandle],
    uavs: &'a mut [Uav],
    ue_index: &'a HashMap<String, usize>,
    o: &'a EmulatorOptions,
    node_of_cell: &'a [usize],
}

/// Handles the xApp's messages until it has processed every indication in `sent_to`.
async fn wait_processed(
    ev_rx: &mut mpsc::UnboundedReceiver<(usize, u32, NodeEvent)>,
    sent_to: &[usize],
    fleet: &mut Fleet<'_>,
    t: usize,
    tally: &mut Tally,
) -> Result<(), EmulatorError> {
    let mut outbox: Vec<(usize, pb::e2_node_message::Msg)> = Vec::new();
    // One IndicationProcessed per indication sent since the last clear.
    while tally.processed.len() < sent_to.len() {
        let ev = tokio::time::timeout(Duration::from_secs(30), ev_rx.recv())
            .await
            .map_err(|_| {
                EmulatorError::Stalled(format!(
                    "step {t}: the xApp did not handle the indications within 30 s"
                ))
            })?;
        let Some((n, g, ev)) = ev else {
            return Err(EmulatorError::Stalled("every node stream ended".into()));
        };
        if let NodeEvent::Closed(why) = &ev {
            if fleet.nodes.get(n).is_some_and(|h| h.generation == g) && sent_to.contains(&n) {
                return Err(EmulatorError::Stalled(format!(
                    "node {n}: stream ended: {why}"
                )));
            }
        }
        handle_event(fleet, n, g, ev, t, tally, Some(&mut outbox));
        for (n, m) in outbox.drain(..) {
            fleet.nodes[n].send(m).await;
        }
    }
    Ok(())
}

/// Handles one message from the xApp. Failures to send are left to the caller's next send.
fn handle_event(
    fleet: &mut Fleet<'_>,
    n: usize,
    generation: u32,
    ev: NodeEvent,
    t: usize,
    tally: &mut Tally,
    outbox: Option<&mut Vec<(usize, pb::e2_node_message::Msg)>>,
) {
    use pb::ric_message::Msg;
    let Fleet {
        nodes,
        uavs,
        ue_index,
        o,
        node_of_cell,
    } = fleet;
    let NodeEvent::Message(m) = ev else {
        return;
    };
    if nodes.get(n).is_none_or(|h| h.generation != generation) {
        return;
    }
    let mut local = Vec::new();
    let out = match outbox {
        Some(b) => b,
        None => &mut local,
    };
    match m.msg {
        Some(Msg::IndicationProcessed(_)) => tally.processed.push(n),
        Some(Msg::ControlRequest(c)) => {
            let id = c.ric_request_id.unwrap_or_default();
            let refuse = |cause: &str, detail: String| pb::RicControlFailure {
                ric_request_id: Some(id),
                ran_function_id: e2::RC_FUNCTION_ID,
                ue_id: c.ue_id.clone(),
                cause: Some(e2::cause(
                    if cause.starts_with("e2-node") {
                        pb::cause::Group::E2Node
                    } else {
                        pb::cause::Group::RicRequest
                    },
                    cause.split('/').nth(1).unwrap_or(cause),
                    detail,
                )),
            };
            let h = &nodes[n];
            let target = Cgi::from_pb(c.target_cell.as_ref(), "target_cell")
                .ok()
                .and_then(|g| e2::cell_index(g, node_of_cell.len()));
            let verdict: Result<(usize, usize), (&str, String)> = match ue_index.get(&c.ue_id) {
                None => Err(("ric-request/unknown-ue", format!("no UE {}", c.ue_id))),
                Some(&u) if t + 1 >= uavs[u].len || node_of_cell[uavs[u].serving] != n => Err((
                    "ric-request/unknown-ue",
                    format!("UE {} is not served by this node", c.ue_id),
                )),
                Some(&u) => match target {
                    None => Err((
                        "ric-request/cell-not-declared",
                        "target is not a known cell".into(),
                    )),
                    Some(k) if !(h.served.contains(&k) || h.neighbours.contains(&k)) => Err((
                        "ric-request/cell-not-declared",
                        format!("cell {k} not declared by this node"),
                    )),
                    Some(k) if k == uavs[u].serving => Err((
                        "ric-request/target-is-serving",
                        format!("cell {k} already serves"),
                    )),
                    Some(_) if uavs[u].pending.is_some() => Err((
                        "e2-node/handover-in-progress",
                        "a handover is in progress".into(),
                    )),
                    Some(k) => Ok((u, k)),
                },
            };
            let verdict = match verdict {
                Ok(v) => {
                    tally.valid_seen += 1;
                    match o.faults.reject_every {
                        Some(e) if e > 0 && tally.valid_seen % e as u64 == 0 => Err((
                            "e2-node/control-processing-overload",
                            "injected fault".to_string(),
                        )),
                        _ => Ok(v),
                    }
                }
                Err(e) => Err(e),
            };
            match verdict {
                Ok((u, k)) => {
                    tally.accepted += 1;
                    uavs[u].pending = Some((t + 1 + o.ho_delay_steps, k, n, id));
                }
                Err((cause, detail)) => {
                    *tally.refused.entry(cause.to_string()).or_default() += 1;
                    out.push((
                        n,
                        pb::e2_node_message::Msg::ControlFailure(refuse(cause, detail)),
                    ));
                }
            }
        }
        Some(Msg::ErrorIndication(e)) => {
            tracing::warn!(
                node = n,
                "xApp error indication: {}",
                e2::cause_label(e.cause.as_ref())
            );
        }
        Some(Msg::SubscriptionDeleteRequest(d)) => out.push((
            n,
            pb::e2_node_message::Msg::SubscriptionDeleteResponse(
                pb::RicSubscriptionDeleteResponse {
                    ric_request_id: d.ric_request_id,
                    ran_function_id: d.ran_function_id,
                },
            ),
        )),
        _ => {}
    }
    if !local.is_empty() {
        // Realtime mode: send without waiting (the channel is large; a full one drops the answer,
        // which the xApp then times out).
        for (n, m) in local {
            let _ = nodes[n].tx.try_send(pb::E2NodeMessage { msg: Some(m) });
        }
    }
}

/// Prints the ground-truth table (mean KPIs per path).
pub fn table(report: &EmulatorReport) -> String {
    let mut by_path: std::collections::BTreeMap<usize, Vec<&Kpis>> = Default::default();
    for u in &report.uavs {
        by_path.entry(u.path).or_default().push(&u.kpis);
    }
    let mut s = String::from("path  uavs  handovers  outage %  ping-pong  rlf      cost\n");
    let mut all: Vec<&Kpis> = Vec::new();
    for (p, ks) in &by_path {
        all.extend(ks.iter().copied());
        s += &row(&p.to_string(), ks);
    }
    s += &row("all", &all);
    s
}

fn row(label: &str, ks: &[&Kpis]) -> String {
    let n = ks.len().max(1) as f64;
    let m = |f: &dyn Fn(&Kpis) -> f64| ks.iter().map(|k| f(k)).sum::<f64>() / n;
    format!(
        "{label:>4}  {:>4}  {:>9.2}  {:>8.2}  {:>9.2}  {:>3.2}  {:>8.1}\n",
        ks.len(),
        m(&|k| k.handovers as f64),
        m(&|k| k.outage_pct),
        m(&|k| k.ping_pongs as f64),
        m(&|k| k.rlf as f64),
        m(&|k| k.cost),
    )
}

/// Shared so that tests and the demo can name it.
pub type Progress = Arc<dyn Fn(usize, usize) + Send + Sync>;
