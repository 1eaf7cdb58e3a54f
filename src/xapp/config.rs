//! The xApp's configuration: each key beside its default and the reason for it.
//!
//! Layers, later wins: the defaults below, `--config FILE` (TOML), the `controls` object of the
//! O-RAN SC descriptor configuration named by `CONFIG_FILE` (JSON, as the platform mounts it),
//! environment variables `UAV_HANDOVER_<KEY>` (e.g. `UAV_HANDOVER_POLICY=a3`), then command-line
//! flags. Every problem is reported at once, each naming its key.

use std::net::SocketAddr;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::policy::PolicyKind;
use crate::scenario::Preset;

/// What to do with reports of UEs that have no flight plan.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum UnplannedUes {
    /// Count them as unknown UEs and skip them: not UAVs this xApp manages (the node's own
    /// mobility handles them).
    Ignore,
    /// Manage them with A3, counting each decision as a fallback (`no-flight-plan`).
    A3,
}

/// How the xApp's KPM subscription asks each node to report its UEs
/// ([`crate::e2::sm::MeasurementLayout`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum KpmReportForm {
    /// One measurement per cell and quantity in the subscription; each UE's records in that
    /// order, without names (KPM v03.00 §8.2.1.4.1): ~123 B a UE of 5 cells.
    SubscriptionOrder,
    /// The four base names; each UE names its measurements (`<name>:<cgi>`): ~534 B a UE.
    /// For E2 nodes that report only that way (the xApp reads both forms either way).
    Named,
}

/// Which Near-RT RIC the xApp reaches its E2 nodes through.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Ric {
    /// SD-RAN: onos-e2t's northbound gRPC API (`e2t_address`) and onos-topo.
    E2t,
    /// O-RAN SC: e2term over RMR (E2AP), the subscription manager's and the E2 manager's
    /// REST APIs (`oran_sc_submgr`, `oran_sc_e2mgr`, `rmr_*`).
    OranSc,
}

/// The `policy` value that serves the preset's default.
pub const AUTO_POLICY: &str = "auto";

