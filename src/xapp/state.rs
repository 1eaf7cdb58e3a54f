//! The xApp's shared state: built once at start-up ([`Shared::new`]: configuration, scenario,
//! the policy and its artefacts), then shared by every E2T subscription and HTTP handler: the sharded
//! session store (flight plans in, views out), the node registry, the metrics.

use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, MutexGuard, RwLock};

use crate::e2::{self, Cgi};
use crate::policy::ddqn::QModel;
use crate::policy::{self, Artefacts, CellId, Policy, PolicyError, PolicyKind, a3::A3};
use crate::radio::Channel;
use crate::radio::map::{MapView, RadioMap, ReportFeed};
use crate::scenario::{HandoverParams, Scenario};
use crate::wire::plan::PlanRecord;
use crate::wire::telemetry::Telemetry;
use crate::xapp::config::{ConfigError, XappConfig};
use crate::xapp::error::XappError;
use crate::xapp::journal::{self, Event, Journal};
use crate::xapp::metrics::Metrics;
use crate::xapp::sessions::{Pending, SessionView, UavSession, plan_context};
use crate::xapp::store::{Loaded, StoredPending};

/// A budget for log lines about peers (subscription ends, protocol errors): at most
/// [`PeerLog::LINES`] per [`PeerLog::WINDOW`], the rest counted and summarised, so that many
/// misbehaving streams cannot flood the log.
#[derive(Debug)]
pub struct PeerLog {
    window: Mutex<(std::time::Instant, u32, u64)>,
}

impl PeerLog {
    /// Lines allowed per window.
    pub const LINES: u32 = 20;
    /// The window.
    pub const WINDOW: std::time::Duration = std::time::Duration::from_secs(10);

    fn new() -> Self {
        PeerLog {
            window: Mutex::new((std::time::Instant::now(), 0, 0)),
        }
    }

    /// Whether one more peer log line may be written now; when a window closes with lines
    /// suppressed, says how many. `suppressed` counts each one refused.
    pub fn allow(&self, suppressed: &prometheus_client::metrics::counter::Counter) -> bool {
        let mut w = lock(&self.window);
        if w.0.elapsed() >= Self::WINDOW {
            if w.2 > 0 {
                tracing::warn!(
                    suppressed = w.2,
                    "peer log lines suppressed in the last {} s (budget {} per window)",
                    Self::WINDOW.as_secs(),
                    Self::LINES
                );
            }
            *w = (std::time::Instant::now(), 0, 0);
        }
        if w.1 < Self::LINES {
            w.1 += 1;
            true
        } else {
            w.2 += 1;
            suppressed.inc();
            false
        }
    }
}

/// Why plans could not be stored.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum StoreError {
    /// They would take the held plans past the memory limit.
    #[error(
        "the plans need {need} bytes and {held} of {cap} are held (max_plan_memory_bytes): \
         delete finished jobs (DELETE /a1-ei/v1/ei-jobs/{{ei_job_id}}) or UAVs \
         (DELETE /v1/uavs/{{ue_id}}), or raise the limit"
    )]
    PlanMemory {
        /// Bytes the posted plans need.
        need: u64,
        /// Bytes held before.
        held: u64,
        /// The limit.
        cap: u64,
    },
    /// The state file could not be written (nothing was stored).
    #[error("state_dir: writing the plans failed: {0}")]
    Durable(String),
    /// They would take the sessions past the session limit.
    #[error(
        "{new} new UAVs and {held} of {cap} sessions are held (max_sessions): delete finished          jobs or UAVs, or raise the limit"
    )]
    Sessions {
        /// Sessions held before.
        held: usize,
        /// New UEs in the post.
        new: usize,
        /// The limit.
        cap: usize,
    },
}

/// One connected E2 node, as the registry shows it.
#[derive(Debug, Clone, serde::Serialize)]
pub struct NodeInfo {
    /// Connection id (unique per xApp run).
    pub connection: u64,
    /// The E2 node id as E2T names it (`e2:<type>/<gNB id hex>`).
    pub global_e2_node_id: String,
    /// Cells served, scenario indices.
    pub served: Vec<CellId>,
    /// Neighbour cells declared, scenario indices.
    pub neighbours: Vec<CellId>,
    /// Indications received from it.
    pub indications: u64,
}

