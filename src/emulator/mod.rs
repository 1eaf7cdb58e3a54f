//! The E2 node emulator: flies UAVs along flight plans through the channel simulator, plays
//! SD-RAN's onos-e2t and onos-topo with E2 nodes behind them (KPM indications every report
//! period, handover commands applied after a delay and acknowledged, or refused with a cause)
//! and UTM (posts every plan as an A1-EI job result
//! before take-off), and keeps the ground truth with the evaluator's KPI code. At the end it
//! reads the xApp's `/metrics` and checks that its acknowledged handovers equal the handovers
//! applied here.
//!
//! The parts, as ONF's ran-simulator splits them:
//! - [`options`]: what to emulate, and the faults to inject.
//! - [`fleet`]: who flies what ([`assignments`]), ground truth, executing handovers, and the
//!   offline evaluator's KPIs of the same UAVs ([`offline_kpis`]).
//! - [`utm`]: the UTM feeder (flight plans) and the HTTP client of the xApp.
//! - [`e2t`]: the E2T and topology servers the xApp dials, one subscription per node.
//! - [`node`]: what the flight loop and a node's subscription exchange.
//! - [`judge`]: the rules a node applies to a control request (pure).
//! - [`report`]: ground truth, counters read back, the table.
//!
//! [`run`] starts them in order: fleet, E2T and the xApp's subscriptions, UTM, then the step
//! loop; it stops them in reverse.

pub mod e2t;
pub mod error;
pub mod fleet;
pub mod judge;
pub mod node;
pub mod options;
pub mod oransc;
pub mod report;
pub mod utm;

use std::collections::HashMap;
use std::time::{Duration, Instant};

use tokio::sync::mpsc;
use tokio_util::sync::CancellationToken;

use crate::e2::{Answer, CellTable, Outcome, sm};
use crate::radio::Channel;
use crate::scenario::Scenario;
use crate::wire::metric_names as names;
use crate::wire::prometheus::histogram_quantile;

pub use error::EmulatorError;
pub use fleet::{Assignment, assignments, flown_map, offline_kpis};
pub use options::{EmulatorOptions, Faults, NodeLayout, Speed};
pub use report::{EmulatorReport, UavOutcome, table};

use fleet::{Accepted, Fleet};
use judge::{Judge, Request};
use node::{NodeEvent, NodeHandle, ToXapp};

/// The E2 nodes: which cells each serves and declares as neighbours, per `layout`.
pub fn node_cells(layout: NodeLayout, n_cells: usize) -> Vec<(Vec<usize>, Vec<usize>)> {
    match layout {
        NodeLayout::PerCell => (0..n_cells)
            .map(|c| (vec![c], (0..n_cells).filter(|&k| k != c).collect()))
            .collect(),
        NodeLayout::Single => vec![((0..n_cells).collect(), Vec::new())],
    }
}

/// The node serving each cell.
fn node_of_cell(nodes: &[(Vec<usize>, Vec<usize>)], n_cells: usize) -> Vec<usize> {
    (0..n_cells)
        .map(|c| nodes.iter().position(|(s, _)| s.contains(&c)).unwrap_or(0))
        .collect()
}

/// What the handlers of the xApp's messages act on, besides the nodes.
struct Loop<'a> {
    fleet: &'a mut Fleet,
    judge: &'a mut Judge,
    o: &'a EmulatorOptions,
    /// Commands refused, by cause label.
    refused: HashMap<String, u64>,
    /// Nodes whose indication of the current step the xApp has handled.
    processed: Vec<usize>,
}

impl<'a> Loop<'a> {
    fn new(fleet: &'a mut Fleet, judge: &'a mut Judge, o: &'a EmulatorOptions) -> Self {
        Loop {
            fleet,
            judge,
            o,
            refused: HashMap::new(),
            processed: Vec::new(),
        }
    }
}

/// How long the emulator's E2T waits for the xApp to subscribe to a node.
const SUBSCRIBE_WAIT: Duration = Duration::from_secs(30);
/// Longest wait, with several replicas, for every replica to hold every plan posted.
const PLANS_SEEN_WAIT: Duration = Duration::from_secs(10);

