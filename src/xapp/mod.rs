//! The xApp service: a client of SD-RAN's E2T (subscriptions to E2SM-KPM reports, E2SM-RC
//! handover controls, [`ric::e2t`]), an HTTP endpoint (axum) for A1-EI flight plans, REST
//! views, health and metrics, and a gRPC listener for the standard health and reflection
//! services.
//!
//! - [`config`]: the configuration and its layers; [`error`]: why the xApp cannot start.
//! - [`state`]: the shared state, built once: the policy and its artefacts, the cell table,
//!   the flight-plan lifecycle.
//! - [`session_store`]: the sessions by UE id (sharded) and what they hold.
//! - [`sessions`]: one UAV's session (its plan, policy, position on the plan, view).
//! - [`commands`]: one UAV's command state machine, applied live and on replay.
//! - [`control`]: the decision loop, one worker per E2 node (network-free, wire-free).
//! - [`ric`]: the RIC adapters (SD-RAN's E2T: subscriptions, controls).
//! - [`nodes`]: the node registry and the peer-log budget.
//! - [`replicas`]: this process as one of several replicas over Redis (`redis_address`): the
//!   node leases it holds, the plans the others took.
//! - [`durable`]: the state file and the journal together: commit, snapshot, restore;
//!   [`store`] (redb) and [`journal`] (write-ahead) underneath.
//! - [`a1`]: the HTTP routes; [`http`]: the HTTP server and its limits; [`security`]: TLS
//!   and the API token; [`metrics`]: the Prometheus metrics.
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
pub mod commands;
pub mod config;
pub mod control;
pub mod durable;
pub mod error;
pub mod http;
pub mod journal;
pub mod metrics;
pub mod nodes;
pub mod replicas;
pub mod ric;
pub mod security;
pub mod session_store;
pub mod sessions;
pub mod state;
pub mod store;

pub use config::XappConfig;
pub use error::XappError;
pub use nodes::NodeInfo;
pub use ric::e2t;
pub use state::Shared;

use metrics::{ConnectionRefused, Metrics};

/// How long shutdown waits, in all, for the servers to drain, the E2T client to unsubscribe and
/// the last snapshots.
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

/// Most connections the gRPC listener (health, reflection) holds at once.
pub const GRPC_CONNECTIONS: usize = 64;
/// Most streams one gRPC connection may open at once.
pub const GRPC_STREAMS: u32 = 16;

/// A gRPC connection holding its place under [`GRPC_CONNECTIONS`].
mod capped {
    use std::pin::Pin;
    use std::task::{Context, Poll};

    use tokio::io::{AsyncRead, AsyncWrite, ReadBuf};
    use tokio::net::TcpStream;
    use tonic::transport::server::{Connected, TcpConnectInfo};

    /// The connection and its permit (released when hyper drops the connection).
    pub struct Capped {
        inner: TcpStream,
        _permit: tokio::sync::OwnedSemaphorePermit,
    }

    impl Capped {
        pub fn new(inner: TcpStream, permit: tokio::sync::OwnedSemaphorePermit) -> Self {
            Capped {
                inner,
                _permit: permit,
            }
        }
    }

    impl Connected for Capped {
        type ConnectInfo = TcpConnectInfo;
        fn connect_info(&self) -> TcpConnectInfo {
            self.inner.connect_info()
        }
    }

    impl AsyncRead for Capped {
        fn poll_read(
            self: Pin<&mut Self>,
            cx: &mut Context<'_>,
            buf: &mut ReadBuf<'_>,
        ) -> Poll<std::io::Result<()>> {
            Pin::new(&mut self.get_mut().inner).poll_read(cx, buf)
        }
    }

