//! Serving the HTTP side (axum's router over hyper), with what `axum::serve` does not offer: a
//! header-read timeout (a client that has not sent its headers within
//! `http_header_read_timeout_ms` is closed, so slow-header connections cannot pile up), a cap on
//! open connections (`max_http_connections`; more are closed on accept and counted), and a
//! graceful drain of the open connections on shutdown.

use std::sync::Arc;
use std::time::Duration;

use axum::Router;
use hyper_util::rt::{TokioIo, TokioTimer};
use hyper_util::server::graceful::GracefulShutdown;
use hyper_util::service::TowerToHyperService;
use tokio::net::TcpListener;
use tokio::sync::Semaphore;
use tokio_util::sync::CancellationToken;

use crate::xapp::metrics::Metrics;
use crate::xapp::state::Shared;

/// Serves `app` on `listener` until `shutdown` fires, then waits for the open connections to
/// finish their requests (the caller bounds the wait).
pub async fn serve(
    listener: TcpListener,
    app: Router,
    shared: Arc<Shared>,
    tls: Option<tokio_rustls::TlsAcceptor>,
    shutdown: CancellationToken,
) -> Result<(), std::io::Error> {
    let c = &shared.config;
    let header_timeout = Duration::from_millis(c.http_header_read_timeout_ms);
    let permits = Arc::new(Semaphore::new(c.max_http_connections));
    let graceful = GracefulShutdown::new();
    loop {
        let (stream, peer) = tokio::select! {
            _ = shutdown.cancelled() => break,
            r = listener.accept() => match r {
                Ok(x) => x,
                Err(e) => {
                    // Out of file descriptors and the like: the listener itself is fine.
                    tracing::warn!("HTTP accept failed: {e}");
                    tokio::time::sleep(Duration::from_millis(50)).await;
                    continue;
                }
            },
        };
        let Ok(permit) = permits.clone().try_acquire_owned() else {
            Metrics::reason(&shared.metrics.connections_refused, "max-http-connections");
            drop(stream);
            continue;
        };
        let _ = stream.set_nodelay(true);
        let service = TowerToHyperService::new(app.clone());
        let builder = {
            let mut b = hyper::server::conn::http1::Builder::new();
            b.timer(TokioTimer::new())
                .header_read_timeout(header_timeout);
            b
        };
        match &tls {
            None => {
                let conn = graceful.watch(builder.serve_connection(TokioIo::new(stream), service));
                tokio::spawn(async move {
                    if let Err(e) = conn.await {
                        tracing::debug!(%peer, "HTTP connection ended: {e}");
                    }
                    drop(permit);
                });
            }
            Some(acceptor) => {
                let acceptor = acceptor.clone();
                let watcher = graceful.watcher();
                tokio::spawn(async move {
                    // The handshake is bounded like the headers are.
                    let tls = tokio::time::timeout(header_timeout, acceptor.accept(stream)).await;
                    let stream = match tls {
                        Ok(Ok(s)) => s,
                        Ok(Err(e)) => {
                            tracing::debug!(%peer, "TLS handshake failed: {e}");
                            return;
                        }
                        Err(_) => return,
                    };
                    let conn =
                        watcher.watch(builder.serve_connection(TokioIo::new(stream), service));
                    if let Err(e) = conn.await {
                        tracing::debug!(%peer, "HTTPS connection ended: {e}");
                    }
                    drop(permit);
                });
            }
        }
    }
    graceful.shutdown().await;
    Ok(())
}
