//! The control loop: a resolved indication ([`crate::e2::Indication`]) -> per-UAV session ->
//! the shared observation -> policy -> handover [`Command`]s, and the [`Answer`]s to them.
//! Network-free and wire-free: a RIC adapter (`ric/e2t.rs`) decodes and resolves what its RIC
//! sends, hands the worker domain types, and encodes what the worker returns, so the loop is
//! tested without sockets or codecs.
//!
//! Per UE report: the session is the UE's (a UE without a flight plan is unknown and skipped,
//! or handled by A3 per `unplanned_ues`); the step index and position come from the plan at
//! the report's collection time (fresh telemetry overrides the position); the policy decides
//! through the [`crate::policy::Policy`] trait, and every learned decision of one indication
//! goes through one batched tract call ([`QBatch`]). A handover is commanded only to a cell the
//! serving node declared (served or neighbour), only when no command is in flight for the UE,
//! and never to the serving cell. Every change to a session's command state goes through
//! [`Shared::commit`] (journal, count, apply).
//!
//! Length: ~430 lines of code; the rest are its network-free unit tests, kept at the bottom.

use hashbrown::hash_map::EntryRef;
use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::e2::{
    Answer, Cause, CauseValue, Command, Indication, InvalidReport, NOT_MEASURED_DB, Outcome,
    Report, sm,
};
use crate::policy::ddqn::QBatch;
use crate::policy::{CellId, Decision, Measurement, Policy, Proposal, StepContext};
use crate::xapp::commands::{AnswerMatch, AwaitingWhy, Origin};
use crate::xapp::config::UnplannedUes;
use crate::xapp::error::XappError;
use crate::xapp::journal::Event;
use crate::xapp::metrics::{
    FallbackReason, MapStep, Metrics, ProtocolError, StepLabel, Suppressed,
};
use crate::xapp::session_store::UeKey;
use crate::xapp::state::Shared;

/// The per-stream side of the loop: one per subscribed node, owning its tract state and
/// buffers.
pub struct NodeWorker {
    /// The xApp.
    shared: Arc<Shared>,
    /// The subscription's registry id.
    connection: u64,
    /// The node's key (of its E2 node id): commands sent through this worker may be answered
    /// only for this node.
    node_id: u32,
    /// Cells the node serves (by scenario index): a report's serving cell must be one.
    served: Vec<bool>,
    /// Cells a command may target: served and declared neighbours.
    targets: Vec<bool>,
    /// The learned decisions of one indication, for one model call (learned policies only).
    batch: Option<QBatch>,
    /// Their decisions.
    batched: Vec<Decision>,
    /// Report index and serving cell of each batched decision, and whether its report was
    /// one a record taken up counted already (its fallback is not counted again).
    queued: Vec<(usize, CellId, bool)>,
    /// Whether the commands are returned proposed, to be claimed and committed by the caller
    /// ([`NodeWorker::claim_before_commit`]).
    claiming: bool,
    /// Several replicas: the session records this indication brought, to write to Redis in
    /// its round trip ([`NodeWorker::share_sessions`]; `None`: a single replica).
    records: Option<Vec<crate::replica::sessions::Write>>,
    /// Reasons of the reports the last resolution left out.
    invalid: Vec<InvalidReport>,
    /// Positions of this indication's reports for the radio map.
    map_positions: Vec<crate::geometry::Position>,
    /// Their de-filtered measurements, `n_cells` each.
    map_values: Vec<f64>,
    /// One report's SINR per cell with unmeasured cells as NaN.
    map_row: Vec<f64>,
}