/// The xApp's settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct XappConfig {
    /// Scenario TOML (network, radio, thresholds). Unset: the embedded `config/default.toml`,
    /// the network the shipped models were trained for.
    pub scenario: Option<PathBuf>,
    /// Channel preset override; unset: the scenario's.
    pub preset: Option<Preset>,
    /// Handover policy: `auto` (default) serves the preset's best measured policy
    /// ([`PolicyKind::default_for`]: `planner` for `paper`, `map-ddqn` for `3gpp-umi`,
    /// `map-planner` for `3gpp-uma`), or one of the online policies by name.
    pub policy: String,
    /// ONNX model for `ddqn`/`dqn`. Unset: for `ddqn`, the global DDQN shipped for the preset,
    /// embedded in the binary, so the container needs no volume; `dqn` needs a file (only the
    /// DDQN is embedded, so `dqn` never serves DDQN weights).
    pub model: Option<PathBuf>,
    /// gRPC listen address: the standard health service (`grpc.health.v1.Health`, for gRPC
    /// probes and `grpcurl`) and server reflection. The xApp serves no E2 here: it is a client of
    /// E2T (`e2t_address`). 50051: gRPC's customary port (no RIC convention for an xApp's own
    /// gRPC; 5150 is onos-e2t's, which the emulator plays on loopback). Port 0 picks a free port.
    pub grpc_listen: String,
    /// HTTP listen address (A1-EI, REST, health, metrics). 8080 is the O-RAN SC xApp HTTP port.
    pub http_listen: String,
    /// KPM report period asked of each node, ms. 100 ms: the simulator's step and the paper's.
    pub report_period_ms: u32,
    /// A handover command not acknowledged within this time is counted failed (`timeout`) and
    /// may be decided again. 2 s: well above an Xn handover's execution time (tens of ms).
    pub control_timeout_ms: u64,
    /// Largest accepted A1-EI job result, bytes; larger answers 413. 1 MiB holds a plan of
    /// ~10,000 waypoints.
    pub max_plan_bytes: usize,
    /// Reports of UEs without a flight plan. `ignore` (default): not UAVs of ours.
    pub unplanned_ues: UnplannedUes,
    /// How the KPM subscription asks nodes to report: `subscription-order` (default: no names
    /// per UE) or `named`.
    pub kpm_report_form: KpmReportForm,
    /// Telemetry older than this is ignored in favour of the plan, ms. 1 s: ten report periods.
    pub telemetry_max_age_ms: u64,
    /// Longest accepted flight plan, seconds; longer answers 400. A plan is held sampled at
    /// every report period (24 B per sample, 74 B with a prediction along it for 5 cells), so
    /// its duration bounds its memory: 2 h is 72,000 samples, at most ~5.3 MB. 2 h: above a
    /// multirotor's endurance (20-60 min); longer missions file several plans.
    pub max_plan_duration_s: f64,
    /// Most plans in one A1-EI job result; more answers 400. 1000: a fleet's plans in a few
    /// posts; the emulator posts 100 at a time.
    pub max_plans_per_request: usize,
    /// Memory all UAV sessions may take, bytes: each session's own state (policy, filters,
    /// command state: [`session_overhead_bytes`], measured by `tests/memory.rs`) plus its held
    /// plan (samples and waypoints), counted as sessions come and go; a post that would
    /// exceed it answers 507 and stores nothing, an unplanned UE beyond it is skipped. 320 MiB:
    /// the share of `memory_limit_bytes` the budget ([`XappConfig::memory_budget`]) leaves
    /// sessions with a full radio map and `state_dir`; 13 M plan samples without a prediction
    /// (10,000 UAVs of 2-minute plans).
    pub max_session_memory_bytes: u64,
    /// Largest E2T message the xApp decodes, bytes; larger ends that subscription's stream
    /// (counted as a protocol error). An indication of 500 UEs with 5 cells each is 267 kB
    /// (the emulator's default batch); 1 MiB holds ~1,900 such UEs and bounds one decode's
    /// memory at ~130 MiB even for a hostile message (it was 4 MiB: 488 MB peak for one).
    pub max_e2_message_bytes: usize,
    /// Most bytes of E2T messages not yet complete, over every subscription together; a
    /// stream whose next bytes would pass it is ended (counted, `receive-budget`) and
    /// subscribed again after a backoff. 32 MiB: 32 messages at `max_e2_message_bytes` in
    /// flight at once (a node sends one indication per report period), where 256 streams x
    /// 4 MiB each held 1 GiB.
    pub e2_receive_buffer_bytes: usize,
    /// Longest an E2T message may take to arrive once its first byte has, ms; a stream whose
    /// message is still partial then is ended (counted, `message-deadline`). 10 s: a 1 MiB
    /// message at under 1 Mbit/s.
    pub e2_message_deadline_ms: u64,
    /// Memory the APER decoding of indications may take at once, bytes, over every node:
    /// each decode reserves its message's size times [`DECODE_AMPLIFICATION`] (the worst
    /// measured, a hostile message of label-less measurements, with a margin) before it
    /// starts; messages over 512 KiB are decoded off the async workers. 160 MiB: one decode
    /// of a `max_e2_message_bytes`
    /// message, or three of the emulator's 267 kB.
    pub e2_decode_memory_bytes: usize,
    /// Largest onos-topo `List` answer read, bytes (tonic's own default is 4 MiB; a city's
    /// topology with its neighbour lists can be larger): 8 MiB, counted three times in the
    /// budget (the message, its decoded objects, the topology built from them).
    pub max_topology_bytes: usize,
    /// How often onos-topo is listed again, ms: a node that joins is subscribed, one that
    /// leaves let go, one whose cells changed subscribed again with them. 30 s: a node's
    /// start-up is tens of seconds; a listing costs the topology service one `List`.
    pub topology_refresh_ms: u64,
    /// The memory the xApp may use, bytes: its pod's (or cgroup's) limit. The configured
    /// budgets must add up to at most 90 % of it ([`XappConfig::memory_budget`]); start-up
    /// names the keys when they do not. 1 GiB: `deploy/`'s limit.
    pub memory_limit_bytes: u64,
    /// Longest a request body may take to arrive, ms; a client still sending then is
    /// answered 408 and its connection closed, so slow senders cannot hold the connection
    /// slots (with `http_header_read_timeout_ms` for the headers). 10 s: 1 MiB at 1 Mbit/s.
    pub http_body_read_timeout_ms: u64,
    /// Most E2 nodes the xApp subscribes to (one E2T subscription stream each); nodes beyond it
    /// are not subscribed and are counted. 256: a Near-RT RIC's E2 nodes behind one xApp (tens
    /// to a few hundred gNB-DU/CU).
    pub max_e2_streams: usize,
    /// gRPC (HTTP/2) keepalive ping interval toward E2T and topo and on the gRPC listener,
    /// seconds; a peer that does not
    /// answer within 10 s more is dropped, and the OS probes idle TCP connections as often. 30 s:
    /// a node lost without FIN is noticed within a minute, not never.
    pub e2_keepalive_s: u64,
    /// Most UAV sessions held; a plan for a new UE beyond it answers 507, an unplanned UE's
    /// reports are skipped (`session-limit`). 100,000: ten times the load benchmark's fleet.
    pub max_sessions: usize,
    /// Most sessions without a plan (`unplanned_ues = "a3"`), within `max_sessions`: their
    /// room is reserved, so that UEs reporting without a plan (or a node inventing them)
    /// never keep a planned UAV's plan out; beyond it such UEs are skipped
    /// (`session-limit`). 10,000: a tenth of `max_sessions`.
    pub max_unplanned_sessions: usize,
    /// A session with no report and no plan update for this long, whose plan (if any) has ended,
    /// is removed, seconds. 3600: an hour after a flight, its UAV is gone.
    pub session_idle_expiry_s: u64,
    /// Longest wait for a request's headers on the HTTP side, ms; a connection that has not
    /// sent them by then is closed. 10 s: a slow client, not a slowloris.
    pub http_header_read_timeout_ms: u64,
    /// Longest a response may stay unwritten because the client stops reading, ms; the
    /// connection is then closed (counted, `http-write-timeout`), so clients that never read
    /// cannot hold the connection slots. 10 s: a slow link, not a stalled reader.
    pub http_write_timeout_ms: u64,
    /// Oldest indication the xApp still decides on, ms, by its KPM collection time (E2SM-KPM
    /// §8.3.12, an NTP timestamp: the node's and the xApp's clocks must be NTP-synchronised);
    /// an older one is shed unread (counted, `indications_shed_total`) so that an xApp that fell
    /// behind catches up on fresh reports instead of working through a backlog. 1000 ms: the
    /// near-RT RIC's control-loop bound (O-RAN WG3: 10 ms to 1 s); at 10 m/s a UAV has moved
    /// 10 m by then, where the SINR has decorrelated (8 dB rms per metre under 3gpp-umi). 0: off.
    /// Not applied when the emulator paces the run (`--speed max`: simulated time). At most 1 h.
    pub max_report_age_ms: u64,
    /// Most HTTP connections open at once; more are closed on accept (counted). 1024.
    pub max_http_connections: usize,
    /// Most HTTP connections one peer address may hold; more from it are closed on accept
    /// (counted, `max-http-connections-per-peer`), so one slow client cannot take every slot
    /// from the probes. 256: a quarter of `max_http_connections`.
    pub max_http_connections_per_peer: usize,
    /// The xApp's TLS certificate chain (PEM) for its gRPC and HTTP listeners; with
    /// `tls_key_file`. Unset:
    /// plaintext, for a loopback demo; `deploy/` mounts one from a Secret.
    pub tls_cert_file: Option<PathBuf>,
    /// The private key (PEM) of `tls_cert_file`.
    pub tls_key_file: Option<PathBuf>,
    /// CA certificate (PEM) the gRPC listener's clients (health probes, `grpcurl`) must present
    /// a certificate from (mutual TLS). Unset: its clients are not authenticated (needs
    /// `tls_cert_file`). Toward E2T the xApp is the client: `e2t_ca_file` and friends.
    pub grpc_client_ca_file: Option<PathBuf>,
    /// File holding the bearer token A1/REST writes (POST, DELETE) must present. Unset: writes
    /// are open (loopback demo).
    pub api_token_file: Option<PathBuf>,
    /// Directory of the durable state (flight plans, sessions, counters; `store.rs`). Unset:
    /// state lives in memory only (the loopback demo).
    pub state_dir: Option<PathBuf>,
    /// How often sessions and counters are snapshotted to `state_dir`, ms (plans are written
    /// as they arrive). 1 s: a crash loses at most a second of serving-cell changes.
    pub state_snapshot_ms: u64,
    /// How often the radio map is saved to `state_dir` when it changed, ms (and on shutdown).
    /// 10 s: the map is the slowest-changing and largest part of the state (159 B a square
    /// with 5 cells).
    pub map_snapshot_ms: u64,
    /// L3 filter coefficient k the UEs' reports went through (TS 38.331 §5.5.3.2,
    /// `a = 1/2^(k/4)`): the map de-filters with it. 4 is `FilterConfig`'s default `fc4`.
    pub l3_filter_k: u32,
    /// SD-RAN's E2T northbound API (`onos-e2t:5150`), `HOST:PORT`: the xApp subscribes to
    /// E2SM-KPM and sends E2SM-RC controls through it (`src/xapp/e2t.rs`), its only E2 path.
    /// Unset: no E2 at all (A1, REST, metrics and gRPC health only; a warning at start-up).
    pub e2t_address: Option<String>,
    /// SD-RAN's topology service (`onos-topo:5150`), `HOST:PORT`, where the E2 nodes, their
    /// cells and neighbours are listed. Needed with `e2t_address` unless `topology_file`.
    pub topo_address: Option<String>,
    /// A static topology (JSON: `{"nodes": [{"id", "cells", "neighbours"}]}`) instead of
    /// `topo_address`.
    pub topology_file: Option<PathBuf>,
    /// CA (PEM) the E2T and topology servers' certificates must chain to; set, the xApp
    /// speaks TLS to both. Unset: plaintext (the loopback emulator).
    pub e2t_ca_file: Option<PathBuf>,
    /// The xApp's client certificate (PEM) toward E2T (mutual TLS, as SD-RAN deploys it);
    /// with `e2t_key_file`.
    pub e2t_cert_file: Option<PathBuf>,
    /// The private key (PEM) of `e2t_cert_file`.
    pub e2t_key_file: Option<PathBuf>,
    /// The RIC: `e2t` (SD-RAN, the default) or `oran-sc` (O-RAN SC: RMR, E2AP, its
    /// subscription and E2 managers; `docs/oran-sc/`).
    pub ric: Ric,
    /// O-RAN SC's subscription manager, `HOST:PORT`
    /// (`service-ricplt-submgr-http.ricplt:8088`).
    pub oran_sc_submgr: Option<String>,
    /// O-RAN SC's E2 manager, `HOST:PORT` (`service-ricplt-e2mgr-http.ricplt:3800`).
    pub oran_sc_e2mgr: Option<String>,
    /// The host the subscription manager reaches the xApp by (its `ClientEndpoint.Host`: the
    /// xApp's `-http` service name; the manager routes RMR to it with `http` -> `rmr`).
    pub oran_sc_client_host: Option<String>,
    /// Where the xApp takes the subscription manager's notifications
    /// (`/ric/v1/subscriptions/response`): a port of its own, without `api_token_file`'s
    /// bearer token, which the manager cannot send.
    pub oran_sc_notify_listen: String,
    /// How often each node's subscription is looked up in the subscription manager
    /// (`GET /ric/v1/subscriptions`), ms: one it no longer lists (a restarted manager, a node
    /// that reconnected) is subscribed again.
    pub oran_sc_audit_ms: u64,
    /// Emulator only: send the pacing note after each indication's controls (a paced
    /// `emulate`/`demo`/`bench`); never against a real RIC.
    pub oran_sc_pacing: bool,
    /// The RMR data port (`0.0.0.0:4560`).
    pub rmr_listen: String,
    /// This xApp's RMR name as peers reach it (`host:port`, librmr's `RMR_SRC_ID` and port);
    /// unset: `rmr_listen`'s address.
    pub rmr_source: Option<String>,
    /// e2term's RMR endpoint for the RIC control requests (`HOST:PORT`), as a route
    /// `rte|12040|<it>`, when no route table names one.
    pub rmr_e2term: Option<String>,
    /// A static RMR route table (librmr's `RMR_SEED_RT` format).
    pub rmr_seed_route_table: Option<PathBuf>,
    /// Where the routing manager pushes route tables (librmr's route port, `0.0.0.0:4561`);
    /// unset: the seed table alone (`RMR_RTG_SVC=-1`).
    pub rmr_route_listen: Option<String>,
    /// Largest RMR message taken, bytes; a longer one ends its connection. The frames
    /// arriving and waiting for their decode share `e2_receive_buffer_bytes` (a frame that
    /// finds no room is shed, its connection goes on), and an indication's E2SM message is
    /// held to `max_e2_message_bytes` as over E2T.
    pub rmr_max_message_bytes: usize,
    /// RMR connections peers may hold open at once on `rmr_listen` (e2term, the routing
    /// manager's probes); one more is closed at accept, counted.
    pub rmr_max_connections: usize,
    /// The Redis the xApp's replicas share, `redis://HOST:PORT[/DB]` (O-RAN SC's Shared Data
    /// Layer: the `dbaas` service, `redis://service-ricplt-dbaas-tcp.ricplt:6379`). Set, this
    /// process is one of several replicas (`docs/replicas.md`): over E2T it subscribes only to
    /// the E2 nodes whose leases it holds (`{uav-handover},lease:node:<id>`), and the flight
    /// plans posted to any replica are seen by all. Unset (the default): one replica.
    pub redis_address: Option<String>,
    /// This replica's id in Redis (its leases, heartbeat and plan announcements). Unset: the
    /// `HOSTNAME` variable (a pod's name), else `replica-<pid>`.
    pub replica_id: Option<String>,
    /// A node lease's expiry in Redis, ms: a replica that dies has its nodes taken over within
    /// `lease_ttl_ms + lease_round_ms`. 3000.
    pub lease_ttl_ms: u64,
    /// How much earlier than Redis a replica stops believing in its lease, ms (clock-rate
    /// differences; a decision already started finishing). 500.
    pub lease_margin_ms: u64,
    /// How often a replica renews its leases, counts the live replicas and takes or gives
    /// back nodes, ms. 1000.
    pub lease_round_ms: u64,
    /// How often a replica reads the plans the others took, ms: a plan posted to one replica
    /// is seen by the others within this plus two Redis round trips. 100.
    pub plan_sync_ms: u64,
    /// How often a replica publishes the reports it mapped and merges the others' into its
    /// radio map, ms: a report mapped by one replica informs another's decisions within two
    /// of these plus the round trips. 1000.
    pub map_sync_ms: u64,
    /// How often a whole radio map is written to Redis as the base a replica that starts
    /// loads (and the log before it trimmed), ms. 30000.
    pub map_base_ms: u64,
    /// Longest a Redis round trip may take, ms; a slower one counts as failed (and the
    /// connection is opened again). 500.
    pub redis_timeout_ms: u64,
}

