//! `uav-handover serve`: the xApp, configured from its layers and flags.

use std::path::PathBuf;
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use clap::Args;
use tokio_util::sync::CancellationToken;

use uav_handover::models;
use uav_handover::policy::ddqn::QModel;
use uav_handover::scenario::{Preset, Scenario};
use uav_handover::xapp::{self, Listeners, Shared, XappConfig};

use super::common::load_model;

/// `serve` flags; each overrides its configuration key.
#[derive(Args, Debug, Default, Clone)]
pub struct ServeArgs {
    /// xApp configuration TOML (keys in `config/xapp.toml`); `UAV_HANDOVER_<KEY>` environment
    /// variables and the O-RAN SC descriptor config (`CONFIG_FILE`, else
    /// `$XAPP_DESCRIPTOR_PATH/config-file.json`; its `controls`) also apply.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Scenario TOML (the network); default: the embedded `config/default.toml`.
    #[arg(long, value_name = "FILE")]
    pub scenario: Option<PathBuf>,
    /// Channel preset override: paper, 3gpp-umi, 3gpp-uma.
    #[arg(long)]
    pub preset: Option<Preset>,
    /// ONNX model for the learned policies; default: the model shipped for the preset
    /// (embedded: `ddqn` for every preset with a model, `map-ddqn` for 3gpp-umi); dqn needs one.
    #[arg(long, value_name = "FILE")]
    pub model: Option<PathBuf>,
    /// Policy: auto (default: the preset's best measured policy: planner for paper,
    /// map-ddqn for 3gpp-umi, map-planner for 3gpp-uma), or greedy, greedy-tuned, a3, mop,
    /// planner, map-planner, ddqn, map-ddqn, dqn (the oracle needs the future).
    #[arg(long)]
    pub policy: Option<String>,
    /// gRPC listen address: health and reflection (default 0.0.0.0:50051; port 0 = any free
    /// port). The xApp serves no E2 itself: see --e2t.
    #[arg(long, value_name = "ADDR")]
    pub grpc_listen: Option<String>,
    /// HTTP listen address (default 0.0.0.0:8080; port 0 = any free port).
    #[arg(long, value_name = "ADDR")]
    pub http_listen: Option<String>,
    /// SD-RAN's E2T: subscribe through the E2T northbound API at HOST:PORT and list the
    /// topology there too (config `e2t_address` and `topo_address`; e.g. the emulator's
    /// `--e2t-listen`). The xApp's only E2 path: without it, no E2 node reports.
    #[arg(long, value_name = "HOST:PORT")]
    pub e2t: Option<String>,
    /// Keep flight plans, sessions and counters in DIR across restarts (config `state_dir`).
    #[arg(long, value_name = "DIR")]
    pub state_dir: Option<PathBuf>,
    /// O-RAN SC: its subscription manager and E2 manager at HOST:PORT (one emulator serves
    /// both; config `oran_sc_submgr`, `oran_sc_e2mgr`); sets `ric = "oran-sc"`.
    #[arg(long, value_name = "HOST:PORT")]
    pub oran_sc: Option<String>,
    /// O-RAN SC: e2term's RMR endpoint, where controls go (config `rmr_e2term`).
    #[arg(long, value_name = "HOST:PORT")]
    pub rmr_e2term: Option<String>,
    /// O-RAN SC: the RMR data port (config `rmr_listen`, default 0.0.0.0:4560).
    #[arg(long, value_name = "ADDR")]
    pub rmr_listen: Option<String>,
    /// The nodes' cells and neighbours (config `topology_file`; for O-RAN SC by inventory
    /// name).
    #[arg(long, value_name = "FILE")]
    pub topology_file: Option<PathBuf>,
    /// O-RAN SC: the host the subscription manager reaches this xApp by (config
    /// `oran_sc_client_host`).
    #[arg(long, value_name = "HOST")]
    pub oran_sc_client_host: Option<String>,
    /// O-RAN SC: where the subscription manager's notifications come (config
    /// `oran_sc_notify_listen`, default 0.0.0.0:8090).
    #[arg(long, value_name = "ADDR")]
    pub oran_sc_notify_listen: Option<String>,
    /// One of several replicas sharing the E2 nodes and the flight plans through the Redis
    /// at URL (`redis://HOST:PORT`; O-RAN SC's dbaas; config `redis_address`, docs/replicas.md).
    #[arg(long, value_name = "URL")]
    pub redis: Option<String>,
    /// This replica's id in Redis (config `replica_id`; default: HOSTNAME).
    #[arg(long, value_name = "ID")]
    pub replica_id: Option<String>,
    /// Emulator only (set by `demo`/`bench`): pace over RMR, audit subscriptions every 100 ms.
    #[arg(skip)]
    pub oran_sc_emulated: bool,
}

