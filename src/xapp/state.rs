//! The xApp's shared state, built once at start-up ([`Shared::new`]: configuration, scenario,
//! the policy and its artefacts, the cell table) and then shared by every E2 subscription and
//! HTTP handler. Its parts live in their own modules: the sessions
//! ([`crate::xapp::session_store`]), the node registry and the peer-log budget
//! ([`crate::xapp::nodes`]), the durable state with its restore and snapshots
//! ([`crate::xapp::durable`]). What is here: building it, and the flight-plan lifecycle
//! (plans in, sessions made, removed and expired; views out).

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, RwLock};

use crate::e2::CellTable;
use crate::policy::ddqn::QModel;
use crate::policy::{self, Artefacts, Policy, PolicyError, PolicyKind, a3::A3};
use crate::radio::Channel;
use crate::radio::map::{MapView, RadioMap, ReportFeed};
use crate::scenario::{HandoverParams, Scenario};
use crate::wire::plan::PlanRecord;
use crate::wire::telemetry::Telemetry;
use crate::xapp::commands::Origin;
use crate::xapp::config::{ConfigError, XappConfig};
use crate::xapp::durable::Durable;
use crate::xapp::error::XappError;
use crate::xapp::journal::Event;
use crate::xapp::metrics::{Metrics, PlanRefused};
use crate::xapp::nodes::{NodeInfo, NodeRegistry, PeerLog};
use crate::xapp::session_store::SessionStore;
use crate::xapp::sessions::{SessionView, UavSession, plan_context};