/// Largest accepted `max_report_age_ms`: an hour (a report older than that is no report).
pub const MAX_REPORT_AGE_LIMIT_MS: u64 = 3_600_000;

impl Default for XappConfig {
    fn default() -> Self {
        XappConfig {
            scenario: None,
            preset: None,
            policy: AUTO_POLICY.into(),
            model: None,
            grpc_listen: "0.0.0.0:50051".into(),
            http_listen: "0.0.0.0:8080".into(),
            report_period_ms: 100,
            control_timeout_ms: 2000,
            max_plan_bytes: 1 << 20,
            unplanned_ues: UnplannedUes::Ignore,
            kpm_report_form: KpmReportForm::SubscriptionOrder,
            telemetry_max_age_ms: 1000,
            max_plan_duration_s: 7200.0,
            max_plans_per_request: 1000,
            max_session_memory_bytes: 320 << 20,
            max_e2_message_bytes: 1 << 20,
            e2_receive_buffer_bytes: 32 << 20,
            e2_message_deadline_ms: 10_000,
            e2_decode_memory_bytes: 160 << 20,
            max_topology_bytes: 8 << 20,
            topology_refresh_ms: 30_000,
            memory_limit_bytes: 1 << 30,
            http_body_read_timeout_ms: 10_000,
            max_e2_streams: 256,
            e2_keepalive_s: 30,
            max_sessions: 100_000,
            max_unplanned_sessions: 10_000,
            session_idle_expiry_s: 3600,
            http_header_read_timeout_ms: 10_000,
            http_write_timeout_ms: 10_000,
            max_report_age_ms: 1000,
            max_http_connections: 1024,
            max_http_connections_per_peer: 256,
            tls_cert_file: None,
            tls_key_file: None,
            grpc_client_ca_file: None,
            api_token_file: None,
            state_dir: None,
            state_snapshot_ms: 1000,
            map_snapshot_ms: 10_000,
            l3_filter_k: 4,
            e2t_address: None,
            topo_address: None,
            topology_file: None,
            e2t_ca_file: None,
            e2t_cert_file: None,
            e2t_key_file: None,
            ric: Ric::E2t,
            oran_sc_submgr: None,
            oran_sc_e2mgr: None,
            oran_sc_client_host: None,
            oran_sc_notify_listen: "0.0.0.0:8090".into(),
            oran_sc_audit_ms: 5000,
            oran_sc_pacing: false,
            rmr_listen: "0.0.0.0:4560".into(),
            rmr_source: None,
            rmr_e2term: None,
            rmr_seed_route_table: None,
            rmr_route_listen: None,
            rmr_max_message_bytes: 2 << 20,
            rmr_max_connections: 64,
            redis_address: None,
            replica_id: None,
            lease_ttl_ms: 3000,
            lease_margin_ms: 500,
            lease_round_ms: 1000,
            plan_sync_ms: 100,
            map_sync_ms: 1000,
            map_base_ms: 30_000,
            redis_timeout_ms: 500,
        }
    }
}