/// State shared by every stream and handler.
pub struct Shared {
    /// The scenario (network the xApp manages).
    pub scenario: Scenario,
    /// Thresholds, timers.
    pub params: HandoverParams,
    /// The effective configuration.
    pub config: XappConfig,
    /// The policy every UAV session runs.
    pub policy: PolicyKind,
    /// What the policy is built from (the model, for `ddqn`/`dqn`; the radio map).
    artefacts: Artefacts,
    /// The radio map, learned from every report (the xApp's learned state).
    map: Arc<RwLock<RadioMap>>,
    /// Reports the map held when it was last saved.
    map_saved_reports: AtomicU64,
    /// The channel model, for policies that need a prediction along the plan.
    predictor: Option<Channel>,
    /// Sessions by UE id.
    sessions: Sessions,
    /// Connected nodes by connection id.
    nodes: Mutex<HashMap<u64, NodeInfo>>,
    /// A small key per node identity ever seen (global E2 node id), stable across reconnects:
    /// what a command records as the node that may answer it.
    node_keys: Mutex<HashMap<String, u32>>,
    /// Metrics.
    pub metrics: Metrics,
    /// Their registry.
    pub registry: prometheus_client::registry::Registry,
    /// Memory one held plan sample takes, bytes (position; prediction and look-ahead when
    /// the policy reads them).
    plan_sample_bytes: u64,
    /// Memory the held plans take, bytes (bounded by `max_plan_memory_bytes`).
    plan_bytes: AtomicU64,
    /// Sessions held (bounded by `max_sessions`), counted as they come and go: no recount of
    /// every shard per post.
    sessions_held: AtomicUsize,
    /// The durable state, with `state_dir`.
    store: Option<crate::xapp::store::Store>,
    /// The write-ahead journal of handover commands, with `state_dir`.
    journal: Option<Journal>,
    /// Held by a snapshot from its journal rotation to its commit: two at once would delete
    /// each other's journal generations (the server runs one at a time; `snapshot` is public).
    snapshotting: Mutex<()>,
    /// The budget of log lines about peers.
    peer_log: PeerLog,
    /// Control requests sent so far (hashed into their instance ids).
    instances: AtomicU64,
    /// A per-process random key (std's `RandomState`, seeded from the OS) that makes instance
    /// ids unguessable.
    instance_key: std::collections::hash_map::RandomState,
}

impl std::fmt::Debug for Shared {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Shared")
            .field("policy", &self.policy)
            .finish_non_exhaustive()
    }
}

/// A command restored from the state directory: no node may answer it (its answer died with
/// the process that sent it); the first report collected after `after_ms` settles it.
fn restored_pending(target: CellId, instance: u32, after_ms: i64) -> Pending {
    Pending {
        target,
        instance,
        sent: std::time::Instant::now(),
        node: u32::MAX,
        after_ms,
        restored: true,
        restored_reports: 0,
        seen: false,
    }
}

/// Shards of the session map: enough that five to a few dozen node streams rarely meet.
const SESSION_SHARDS: usize = 64;

/// UAV sessions by UE id, sharded so that the streams of different nodes, each locking the
/// sessions of its own UEs one at a time, rarely wait for each other.
pub(crate) struct Sessions {
    shards: Box<[Mutex<HashMap<String, UavSession>>]>,
}

impl Sessions {
    fn new(n: usize) -> Self {
        Sessions {
            shards: (0..n).map(|_| Mutex::new(HashMap::new())).collect(),
        }
    }

    /// The locked shard holding `ue` (FNV-1a of the id).
    pub(crate) fn shard(&self, ue: &str) -> MutexGuard<'_, HashMap<String, UavSession>> {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for b in ue.bytes() {
            h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
        }
        lock(&self.shards[(h % self.shards.len() as u64) as usize])
    }

    /// Every shard, locked one after the other.
    fn each(&self) -> impl Iterator<Item = MutexGuard<'_, HashMap<String, UavSession>>> {
        self.shards.iter().map(lock)
    }
}

/// Locks `m`. A panic while holding a lock is a bug; the data (counters, sessions) stays
/// usable, so a poisoned lock is taken over.
pub(crate) fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