/// Why plans could not be stored.
#[derive(Debug, thiserror::Error)]
pub enum StoreError {
    /// They would take the held plans past the memory limit.
    #[error(
        "the sessions need {need} bytes and {held} of {cap} are held (max_session_memory_bytes): \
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
    Durable(#[source] crate::xapp::store::StateFileError),
    /// They would take the sessions past the session limit.
    #[error(
        "{new} new UAVs and {held} of {cap} sessions are held (max_sessions): delete finished jobs or UAVs, or raise the limit"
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

/// Memory one session takes besides its plan, bytes, for `policy` on `n_cells` cells: the
/// session, its UE id, A3's and the policy's fixed state, the report feed, the command state,
/// each with the allocator's rounding. Measured by `tests/memory.rs`
/// (`a_session_takes_no_more_than_it_is_counted`), with a margin.
pub fn session_overhead_bytes(_policy: PolicyKind, n_cells: usize) -> u64 {
    4096 + 256 * n_cells as u64
}

/// What one waypoint of a held plan is counted, bytes: 32 in memory
/// (`size_of::<Waypoint>()`) and about 64 as the state file's JSON, so that
/// `max_session_memory_bytes` bounds the plans on disk too (the deployment's `emptyDir`).
pub const WAYPOINT_BYTES: u64 = 96;

/// Memory a policy's state takes per plan step once reset on a plan, bytes, beyond the plan's
/// own samples: the planner's cost-to-go (8 B a cell), MOP's copy of the prediction (8 B a
/// cell), the map-planner's estimate along the plan (mean, variance, count), its uncertainty
/// and its cost-to-go (36 B a cell); the others hold nothing per step. Uncounted, a 2 h plan
/// under the map-planner held 13 MB more than it was counted (OOM-killed in 1 GiB at 75).
pub fn policy_bytes_per_step(policy: PolicyKind, n_cells: usize) -> u64 {
    let n = n_cells as u64;
    match policy {
        PolicyKind::Planner | PolicyKind::Mop => 8 * n,
        PolicyKind::MapPlanner => 36 * n,
        _ => 0,
    }
}

/// State shared by every stream and handler.
pub struct Shared {
    /// The scenario (network the xApp manages).
    pub scenario: Scenario,
    /// The scenario's cells by NR CGI: how every E2 adapter names them.
    pub cells: CellTable,
    /// Thresholds, timers.
    pub params: HandoverParams,
    /// The effective configuration.
    pub config: XappConfig,
    /// The policy every UAV session runs.
    pub policy: PolicyKind,
    /// What the policy is built from (the model, for `ddqn`/`dqn`; the radio map).
    artefacts: Artefacts,
    /// The radio map, learned from every report (the xApp's learned state).
    pub(crate) map: Arc<RwLock<RadioMap>>,
    /// The channel model, for policies that need a prediction along the plan.
    predictor: Option<Channel>,
    /// The sessions by UE id.
    pub(crate) sessions: SessionStore,
    /// The nodes subscribed to.
    pub(crate) nodes: NodeRegistry,
    /// Metrics.
    pub metrics: Metrics,
    /// Their registry.
    pub registry: prometheus_client::registry::Registry,
    /// Memory one held plan sample takes, bytes (position; prediction and look-ahead when
    /// the policy reads them).
    plan_sample_bytes: u64,
    /// Memory one session takes besides its plan's samples, bytes
    /// ([`session_overhead_bytes`]).
    session_overhead: u64,
    /// The same for a session without a plan (A3 only).
    unplanned_overhead: u64,
    /// The durable state, with `state_dir`.
    pub(crate) durable: Option<Durable>,
    /// The budget of log lines about peers.
    peer_log: PeerLog,
    /// Bytes of HTTP request bodies that may be held at once
    /// ([`crate::xapp::a1::PLAN_POSTS_AT_ONCE`] x `max_plan_bytes`).
    pub(crate) body_budget: Arc<tokio::sync::Semaphore>,
    /// Bytes of APER decoding that may run at once (`e2_decode_memory_bytes`).
    pub(crate) decode_budget: Arc<tokio::sync::Semaphore>,
    /// Bytes of partial E2T messages held over every stream (`e2_receive_buffer_bytes`).
    pub(crate) e2_receive: Arc<crate::xapp::ric::budget::ReceiveBudget>,
    /// This process as one of several replicas (`redis_address`), else `None`.
    pub(crate) replica: Option<crate::xapp::replicas::Replica>,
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

impl Shared {
    /// Builds the shared state. `model` is required for the policies served from a model
    /// (`ddqn`, `dqn`).
    pub fn new(
        mut config: XappConfig,
        scenario: Scenario,
        model: Option<QModel>,
    ) -> Result<Arc<Self>, XappError> {
        config.resolve_policy(scenario.radio.preset);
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
            + if lookahead { 2 * n } else { 0 }
            + policy_bytes_per_step(policy, n as usize);
        // Everything a peer or client can make the xApp hold fits `memory_limit_bytes`, the
        // radio map at its cap included (its vectors and index at their growth's worst).
        let map_worst = {
            let m = map.read().unwrap_or_else(|p| p.into_inner());
            (scenario.map.max_squares as u64) * (m.bytes_per_square() as u64) * 5 / 4
        };
        if let Some(problem) = config.budget_problem(map_worst) {
            return Err(ConfigError::Invalid(vec![problem]).into());
        }
        let session_overhead = session_overhead_bytes(policy, scenario.cells.len());
        let replica = crate::xapp::replicas::Replica::open(&config)?;
        if let Some(r) = &replica {
            r.share_map(
                &map.read().unwrap_or_else(|p| p.into_inner()),
                std::time::Duration::from_millis(config.map_base_ms),
            );
        }
        let (metrics, registry) = Metrics::for_replica(replica.as_ref().map(|r| r.id.as_str()));
        // Durable until a write to `state_dir` fails (and trivially without one).
        metrics.state_durable.set(1);
        // What was saved: the snapshot, and the journal records after it.
        let (durable, saved) = match &config.state_dir {
            Some(dir) => {
                let (mut d, loaded, replay) = Durable::open(dir, &scenario.network_hash())?;
                d.set_health(crate::xapp::store::WriteHealth {
                    errors: metrics.state_write_errors.clone(),
                    durable: metrics.state_durable.clone(),
                });
                (Some(d), Some((loaded, replay)))
            }
            None => (None, None),
        };
        let body_budget = Arc::new(tokio::sync::Semaphore::new(
            crate::xapp::a1::PLAN_POSTS_AT_ONCE * config.max_plan_bytes,
        ));
        let decode_budget = Arc::new(tokio::sync::Semaphore::new(config.e2_decode_memory_bytes));
        let e2_receive = Arc::new(crate::xapp::ric::budget::ReceiveBudget::new(
            config.e2_receive_buffer_bytes,
            std::time::Duration::from_millis(config.e2_message_deadline_ms),
        ));
        let shared = Arc::new(Shared {
            params,
            config,
            policy,
            artefacts,
            map,
            predictor,
            cells: CellTable::new(&scenario),
            sessions: SessionStore::default(),
            nodes: NodeRegistry::default(),
            metrics,
            registry,
            plan_sample_bytes,
            session_overhead,
            unplanned_overhead: session_overhead_bytes(PolicyKind::A3, n as usize),
            instances: AtomicU64::new(0),
            instance_key: std::collections::hash_map::RandomState::new(),
            durable,
            peer_log: PeerLog::new(),
            body_budget,
            decode_budget,
            e2_receive,
            replica,
            scenario,
        });
        if let Some((loaded, replay)) = saved {
            shared.restore(loaded, replay)?;
        }
        if let Some(r) = &shared.replica {
            // Without a state file: nothing was restored (with one, `restore` noted what was).
            r.restored_counts(shared.metrics.durable_counters());
        }
        Ok(shared)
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

    /// The memory a session with `plan` takes once held, bytes: the session's own state
    /// ([`session_overhead_bytes`]) and the plan sampled at the report period.
    pub fn session_memory_bytes(&self, plan: &PlanRecord) -> u64 {
        let samples = (plan.plan.duration_s() / self.params.step_s).floor() as u64 + 2;
        // The waypoints as posted are held too (a short plan of 10,000 waypoints takes 320 kB
        // in them and little in samples), and written to the state file: counted at
        // WAYPOINT_BYTES, so that the budget bounds the state file as well.
        let waypoints = plan.plan.waypoints.len() as u64 * WAYPOINT_BYTES;
        self.session_overhead + samples * self.plan_sample_bytes + waypoints
    }

    /// Memory the held plans take, bytes.
    pub fn held_session_bytes(&self) -> u64 {
        self.sessions.plan_bytes()
    }

    /// Stores flight plans (A1-EI job results); a new plan for a known UE replaces its plan and
    /// resets its policy, keeping its serving cell and counters. All or nothing: when the plans
    /// would take the held plans past `max_session_memory_bytes`, or the sessions past
    /// `max_sessions`, none is stored.
    pub fn store_plans(&self, plans: Vec<PlanRecord>) -> Result<(), StoreError> {
        self.insert_plans(plans, true, true)
    }

    /// [`Shared::store_plans`], a refusal not counted in `plans_refused` (plans taken from
    /// another replica are counted by [`Shared::count_plan_refused`], once each however often
    /// they are tried).
    pub(crate) fn store_plans_uncounted(&self, plans: Vec<PlanRecord>) -> Result<(), StoreError> {
        self.insert_plans(plans, true, false)
    }

    /// Counts `e` in `plans_refused` (a limit's refusal; a state file error is not one),
    /// unless `already` counted.
    pub(crate) fn count_plan_refused(&self, e: &StoreError, already: bool) {
        let reason = match e {
            StoreError::Sessions { .. } => PlanRefused::Sessions,
            StoreError::PlanMemory { .. } => PlanRefused::Memory,
            StoreError::Durable(_) => return,
        };
        if !already {
            Metrics::reason(&self.metrics.plans_refused, reason);
        }
    }

    /// [`Shared::store_plans`], writing them to the state file first when `durable` (a
    /// restore inserts plans already there), counting a refusal when `count`.
    pub(crate) fn insert_plans(
        &self,
        plans: Vec<PlanRecord>,
        durable: bool,
        count: bool,
    ) -> Result<(), StoreError> {
        let need: u64 = plans.iter().map(|p| self.session_memory_bytes(p)).sum();
        // What the plans they replace free (a UE's new plan replaces its old one), and how many
        // UEs are new.
        let (mut freed, mut new_ues, mut converted) = (0u64, 0usize, 0usize);
        for p in &plans {
            match self.sessions.shard(&p.ue_id).get(p.ue_id.as_str()) {
                Some(s) => {
                    freed += s.plan_bytes;
                    converted += s.plan.is_none() as usize;
                }
                None => new_ues += 1,
            }
        }
        let held_sessions = self.sessions.held();
        // Planned UAVs keep their room: sessions without a plan take at most
        // `max_unplanned_sessions` of `max_sessions`, reserved for them.
        let reserve = match self.config.unplanned_ues {
            crate::xapp::config::UnplannedUes::A3 => self.config.max_unplanned_sessions,
            crate::xapp::config::UnplannedUes::Ignore => 0,
        };
        let planned = held_sessions.saturating_sub(self.sessions.unplanned());
        if planned + new_ues + converted > self.config.max_sessions.saturating_sub(reserve) {
            let e = StoreError::Sessions {
                held: held_sessions,
                new: new_ues,
                cap: self.config.max_sessions,
            };
            self.count_plan_refused(&e, !count);
            return Err(e);
        }
        let cap = self.config.max_session_memory_bytes;
        if let Err(held) = self.sessions.reserve_plan_bytes(need, freed, cap) {
            let e = StoreError::PlanMemory { need, held, cap };
            self.count_plan_refused(&e, !count);
            return Err(e);
        }
        // Durable before it is answered: a plan answered 204 survives a crash.
        if let (true, Some(d)) = (durable, &self.durable) {
            if let Err(e) = d.store.put_plans(&plans, &[]) {
                self.sessions.release_plan_bytes(need);
                return Err(StoreError::Durable(e));
            }
        }
        for p in plans {
            let ue = p.ue_id.clone();
            let bytes = self.session_memory_bytes(&p);
            let mut s = self.new_session(&ue, Some(Arc::new(p)));
            s.plan_bytes = bytes;
            let mut shard = self.sessions.shard(&ue);
            match shard.remove(ue.as_str()) {
                Some(old) => {
                    self.sessions.release_plan_bytes(old.plan_bytes);
                    if old.plan.is_none() {
                        self.sessions.planned();
                        self.metrics.flight_plans.inc();
                    }
                    s.cmd = old.cmd;
                    s.saved = old.saved;
                    s.telemetry = old.telemetry;
                }
                None => {
                    // A new session: journal records of an earlier one of the same UE (deleted
                    // since) must not replay onto it.
                    if durable {
                        self.commit(&mut s, Event::Started, Origin::Replay, None);
                    }
                    self.sessions.add_session();
                    self.metrics.flight_plans.inc();
                }
            }
            shard.insert(ue.into(), s);
        }
        self.metrics
            .session_memory_bytes
            .set(self.held_session_bytes() as i64);
        Ok(())
    }

    /// A session for a UE reporting without a plan (`unplanned_ues = "a3"`), if the session
    /// limit and the memory budget leave room; the caller inserts it.
    pub(crate) fn unplanned_session(&self, ue_id: &str) -> Option<UavSession> {
        let c = &self.config;
        if !self
            .sessions
            .try_add_unplanned(c.max_sessions, c.max_unplanned_sessions)
        {
            return None;
        }
        let (need, cap) = (self.unplanned_overhead, c.max_session_memory_bytes);
        if self.sessions.reserve_plan_bytes(need, 0, cap).is_err() {
            self.sessions.forget_unplanned_count();
            return None;
        }
        let mut s = self.new_session(ue_id, None);
        s.plan_bytes = need;
        self.metrics
            .session_memory_bytes
            .set(self.held_session_bytes() as i64);
        Some(s)
    }

    /// Removes UE `ue_id`'s session; false if there was none.
    pub fn remove_uav(&self, ue_id: &str) -> bool {
        let removed = self.sessions.remove(ue_id, &self.metrics);
        if removed {
            self.forget_durably(&[ue_id.to_string()]);
        }
        removed
    }

    /// Removes the plans of `ues` from the state file (logged if it fails: the sessions are
    /// already gone from memory; a restart would bring the plans back until they expire).
    fn forget_durably(&self, ues: &[String]) {
        if let Some(d) = &self.durable {
            if let Err(e) = d.store.put_plans(&[], ues) {
                tracing::warn!("removing {} plans from the state file: {e}", ues.len());
            }
        }
    }

    /// Turns every command in flight sent to the node keyed `node` into one no node may answer
    /// (settled by the UE's next report, as after a restart): the node's subscription and
    /// calls are gone (another replica holds it now). How many.
    pub(crate) fn orphan_commands(&self, node: u32) -> usize {
        let mut n = 0;
        for mut shard in self.sessions.each() {
            for s in shard.values_mut() {
                n += s.cmd.orphan(node) as usize;
            }
        }
        n
    }

    /// True if the session of `p`'s UE holds this very plan (same job, flight, start and
    /// waypoints): what a replica taking plans from the others skips.
    pub(crate) fn holds_plan(&self, p: &PlanRecord) -> bool {
        self.sessions
            .with_session(&p.ue_id, |s| {
                s.plan.as_ref().is_some_and(|h| {
                    h.job == p.job
                        && h.flight_id == p.flight_id
                        && h.t0_unix_ns == p.t0_unix_ns
                        && h.plan.waypoints == p.plan.waypoints
                })
            })
            .unwrap_or(false)
    }

    /// Removes every session whose plan came with EI job `job`; how many.
    pub fn remove_job(&self, job: &str) -> usize {
        self.remove_job_ues(job).len()
    }

    /// [`Shared::remove_job`], naming the UEs removed.
    pub fn remove_job_ues(&self, job: &str) -> Vec<String> {
        let removed = self.sessions.remove_where(
            |s| s.plan.as_ref().is_some_and(|p| p.job == job),
            &self.metrics,
        );
        if !removed.is_empty() {
            self.forget_durably(&removed);
        }
        removed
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
        let removed = self.sessions.remove_where(hit, &self.metrics);
        if !removed.is_empty() {
            self.forget_durably(&removed);
        }
        removed.len()
    }

    /// UAV sessions held.
    pub fn session_count(&self) -> usize {
        self.sessions.held()
    }

    /// Records telemetry for a UAV with a session; false if the UE is unknown.
    pub fn store_telemetry(&self, ue_id: &str, t: Telemetry) -> bool {
        self.sessions
            .with_session(ue_id, |s| s.telemetry = Some(t))
            .is_some()
    }

    /// JSON views of every session, sorted by UE id.
    pub fn session_views(&self) -> Vec<SessionView> {
        self.sessions.views(&self.cells)
    }

    /// The sessions in UE id order from `offset`, at most `limit`, and how many there are:
    /// only the page's views are built.
    pub fn session_page(&self, offset: usize, limit: usize) -> (usize, Vec<SessionView>) {
        self.sessions.page(offset, limit, &self.cells)
    }

    /// One session's view, with its plan.
    pub fn session_view(&self, ue_id: &str) -> Option<SessionView> {
        self.sessions
            .with_session(ue_id, |s| s.view(true, &self.cells))
    }

    /// The connected nodes.
    pub fn nodes(&self) -> Vec<NodeInfo> {
        self.nodes.list()
    }

    /// Registers a node once its subscription is open ([`NodeRegistry::connected`]).
    pub fn node_connected(&self, info: NodeInfo) -> Result<(), NodeInfo> {
        self.nodes.connected(info, &self.metrics.connected_e2_nodes)
    }

    /// Forgets a node whose subscription ended.
    pub fn node_disconnected(&self, connection: u64) {
        self.nodes
            .disconnected(connection, &self.metrics.connected_e2_nodes)
    }

    /// Maps a batch of de-filtered measurements (`values`: `n_cells` per position), under one
    /// write lock.
    pub(crate) fn map_reports(&self, positions: &[crate::geometry::Position], values: &[f64]) {
        let n = self.scenario.cells.len();
        let mut added = 0;
        {
            let mut map = self.map.write().unwrap_or_else(|p| p.into_inner());
            match self.replica.as_ref().and_then(|r| r.map_sync()) {
                // Also kept for the other replicas.
                Some(s) => added = s.add_batch(&mut map, positions, values),
                None => {
                    for (p, v) in positions.iter().zip(values.chunks_exact(n)) {
                        added += map.add(p, v) as u64;
                    }
                }
            }
        }
        self.metrics.map_reports.inc_by(added);
        self.note_map();
    }

    /// Sets the map gauges.
    pub(crate) fn note_map(&self) {
        let map = self.map.read().unwrap_or_else(|p| p.into_inner());
        self.metrics.map_squares.set(map.squares() as i64);
        self.metrics.map_memory_bytes.set(map.memory_bytes() as i64);
    }

    /// The radio map as versioned JSON (what `state_dir` holds).
    pub fn map_json(&self) -> String {
        self.map.read().unwrap_or_else(|p| p.into_inner()).to_json()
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