/// A configuration that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// A source could not be read or parsed.
    #[error("configuration: {0}")]
    Source(String),
    /// Values are out of range; each line names its key.
    #[error("configuration has {} problem(s):\n  {}", .0.len(), .0.join("\n  "))]
    Invalid(Vec<String>),
}

impl XappConfig {
    /// Loads the layers up to the environment (flags are applied by the caller). `descriptor`
    /// is the file named by `CONFIG_FILE`, if any.
    pub fn load(file: Option<&Path>, descriptor: Option<&Path>) -> Result<Self, ConfigError> {
        let mut b = config::Config::builder();
        if let Some(f) = file {
            let text = std::fs::read_to_string(f)
                .map_err(|e| ConfigError::Source(format!("{}: {e}", f.display())))?;
            b = b.add_source(config::File::from_str(&text, config::FileFormat::Toml));
        }
        if let Some(d) = descriptor {
            let text = std::fs::read_to_string(d)
                .map_err(|e| ConfigError::Source(format!("CONFIG_FILE {}: {e}", d.display())))?;
            let v: serde_json::Value = serde_json::from_str(&text).map_err(|e| {
                ConfigError::Source(format!("CONFIG_FILE {}: not JSON: {e}", d.display()))
            })?;
            if let Some(controls) = v.get("controls") {
                b = b.add_source(config::File::from_str(
                    &controls.to_string(),
                    config::FileFormat::Json,
                ));
            }
        }
        b = b.add_source(config::Environment::with_prefix(ENV_PREFIX).try_parsing(true));
        let c: XappConfig = b
            .build()
            .map_err(src_err)?
            .try_deserialize()
            .map_err(src_err)?;
        Ok(c)
    }