/// Where the emulator meets the xApp: SD-RAN's E2T and topology APIs ([`e2t`]), or O-RAN SC's
/// e2term over RMR with its subscription and E2 managers ([`oransc`]).
#[derive(Debug)]
pub enum RicEndpoint {
    /// SD-RAN.
    E2t(e2t::E2tEndpoint),
    /// O-RAN SC.
    OranSc(oransc::OranScEndpoint),
}

impl From<e2t::E2tEndpoint> for RicEndpoint {
    fn from(e: e2t::E2tEndpoint) -> Self {
        RicEndpoint::E2t(e)
    }
}

impl From<oransc::OranScEndpoint> for RicEndpoint {
    fn from(e: oransc::OranScEndpoint) -> Self {
        RicEndpoint::OranSc(e)
    }
}

/// The serving front: either RIC's, behind the same node handles and events.
enum Server {
    E2t(e2t::E2tServer),
    OranSc(oransc::OranScServer),
}

impl Server {
    async fn node(
        &mut self,
        index: usize,
        generation: u32,
        served: Vec<usize>,
        neighbours: Vec<usize>,
        within: Duration,
    ) -> Result<NodeHandle, String> {
        match self {
            Server::E2t(s) => s.node(index, generation, served, neighbours, within).await,
            Server::OranSc(s) => s.node(index, generation, served, neighbours, within).await,
        }
    }

    fn try_node(
        &mut self,
        index: usize,
        generation: u32,
        served: Vec<usize>,
        neighbours: Vec<usize>,
    ) -> Option<NodeHandle> {
        match self {
            Server::E2t(s) => s.try_node(index, generation, served, neighbours),
            Server::OranSc(s) => s.try_node(index, generation, served, neighbours),
        }
    }

    async fn shutdown(self, within: Duration) {
        match self {
            Server::E2t(s) => s.shutdown(within).await,
            Server::OranSc(s) => s.shutdown(within).await,
        }
    }
}

