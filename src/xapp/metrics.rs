//! The xApp's Prometheus metrics, named once here (prefix `uav_handover_`, Prometheus naming:
//! `_total` counters, `_seconds` histograms, base units). `docs/metrics.md` lists them for
//! operators.

use prometheus_client::encoding::EncodeLabelSet;
use prometheus_client::metrics::counter::Counter;
use prometheus_client::metrics::family::Family;
use prometheus_client::metrics::gauge::Gauge;
use prometheus_client::metrics::histogram::{Histogram, exponential_buckets};
use prometheus_client::registry::Registry;

use prometheus_client::encoding::{EncodeLabelValue, LabelSetEncoder};

use std::sync::Mutex;
use std::sync::atomic::AtomicU64;

use crate::cpu::Stage;
use crate::e2::{Cause, InvalidReport};
use crate::wire::label::label_values;
use crate::wire::metric_names as names;
use crate::xapp::journal::Event;

/// A `cause` label (`group/value`, [`Cause`]'s `Display`).
#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
pub struct CauseLabel {
    /// The cause.
    pub cause: Cause,
}

/// A `reason` label whose values are the closed set `R`.
#[derive(Clone, Copy, Debug, Hash, PartialEq, Eq)]
pub struct Reason<R> {
    /// The reason.
    pub reason: R,
}

impl<R: EncodeLabelValue + Copy> EncodeLabelSet for Reason<R> {
    fn encode(&self, encoder: &mut LabelSetEncoder) -> Result<(), std::fmt::Error> {
        [("reason", self.reason)].encode(encoder)
    }
}

label_values! {
    /// Why the A3 fallback decided instead of the configured policy.
    pub enum FallbackReason {
        /// The UE has no flight plan (`unplanned_ues = "a3"`).
        NoFlightPlan => "no-flight-plan",
        /// The report's time is outside the plan.
        OutsidePlan => "outside-plan",
        /// The policy refused the plan at reset.
        PlanRefused => "plan-refused",
        /// The batched inference call failed.
        InferenceError => "inference-error",
    }
}

label_values! {
    /// What became of a command's claim in Redis (several replicas).
    pub enum ClaimOutcome {
        /// Claimed: sent.
        Claimed => "claimed",
        /// Another replica's command for the UE stands: not sent.
        HeldElsewhere => "held-elsewhere",
        /// Redis did not answer: sent unclaimed.
        Unclaimed => "unclaimed",
    }
}

/// An `outcome` label of a command's claim.
#[derive(Clone, Copy, Debug, Hash, PartialEq, Eq)]
pub struct ClaimLabel {
    /// The outcome.
    pub outcome: ClaimOutcome,
}

impl Metrics {
    /// Counts `n` claims with `outcome`.
    pub fn claims(&self, outcome: ClaimOutcome, n: u64) {
        if n > 0 {
            self.command_claims
                .get_or_create(&ClaimLabel { outcome })
                .inc_by(n);
        }
    }
}

impl EncodeLabelSet for ClaimLabel {
    fn encode(&self, encoder: &mut LabelSetEncoder) -> Result<(), std::fmt::Error> {
        [("outcome", self.outcome)].encode(encoder)
    }
}

label_values! {
    /// What became of a UAV's session record in Redis (several replicas,
    /// [`crate::replica::sessions`]).
    pub enum SessionRecordOutcome {
        /// Written.
        Written => "written",
        /// Not written: the record standing counts as many reports or more.
        StoodNewer => "stood-newer",
        /// Not written: Redis names another holder of the reporting node.
        Fenced => "fenced",
        /// Not written: Redis did not answer.
        Unwritten => "unwritten",
        /// Read and taken up by this replica's session of the UE.
        TakenUp => "taken-up",
        /// Read and left: older than this replica's session (an earlier generation, or fewer
        /// reports).
        OlderThanHere => "older-than-here",
        /// Read and left: written under another plan of the UE (this session's records
        /// replace it).
        OtherPlan => "other-plan",
        /// Looked for and not found (the UE's first report anywhere, or expired).
        NoneFound => "none-found",
        /// Not read: Redis did not answer (the session goes on from what this replica holds).
        Unread => "unread",
        /// A report that the record just taken up already counts (its node's step sent again
        /// to the node's new subscriber): decided on, not counted again.
        CountedAlready => "counted-already",
    }
}