    impl AsyncWrite for Capped {
        fn poll_write(
            self: Pin<&mut Self>,
            cx: &mut Context<'_>,
            buf: &[u8],
        ) -> Poll<std::io::Result<usize>> {
            Pin::new(&mut self.get_mut().inner).poll_write(cx, buf)
        }
        fn poll_flush(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<std::io::Result<()>> {
            Pin::new(&mut self.get_mut().inner).poll_flush(cx)
        }
        fn poll_shutdown(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<std::io::Result<()>> {
            Pin::new(&mut self.get_mut().inner).poll_shutdown(cx)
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

/// Serves the xApp on `listeners` until `shutdown` is cancelled, then drains, unsubscribes and
/// writes the last snapshots within [`SHUTDOWN_GRACE`] in all.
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
    ric::oransc::check(&shared)?;
    let keepalive = Duration::from_secs(shared.config.e2_keepalive_s);
    let mut builder = tonic::transport::Server::builder();
    if let Some(tls) = security.grpc_tls.clone() {
        builder = builder.tls_config(tls).map_err(XappError::Tls)?;
    }
    // At most GRPC_CONNECTIONS connections of GRPC_STREAMS streams each (50 connections of
    // 1,000 `Health/Watch` streams took 276 MB): more connections are closed on accept.
    let grpc_permits = Arc::new(tokio::sync::Semaphore::new(GRPC_CONNECTIONS));
    let refused = shared.metrics.connections_refused.clone();
    let incoming = tokio_stream::StreamExt::filter_map(
        TcpListenerStream::new(listeners.grpc),
        move |accepted| match accepted {
            Ok(stream) => match grpc_permits.clone().try_acquire_owned() {
                Ok(permit) => Some(Ok(capped::Capped::new(stream, permit))),
                Err(_) => {
                    Metrics::reason(&refused, ConnectionRefused::MaxGrpcConnections);
                    None
                }
            },
            Err(e) => Some(Err(e)),
        },
    );
    let grpc = builder
        .max_concurrent_streams(Some(GRPC_STREAMS))
        .tcp_nodelay(true)
        // A peer lost without FIN is found by HTTP/2 pings (and TCP keepalive probes) instead
        // of staying "connected" for ever.
        .http2_keepalive_interval(Some(keepalive))
        .http2_keepalive_timeout(Some(Duration::from_secs(10)))
        .tcp_keepalive(Some(keepalive))
        .add_service(health_service)
        .add_service(reflection_v1)
        .add_service(reflection_v1alpha)
        .serve_with_incoming_shutdown(incoming, shutdown.clone().cancelled_owned());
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
    // Plaintext and open writes are right for a loopback demo or a container behind its
    // NetworkPolicy; on any other address, say so once.
    let exposed = [grpc_addr, http_addr].iter().any(|a| !a.ip().is_loopback());
    if exposed && (security.http_tls.is_none() || security.api_token.is_none()) {
        tracing::warn!(
            grpc = %grpc_addr,
            http = %http_addr,
            tls = security.http_tls.is_some(),
            api_token = security.api_token.is_some(),
            "listening beyond loopback without TLS (tls_cert_file) or without a write token \
             (api_token_file): anyone who reaches these ports can read, and without a token \
             post or delete flight plans; fine behind a NetworkPolicy, as deploy/ sets one"
        );
    }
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
    // Several replicas (`redis_address`): the node leases and the plan exchange; the leases
    // are given back when the token fires.
    let replica = tokio::spawn(replicas::run(shared.clone(), shutdown.clone()));
    // The O-RAN SC adapter (RMR, E2AP, subscription and E2 managers), when `ric = "oran-sc"`.
    let oransc_client = tokio::spawn(ric::oransc::run(shared.clone(), shutdown.clone()));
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
    type BoxError = Box<dyn std::error::Error + Send + Sync>;
    let boxed = |r: Result<Result<(), tonic::transport::Error>, tokio::task::JoinError>| {
        r.map(|x| x.map_err(BoxError::from))
    };
    let mut grpc = tokio::spawn(grpc);
    let mut http = tokio::spawn(http);
    type Done = Result<Result<(), BoxError>, tokio::task::JoinError>;
    let (mut grpc_done, mut http_done): (Option<Done>, Option<Done>) = (None, None);
    // Either server ending first ends the xApp (readiness must not lie); so does the token.
    tokio::select! {
        biased;
        _ = shutdown.cancelled() => {}
        r = &mut grpc => grpc_done = Some(boxed(r)),
        r = &mut http => http_done = Some(r.map(|x| x.map_err(BoxError::from))),
    }
    let by_caller = shutdown.is_cancelled();
    ready.store(false, Ordering::Release);
    shutdown.cancel();
    // One grace period for everything that follows: the servers' drain, the E2T client's
    // unsubscribing, the last snapshots. What is not done by then is abandoned (a stalled
    // snapshot's blocking thread dies with the process; the journal holds what it would have).
    let deadline = tokio::time::Instant::now() + SHUTDOWN_GRACE;
    let drain = async {
        if grpc_done.is_none() {
            grpc_done = Some(boxed(grpc.await));
        }
        if http_done.is_none() {
            http_done = Some(http.await.map(|x| x.map_err(BoxError::from)));
        }
    };
    if tokio::time::timeout_at(deadline, drain).await.is_err() {
        tracing::warn!("shutdown grace period over while the servers drained; stopping anyway");
    }
    match tokio::time::timeout_at(deadline, e2t_client).await {
        Ok(Ok(Err(e))) => tracing::warn!("E2T client: {e}"),
        Ok(Err(e)) => tracing::warn!("E2T client task failed: {e}"),
        _ => {}
    }
    match tokio::time::timeout_at(deadline, oransc_client).await {
        Ok(Ok(Err(e))) => tracing::warn!("O-RAN SC adapter: {e}"),
        Ok(Err(e)) => tracing::warn!("O-RAN SC adapter task failed: {e}"),
        _ => {}
    }
    if tokio::time::timeout_at(deadline, replica).await.is_err() {
        tracing::warn!("shutdown grace period over before the node leases were given back");
    }
    // Several replicas: the fleet's counters get what the E2 clients counted last.
    if tokio::time::timeout_at(deadline, replicas::last_counter_sync(&shared))
        .await
        .is_err()
    {
        tracing::warn!("shutdown grace period over before the fleet's counters were synced");
    }
    // The last snapshot, after the streams have drained.
    let last = async {
        let _ = snapshots.await;
        let _ = map_snapshots.await;
    };
    if tokio::time::timeout_at(deadline, last).await.is_err() {
        tracing::warn!(
            "shutdown grace period over before the last snapshot was written; the journal \
             holds the commands since the previous one"
        );
    }
    for (which, done) in [("gRPC server", grpc_done), ("HTTP server", http_done)] {
        match done {
            Some(Ok(Err(source))) => return Err(XappError::Serve { which, source }),
            Some(Err(source)) => return Err(XappError::Task { which, source }),
            Some(Ok(Ok(()))) if !by_caller => return Err(XappError::Stopped { which }),
            _ => {}
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;

    #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
    async fn shutdown_keeps_its_grace_period_when_the_last_snapshot_stalls() {
        let dir = tempfile::tempdir().unwrap();
        let config = XappConfig {
            policy: "a3".into(),
            state_dir: Some(dir.path().to_path_buf()),
            ..XappConfig::default()
        };
        let shared = Shared::new(config, Scenario::default_scenario(), None).unwrap();
        let listeners = Listeners {
            grpc: TcpListener::bind("127.0.0.1:0").await.unwrap(),
            http: TcpListener::bind("127.0.0.1:0").await.unwrap(),
        };
        let token = CancellationToken::new();
        let running = tokio::spawn(run(shared.clone(), listeners, token.clone()));
        tokio::time::sleep(Duration::from_millis(200)).await;
        // A snapshot that cannot finish (a disk that stopped answering): every snapshot takes
        // this lock, held by a thread until the test ends.
        let (release, released) = std::sync::mpsc::channel::<()>();
        let (held_tx, held) = std::sync::mpsc::channel::<()>();
        let sh = shared.clone();
        let staller = std::thread::spawn(move || {
            let d = sh.durable.as_ref().expect("a state_dir");
            let _stall = crate::xapp::session_store::lock(&d.snapshotting);
            let _ = held_tx.send(());
            let _ = released.recv();
        });
        held.recv().unwrap();
        let t = std::time::Instant::now();
        token.cancel();
        let ended = tokio::time::timeout(SHUTDOWN_GRACE * 2, running).await;
        let took = t.elapsed();
        release.send(()).unwrap();
        staller.join().unwrap();
        assert!(
            ended.is_ok(),
            "run did not return within twice its grace period"
        );
        assert!(
            took < SHUTDOWN_GRACE + Duration::from_secs(1),
            "shutdown took {took:?}, the grace is {SHUTDOWN_GRACE:?}"
        );
    }
}