impl NodeWorker {
    /// A worker for the node `node_id` (its E2 node id) on `connection`, serving `served` with
    /// `neighbours`.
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
        for &c in served.iter().filter(|&&c| c < n) {
            s[c] = true;
            t[c] = true;
        }
        for &c in neighbours.iter().filter(|&&c| c < n) {
            t[c] = true;
        }
        let batch = match shared.model() {
            Some(m) => Some(QBatch::new(m)?),
            None => None,
        };
        let node_id = shared.nodes.key(node_id);
        Ok(NodeWorker {
            shared,
            connection,
            node_id,
            served: s,
            targets: t,
            batch,
            batched: Vec::new(),
            queued: Vec::new(),
            claiming: false,
            records: None,
            invalid: Vec::new(),
            map_positions: Vec::new(),
            map_values: Vec::new(),
            map_row: vec![f64::NAN; n],
        })
    }

    /// Resolves a decoded KPM indication of this node (the one validation boundary): CGIs to
    /// scenario cells, the serving cell one this node serves; what is left out is counted by
    /// reason.
    pub fn resolve(&mut self, ind: &sm::Indication) -> Indication {
        self.invalid.clear();
        let r = self
            .shared
            .cells
            .resolve(ind, &self.served, &mut self.invalid);
        for &why in &self.invalid {
            Metrics::reason(&self.shared.metrics.invalid_ue_reports, why);
        }
        r
    }

    /// Handles one resolved indication; returns the handover commands to send to this node.
    pub fn on_indication(&mut self, ind: &Indication) -> Vec<Command> {
        self.on_indication_at(ind, Instant::now())
    }

    /// [`NodeWorker::on_indication`] received at `received` (the clock of the command
    /// timeouts; tests pass their own).
    pub(crate) fn on_indication_at(&mut self, ind: &Indication, received: Instant) -> Vec<Command> {
        let sh = self.shared.clone();
        let m = &sh.metrics;
        m.indications_received.inc();
        sh.nodes.indication(self.connection);
        let report_ns = ind.collection_time_ms as i128 * 1_000_000;
        let max_age_ns = sh.config.telemetry_max_age_ms as i128 * 1_000_000;
        let timeout = Duration::from_millis(sh.config.control_timeout_ms);
        let live = Origin::Live {
            node: self.node_id,
            now: received,
        };
        let mut decided: Vec<(usize, CellId, Decision)> = Vec::with_capacity(ind.len());
        self.queued.clear();
        // Counted locally and added once: thousands of UEs share one indication.
        let (mut n_decisions, mut n_outage, mut n_unknown) = (0u64, 0u64, 0u64);
        let (mut n_mapped, mut n_unmapped, mut n_counted) = (0u64, 0u64, 0u64);
        self.map_positions.clear();
        self.map_values.clear();
        m.ue_reports_received.inc_by(ind.received() as u64);
        for (i, r) in ind.reports().enumerate() {
            let Report {
                ue,
                serving,
                sinr_db,
            } = r;
            let key = UeKey::new(ue);
            let key = key.as_str();
            let mut shard = sh.sessions.shard(key);
            // One lookup on the hot path (the UE is known), one insert for a new one.
            let s = match shard.entry_ref(key) {
                EntryRef::Occupied(o) => o.into_mut(),
                EntryRef::Vacant(v) => {
                    if sh.config.unplanned_ues == UnplannedUes::Ignore {
                        n_unknown += 1;
                        continue;
                    }
                    match sh.unplanned_session(key) {
                        Some(mut new) => {
                            // A new session: what an earlier one of this UE journalled does not
                            // apply to it (nor to a plan filed for it later).
                            sh.commit(&mut new, Event::Started, live, None);
                            v.insert(new)
                        }
                        None => {
                            Metrics::reason(&m.invalid_ue_reports, InvalidReport::SessionLimit);
                            continue;
                        }
                    }
                }
            };
            // A UE is bound to the node that serves it: another node's report of it is used
            // only when a handover we commanded to this node's cell, or the serving node's
            // silence about it (a radio link failure, a re-establishment), explains the move.
            if let (Some(cur), Some(heard)) = (s.cmd.serving(), s.serving_heard) {
                if cur != serving && !self.served.get(cur).copied().unwrap_or(false) {
                    let commanded = s.cmd.pending().is_some_and(|p| p.target() == serving)
                        || s.cmd.awaiting().iter().any(|a| a.target == serving)
                        || s.claimed_elsewhere.is_some_and(|c| {
                            c.target == serving
                                && received.saturating_duration_since(c.at) < timeout
                        });
                    let silent = received.saturating_duration_since(heard)
                        >= crate::xapp::sessions::NODE_SILENCE;
                    // Several replicas: its last serving cell, or the target of the command in
                    // flight, is on a node another replica holds: it went there (and that
                    // replica handed it over here), or its nodes were taken over.
                    // So may it have when the nodes held here changed since it was last heard.
                    let moved = sh.replica.as_ref().is_some_and(|r| {
                        r.cell_elsewhere(cur)
                            || s.heard_epoch != r.epoch()
                            || s.cmd
                                .pending()
                                .is_some_and(|p| r.cell_elsewhere(p.target()))
                    });
                    if !commanded && !silent && !moved {
                        Metrics::reason(&m.invalid_ue_reports, InvalidReport::OtherNodesUe);
                        continue;
                    }
                }
            }
            s.serving_heard = Some(received);
            if let Some(c) = s.claimed_elsewhere.filter(|c| c.source != serving) {
                // On the claim's target: another replica's command ran. Its acknowledgement
                // went to that replica, and the record taken up was written before it (or
                // there was none): counted here, unless a command of this replica's own to
                // that cell will count it, or the claim is too old to be the one that ran.
                // On a third cell: it went elsewhere; the claim explains nothing more.
                s.claimed_elsewhere = None;
                let own = s.cmd.pending().is_some_and(|p| p.target() == serving)
                    || s.cmd.awaiting().iter().any(|a| a.target == serving);
                if c.target == serving
                    && c.count
                    && !own
                    && s.cmd.serving() != Some(serving)
                    && received.saturating_duration_since(c.at) < timeout
                {
                    let mut stats = s.cmd.stats();
                    stats.handovers = stats.handovers.saturating_add(1);
                    s.cmd.adopt_stats(stats);
                }
            }
            if let Some(r) = &sh.replica {
                s.heard_epoch = r.epoch();
            }
            s.last_seen = received;
            // Several replicas: a report the record taken up already counted (sent again to
            // the node's new subscriber) is decided on, but not counted nor mapped again.
            let counted = s
                .counted_before
                .take()
                .is_some_and(|t| ind.collection_time_ms <= t);
            if counted {
                n_counted += 1;
            } else {
                let outage = sinr_db[serving] < sh.params.sinr_threshold_db;
                n_outage += outage as u64;
                s.cmd.count_report(outage);
                s.counted_ms = Some(ind.collection_time_ms);
            }
            let was_active = s.cmd.serving().is_some();
            // A command restored after a restart is settled by the first report collected after
            // it (or the third since the restart): executed when the UE is on its target.
            if let Some(ev) = s.cmd.settle_restored(serving, ind.collection_time_ms) {
                let cause = matches!(ev, Event::Failed { .. }).then_some(Cause::RESTART);
                sh.commit(s, ev, live, cause);
            }
            // Several replicas: a command to a cell of another replica's node, still in flight
            // when the UE is reported here on a cell that is neither its source nor its target,
            // was executed (the UE went there
            // and was handed back) and its acknowledgement is late: seen done, counted when the
            // acknowledgement comes (or on expiry), as a report of the UE on its target does.
            if let Some(r) = &sh.replica {
                // Not while it is still on the cell it was commanded from (the command may not
                // have run yet): only a report on a third cell proves it went and came back.
                if let Some(target) = s.cmd.pending().map(|p| p.target()).filter(|&t| {
                    t != serving && s.cmd.serving() != Some(serving) && r.cell_elsewhere(t)
                }) {
                    sh.commit(s, Event::Serving { cell: target }, live, None);
                }
            }
            // A new serving cell (journalled: a command to it is done).
            if let Some(ev) = s.cmd.serving_event(serving) {
                sh.commit(s, ev, live, None);
            }
            if !was_active {
                m.active_uavs.inc();
            }
            for ev in s.cmd.expiries(timeout, received) {
                let cause = matches!(ev, Event::TimedOut { .. }).then_some(Cause::TIMEOUT);
                sh.commit(s, ev, live, cause);
            }
            s.cmd.prune(timeout, received);
            let located = s.locate(report_ns, sh.params.step_s, max_age_ns);
            if let Some(l) = located.filter(|_| !counted) {
                // The map learns from every located report (telemetry's position when fresh),
                // unmeasured cells as NaN, de-filtered along the UE's own report sequence.
                for (v, &r) in self.map_row.iter_mut().zip(sinr_db) {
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
                sinr_db,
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
                step: s.cmd.stats().reports as usize,
                ..meas
            };
            let a3 = s.fallback.decide(&fallback_meas, &sc);
            n_decisions += 1;
            // The configured policy decides inside a plan it accepted; A3 otherwise, counted
            // by why.
            let policy = match (s.plan.is_some(), located.is_some(), s.policy.as_mut()) {
                (false, _, _) => Err(FallbackReason::NoFlightPlan),
                (true, false, _) => Err(FallbackReason::OutsidePlan),
                (true, true, None) => Err(FallbackReason::PlanRefused),
                (true, true, Some(p)) => Ok(p),
            };
            let fallback_decides = policy.is_err();
            let proposal = match policy {
                Ok(p) => {
                    let proposal = p.propose(&meas, &sc);
                    match p.used_map() {
                        Some(true) => n_mapped += 1,
                        Some(false) => n_unmapped += 1,
                        None => {}
                    }
                    proposal
                }
                Err(why) => {
                    // A report the record taken up counted already: its fallback too.
                    if !counted {
                        s.cmd.count_fallback();
                    }
                    Metrics::reason(&m.fallback_decisions, why);
                    Proposal::Decided(a3)
                }
            };
            match (proposal, self.batch.as_mut()) {
                (Proposal::Decided(d), _) => decided.push((i, serving, d)),
                (Proposal::Infer(obs), Some(b)) => {
                    b.push(obs, a3);
                    self.queued.push((i, serving, counted));
                }
                // A learned policy without a model cannot be built; A3 decides if it was.
                (Proposal::Infer(_), None) => decided.push((i, serving, a3)),
            }
            if let Some(records) = self.records.as_mut() {
                Self::note_record(&sh, key, s, fallback_decides, records);
            }
        }
        m.ue_decisions.inc_by(n_decisions);
        m.outage_reports.inc_by(n_outage);
        m.unknown_ue_reports.inc_by(n_unknown);
        m.session_records(
            crate::xapp::metrics::SessionRecordOutcome::CountedAlready,
            n_counted,
        );
        for (step, n) in [(MapStep::Mapped, n_mapped), (MapStep::Unmapped, n_unmapped)] {
            if n > 0 {
                m.map_decisions.get_or_create(&StepLabel { step }).inc_by(n);
            }
        }
        if !self.map_positions.is_empty() {
            sh.map_reports(&self.map_positions, &self.map_values);
        }
        self.infer(ind, &mut decided);
        let proposed = self.proposed(ind, decided);
        let controls = if self.claiming {
            self.note_commanded(&proposed);
            proposed
        } else {
            let granted = vec![true; proposed.len()];
            self.commit_commands(ind.collection_time_ms, received, proposed, &granted)
        };
        m.decision_latency_seconds
            .observe(received.elapsed().as_secs_f64());
        controls
    }

    /// Has [`NodeWorker::on_indication`] return its commands proposed, not committed: the
    /// caller claims them first (several replicas, [`crate::replica::claim`]) and commits them
    /// with [`NodeWorker::commit_commands`].
    pub(crate) fn claim_before_commit(&mut self) {
        self.claiming = true;
    }

    /// Several replicas: has [`NodeWorker::on_indication`] note the session records due
    /// ([`crate::replica::sessions`]), for the caller to write with its claims
    /// ([`NodeWorker::take_records`]); and [`NodeWorker::stale`] and [`NodeWorker::take_up`]
    /// bring in what another replica wrote of a UE before it is decided on here.
    pub(crate) fn share_sessions(&mut self) {
        if self.shared.replica.is_some() {
            self.records = Some(Vec::new());
        }
    }

    /// The session records the last indication brought (empty for a single replica).
    pub(crate) fn take_records(&mut self) -> Vec<crate::replica::sessions::Write> {
        self.records
            .as_mut()
            .map(std::mem::take)
            .unwrap_or_default()
    }

    /// Adds `s`'s record to `records` if one is due (`fallback_decides`: a change of the A3
    /// fallback's memory makes one due only while the fallback decides; else it rides along
    /// with the next record: for a planned UAV it is the memory of a policy not deciding, and
    /// its timer changes, on every policy, made a third of the records).
    fn note_record(
        sh: &Shared,
        ue: &str,
        s: &mut crate::xapp::sessions::UavSession,
        fallback_decides: bool,
        records: &mut Vec<crate::replica::sessions::Write>,
    ) {
        let pending = Self::in_flight_of(s);
        Self::note_record_pending(sh, ue, s, fallback_decides, pending, records);
    }

    /// The command a record of `s` names as in flight: its own, or another replica's command
    /// claimed from the UE's cell, taken up here while it may still run. When that one runs,
    /// the UE is reported on its target's node, and that node's holder counts the handover
    /// from this record (this replica sees neither the move nor the acknowledgement).
    fn in_flight_of(s: &crate::xapp::sessions::UavSession) -> Option<u32> {
        s.cmd
            .pending()
            .map(|p| p.instance())
            .or_else(|| s.claimed_elsewhere.filter(|c| c.count).map(|c| c.instance))
    }

    /// [`NodeWorker::note_record`] naming `pending` as the command in flight (one proposed
    /// and about to be claimed, not committed yet).
    fn note_record_pending(
        sh: &Shared,
        ue: &str,
        s: &mut crate::xapp::sessions::UavSession,
        fallback_decides: bool,
        pending: Option<u32>,
        records: &mut Vec<crate::replica::sessions::Write>,
    ) {
        let Some(r) = &sh.replica else {
            return;
        };
        let now = Self::mark_of(s, pending);
        let (stats, fallback, policy) = (s.cmd.stats_for_record(), now.fallback, now.policy);
        if s.shared
            .is_some_and(|last| !last.due(&now, fallback_decides))
        {
            return;
        }
        let record = crate::replica::sessions::SessionRecord {
            by: r.incarnation().to_string(),
            serving: now.serving,
            stats,
            fallback,
            policy,
            pending,
            generation: s.generation,
            plan: s.plan.as_deref().map(crate::replica::sessions::plan_id),
            heard_ms: s.counted_ms,
        };
        match serde_json::to_string(&record) {
            Ok(json) => {
                let w = crate::replica::sessions::Write {
                    ue: ue.to_string(),
                    generation: s.generation,
                    reports: stats.reports,
                    json,
                };
                // One record a UE an indication: a command's note replaces the loop's (of the
                // same report count, it would not land after it). The loop notes each UE once,
                // so only a command's note looks for an earlier one.
                let earlier = if pending.is_some() && s.cmd.pending().is_none() {
                    records.iter_mut().rev().find(|x| x.ue == ue)
                } else {
                    None
                };
                match earlier {
                    Some(x) => *x = w,
                    None => records.push(w),
                }
                s.shared = Some(now);
            }
            Err(e) => tracing::warn!("session record of UE {ue} not written: {e}"),
        }
    }

    /// What a record of `s` written now would hold (`pending`: its command in flight).
    fn mark_of(
        s: &crate::xapp::sessions::UavSession,
        pending: Option<u32>,
    ) -> crate::xapp::sessions::SharedMark {
        let stats = s.cmd.stats_for_record();
        crate::xapp::sessions::SharedMark {
            serving: s.cmd.serving(),
            handovers: stats.handovers,
            commands_failed: stats.commands_failed,
            fallback: s.fallback.memory(),
            policy: s.policy.as_ref().and_then(|p| p.memory()),
            pending,
            reports: stats.reports,
        }
    }

    /// Several replicas: notes the records of the UEs `commands` are for, naming each
    /// command: they are written with its claim, before it is sent, so that the replica the UE
    /// goes to finds the record the command left from, with the reports counted up to it.
    fn note_commanded(&mut self, commands: &[Command]) {
        let sh = self.shared.clone();
        let Some(records) = self.records.as_mut() else {
            return;
        };
        for c in commands {
            let key = UeKey::new(c.ue);
            let mut shard = sh.sessions.shard(key.as_str());
            if let Some(s) = shard.get_mut(key.as_str()) {
                Self::note_record_pending(&sh, key.as_str(), s, true, Some(c.instance), records);
            }
        }
    }

    /// Several replicas: the records of `written` did not land (Redis did not answer, or the
    /// node's lease is another's): their sessions write a record again at their next report.
    pub(crate) fn unmark(&self, written: &[crate::replica::sessions::Write]) {
        for w in written {
            self.shared
                .sessions
                .with_session(&w.ue, |s| s.shared = None);
        }
    }

    /// Several replicas: the records of the UEs whose commands another replica's claim refused.
    /// Each was written naming the refused command as in flight (with its claim, in the same
    /// round trip); it is written again as the session stands, naming the other replica's
    /// command if it was taken up here, which the holder of that command's target needs.
    pub(crate) fn records_after_refusal(
        &mut self,
        ues: &[crate::e2::UeId],
    ) -> Vec<crate::replica::sessions::Write> {
        let sh = self.shared.clone();
        let mut records = Vec::new();
        if sh.replica.is_none() || self.records.is_none() {
            return records;
        }
        for &ue in ues {
            let key = UeKey::new(ue);
            sh.sessions.with_session(key.as_str(), |s| {
                s.shared = None;
                Self::note_record(&sh, key.as_str(), s, true, &mut records);
            });
        }
        records
    }

    /// Several replicas: the records of every session this node serves that changed since its
    /// last record (an acknowledgement after its last report included), written when the node
    /// is given up (its lease given back or lapsed, or the
    /// xApp stopping): the replica taking it over goes on from the last report decided here,
    /// its report counts included.
    pub(crate) fn final_records(&mut self) -> Vec<crate::replica::sessions::Write> {
        let sh = self.shared.clone();
        let mut records = Vec::new();
        if sh.replica.is_none() || self.records.is_none() {
            return records;
        }
        for mut shard in sh.sessions.each() {
            for (ue, s) in shard.iter_mut() {
                let here = s
                    .cmd
                    .serving()
                    .is_some_and(|c| self.served.get(c).copied().unwrap_or(false));
                let pending = Self::in_flight_of(s);
                if here && s.shared.is_some_and(|m| m != Self::mark_of(s, pending)) {
                    s.shared = None;
                    Self::note_record(&sh, ue.as_str(), s, true, &mut records);
                }
            }
        }
        records
    }

    /// Several replicas: the UEs of `ind` (with the cell each is reported on) whose sessions
    /// another replica may have decided on since this one last did: never reported here since
    /// the session was made, last served by a cell of a node this replica does not hold, or
    /// last heard before the nodes held here changed. Empty in the steady state.
    pub(crate) fn stale(&self, ind: &Indication) -> Vec<(String, CellId)> {
        let sh = &self.shared;
        let (Some(r), Some(_)) = (&sh.replica, &self.records) else {
            return Vec::new();
        };
        let epoch = r.epoch();
        let mut out = Vec::new();
        for rep in ind.reports() {
            let key = UeKey::new(rep.ue);
            let shard = sh.sessions.shard(key.as_str());
            let Some(s) = shard.get(key.as_str()) else {
                continue;
            };
            let stale = s.serving_heard.is_none()
                || s.heard_epoch != epoch
                || s.cmd.serving().is_none_or(|c| r.cell_elsewhere(c));
            if stale {
                out.push((key.as_str().to_string(), rep.serving));
            }
        }
        out
    }

    /// Takes up what Redis holds of the `stale` UEs' sessions (`found`, in order): a record
    /// another incarnation wrote of the same plan, of a newer generation than this session's
    /// (or the same one with as many reports as this replica counted or more), gives the
    /// session its counters and its policies' memories, and the next generation; a handover
    /// it was written before (it names the claimed command in flight from its source, and the
    /// UE is reported on the target) is counted. The next report writes this replica's own
    /// record.
    pub(crate) fn take_up(
        &mut self,
        stale: &[(String, CellId)],
        found: Vec<crate::replica::sessions::Found>,
    ) {
        let sh = self.shared.clone();
        let Some(r) = &sh.replica else {
            return;
        };
        use crate::xapp::metrics::SessionRecordOutcome as O;
        let now = Instant::now();
        let live = Origin::Live {
            node: self.node_id,
            now,
        };
        for ((ue, serving), f) in stale.iter().zip(found) {
            // Another replica's command claimed from the cell the UE is on may still run (even
            // with no record: a Redis restarted empty holds only the claims made since): its
            // target's report of the UE is then believed at once, and counted as its handover
            // unless a record taken up counts it already.
            let claim = f
                .command
                .filter(|&(_, source, target)| source == *serving && target != *serving)
                .filter(|_| f.claimant.as_deref() != Some(r.incarnation()));
            // Counted on arrival unless the record names the target as serving (written after
            // the acknowledgement, it counts the handover).
            let count = f
                .record
                .as_ref()
                .is_none_or(|rec| claim.is_some_and(|(_, _, t)| rec.serving != Some(t)));
            sh.sessions.with_session(ue, |s| {
                // Set outright: a claim gone since the last read explains nothing. One of this
                // session's own commands (a restart's restored one) is left to it.
                let own = s.cmd.pending().map(|p| p.instance());
                s.claimed_elsewhere =
                    claim
                        .filter(|&(i, _, _)| own != Some(i))
                        .map(|(instance, source, target)| {
                            crate::xapp::sessions::ClaimedElsewhere {
                                source,
                                target,
                                instance,
                                count,
                                at: now,
                            }
                        });
            });
            let Some(rec) = f.record else {
                sh.metrics.session_records(O::NoneFound, 1);
                continue;
            };
            if rec.by == r.incarnation() {
                // Its own: this replica's session is as new.
                continue;
            }
            let outcome = sh.sessions.with_session(ue, |s| {
                let plan = s.plan.as_deref().map(crate::replica::sessions::plan_id);
                if rec.plan != plan {
                    // Superseded: this session's records write on past it, from its own state.
                    s.generation = s.generation.max(rec.generation.saturating_add(1));
                    s.shared = None;
                    return O::OtherPlan;
                }
                let newer = rec.generation > s.generation
                    || (rec.generation == s.generation
                        && rec.stats.reports >= s.cmd.stats().reports);
                if !newer {
                    return O::OlderThanHere;
                }
                let mut stats = rec.stats;
                // Written with the claim of the command that moved the UE here.
                let handed = f.command.is_some_and(|(instance, source, target)| {
                    rec.pending == Some(instance)
                        && rec.serving == Some(source)
                        && source != *serving
                        && target == *serving
                });
                if handed {
                    stats.handovers = stats.handovers.saturating_add(1);
                }
                s.generation = rec.generation.saturating_add(1);
                // A command of this replica's own still in flight, from a cell the UE has left
                // for one that is neither its source nor its target, ran: the replicas the UE
                // went to since counted it (the record goes on from its claim's). It is seen
                // done before the counters are taken up, so that its acknowledgement, when it
                // comes, counts it here once.
                if let Some(target) = s.cmd.pending().map(|p| p.target()).filter(|&t| {
                    t != *serving && s.cmd.serving() != Some(*serving) && r.cell_elsewhere(t)
                }) {
                    sh.commit(s, Event::Serving { cell: target }, live, None);
                }
                s.cmd.take_up_stats(stats);
                s.counted_ms = rec.heard_ms;
                // Only a report on the record's own cell can be one it counted (its node's
                // step sent again): another node's time stamps are another clock's.
                s.counted_before = rec.heard_ms.filter(|_| rec.serving == Some(*serving));
                s.fallback.recall(&rec.fallback.unwrap_or_default());
                if let (Some(p), Some(m)) = (s.policy.as_mut(), rec.policy.as_ref()) {
                    p.recall(m);
                }
                s.shared = None;
                O::TakenUp
            });
            if let Some(o) = outcome {
                sh.metrics.session_records(o, 1);
            }
        }
    }

    /// One tract call for every batched decision of `ind`, appended to `decided`; A3 decides
    /// for all of them if it fails (counted per UE).
    fn infer(&mut self, ind: &Indication, decided: &mut Vec<(usize, CellId, Decision)>) {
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
        for (&(i, serving, counted), &d) in self.queued.iter().zip(&self.batched) {
            if result.is_err() {
                Metrics::reason(
                    &sh.metrics.fallback_decisions,
                    FallbackReason::InferenceError,
                );
                if let Some(r) = ind.report(i).filter(|_| !counted) {
                    let key = UeKey::new(r.ue);
                    sh.sessions
                        .with_session(key.as_str(), |s| s.cmd.count_fallback());
                }
            }
            decided.push((i, serving, d));
        }
    }

    /// The commands for the handovers in `decided`, each checked (target declared and not
    /// serving, serving cell unchanged, none in flight), not committed yet.
    fn proposed(&self, ind: &Indication, decided: Vec<(usize, CellId, Decision)>) -> Vec<Command> {
        let sh = &self.shared;
        let mut commands = Vec::new();
        for (i, serving, d) in decided {
            let Decision::HandoverTo(target) = d else {
                continue;
            };
            let Some(r) = ind.report(i) else {
                continue;
            };
            let key = UeKey::new(r.ue);
            let shard = sh.sessions.shard(key.as_str());
            let Some(s) = shard.get(key.as_str()) else {
                continue;
            };
            let reason = if target == serving {
                Some(Suppressed::TargetIsServing)
            } else if s.cmd.serving() != Some(serving) {
                // An acknowledgement on another stream moved the UE while this one was in tract.
                Some(Suppressed::ServingChanged)
            } else if !self.targets.get(target).copied().unwrap_or(false) {
                Some(Suppressed::TargetNotDeclared)
            } else {
                Self::in_flight(s, serving)
            };
            if let Some(r) = reason {
                Metrics::reason(&sh.metrics.handover_decisions_suppressed, r);
                continue;
            }
            commands.push(Command {
                ue: r.ue,
                target,
                instance: sh.next_instance(),
                serving,
            });
        }
        commands
    }

    /// Why a command for session `s`, decided on `serving`, may not be sent now, if it may not:
    /// the UE moved since, or a command for it is in flight.
    fn in_flight(s: &crate::xapp::sessions::UavSession, serving: CellId) -> Option<Suppressed> {
        if s.cmd.serving() != Some(serving) {
            Some(Suppressed::ServingChanged)
        } else if s.cmd.pending().is_some() {
            Some(Suppressed::Pending)
        } else {
            None
        }
    }

    /// Commits the `granted` ones of `proposed` (decided on an indication collected at
    /// `collected_ms`, received at `received`) as sent, checked again (an answer on another
    /// stream may have moved the UE meanwhile); the others were claimed by another replica.
    /// Returns the commands to send.
    pub(crate) fn commit_commands(
        &self,
        collected_ms: i64,
        received: Instant,
        proposed: Vec<Command>,
        granted: &[bool],
    ) -> Vec<Command> {
        let sh = &self.shared;
        let m = &sh.metrics;
        let live = Origin::Live {
            node: self.node_id,
            now: received,
        };
        let mut commands = Vec::with_capacity(proposed.len());
        for (c, &ok) in proposed.into_iter().zip(granted) {
            if !ok {
                Metrics::reason(
                    &m.handover_decisions_suppressed,
                    Suppressed::ClaimedElsewhere,
                );
                continue;
            }
            let key = UeKey::new(c.ue);
            let mut shard = sh.sessions.shard(key.as_str());
            let Some(s) = shard.get_mut(key.as_str()) else {
                continue;
            };
            if let Some(r) = Self::in_flight(s, c.serving) {
                Metrics::reason(&m.handover_decisions_suppressed, r);
                continue;
            }
            let sent = Event::Sent {
                target: c.target,
                instance: c.instance,
                after_ms: collected_ms,
            };
            sh.commit(s, sent, live, None);
            commands.push(c);
        }
        commands
    }

    /// Handles the RIC's answer to a command: an acknowledgement (the handover happened) or a
    /// failure (counted by cause; the policy may decide again).
    pub fn on_answer(&mut self, a: &Answer) {
        let sh = &self.shared;
        let m = &sh.metrics;
        let acked = a.outcome == Outcome::Acked;
        let key = UeKey::new(a.ue);
        let mut shard = sh.sessions.shard(key.as_str());
        let Some(s) = shard.get_mut(key.as_str()) else {
            let why = if acked {
                ProtocolError::AckForUnknownUe
            } else {
                ProtocolError::FailureForUnknownUe
            };
            Metrics::reason(&m.protocol_errors, why);
            return;
        };
        let live = Origin::Live {
            node: self.node_id,
            now: Instant::now(),
        };
        let instance = a.instance;
        match (s.cmd.match_answer(instance, self.node_id), a.outcome) {
            (
                AnswerMatch::Pending { target } | AnswerMatch::Awaiting { target, .. },
                Outcome::Acked,
            ) => {
                let ev = Event::Acked {
                    target,
                    instance,
                    confirmed: false,
                };
                sh.commit(s, ev, live, None);
            }
            (AnswerMatch::Pending { .. }, Outcome::Failed { cause })
            | (
                AnswerMatch::Awaiting {
                    why: AwaitingWhy::Seen,
                    ..
                },
                Outcome::Failed { cause },
            ) => {
                sh.commit(s, Event::Failed { instance }, live, Some(cause));
            }
            // Counted failed when it timed out: the node's answer only settles it.
            (
                AnswerMatch::Awaiting {
                    why: AwaitingWhy::TimedOut,
                    ..
                },
                Outcome::Failed { .. },
            ) => s.cmd.forget_timed_out(instance),
            (AnswerMatch::OtherNode, _) => {
                Metrics::reason(&m.protocol_errors, ProtocolError::AnswerFromAnotherNode);
            }
            (AnswerMatch::Unknown, _) => {
                let why = if acked {
                    ProtocolError::AckForUnknownControl
                } else {
                    ProtocolError::FailureForUnknownControl
                };
                Metrics::reason(&m.protocol_errors, why);
            }
        }
    }
}