/// Runs the emulation: serves the RIC's APIs on `ric` ([`e2t`] or [`oransc`]), waits for the
/// xApp (whose HTTP endpoint is `o.xapp_http`) to subscribe to every node, posts the plans and
/// flies; `progress` is called with (step, total steps) now and then.
pub async fn run(
    scenario: &Scenario,
    o: EmulatorOptions,
    ric: impl Into<RicEndpoint>,
    cancel: CancellationToken,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<EmulatorReport, EmulatorError> {
    let n_cells = scenario.cells.len();
    let plans = crate::flight::generate(scenario, o.flight_seed);
    o.validate(plans.len())?;
    let params = scenario.handover_params();
    let step_ms = (params.step_s * 1000.0).round() as i64;
    // Collection time of step t, ms after take-off (rounded per step: no drift).
    let at_ms = |t: usize| (t as f64 * params.step_s * 1000.0).round() as i64;

    // 1. The fleet: the world along every path once, then each UAV's realisation.
    let channel = Channel::new(scenario, o.world_seed);
    let prepared = fleet::prepare(&channel, &plans, &o, params.step_s);
    let layout = node_cells(o.layout, n_cells);
    let mut fleet = Fleet::new(
        scenario,
        &o,
        &channel,
        &prepared,
        node_of_cell(&layout, n_cells),
    );
    let total_steps = fleet.total_steps();
    if let Some((n, at)) = o.faults.drop_node_at {
        if n >= layout.len() || at >= total_steps {
            return Err(EmulatorError::Options(format!(
                "--drop-node {n}@{at}: there are {} E2 nodes (0-{}) and {total_steps} steps",
                layout.len(),
                layout.len() - 1
            )));
        }
    }

    // 2. E2T and the xApp's subscriptions (first: they may take seconds, and the plans' clock
    // starts with the posting, so that a real-time run's collection times are not already old).
    let pace = o.speed == Speed::Max;
    let (ev_tx, mut ev_rx) = mpsc::unbounded_channel();
    let mut nodes: Vec<NodeHandle> = Vec::with_capacity(layout.len());
    let mut server = match ric.into() {
        RicEndpoint::E2t(e) => Server::E2t(
            e2t::E2tServer::start(e, &layout, CellTable::new(scenario), pace, ev_tx)
                .map_err(EmulatorError::Tls)?,
        ),
        RicEndpoint::OranSc(e) => Server::OranSc(
            oransc::OranScServer::start(e, &layout, CellTable::new(scenario), pace, ev_tx)
                .await
                .map_err(EmulatorError::Options)?,
        ),
    };
    for (i, (served, neigh)) in layout.iter().enumerate() {
        let h = server
            .node(i, 0, served.clone(), neigh.clone(), SUBSCRIBE_WAIT)
            .await
            .map_err(EmulatorError::Stalled)?;
        nodes.push(h);
    }
    // 3. UTM: every plan, just before take-off (spread over the replicas, when `xapp_http`
    // names several: each must see them all before the flight starts).
    let replicas: Vec<utm::Http> = o.xapp_endpoints().map(utm::Http::new).collect();

    let epoch_ms = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_millis() as i64)
        .unwrap_or(0);
    let assigned: Vec<Assignment> = fleet.uavs.iter().map(|u| u.assignment.clone()).collect();
    for (i, ep) in replicas.iter().enumerate() {
        let theirs: Vec<Assignment> = assigned
            .iter()
            .enumerate()
            .filter(|(k, _)| k % replicas.len() == i)
            .map(|(_, a)| a.clone())
            .collect();
        utm::post_plans(
            ep,
            &theirs,
            &plans,
            epoch_ms as i128 * 1_000_000,
            o.plan_frame,
            scenario,
        )
        .await?;
    }
    if replicas.len() > 1 {
        let took = utm::wait_seen_by_all(&replicas, &assigned, PLANS_SEEN_WAIT).await?;
        tracing::info!(
            replicas = replicas.len(),
            ms = took.as_millis() as u64,
            "every replica holds every plan"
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
    let before = utm::counters(&replicas).await?.1;
    let (stages0, process0) = (crate::cpu::stage_ns(), crate::cpu::process_ns());
    let sides0 = crate::cpu::side_threads_ns();
    let mut judge = Judge::new(o.faults.reject_every);
    let mut lp = Loop::new(&mut fleet, &mut judge, &o);
    if let Some(ue) = &o.faults.unknown_ue {
        send_unknown_ue(&mut nodes[0], *ue, &lp.fleet.cells, epoch_ms).await;
        if pace {
            let mut relink = Relink {
                server: &mut server,
                layout: &layout,
                step_msgs: &[],
            };
            wait_processed(&mut ev_rx, &[0], &mut nodes, &mut lp, 0, &mut relink).await?;
        }
    }

    // 4. The flight: ground truth and reports of step t, the xApp's answers, then the
    // handovers due from t + 1.
    let mut reports_sent = 0u64;
    let start = Instant::now();
    let mut by_node: Vec<Vec<sm::UeReport>> = vec![Vec::new(); nodes.len()];
    let chunk = if o.ues_per_indication == 0 {
        usize::MAX
    } else {
        o.ues_per_indication
    };
    // Real time only: nodes whose subscription the xApp ended, until it subscribes again.
    let mut waiting = vec![false; nodes.len()];
    for t in 0..total_steps {
        if cancel.is_cancelled() {
            break;
        }
        if t % 50 == 0 {
            progress(t, total_steps);
        }
        let drop_now = match (o.faults.drop_node_at, o.faults.drop_every) {
            (Some((n, at)), _) if at == t => Some(n),
            (_, Some(every)) if every > 0 && t > 0 && t % every == 0 => {
                Some((t / every - 1) % nodes.len())
            }
            _ => None,
        };
        if let Some(n) = drop_now {
            // Dropping the node's sender ends the subscription's stream (UNAVAILABLE, as E2T
            // ends it when a node goes); the xApp subscribes again. Nothing of this step has
            // been sent yet.
            tracing::info!(node = n, step = t, "E2 node dropped");
            resubscribe(&mut server, &mut nodes, &layout, n, t, &[]).await?;
        }
        // Real time: a node whose subscription the xApp ended is taken back once the xApp has
        // subscribed again.
        for (n, w) in waiting.iter_mut().enumerate().filter(|(_, w)| **w) {
            let (served, neigh) = layout[n].clone();
            if let Some(h) = server.try_node(n, nodes[n].generation + 1, served, neigh) {
                nodes[n] = h;
                *w = false;
                tracing::info!(node = n, step = t, "the xApp subscribed again");
            }
        }
        crate::cpu::timed(crate::cpu::Stage::EmulatorStep, || {
            lp.fleet.step(t, report_every, &mut by_node)
        });
        let mut sent_to = Vec::new();
        // This step's indications, kept to send again to a node the xApp subscribes to anew
        // (over E2T, after the xApp restarted mid-step).
        let mut step_msgs: Vec<(usize, sm::Indication)> = Vec::new();
        for (n, reports) in by_node.iter_mut().enumerate() {
            reports_sent += reports.len() as u64;
            let mut rest = std::mem::take(reports);
            while !rest.is_empty() {
                let tail = if rest.len() > chunk {
                    rest.split_off(chunk)
                } else {
                    Vec::new()
                };
                let h = &mut nodes[n];
                h.sequence += 1;
                let ind = sm::Indication {
                    collection_time_ms: epoch_ms + at_ms(t),
                    ues: std::mem::replace(&mut rest, tail),
                };
                step_msgs.push((n, ind.clone()));
                if !h.send(ToXapp::Indication(ind)).await {
                    // The subscription's forwarder holds the receiver while the handle lives
                    // (it drops what a closed subscription cannot take): gone, it failed.
                    return Err(EmulatorError::Stalled(format!(
                        "node {n}: the emulator's E2T forwarder ended"
                    )));
                }
                sent_to.push(n);
            }
        }
        lp.processed.clear();
        if pace {
            let mut relink = Relink {
                server: &mut server,
                layout: &layout,
                step_msgs: &step_msgs,
            };
            wait_processed(&mut ev_rx, &sent_to, &mut nodes, &mut lp, t, &mut relink).await?;
        } else {
            let due = start + Duration::from_millis(at_ms(t + 1) as u64);
            loop {
                tokio::select! {
                    // The xApp's messages first: none is left for a later step.
                    biased;
                    ev = ev_rx.recv() => match ev {
                        // The xApp ended its subscription (it went away): the network does not
                        // wait for it in real time; the node's next subscription is taken at
                        // a step's start, what it reports meanwhile is lost.
                        Some((n, g, NodeEvent::Closed(why)))
                            if nodes.get(n).is_some_and(|h| h.generation == g) =>
                        {
                            tracing::info!(node = n, step = t, "{why}: going on without it");
                            waiting[n] = true;
                        }
                        Some((n, g, ev)) => {
                            for (n, m) in handle_event(&mut lp, &mut nodes, n, g, ev, t) {
                                // Realtime: send without waiting (a full channel drops the
                                // answer, which the xApp then times out).
                                let _ = nodes[n].tx.try_send(m);
                            }
                        }
                        None => break,
                    },
                    _ = tokio::time::sleep_until(due.into()) => break,
                }
            }
        }
        for (via, g, m) in lp.fleet.execute_due(t, &mut lp.refused) {
            nodes[via].send_answer(m, g).await;
        }
        if pace {
            // The answers given in this step are applied before the next step is reported:
            // else a UE handed to another replica's node and back could be reported to the
            // first before it saw its acknowledgement, which real time never does.
            let mut relink = Relink {
                server: &mut server,
                layout: &layout,
                step_msgs: &[],
            };
            wait_settled(&mut ev_rx, &mut nodes, &mut lp, t, &mut relink).await?;
        }
    }
    let flight_wall_s = start.elapsed().as_secs_f64();
    progress(total_steps, total_steps);
    let refused = std::mem::take(&mut lp.refused);
    drop(lp);
    let handovers_applied = fleet.handovers();
    let refused_total: u64 = refused.values().sum();

    // 5. Let the xApp see the last acknowledgements, then compare.
    let deadline = Instant::now() + Duration::from_secs(10);
    let (text, during) = loop {
        let (text, now) = utm::counters(&replicas).await?;
        let during = now.since(before);
        if (during.acknowledged as u64 == handovers_applied
            && during.failed as u64 >= refused_total)
            || Instant::now() > deadline
        {
            break (text, during);
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    };
    let q = |p| histogram_quantile(&text, names::DECISION_LATENCY_SECONDS, p).map(|s| s * 1e3);
    let cpu = report::cpu_breakdown(&during, stages0, process0, sides0);
    // The run is over: each subscription's stream ends normally, as a RIC ends it when it
    // stops (a dropped node would be ended UNAVAILABLE).
    for n in &nodes {
        // Not waiting: a node whose queue is full behind a stalled xApp is just dropped.
        let _ = n.tx.try_send(ToXapp::End);
    }
    drop(nodes);
    server.shutdown(Duration::from_secs(2)).await;
    Ok(EmulatorReport {
        options: o,
        uavs: fleet.outcomes(),
        steps: total_steps,
        handovers_applied,
        commands_refused: refused,
        ue_reports_sent: reports_sent,
        flight_wall_s,
        xapp_acknowledged: during.acknowledged,
        xapp_failed: during.failed,
        xapp_ue_decisions: during.decisions,
        ue_decisions_per_s: during.decisions / flight_wall_s.max(1e-9),
        decision_latency_p50_ms: q(0.5),
        decision_latency_p99_ms: q(0.99),
        ground_truth_match: during.acknowledged as u64 == handovers_applied,
        cpu,
        metrics_text: text,
    })
}

/// The `unknown_ue` fault: one indication, before take-off, reporting a UE nobody filed.
async fn send_unknown_ue(
    n: &mut NodeHandle,
    ue: crate::e2::UeId,
    cells: &CellTable,
    epoch_ms: i64,
) {
    n.sequence += 1;
    let serving = n.served[0];
    let rep = sm::UeReport {
        ue,
        serving: cells.cgi(serving),
        cells: (0..cells.len())
            .map(|k| sm::CellMeasurement {
                cgi: cells.cgi(k),
                rsrp_dbm: -90.0,
                sinr_db: if k == serving { -3.0 } else { 6.0 },
            })
            .collect(),
    };
    let ind = sm::Indication {
        collection_time_ms: epoch_ms,
        ues: vec![rep],
    };
    n.send(ToXapp::Indication(ind)).await;
}

/// What a paced step needs to take the xApp back when it restarted mid-step.
struct Relink<'a> {
    /// The emulator's E2T.
    server: &'a mut Server,
    layout: &'a [(Vec<usize>, Vec<usize>)],
    /// The step's indications, by node.
    step_msgs: &'a [(usize, sm::Indication)],
}

/// Node `n`'s subscription ended mid-run (the xApp went away, or the emulator dropped the
/// node): ends the old one's stream (dropping its sender), waits up to [`SUBSCRIBE_WAIT`] for
/// the xApp to subscribe again, replaces the node's handle (a new generation, so that answers
/// on the old subscription are not counted) and sends it the node's indications of this step
/// in `step_msgs` again (those sent before went to the old one).
async fn resubscribe(
    server: &mut Server,
    nodes: &mut [NodeHandle],
    layout: &[(Vec<usize>, Vec<usize>)],
    n: usize,
    t: usize,
    step_msgs: &[(usize, sm::Indication)],
) -> Result<(), EmulatorError> {
    let generation = nodes[n].generation + 1;
    let (served, neigh) = layout[n].clone();
    let (closed, _) = mpsc::channel(1);
    drop(std::mem::replace(&mut nodes[n].tx, closed));
    nodes[n] = server
        .node(n, generation, served, neigh, SUBSCRIBE_WAIT)
        .await
        .map_err(EmulatorError::Stalled)?;
    tracing::info!(node = n, step = t, "the xApp subscribed again");
    for (_, ind) in step_msgs.iter().filter(|(k, _)| *k == n) {
        if !nodes[n].send(ToXapp::Indication(ind.clone())).await {
            return Err(EmulatorError::Stalled(format!(
                "node {n}: the xApp closed the stream again"
            )));
        }
    }
    Ok(())
}

/// Handles the xApp's messages until it has processed every indication in `sent_to`.
async fn wait_processed(
    ev_rx: &mut mpsc::UnboundedReceiver<(usize, u32, NodeEvent)>,
    sent_to: &[usize],
    nodes: &mut [NodeHandle],
    lp: &mut Loop<'_>,
    t: usize,
    relink: &mut Relink<'_>,
) -> Result<(), EmulatorError> {
    // One pacing note per indication sent since the last clear.
    while lp.processed.len() < sent_to.len() {
        next_event(ev_rx, nodes, lp, t, relink, "handle the indications").await?;
    }
    Ok(())
}

/// Handles the xApp's messages until it has settled every answer given on a node that says so
/// ([`NodeHandle::unsettled`]).
async fn wait_settled(
    ev_rx: &mut mpsc::UnboundedReceiver<(usize, u32, NodeEvent)>,
    nodes: &mut [NodeHandle],
    lp: &mut Loop<'_>,
    t: usize,
    relink: &mut Relink<'_>,
) -> Result<(), EmulatorError> {
    while nodes.iter().any(NodeHandle::unsettled) {
        next_event(ev_rx, nodes, lp, t, relink, "settle its control calls").await?;
    }
    Ok(())
}

/// Handles the xApp's next message within 30 s (else the run stalled: it did not `what`). A
/// node whose subscription the xApp ended is subscribed again and sent its indications of
/// `relink.step_msgs` again: what the old subscription processed is processed again, and its
/// answers are the old subscription's (not waited for).
async fn next_event(
    ev_rx: &mut mpsc::UnboundedReceiver<(usize, u32, NodeEvent)>,
    nodes: &mut [NodeHandle],
    lp: &mut Loop<'_>,
    t: usize,
    relink: &mut Relink<'_>,
    what: &str,
) -> Result<(), EmulatorError> {
    let ev = tokio::time::timeout(Duration::from_secs(30), ev_rx.recv())
        .await
        .map_err(|_| {
            EmulatorError::Stalled(format!("step {t}: the xApp did not {what} within 30 s"))
        })?;
    let Some((n, g, ev)) = ev else {
        return Err(EmulatorError::Stalled("the E2T server stopped".into()));
    };
    if let NodeEvent::Closed(why) = &ev {
        if nodes.get(n).is_some_and(|h| h.generation == g) {
            tracing::info!(node = n, step = t, "{why}: waiting for the xApp");
            let s = &mut *relink.server;
            resubscribe(s, nodes, relink.layout, n, t, relink.step_msgs).await?;
            lp.processed.retain(|&k| k != n);
            return Ok(());
        }
    }
    for (n, m) in handle_event(lp, nodes, n, g, ev, t) {
        nodes[n].send(m).await;
    }
    Ok(())
}

/// Handles one message from the xApp (node `n`, stream generation `generation`) at step `t`;
/// returns the answers to send.
fn handle_event(
    lp: &mut Loop<'_>,
    nodes: &mut [NodeHandle],
    n: usize,
    generation: u32,
    ev: NodeEvent,
    t: usize,
) -> Vec<(usize, ToXapp)> {
    let mut out = Vec::new();
    if let NodeEvent::Settled(k) = ev {
        if let Some(h) = nodes.get_mut(n).filter(|h| h.generation == generation) {
            h.settled = h.settled.max(k);
        }
        return out;
    }
    let Some(h) = nodes.get(n).filter(|h| h.generation == generation) else {
        // Of a subscription replaced since: no node takes a control of it, but its call is
        // answered (else it would hang, and its pending entry stay, until the xApp gives up).
        if let (Some(_), NodeEvent::Control(c)) = (nodes.get(n), ev) {
            out.push((n, ToXapp::Unreached(c.instance)));
        }
        return out;
    };
    match ev {
        NodeEvent::Processed => lp.processed.push(n),
        NodeEvent::Control(c) => {
            let u = lp.fleet.index(c.ue);
            let declared: Vec<usize> = h.served.iter().chain(&h.neighbours).copied().collect();
            let request = Request {
                ue_id: c.ue,
                ue: u.map(|u| lp.fleet.ue_state(u, t)),
                node: n,
                declared: &declared,
                target: c.target,
            };
            match lp.judge.judge(&request) {
                Ok(k) => {
                    // Accepted only for a known UE (the judge refuses the others).
                    if let Some(u) = u {
                        lp.fleet.uavs[u].pending = Some(Accepted {
                            at: t + 1 + lp.o.ho_delay_steps,
                            target: k,
                            via: n,
                            generation,
                            instance: c.instance,
                        });
                    }
                }
                Err((refusal, detail)) => {
                    tracing::debug!(node = n, step = t, "handover refused: {detail}");
                    *lp.refused.entry(refusal.label()).or_default() += 1;
                    let f = Answer {
                        ue: c.ue,
                        instance: c.instance,
                        outcome: Outcome::Failed {
                            cause: refusal.cause(),
                        },
                    };
                    out.push((n, ToXapp::Answer(f)));
                }
            }
        }
        NodeEvent::Closed(_) | NodeEvent::Settled(_) => {}
    }
    out
}

#[cfg(test)]
mod tests {
    use super::node::ControlRequest;
    use super::*;

    fn control(instance: u32, ue: crate::e2::UeId, cell: usize) -> NodeEvent {
        NodeEvent::Control(ControlRequest {
            instance,
            ue,
            target: Some(cell),
        })
    }

    #[test]
    fn a_control_of_a_replaced_subscription_is_answered_unreached_and_moves_no_uav() {
        let s = Scenario::default_scenario();
        let o = EmulatorOptions {
            layout: NodeLayout::Single,
            ..fleet::tests::options(1, vec![0])
        };
        let plans = crate::flight::generate(&s, 0);
        let ch = Channel::new(&s, o.world_seed);
        let prepared = fleet::prepare(&ch, &plans, &o, s.uav.step_s);
        let n_cells = s.cells.len();
        let layout = node_cells(o.layout, n_cells);
        let mut fleet = Fleet::new(&s, &o, &ch, &prepared, node_of_cell(&layout, n_cells));
        let mut judge = Judge::new(None);
        let mut lp = Loop::new(&mut fleet, &mut judge, &o);
        let (tx, _rx) = mpsc::channel(4);
        let (served, neighbours) = layout[0].clone();
        let mut nodes = vec![NodeHandle::new(0, tx, 100, served, neighbours, 2)];
        let serving = lp.fleet.uavs[0].serving;
        let target = (serving + 1) % n_cells;

        // Sent on generation 1, read after generation 2 took the node: answered, not taken.
        let out = handle_event(&mut lp, &mut nodes, 0, 1, control(7, 1, target), 0);
        assert!(
            matches!(out.as_slice(), [(0, ToXapp::Unreached(7))]),
            "{out:?}"
        );
        assert!(lp.fleet.uavs[0].pending.is_none());
        assert!(lp.refused.is_empty());

        // The same control on the current generation is taken (a handover pending).
        let out = handle_event(&mut lp, &mut nodes, 0, 2, control(8, 1, target), 0);
        assert!(out.is_empty(), "{out:?}");
        assert!(lp.fleet.uavs[0].pending.is_some());
    }
}