    /// One TOML text alone (no environment, no descriptor), with every problem: what the
    /// fuzz targets and property tests drive.
    pub fn from_toml_str(text: &str) -> Result<Self, ConfigError> {
        let c: XappConfig = config::Config::builder()
            .add_source(config::File::from_str(text, config::FileFormat::Toml))
            .build()
            .map_err(text_err)?
            .try_deserialize()
            .map_err(text_err)?;
        let problems = c.validate();
        if problems.is_empty() {
            Ok(c)
        } else {
            Err(ConfigError::Invalid(problems))
        }
    }

    /// The O-RAN SC descriptor configuration to read `controls` from: the file `CONFIG_FILE`
    /// names, else `config-file.json` in the directory `XAPP_DESCRIPTOR_PATH` names (where the
    /// O-RAN SC onboarder's chart mounts it), else none. Pass the two variables' values.
    pub fn descriptor_path(
        config_file: Option<std::ffi::OsString>,
        descriptor_dir: Option<std::ffi::OsString>,
    ) -> Option<PathBuf> {
        config_file
            .map(PathBuf::from)
            .or_else(|| descriptor_dir.map(|d| PathBuf::from(d).join("config-file.json")))
    }

    /// The configured policy, if it is one the xApp runs (`auto` is not resolved yet: see
    /// [`XappConfig::resolve_policy`]).
    pub fn policy_kind(&self) -> Option<PolicyKind> {
        self.policy
            .parse::<PolicyKind>()
            .ok()
            .filter(|k| k.online())
    }

    /// Replaces `policy = "auto"` by the preset's default ([`PolicyKind::default_for`]).
    pub fn resolve_policy(&mut self, preset: crate::scenario::Preset) {
        if self.policy == AUTO_POLICY {
            self.policy = PolicyKind::default_for(preset).as_str().into();
        }
    }

    /// This replica's id: `replica_id`, else `HOSTNAME`, else `replica-<pid>`.
    pub fn replica_name(&self) -> String {
        self.replica_id
            .clone()
            .or_else(|| std::env::var("HOSTNAME").ok().filter(|h| !h.is_empty()))
            .unwrap_or_else(|| format!("replica-{}", std::process::id()))
    }

    /// What is wrong with the keys of several replicas, each line naming its key.
    fn replica_problems(&self) -> Vec<String> {
        let mut p = Vec::new();
        let Some(url) = &self.redis_address else {
            return p;
        };
        if !url.starts_with("redis://") {
            p.push(format!(
                "redis_address: {url:?} is not redis://HOST:PORT[/DB] (e.g. \
                 redis://service-ricplt-dbaas-tcp.ricplt:6379)"
            ));
        } else if let Err(e) = redis::Client::open(url.as_str()) {
            p.push(format!("redis_address: {url:?}: {e}"));
        }
        let id = self.replica_name();
        if id.is_empty()
            || id.len() > 128
            || !id
                .bytes()
                .all(|b| b.is_ascii_alphanumeric() || b"._:-".contains(&b))
        {
            p.push(format!(
                "replica_id: {id:?} must be 1 to 128 of A-Z a-z 0-9 . _ : - (unset: HOSTNAME)"
            ));
        }
        for (key, v) in [
            ("lease_ttl_ms", self.lease_ttl_ms),
            ("lease_round_ms", self.lease_round_ms),
            ("plan_sync_ms", self.plan_sync_ms),
            ("map_sync_ms", self.map_sync_ms),
            ("map_base_ms", self.map_base_ms),
            ("redis_timeout_ms", self.redis_timeout_ms),
        ] {
            if v == 0 {
                p.push(format!("{key}: must be > 0"));
            }
        }
        // A renewal sent at the start of a round must be answered before the lease lapses by
        // the holder's clock (`ttl - margin` after the previous one was sent).
        let lapse = self.lease_ttl_ms.saturating_sub(self.lease_margin_ms);
        if self.lease_margin_ms >= self.lease_ttl_ms {
            p.push(format!(
                "lease_margin_ms: must be below lease_ttl_ms ({}), got {}",
                self.lease_ttl_ms, self.lease_margin_ms
            ));
        } else if self.lease_round_ms + self.redis_timeout_ms >= lapse {
            p.push(format!(
                "lease_round_ms: lease_round_ms + redis_timeout_ms ({} + {}) must be below \
                 lease_ttl_ms - lease_margin_ms ({lapse}), or leases lapse between renewals",
                self.lease_round_ms, self.redis_timeout_ms
            ));
        }
        p
    }