/// An `outcome` label of a session record.
#[derive(Clone, Copy, Debug, Hash, PartialEq, Eq)]
pub struct SessionRecordLabel {
    /// The outcome.
    pub outcome: SessionRecordOutcome,
}

impl Metrics {
    /// Counts `n` session records with `outcome`.
    pub fn session_records(&self, outcome: SessionRecordOutcome, n: u64) {
        if n > 0 {
            self.session_records
                .get_or_create(&SessionRecordLabel { outcome })
                .inc_by(n);
        }
    }
}

impl EncodeLabelSet for SessionRecordLabel {
    fn encode(&self, encoder: &mut LabelSetEncoder) -> Result<(), std::fmt::Error> {
        [("outcome", self.outcome)].encode(encoder)
    }
}

label_values! {
    /// Why a decided handover was not commanded.
    pub enum Suppressed {
        /// The target is the serving cell.
        TargetIsServing => "target-is-serving",
        /// An answer on another stream moved the UE while this one decided.
        ServingChanged => "serving-changed",
        /// The node declared no such target (served or neighbour).
        TargetNotDeclared => "target-not-declared",
        /// A command for the UE is in flight.
        Pending => "pending",
        /// Another replica's command for the UE is in flight (its claim in Redis).
        ClaimedElsewhere => "claimed-elsewhere",
    }
}

label_values! {
    /// E2 protocol errors and stray answers.
    pub enum ProtocolError {
        /// A message over `max_e2_message_bytes`, or a stream error of the codec.
        UndecodableMessage => "undecodable-message",
        /// An indication whose E2SM-KPM payload does not decode.
        UndecodableIndication => "undecodable-indication",
        /// An acknowledgement for a UE without a session.
        AckForUnknownUe => "ack-for-unknown-ue",
        /// A failure for a UE without a session.
        FailureForUnknownUe => "failure-for-unknown-ue",
        /// An acknowledgement naming no command of the UE.
        AckForUnknownControl => "ack-for-unknown-control",
        /// A failure naming no command of the UE.
        FailureForUnknownControl => "failure-for-unknown-control",
        /// An answer naming a command sent to another node.
        AnswerFromAnotherNode => "answer-from-another-node",
        /// A stream ended: its partial message would pass `e2_receive_buffer_bytes` (over
        /// RMR: a message other than an indication found no room and was dropped).
        ReceiveBudget => "receive-budget",
        /// A stream ended: its message stayed partial past `e2_message_deadline_ms`.
        MessageDeadline => "message-deadline",
    }
}

label_values! {
    /// Why a flight-plan post was refused.
    pub enum PlanRefused {
        /// 400: a field is invalid (including the duration and count limits).
        Invalid => "invalid",
        /// 507: `max_session_memory_bytes`.
        Memory => "memory",
        /// 507: `max_sessions`.
        Sessions => "sessions",
    }
}

label_values! {
    /// Why a connection or stream was refused or closed at a limit.
    pub enum ConnectionRefused {
        /// `max_http_connections`.
        MaxHttpConnections => "max-http-connections",
        /// `max_e2_streams`.
        MaxE2Streams => "max-e2-streams",
        /// `rmr_max_connections`.
        MaxRmrConnections => "max-rmr-connections",
        /// Closed: the client stopped reading.
        HttpWriteTimeout => "http-write-timeout",
        /// `max_http_connections_per_peer`: one address holds its share.
        MaxHttpConnectionsPerPeer => "max-http-connections-per-peer",
        /// The gRPC listener's cap (`GRPC_CONNECTIONS`).
        MaxGrpcConnections => "max-grpc-connections",
        /// Closed: a request body did not arrive within `http_body_read_timeout_ms`.
        HttpBodyTimeout => "http-body-timeout",
    }
}

label_values! {
    /// Why an indication was shed unread.
    pub enum Shed {
        /// Collected longer ago than `max_report_age_ms`.
        Stale => "stale",
        /// Received while the indications waiting to be decoded already hold
        /// `e2_receive_buffer_bytes` (the xApp is behind: more nodes send than it decodes).
        ReceiveBudget => "receive-budget",
    }
}

label_values! {
    /// Whether the radio map knew a map policy's next step.
    pub enum MapStep {
        /// It did.
        Mapped => "mapped",
        /// It did not.
        Unmapped => "unmapped",
    }
}

