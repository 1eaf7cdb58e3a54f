//! The xApp service: a client of SD-RAN's E2T (subscriptions to E2SM-KPM reports, E2SM-RC
//! handover controls, [`e2t`]), an HTTP endpoint (axum) for A1-EI flight plans, REST views,
//! health and metrics, and a gRPC listener for the standard health and reflection services.
//!
//! - [`config`]: the configuration and its layers.
//! - [`state`]: the shared state: the policy and its artefacts, the session store, the nodes.
//! - [`sessions`]: per-UAV state and its operations (locate on the plan, expire a command).
//! - [`control`]: the decision loop, one worker per E2 node (network-free).
//! - [`error`]: why the xApp cannot start.
//! - [`e2t`]: the E2T and topology client, one subscription per E2 node.
//! - [`a1`]: the HTTP routes.
//! - [`metrics`]: the Prometheus metrics.
//!
//! [`run`] takes bound listeners and a cancellation token from its caller: the binary binds the
//! configured addresses and cancels on Ctrl-C; tests bind port 0 and cancel when done.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use tokio::net::TcpListener;
use tokio_stream::wrappers::TcpListenerStream;
use tokio_util::sync::CancellationToken;

pub mod a1;
pub mod config;
pub mod control;
pub mod e2t;
pub mod error;
pub mod http;
pub mod journal;
pub mod metrics;
pub mod security;
pub mod sessions;
pub mod state;
pub mod store;

pub use config::XappConfig;
pub use error::XappError;
pub use state::{NodeInfo, Shared};

/// How long shutdown waits for the servers to drain.
pub const SHUTDOWN_GRACE: Duration = Duration::from_secs(5);

/// The two bound listeners.
#[derive(Debug)]
pub struct Listeners {
    /// gRPC: health and reflection (`grpc_listen`).
    pub grpc: TcpListener,
    /// HTTP.
    pub http: TcpListener,
}

/// Runs `save` on a blocking thread every `every`, and once more when `shutdown` fires (after
/// 100 ms, so the streams' last answers land first; bounded by the caller's grace); a failure is
/// logged as `what` failing. No-op without `state_dir`: what the xApp saves under it.
async fn save_periodically(
    shared: Arc<Shared>,
    shutdown: CancellationToken,
    every: Duration,
    what: &'static str,
    save: fn(&Shared) -> Result<(), crate::xapp::store::StateFileError>,
) {
    if shared.config.state_dir.is_none() {
        return;
    }
    loop {
        let last = tokio::select! {
            _ = shutdown.cancelled() => true,
            _ = tokio::time::sleep(every) => false,
        };
        if last {
            tokio::time::sleep(Duration::from_millis(100)).await;
        }
        let sh = shared.clone();
        match tokio::task::spawn_blocking(move || save(&sh)).await {
            Ok(Ok(())) => {}
            Ok(Err(e)) => tracing::warn!("{what} failed: {e}"),
            Err(e) => tracing::warn!("{what} task failed: {e}"),
        }
        if last {
            return;
        }
    }
}

/// Removes idle sessions whose plan is over, every `min(60 s, session_idle_expiry_s / 2)`,
/// until `shutdown`.
async fn expire_sessions(shared: Arc<Shared>, shutdown: CancellationToken) {
    let every = Duration::from_secs((shared.config.session_idle_expiry_s / 2).clamp(1, 60));
    loop {
        tokio::select! {
            _ = shutdown.cancelled() => return,
            _ = tokio::time::sleep(every) => {}
        }
        let now_ns = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos() as i128);
        let n = shared.expire_idle(now_ns);
        if n > 0 {
            tracing::info!(expired = n, "idle UAV sessions removed");
        }
    }
}