    /// Every problem with the values, each naming its key; empty when usable.
    pub fn validate(&self) -> Vec<String> {
        let mut p = Vec::new();
        if self.policy != AUTO_POLICY && self.policy_kind().is_none() {
            p.push(format!(
                "policy: `{}` is not `{AUTO_POLICY}` nor one of {} (the oracle needs the future \
                 and cannot run online)",
                self.policy,
                PolicyKind::online_names().join(", ")
            ));
        }
        for (k, v) in [
            ("grpc_listen", &self.grpc_listen),
            ("http_listen", &self.http_listen),
        ] {
            if v.parse::<SocketAddr>().is_err() {
                p.push(format!(
                    "{k}: `{v}` is not HOST:PORT (e.g. 0.0.0.0:8080, port 0 = any)"
                ));
            }
        }
        if self.report_period_ms == 0 {
            p.push("report_period_ms: must be > 0".into());
        }
        if self.max_report_age_ms > MAX_REPORT_AGE_LIMIT_MS {
            p.push(format!(
                "max_report_age_ms: at most {MAX_REPORT_AGE_LIMIT_MS} (1 h; 0 turns shedding off), got {}",
                self.max_report_age_ms
            ));
        }
        if self.control_timeout_ms == 0 {
            p.push("control_timeout_ms: must be > 0".into());
        }
        if self.max_plan_bytes < 1024 {
            p.push("max_plan_bytes: must be at least 1024".into());
        }
        let max_s = crate::wire::plan::MAX_DURATION_S;
        if !(self.max_plan_duration_s > 0.0 && self.max_plan_duration_s <= max_s) {
            p.push(format!(
                "max_plan_duration_s: must be in (0, {max_s}] s, got {}",
                self.max_plan_duration_s
            ));
        }
        if self.max_plans_per_request == 0 {
            p.push("max_plans_per_request: must be > 0".into());
        }
        if self.max_session_memory_bytes < 1 << 20 {
            p.push("max_session_memory_bytes: must be at least 1 MiB".into());
        }
        if self.max_e2_message_bytes < 64 << 10 {
            p.push("max_e2_message_bytes: must be at least 64 KiB".into());
        }
        if self.max_topology_bytes < 64 << 10 {
            p.push("max_topology_bytes: must be at least 64 KiB".into());
        }
        if self.unplanned_ues == UnplannedUes::A3
            && self.max_unplanned_sessions >= self.max_sessions
        {
            p.push(format!(
                "max_unplanned_sessions: must be below max_sessions ({}), got {}",
                self.max_sessions, self.max_unplanned_sessions
            ));
        }
        if self.e2_receive_buffer_bytes < self.max_e2_message_bytes {
            p.push(format!(
                "e2_receive_buffer_bytes: must be at least max_e2_message_bytes ({}), got {}",
                self.max_e2_message_bytes, self.e2_receive_buffer_bytes
            ));
        }
        let one_decode = self
            .max_e2_message_bytes
            .saturating_mul(DECODE_AMPLIFICATION);
        if self.e2_decode_memory_bytes < one_decode {
            p.push(format!(
                "e2_decode_memory_bytes: must hold one decode of a max_e2_message_bytes message \
                 ({} x {DECODE_AMPLIFICATION} = {one_decode}), got {}",
                self.max_e2_message_bytes, self.e2_decode_memory_bytes
            ));
        }
        p.extend(self.budget_problem(0));
        for (key, v) in [
            ("max_e2_streams", self.max_e2_streams),
            ("max_sessions", self.max_sessions),
            ("max_unplanned_sessions", self.max_unplanned_sessions),
            ("max_http_connections", self.max_http_connections),
            (
                "max_http_connections_per_peer",
                self.max_http_connections_per_peer,
            ),
        ] {
            if v == 0 {
                p.push(format!("{key}: must be > 0"));
            }
        }
        if self.e2t_address.is_some() && self.topo_address.is_none() && self.topology_file.is_none()
        {
            p.push(
                "e2t_address: needs topo_address or topology_file (where the E2 nodes are listed)"
                    .into(),
            );
        }
        if self.ric == Ric::OranSc {
            for (key, missing) in [
                ("oran_sc_submgr", self.oran_sc_submgr.is_none()),
                ("oran_sc_e2mgr", self.oran_sc_e2mgr.is_none()),
                ("oran_sc_client_host", self.oran_sc_client_host.is_none()),
                ("topology_file", self.topology_file.is_none()),
                (
                    "rmr_e2term",
                    self.rmr_e2term.is_none() && self.rmr_seed_route_table.is_none(),
                ),
            ] {
                if missing {
                    p.push(format!(
                        "{key}: needed with ric = \"oran-sc\" (topology_file: the nodes' cells \
                         and neighbours, by inventory name; rmr_e2term or rmr_seed_route_table: \
                         where controls go)"
                    ));
                }
            }
            if self.e2t_address.is_some() {
                p.push(
                    "e2t_address: ric = \"oran-sc\" reaches no E2T (unset it, or ric = \"e2t\")"
                        .into(),
                );
            }
            for (key, v) in [
                ("rmr_listen", Some(&self.rmr_listen)),
                ("oran_sc_notify_listen", Some(&self.oran_sc_notify_listen)),
                ("rmr_route_listen", self.rmr_route_listen.as_ref()),
            ] {
                if let Some(v) = v {
                    if v.parse::<std::net::SocketAddr>().is_err() {
                        p.push(format!("{key}: {v:?} is not an IP:PORT address"));
                    }
                }
            }
            if self.rmr_max_message_bytes < 4096 {
                p.push("rmr_max_message_bytes: must be >= 4096".into());
            }
            if self.rmr_max_message_bytes + crate::rmr::MESSAGE_OVERHEAD
                > self.e2_receive_buffer_bytes
            {
                p.push(format!(
                    "rmr_max_message_bytes: {} does not fit e2_receive_buffer_bytes ({}), which \
                     holds the RMR frames arriving; lower it or raise e2_receive_buffer_bytes",
                    self.rmr_max_message_bytes, self.e2_receive_buffer_bytes
                ));
            }
            if self.rmr_max_connections == 0 {
                p.push("rmr_max_connections: must be > 0".into());
            }
        }
        p.extend(self.replica_problems());
        if self.e2t_cert_file.is_some() != self.e2t_key_file.is_some() {
            p.push("e2t_cert_file, e2t_key_file: give both or neither".into());
        }
        if self.e2t_cert_file.is_some() && self.e2t_ca_file.is_none() {
            p.push("e2t_cert_file: mutual TLS toward E2T needs e2t_ca_file".into());
        }
        if self.l3_filter_k > 19 {
            p.push("l3_filter_k: must be 0..=19 (TS 38.331 FilterCoefficient fc0..fc19)".into());
        }
        if self.tls_cert_file.is_some() != self.tls_key_file.is_some() {
            p.push("tls_cert_file, tls_key_file: give both or neither".into());
        }
        if self.grpc_client_ca_file.is_some() && self.tls_cert_file.is_none() {
            p.push("grpc_client_ca_file: mutual TLS needs tls_cert_file and tls_key_file".into());
        }
        for (key, v) in [
            ("e2_keepalive_s", self.e2_keepalive_s),
            ("session_idle_expiry_s", self.session_idle_expiry_s),
            (
                "http_header_read_timeout_ms",
                self.http_header_read_timeout_ms,
            ),
            ("http_write_timeout_ms", self.http_write_timeout_ms),
            ("http_body_read_timeout_ms", self.http_body_read_timeout_ms),
            ("e2_message_deadline_ms", self.e2_message_deadline_ms),
            ("topology_refresh_ms", self.topology_refresh_ms),
            ("state_snapshot_ms", self.state_snapshot_ms),
            ("map_snapshot_ms", self.map_snapshot_ms),
        ] {
            if v == 0 {
                p.push(format!("{key}: must be > 0"));
            }
        }
        p
    }