/// Every metric the xApp exports.
#[derive(Debug)]
pub struct Metrics {
    /// RIC control requests (handover commands) sent.
    pub handover_commands_sent: Counter,
    /// Handover commands acknowledged by the node (the handover happened).
    pub handover_commands_acknowledged: Counter,
    /// Commands sent before a restart whose execution the first report after it showed
    /// (counted in `handover_commands_acknowledged` too: their acknowledgement died with the
    /// process).
    pub handovers_confirmed_after_restart: Counter,
    /// Handover commands that failed, by cause (the node's cause, or `xapp/timeout`).
    pub handover_commands_failed: Family<CauseLabel, Counter>,
    /// UE reports whose serving-cell SINR is below the outage threshold.
    pub outage_reports: Counter,
    /// RIC indications received.
    pub indications_received: Counter,
    /// UE reports received (inside indications).
    pub ue_reports_received: Counter,
    /// UE reports decided on (one policy decision each).
    pub ue_decisions: Counter,
    /// Reports of UEs the xApp does not manage (no flight plan), skipped.
    pub unknown_ue_reports: Counter,
    /// UE reports that could not be used (bad NR CGI, cell not declared by the node), by reason.
    pub invalid_ue_reports: Family<Reason<InvalidReport>, Counter>,
    /// Decisions taken by the A3 fallback instead of the configured policy, by reason
    /// (`inference-error`, `no-flight-plan`, `outside-plan`).
    pub fallback_decisions: Family<Reason<FallbackReason>, Counter>,
    /// Handovers a policy decided but the xApp did not command, by reason
    /// (`pending`, `target-not-declared`, `target-is-serving`).
    pub handover_decisions_suppressed: Family<Reason<Suppressed>, Counter>,
    /// E2 protocol errors and stray answers, by reason. An undecodable or oversized indication
    /// ends that subscription only; stray answers (`ack-for-unknown-control`, ...) are just counted.
    pub protocol_errors: Family<Reason<ProtocolError>, Counter>,
    /// Indication received to the last control request it caused sent, seconds (one
    /// observation per indication).
    pub decision_latency_seconds: Histogram,
    /// One batched inference call, seconds.
    pub inference_latency_seconds: Histogram,
    /// UAV sessions (UEs with a flight plan that have reported).
    pub active_uavs: Gauge,
    /// E2 nodes the xApp holds an open E2T subscription to.
    pub connected_e2_nodes: Gauge,
    /// Flight plans held.
    pub flight_plans: Gauge,
    /// Memory the held flight plans take, bytes (bounded by `max_session_memory_bytes`).
    pub session_memory_bytes: Gauge,
    /// Flight-plan posts refused, by reason (`invalid`: 400, naming the field, including
    /// the duration and count limits; `memory`: 507, `max_session_memory_bytes`).
    pub plans_refused: Family<Reason<PlanRefused>, Counter>,
    /// Connections and streams refused at a limit, by reason (`max-http-connections`,
    /// `max-e2-streams`; `http-write-timeout`: closed, the client stopped reading).
    pub connections_refused: Family<Reason<ConnectionRefused>, Counter>,
    /// UAV sessions removed after `session_idle_expiry_s` idle with their plan over.
    pub sessions_expired: Counter,
    /// Log lines about peers not written (over the budget of 20 per 10 s).
    pub log_lines_suppressed: Counter,
    /// Indications shed unread, by reason (`stale`: older than `max_report_age_ms`).
    pub indications_shed: Family<Reason<Shed>, Counter>,
    /// Collection time of an indication decided on to its decisions, seconds (unpaced runs).
    pub report_age_seconds: Histogram,
    /// Squares the radio map holds.
    pub map_squares: Gauge,
    /// Memory the radio map's tables take, bytes.
    pub map_memory_bytes: Gauge,
    /// Writes to `state_dir` that failed.
    pub state_write_errors: Counter,
    /// 1 while the last write to `state_dir` succeeded, 0 after a failed one.
    pub state_durable: Gauge,
    /// UE reports mapped (de-filtered, at a known position).
    pub map_reports: Counter,
    /// Map-policy decisions, by whether the map knew the next step (`step`: `mapped`,
    /// `unmapped`).
    pub map_decisions: Family<StepLabel, Counter>,
    /// CPU time of the xApp's stages of the loop (`stage`: `decode`, `decide`,
    /// `control_encode`), seconds ([`crate::cpu`]); brought up to date at each scrape.
    pub cpu_seconds: Family<StageLabel, Counter<f64, AtomicU64>>,
    /// The process's CPU time, seconds (all threads, user and system).
    pub process_cpu_seconds: Counter<f64, AtomicU64>,
    /// E2 nodes whose lease this replica holds (with `redis_address`; 0 otherwise).
    pub replica_nodes_held: Gauge,
    /// Live replicas at the last lease round, this one included (with `redis_address`).
    pub replicas_live: Gauge,
    /// Round trips to Redis that failed (lease rounds, plan exchange).
    pub redis_errors: Counter,
    /// Leases given back that reached their deadline before their node's task let go (its
    /// last session records may have been fenced off; with `redis_address`).
    pub lease_give_backs_late: Counter,
    /// Flight plans taken from other replicas (posted to them over A1).
    pub plans_from_replicas: Counter,
    /// Radio map reports merged from other replicas' entries (with `redis_address`).
    pub map_reports_from_replicas: Counter,
    /// Commands claimed in Redis before they were sent, by outcome (with `redis_address`).
    pub command_claims: Family<ClaimLabel, Counter>,
    /// UAV session records written to and read from Redis, by outcome (with `redis_address`).
    pub session_records: Family<SessionRecordLabel, Counter>,
    /// The fleet's durable counters as Redis held them at this replica's last sync, every
    /// replica's counts added once (`counter`: the counter's registered name; with
    /// `redis_address`, [`crate::replica::counters`]): every replica exports the same values.
    pub fleet_counts: Family<FleetLabel, Gauge>,
    /// What the CPU counters had been brought to, ns (the xApp's stages, then the process).
    cpu_synced: Mutex<[u64; 4]>,
}