impl Shared {
    /// Builds the shared state. `model` is required for the policies served from a model
    /// (`ddqn`, `dqn`).
    pub fn new(
        config: XappConfig,
        scenario: Scenario,
        model: Option<QModel>,
    ) -> Result<Arc<Self>, XappError> {
        let problems = config.validate();
        let Some(policy) = config.policy_kind().filter(|_| problems.is_empty()) else {
            return Err(ConfigError::Invalid(problems).into());
        };
        let artefacts = match (policy.uses_model(), model) {
            (true, Some(m)) => Artefacts::with_model(policy, Arc::new(m)),
            (true, None) => {
                return Err(XappError::NoModel {
                    policy: policy.to_string(),
                    preset: scenario.radio.preset.to_string(),
                });
            }
            (false, _) => Artefacts::none(),
        };
        let map = Arc::new(RwLock::new(RadioMap::new(
            scenario.map.clone(),
            scenario.cells.len(),
            scenario.network_hash(),
        )));
        let mut artefacts = artefacts;
        if policy.uses_map() {
            artefacts.radio_map = Some(map.clone() as Arc<dyn MapView>);
        }
        if let Some(m) = artefacts.model(policy) {
            let n = m.normalisation().n_cells;
            if n != scenario.cells.len() {
                return Err(PolicyError::BadContext {
                    policy: policy.as_str(),
                    message: format!(
                        "model trained for {n} cells, scenario has {}: pass --model trained \
                         for this scenario, or the --scenario the model was trained for",
                        scenario.cells.len()
                    ),
                }
                .into());
            }
        }
        let mut params = scenario.handover_params();
        params.l3_filter_k = config.l3_filter_k;
        let probe = policy::build(policy, &params, &artefacts)?;
        if probe.needs_future() {
            return Err(PolicyError::NeedsFuture(policy.as_str()).into());
        }
        let predictor = probe
            .needs_prediction()
            .then(|| Channel::new(&scenario, scenario.seeds.world_seed));
        let n = scenario.cells.len() as u64;
        let lookahead = artefacts
            .model(policy)
            .is_some_and(|m| m.normalisation().layout.needs_prediction());
        let plan_sample_bytes = std::mem::size_of::<crate::geometry::Position>() as u64
            + if predictor.is_some() { 8 * n } else { 0 }
            + if lookahead { 2 * n } else { 0 };
        let (metrics, registry) = Metrics::new();
        let store = match &config.state_dir {
            Some(dir) => Some(crate::xapp::store::Store::open(
                dir,
                &scenario.network_hash(),
            )?),
            None => None,
        };
        // What was saved: the snapshot, and the journal records after it.
        let (loaded, replay, journal) = match (&store, &config.state_dir) {
            (Some(st), Some(dir)) => {
                let loaded = st.load()?;
                let replay = journal::read(dir)?;
                if st.created() && !replay.records.is_empty() {
                    return Err(crate::xapp::store::StateFileError::Open {
                        path: dir.clone(),
                        detail: format!(
                            "journal files without the state file {} they belong to: move \
                             the journal-*.jsonl files away too",
                            crate::xapp::store::STATE_FILE
                        ),
                    }
                    .into());
                }
                // Numbered after every record held anywhere: the snapshot, its sessions (which
                // may hold records written after its rotation) and the files.
                let last = loaded
                    .sessions
                    .iter()
                    .map(|(_, s)| s.journal_seq)
                    .fold(loaded.journal_seq, u64::max);
                let j = Journal::open(dir, &replay, last)?;
                (Some(loaded), replay, Some(j))
            }
            _ => (None, journal::Replay::default(), None),
        };
        let shared = Arc::new(Shared {
            params,
            config,
            policy,
            artefacts,
            map,
            map_saved_reports: AtomicU64::new(0),
            predictor,
            sessions: Sessions::new(SESSION_SHARDS),
            nodes: Mutex::new(HashMap::new()),
            node_keys: Mutex::new(HashMap::new()),
            metrics,
            registry,
            plan_sample_bytes,
            plan_bytes: AtomicU64::new(0),
            sessions_held: AtomicUsize::new(0),
            instances: AtomicU64::new(0),
            instance_key: std::collections::hash_map::RandomState::new(),
            store,
            journal,
            snapshotting: Mutex::new(()),
            peer_log: PeerLog::new(),
            scenario,
        });
        if let Some(loaded) = loaded {
            shared.restore(loaded, replay)?;
        }
        Ok(shared)
    }

