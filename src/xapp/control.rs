//! The control loop: RIC indication -> per-UAV session -> the shared observation -> policy ->
//! RIC control request, and the answers to those requests. Network-free: the E2T client
//! (`e2t.rs`) feeds it decoded messages and sends what it returns, so it is tested without
//! sockets.
//!
//! Per UE report: the serving cell must be one the reporting node serves; the session is the
//! UE's (a UE without a flight plan is unknown and skipped, or handled by A3 per
//! `unplanned_ues`); the step index and position come from the plan at the report's collection
//! time (fresh telemetry overrides the position); the policy decides through the
//! [`crate::policy::Policy`] trait, and every learned decision of one indication goes through
//! one batched tract call ([`QBatch`]). A handover is commanded only to a cell the serving node
//! declared (served or neighbour), only when no command is in flight for the UE, and never to
//! the serving cell; the session's serving cell changes on acknowledgement (or when a report
//! from the target shows it done first).
//!
//! Length: ~370 lines of code; the rest are its network-free unit tests, kept at the bottom.

use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::e2::{self, Cgi, pb};
use crate::policy::ddqn::QBatch;
use crate::policy::{CellId, Decision, Measurement, Policy, Proposal, StepContext};
use crate::xapp::config::UnplannedUes;
use crate::xapp::error::XappError;
use crate::xapp::journal::Event;
use crate::xapp::metrics::{Metrics, StepLabel};
use crate::xapp::sessions::Pending;
use crate::xapp::state::Shared;

/// SINR given to a cell a report does not measure, dB: below anything real, so no policy picks
/// it and the observation clamps it to its floor.
pub const NOT_MEASURED_DB: f64 = -200.0;

/// The per-stream side of the loop: one per connected node, owning its tract state and buffers.
pub struct NodeWorker {
    /// The xApp.
    shared: Arc<Shared>,
    /// The node's connection id.
    connection: u64,
    /// The node's key (of its E2 node id as E2T names it): commands sent through this worker
    /// may be answered only for this node.
    node_id: u32,
    /// Cells the node serves (by scenario index).
    served: Vec<bool>,
    /// Cells a command may target: served and declared neighbours.
    targets: Vec<bool>,
    /// The learned decisions of one indication, for one model call (learned policies only).
    batch: Option<QBatch>,
    /// Their decisions.
    batched: Vec<Decision>,
    /// Report index and serving cell of each batched decision.
    queued: Vec<(usize, CellId)>,
    /// One report's SINR per cell, dB.
    row: Vec<f64>,
    /// Positions of this indication's reports for the radio map.
    map_positions: Vec<crate::geometry::Position>,
    /// Their de-filtered measurements, `n_cells` each.
    map_values: Vec<f64>,
    /// One report's SINR per cell with unmeasured cells as NaN.
    map_row: Vec<f64>,
}

impl NodeWorker {
    /// A worker for the node `node_id` (the key of its E2 node id) on `connection`, serving
    /// `served` with `neighbours`.
    pub fn new(
        shared: Arc<Shared>,
        connection: u64,
        node_id: &str,
        served: &[CellId],
        neighbours: &[CellId],
    ) -> Result<Self, XappError> {
        let n = shared.scenario.cells.len();
        let mut s = vec![false; n];
        let mut t = vec![false; n];
        for &c in served {
            s[c] = true;
            t[c] = true;
        }
        for &c in neighbours {
            t[c] = true;
        }
        let batch = match shared.model() {
            Some(m) => Some(QBatch::new(m)?),
            None => None,
        };
        let node_id = shared.node_key(node_id);
        Ok(NodeWorker {
            shared,
            connection,
            node_id,
            served: s,
            targets: t,
            batch,
            batched: Vec::new(),
            queued: Vec::new(),
            row: vec![NOT_MEASURED_DB; n],
            map_positions: Vec::new(),
            map_values: Vec::new(),
            map_row: vec![f64::NAN; n],
        })
    }

    /// Reads report `r` into `self.row`; its serving cell, or `None` (counted) when the report
    /// cannot be used.
    fn read_report(&mut self, r: &pb::UeReport) -> Option<CellId> {
        let sh = &self.shared;
        let m = &sh.metrics;
        if crate::wire::plan::check_id("ue_id", &r.ue_id, crate::wire::plan::MAX_UE_ID_BYTES)
            .is_err()
        {
            Metrics::reason(&m.invalid_ue_reports, "bad-ue-id");
            return None;
        }
        let serving = match Cgi::from_pb(r.serving.as_ref(), "serving")
            .ok()
            .and_then(|c| sh.cell_of(c))
        {
            Some(c) if self.served[c] => c,
            Some(_) => {
                Metrics::reason(&m.invalid_ue_reports, "serving-cell-not-served-by-node");
                return None;
            }
            None => {
                Metrics::reason(&m.invalid_ue_reports, "bad-serving-nr-cgi");
                return None;
            }
        };
        self.row.fill(NOT_MEASURED_DB);
        let mut bad = false;
        for c in &r.cells {
            match Cgi::from_pb(c.cgi.as_ref(), "cells.cgi")
                .ok()
                .and_then(|g| sh.cell_of(g))
            {
                Some(k) if c.ss_sinr_db.is_finite() => self.row[k] = c.ss_sinr_db,
                _ => bad = true,
            }
        }
        if bad {
            Metrics::reason(&m.invalid_ue_reports, "bad-cell-measurement");
        }
        if self.row[serving] == NOT_MEASURED_DB {
            Metrics::reason(&m.invalid_ue_reports, "serving-cell-not-measured");
            return None;
        }
        Some(serving)
    }

