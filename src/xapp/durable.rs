//! The durable state under `state_dir`: the redb state file ([`crate::xapp::store`]) and the
//! write-ahead journal of handover commands ([`crate::xapp::journal`]), opened together, and
//! the three things done with them: [`Shared::commit`] (journal an event, count it, apply it to
//! its session: the one way a session's command state changes), [`Shared::snapshot`] (sessions
//! and counters, then rotate the journal) and restore at start (the snapshot, then the journal
//! records after it, applied by the same [`CommandState::apply`] the live loop uses).

use std::path::Path;
use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, Ordering};

use crate::e2::Cause;
use crate::radio::map::RadioMap;
use crate::xapp::Shared;
use crate::xapp::commands::{CommandState, Origin};
use crate::xapp::error::XappError;
use crate::xapp::journal::{self, Event, Journal, Replay};
use crate::xapp::session_store::lock;
use crate::xapp::sessions::UavSession;
use crate::xapp::store::{Loaded, STATE_FILE, StateFileError, Store};

/// The state file and the journal of one state directory.
pub struct Durable {
    /// The state file.
    pub(crate) store: Store,
    /// The journal.
    journal: Journal,
    /// Held by a snapshot from its journal rotation to its commit: two at once would delete
    /// each other's journal generations (the server runs one at a time; `snapshot` is public).
    pub(crate) snapshotting: Mutex<()>,
    /// Reports the map held when it was last saved.
    map_saved_reports: AtomicU64,
    /// Sessions the last snapshot wrote (those that changed).
    pub(crate) last_written: std::sync::atomic::AtomicUsize,
}

impl Durable {
    /// Counts the state's writes in `health` (the metrics) from now on.
    pub(crate) fn set_health(&mut self, health: crate::xapp::store::WriteHealth) {
        health.ok();
        self.store.health = health.clone();
        self.journal.health = health;
    }

    /// Opens the state in `dir` for a network of `network_hash`: the state file, what it holds,
    /// and the journal records after it (the journal continues in a new generation).
    pub fn open(dir: &Path, network_hash: &str) -> Result<(Self, Loaded, Replay), StateFileError> {
        let path = dir.join(STATE_FILE);
        let damaged = |detail: String| StateFileError::Open {
            path: path.clone(),
            detail: format!(
                "{detail}: the state file is damaged; move it away (and the journal-*.jsonl \
                 files beside it) to start empty, or put back a copy"
            ),
        };
        let empty = std::fs::metadata(&path).is_ok_and(|m| m.len() == 0);
        let replay = journal::read(dir)?;
        if empty && replay.generation > 0 {
            // A journal means a state file was written: 0 bytes is one truncated, not new.
            return Err(damaged("0 bytes, with journal files beside it".into()));
        }
        // redb panics on some damaged files (truncated, zeroed): caught here, so that start-up
        // stops naming the file instead of exiting 101.
        let opened = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            let store = Store::open(dir, network_hash)?;
            let loaded = store.load()?;
            Ok::<_, StateFileError>((store, loaded))
        }));
        let (store, loaded) = match opened {
            Ok(r) => r?,
            Err(panic) => {
                let why = panic
                    .downcast_ref::<String>()
                    .map(String::as_str)
                    .or_else(|| panic.downcast_ref::<&str>().copied())
                    .unwrap_or("no message");
                return Err(damaged(format!("reading it failed ({why})")));
            }
        };
        if store.created() && !replay.records.is_empty() {
            return Err(StateFileError::Open {
                path: dir.to_path_buf(),
                detail: format!(
                    "journal files without the state file {STATE_FILE} they belong to: move \
                     the journal-*.jsonl files away too"
                ),
            });
        }
        // Numbered after every record held anywhere: the snapshot, its sessions (which may hold
        // records written after its rotation) and the files.
        let last = loaded
            .sessions
            .iter()
            .map(|(_, s)| s.journal_seq)
            .fold(loaded.journal_seq, u64::max);
        let journal = Journal::open(dir, &replay, last)?;
        let d = Durable {
            store,
            journal,
            snapshotting: Mutex::new(()),
            map_saved_reports: AtomicU64::new(0),
            last_written: Default::default(),
        };
        Ok((d, loaded, replay))
    }
}