    /// Restores the durable state (plans, then each session's serving cell, pending command and
    /// counters, then the metric counters, then the journal records after the snapshot): what
    /// readiness waits for.
    fn restore(&self, loaded: Loaded, replay: journal::Replay) -> Result<(), XappError> {
        let Some(store) = &self.store else {
            return Ok(());
        };
        // The map first: the restored plans' map policies are reset on it.
        if let Some(text) = &loaded.map {
            let map =
                RadioMap::from_json(text, Some(&self.scenario.network_hash())).map_err(|e| {
                    crate::xapp::store::StateFileError::Open {
                        path: store.path().to_path_buf(),
                        detail: format!(
                            "its radio map is refused ({e}); move the file away to start with an \
                         empty map"
                        ),
                    }
                })?;
            if map.n_cells() != self.scenario.cells.len() {
                return Err(crate::xapp::store::StateFileError::Open {
                    path: store.path().to_path_buf(),
                    detail: format!(
                        "its radio map has {} cells, the scenario {}",
                        map.n_cells(),
                        self.scenario.cells.len()
                    ),
                }
                .into());
            }
            self.map_saved_reports
                .store(map.reports(), Ordering::Relaxed);
            *self.map.write().unwrap_or_else(|p| p.into_inner()) = map;
            self.note_map();
        }
        let (n_plans, n_sessions) = (loaded.plans.len(), loaded.sessions.len());
        // Plans already on disk: store them in memory only (limits as for a post).
        self.insert_plans(loaded.plans, false)
            .map_err(XappError::RestorePlans)?;
        for (ue, st) in loaded.sessions {
            if let Some(s) = self.sessions.shard(&ue).get_mut(&ue) {
                if s.serving.is_none() && st.serving.is_some() {
                    self.metrics.active_uavs.inc();
                }
                s.serving = st.serving;
                s.stats = st.stats;
                s.journal_seq = st.journal_seq;
                let n_cells = self.scenario.cells.len();
                let restored =
                    |p: StoredPending| restored_pending(p.target, p.instance, p.after_ms);
                s.pending = st.pending.filter(|p| p.target < n_cells).map(restored);
                s.awaiting_ack = st
                    .seen
                    .into_iter()
                    .filter(|p| p.target < n_cells)
                    .map(|p| Pending {
                        seen: true,
                        ..restored(p)
                    })
                    .collect();
            }
        }
        for (name, v) in loaded.counters {
            if let Some(c) = self.metrics.durable_counter(&name) {
                c.inc_by(v);
            }
        }
        let replayed = replay
            .records
            .iter()
            .filter(|r| r.seq > loaded.journal_seq)
            .count();
        for r in &replay.records {
            self.replay(r, r.seq > loaded.journal_seq);
        }
        self.settle_seen();
        // The replay moved serving cells: count the active UAVs again.
        let active: usize = self
            .sessions
            .each()
            .map(|sh| sh.values().filter(|s| s.serving.is_some()).count())
            .sum();
        self.metrics.active_uavs.set(active as i64);
        tracing::info!(
            file = %store.path().display(),
            plans = n_plans,
            sessions = n_sessions,
            journal_records = replayed,
            "durable state restored"
        );
        Ok(())
    }

    /// Applies one journal record: to the global counters when the snapshot does not hold it
    /// (`counters`), to its session when the session's snapshot does not.
    fn replay(&self, r: &journal::Record, counters: bool) {
        let m = &self.metrics;
        if counters {
            match r.event {
                Event::Sent { .. } => {
                    m.handover_commands_sent.inc();
                }
                Event::Acked { confirmed, .. } => {
                    m.handover_commands_acknowledged.inc();
                    if confirmed {
                        m.handovers_confirmed_after_restart.inc();
                    }
                }
                Event::Failed { .. } | Event::Started => {}
            }
        }
        let mut shard = self.sessions.shard(&r.ue);
        let Some(s) = shard.get_mut(&r.ue).filter(|s| r.seq > s.journal_seq) else {
            return;
        };
        s.journal_seq = r.seq;
        let n_cells = self.scenario.cells.len();
        let is = |p: &Option<Pending>, instance: u32| p.is_some_and(|p| p.instance == instance);
        match r.event {
            // A record naming a cell this scenario does not have changes no session.
            Event::Sent { target, .. } | Event::Acked { target, .. } if target >= n_cells => {}
            Event::Sent {
                target,
                instance,
                after_ms,
            } => s.pending = Some(restored_pending(target, instance, after_ms)),
            Event::Acked {
                target, instance, ..
            } => {
                s.stats.handovers += 1;
                if is(&s.pending, instance) {
                    s.serving = Some(target);
                    s.pending = None;
                }
                s.awaiting_ack.retain(|p| p.instance != instance);
            }
            Event::Failed { instance } => {
                s.stats.commands_failed += 1;
                if is(&s.pending, instance) {
                    s.pending = None;
                }
            }
            Event::Started => {
                s.serving = None;
                s.stats = Default::default();
                s.pending = None;
                s.awaiting_ack.clear();
            }
        }
    }