/// The `stage` label of [`Metrics::cpu_seconds`].
#[derive(Debug, Clone, PartialEq, Eq, Hash, EncodeLabelSet)]
pub struct StageLabel {
    /// The stage ([`Stage::label`]).
    pub stage: String,
}

/// The `counter` label of [`Metrics::fleet_counts`].
#[derive(Debug, Clone, PartialEq, Eq, Hash, EncodeLabelSet)]
pub struct FleetLabel {
    /// The durable counter's registered name (`handover_commands_sent`, ...).
    pub counter: String,
}

/// The `step` label of [`Metrics::map_decisions`].
#[derive(Debug, Clone, PartialEq, Eq, Hash, EncodeLabelSet)]
pub struct StepLabel {
    /// Whether the map knew the step.
    pub step: MapStep,
}

impl Metrics {
    /// Creates the metrics and registers them under `uav_handover_`.
    pub fn new() -> (Self, Registry) {
        Self::for_replica(None)
    }

    /// [`Metrics::new`], with `uav_handover_replica_info{replica="<id>"} 1` when the xApp is
    /// one of several replicas.
    pub fn for_replica(replica: Option<&str>) -> (Self, Registry) {
        // 10 us to ~2.5 s in 25 % steps: fine enough to read p50/p99 to within a bucket.
        let buckets = || exponential_buckets(1e-5, 1.25, 57);
        let m = Metrics {
            handover_commands_sent: Counter::default(),
            handover_commands_acknowledged: Counter::default(),
            handovers_confirmed_after_restart: Counter::default(),
            handover_commands_failed: Family::default(),
            outage_reports: Counter::default(),
            indications_received: Counter::default(),
            ue_reports_received: Counter::default(),
            ue_decisions: Counter::default(),
            unknown_ue_reports: Counter::default(),
            invalid_ue_reports: Family::default(),
            fallback_decisions: Family::default(),
            handover_decisions_suppressed: Family::default(),
            protocol_errors: Family::default(),
            decision_latency_seconds: Histogram::new(buckets()),
            inference_latency_seconds: Histogram::new(buckets()),
            active_uavs: Gauge::default(),
            connected_e2_nodes: Gauge::default(),
            flight_plans: Gauge::default(),
            session_memory_bytes: Gauge::default(),
            plans_refused: Family::default(),
            connections_refused: Family::default(),
            sessions_expired: Counter::default(),
            log_lines_suppressed: Counter::default(),
            indications_shed: Family::default(),
            report_age_seconds: Histogram::new(buckets()),
            map_squares: Gauge::default(),
            map_memory_bytes: Gauge::default(),
            state_write_errors: Counter::default(),
            state_durable: Gauge::default(),
            map_reports: Counter::default(),
            map_decisions: Family::default(),
            cpu_seconds: Family::default(),
            process_cpu_seconds: Counter::default(),
            replica_nodes_held: Gauge::default(),
            fleet_counts: Family::default(),
            replicas_live: Gauge::default(),
            redis_errors: Counter::default(),
            lease_give_backs_late: Counter::default(),
            plans_from_replicas: Counter::default(),
            map_reports_from_replicas: Counter::default(),
            command_claims: Family::default(),
            session_records: Family::default(),
            cpu_synced: Mutex::new([0; 4]),
        };
        // Every stage exported from the start, at zero.
        for st in Stage::ALL.into_iter().filter(|s| s.is_xapp()) {
            let _ = m.cpu_seconds.get_or_create(&StageLabel {
                stage: st.label().to_string(),
            });
        }
        let mut r = Registry::with_prefix(names::PREFIX);
        r.register(
            names::HANDOVER_COMMANDS_SENT,
            "RIC control requests (handover commands) sent",
            m.handover_commands_sent.clone(),
        );
        r.register(
            names::HANDOVER_COMMANDS_ACKNOWLEDGED,
            "Handover commands acknowledged by the E2 node",
            m.handover_commands_acknowledged.clone(),
        );
        r.register(
            names::HANDOVERS_CONFIRMED_AFTER_RESTART,
            "Handover commands sent before a restart that the first report after it showed \
             executed (also counted acknowledged)",
            m.handovers_confirmed_after_restart.clone(),
        );
        r.register(
            names::HANDOVER_COMMANDS_FAILED,
            "Handover commands that failed, by cause",
            m.handover_commands_failed.clone(),
        );
        r.register(
            names::OUTAGE_REPORTS,
            "UE reports with the serving cell's SINR below the outage threshold",
            m.outage_reports.clone(),
        );
        r.register(
            names::INDICATIONS_RECEIVED,
            "RIC indications received",
            m.indications_received.clone(),
        );
        r.register(
            names::UE_REPORTS_RECEIVED,
            "UE reports received in RIC indications",
            m.ue_reports_received.clone(),
        );
        r.register(
            names::UE_DECISIONS,
            "UE reports decided on by a policy",
            m.ue_decisions.clone(),
        );
        r.register(
            names::UNKNOWN_UE_REPORTS,
            "Reports of UEs without a flight plan, skipped",
            m.unknown_ue_reports.clone(),
        );
        r.register(
            names::INVALID_UE_REPORTS,
            "UE reports that could not be used, by reason",
            m.invalid_ue_reports.clone(),
        );
        r.register(
            names::FALLBACK_DECISIONS,
            "Decisions taken by the A3 fallback, by reason",
            m.fallback_decisions.clone(),
        );
        r.register(
            names::HANDOVER_DECISIONS_SUPPRESSED,
            "Handovers decided but not commanded, by reason",
            m.handover_decisions_suppressed.clone(),
        );
        r.register(
            names::PROTOCOL_ERRORS,
            "E2 protocol errors and stray answers, by reason",
            m.protocol_errors.clone(),
        );
        r.register_with_unit(
            names::DECISION_LATENCY,
            "RIC indication received to its last control request sent",
            prometheus_client::registry::Unit::Seconds,
            m.decision_latency_seconds.clone(),
        );
        r.register_with_unit(
            names::INFERENCE_LATENCY,
            "One batched inference call",
            prometheus_client::registry::Unit::Seconds,
            m.inference_latency_seconds.clone(),
        );
        r.register(names::ACTIVE_UAVS, "UAV sessions", m.active_uavs.clone());
        r.register(
            names::CONNECTED_E2_NODES,
            "E2 nodes with an open E2T subscription",
            m.connected_e2_nodes.clone(),
        );
        r.register(
            names::FLIGHT_PLANS,
            "Flight plans held",
            m.flight_plans.clone(),
        );
        r.register(
            names::SESSION_MEMORY_BYTES,
            "Memory the sessions and their flight plans take, bytes",
            m.session_memory_bytes.clone(),
        );
        r.register(
            names::PLANS_REFUSED,
            "Flight-plan posts refused, by reason",
            m.plans_refused.clone(),
        );
        r.register(
            names::CONNECTIONS_REFUSED,
            "Connections and streams refused at a limit, by reason",
            m.connections_refused.clone(),
        );
        r.register(
            names::SESSIONS_EXPIRED,
            "UAV sessions removed after their idle expiry",
            m.sessions_expired.clone(),
        );
        r.register(
            names::LOG_LINES_SUPPRESSED,
            "Log lines about peers not written, over the log budget",
            m.log_lines_suppressed.clone(),
        );
        r.register(
            names::INDICATIONS_SHED,
            "RIC indications shed unread, by reason",
            m.indications_shed.clone(),
        );
        r.register_with_unit(
            names::REPORT_AGE,
            "KPM collection time of an indication decided on to its decisions",
            prometheus_client::registry::Unit::Seconds,
            m.report_age_seconds.clone(),
        );
        r.register(
            names::MAP_SQUARES,
            "Squares the radio map holds",
            m.map_squares.clone(),
        );
        r.register(
            names::MAP_MEMORY_BYTES,
            "Memory the radio map's tables take, bytes",
            m.map_memory_bytes.clone(),
        );
        r.register(
            names::STATE_WRITE_ERRORS,
            "Writes to state_dir that failed",
            m.state_write_errors.clone(),
        );
        r.register(
            names::STATE_DURABLE,
            "1 while the last write to state_dir succeeded, 0 after a failed one",
            m.state_durable.clone(),
        );
        r.register(
            names::MAP_REPORTS,
            "UE reports mapped into the radio map",
            m.map_reports.clone(),
        );
        r.register(
            names::MAP_DECISIONS,
            "Map-policy decisions, by whether the map knew the next step",
            m.map_decisions.clone(),
        );
        r.register(
            names::CPU_SECONDS,
            "CPU time of the xApp's stages of the control loop, seconds, by stage",
            m.cpu_seconds.clone(),
        );
        r.register(
            names::PROCESS_CPU_SECONDS,
            "CPU time of the whole process (user and system), seconds",
            m.process_cpu_seconds.clone(),
        );
        r.register(
            names::REPLICA_NODES_HELD,
            "E2 nodes whose lease this replica holds",
            m.replica_nodes_held.clone(),
        );
        r.register(
            names::REPLICAS_LIVE,
            "Live replicas at the last lease round, this one included",
            m.replicas_live.clone(),
        );
        r.register(
            names::REDIS_ERRORS,
            "Round trips to Redis that failed",
            m.redis_errors.clone(),
        );
        r.register(
            names::LEASE_GIVE_BACKS_LATE,
            "Leases given back that reached their deadline before their node was let go",
            m.lease_give_backs_late.clone(),
        );
        r.register(
            names::PLANS_FROM_REPLICAS,
            "Flight plans taken from other replicas",
            m.plans_from_replicas.clone(),
        );
        r.register(
            names::MAP_REPORTS_FROM_REPLICAS,
            "Radio map reports merged from other replicas",
            m.map_reports_from_replicas.clone(),
        );
        r.register(
            names::COMMAND_CLAIMS,
            "Handover commands claimed in Redis before they were sent, by outcome",
            m.command_claims.clone(),
        );
        r.register(
            names::SESSION_RECORDS,
            "UAV session records written to and read from Redis, by outcome",
            m.session_records.clone(),
        );
        r.register(
            names::FLEET_COUNTS,
            "The fleet's durable counters in Redis, every replica's counts added once, as of \
             this replica's last sync (the same on every replica)",
            m.fleet_counts.clone(),
        );
        if let Some(id) = replica {
            r.register(
                names::REPLICA,
                "This replica's id among the xApp's replicas",
                prometheus_client::metrics::info::Info::new(vec![(
                    "replica".to_string(),
                    id.to_string(),
                )]),
            );
        }
        (m, r)
    }