impl ServeArgs {
    /// The effective configuration and scenario.
    pub fn resolve(&self) -> Result<(XappConfig, Scenario)> {
        let descriptor = XappConfig::descriptor_path(
            std::env::var_os("CONFIG_FILE"),
            std::env::var_os("XAPP_DESCRIPTOR_PATH"),
        );
        let mut c = XappConfig::load(self.config.as_deref(), descriptor.as_deref())?;
        if let Some(v) = &self.scenario {
            c.scenario = Some(v.clone());
        }
        if let Some(v) = self.preset {
            c.preset = Some(v);
        }
        if let Some(v) = &self.model {
            c.model = Some(v.clone());
        }
        if let Some(v) = &self.policy {
            c.policy = v.clone();
        }
        if let Some(v) = &self.grpc_listen {
            c.grpc_listen = v.clone();
        }
        if let Some(v) = &self.http_listen {
            c.http_listen = v.clone();
        }
        if let Some(v) = &self.state_dir {
            c.state_dir = Some(v.clone());
        }
        if let Some(v) = &self.e2t {
            c.e2t_address = Some(v.clone());
            c.topo_address.get_or_insert_with(|| v.clone());
        }
        if let Some(v) = &self.redis {
            c.redis_address = Some(v.clone());
        }
        if let Some(v) = &self.replica_id {
            c.replica_id = Some(v.clone());
        }
        if let Some(v) = &self.oran_sc {
            c.ric = uav_handover::xapp::config::Ric::OranSc;
            c.oran_sc_submgr = Some(v.clone());
            c.oran_sc_e2mgr = Some(v.clone());
        }
        if let Some(v) = &self.rmr_e2term {
            c.rmr_e2term = Some(v.clone());
        }
        if let Some(v) = &self.rmr_listen {
            c.rmr_listen = v.clone();
        }
        if let Some(v) = &self.topology_file {
            c.topology_file = Some(v.clone());
        }
        if let Some(v) = &self.oran_sc_client_host {
            c.oran_sc_client_host = Some(v.clone());
        }
        if let Some(v) = &self.oran_sc_notify_listen {
            c.oran_sc_notify_listen = v.clone();
        }
        if self.oran_sc_emulated {
            c.oran_sc_pacing = true;
            c.oran_sc_audit_ms = 100;
        }
        let mut s = match &c.scenario {
            Some(p) => Scenario::load(p)?,
            None => Scenario::default_scenario(),
        };
        if let Some(p) = c.preset {
            s.radio.preset = p;
        }
        c.resolve_policy(s.radio.preset);
        Ok((c, s))
    }
}

/// The model for `config` (its file, or the one embedded for the preset), when the policy is
/// served from one.
fn model_for(c: &XappConfig, s: &Scenario) -> Result<Option<QModel>> {
    let Some(kind) = c.policy_kind().filter(|k| k.uses_model()) else {
        return Ok(None);
    };
    if let Some(p) = &c.model {
        return Ok(Some(load_model(p, s)?));
    }
    match models::embedded(kind, s.radio.preset) {
        Some((bytes, label)) => Ok(Some(QModel::from_bytes(bytes, s, label)?)),
        None => bail!(
            "policy {kind}: no model is embedded for preset {} (see models/MODEL_CARD.md): pass \
             --model FILE (e.g. models/{}/{}, see `uav-handover train`)",
            s.radio.preset,
            s.radio.preset,
            models::artefact_file(kind).unwrap_or_default()
        ),
    }
}

/// Builds the xApp's state and binds its listeners.
pub async fn start(args: &ServeArgs) -> Result<(Arc<Shared>, Listeners)> {
    let (c, s) = args.resolve()?;
    let model = model_for(&c, &s)?;
    let shared = Shared::new(c.clone(), s, model)?;
    let grpc = tokio::net::TcpListener::bind(&c.grpc_listen)
        .await
        .with_context(|| format!("grpc_listen: cannot bind {}", c.grpc_listen))?;
    let http = tokio::net::TcpListener::bind(&c.http_listen)
        .await
        .with_context(|| format!("http_listen: cannot bind {}", c.http_listen))?;
    Ok((shared, Listeners { grpc, http }))
}

/// The multi-threaded async runtime the network subcommands run on.
pub fn runtime() -> Result<tokio::runtime::Runtime> {
    named_runtime("tokio-runtime-worker")
}

/// [`runtime`] with its threads (workers and blocking pool) named `name`.
pub fn named_runtime(name: &str) -> Result<tokio::runtime::Runtime> {
    tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .thread_name(name)
        .build()
        .context("starting the async runtime")
}

/// `uav-handover serve`.
pub fn run(args: ServeArgs) -> Result<()> {
    runtime()?.block_on(async {
        let (shared, listeners) = start(&args).await?;
        let cancel = CancellationToken::new();
        let c = cancel.clone();
        let signal = shutdown_signal()?;
        tokio::spawn(async move {
            let which = signal.await;
            tracing::info!("{which}: draining and shutting down");
            c.cancel();
        });
        xapp::run(shared, listeners, cancel).await?;
        Ok(())
    })
}

/// Resolves on SIGTERM (what Kubernetes sends, also to PID 1 in a container, where the default
/// action does not apply) or SIGINT (Ctrl-C), naming which; both drain the same way.
fn shutdown_signal() -> Result<impl std::future::Future<Output = &'static str>> {
    #[cfg(unix)]
    let mut term = tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate())
        .context("installing the SIGTERM handler")?;
    Ok(async move {
        #[cfg(unix)]
        {
            tokio::select! {
                _ = tokio::signal::ctrl_c() => "SIGINT",
                _ = term.recv() => "SIGTERM",
            }
        }
        #[cfg(not(unix))]
        {
            let _ = tokio::signal::ctrl_c().await;
            "Ctrl-C"
        }
    })
}

/// Serve flags for an xApp on ephemeral loopback ports, as `demo` and `bench` run it.
pub fn loopback(
    flight: &super::emulate::FlightArgs,
    policy: &str,
    model: Option<PathBuf>,
) -> ServeArgs {
    ServeArgs {
        scenario: flight.scenario.scenario.clone(),
        preset: flight.scenario.preset,
        model,
        policy: Some(policy.to_string()),
        grpc_listen: Some("127.0.0.1:0".into()),
        http_listen: Some("127.0.0.1:0".into()),
        config: None,
        state_dir: None,
        e2t: None,
        ..ServeArgs::default()
    }
}