    /// After the replay: a command a report had shown done before the process died, whose
    /// acknowledgement died with it, is counted acknowledged now (journalled as confirmed).
    fn settle_seen(&self) {
        let m = &self.metrics;
        for mut shard in self.sessions.each() {
            for s in shard.values_mut() {
                for p in std::mem::take(&mut s.awaiting_ack) {
                    let acked = Event::Acked {
                        target: p.target,
                        instance: p.instance,
                        confirmed: true,
                    };
                    s.journal_seq = self.journal(&s.ue_id, acked, || {
                        m.handover_commands_acknowledged.inc();
                        m.handovers_confirmed_after_restart.inc();
                    });
                    s.stats.handovers += 1;
                }
            }
        }
    }

    /// Writes `event` of `ue` ahead to the journal (with `state_dir`) and runs `apply`, the
    /// global counters' change, with it; the caller holds `ue`'s session and stores the
    /// returned sequence number in it.
    pub(crate) fn journal(&self, ue: &str, event: Event, apply: impl FnOnce()) -> u64 {
        match &self.journal {
            Some(j) => j.append(ue, event, apply),
            None => {
                apply();
                0
            }
        }
    }

    /// Maps a batch of de-filtered measurements (`values`: `n_cells` per position), under one
    /// write lock.
    pub(crate) fn map_reports(&self, positions: &[crate::geometry::Position], values: &[f64]) {
        let n = self.scenario.cells.len();
        let mut added = 0;
        {
            let mut map = self.map.write().unwrap_or_else(|p| p.into_inner());
            for (p, v) in positions.iter().zip(values.chunks_exact(n)) {
                added += map.add(p, v) as u64;
            }
        }
        self.metrics.map_reports.inc_by(added);
        self.note_map();
    }

    /// Sets the map gauges.
    fn note_map(&self) {
        let map = self.map.read().unwrap_or_else(|p| p.into_inner());
        self.metrics.map_squares.set(map.squares() as i64);
        self.metrics.map_memory_bytes.set(map.memory_bytes() as i64);
    }

    /// The radio map as versioned JSON (what `state_dir` holds; `GET /v1/radio-map`).
    pub fn map_json(&self) -> String {
        self.map.read().unwrap_or_else(|p| p.into_inner()).to_json()
    }

    /// Saves the radio map to the state file when it changed since the last save (no-op
    /// without `state_dir`).
    pub fn snapshot_map(&self) -> Result<(), crate::xapp::store::StateFileError> {
        let Some(store) = &self.store else {
            return Ok(());
        };
        let (reports, json) = {
            let map = self.map.read().unwrap_or_else(|p| p.into_inner());
            if map.reports() == self.map_saved_reports.load(Ordering::Relaxed) {
                return Ok(());
            }
            (map.reports(), map.to_json())
        };
        store.put_map(&json)?;
        self.map_saved_reports.store(reports, Ordering::Relaxed);
        Ok(())
    }

    /// Writes the sessions' serving cells and counters and the metric counters to the state
    /// file (no-op without `state_dir`).
    pub fn snapshot(&self) -> Result<(), crate::xapp::store::StateFileError> {
        let (Some(store), Some(journal)) = (&self.store, &self.journal) else {
            return Ok(());
        };
        let _one = lock(&self.snapshotting);
        // The counters and the journal position together; sessions after (each holds the
        // journal records applied to it: every record up to `seq` is, as the record and the
        // session change are made under the session's lock).
        let (seq, generation, counters) = journal.rotate(|| self.metrics.durable_counters())?;
        let stored = |p: Pending| StoredPending {
            target: p.target,
            instance: p.instance,
            after_ms: p.after_ms,
        };
        let mut sessions = Vec::with_capacity(self.session_count());
        for shard in self.sessions.each() {
            sessions.extend(shard.values().filter(|s| s.plan.is_some()).map(|s| {
                (
                    s.ue_id.clone(),
                    crate::xapp::store::StoredSession {
                        serving: s.serving,
                        stats: s.stats,
                        pending: s.pending.map(stored),
                        seen: s
                            .awaiting_ack
                            .iter()
                            .filter(|p| p.seen)
                            .map(|&p| stored(p))
                            .collect(),
                        journal_seq: s.journal_seq,
                    },
                )
            }));
        }
        store.snapshot(&sessions, &counters, seq)?;
        journal.remove_before(generation)
    }