    /// Brings the CPU counters up to date with [`crate::cpu`]'s (called before each scrape).
    pub fn sync_cpu(&self) {
        let stages = crate::cpu::stage_ns();
        let xapp: Vec<Stage> = Stage::ALL.into_iter().filter(|s| s.is_xapp()).collect();
        let mut synced = self
            .cpu_synced
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        for (i, st) in xapp.iter().enumerate() {
            let now = stages[*st as usize];
            let delta = now.saturating_sub(synced[i]);
            synced[i] = now;
            self.cpu_seconds
                .get_or_create(&StageLabel {
                    stage: st.label().to_string(),
                })
                .inc_by(delta as f64 / 1e9);
        }
        let now = crate::cpu::process_ns();
        let delta = now.saturating_sub(synced[3]);
        synced[3] = now;
        self.process_cpu_seconds.inc_by(delta as f64 / 1e9);
    }

    /// The unlabelled counters the durable state keeps across restarts, by registered name.
    fn durable(&self) -> [(&'static str, &Counter); 9] {
        [
            (
                names::HANDOVERS_CONFIRMED_AFTER_RESTART,
                &self.handovers_confirmed_after_restart,
            ),
            (names::HANDOVER_COMMANDS_SENT, &self.handover_commands_sent),
            (
                names::HANDOVER_COMMANDS_ACKNOWLEDGED,
                &self.handover_commands_acknowledged,
            ),
            (names::OUTAGE_REPORTS, &self.outage_reports),
            (names::INDICATIONS_RECEIVED, &self.indications_received),
            (names::UE_REPORTS_RECEIVED, &self.ue_reports_received),
            (names::UE_DECISIONS, &self.ue_decisions),
            (names::UNKNOWN_UE_REPORTS, &self.unknown_ue_reports),
            (names::SESSIONS_EXPIRED, &self.sessions_expired),
        ]
    }

    /// The durable counters' values now (labelled families start again from zero after a
    /// restart, which Prometheus reads as a counter reset).
    pub fn durable_counters(&self) -> Vec<(&'static str, u64)> {
        self.durable().iter().map(|(n, c)| (*n, c.get())).collect()
    }

    /// The durable counter registered as `name`, if it is one.
    pub fn durable_counter(&self, name: &str) -> Option<&Counter> {
        self.durable()
            .into_iter()
            .find(|(n, _)| *n == name)
            .map(|(_, c)| c)
    }

    /// Sets the fleet's counters to `totals` (by registered name), as read from Redis.
    pub fn set_fleet_counts(&self, totals: &[(String, u64)]) {
        for (name, v) in totals {
            self.fleet_counts
                .get_or_create(&FleetLabel {
                    counter: name.clone(),
                })
                .set(i64::try_from(*v).unwrap_or(i64::MAX));
        }
    }

    /// Counts one failed command.
    pub fn failed(&self, cause: Cause) {
        self.handover_commands_failed
            .get_or_create(&CauseLabel { cause })
            .inc();
    }

    /// Counts one event of a labelled family.
    pub fn reason<R: Copy + std::hash::Hash + Eq + EncodeLabelValue>(
        family: &Family<Reason<R>, Counter>,
        reason: R,
    ) {
        family.get_or_create(&Reason { reason }).inc();
    }

    /// Counts journalled `event` in the command counters: live (with the failure's `cause`)
    /// and, at restore, for the records a snapshot does not hold (`cause` `None`: failures by
    /// cause are not durable).
    pub fn record(&self, event: &Event, cause: Option<Cause>) {
        match *event {
            Event::Sent { .. } => {
                self.handover_commands_sent.inc();
            }
            Event::Acked { confirmed, .. } => {
                self.handover_commands_acknowledged.inc();
                if confirmed {
                    self.handovers_confirmed_after_restart.inc();
                }
            }
            Event::Failed { .. } | Event::TimedOut { .. } => {
                if let Some(c) = cause {
                    self.failed(c);
                }
            }
            Event::Serving { .. } | Event::Started => {}
        }
    }
}

/// Renders `registry` in the Prometheus text format (with `# EOF`, which Prometheus accepts).
pub fn render(registry: &Registry) -> String {
    let mut s = String::new();
    // Writing into a String cannot fail.
    let _ = prometheus_client::encoding::text::encode(&mut s, registry);
    s
}

/// Renders `registry` in the Prometheus text format 0.0.4 (`text/plain; version=0.0.4`), what
/// `promtool check metrics` and older scrapers read: the OpenMetrics text with counter families
/// named with their `_total` suffix and without the `# UNIT` and `# EOF` lines.
pub fn render_prometheus(registry: &Registry) -> String {
    let om = render(registry);
    let counters: std::collections::HashSet<&str> = om
        .lines()
        .filter_map(|l| l.strip_prefix("# TYPE "))
        .filter_map(|l| l.strip_suffix(" counter"))
        .collect();
    let mut out = String::with_capacity(om.len());
    for line in om.lines() {
        if line.starts_with("# UNIT ") || line == "# EOF" {
            continue;
        }
        let renamed = ["# HELP ", "# TYPE "].iter().find_map(|p| {
            let rest = line.strip_prefix(p)?;
            let (name, tail) = rest.split_once(' ')?;
            counters
                .contains(name)
                .then(|| format!("{p}{name}_total {tail}"))
        });
        out.push_str(renamed.as_deref().unwrap_or(line));
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wire::prometheus::{histogram_quantile, sample};

    #[test]
    fn every_exported_name_is_the_registered_name_with_prefix_and_suffix() {
        let (m, r) = Metrics::for_replica(Some("r1"));
        m.failed(Cause::TIMEOUT);
        // Labelled families appear once they have a series: give each one.
        Metrics::reason(&m.fallback_decisions, FallbackReason::OutsidePlan);
        Metrics::reason(&m.invalid_ue_reports, InvalidReport::BadServingNrCgi);
        Metrics::reason(&m.handover_decisions_suppressed, Suppressed::Pending);
        Metrics::reason(&m.protocol_errors, ProtocolError::UndecodableIndication);
        Metrics::reason(&m.plans_refused, PlanRefused::Memory);
        Metrics::reason(&m.connections_refused, ConnectionRefused::MaxE2Streams);
        Metrics::reason(&m.indications_shed, Shed::Stale);
        m.claims(ClaimOutcome::Claimed, 1);
        m.session_records(SessionRecordOutcome::Written, 1);
        m.set_fleet_counts(&[("ue_decisions".to_string(), 1)]);
        m.map_decisions
            .get_or_create(&StepLabel {
                step: MapStep::Mapped,
            })
            .inc();
        m.decision_latency_seconds.observe(0.001);
        let t = render(&r);
        for (registered, exported, suffix) in names::EXPORTED {
            assert_eq!(*exported, format!("{}_{registered}{suffix}", names::PREFIX));
            // Every family has its TYPE line, with or without samples yet.
            let family = if suffix == &"_total" || suffix == &"_info" {
                format!("{}_{registered}", names::PREFIX)
            } else {
                exported.to_string()
            };
            assert!(
                t.contains(&format!("# TYPE {family} ")),
                "{exported} not in the exposition"
            );
        }
        let docs = include_str!("../../docs/metrics.md");
        for (registered, _, suffix) in names::EXPORTED {
            let row = format!("| `{registered}{suffix}` |");
            assert!(docs.contains(&row), "{row} is not in docs/metrics.md");
        }
    }

    #[test]
    fn exposition_uses_the_prefix_and_prometheus_suffixes() {
        let (m, r) = Metrics::new();
        m.handover_commands_sent.inc();
        m.failed(Cause::new(
            crate::e2::CauseGroup::RicRequest,
            crate::e2::CauseValue::UnknownUe,
        ));
        m.decision_latency_seconds.observe(0.002);
        let t = render(&r);
        assert_eq!(
            sample(&t, "uav_handover_handover_commands_sent_total"),
            Some(1.0)
        );
        assert_eq!(
            sample(
                &t,
                "uav_handover_handover_commands_failed_total{cause=\"ric-request/unknown-ue\"}"
            ),
            Some(1.0)
        );
        assert!(
            t.contains("uav_handover_decision_latency_seconds_bucket"),
            "{t}"
        );
        assert_eq!(sample(&t, "uav_handover_connected_e2_nodes"), Some(0.0));
        let p = render_prometheus(&r);
        assert!(
            p.contains("# TYPE uav_handover_handover_commands_sent_total counter"),
            "{p}"
        );
        assert!(!p.contains("# EOF") && !p.contains("# UNIT"));
        assert_eq!(
            sample(&p, "uav_handover_handover_commands_sent_total"),
            Some(1.0)
        );
    }

    #[test]
    fn histogram_quantiles_interpolate_within_a_bucket() {
        let (m, r) = Metrics::new();
        for i in 0..1000 {
            m.decision_latency_seconds.observe(1e-3 + 1e-6 * i as f64);
        }
        let t = render(&r);
        let p50 = histogram_quantile(&t, names::DECISION_LATENCY_SECONDS, 0.5).unwrap();
        assert!((p50 - 1.5e-3).abs() < 0.4e-3, "{p50}");
        let p99 = histogram_quantile(&t, names::DECISION_LATENCY_SECONDS, 0.99).unwrap();
        assert!(p99 >= p50 && p99 < 2.6e-3, "{p99}");
    }
}