    /// What the xApp may hold at most, by the key that bounds it, bytes: each budget the
    /// configuration sets, plus `map_bytes` (the radio map at its scenario's `max_squares`)
    /// and the process itself ([`PROCESS_BYTES`]). Every part a peer or client can grow is
    /// here; [`XappConfig::validate`] checks that they add up within `memory_limit_bytes`.
    pub fn memory_budget(&self, map_bytes: u64) -> Vec<(&'static str, u64)> {
        let mut b = vec![
            ("process (binary, runtime, model, buffers)", PROCESS_BYTES),
            ("max_session_memory_bytes", self.max_session_memory_bytes),
            (
                "e2_receive_buffer_bytes",
                self.e2_receive_buffer_bytes as u64,
            ),
            ("e2_decode_memory_bytes", self.e2_decode_memory_bytes as u64),
            (
                "max_topology_bytes (x3)",
                3 * self.max_topology_bytes as u64,
            ),
            (
                "max_plan_bytes x PLAN_POSTS_AT_ONCE (x4: body and parse)",
                4 * (self.max_plan_bytes * crate::xapp::a1::PLAN_POSTS_AT_ONCE) as u64,
            ),
        ];
        if self.state_dir.is_some() {
            b.push((
                "state_dir (redb's cache)",
                crate::xapp::store::CACHE_BYTES as u64,
            ));
        }
        if map_bytes > 0 {
            b.push(("the radio map at its max_squares", map_bytes));
        }
        b
    }

    /// Why the budget does not fit `memory_limit_bytes` (with 10 % headroom), naming every
    /// part; `None` when it does.
    pub fn budget_problem(&self, map_bytes: u64) -> Option<String> {
        let parts = self.memory_budget(map_bytes);
        let total: u64 = parts.iter().map(|(_, v)| v).sum();
        let room = self.memory_limit_bytes / 10 * 9;
        (total > room).then(|| {
            let list: Vec<String> = parts
                .iter()
                .map(|(k, v)| format!("{k} {} MiB", v >> 20))
                .collect();
            format!(
                "memory_limit_bytes: the budgets add up to {} MiB, over 90 % of the limit \
                 ({} MiB): {}; lower max_session_memory_bytes (or the others), or raise \
                 memory_limit_bytes with the pod's limit",
                total >> 20,
                room >> 20,
                list.join(", ")
            )
        })
    }
}

/// Memory the process takes before any session or message, bytes: the binary, the runtime's
/// threads and stacks, the model and its batch, the allocator's reserve. 96 MiB: the
/// measured ~60 MB resident of an idle `serve`, with room.
pub const PROCESS_BYTES: u64 = 96 << 20;

/// Bytes one APER decode of an E2SM-KPM indication may take per byte of message: the worst
/// measured with a margin (`tests/memory.rs`: a message of label-less one-letter
/// measurements, the densest in decoded objects per byte, peaked at 129x). Reserved before
/// each decode from `e2_decode_memory_bytes`.
pub const DECODE_AMPLIFICATION: usize = 160;

/// Keys the xApp no longer reads, and what replaced them (issue 12 retired the own E2
/// endpoint): named in the error instead of a bare "unknown field".
const RETIRED_KEYS: &[(&str, &str)] = &[
    (
        "e2_listen",
        "renamed `grpc_listen` (health and reflection only: the xApp serves no E2; it reaches \
         its E2 nodes through SD-RAN's E2T, `e2t_address`)",
    ),
    (
        "e2_client_ca_file",
        "renamed `grpc_client_ca_file` (mutual TLS for the gRPC listener's clients; toward E2T \
         see `e2t_ca_file`, `e2t_cert_file`, `e2t_key_file`)",
    ),
    (
        "max_plan_memory_bytes",
        "renamed `max_session_memory_bytes`: it now counts each session's own state beside its \
         plan, within `memory_limit_bytes`",
    ),
    (
        "requestor_id",
        "removed: E2T assigns the RIC request id (the xApp never sends one)",
    ),
];

/// The prefix of the environment variables that set keys (`UAV_HANDOVER_GRPC_LISTEN` sets
/// `grpc_listen`).
const ENV_PREFIX: &str = "UAV_HANDOVER";

/// An error of [`XappConfig::load`] (file and environment).
fn src_err(e: config::ConfigError) -> ConfigError {
    // The config crate matches the prefix without regard to case: so does this.
    retired_or(e.to_string(), |name| {
        std::env::vars_os().any(|(k, _)| k.to_str().is_some_and(|k| k.eq_ignore_ascii_case(name)))
    })
}

/// An error of [`XappConfig::from_toml_str`] (the text only: the environment is not read).
fn text_err(e: config::ConfigError) -> ConfigError {
    retired_or(e.to_string(), |_| false)
}