    /// Whether a log line about a peer may be written now ([`PeerLog`]).
    pub fn peer_log(&self) -> bool {
        self.peer_log.allow(&self.metrics.log_lines_suppressed)
    }

    /// The model the policy is served from, if it is a learned one.
    pub fn model(&self) -> Option<&Arc<QModel>> {
        self.artefacts.model(self.policy)
    }

    /// The policy's artefacts.
    pub fn artefacts(&self) -> &Artefacts {
        &self.artefacts
    }

    /// The scenario cell of `cgi`.
    pub fn cell_of(&self, cgi: Cgi) -> Option<CellId> {
        e2::cell_index(cgi, self.scenario.cells.len())
    }

    /// The sessions.
    pub(crate) fn sessions(&self) -> &Sessions {
        &self.sessions
    }

    /// A fresh session for `ue_id` with `plan` (or none): the policy built and reset on the
    /// plan (A3 decides when it refuses it), and A3 as the fallback.
    pub(crate) fn new_session(&self, ue_id: &str, plan: Option<Arc<PlanRecord>>) -> UavSession {
        let ctx = plan_context(
            plan.as_deref(),
            self.scenario.cells.len(),
            &self.params,
            self.predictor.as_ref(),
        );
        let mut fallback = A3::from_params(&self.params);
        // Built once at start-up from the same kind and artefacts, so this cannot fail; A3
        // decides if it did.
        let mut policy: Option<Box<dyn Policy>> = match plan {
            None => None,
            Some(_) => policy::build(self.policy, &self.params, &self.artefacts).ok(),
        };
        if let Some(p) = policy.as_mut() {
            if let Err(e) = p.reset(&ctx) {
                tracing::warn!(ue = ue_id, "policy refused the plan, using a3: {e}");
                policy = None;
            }
        }
        let _ = fallback.reset(&ctx);
        let mut s = UavSession::new(ue_id, plan, policy, fallback, ctx);
        s.feed = ReportFeed::new(self.params.l3_filter_k, self.scenario.cells.len());
        s
    }

    /// The memory `plan` takes once held (sampled at the report period), bytes.
    pub fn plan_memory_bytes(&self, plan: &PlanRecord) -> u64 {
        let samples = (plan.plan.duration_s() / self.params.step_s).floor() as u64 + 2;
        samples * self.plan_sample_bytes
    }

    /// Memory the held plans take, bytes.
    pub fn held_plan_bytes(&self) -> u64 {
        self.plan_bytes.load(Ordering::Relaxed)
    }

    /// Stores flight plans (A1-EI job results); a new plan for a known UE replaces its plan and
    /// resets its policy, keeping its serving cell and counters. All or nothing: when the plans
    /// would take the held plans past `max_plan_memory_bytes`, or the sessions past
    /// `max_sessions`, none is stored.
    pub fn store_plans(&self, plans: Vec<PlanRecord>) -> Result<(), StoreError> {
        self.insert_plans(plans, true)
    }

