//! Serving the HTTP side (axum's router over hyper), with what `axum::serve` does not offer: a
//! header-read timeout (a client that has not sent its headers within
//! `http_header_read_timeout_ms` is closed, so slow-header connections cannot pile up), a cap on
//! open connections (`max_http_connections`; more are closed on accept and counted), a write
//! timeout (a response the client stops reading for `http_write_timeout_ms` ends the
//! connection, counted: clients that never read cannot hold the connection slots), and a
//! graceful drain of the open connections on shutdown.

use std::future::Future;
use std::io;
use std::pin::Pin;
use std::sync::Arc;
use std::task::{Context, Poll};
use std::time::Duration;

use axum::Router;
use hyper_util::rt::{TokioIo, TokioTimer};
use hyper_util::server::graceful::GracefulShutdown;
use hyper_util::service::TowerToHyperService;
use prometheus_client::metrics::{counter::Counter, family::Family};
use tokio::io::{AsyncRead, AsyncWrite, ReadBuf};
use tokio::net::TcpListener;
use tokio::sync::Semaphore;
use tokio_util::sync::CancellationToken;

use crate::xapp::metrics::{ConnectionRefused, Metrics, Reason};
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
    let write_timeout = Duration::from_millis(c.http_write_timeout_ms);
    let permits = Arc::new(Semaphore::new(c.max_http_connections));
    let per_peer = Arc::new(PeerSlots::new(c.max_http_connections_per_peer));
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
        let Some(peer_slot) = per_peer.take(peer.ip()) else {
            Metrics::reason(
                &shared.metrics.connections_refused,
                ConnectionRefused::MaxHttpConnectionsPerPeer,
            );
            drop(stream);
            continue;
        };
        let Ok(permit) = permits.clone().try_acquire_owned() else {
            Metrics::reason(
                &shared.metrics.connections_refused,
                ConnectionRefused::MaxHttpConnections,
            );
            drop(stream);
            continue;
        };
        let permit = (permit, peer_slot);
        let _ = stream.set_nodelay(true);
        let stream = WriteStall::new(
            stream,
            write_timeout,
            shared.metrics.connections_refused.clone(),
        );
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

/// Connections open per peer address, each at most `max` (`max_http_connections_per_peer`):
/// one client dripping bodies or headers cannot hold every slot, and the kubelet's probes,
/// from the node's address, find one.
struct PeerSlots {
    open: std::sync::Mutex<std::collections::HashMap<std::net::IpAddr, usize>>,
    max: usize,
}

/// One connection's place in [`PeerSlots`], given back on drop.
struct PeerSlot {
    slots: Arc<PeerSlots>,
    ip: std::net::IpAddr,
}

impl PeerSlots {
    fn new(max: usize) -> Self {
        PeerSlots {
            open: Default::default(),
            max,
        }
    }

    /// A place for a connection from `ip`, if it holds fewer than `max`.
    fn take(self: &Arc<Self>, ip: std::net::IpAddr) -> Option<PeerSlot> {
        let mut open = crate::xapp::session_store::lock(&self.open);
        let n = open.entry(ip).or_insert(0);
        if *n >= self.max {
            return None;
        }
        *n += 1;
        Some(PeerSlot {
            slots: self.clone(),
            ip,
        })
    }
}

impl Drop for PeerSlot {
    fn drop(&mut self) {
        let mut open = crate::xapp::session_store::lock(&self.slots.open);
        if let Some(n) = open.get_mut(&self.ip) {
            *n -= 1;
            if *n == 0 {
                open.remove(&self.ip);
            }
        }
    }
}

/// A connection whose writes may stay pending at most `limit`: a write or flush that cannot
/// progress that long (the client stopped reading, its window is full) fails with `TimedOut`,
/// which ends the connection; counted once as `http-write-timeout`. Reads are not bounded here
/// (the header-read timeout bounds a request's start).
struct WriteStall<S> {
    inner: S,
    limit: Duration,
    stalled: Option<Pin<Box<tokio::time::Sleep>>>,
    refused: Option<Family<Reason<ConnectionRefused>, Counter>>,
}

impl<S> WriteStall<S> {
    fn new(inner: S, limit: Duration, refused: Family<Reason<ConnectionRefused>, Counter>) -> Self {
        WriteStall {
            inner,
            limit,
            stalled: None,
            refused: Some(refused),
        }
    }

    /// What the inner write, flush or shutdown answered: done ends a stall; pending starts
    /// (or keeps) the stall clock, and past `limit` it fails.
    fn track<T>(
        &mut self,
        cx: &mut Context<'_>,
        polled: Poll<io::Result<T>>,
    ) -> Poll<io::Result<T>> {
        if polled.is_ready() {
            self.stalled = None;
            return polled;
        }
        let limit = self.limit;
        let sleep = self
            .stalled
            .get_or_insert_with(|| Box::pin(tokio::time::sleep(limit)));
        match sleep.as_mut().poll(cx) {
            Poll::Pending => Poll::Pending,
            Poll::Ready(()) => {
                if let Some(f) = self.refused.take() {
                    Metrics::reason(&f, ConnectionRefused::HttpWriteTimeout);
                }
                Poll::Ready(Err(io::Error::new(
                    io::ErrorKind::TimedOut,
                    "the client stopped reading (http_write_timeout_ms)",
                )))
            }
        }
    }
}

impl<S: AsyncRead + Unpin> AsyncRead for WriteStall<S> {
    fn poll_read(
        self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &mut ReadBuf<'_>,
    ) -> Poll<io::Result<()>> {
        Pin::new(&mut self.get_mut().inner).poll_read(cx, buf)
    }
}

impl<S: AsyncWrite + Unpin> AsyncWrite for WriteStall<S> {
    fn poll_write(
        self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &[u8],
    ) -> Poll<io::Result<usize>> {
        let this = self.get_mut();
        let polled = Pin::new(&mut this.inner).poll_write(cx, buf);
        this.track(cx, polled)
    }

    fn poll_write_vectored(
        self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        bufs: &[io::IoSlice<'_>],
    ) -> Poll<io::Result<usize>> {
        let this = self.get_mut();
        let polled = Pin::new(&mut this.inner).poll_write_vectored(cx, bufs);
        this.track(cx, polled)
    }

    fn is_write_vectored(&self) -> bool {
        self.inner.is_write_vectored()
    }

    fn poll_flush(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        let this = self.get_mut();
        let polled = Pin::new(&mut this.inner).poll_flush(cx);
        this.track(cx, polled)
    }

    fn poll_shutdown(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        let this = self.get_mut();
        let polled = Pin::new(&mut this.inner).poll_shutdown(cx);
        this.track(cx, polled)
    }
}