    /// Handles one indication; returns the control requests to send to this node.
    pub fn on_indication(&mut self, ind: &pb::RicIndication) -> Vec<pb::RicControlRequest> {
        let received = Instant::now();
        let sh = self.shared.clone();
        let m = &sh.metrics;
        m.indications_received.inc();
        sh.node_indication(self.connection);
        let report_ns = ind.collection_time_ms as i128 * 1_000_000;
        let max_age_ns = sh.config.telemetry_max_age_ms as i128 * 1_000_000;
        let timeout = Duration::from_millis(sh.config.control_timeout_ms);
        let mut decided: Vec<(usize, CellId, Decision)> = Vec::with_capacity(ind.ue_reports.len());
        self.queued.clear();
        // Counted locally and added once: thousands of UEs share one indication.
        let (mut n_decisions, mut n_outage, mut n_unknown) = (0u64, 0u64, 0u64);
        let (mut n_mapped, mut n_unmapped) = (0u64, 0u64);
        self.map_positions.clear();
        self.map_values.clear();
        m.ue_reports_received.inc_by(ind.ue_reports.len() as u64);
        for (i, r) in ind.ue_reports.iter().enumerate() {
            let Some(serving) = self.read_report(r) else {
                continue;
            };
            let mut shard = sh.sessions().shard(&r.ue_id);
            let s = if sh.config.unplanned_ues == UnplannedUes::Ignore {
                match shard.get_mut(&r.ue_id) {
                    Some(s) => s,
                    None => {
                        n_unknown += 1;
                        continue;
                    }
                }
            } else {
                if !shard.contains_key(&r.ue_id) {
                    match sh.unplanned_session(&r.ue_id) {
                        Some(mut new) => {
                            // A new session: what an earlier one of this UE journalled does
                            // not apply to it (nor to a plan filed for it later).
                            new.journal_seq = sh.journal(&r.ue_id, Event::Started, || {});
                            shard.insert(r.ue_id.clone(), new);
                        }
                        None => {
                            Metrics::reason(&m.invalid_ue_reports, "session-limit");
                            continue;
                        }
                    }
                }
                match shard.get_mut(&r.ue_id) {
                    Some(s) => s,
                    None => continue,
                }
            };
            s.stats.reports += 1;
            s.last_seen = received;
            if self.row[serving] < sh.params.sinr_threshold_db {
                n_outage += 1;
                s.stats.outage_reports += 1;
            }
            // A command restored after a restart is settled by the first report collected
            // after it: it was executed when the UE is on its target.
            // (or the third report since the restart, whatever its time: a peer's clock
            // cannot keep it pending).
            if let Some(p) = s.pending.as_mut().filter(|p| p.restored) {
                p.restored_reports += 1;
            }
            if let Some(p) = s.pending.filter(|p| {
                p.restored && (ind.collection_time_ms > p.after_ms || p.restored_reports >= 3)
            }) {
                s.pending = None;
                let instance = p.instance;
                if serving == p.target {
                    let acked = Event::Acked {
                        target: p.target,
                        instance,
                        confirmed: true,
                    };
                    s.journal_seq = sh.journal(&r.ue_id, acked, || {
                        m.handover_commands_acknowledged.inc();
                        m.handovers_confirmed_after_restart.inc();
                    });
                    s.stats.handovers += 1;
                } else {
                    s.journal_seq = sh.journal(&r.ue_id, Event::Failed { instance }, || {
                        m.failed("xapp/restart".into());
                    });
                    s.stats.commands_failed += 1;
                }
            }
            if s.note_serving(serving) {
                m.active_uavs.inc();
            }
            if let Some(instance) = s.expire_pending(timeout) {
                s.journal_seq = sh.journal(&r.ue_id, Event::Failed { instance }, || {
                    m.failed("xapp/timeout".into());
                });
            }
            let located = s.locate(report_ns, sh.params.step_s, max_age_ns);
            if let Some(l) = located {
                // The map learns from every located report (telemetry's position when fresh),
                // unmeasured cells as NaN, de-filtered along the UE's own report sequence.
                for (v, &r) in self.map_row.iter_mut().zip(&self.row) {
                    *v = if r == NOT_MEASURED_DB { f64::NAN } else { r };
                }
                if let Some(m) = s.feed.push(l.step, &self.map_row) {
                    self.map_positions.push(l.here);
                    self.map_values.extend_from_slice(m);
                }
            }
            let (step, here, next) = located.map_or(
                (
                    0,
                    crate::geometry::Position::origin(),
                    crate::geometry::Position::origin(),
                ),
                |l| (l.step, l.here, l.next),
            );
            let meas = Measurement {
                step,
                serving,
                sinr_db: &self.row,
            };
            let sc = StepContext {
                step,
                position: here,
                next_position: next,
            };
            // The fallback runs on the session's own report count, which only grows: the plan's
            // step when inside the plan would do too, but outside it (or without one) there is
            // none, and a peer's clock must not be able to stall or rewind the timer.
            let fallback_meas = Measurement {
                step: s.stats.reports as usize,
                ..meas
            };
            let a3 = s.fallback.decide(&fallback_meas, &sc);
            n_decisions += 1;
            let reason = if s.plan.is_none() {
                Some("no-flight-plan")
            } else if located.is_none() {
                Some("outside-plan")
            } else if s.policy.is_none() {
                Some("plan-refused")
            } else {
                None
            };
            let proposal = match (reason, s.policy.as_mut()) {
                (None, Some(p)) => {
                    let proposal = p.propose(&meas, &sc);
                    match p.used_map() {
                        Some(true) => n_mapped += 1,
                        Some(false) => n_unmapped += 1,
                        None => {}
                    }
                    proposal
                }
                (r, _) => {
                    s.stats.fallbacks += 1;
                    Metrics::reason(&m.fallback_decisions, r.unwrap_or("plan-refused"));
                    Proposal::Decided(a3)
                }
            };
            match (proposal, self.batch.as_mut()) {
                (Proposal::Decided(d), _) => decided.push((i, serving, d)),
                (Proposal::Infer(obs), Some(b)) => {
                    b.push(obs, a3);
                    self.queued.push((i, serving));
                }
                // A learned policy without a model cannot be built; A3 decides if it was.
                (Proposal::Infer(_), None) => decided.push((i, serving, a3)),
            }
        }
        m.ue_decisions.inc_by(n_decisions);
        m.outage_reports.inc_by(n_outage);
        m.unknown_ue_reports.inc_by(n_unknown);
        for (label, n) in [("mapped", n_mapped), ("unmapped", n_unmapped)] {
            if n > 0 {
                m.map_decisions
                    .get_or_create(&StepLabel { step: label.into() })
                    .inc_by(n);
            }
        }
        if !self.map_positions.is_empty() {
            sh.map_reports(&self.map_positions, &self.map_values);
        }
        self.infer(ind, &mut decided);
        let controls = self.commands(ind, decided);
        m.decision_latency_seconds
            .observe(received.elapsed().as_secs_f64());
        controls
    }