/// Whether `event` names a cell beyond the scenario's `n_cells` (a journal from another
/// scenario's run): such a record changes no session.
fn names_missing_cell(event: &Event, n_cells: usize) -> bool {
    match *event {
        Event::Sent { target, .. } | Event::Acked { target, .. } => target >= n_cells,
        Event::Serving { cell } => cell >= n_cells,
        _ => false,
    }
}

impl Shared {
    /// Journals `event` of session `s` (with `state_dir`), counts it in the metrics (with the
    /// failure's `cause`), and applies it to `s` from `origin`: the one way a session's
    /// command state changes. The caller holds `s`'s shard lock, so a snapshot sees either the
    /// record and its effect or neither.
    pub(crate) fn commit(
        &self,
        s: &mut UavSession,
        event: Event,
        origin: Origin,
        cause: Option<Cause>,
    ) {
        let count = || self.metrics.record(&event, cause);
        let seq = match &self.durable {
            Some(d) => d.journal.append(&s.ue_id, event, count),
            None => {
                count();
                0
            }
        };
        s.cmd.apply(seq, &event, origin);
    }

    /// Restores the durable state (the map, the plans, then each session's command state,
    /// the metric counters, then the journal records after the snapshot, then the settlement
    /// of commands a report had shown done): what readiness waits for.
    pub(crate) fn restore(&self, loaded: Loaded, replay: Replay) -> Result<(), XappError> {
        let Some(d) = &self.durable else {
            return Ok(());
        };
        let refused = |detail: String| StateFileError::Open {
            path: d.store.path().to_path_buf(),
            detail,
        };
        let n_cells = self.scenario.cells.len();
        // The map first: the restored plans' map policies are reset on it.
        if let Some(text) = &loaded.map {
            let map = RadioMap::from_json(text, Some(&self.scenario.network_hash())).map_err(|e| {
                refused(format!(
                    "its radio map is refused ({e}); move the file away to start with an empty map"
                ))
            })?;
            if map.n_cells() != n_cells {
                return Err(refused(format!(
                    "its radio map has {} cells, the scenario {n_cells}",
                    map.n_cells()
                ))
                .into());
            }
            d.map_saved_reports.store(map.reports(), Ordering::Relaxed);
            *self.map.write().unwrap_or_else(|p| p.into_inner()) = map;
            self.note_map();
        }
        let (n_plans, n_sessions) = (loaded.plans.len(), loaded.sessions.len());
        // Plans already on disk: store them in memory only (limits as for a post).
        self.insert_plans(loaded.plans, false, true)
            .map_err(XappError::RestorePlans)?;
        let now = std::time::Instant::now();
        for (ue, st) in &loaded.sessions {
            self.sessions.with_session(ue, |s| {
                s.cmd = CommandState::from_stored(st, n_cells, now);
                s.saved = Some(st.clone());
            });
        }
        for (name, v) in &loaded.counters {
            if let Some(c) = self.metrics.durable_counter(name) {
                c.inc_by(*v);
            }
        }
        let mut replayed = 0;
        for r in &replay.records {
            // The counters hold the records up to the snapshot's; each session those up to
            // its own.
            if r.seq > loaded.journal_seq {
                self.metrics.record(&r.event, None);
                replayed += 1;
            }
            self.sessions.with_session(&r.ue, |s| {
                if r.seq <= s.cmd.journal_seq() {
                } else if names_missing_cell(&r.event, n_cells) {
                    s.cmd.skip(r.seq);
                } else {
                    s.cmd.apply(r.seq, &r.event, Origin::Replay);
                }
            });
        }
        // Several replicas: what the earlier process counted (the fleet's counters got it up to
        // that process's last sync); what is settled next is this one's to add.
        if let Some(r) = &self.replica {
            r.restored_counts(self.metrics.durable_counters());
        }
        // A command a report had shown done before the process died, whose acknowledgement
        // died with it, is counted acknowledged now (journalled as confirmed).
        for mut shard in self.sessions.each() {
            for s in shard.values_mut() {
                for ev in s.cmd.settle_seen() {
                    self.commit(s, ev, Origin::Replay, None);
                }
            }
        }
        // The replay moved serving cells: count the active UAVs again.
        self.metrics.active_uavs.set(self.sessions.active() as i64);
        tracing::info!(
            file = %d.store.path().display(),
            plans = n_plans,
            sessions = n_sessions,
            journal_records = replayed,
            "durable state restored"
        );
        Ok(())
    }