    /// [`Shared::store_plans`], writing them to the state file first when `durable`.
    fn insert_plans(&self, plans: Vec<PlanRecord>, durable: bool) -> Result<(), StoreError> {
        let need: u64 = plans.iter().map(|p| self.plan_memory_bytes(p)).sum();
        // What the plans they replace free (a UE's new plan replaces its old one), and how many
        // UEs are new.
        let (mut freed, mut new_ues) = (0u64, 0usize);
        for p in &plans {
            match self.sessions.shard(&p.ue_id).get(&p.ue_id) {
                Some(s) => freed += s.plan_bytes,
                None => new_ues += 1,
            }
        }
        let held_sessions = self.sessions_held.load(Ordering::Acquire);
        if held_sessions + new_ues > self.config.max_sessions {
            Metrics::reason(&self.metrics.plans_refused, "sessions");
            return Err(StoreError::Sessions {
                held: held_sessions,
                new: new_ues,
                cap: self.config.max_sessions,
            });
        }
        let cap = self.config.max_plan_memory_bytes;
        let held = self.plan_bytes.fetch_add(need, Ordering::AcqRel);
        if held.saturating_add(need).saturating_sub(freed) > cap {
            self.plan_bytes.fetch_sub(need, Ordering::AcqRel);
            Metrics::reason(&self.metrics.plans_refused, "memory");
            return Err(StoreError::PlanMemory { need, held, cap });
        }
        // Durable before it is answered: a plan answered 204 survives a crash.
        if let (true, Some(store)) = (durable, &self.store) {
            if let Err(e) = store.put_plans(&plans, &[]) {
                self.plan_bytes.fetch_sub(need, Ordering::AcqRel);
                return Err(StoreError::Durable(e.to_string()));
            }
        }
        for p in plans {
            let ue = p.ue_id.clone();
            let bytes = self.plan_memory_bytes(&p);
            let mut s = self.new_session(&ue, Some(Arc::new(p)));
            s.plan_bytes = bytes;
            let mut sessions = self.sessions.shard(&ue);
            match sessions.remove(&ue) {
                Some(old) => {
                    self.plan_bytes.fetch_sub(old.plan_bytes, Ordering::AcqRel);
                    if old.plan.is_none() {
                        self.metrics.flight_plans.inc();
                    }
                    s.serving = old.serving;
                    s.stats = old.stats;
                    s.pending = old.pending;
                    s.awaiting_ack = old.awaiting_ack;
                    s.telemetry = old.telemetry;
                    s.journal_seq = old.journal_seq;
                }
                None => {
                    // A new session: journal records of an earlier one of the same UE (deleted
                    // since) must not replay onto it.
                    if durable {
                        s.journal_seq = self.journal(&ue, Event::Started, || {});
                    }
                    self.sessions_held.fetch_add(1, Ordering::AcqRel);
                    self.metrics.flight_plans.inc();
                }
            }
            sessions.insert(ue, s);
        }
        self.metrics
            .plan_memory_bytes
            .set(self.held_plan_bytes() as i64);
        Ok(())
    }

    /// A session for a UE reporting without a plan (`unplanned_ues = "a3"`), if the session
    /// limit leaves room; the caller inserts it.
    pub(crate) fn unplanned_session(&self, ue_id: &str) -> Option<UavSession> {
        let held = self.sessions_held.fetch_add(1, Ordering::AcqRel);
        if held >= self.config.max_sessions {
            self.sessions_held.fetch_sub(1, Ordering::AcqRel);
            return None;
        }
        Some(self.new_session(ue_id, None))
    }

    /// Accounts for a session leaving the store.
    fn forget(&self, s: &UavSession) {
        self.sessions_held.fetch_sub(1, Ordering::AcqRel);
        self.plan_bytes.fetch_sub(s.plan_bytes, Ordering::AcqRel);
        if s.plan.is_some() {
            self.metrics.flight_plans.dec();
        }
        if s.serving.is_some() {
            self.metrics.active_uavs.dec();
        }
        self.metrics
            .plan_memory_bytes
            .set(self.held_plan_bytes() as i64);
    }

    /// Removes UE `ue_id`'s session; false if there was none.
    pub fn remove_uav(&self, ue_id: &str) -> bool {
        let removed = self.sessions.shard(ue_id).remove(ue_id);
        if let Some(s) = &removed {
            self.forget(s);
            self.forget_durably(&[ue_id.to_string()]);
        }
        removed.is_some()
    }

    /// Removes the plans of `ues` from the state file (logged if it fails: the sessions are
    /// already gone from memory; a restart would bring the plans back until they expire).
    fn forget_durably(&self, ues: &[String]) {
        if let Some(store) = &self.store {
            if let Err(e) = store.put_plans(&[], ues) {
                tracing::warn!("removing {} plans from the state file: {e}", ues.len());
            }
        }
    }

    /// Removes every session whose plan came with EI job `job`; how many.
    pub fn remove_job(&self, job: &str) -> usize {
        self.remove_where(|s| s.plan.as_ref().is_some_and(|p| p.job == job))
    }