/// The failure answer a RIC adapter gives a command it could not deliver (`value` in the RIC
/// request group).
pub fn undelivered(c: &Command, value: CauseValue) -> Answer {
    Answer {
        ue: c.ue,
        instance: c.instance,
        outcome: Outcome::Failed {
            cause: Cause::new(crate::e2::CauseGroup::RicRequest, value),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::e2::CauseGroup;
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

    fn report(ue: u64, serving: usize, sinr: &[f64]) -> sm::UeReport {
        sm::UeReport {
            ue,
            serving: crate::e2::cell_cgi(serving),
            cells: sinr
                .iter()
                .enumerate()
                .map(|(k, &v)| sm::CellMeasurement {
                    cgi: crate::e2::cell_cgi(k),
                    rsrp_dbm: -90.0,
                    sinr_db: v,
                })
                .collect(),
        }
    }

    fn plan(ue: &str) -> PlanRecord {
        crate::wire::plan::test_plan(ue)
    }

    fn indication(t_ms: i64, ues: Vec<sm::UeReport>) -> sm::Indication {
        sm::Indication {
            collection_time_ms: t_ms,
            ues,
        }
    }

    /// Resolves `ind` as `w`'s node does, and handles it.
    fn feed(w: &mut NodeWorker, ind: sm::Indication) -> Vec<Command> {
        let r = w.resolve(&ind);
        w.on_indication(&r)
    }

    fn acked(c: &Command) -> Answer {
        Answer {
            ue: c.ue,
            instance: c.instance,
            outcome: Outcome::Acked,
        }
    }

    fn failed(c: &Command, cause: Cause) -> Answer {
        Answer {
            ue: c.ue,
            instance: c.instance,
            outcome: Outcome::Failed { cause },
        }
    }

    const T0_MS: i64 = 1_797_195_600_000; // 2026-12-13T21:00:00Z

    #[test]
    fn another_nodes_report_cannot_move_a_ue_without_a_handover_that_explains_it() {
        let sh = shared("greedy");
        sh.store_plans(vec![plan("1")]).unwrap();
        // Node A serves cells 0 and 1, node B cells 2 to 4.
        let mut a = NodeWorker::new(sh.clone(), 1, "gnb-a", &[0, 1], &[2, 3, 4]).unwrap();
        let mut b = NodeWorker::new(sh.clone(), 2, "gnb-b", &[2, 3, 4], &[0, 1]).unwrap();
        let t0 = Instant::now();
        let on = |w: &mut NodeWorker, t: Duration, ms: i64, serving: usize, sinr: &[f64]| {
            let r = w.resolve(&indication(T0_MS + ms, vec![report(1, serving, sinr)]));
            w.on_indication_at(&r, t0 + t)
        };
        let weak_elsewhere = [10.0, 0.0, -5.0, -5.0, -5.0];
        assert!(on(&mut a, Duration::ZERO, 0, 0, &weak_elsewhere).is_empty());
        // B claims the UE (on its cell 2, strongest at 4) while A still reports it: not used,
        // and no handover is commanded through B.
        for k in 1..=10u32 {
            let t = Duration::from_millis(100 * k as u64);
            let c = on(&mut b, t, 100 * k as i64, 2, &[-5.0, -5.0, 0.0, -5.0, 20.0]);
            assert!(c.is_empty(), "B commanded a handover of A's UE");
            on(&mut a, t, 100 * k as i64, 0, &weak_elsewhere);
        }
        let v = sh.session_view("1").unwrap();
        assert_eq!((v.serving_cell, v.stats.handovers), (Some(0), 0));
        assert_eq!(
            metric(
                &sh,
                "uav_handover_invalid_ue_reports_total{reason=\"other-nodes-ue\"}"
            ),
            Some(10.0)
        );
        // A falls silent about the UE for a second (a radio link failure, re-established on
        // B): B's report is believed.
        let t = Duration::from_millis(2100);
        on(&mut b, t, 2100, 2, &[-5.0, -5.0, 10.0, -5.0, 0.0]);
        assert_eq!(sh.session_view("1").unwrap().serving_cell, Some(2));
        // A handover we commanded explains a move at once: from B's cell 2 to A's cell 1.
        let c = on(
            &mut b,
            t + Duration::from_millis(100),
            2200,
            2,
            &[-5.0, 20.0, 0.0, -5.0, -5.0],
        );
        assert_eq!(c.len(), 1);
        assert_eq!(c[0].target, 1);
        let t = t + Duration::from_millis(200);
        on(&mut a, t, 2300, 1, &[-5.0, 20.0, 0.0, -5.0, -5.0]);
        assert_eq!(sh.session_view("1").unwrap().serving_cell, Some(1));
    }

    #[test]
    fn ues_without_a_plan_never_keep_a_planned_uavs_plan_out() {
        let config = XappConfig {
            policy: "greedy".into(),
            unplanned_ues: UnplannedUes::A3,
            max_sessions: 10,
            max_unplanned_sessions: 3,
            ..XappConfig::default()
        };
        let sh = Shared::new(config, Scenario::default_scenario(), None).unwrap();
        let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0], &[1, 2, 3, 4]).unwrap();
        // A node inventing 50 UEs: three sessions, the rest skipped and counted.
        let made_up = (100..150)
            .map(|ue| report(ue, 0, &[10.0, 0.0, -5.0, -5.0, -5.0]))
            .collect();
        feed(&mut w, indication(T0_MS, made_up));
        assert_eq!(sh.session_count(), 3);
        assert_eq!(
            metric(
                &sh,
                "uav_handover_invalid_ue_reports_total{reason=\"session-limit\"}"
            ),
            Some(47.0)
        );
        // The seven places left are the planned UAVs', all of them.
        let plans = (0..7).map(|u| plan(&u.to_string())).collect();
        sh.store_plans(plans).unwrap();
        assert!(
            sh.store_plans(vec![plan("7")]).is_err(),
            "the eighth is over max_sessions"
        );
        // An unplanned UE that is given a plan becomes planned: counted once.
        sh.remove_uav("0");
        sh.store_plans(vec![plan("100")]).unwrap();
        assert_eq!(sh.session_count(), 9);
    }

    #[test]
    fn greedy_commands_a_handover_and_the_ack_moves_the_serving_cell() {
        let sh = shared("greedy");
        sh.store_plans(vec![plan("1")]).unwrap();
        let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0], &[1, 2, 3, 4]).unwrap();
        let c = feed(
            &mut w,
            indication(T0_MS, vec![report(1, 0, &[0.0, 10.0, -5.0, -5.0, -5.0])]),
        );
        assert_eq!(c.len(), 1);
        assert_eq!(c[0].target, 1);
        // While the command is pending, no second one.
        let c2 = feed(
            &mut w,
            indication(
                T0_MS + 100,
                vec![report(1, 0, &[0.0, 10.0, -5.0, -5.0, -5.0])],
            ),
        );
        assert!(c2.is_empty());
        w.on_answer(&acked(&c[0]));
        assert_eq!(sh.session_view("1").unwrap().serving_cell, Some(1));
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
    fn commanded(dir: &std::path::Path, served: &[usize]) -> (Arc<Shared>, NodeWorker, Command) {
        let sh = durable("greedy", dir);
        sh.store_plans(vec![plan("1")]).unwrap();
        let others: Vec<usize> = (0..5).filter(|c| !served.contains(c)).collect();
        let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", served, &others).unwrap();
        let mut c = feed(
            &mut w,
            indication(T0_MS, vec![report(1, 0, &[0.0, 10.0, -5.0, -5.0, -5.0])]),
        );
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
        let v = sh.session_view("1").unwrap();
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
        assert_eq!(sh.session_view("1").unwrap().stats.handovers, 1);
    }

    fn ack(w: &mut NodeWorker, c: &Command) {
        w.on_answer(&acked(c));
    }

    #[test]
    fn a_replayed_late_ack_does_not_clear_a_newer_command() {
        let dir = tempfile::tempdir().unwrap();
        {
            let (sh, mut w, a) = commanded(dir.path(), &[0, 1]);
            // A report shows the UE on A's target before A's ack; greedy then commands B.
            let b = feed(
                &mut w,
                indication(
                    T0_MS + 100,
                    vec![report(1, 1, &[0.0, 10.0, 20.0, -5.0, -5.0])],
                ),
            );
            assert_eq!(b.len(), 1);
            ack(&mut w, &a);
            assert_eq!(sh.session_view("1").unwrap().pending_target, Some(2));
        }
        let sh = durable("greedy", dir.path());
        let v = sh.session_view("1").unwrap();
        assert_eq!((v.pending_target, v.stats.handovers), (Some(2), 1));
    }

    #[test]
    fn a_command_a_report_showed_done_before_the_snapshot_counts_after_a_kill() {
        let dir = tempfile::tempdir().unwrap();
        {
            let (sh, mut w, _) = commanded(dir.path(), &[0, 1]);
            feed(
                &mut w,
                indication(
                    T0_MS + 100,
                    vec![report(1, 1, &[0.0, 10.0, -5.0, -5.0, -5.0])],
                ),
            );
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
        assert_eq!(sh.session_view("1").unwrap().stats.handovers, 1);
        assert_eq!(metric(&sh, "uav_handover_active_uavs"), Some(1.0));
        // Counted once: the settlement is journalled.
        drop(sh);
        let sh = durable("greedy", dir.path());
        assert_eq!(sh.session_view("1").unwrap().stats.handovers, 1);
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
            assert_eq!(sh.session_view("1").unwrap().pending_target, Some(1), "{k}");
            feed(
                &mut w,
                indication(
                    T0_MS - 100 * k,
                    vec![report(1, 0, &[0.0, -5.0, -5.0, -5.0, -5.0])],
                ),
            );
        }
        let v = sh.session_view("1").unwrap();
        assert_eq!((v.pending_target, v.stats.commands_failed), (None, 1));
    }

    #[test]
    fn a_deleted_and_refiled_uav_does_not_inherit_its_earlier_sessions_journal() {
        let dir = tempfile::tempdir().unwrap();
        killed_after_a_command(dir.path(), true);
        let sh = durable("greedy", dir.path());
        assert!(sh.remove_uav("1"));
        sh.store_plans(vec![plan("1")]).unwrap();
        drop(sh);
        let sh = durable("greedy", dir.path());
        let v = sh.session_view("1").unwrap();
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
            assert_eq!(sh.session_view("1").unwrap().pending_target, Some(1));
            let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0, 1], &[2, 3, 4]).unwrap();
            // The node sends the same indication again: it says nothing about the command,
            // which stays pending (no second command).
            let c = feed(
                &mut w,
                indication(T0_MS, vec![report(1, 0, &[0.0, 10.0, -5.0, -5.0, -5.0])]),
            );
            assert!(c.is_empty());
            assert_eq!(sh.session_view("1").unwrap().pending_target, Some(1));
            // The next report shows whether the node executed it.
            let serving = if executed { 1 } else { 0 };
            feed(
                &mut w,
                indication(
                    T0_MS + 100,
                    vec![report(1, serving, &[0.0, 10.0, -5.0, -5.0, -5.0])],
                ),
            );
            let v = sh.session_view("1").unwrap();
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
        sh.store_plans(vec![plan("1")]).unwrap();
        let mut victim = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0], &[1, 2, 3, 4]).unwrap();
        let mut rogue = NodeWorker::new(sh.clone(), 2, "gnb-2", &[1], &[0, 2, 3, 4]).unwrap();
        let c = feed(
            &mut victim,
            indication(T0_MS, vec![report(1, 0, &[0.0, 10.0, -5.0, -5.0, -5.0])]),
        );
        assert_eq!(c.len(), 1);
        let ack = acked(&c[0]);
        rogue.on_answer(&ack);
        assert_eq!(
            sh.session_view("1").unwrap().serving_cell,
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
        victim.on_answer(&ack);
        assert_eq!(sh.session_view("1").unwrap().serving_cell, Some(1));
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
        sh.store_plans(vec![plan("1")]).unwrap();
        let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0], &[1, 2, 3, 4]).unwrap();
        for i in 0..300 {
            let c = feed(
                &mut w,
                indication(
                    T0_MS + 100 * i,
                    vec![report(1, 0, &[0.0, 10.0, -5.0, -5.0, -5.0])],
                ),
            );
            let value = CauseValue::from_name(&format!("random-{i}\nforged log line"));
            w.on_answer(&failed(&c[0], Cause::new(CauseGroup::E2Node, value)));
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
        let c = feed(
            &mut w,
            indication(T0_MS, vec![report(999, 0, &[0.0, 10.0, 0.0, 0.0, 0.0])]),
        );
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
        sh.store_plans(vec![plan("1")]).unwrap();
        // The node declares no neighbours: cell 1 is not a target.
        let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0], &[]).unwrap();
        let c = feed(
            &mut w,
            indication(T0_MS, vec![report(1, 0, &[0.0, 10.0, -5.0, -5.0, -5.0])]),
        );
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
        sh.store_plans(vec![plan("1")]).unwrap();
        let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0], &[1]).unwrap();
        feed(
            &mut w,
            indication(
                T0_MS + 3_600_000,
                vec![report(1, 0, &[0.0, 1.0, -5.0, -5.0, -5.0])],
            ),
        );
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
        sh.store_plans(vec![plan("1")]).unwrap();
        let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0], &[1]).unwrap();
        let r = || vec![report(1, 0, &[0.0, 10.0, -5.0, -5.0, -5.0])];
        let c = feed(&mut w, indication(T0_MS, r()));
        let overload = Cause::new(CauseGroup::E2Node, CauseValue::ControlProcessingOverload);
        w.on_answer(&failed(&c[0], overload));
        let c2 = feed(&mut w, indication(T0_MS + 100, r()));
        assert_eq!(c2.len(), 1, "retried after the failure");
        assert_eq!(
            metric(
                &sh,
                "uav_handover_handover_commands_failed_total{cause=\"e2-node/control-processing-overload\"}"
            ),
            Some(1.0)
        );
    }

    /// A greedy xApp as one of several replicas, holding UEs 1 and 2's plans; its Redis is
    /// never connected: the workers are driven by hand, as the node loop drives them.
    fn one_of_several() -> Arc<Shared> {
        let config = XappConfig {
            policy: "greedy".into(),
            redis_address: Some("redis://127.0.0.1:9".into()),
            ..XappConfig::default()
        };
        let sh = Shared::new(config, Scenario::default_scenario(), None).unwrap();
        sh.store_plans(vec![plan("1"), plan("2")]).unwrap();
        sh
    }

    /// [`one_of_several`] holding node A (cells 0 and 1) and node B (cells 2 to 4), both
    /// sharing sessions.
    fn both_nodes() -> (Arc<Shared>, NodeWorker, NodeWorker) {
        let sh = one_of_several();
        let mut a = NodeWorker::new(sh.clone(), 1, "gnb-a", &[0, 1], &[2, 3, 4]).unwrap();
        let mut b = NodeWorker::new(sh.clone(), 2, "gnb-b", &[2, 3, 4], &[0, 1]).unwrap();
        a.share_sessions();
        b.share_sessions();
        (sh, a, b)
    }

    /// What Redis holds of a UE with no record and another replica's claim of command
    /// `instance` from cell `source` to `target`.
    fn others_claim(
        instance: u32,
        source: usize,
        target: usize,
    ) -> crate::replica::sessions::Found {
        crate::replica::sessions::Found {
            record: None,
            command: Some((instance, source, target)),
            claimant: Some("r9/other".into()),
        }
    }

    #[test]
    fn a_report_the_record_taken_up_already_counted_is_decided_on_but_not_counted_again() {
        use crate::replica::sessions::{Found, SessionRecord, plan_id};
        let sh = one_of_several();
        let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0, 1, 2, 3, 4], &[]).unwrap();
        w.share_sessions();
        // Another replica counted UE 1's reports up to the one collected at 500 ms, and UE
        // 2's up to 400 ms.
        let plan_of = |ue| {
            sh.sessions
                .with_session(ue, |s| s.plan.as_deref().map(plan_id))
                .flatten()
        };
        let record = |reports, heard_ms| SessionRecord {
            by: "r9/other".into(),
            serving: Some(0),
            stats: crate::xapp::sessions::SessionStats {
                reports,
                ..Default::default()
            },
            fallback: None,
            policy: None,
            pending: None,
            generation: 1,
            plan: plan_of("1"),
            heard_ms: Some(heard_ms),
        };
        let mut r2 = record(5, T0_MS + 400);
        r2.plan = plan_of("2");
        assert!(r2.plan.is_some());
        let strong = [10.0, 0.0, -5.0, -5.0, -5.0];
        // This node's new subscriber is sent the 500 ms step again.
        let ind = indication(
            T0_MS + 500,
            vec![report(1, 0, &strong), report(2, 0, &strong)],
        );
        let r = w.resolve(&ind);
        let stale = w.stale(&r);
        assert_eq!(stale.len(), 2, "neither UE was heard here");
        let found = |rec| Found {
            record: Some(rec),
            command: None,
            claimant: None,
        };
        w.take_up(&stale, vec![found(record(6, T0_MS + 500)), found(r2)]);
        w.on_indication(&r);
        let reports = |ue| sh.session_view(ue).unwrap().stats.reports;
        assert_eq!(reports("1"), 6, "UE 1's 500 ms report was counted already");
        assert_eq!(reports("2"), 6, "UE 2's record ended a report before it");
        assert_eq!(
            metric(
                &sh,
                "uav_handover_session_records_total{outcome=\"counted-already\"}"
            ),
            Some(1.0)
        );
        assert_eq!(sh.session_view("1").unwrap().serving_cell, Some(0));
        // Only the first report after the take-up can be one the record counted: later ones
        // are counted whatever their time stamp says.
        feed(&mut w, indication(T0_MS + 500, vec![report(1, 0, &strong)]));
        assert_eq!(reports("1"), 7);
    }

    #[test]
    fn a_command_another_replica_claimed_explains_the_ues_report_from_its_target() {
        use crate::replica::sessions::Found;
        let (sh, mut a, mut b) = both_nodes();
        let t0 = Instant::now();
        let strong0 = [10.0, 0.0, -5.0, -5.0, -5.0];
        // Node A reports both UEs on cell 0, first here since A was taken over: UE 1's session
        // in Redis holds another replica's claim of a handover from cell 0 to cell 2 (no
        // record: Redis restarted empty, say); UE 2's holds nothing.
        let r = a.resolve(&indication(
            T0_MS,
            vec![report(1, 0, &strong0), report(2, 0, &strong0)],
        ));
        let stale = a.stale(&r);
        assert_eq!(stale.len(), 2);
        let claim = others_claim(7, 0, 2);
        let nothing = Found {
            record: None,
            command: None,
            claimant: None,
        };
        a.take_up(&stale, vec![claim, nothing]);
        assert!(a.on_indication_at(&r, t0).is_empty());
        // The claimed command ran: node B reports both on cell 2 at the next step.
        let strong2 = [-5.0, -5.0, 10.0, 0.0, -5.0];
        let r = b.resolve(&indication(
            T0_MS + 100,
            vec![report(1, 2, &strong2), report(2, 2, &strong2)],
        ));
        b.on_indication_at(&r, t0 + Duration::from_millis(100));
        assert_eq!(
            sh.session_view("1").unwrap().serving_cell,
            Some(2),
            "UE 1 went where the claim sent it"
        );
        assert_eq!(
            sh.session_view("1").unwrap().stats.handovers,
            1,
            "no record counts the claimed handover: this session does"
        );
        assert_eq!(
            sh.session_view("2").unwrap().serving_cell,
            Some(0),
            "UE 2's move is unexplained: node A has not been silent about it"
        );
        assert_eq!(
            metric(
                &sh,
                "uav_handover_invalid_ue_reports_total{reason=\"other-nodes-ue\"}"
            ),
            Some(1.0)
        );
    }

    #[test]
    fn a_record_written_while_anothers_claim_may_run_hands_its_handover_to_the_targets_holder() {
        use crate::replica::sessions::{Found, SessionRecord};
        // This replica took node A over from a replica killed with its command from cell 0 to
        // cell 2 in flight; node A's step is sent again, UE 1 still on cell 0.
        let (_, mut a, _) = both_nodes();
        let t0 = Instant::now();
        let strong0 = [10.0, 0.0, -5.0, -5.0, -5.0];
        let r = a.resolve(&indication(T0_MS, vec![report(1, 0, &strong0)]));
        let stale = a.stale(&r);
        a.take_up(&stale, vec![others_claim(7, 0, 2)]);
        assert!(a.on_indication_at(&r, t0).is_empty());
        let records = a.take_records();
        assert_eq!(records.len(), 1);
        let written: SessionRecord = serde_json::from_str(&records[0].json).unwrap();
        assert_eq!(
            (written.serving, written.pending),
            (Some(0), Some(7)),
            "the record names the claimed command as in flight from cell 0"
        );
        // The command runs: cell 2's node, held by a third replica, reports UE 1 there. It
        // takes up this record with the claim standing, and counts the handover.
        let (third, _, mut b) = both_nodes();
        let strong2 = [-5.0, -5.0, 10.0, 0.0, -5.0];
        let r = b.resolve(&indication(T0_MS + 100, vec![report(1, 2, &strong2)]));
        let stale = b.stale(&r);
        let found = Found {
            record: Some(SessionRecord {
                by: "r8/taker".into(),
                ..written
            }),
            ..others_claim(7, 0, 2)
        };
        b.take_up(&stale, vec![found]);
        b.on_indication_at(&r, t0 + Duration::from_millis(100));
        let v = third.session_view("1").unwrap();
        assert_eq!(
            (v.serving_cell, v.stats.handovers),
            (Some(2), 1),
            "the killed replica's handover is counted once, by the target's holder"
        );
    }

    /// [`both_nodes`] after this replica's command from cell 0 (node A) to cell 2 (node B)
    /// ran and node B reported UE 1 on cell 2 before node A's stream brought the
    /// acknowledgement: the command, seen done, and its claim's records taken.
    fn seen_before_its_ack() -> (Arc<Shared>, NodeWorker, NodeWorker, Command) {
        let (sh, mut a, mut b) = both_nodes();
        let t0 = Instant::now();
        let strong2 = [0.0, -5.0, 20.0, -5.0, -5.0];
        let r = a.resolve(&indication(T0_MS, vec![report(1, 0, &strong2)]));
        let c = a.on_indication_at(&r, t0);
        assert_eq!(c.len(), 1);
        a.take_records();
        let r = b.resolve(&indication(T0_MS + 100, vec![report(1, 2, &strong2)]));
        b.on_indication_at(&r, t0 + Duration::from_millis(100));
        let c = c.into_iter().next().expect("one command");
        (sh, a, b, c)
    }

    #[test]
    fn a_handover_seen_done_before_its_acknowledgement_is_in_the_record_the_ue_leaves_with() {
        use crate::replica::sessions::SessionRecord;
        let (sh, mut a, mut b, c) = seen_before_its_ack();
        let records = b.take_records();
        let written: SessionRecord = serde_json::from_str(&records[0].json).unwrap();
        assert_eq!(
            (written.serving, written.stats.handovers),
            (Some(2), 1),
            "the record counts the handover the report showed done"
        );
        // The acknowledgement then counts it here, once.
        a.on_answer(&acked(&c));
        assert_eq!(sh.session_view("1").unwrap().stats.handovers, 1);
        assert!(
            b.final_records().is_empty(),
            "the record already says what the session holds"
        );
    }

    /// A record another replica wrote of UE 1's plan: on `serving`, with `reports` and
    /// `handovers` counted, `pending` in flight, of `generation`.
    fn others_record(
        sh: &Shared,
        serving: Option<usize>,
        reports: u64,
        handovers: u64,
        pending: Option<u32>,
        generation: u64,
    ) -> crate::replica::sessions::SessionRecord {
        use crate::replica::sessions::plan_id;
        crate::replica::sessions::SessionRecord {
            by: "r9/other".into(),
            serving,
            stats: crate::xapp::sessions::SessionStats {
                reports,
                handovers,
                ..Default::default()
            },
            fallback: None,
            policy: None,
            pending,
            generation,
            plan: sh
                .sessions
                .with_session("1", |s| s.plan.as_deref().map(plan_id))
                .flatten(),
            heard_ms: None,
        }
    }

    #[test]
    fn a_late_acknowledgement_after_the_ue_left_and_came_back_is_not_counted_twice() {
        use crate::replica::sessions::Found;
        let (sh, mut a, mut b, c) = seen_before_its_ack();
        // The UE went to other replicas (two more handovers, on a record that went on from
        // this replica's, which counted the seen one) and is back on cell 3.
        let theirs = others_record(&sh, Some(4), 10, 3, None, 5);
        let found = Found {
            record: Some(theirs),
            command: None,
            claimant: None,
        };
        b.take_up(&[("1".into(), 3)], vec![found]);
        // The late acknowledgement of the first command counts nothing more.
        a.on_answer(&acked(&c));
        assert_eq!(sh.session_view("1").unwrap().stats.handovers, 3);
    }

    #[test]
    fn a_command_in_flight_when_the_ue_comes_back_through_other_replicas_is_counted_once() {
        use crate::replica::sessions::Found;
        // This replica commands UE 1 from cell 0 (node A, held) to cell 2, on a node another
        // replica holds; it went there, that replica counted it and handed it back to cell 1.
        let sh = one_of_several();
        let mut a = NodeWorker::new(sh.clone(), 1, "gnb-a", &[0, 1], &[2, 3, 4]).unwrap();
        a.share_sessions();
        sh.replica
            .as_ref()
            .unwrap()
            .set_cells_elsewhere(vec![false, false, true, true, true]);
        let t0 = Instant::now();
        let strong2 = [0.0, -5.0, 20.0, -5.0, -5.0];
        let r = a.resolve(&indication(T0_MS, vec![report(1, 0, &strong2)]));
        let c = a.on_indication_at(&r, t0);
        assert_eq!(c.len(), 1);
        let theirs = others_record(&sh, Some(2), 3, 2, Some(99), 4);
        let found = Found {
            record: Some(theirs),
            command: Some((99, 2, 1)),
            claimant: Some("r9/other".into()),
        };
        let strong1 = [0.0, 20.0, -5.0, -5.0, -5.0];
        let r = a.resolve(&indication(T0_MS + 200, vec![report(1, 1, &strong1)]));
        a.take_up(&[("1".into(), 1)], vec![found]);
        a.on_indication_at(&r, t0 + Duration::from_millis(200));
        // Theirs counts both moves (2 + the one handed back = 3); the late acknowledgement of
        // this replica's command counts nothing more.
        a.on_answer(&acked(&c[0]));
        let v = sh.session_view("1").unwrap();
        assert_eq!((v.serving_cell, v.stats.handovers), (Some(1), 3));
    }

    #[test]
    fn a_claimed_handover_that_this_replica_commands_too_is_counted_once() {
        let (sh, mut a, mut b) = both_nodes();
        let t0 = Instant::now();
        // Node A's first report of UE 1 here: another replica's claim from cell 0 to 2
        // stands, and no record. Cell 2 is strongest: greedy commands the same handover.
        let strong2 = [0.0, -5.0, 20.0, -5.0, -5.0];
        let r = a.resolve(&indication(T0_MS, vec![report(1, 0, &strong2)]));
        let stale = a.stale(&r);
        a.take_up(&stale, vec![others_claim(7, 0, 2)]);
        let c = a.on_indication_at(&r, t0);
        assert_eq!(c.len(), 1, "this replica commands the handover too");
        // The UE is reported on cell 2, then this replica's command is acknowledged.
        let r = b.resolve(&indication(T0_MS + 100, vec![report(1, 2, &strong2)]));
        b.on_indication_at(&r, t0 + Duration::from_millis(100));
        a.on_answer(&acked(&c[0]));
        let v = sh.session_view("1").unwrap();
        assert_eq!((v.serving_cell, v.stats.handovers), (Some(2), 1));
    }
}