    /// Writes the sessions' command state and counters that changed since the last snapshot,
    /// and the metric counters, to the state file (no-op without `state_dir`), then deletes
    /// the journal generations it holds.
    pub fn snapshot(&self) -> Result<(), StateFileError> {
        let Some(d) = &self.durable else {
            return Ok(());
        };
        let _one = lock(&d.snapshotting);
        // The counters and the journal position together; sessions after (each holds the
        // journal records applied to it: every record up to `seq` is, as the record and the
        // session change are made under the session's lock).
        let (seq, generation, counters) = d.journal.rotate(|| self.metrics.durable_counters())?;
        // Only the sessions whose command state changed since the last snapshot wrote them:
        // 100,000 idle sessions were rewritten every second (32 s of CPU a minute, and redb's
        // copy-on-write pages grew the file past its volume).
        let mut sessions = Vec::new();
        for mut shard in self.sessions.each() {
            for s in shard.values_mut().filter(|s| s.plan.is_some()) {
                let st = s.cmd.to_stored();
                if s.saved.as_ref() != Some(&st) {
                    sessions.push((s.ue_id.clone(), st.clone()));
                    s.saved = Some(st);
                }
            }
        }
        if let Err(e) = d.store.snapshot(&sessions, &counters, seq) {
            // Not written: the next snapshot writes them again.
            for (ue, _) in &sessions {
                self.sessions.with_session(ue, |s| s.saved = None);
            }
            return Err(e);
        }
        d.last_written.store(sessions.len(), Ordering::Relaxed);
        d.journal.remove_before(generation)
    }

