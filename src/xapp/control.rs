//! The control loop: RIC indication -> per-UAV session -> the shared observation -> policy ->
//! RIC control request, and the answers to those requests. Network-free: the E2 server feeds it
//! decoded messages and sends what it returns, so it is tested without sockets.
//!
//! Per UE report: the serving cell must be one the reporting node serves; the session is the
//! UE's (a UE without a flight plan is unknown and skipped, or handled by A3 per
//! `unplanned_ues`); the step index and position come from the plan at the report's collection
//! time (fresh telemetry overrides the position); the policy decides. All learned decisions of
//! one indication go through one batched tract call. A handover is commanded only to a cell the
//! serving node declared (served or neighbour), only when no command is in flight for the UE,
//! and never to the serving cell; the session's serving cell changes on acknowledgement (or when
//! a report from the target shows it done first).

use std::collections::HashMap;
use std::sync::atomic::{AtomicU32, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::{Duration, Instant};

use crate::e2::{self, Cgi, pb};
use crate::policy::ddqn::{QModel, QSession};
use crate::policy::observation::{self, Lookahead, N_ACTIONS, Observation};
use crate::policy::{self, CellId, Decision, Measurement, Policy, StepContext, a3::A3};
use crate::radio::{Channel, Position};
use crate::scenario::{HandoverParams, Scenario};
use crate::xapp::config::{UnplannedUes, XappConfig};
use crate::xapp::metrics::Metrics;
use crate::xapp::sessions::{Pending, PlanRecord, Telemetry, UavSession, plan_context};

/// SINR given to a cell a report does not measure, dB: below anything real, so no policy picks
/// it and the observation clamps it to its floor.
pub const NOT_MEASURED_DB: f64 = -200.0;

/// Why the xApp cannot start.
#[derive(Debug, thiserror::Error)]
pub enum XappError {
    /// The configuration is not usable.
    #[error(transparent)]
    Config(#[from] crate::xapp::config::ConfigError),
    /// The model is not usable.
    #[error(transparent)]
    Model(#[from] crate::policy::ddqn::ModelError),
    /// The policy cannot run online.
    #[error(transparent)]
    Policy(#[from] crate::policy::PolicyError),
    /// No model is shipped for this preset and none was given.
    #[error(
        "policy `{policy}` needs a model: none is shipped for preset `{preset}`; pass --model FILE (see `uav-handover train`)"
    )]
    NoModel {
        /// The policy.
        policy: String,
        /// The preset.
        preset: String,
    },
    /// A listener or server failed.
    #[error("{0}")]
    Io(String),
}

/// One connected E2 node, as the registry shows it.
#[derive(Debug, Clone, serde::Serialize)]
pub struct NodeInfo {
    /// Connection id (unique per xApp run).
    pub connection: u64,
    /// Global E2 node id, `PLMN-gNB`.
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
    /// The policy's name.
    pub policy: &'static str,
    /// The model, for `ddqn`/`dqn`.
    pub model: Option<Arc<QModel>>,
    /// The channel model, for policies that need a prediction along the plan.
    predictor: Option<Channel>,
    /// Sessions by UE id.
    sessions: Sessions,
    /// Connected nodes by connection id.
    nodes: Mutex<HashMap<u64, NodeInfo>>,
    /// Metrics.
    pub metrics: Metrics,
    /// Their registry.
    pub registry: prometheus_client::registry::Registry,
    /// Next RIC request instance id for control requests.
    next_instance: AtomicU32,
    /// NR CGI to scenario cell index.
    cgi_index: HashMap<Cgi, CellId>,
    /// NR CGI of every scenario cell, by index.
    cgi_list: Vec<Cgi>,
}

impl std::fmt::Debug for Shared {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Shared")
            .field("policy", &self.policy)
            .finish_non_exhaustive()
    }
}

/// Shards of the session map: enough that five to a few dozen node streams rarely meet.
const SESSION_SHARDS: usize = 64;

/// UAV sessions by UE id, sharded so that the streams of different nodes, each locking the
/// sessions of its own UEs one at a time, rarely wait for each other.
struct Sessions {
    shards: Box<[Mutex<HashMap<String, UavSession>>]>,
}

impl Sessions {
    fn new(n: usize) -> Self {
        Sessions {
            shards: (0..n).map(|_| Mutex::new(HashMap::new())).collect(),
        }
    }

    /// The locked shard holding `ue` (FNV-1a of the id).
    fn shard(&self, ue: &str) -> MutexGuard<'_, HashMap<String, UavSession>> {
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

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    // A panic while holding a lock is a bug; the data (counters, sessions) stays usable.
    m.lock().unwrap_or_else(|p| p.into_inner())
}

impl Shared {
    /// Builds the shared state. `model` is required for `ddqn`/`dqn`.
    pub fn new(
        config: XappConfig,
        scenario: Scenario,
        model: Option<QModel>,
    ) -> Result<Arc<Self>, XappError> {
        let problems = config.validate();
        if !problems.is_empty() {
            return Err(crate::xapp::config::ConfigError::Invalid(problems).into());
        }
        let policy: &'static str = crate::xapp::config::POLICIES
            .iter()
            .copied()
            .find(|p| *p == config.policy)
            .unwrap_or("a3");
        let learned = matches!(policy, "ddqn" | "dqn");
        let model = match (learned, model) {
            (true, Some(m)) => Some(Arc::new(m)),
            (true, None) => {
                return Err(XappError::NoModel {
                    policy: policy.into(),
                    preset: scenario.radio.preset.to_string(),
                });
            }
            (false, _) => None,
        };
        if let Some(m) = &model {
            let n = m.normalisation().n_cells;
            if n != scenario.cells.len() {
                return Err(crate::policy::PolicyError::BadContext {
                    policy,
                    message: format!(
                        "model trained for {n} cells, scenario has {}: pass --model trained \
                         for this scenario, or the --scenario the model was trained for",
                        scenario.cells.len()
                    ),
                }
                .into());
            }
        }
        let params = scenario.handover_params();
        let probe = if learned {
            None
        } else {
            Some(policy::build(policy, &params)?)
        };
        if probe.as_ref().is_some_and(|p| p.needs_future()) {
            return Err(crate::policy::PolicyError::NeedsFuture(policy).into());
        }
        let model_predicts = model
            .as_ref()
            .is_some_and(|m| m.normalisation().layout.needs_prediction());
        let predictor = (model_predicts || probe.as_ref().is_some_and(|p| p.needs_prediction()))
            .then(|| Channel::new(&scenario, scenario.seeds.world_seed));
        let cgi_index = (0..scenario.cells.len())
            .map(|i| (e2::cell_cgi(i), i))
            .collect();
        let (metrics, registry) = Metrics::new();
        Ok(Arc::new(Shared {
            params,
            config,
            policy,
            model,
            predictor,
            sessions: Sessions::new(SESSION_SHARDS),
            nodes: Mutex::new(HashMap::new()),
            metrics,
            registry,
            next_instance: AtomicU32::new(1),
            cgi_index,
            cgi_list: (0..scenario.cells.len()).map(e2::cell_cgi).collect(),
            scenario,
        }))
    }

    /// The scenario cell of `cgi` (a scan for small networks: cheaper than hashing).
    pub fn cell_of(&self, cgi: Cgi) -> Option<CellId> {
        if self.cgi_list.len() <= 32 {
            self.cgi_list.iter().position(|&c| c == cgi)
        } else {
            self.cgi_index.get(&cgi).copied()
        }
    }

    fn a3(&self) -> A3 {
        A3::new(
            self.params.a3_offset_db,
            self.params.margin_db,
            self.params.timer_steps(self.params.ttt_s),
        )
    }

    fn new_session(&self, ue_id: &str, plan: Option<Arc<PlanRecord>>) -> UavSession {
        let learned = self.model.is_some();
        let ctx = plan_context(
            plan.as_deref(),
            self.scenario.cells.len(),
            &self.params,
            self.predictor.as_ref(),
        );
        let mut fallback = self.a3();
        // Built from a validated name at start-up, so this cannot fail; fall back to A3 if it did.
        let mut policy: Option<Box<dyn Policy>> = if learned || plan.is_none() {
            None
        } else {
            policy::build(self.policy, &self.params).ok()
        };
        if let Some(p) = policy.as_mut() {
            if let Err(e) = p.reset(&ctx) {
                tracing::warn!(ue = ue_id, "policy refused the plan, using a3: {e}");
                policy = None;
            }
        }
        let _ = fallback.reset(&ctx);
        let ahead = self
            .model
            .as_ref()
            .and_then(|m| Lookahead::when_needed(&ctx.predicted_sinr_db, m.normalisation()));
        let mut s = UavSession::new(ue_id, plan, policy, fallback, ctx);
        s.ahead = ahead;
        s
    }

    /// Stores flight plans (A1-EI job results); a new plan for a known UE replaces its plan and
    /// resets its policy, keeping its serving cell and counters.
    pub fn store_plans(&self, plans: Vec<PlanRecord>) {
        for p in plans {
            let ue = p.ue_id.clone();
            let mut s = self.new_session(&ue, Some(Arc::new(p)));
            let mut sessions = self.sessions.shard(&ue);
            if let Some(old) = sessions.remove(&ue) {
                s.serving = old.serving;
                s.stats = old.stats;
                s.pending = old.pending;
                s.awaiting_ack = old.awaiting_ack;
                s.telemetry = old.telemetry;
            }
            sessions.insert(ue, s);
        }
        let (mut planned, mut active) = (0, 0);
        for shard in self.sessions.each() {
            planned += shard.values().filter(|s| s.plan.is_some()).count();
            active += shard.values().filter(|s| s.serving.is_some()).count();
        }
        self.metrics.flight_plans.set(planned as i64);
        self.metrics.active_uavs.set(active as i64);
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
    pub fn session_views(&self) -> Vec<crate::xapp::sessions::SessionView> {
        let mut v: Vec<_> = Vec::new();
        for shard in self.sessions.each() {
            v.extend(shard.values().map(|s| s.view(false)));
        }
        v.sort_by(|a, b| a.ue_id.cmp(&b.ue_id));
        v
    }

    /// One session's view, with its plan.
    pub fn session_view(&self, ue_id: &str) -> Option<crate::xapp::sessions::SessionView> {
        self.sessions.shard(ue_id).get(ue_id).map(|s| s.view(true))
    }

    /// The connected nodes.
    pub fn nodes(&self) -> Vec<NodeInfo> {
        let mut v: Vec<_> = lock(&self.nodes).values().cloned().collect();
        v.sort_by_key(|n| n.connection);
        v
    }

    /// Registers a node after a successful setup.
    pub fn node_connected(&self, info: NodeInfo) {
        let mut nodes = lock(&self.nodes);
        nodes.insert(info.connection, info);
        self.metrics.connected_e2_nodes.set(nodes.len() as i64);
    }

    /// Forgets a node whose stream ended. Its UAVs' sessions stay: they continue when the node
    /// (or another) reports them again.
    pub fn node_disconnected(&self, connection: u64) {
        let mut nodes = lock(&self.nodes);
        nodes.remove(&connection);
        self.metrics.connected_e2_nodes.set(nodes.len() as i64);
    }

    fn next_instance(&self) -> u32 {
        self.next_instance.fetch_add(1, Ordering::Relaxed)
    }
}

/// The per-stream side of the loop: one per connected node, owning its tract state and buffers.
pub struct NodeWorker {
    shared: Arc<Shared>,
    connection: u64,
    served: Vec<bool>,
    targets: Vec<bool>,
    session: Option<QSession>,
    features: Vec<f32>,
    q: Vec<f32>,
    row: Vec<f64>,
}

/// A learned decision awaiting its batched inference.
struct Queued {
    ue: usize,
    obs: Observation,
    fallback: Decision,
}

impl NodeWorker {
    /// A worker for the node on `connection` serving `served` with `neighbours`.
    pub fn new(
        shared: Arc<Shared>,
        connection: u64,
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
        let session = match &shared.model {
            Some(m) => Some(m.session()?),
            None => None,
        };
        Ok(NodeWorker {
            shared,
            connection,
            served: s,
            targets: t,
            session,
            features: Vec::new(),
            q: Vec::new(),
            row: vec![NOT_MEASURED_DB; n],
        })
    }

    /// Handles one indication; returns the control requests to send to this node.
    pub fn on_indication(&mut self, ind: &pb::RicIndication) -> Vec<pb::RicControlRequest> {
        let received = Instant::now();
        let sh = self.shared.clone();
        let m = &sh.metrics;
        m.indications_received.inc();
        if let Some(n) = lock(&sh.nodes).get_mut(&self.connection) {
            n.indications += 1;
        }
        let step_ns = (sh.params.step_s * 1e9).round() as i128;
        let report_ns = ind.collection_time_ms as i128 * 1_000_000;
        let mut decided: Vec<(usize, CellId, Decision)> = Vec::with_capacity(ind.ue_reports.len());
        let mut queued: Vec<Queued> = Vec::new();
        self.features.clear();
        // Counted locally and added once: thousands of UEs share one indication.
        let (mut n_decisions, mut n_outage, mut n_unknown) = (0u64, 0u64, 0u64);
        m.ue_reports_received.inc_by(ind.ue_reports.len() as u64);
        for (i, r) in ind.ue_reports.iter().enumerate() {
            let serving = match Cgi::from_pb(r.serving.as_ref(), "serving")
                .ok()
                .and_then(|c| sh.cell_of(c))
            {
                Some(c) if self.served[c] => c,
                Some(_) => {
                    Metrics::reason(&m.invalid_ue_reports, "serving-cell-not-served-by-node");
                    continue;
                }
                None => {
                    Metrics::reason(&m.invalid_ue_reports, "bad-serving-nr-cgi");
                    continue;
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
                continue;
            }
            let mut shard = sh.sessions.shard(&r.ue_id);
            let s = if sh.config.unplanned_ues == UnplannedUes::Ignore {
                match shard.get_mut(&r.ue_id) {
                    Some(s) => s,
                    None => {
                        n_unknown += 1;
                        continue;
                    }
                }
            } else {
                shard
                    .entry(r.ue_id.clone())
                    .or_insert_with(|| sh.new_session(&r.ue_id, None))
            };
            s.stats.reports += 1;
            if self.row[serving] < sh.params.sinr_threshold_db {
                n_outage += 1;
                s.stats.outage_reports += 1;
            }
            // The node says who serves the UE: a command whose target now serves is done.
            if s.serving != Some(serving) {
                if s.serving.is_none() {
                    m.active_uavs.inc();
                }
                if let Some(p) = s.pending.filter(|p| p.target == serving) {
                    s.awaiting_ack.push(p);
                    s.pending = None;
                }
                s.serving = Some(serving);
            }
            let timeout = Duration::from_millis(sh.config.control_timeout_ms);
            if let Some(p) = s.pending {
                if p.sent.elapsed() > timeout {
                    m.failed("xapp/timeout".into());
                    s.stats.commands_failed += 1;
                    s.pending = None;
                    // A late acknowledgement still means the handover happened: keep it matchable.
                    s.awaiting_ack.push(p);
                }
            }
            // Forget answers that will not come (e.g. the node dropped).
            s.awaiting_ack.retain(|p| p.sent.elapsed() < timeout * 10);
            // Step and position from the plan at the collection time.
            let located = s.plan.as_ref().and_then(|p| {
                let dt_ns = report_ns - p.t0_unix_ns;
                let k = (dt_ns as f64 / step_ns as f64).round();
                if k < 0.0 || k as usize >= s.ctx.plan.len() {
                    return None;
                }
                let k = k as usize;
                let on_grid = (dt_ns - k as i128 * step_ns).abs() < 1_000_000;
                let t_s = dt_ns as f64 * 1e-9;
                let (here, next) = if on_grid {
                    let here = s.ctx.plan[k];
                    (here, s.ctx.plan.get(k + 1).copied().unwrap_or(here))
                } else {
                    (
                        p.plan.position_at(t_s),
                        p.plan.position_at(t_s + sh.params.step_s),
                    )
                };
                Some((k, here, next))
            });
            let (step, mut here, next) =
                located.unwrap_or((0, Position::origin(), Position::origin()));
            if let Some(t) = s.telemetry {
                if (report_ns - t.unix_ns).abs()
                    <= sh.config.telemetry_max_age_ms as i128 * 1_000_000
                {
                    here = t.position;
                }
            }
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
            let d = if s.plan.is_none() {
                s.stats.fallbacks += 1;
                Metrics::reason(&m.fallback_decisions, "no-flight-plan");
                a3
            } else if located.is_none() {
                s.stats.fallbacks += 1;
                Metrics::reason(&m.fallback_decisions, "outside-plan");
                a3
            } else if let Some(p) = s.policy.as_mut() {
                p.decide(&meas, &sc)
            } else if let Some(q) = self.session.as_ref() {
                let obs =
                    observation::observe(&meas, &sc, q.model().normalisation(), s.ahead.as_ref());
                self.features.extend_from_slice(obs.state());
                queued.push(Queued {
                    ue: i,
                    obs,
                    fallback: a3,
                });
                continue;
            } else {
                a3
            };
            decided.push((i, serving, d));
        }
        m.ue_decisions.inc_by(n_decisions);
        m.outage_reports.inc_by(n_outage);
        m.unknown_ue_reports.inc_by(n_unknown);
        if !queued.is_empty() {
            let failed = self.infer(&queued, &mut decided);
            for &ue in &failed {
                let id = &ind.ue_reports[ue].ue_id;
                if let Some(s) = sh.sessions.shard(id).get_mut(id) {
                    s.stats.fallbacks += 1;
                }
            }
        }
        let mut controls = Vec::new();
        for (i, serving, d) in decided {
            let Decision::HandoverTo(target) = d else {
                continue;
            };
            let ue = &ind.ue_reports[i].ue_id;
            let mut shard = sh.sessions.shard(ue);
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
            s.pending = Some(Pending {
                target,
                instance,
                sent: Instant::now(),
            });
            controls.push(pb::RicControlRequest {
                ric_request_id: Some(pb::RicRequestId {
                    requestor_id: sh.config.requestor_id,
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
        m.handover_commands_sent.inc_by(controls.len() as u64);
        m.decision_latency_seconds
            .observe(received.elapsed().as_secs_f64());
        controls
    }

    /// One tract call for every queued learned decision; A3 decides for all of them if it fails
    /// (their report indices are returned).
    fn infer(
        &mut self,
        queued: &[Queued],
        decided: &mut Vec<(usize, CellId, Decision)>,
    ) -> Vec<usize> {
        let m = &self.shared.metrics;
        let mut failed = Vec::new();
        let Some(q) = self.session.as_mut() else {
            return failed;
        };
        let t = Instant::now();
        let result = q.q_values(&self.features, queued.len(), &mut self.q);
        m.inference_latency_seconds
            .observe(t.elapsed().as_secs_f64());
        for (j, item) in queued.iter().enumerate() {
            let serving = item.obs.candidates[0];
            let d = match &result {
                Ok(()) => observation::decision(
                    observation::argmax(&self.q[j * N_ACTIONS..(j + 1) * N_ACTIONS]),
                    &item.obs,
                ),
                Err(_) => {
                    Metrics::reason(&m.fallback_decisions, "inference-error");
                    failed.push(item.ue);
                    item.fallback
                }
            };
            decided.push((item.ue, serving, d));
        }
        if let Err(e) = result {
            tracing::warn!("inference failed for {} UEs, a3 decided: {e}", queued.len());
        }
        failed
    }

    /// Handles a control acknowledgement: the handover happened.
    pub fn on_control_ack(&mut self, ack: &pb::RicControlAcknowledge) {
        let sh = &self.shared;
        let instance = ack.ric_request_id.map(|r| r.instance_id);
        let mut shard = sh.sessions.shard(&ack.ue_id);
        let Some(s) = shard.get_mut(&ack.ue_id) else {
            Metrics::reason(&sh.metrics.protocol_errors, "ack-for-unknown-ue");
            return;
        };
        if let Some(p) = s.pending.filter(|p| Some(p.instance) == instance) {
            s.serving = Some(p.target);
            s.pending = None;
        } else if let Some(pos) = s
            .awaiting_ack
            .iter()
            .position(|p| Some(p.instance) == instance)
        {
            s.awaiting_ack.swap_remove(pos);
        } else {
            Metrics::reason(&sh.metrics.protocol_errors, "ack-for-unknown-control");
            return;
        }
        s.stats.handovers += 1;
        sh.metrics.handover_commands_acknowledged.inc();
    }

    /// Handles a control failure: counted by cause; the policy may decide again.
    pub fn on_control_failure(&mut self, f: &pb::RicControlFailure) {
        let sh = &self.shared;
        let instance = f.ric_request_id.map(|r| r.instance_id);
        let mut shard = sh.sessions.shard(&f.ue_id);
        let Some(s) = shard.get_mut(&f.ue_id) else {
            Metrics::reason(&sh.metrics.protocol_errors, "failure-for-unknown-ue");
            return;
        };
        if s.pending.is_some_and(|p| Some(p.instance) == instance) {
            s.pending = None;
        } else if let Some(pos) = s
            .awaiting_ack
            .iter()
            .position(|p| Some(p.instance) == instance)
        {
            // Already counted as timed out; the node's answer settles it.
            s.awaiting_ack.swap_remove(pos);
            return;
        } else {
            Metrics::reason(&sh.metrics.protocol_errors, "failure-for-unknown-control");
            return;
        }
        s.stats.commands_failed += 1;
        sh.metrics.failed(e2::cause_label(f.cause.as_ref()));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The value of one metric sample of `sh`.
    fn metric(sh: &Shared, name: &str) -> Option<f64> {
        crate::xapp::metrics::sample(&crate::xapp::metrics::render(&sh.registry), name)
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
        let body = format!(
            r#"{{"ue_id": "{ue}", "waypoints": [
                {{"x": 100, "y": 100, "z": 50, "time": "2026-12-13T21:00:00Z"}},
                {{"x": 900, "y": 100, "z": 50, "time": "2026-12-13T21:01:20Z"}}]}}"#
        );
        crate::xapp::sessions::parse_plans(body.as_bytes(), &Scenario::default_scenario(), "j")
            .unwrap()
            .remove(0)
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
    fn greedy_commands_a_handover_and_the_ack_moves_the_serving_cell() {
        let sh = shared("greedy");
        sh.store_plans(vec![plan("u1")]);
        let mut w = NodeWorker::new(sh.clone(), 1, &[0], &[1, 2, 3, 4]).unwrap();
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

    #[test]
    fn unknown_ues_are_counted_and_skipped() {
        let sh = shared("greedy");
        let mut w = NodeWorker::new(sh.clone(), 1, &[0], &[1]).unwrap();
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
        sh.store_plans(vec![plan("u1")]);
        // The node declares no neighbours: cell 1 is not a target.
        let mut w = NodeWorker::new(sh.clone(), 1, &[0], &[]).unwrap();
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
        sh.store_plans(vec![plan("u1")]);
        let mut w = NodeWorker::new(sh.clone(), 1, &[0], &[1]).unwrap();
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
        sh.store_plans(vec![plan("u1")]);
        let mut w = NodeWorker::new(sh.clone(), 1, &[0], &[1]).unwrap();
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