/// `text` (a configuration error), or, where it is serde's refusal of a retired key, what
/// replaced the key, named as the operator wrote it: the environment variable if `env_has`
/// says it is set, else the file key.
fn retired_or(text: String, env_has: impl Fn(&str) -> bool) -> ConfigError {
    for (key, what) in RETIRED_KEYS {
        if text.contains(&format!("unknown field `{key}`")) {
            let var = format!("{ENV_PREFIX}_{}", key.to_uppercase());
            return ConfigError::Source(if env_has(&var) {
                format!(
                    "{var} (environment, key `{key}`; a file setting `{key}` is refused too): \
                     {what}"
                )
            } else {
                format!("{key}: {what}")
            });
        }
    }
    ConfigError::Source(text)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_onboarders_descriptor_path_is_read_when_config_file_is_unset() {
        assert_eq!(
            XappConfig::descriptor_path(None, Some("/opt/ric/config".into())),
            Some(PathBuf::from("/opt/ric/config/config-file.json"))
        );
        assert_eq!(
            XappConfig::descriptor_path(Some("/x.json".into()), Some("/opt".into())),
            Some(PathBuf::from("/x.json"))
        );
        assert_eq!(XappConfig::descriptor_path(None, None), None);
    }

    #[test]
    fn the_default_budget_fits_the_deployments_limit_with_state_and_a_full_map() {
        let scenario = crate::scenario::Scenario::default_scenario();
        let map = crate::radio::map::RadioMap::new(
            scenario.map.clone(),
            scenario.cells.len(),
            scenario.network_hash(),
        );
        let full_map = scenario.map.max_squares as u64 * map.bytes_per_square() as u64 * 5 / 4;
        let c = XappConfig {
            state_dir: Some("/state".into()),
            ..XappConfig::default()
        };
        let parts = c.memory_budget(full_map);
        let total: u64 = parts.iter().map(|(_, v)| v).sum();
        eprintln!("{parts:?}: {} MiB", total >> 20);
        assert_eq!(c.budget_problem(full_map), None);
        // What the old defaults allowed is refused, each part named.
        let old = XappConfig {
            max_session_memory_bytes: 768 << 20,
            ..c
        };
        let e = old.budget_problem(full_map).unwrap();
        for key in [
            "memory_limit_bytes",
            "max_session_memory_bytes 768 MiB",
            "e2_decode_memory_bytes",
        ] {
            assert!(e.contains(key), "{e}");
        }
    }

    #[test]
    fn defaults_are_valid() {
        assert!(XappConfig::default().validate().is_empty());
    }

    #[test]
    fn the_shipped_xapp_toml_lists_every_key_at_its_default() {
        let f = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("config/xapp.toml");
        assert_eq!(
            XappConfig::load(Some(&f), None).unwrap(),
            XappConfig::default()
        );
    }

    #[test]
    fn a_bad_value_is_reported_with_its_key() {
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("x.toml");
        std::fs::write(&f, "report_period_ms = \"often\"\n").unwrap();
        let e = XappConfig::load(Some(&f), None).unwrap_err().to_string();
        assert!(e.contains("report_period_ms"), "{e}");
        std::fs::write(&f, "polcy = \"a3\"\n").unwrap();
        let e = XappConfig::load(Some(&f), None).unwrap_err().to_string();
        assert!(e.contains("polcy"), "{e}");
    }

    #[test]
    fn a_retired_key_stops_start_up_naming_what_replaced_it() {
        for (text, key, hint) in [
            (
                "e2_listen = \"0.0.0.0:36421\"\n",
                "e2_listen",
                "grpc_listen",
            ),
            (
                "e2_client_ca_file = \"/ca.crt\"\n",
                "e2_client_ca_file",
                "grpc_client_ca_file",
            ),
            ("requestor_id = 1\n", "requestor_id", "E2T assigns"),
        ] {
            let e = XappConfig::from_toml_str(text).unwrap_err().to_string();
            // Not serde's "unknown field ..., expected one of" (which lists the new names too).
            assert!(!e.contains("unknown field"), "{e}");
            assert!(e.contains(&format!("{key}: ")) && e.contains(hint), "{e}");
        }
    }

    #[test]
    fn a_retired_key_set_in_the_environment_is_named_as_the_variable() {
        let serde =
            "unknown field `e2_listen`, expected one of `policy`, `grpc_listen`".to_string();
        let e = retired_or(serde.clone(), |v| v == "UAV_HANDOVER_E2_LISTEN").to_string();
        assert!(
            e.contains("UAV_HANDOVER_E2_LISTEN (environment, key `e2_listen`;")
                && e.contains("renamed `grpc_listen`"),
            "{e}"
        );
        let e = retired_or(serde, |_| false).to_string();
        assert!(
            e.contains("e2_listen: renamed") && !e.contains("UAV_HANDOVER"),
            "{e}"
        );
        let other = retired_or("grpc_listen: invalid".into(), |_| true).to_string();
        assert!(other.contains("grpc_listen: invalid"), "{other}");
    }

    #[test]
    fn all_range_problems_are_reported_at_once() {
        let c = XappConfig {
            policy: "oracle".into(),
            grpc_listen: "nowhere".into(),
            report_period_ms: 0,
            ..XappConfig::default()
        };
        let p = c.validate();
        assert_eq!(p.len(), 3, "{p:?}");
        assert!(p[0].starts_with("policy:") && p[1].starts_with("grpc_listen:"));
    }

    #[test]
    fn descriptor_controls_override_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("x.toml");
        std::fs::write(&f, "policy = \"greedy\"\nreport_period_ms = 200\n").unwrap();
        let d = dir.path().join("config-file.json");
        std::fs::write(
            &d,
            r#"{"name": "uav-handover", "controls": {"policy": "a3"}}"#,
        )
        .unwrap();
        let c = XappConfig::load(Some(&f), Some(&d)).unwrap();
        assert_eq!(c.policy, "a3");
        assert_eq!(c.report_period_ms, 200);
    }
}