    /// One tract call for every batched decision of `ind`, appended to `decided`; A3 decides
    /// for all of them if it fails (counted per UE).
    fn infer(&mut self, ind: &pb::RicIndication, decided: &mut Vec<(usize, CellId, Decision)>) {
        let Some(batch) = self.batch.as_mut().filter(|b| !b.is_empty()) else {
            return;
        };
        let sh = &self.shared;
        let n = batch.len();
        let t = Instant::now();
        let result = batch.decide(&mut self.batched);
        sh.metrics
            .inference_latency_seconds
            .observe(t.elapsed().as_secs_f64());
        if let Err(e) = &result {
            tracing::warn!("inference failed for {n} UEs, a3 decided: {e}");
        }
        for (&(i, serving), &d) in self.queued.iter().zip(&self.batched) {
            if result.is_err() {
                Metrics::reason(&sh.metrics.fallback_decisions, "inference-error");
                let id = &ind.ue_reports[i].ue_id;
                if let Some(s) = sh.sessions().shard(id).get_mut(id) {
                    s.stats.fallbacks += 1;
                }
            }
            decided.push((i, serving, d));
        }
    }

    /// The control requests for the handovers in `decided`, each checked (target declared and
    /// not serving, serving cell unchanged, none in flight) and recorded as pending.
    fn commands(
        &self,
        ind: &pb::RicIndication,
        decided: Vec<(usize, CellId, Decision)>,
    ) -> Vec<pb::RicControlRequest> {
        let sh = &self.shared;
        let m = &sh.metrics;
        let mut controls = Vec::new();
        for (i, serving, d) in decided {
            let Decision::HandoverTo(target) = d else {
                continue;
            };
            let ue = &ind.ue_reports[i].ue_id;
            let mut shard = sh.sessions().shard(ue);
            let Some(s) = shard.get_mut(ue) else {
                continue;
            };
            let reason = if target == serving {
                Some("target-is-serving")
            } else if s.serving != Some(serving) {
                // An acknowledgement on another stream moved the UE while this one was in tract.
                Some("serving-changed")
            } else if target >= self.targets.len() || !self.targets[target] {
                Some("target-not-declared")
            } else if s.pending.is_some() {
                Some("pending")
            } else {
                None
            };
            if let Some(r) = reason {
                Metrics::reason(&m.handover_decisions_suppressed, r);
                continue;
            }
            let instance = sh.next_instance();
            let sent = Event::Sent {
                target,
                instance,
                after_ms: ind.collection_time_ms,
            };
            s.journal_seq = sh.journal(ue, sent, || {
                m.handover_commands_sent.inc();
            });
            s.pending = Some(Pending {
                target,
                instance,
                sent: Instant::now(),
                node: self.node_id,
                after_ms: ind.collection_time_ms,
                restored: false,
                restored_reports: 0,
                seen: false,
            });
            controls.push(pb::RicControlRequest {
                ric_request_id: Some(pb::RicRequestId {
                    // E2T assigns the RIC request id on the wire; in-process the instance
                    // id alone names the command.
                    requestor_id: 0,
                    instance_id: instance,
                }),
                ran_function_id: e2::RC_FUNCTION_ID,
                ue_id: ue.clone(),
                control_style: e2::RC_STYLE_MOBILITY,
                control_action_id: e2::RC_ACTION_HANDOVER,
                target_cell: Some(e2::cell_cgi(target).to_pb()),
                ack_requested: true,
            });
        }
        controls
    }