    /// Removes the sessions idle for `session_idle_expiry_s` (no report, no plan update) whose
    /// plan, if any, ended before `now_unix_ns`; how many.
    pub fn expire_idle(&self, now_unix_ns: i128) -> usize {
        let idle = std::time::Duration::from_secs(self.config.session_idle_expiry_s);
        let n = self.remove_where(|s| {
            let plan_over = s
                .plan
                .as_ref()
                .is_none_or(|p| p.t0_unix_ns + (p.plan.duration_s() * 1e9) as i128 <= now_unix_ns);
            plan_over && s.last_seen.elapsed() >= idle
        });
        self.metrics.sessions_expired.inc_by(n as u64);
        n
    }

    /// Removes every session `hit` selects; how many.
    fn remove_where(&self, hit: impl Fn(&UavSession) -> bool) -> usize {
        let mut removed = Vec::new();
        for mut shard in self.sessions.each() {
            shard.retain(|ue, s| {
                let h = hit(s);
                if h {
                    self.forget(s);
                    removed.push(ue.clone());
                }
                !h
            });
        }
        if !removed.is_empty() {
            self.forget_durably(&removed);
        }
        removed.len()
    }

    /// UAV sessions held.
    pub fn session_count(&self) -> usize {
        self.sessions_held.load(Ordering::Acquire)
    }

    /// Records telemetry for a UAV with a session; false if the UE is unknown.
    pub fn store_telemetry(&self, ue_id: &str, t: Telemetry) -> bool {
        match self.sessions.shard(ue_id).get_mut(ue_id) {
            Some(s) => {
                s.telemetry = Some(t);
                true
            }
            None => false,
        }
    }

    /// JSON views of every session, sorted by UE id.
    pub fn session_views(&self) -> Vec<SessionView> {
        let mut v: Vec<_> = Vec::new();
        for shard in self.sessions.each() {
            v.extend(shard.values().map(|s| s.view(false)));
        }
        v.sort_by(|a, b| a.ue_id.cmp(&b.ue_id));
        v
    }

    /// One session's view, with its plan.
    pub fn session_view(&self, ue_id: &str) -> Option<SessionView> {
        self.sessions.shard(ue_id).get(ue_id).map(|s| s.view(true))
    }

    /// The connected nodes.
    pub fn nodes(&self) -> Vec<NodeInfo> {
        let mut v: Vec<_> = lock(&self.nodes).values().cloned().collect();
        v.sort_by_key(|n| n.connection);
        v
    }

    /// Registers a node once its E2T subscription is open. A second subscription claiming a
    /// registered E2 node id is refused (the first holds until its stream ends): one worker
    /// per node at a time; the registered node is returned.
    pub fn node_connected(&self, info: NodeInfo) -> Result<(), NodeInfo> {
        let mut nodes = lock(&self.nodes);
        if let Some(n) = nodes
            .values()
            .find(|n| n.global_e2_node_id == info.global_e2_node_id)
        {
            return Err(n.clone());
        }
        nodes.insert(info.connection, info);
        self.metrics.connected_e2_nodes.set(nodes.len() as i64);
        Ok(())
    }

    /// Forgets a node whose subscription ended. Its UAVs' sessions stay: they continue when the node
    /// (or another) reports them again.
    pub fn node_disconnected(&self, connection: u64) {
        let mut nodes = lock(&self.nodes);
        nodes.remove(&connection);
        self.metrics.connected_e2_nodes.set(nodes.len() as i64);
    }

    /// The key of node identity `id` (assigned on first sight, kept for the xApp's life; at
    /// most one per node E2T or the topology lists, bounded by `max_e2_streams`).
    pub(crate) fn node_key(&self, id: &str) -> u32 {
        let mut keys = lock(&self.node_keys);
        let next = keys.len() as u32;
        *keys.entry(id.to_string()).or_insert(next)
    }

    /// Counts one indication from the node on `connection`.
    pub(crate) fn node_indication(&self, connection: u64) {
        if let Some(n) = lock(&self.nodes).get_mut(&connection) {
            n.indications += 1;
        }
    }

    /// A fresh instance id for a control request: a keyed hash of a counter. In-process only
    /// (E2T's `Control` call carries none): it names the command in the session, the journal
    /// and the answer that settles it.
    pub(crate) fn next_instance(&self) -> u32 {
        use std::hash::BuildHasher;
        let n = self.instances.fetch_add(1, Ordering::Relaxed);
        self.instance_key.hash_one(n) as u32
    }
}