    /// Saves the radio map to the state file when it changed since the last save (no-op
    /// without `state_dir`).
    pub fn snapshot_map(&self) -> Result<(), StateFileError> {
        let Some(d) = &self.durable else {
            return Ok(());
        };
        let (reports, json) = {
            let map = self.map.read().unwrap_or_else(|p| p.into_inner());
            if map.reports() == d.map_saved_reports.load(Ordering::Relaxed) {
                return Ok(());
            }
            (map.reports(), map.to_json())
        };
        d.store.put_map(&json)?;
        d.map_saved_reports.store(reports, Ordering::Relaxed);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    //! Live and replayed state cannot drift: random histories of reports, commands, answers,
    //! timeouts, snapshots and kills, then a kill; the state restored from the snapshot and the
    //! journal equals the live state at the kill (with the settlement restore applies).

    use std::sync::Arc;

    use proptest::prelude::*;

    use super::*;
    use crate::e2::{Answer, CauseGroup, CauseValue, Command, Outcome, cell_cgi, sm};
    use crate::scenario::Scenario;
    use crate::xapp::XappConfig;
    use crate::xapp::control::NodeWorker;
    use crate::xapp::store::StoredSession;

    const T0_MS: i64 = 1_797_195_600_000;
    /// Nodes: 0 serves cells 0 and 1, 1 serves 2 to 4; each declares the others.
    const SERVES: [&[usize]; 2] = [&[0, 1], &[2, 3, 4]];

    /// The xApp on `dir` with plans for UEs 0 to 49.
    fn fifty_uavs(dir: &std::path::Path) -> Arc<Shared> {
        let sh = open(dir);
        let plans = (0..50)
            .map(|u| crate::wire::plan::test_plan(&u.to_string()))
            .collect();
        sh.store_plans(plans).unwrap();
        sh
    }

    #[test]
    fn a_damaged_state_file_stops_start_up_naming_it_without_a_panic() {
        let dir = tempfile::tempdir().unwrap();
        fifty_uavs(dir.path()).snapshot().unwrap();
        let file = dir.path().join(STATE_FILE);
        let full = std::fs::read(&file).unwrap();
        for keep in [4096, full.len() / 2, full.len() * 9 / 10, full.len() - 1, 0] {
            std::fs::write(&file, &full[..keep.min(full.len())]).unwrap();
            let config = XappConfig {
                policy: "greedy".into(),
                state_dir: Some(dir.path().to_path_buf()),
                ..XappConfig::default()
            };
            match Shared::new(config, Scenario::default_scenario(), None) {
                Err(e) => {
                    let e = e.to_string();
                    assert!(e.contains(STATE_FILE), "{keep} bytes: {e}");
                }
                // redb may recover a file cut at its end from its last commit: then everything
                // snapshotted is there.
                Ok(sh) => assert_eq!(sh.session_count(), 50, "{keep} bytes: started with less"),
            }
        }
    }

    #[test]
    fn an_idle_snapshot_rewrites_no_session() {
        let dir = tempfile::tempdir().unwrap();
        let sh = fifty_uavs(dir.path());
        let written = |sh: &Shared| {
            sh.snapshot().unwrap();
            let d = sh.durable.as_ref().unwrap();
            d.last_written.load(Ordering::Relaxed)
        };
        assert_eq!(written(&sh), 50);
        assert_eq!(written(&sh), 0, "nothing changed");
        // One UE reports: its session alone is written.
        let mut w = NodeWorker::new(sh.clone(), 1, "gnb-1", &[0, 1], &[2, 3, 4]).unwrap();
        let ind = sm::Indication {
            collection_time_ms: T0_MS,
            ues: vec![sm::UeReport {
                ue: 7,
                serving: cell_cgi(0),
                cells: (0..5)
                    .map(|k| sm::CellMeasurement {
                        cgi: cell_cgi(k),
                        rsrp_dbm: -90.0,
                        sinr_db: if k == 0 { 10.0 } else { -5.0 },
                    })
                    .collect(),
            }],
        };
        let r = w.resolve(&ind);
        w.on_indication(&r);
        assert_eq!(written(&sh), 1);
        // And after a restart what was restored is what is on disk: nothing to write.
        drop((w, sh));
        let sh = open(dir.path());
        assert_eq!(sh.session_view("7").unwrap().stats.reports, 1);
        assert_eq!(written(&sh), 0);
    }

    #[derive(Debug, Clone)]
    enum Op {
        /// UE `ue` reports from `serving`, cell `best` strongest (greedy commands it).
        Report {
            ue: u64,
            serving: usize,
            best: usize,
        },
        /// Outstanding command `k` (modulo their number) is answered: by its node, or
        /// (`stray`) by the other one, which must change nothing.
        Answer { k: usize, ack: bool, stray: bool },
        /// Time passes: beyond ten control timeouts.
        Wait,
        /// A snapshot.
        Snapshot,
        /// `kill -9` and a restart on the same state directory.
        Restart,
    }

    fn op() -> impl Strategy<Value = Op> {
        prop_oneof![
            6 => (1u64..3, 0usize..5, 0usize..5)
                .prop_map(|(ue, serving, best)| Op::Report { ue, serving, best }),
            3 => (any::<usize>(), any::<bool>(), prop::bool::weighted(0.2))
                .prop_map(|(k, ack, stray)| Op::Answer { k, ack, stray }),
            1 => Just(Op::Wait),
            1 => Just(Op::Snapshot),
            1 => Just(Op::Restart),
        ]
    }

    fn open(dir: &std::path::Path) -> Arc<Shared> {
        let config = XappConfig {
            policy: "greedy".into(),
            state_dir: Some(dir.to_path_buf()),
            control_timeout_ms: 150,
            ..XappConfig::default()
        };
        Shared::new(config, Scenario::default_scenario(), None).unwrap()
    }

    fn workers(sh: &Arc<Shared>) -> Vec<NodeWorker> {
        (0..2)
            .map(|n| {
                let others: Vec<usize> = (0..5).filter(|c| !SERVES[n].contains(c)).collect();
                NodeWorker::new(
                    sh.clone(),
                    n as u64,
                    &format!("e2:1/{n}"),
                    SERVES[n],
                    &others,
                )
                .unwrap()
            })
            .collect()
    }

    /// What must survive a kill: per session, its command state (serving cell, pending
    /// command, counters) without the report counters (as fresh as the last snapshot only)
    /// and with the seen commands settled as restore settles them; and the command counters.
    fn projection(sh: &Shared, settle: bool) -> (Vec<(String, StoredSession)>, [u64; 3]) {
        let m = &sh.metrics;
        let mut counters = [
            m.handover_commands_sent.get(),
            m.handover_commands_acknowledged.get(),
            m.handovers_confirmed_after_restart.get(),
        ];
        let mut sessions = Vec::new();
        for shard in sh.sessions.each() {
            for s in shard.values() {
                let mut st = s.cmd.to_stored();
                if settle {
                    let seen = st.seen.len() as u64;
                    st.stats.handovers += seen;
                    counters[1] += seen;
                    counters[2] += seen;
                    st.seen.clear();
                }
                st.stats.reports = 0;
                st.stats.outage_reports = 0;
                st.stats.fallbacks = 0;
                st.journal_seq = 0;
                sessions.push((s.ue_id.clone(), st));
            }
        }
        sessions.sort_by(|a, b| a.0.cmp(&b.0));
        (sessions, counters)
    }

    fn report(ue: u64, serving: usize, best: usize) -> sm::UeReport {
        sm::UeReport {
            ue,
            serving: cell_cgi(serving),
            cells: (0..5)
                .map(|k| sm::CellMeasurement {
                    cgi: cell_cgi(k),
                    rsrp_dbm: -90.0,
                    sinr_db: if k == best { 20.0 } else { 0.0 },
                })
                .collect(),
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]

        #[test]
        fn replaying_the_journal_onto_the_last_snapshot_gives_the_live_state(
            ops in proptest::collection::vec(op(), 1..60),
        ) {
            let dir = tempfile::tempdir().unwrap();
            let mut sh = open(dir.path());
            sh.store_plans(vec![
                crate::wire::plan::test_plan("1"),
                crate::wire::plan::test_plan("2"),
            ])
            .unwrap();
            let mut ws = workers(&sh);
            let mut outstanding: Vec<(usize, Command)> = Vec::new();
            let mut t = T0_MS;
            // The worker's clock, advanced by the history (no sleeping: deterministic).
            let mut now = std::time::Instant::now();
            for op in ops {
                match op {
                    Op::Report { ue, serving, best } => {
                        t += 100;
                        now += std::time::Duration::from_millis(100);
                        let n = usize::from(serving >= 2);
                        let ind = sm::Indication {
                            collection_time_ms: t,
                            ues: vec![report(ue, serving, best)],
                        };
                        let r = ws[n].resolve(&ind);
                        for c in ws[n].on_indication_at(&r, now) {
                            outstanding.push((n, c));
                        }
                    }
                    Op::Answer { k, ack, stray } if !outstanding.is_empty() => {
                        let (n, c) = if stray {
                            // A stray answer: the command stays outstanding.
                            let (n, c) = outstanding[k % outstanding.len()];
                            (1 - n, c)
                        } else {
                            outstanding.remove(k % outstanding.len())
                        };
                        let outcome = if ack {
                            Outcome::Acked
                        } else {
                            Outcome::Failed {
                                cause: Cause::new(CauseGroup::E2Node, CauseValue::HandoverInProgress),
                            }
                        };
                        ws[n].on_answer(&Answer { ue: c.ue, instance: c.instance, outcome });
                    }
                    Op::Answer { .. } => {}
                    Op::Wait => now += std::time::Duration::from_millis(1600),
                    Op::Snapshot => sh.snapshot().unwrap(),
                    Op::Restart => {
                        drop(ws);
                        drop(sh);
                        sh = open(dir.path());
                        ws = workers(&sh);
                        // The answers of the commands in flight died with the process; a late
                        // one reaching the new process (kept in `outstanding`) names a
                        // restored command, which no node may answer: it changes nothing.
                    }
                }
            }
            let live = projection(&sh, true);
            drop(ws);
            drop(sh);
            let restored = open(dir.path());
            let (sessions, counters) = projection(&restored, false);
            prop_assert_eq!(&(sessions.clone(), counters), &live);
            // The active UAVs are counted again from the restored serving cells.
            let active = sessions.iter().filter(|(_, s)| s.serving.is_some()).count();
            prop_assert_eq!(restored.metrics.active_uavs.get(), active as i64);
        }
    }
}