    /// Handles a control acknowledgement: the handover happened.
    pub fn on_control_ack(&mut self, ack: &pb::RicControlAcknowledge) {
        let sh = &self.shared;
        let instance = ack.ric_request_id.map(|r| r.instance_id);
        let mut shard = sh.sessions().shard(&ack.ue_id);
        let Some(s) = shard.get_mut(&ack.ue_id) else {
            Metrics::reason(&sh.metrics.protocol_errors, "ack-for-unknown-ue");
            return;
        };
        let ours = |p: &Pending| Some(p.instance) == instance && p.node == self.node_id;
        let (target, instance) = if let Some(p) = s.pending.filter(ours) {
            s.serving = Some(p.target);
            s.pending = None;
            (p.target, p.instance)
        } else if let Some(pos) = s.awaiting_ack.iter().position(ours) {
            let p = s.awaiting_ack.swap_remove(pos);
            (p.target, p.instance)
        } else {
            let reason = stray_reason(s, instance, "ack-for-unknown-control");
            Metrics::reason(&sh.metrics.protocol_errors, reason);
            return;
        };
        let acked = Event::Acked {
            target,
            instance,
            confirmed: false,
        };
        s.journal_seq = sh.journal(&ack.ue_id, acked, || {
            sh.metrics.handover_commands_acknowledged.inc();
        });
        s.stats.handovers += 1;
    }

    /// Handles a control failure: counted by cause; the policy may decide again.
    pub fn on_control_failure(&mut self, f: &pb::RicControlFailure) {
        let sh = &self.shared;
        let instance = f.ric_request_id.map(|r| r.instance_id);
        let mut shard = sh.sessions().shard(&f.ue_id);
        let Some(s) = shard.get_mut(&f.ue_id) else {
            Metrics::reason(&sh.metrics.protocol_errors, "failure-for-unknown-ue");
            return;
        };
        let ours = |p: &Pending| Some(p.instance) == instance && p.node == self.node_id;
        let failed = if let Some(p) = s.pending.filter(ours) {
            s.pending = None;
            p.instance
        } else if let Some(pos) = s.awaiting_ack.iter().position(ours) {
            // Already counted as timed out; the node's answer settles it.
            s.awaiting_ack.swap_remove(pos);
            return;
        } else {
            let reason = stray_reason(s, instance, "failure-for-unknown-control");
            Metrics::reason(&sh.metrics.protocol_errors, reason);
            return;
        };
        let cause = e2::cause_metric_label(f.cause.as_ref());
        let event = Event::Failed { instance: failed };
        s.journal_seq = sh.journal(&f.ue_id, event, || sh.metrics.failed(cause));
        s.stats.commands_failed += 1;
    }
}