/// Serves the xApp on `listeners` until `shutdown` is cancelled, then drains for at most
/// [`SHUTDOWN_GRACE`].
pub async fn run(
    shared: Arc<Shared>,
    listeners: Listeners,
    shutdown: CancellationToken,
) -> Result<(), XappError> {
    let ready = Arc::new(AtomicBool::new(false));
    let grpc_addr = listeners
        .grpc
        .local_addr()
        .map_err(|source| XappError::Listener {
            which: "grpc_listen",
            source,
        })?;
    let http_addr = listeners
        .http
        .local_addr()
        .map_err(|source| XappError::Listener {
            which: "http_listen",
            source,
        })?;

    // The xApp serves no E2 itself (it is a client of E2T): the gRPC listener carries the
    // standard health service (overall status "" SERVING while the listener runs) and
    // reflection.
    let (_health, health_service) = tonic_health::server::health_reporter();
    let reflection = || {
        tonic_reflection::server::Builder::configure()
            .register_encoded_file_descriptor_set(tonic_health::pb::FILE_DESCRIPTOR_SET)
    };
    let reflection_v1 = reflection().build_v1()?;
    let reflection_v1alpha = reflection().build_v1alpha()?;
    let security = security::Security::load(&shared.config)?;
    e2t::check(&shared)?;
    let keepalive = Duration::from_secs(shared.config.e2_keepalive_s);
    let mut builder = tonic::transport::Server::builder();
    if let Some(tls) = security.grpc_tls.clone() {
        builder = builder.tls_config(tls).map_err(XappError::Tls)?;
    }
    let grpc = builder
        .tcp_nodelay(true)
        // A peer lost without FIN is found by HTTP/2 pings (and TCP keepalive probes) instead
        // of staying "connected" for ever.
        .http2_keepalive_interval(Some(keepalive))
        .http2_keepalive_timeout(Some(Duration::from_secs(10)))
        .tcp_keepalive(Some(keepalive))
        .add_service(health_service)
        .add_service(reflection_v1)
        .add_service(reflection_v1alpha)
        .serve_with_incoming_shutdown(
            TcpListenerStream::new(listeners.grpc),
            shutdown.clone().cancelled_owned(),
        );
    let app = a1::app(a1::AppState {
        shared: shared.clone(),
        ready: ready.clone(),
        api_token: security.api_token.clone(),
    });
    let http = http::serve(
        listeners.http,
        app,
        shared.clone(),
        security.http_tls.clone(),
        shutdown.clone(),
    );
    tracing::info!(
        grpc = %grpc_addr,
        e2t = shared.config.e2t_address.as_deref().unwrap_or("-"),
        http = %http_addr,
        policy = shared.policy.as_str(),
        tls = security.http_tls.is_some(),
        e2t_tls = shared.config.e2t_ca_file.is_some(),
        grpc_mtls = shared.config.grpc_client_ca_file.is_some(),
        api_token = security.api_token.is_some(),
        model = shared.model().map(|m| m.label()).unwrap_or("-"),
        "uav-handover xApp serving"
    );
    ready.store(true, Ordering::Release);
    tokio::spawn(expire_sessions(shared.clone(), shutdown.clone()));
    // The E2T client (SD-RAN), when configured: it ends with the token.
    let e2t_client = tokio::spawn(e2t::run(shared.clone(), shutdown.clone()));
    // Sessions and counters every `state_snapshot_ms`; the radio map, when it changed, every
    // `map_snapshot_ms`; both once more on shutdown.
    let snapshots = tokio::spawn(save_periodically(
        shared.clone(),
        shutdown.clone(),
        Duration::from_millis(shared.config.state_snapshot_ms),
        "state snapshot",
        Shared::snapshot,
    ));
    let map_snapshots = tokio::spawn(save_periodically(
        shared.clone(),
        shutdown.clone(),
        Duration::from_millis(shared.config.map_snapshot_ms),
        "radio map snapshot",
        Shared::snapshot_map,
    ));
    let mut grpc = tokio::spawn(grpc);
    let mut http = tokio::spawn(http);
    type Done = Result<Result<(), String>, tokio::task::JoinError>;
    let (mut grpc_done, mut http_done): (Option<Done>, Option<Done>) = (None, None);
    // Either server ending first ends the xApp (readiness must not lie); so does the token.
    tokio::select! {
        biased;
        _ = shutdown.cancelled() => {}
        r = &mut grpc => grpc_done = Some(r.map(|x| x.map_err(|e| e.to_string()))),
        r = &mut http => http_done = Some(r.map(|x| x.map_err(|e| e.to_string()))),
    }
    let by_caller = shutdown.is_cancelled();
    ready.store(false, Ordering::Release);
    shutdown.cancel();
    let drain = async {
        if grpc_done.is_none() {
            grpc_done = Some(grpc.await.map(|x| x.map_err(|e| e.to_string())));
        }
        if http_done.is_none() {
            http_done = Some(http.await.map(|x| x.map_err(|e| e.to_string())));
        }
    };
    if tokio::time::timeout(SHUTDOWN_GRACE, drain).await.is_err() {
        tracing::warn!("shutdown grace period over; stopping anyway");
    }
    match tokio::time::timeout(SHUTDOWN_GRACE, e2t_client).await {
        Ok(Ok(Err(e))) => tracing::warn!("E2T client: {e}"),
        Ok(Err(e)) => tracing::warn!("E2T client task failed: {e}"),
        _ => {}
    }
    // The last snapshot, after the streams have drained.
    let _ = snapshots.await;
    let _ = map_snapshots.await;
    for (which, done) in [("gRPC server", grpc_done), ("HTTP server", http_done)] {
        match done {
            Some(Ok(Err(detail))) => return Err(XappError::Serve { which, detail }),
            Some(Err(source)) => return Err(XappError::Task { which, source }),
            Some(Ok(Ok(()))) if !by_caller => return Err(XappError::Stopped { which }),
            _ => {}
        }
    }
    Ok(())
}