/// Why an answer matched no command of this node: `answer-from-another-node` when it names a
/// command sent to another node (a peer answering for a node it is not), else `unknown`.
fn stray_reason(
    s: &crate::xapp::sessions::UavSession,
    instance: Option<u32>,
    unknown: &'static str,
) -> &'static str {
    let named = |p: &Pending| Some(p.instance) == instance;
    if s.pending.as_ref().is_some_and(named) || s.awaiting_ack.iter().any(named) {
        "answer-from-another-node"
    } else {
        unknown
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;
    use crate::wire::plan::PlanRecord;
    use crate::xapp::config::XappConfig;

    /// The value of one metric sample of `sh`.
    fn metric(sh: &Shared, name: &str) -> Option<f64> {
        crate::wire::prometheus::sample(&crate::xapp::metrics::render(&sh.registry), name)
    }

    fn shared(policy: &str) -> Arc<Shared> {
        let config = XappConfig {
            policy: policy.into(),
            ..XappConfig::default()
        };
        Shared::new(config, Scenario::default_scenario(), None).unwrap()
    }

    fn report(ue: &str, serving: usize, sinr: &[f64]) -> pb::UeReport {
        pb::UeReport {
            ue_id: ue.into(),
            serving: Some(e2::cell_cgi(serving).to_pb()),
            cells: sinr
                .iter()
                .enumerate()
                .map(|(k, &v)| pb::CellMeasurement {
                    cgi: Some(e2::cell_cgi(k).to_pb()),
                    ss_rsrp_dbm: -90.0,
                    ss_sinr_db: v,
                })
                .collect(),
        }
    }

    fn plan(ue: &str) -> PlanRecord {
        crate::wire::plan::test_plan(ue)
    }

    fn indication(t_ms: i64, reports: Vec<pb::UeReport>) -> pb::RicIndication {
        pb::RicIndication {
            ric_request_id: None,
            ran_function_id: e2::KPM_FUNCTION_ID,
            sequence_number: 0,
            collection_time_ms: t_ms,
            ue_reports: reports,
        }
    }

    const T0_MS: i64 = 1_797_195_600_000; // 2026-12-13T21:00:00Z

    #[test]
    fn reports_with_a_bad_ue_id_are_refused_and_counted_and_the_others_used() {
        // A peer-supplied id the wire allows (E2T decodes UE ids as numbers, but the control
        // loop does not rely on it): 1 kB, or with surrounding whitespace.
        let config = XappConfig {
            policy: "a3".into(),
            unplanned_ues: UnplannedUes::A3,
            ..XappConfig::default()
        };
        let sh = Shared::new(config, Scenario::default_scenario(), None).unwrap();
        let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0], &[1, 2, 3, 4]).unwrap();
        let sinr = [0.0; 5];
        w.on_indication(&indication(
            T0_MS,
            vec![
                report(&"k".repeat(1024), 0, &sinr),
                report(" 7 ", 0, &sinr),
                report("fine", 0, &sinr),
            ],
        ));
        assert_eq!(
            metric(
                &sh,
                "uav_handover_invalid_ue_reports_total{reason=\"bad-ue-id\"}"
            ),
            Some(2.0)
        );
        let views = sh.session_views();
        assert_eq!(views.len(), 1, "only the well-formed UE got a session");
        assert_eq!(views[0].ue_id, "fine");
    }

    #[test]
    fn a_second_registration_of_a_node_id_is_refused_until_the_first_ends() {
        let sh = shared("a3");
        let info = |connection| crate::xapp::NodeInfo {
            connection,
            global_e2_node_id: "e2:1/1".into(),
            served: vec![0],
            neighbours: vec![1],
            indications: 0,
        };
        sh.node_connected(info(1)).unwrap();
        let held = sh.node_connected(info(2)).unwrap_err();
        assert_eq!(held.connection, 1, "the first registration holds");
        assert_eq!(sh.nodes().len(), 1);
        assert_eq!(metric(&sh, "uav_handover_connected_e2_nodes"), Some(1.0));
        sh.node_disconnected(1);
        sh.node_connected(info(2)).unwrap();
        assert_eq!(sh.nodes()[0].connection, 2);
    }

    #[test]
    fn greedy_commands_a_handover_and_the_ack_moves_the_serving_cell() {
        let sh = shared("greedy");
        sh.store_plans(vec![plan("u1")]).unwrap();
        let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0], &[1, 2, 3, 4]).unwrap();
        let c = w.on_indication(&indication(
            T0_MS,
            vec![report("u1", 0, &[0.0, 10.0, -5.0, -5.0, -5.0])],
        ));
        assert_eq!(c.len(), 1);
        assert_eq!(c[0].target_cell, Some(e2::cell_cgi(1).to_pb()));
        // While the command is pending, no second one.
        let c2 = w.on_indication(&indication(
            T0_MS + 100,
            vec![report("u1", 0, &[0.0, 10.0, -5.0, -5.0, -5.0])],
        ));
        assert!(c2.is_empty());
        w.on_control_ack(&pb::RicControlAcknowledge {
            ric_request_id: c[0].ric_request_id,
            ran_function_id: e2::RC_FUNCTION_ID,
            ue_id: "u1".into(),
        });
        assert_eq!(sh.session_view("u1").unwrap().serving_cell, Some(1));
        assert_eq!(
            metric(&sh, "uav_handover_handover_commands_sent_total"),
            Some(1.0)
        );
        assert_eq!(
            metric(&sh, "uav_handover_handover_commands_acknowledged_total"),
            Some(1.0)
        );
        assert_eq!(
            metric(&sh, "uav_handover_handover_decisions_suppressed_total"),
            Some(1.0)
        );
    }

    fn durable(policy: &str, dir: &std::path::Path) -> Arc<Shared> {
        let config = XappConfig {
            policy: policy.into(),
            state_dir: Some(dir.to_path_buf()),
            ..XappConfig::default()
        };
        Shared::new(config, Scenario::default_scenario(), None).unwrap()
    }

    /// A durable xApp in `dir` whose worker for a node serving `served` has just commanded
    /// `u1`'s handover from cell 0 to cell 1.
    fn commanded(
        dir: &std::path::Path,
        served: &[usize],
    ) -> (Arc<Shared>, NodeWorker, pb::RicControlRequest) {
        let sh = durable("greedy", dir);
        sh.store_plans(vec![plan("u1")]).unwrap();
        let others: Vec<usize> = (0..5).filter(|c| !served.contains(c)).collect();
        let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", served, &others).unwrap();
        let mut c = w.on_indication(&indication(
            T0_MS,
            vec![report("u1", 0, &[0.0, 10.0, -5.0, -5.0, -5.0])],
        ));
        assert_eq!(c.len(), 1);
        (sh, w, c.remove(0))
    }

    /// A process that commanded a handover to cell 1 of `u1` and, for `ack`, had it
    /// acknowledged, then died without a snapshot (as under `kill -9`).
    fn killed_after_a_command(dir: &std::path::Path, ack: bool) {
        let (_sh, mut w, c) = commanded(dir, &[0]);
        if ack {
            self::ack(&mut w, &c);
        }
    }

    #[test]
    fn commands_and_acks_since_the_last_snapshot_survive_a_kill() {
        let dir = tempfile::tempdir().unwrap();
        killed_after_a_command(dir.path(), true);
        let sh = durable("greedy", dir.path());
        assert_eq!(
            metric(&sh, "uav_handover_handover_commands_sent_total"),
            Some(1.0)
        );
        assert_eq!(
            metric(&sh, "uav_handover_handover_commands_acknowledged_total"),
            Some(1.0)
        );
        let v = sh.session_view("u1").unwrap();
        assert_eq!((v.serving_cell, v.stats.handovers), (Some(1), 1));
        assert_eq!(v.pending_target, None);
        // A snapshot takes the journal's records in and starts a new generation, so a
        // second restart counts each once.
        sh.snapshot().unwrap();
        drop(sh);
        let sh = durable("greedy", dir.path());
        assert_eq!(
            metric(&sh, "uav_handover_handover_commands_acknowledged_total"),
            Some(1.0)
        );
        assert_eq!(sh.session_view("u1").unwrap().stats.handovers, 1);
    }

    fn ack(w: &mut NodeWorker, c: &pb::RicControlRequest) {
        w.on_control_ack(&pb::RicControlAcknowledge {
            ric_request_id: c.ric_request_id,
            ran_function_id: e2::RC_FUNCTION_ID,
            ue_id: c.ue_id.clone(),
        });
    }

    #[test]
    fn a_replayed_late_ack_does_not_clear_a_newer_command() {
        let dir = tempfile::tempdir().unwrap();
        {
            let (sh, mut w, a) = commanded(dir.path(), &[0, 1]);
            // A report shows the UE on A's target before A's ack; greedy then commands B.
            let b = w.on_indication(&indication(
                T0_MS + 100,
                vec![report("u1", 1, &[0.0, 10.0, 20.0, -5.0, -5.0])],
            ));
            assert_eq!(b.len(), 1);
            ack(&mut w, &a);
            assert_eq!(sh.session_view("u1").unwrap().pending_target, Some(2));
        }
        let sh = durable("greedy", dir.path());
        let v = sh.session_view("u1").unwrap();
        assert_eq!((v.pending_target, v.stats.handovers), (Some(2), 1));
    }

    #[test]
    fn a_command_a_report_showed_done_before_the_snapshot_counts_after_a_kill() {
        let dir = tempfile::tempdir().unwrap();
        {
            let (sh, mut w, _) = commanded(dir.path(), &[0, 1]);
            w.on_indication(&indication(
                T0_MS + 100,
                vec![report("u1", 1, &[0.0, 10.0, -5.0, -5.0, -5.0])],
            ));
            sh.snapshot().unwrap();
            // Killed before the acknowledgement.
        }
        let sh = durable("greedy", dir.path());
        assert_eq!(
            metric(&sh, "uav_handover_handover_commands_acknowledged_total"),
            Some(1.0)
        );
        assert_eq!(
            metric(&sh, "uav_handover_handovers_confirmed_after_restart_total"),
            Some(1.0)
        );
        assert_eq!(sh.session_view("u1").unwrap().stats.handovers, 1);
        assert_eq!(metric(&sh, "uav_handover_active_uavs"), Some(1.0));
        // Counted once: the settlement is journalled.
        drop(sh);
        let sh = durable("greedy", dir.path());
        assert_eq!(sh.session_view("u1").unwrap().stats.handovers, 1);
        assert_eq!(
            metric(&sh, "uav_handover_handovers_confirmed_after_restart_total"),
            Some(1.0)
        );
    }

    #[test]
    fn a_peers_clock_cannot_keep_a_restored_command_pending() {
        let dir = tempfile::tempdir().unwrap();
        killed_after_a_command(dir.path(), false);
        let sh = durable("greedy", dir.path());
        let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0], &[1, 2, 3, 4]).unwrap();
        // Three reports all dated at (or before) the command: the third settles it.
        for k in 0..3 {
            assert_eq!(
                sh.session_view("u1").unwrap().pending_target,
                Some(1),
                "{k}"
            );
            w.on_indication(&indication(
                T0_MS - 100 * k,
                vec![report("u1", 0, &[0.0, -5.0, -5.0, -5.0, -5.0])],
            ));
        }
        let v = sh.session_view("u1").unwrap();
        assert_eq!((v.pending_target, v.stats.commands_failed), (None, 1));
    }

    #[test]
    fn a_deleted_and_refiled_uav_does_not_inherit_its_earlier_sessions_journal() {
        let dir = tempfile::tempdir().unwrap();
        killed_after_a_command(dir.path(), true);
        let sh = durable("greedy", dir.path());
        assert!(sh.remove_uav("u1"));
        sh.store_plans(vec![plan("u1")]).unwrap();
        drop(sh);
        let sh = durable("greedy", dir.path());
        let v = sh.session_view("u1").unwrap();
        assert_eq!((v.serving_cell, v.stats.handovers), (None, 0));
        // The counters keep what happened.
        assert_eq!(
            metric(&sh, "uav_handover_handover_commands_acknowledged_total"),
            Some(1.0)
        );
    }

    #[test]
    fn a_command_whose_answer_died_with_the_process_is_settled_by_the_next_report() {
        for executed in [true, false] {
            let dir = tempfile::tempdir().unwrap();
            killed_after_a_command(dir.path(), false);
            let sh = durable("greedy", dir.path());
            assert_eq!(sh.session_view("u1").unwrap().pending_target, Some(1));
            let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0, 1], &[2, 3, 4]).unwrap();
            // The node sends the same indication again: it says nothing about the command,
            // which stays pending (no second command).
            let c = w.on_indication(&indication(
                T0_MS,
                vec![report("u1", 0, &[0.0, 10.0, -5.0, -5.0, -5.0])],
            ));
            assert!(c.is_empty());
            assert_eq!(sh.session_view("u1").unwrap().pending_target, Some(1));
            // The next report shows whether the node executed it.
            let serving = if executed { 1 } else { 0 };
            w.on_indication(&indication(
                T0_MS + 100,
                vec![report("u1", serving, &[0.0, 10.0, -5.0, -5.0, -5.0])],
            ));
            let v = sh.session_view("u1").unwrap();
            let acked = metric(&sh, "uav_handover_handover_commands_acknowledged_total");
            let confirmed = metric(&sh, "uav_handover_handovers_confirmed_after_restart_total");
            let text = crate::xapp::metrics::render(&sh.registry);
            if executed {
                assert_eq!((acked, confirmed), (Some(1.0), Some(1.0)));
                assert_eq!(v.stats.handovers, 1);
            } else {
                assert_eq!((acked, confirmed), (Some(0.0), Some(0.0)));
                assert_eq!(v.stats.commands_failed, 1);
                assert!(text.contains("cause=\"xapp/restart\"} 1"), "{text}");
            }
        }
    }

    #[test]
    fn an_ack_from_another_node_is_not_counted() {
        let sh = shared("greedy");
        sh.store_plans(vec![plan("u1")]).unwrap();
        let mut victim = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0], &[1, 2, 3, 4]).unwrap();
        let mut rogue = NodeWorker::new(sh.clone(), 2, "gnb-2", &[1], &[0, 2, 3, 4]).unwrap();
        let c = victim.on_indication(&indication(
            T0_MS,
            vec![report("u1", 0, &[0.0, 10.0, -5.0, -5.0, -5.0])],
        ));
        assert_eq!(c.len(), 1);
        let ack = pb::RicControlAcknowledge {
            ric_request_id: c[0].ric_request_id,
            ran_function_id: e2::RC_FUNCTION_ID,
            ue_id: "u1".into(),
        };
        rogue.on_control_ack(&ack);
        assert_eq!(
            sh.session_view("u1").unwrap().serving_cell,
            Some(0),
            "not moved"
        );
        assert_eq!(
            metric(&sh, "uav_handover_handover_commands_acknowledged_total"),
            Some(0.0)
        );
        assert_eq!(
            metric(
                &sh,
                "uav_handover_protocol_errors_total{reason=\"answer-from-another-node\"}"
            ),
            Some(1.0)
        );
        victim.on_control_ack(&ack);
        assert_eq!(sh.session_view("u1").unwrap().serving_cell, Some(1));
        assert_eq!(
            metric(&sh, "uav_handover_handover_commands_acknowledged_total"),
            Some(1.0)
        );
    }

    #[test]
    fn instance_ids_do_not_follow_a_sequence() {
        let sh = shared("greedy");
        let ids: Vec<u32> = (0..64).map(|_| sh.next_instance()).collect();
        let steps: std::collections::HashSet<i64> =
            ids.windows(2).map(|w| w[1] as i64 - w[0] as i64).collect();
        assert!(steps.len() > 60, "{ids:?}");
    }

    #[test]
    fn failure_causes_from_peers_are_a_closed_label_set() {
        let sh = shared("greedy");
        sh.store_plans(vec![plan("u1")]).unwrap();
        let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0], &[1, 2, 3, 4]).unwrap();
        for i in 0..300 {
            let c = w.on_indication(&indication(
                T0_MS + 100 * i,
                vec![report("u1", 0, &[0.0, 10.0, -5.0, -5.0, -5.0])],
            ));
            w.on_control_failure(&pb::RicControlFailure {
                ric_request_id: c[0].ric_request_id,
                ran_function_id: e2::RC_FUNCTION_ID,
                ue_id: "u1".into(),
                cause: Some(e2::cause(
                    pb::cause::Group::E2Node,
                    &format!("random-{i}\nforged log line"),
                    "",
                )),
            });
        }
        let text = crate::xapp::metrics::render(&sh.registry);
        let series = text
            .lines()
            .filter(|l| l.starts_with("uav_handover_handover_commands_failed_total{"))
            .count();
        assert_eq!(series, 1, "{text}");
        assert_eq!(
            metric(
                &sh,
                "uav_handover_handover_commands_failed_total{cause=\"e2-node/other\"}"
            ),
            Some(300.0)
        );
    }

    #[test]
    fn unknown_ues_are_counted_and_skipped() {
        let sh = shared("greedy");
        let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0], &[1]).unwrap();
        let c = w.on_indication(&indication(
            T0_MS,
            vec![report("stranger", 0, &[0.0, 10.0, 0.0, 0.0, 0.0])],
        ));
        assert!(c.is_empty());
        assert_eq!(
            metric(&sh, "uav_handover_unknown_ue_reports_total"),
            Some(1.0)
        );
        assert!(sh.session_views().is_empty());
    }

    #[test]
    fn a_handover_is_never_commanded_to_an_undeclared_cell() {
        let sh = shared("greedy");
        sh.store_plans(vec![plan("u1")]).unwrap();
        // The node declares no neighbours: cell 1 is not a target.
        let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0], &[]).unwrap();
        let c = w.on_indication(&indication(
            T0_MS,
            vec![report("u1", 0, &[0.0, 10.0, -5.0, -5.0, -5.0])],
        ));
        assert!(c.is_empty());
        assert_eq!(
            metric(
                &sh,
                "uav_handover_handover_decisions_suppressed_total{reason=\"target-not-declared\"}"
            ),
            Some(1.0)
        );
    }

    #[test]
    fn reports_outside_the_plan_fall_back_to_a3() {
        let sh = shared("greedy");
        sh.store_plans(vec![plan("u1")]).unwrap();
        let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0], &[1]).unwrap();
        w.on_indication(&indication(
            T0_MS + 3_600_000,
            vec![report("u1", 0, &[0.0, 1.0, -5.0, -5.0, -5.0])],
        ));
        assert_eq!(
            metric(
                &sh,
                "uav_handover_fallback_decisions_total{reason=\"outside-plan\"}"
            ),
            Some(1.0)
        );
    }

    #[test]
    fn a_failed_command_is_counted_by_cause_and_may_be_retried() {
        let sh = shared("greedy");
        sh.store_plans(vec![plan("u1")]).unwrap();
        let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0], &[1]).unwrap();
        let r = || vec![report("u1", 0, &[0.0, 10.0, -5.0, -5.0, -5.0])];
        let c = w.on_indication(&indication(T0_MS, r()));
        w.on_control_failure(&pb::RicControlFailure {
            ric_request_id: c[0].ric_request_id,
            ran_function_id: e2::RC_FUNCTION_ID,
            ue_id: "u1".into(),
            cause: Some(e2::cause(
                pb::cause::Group::E2Node,
                "control-processing-overload",
                "",
            )),
        });
        let c2 = w.on_indication(&indication(T0_MS + 100, r()));
        assert_eq!(c2.len(), 1, "retried after the failure");
        assert_eq!(
            metric(
                &sh,
                "uav_handover_handover_commands_failed_total{cause=\"e2-node/control-processing-overload\"}"
            ),
            Some(1.0)
        );
    }
}
