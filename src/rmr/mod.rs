//! RMR, the RIC Message Router of O-RAN SC's Near-RT RIC, in Rust: wire-compatible with
//! librmr's SI95 transport (4.9.4), written from its documented format
//! (`docs/oran-sc/rmr-wire.md`), not from its code.
//!
//! An [`Rmr`] endpoint listens on its data port (4560 by default), sends by message type
//! through its [route table](route) (a static seed file, as `RMR_SEED_RT` with
//! `RMR_RTG_SVC=-1`, or tables the routing manager pushes to the route port, 4561), answers
//! to the sender of a message ([`Rmr::rts`]: a connection to its `src`, else the connection it
//! came on), and answers health checks (type 100 with 101 `OK\n`, as O-RAN SC's xApp
//! framework does). Every connection is read in its own task: a frame whose length cannot be
//! trusted ends that connection only; a sound frame with a bad header is dropped and counted.
//!
//! What peers can make an endpoint hold is bounded in bytes, not in messages
//! ([`RmrConfig::budget`]): a frame's bytes are held from its length word until the
//! application drops it ([`Received::held`]); a frame that finds no room is read past and shed
//! (its connection goes on), one that stays partial past the budget's deadline ends its
//! connection, and at most [`RmrConfig::max_connections`] peers connect. The queue to the
//! application never blocks a reader: a slow consumer sheds, it does not stall the
//! connections its answers would come on.
//!
//! - [`frame`]: one message's bytes.
//! - [`route`]: the route table and its record format.

pub mod frame;
pub mod route;

use std::collections::HashMap;
use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, RwLock};
use std::time::{Duration, SystemTime};

use thiserror::Error;
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::tcp::{OwnedReadHalf, OwnedWriteHalf};
use tokio::net::{TcpListener, TcpStream};
use tokio::sync::mpsc;

pub use crate::budget::{HeldMessage, ReceiveBudget};
pub use frame::{FrameError, Message};
pub use route::{RouteError, RouteTable};

/// Message types (`RIC_message_types.h` of ric-plt-lib-rmr; `docs/oran-sc/rmr-wire.md` §5).
pub mod mtype {
    /// Routing manager to RMR: route table records.
    pub const RMRRM_TABLE_DATA: i32 = 20;
    /// RMR to routing manager: a request for a table.
    pub const RMRRM_REQ_TABLE: i32 = 21;
    /// RMR to routing manager: a table's acknowledgement.
    pub const RMRRM_TABLE_STATE: i32 = 22;
    /// Health check request.
    pub const RIC_HEALTH_CHECK_REQ: i32 = 100;
    /// Health check response.
    pub const RIC_HEALTH_CHECK_RESP: i32 = 101;
    /// E2AP RIC Subscription Request (the subscription manager to e2term).
    pub const RIC_SUB_REQ: i32 = 12010;
    /// E2AP RIC Subscription Response.
    pub const RIC_SUB_RESP: i32 = 12011;
    /// E2AP RIC Subscription Failure.
    pub const RIC_SUB_FAILURE: i32 = 12012;
    /// E2AP RIC Subscription Delete Request.
    pub const RIC_SUB_DEL_REQ: i32 = 12020;
    /// E2AP RIC Subscription Delete Response.
    pub const RIC_SUB_DEL_RESP: i32 = 12021;
    /// E2AP RIC Control Request (xApp to e2term).
    pub const RIC_CONTROL_REQ: i32 = 12040;
    /// E2AP RIC Control Acknowledge.
    pub const RIC_CONTROL_ACK: i32 = 12041;
    /// E2AP RIC Control Failure.
    pub const RIC_CONTROL_FAILURE: i32 = 12042;
    /// E2AP RIC Indication (e2term to xApp).
    pub const RIC_INDICATION: i32 = 12050;
}

/// The RMR data port librmr listens on by default (`DEF_COMM_PORT`).
pub const DEFAULT_DATA_PORT: u16 = 4560;
/// The route port the routing manager pushes tables to (`DEF_CTL_PORT`).
pub const DEFAULT_ROUTE_PORT: u16 = 4561;

/// What an RMR endpoint could not do.
#[derive(Debug, Error)]
pub enum RmrError {
    /// A port could not be bound.
    #[error("RMR cannot listen on {addr} ({key}): {source}")]
    Bind {
        /// The address.
        addr: SocketAddr,
        /// The configuration key naming it.
        key: &'static str,
        /// The cause.
        source: std::io::Error,
    },
    /// The seed route table could not be read or parsed.
    #[error("RMR seed route table {path} (rmr.seed_route_table): {why}")]
    Seed {
        /// The file.
        path: PathBuf,
        /// What was wrong.
        why: String,
    },
    /// No route for the message.
    #[error(
        "no RMR route for message type {mtype} (sub_id {sub_id}, meid {meid:?}): add one to the route table"
    )]
    NoRoute {
        /// Its type.
        mtype: i32,
        /// Its subscription id.
        sub_id: i32,
        /// Its MEID.
        meid: String,
    },
    /// The message does not fit a frame.
    #[error(transparent)]
    Frame(#[from] FrameError),
    /// No destination took the message.
    #[error("RMR send of type {mtype} to {to} failed: {source}")]
    Send {
        /// Its type.
        mtype: i32,
        /// The endpoint.
        to: String,
        /// The cause.
        source: std::io::Error,
    },
}

/// An endpoint's settings (the `rmr.*` configuration keys).
#[derive(Debug, Clone)]
pub struct RmrConfig {
    /// Where the data port listens (`rmr.listen`, default `0.0.0.0:4560`).
    pub listen: SocketAddr,
    /// This endpoint's `host:port` as peers reach it (`rmr.source`; the `src` of what it
    /// sends, where answers come back). Empty: the data listener's address.
    pub source: String,
    /// Where the route port listens for the routing manager (`rmr.route_listen`); `None`
    /// runs from the seed table alone (librmr's `RMR_RTG_SVC=-1`).
    pub route_listen: Option<SocketAddr>,
    /// The static route table file (`rmr.seed_route_table`, librmr's `RMR_SEED_RT`).
    pub seed: Option<PathBuf>,
    /// How often the seed file is checked for changes (librmr re-reads it every 60 s).
    pub seed_reload: Duration,
    /// The largest frame accepted, bytes (`rmr.max_message_bytes`); a longer one ends its
    /// connection.
    pub max_message_bytes: usize,
    /// The bytes of frames arriving and waiting for the application, over every connection
    /// (each frame counted with [`MESSAGE_OVERHEAD`]), and how long one may stay partial. The
    /// xApp shares its `e2_receive_buffer_bytes` budget here.
    pub budget: Arc<ReceiveBudget>,
    /// Inbound connections open at once; one more is closed at accept.
    pub max_connections: usize,
    /// Told of what the endpoint refused, as it happens (the xApp counts it in its metrics).
    pub observer: Option<Observer>,
    /// Connect timeout to an endpoint.
    pub connect_timeout: Duration,
    /// Answer health checks (type 100) here rather than handing them on.
    pub answer_health_checks: bool,
}

impl Default for RmrConfig {
    fn default() -> Self {
        RmrConfig {
            listen: SocketAddr::from(([0, 0, 0, 0], DEFAULT_DATA_PORT)),
            source: String::new(),
            route_listen: None,
            seed: None,
            seed_reload: Duration::from_secs(60),
            max_message_bytes: 16 << 20,
            budget: Arc::new(ReceiveBudget::new(64 << 20, Duration::from_secs(10))),
            max_connections: 256,
            observer: None,
            connect_timeout: Duration::from_secs(2),
            answer_health_checks: true,
        }
    }
}

/// The largest read buffer a connection keeps between frames (outside the budget).
const KEPT_BUFFER_BYTES: usize = 256 << 10;

/// Bytes each held frame counts beyond its length: the message's own allocations (its
/// strings, its queue slot).
pub const MESSAGE_OVERHEAD: usize = 512;

/// What an endpoint refused, for its [`Observer`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RmrEvent {
    /// A length that cannot delimit a frame ended its connection.
    StreamEnded,
    /// A sound frame with a bad header was dropped.
    BadFrame,
    /// A frame found no room in the budget: it was read past and dropped (its type when its
    /// header came; `None` when the connection ended first).
    Shed {
        /// The frame's message type.
        mtype: Option<i32>,
    },
    /// A frame stayed partial past the budget's deadline: its connection ended.
    Deadline,
    /// An inbound connection over [`RmrConfig::max_connections`] was closed.
    ConnectionRefused,
}

/// Where an endpoint reports its [`RmrEvent`]s.
#[derive(Clone)]
pub struct Observer(pub Arc<dyn Fn(RmrEvent) + Send + Sync>);

impl std::fmt::Debug for Observer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Observer(..)")
    }
}

/// A received message and the connection it came on.
#[derive(Debug)]
pub struct Received {
    /// The message.
    pub msg: Message,
    /// The connection it came on (for [`Rmr::rts`]'s fallback).
    pub via: u64,
    /// Its place in [`RmrConfig::budget`], given back when the message is dropped (or
    /// earlier, by dropping this).
    pub held: Option<HeldMessage>,
}

/// Counters of one endpoint.
#[derive(Debug, Default)]
pub struct RmrStats {
    /// Frames received and handed on or answered.
    pub received: AtomicU64,
    /// Frames sent.
    pub sent: AtomicU64,
    /// Frames dropped for a bad header (the connection went on).
    pub bad_frames: AtomicU64,
    /// Connections ended by a frame that could not be delimited.
    pub streams_ended: AtomicU64,
    /// Health checks answered.
    pub health_checks: AtomicU64,
    /// Sends without a route.
    pub no_route: AtomicU64,
    /// Route tables (and MEID maps) installed.
    pub tables: AtomicU64,
    /// Frames shed for want of room in the budget.
    pub shed: AtomicU64,
    /// Connections ended by a frame partial past the deadline.
    pub deadlines: AtomicU64,
    /// Inbound connections closed at `max_connections`.
    pub refused_connections: AtomicU64,
}

type Writer = Arc<tokio::sync::Mutex<OwnedWriteHalf>>;

struct Inner {
    cfg: RmrConfig,
    source: String,
    srcip: String,
    table: RwLock<Arc<RouteTable>>,
    ready: std::sync::atomic::AtomicBool,
    builder: Mutex<route::Builder>,
    /// Outbound connections by endpoint name.
    out: tokio::sync::Mutex<HashMap<String, Writer>>,
    /// Every open connection's writer by id (the fallback of return-to-sender).
    conns: Mutex<HashMap<u64, Writer>>,
    next_conn: AtomicU64,
    /// Inbound connections open.
    inbound: AtomicUsize,
    tx: mpsc::UnboundedSender<Received>,
    stats: RmrStats,
    /// Ends the listeners and every connection's reader ([`Rmr::shutdown`]).
    stop: tokio_util::sync::CancellationToken,
}

/// An RMR endpoint (cheap to clone).
#[derive(Clone)]
pub struct Rmr {
    inner: Arc<Inner>,
    local: SocketAddr,
    route_local: Option<SocketAddr>,
}

#[derive(Clone, Copy, PartialEq)]
enum Role {
    Data,
    Route,
}

impl Rmr {
    /// Binds the data port (and the route port when configured), loads the seed table, and
    /// starts reading; received messages arrive on the returned channel.
    pub async fn start(
        cfg: RmrConfig,
    ) -> Result<(Rmr, mpsc::UnboundedReceiver<Received>), RmrError> {
        let listener = TcpListener::bind(cfg.listen)
            .await
            .map_err(|source| RmrError::Bind {
                addr: cfg.listen,
                key: "rmr.listen",
                source,
            })?;
        Self::start_on(listener, cfg).await
    }

    /// [`Rmr::start`] with the data port bound already (`cfg.listen` is not bound again): a
    /// port picked early stays this endpoint's, where binding it again later could find it
    /// taken.
    pub async fn start_on(
        listener: TcpListener,
        cfg: RmrConfig,
    ) -> Result<(Rmr, mpsc::UnboundedReceiver<Received>), RmrError> {
        let local = listener.local_addr().map_err(|source| RmrError::Bind {
            addr: cfg.listen,
            key: "rmr.listen",
            source,
        })?;
        let route_listener = match cfg.route_listen {
            Some(addr) => Some(
                TcpListener::bind(addr)
                    .await
                    .map_err(|source| RmrError::Bind {
                        addr,
                        key: "rmr.route_listen",
                        source,
                    })?,
            ),
            None => None,
        };
        let route_local = route_listener.as_ref().and_then(|l| l.local_addr().ok());
        let source = if cfg.source.is_empty() {
            local.to_string()
        } else {
            cfg.source.clone()
        };
        let srcip = local.to_string();
        let me: Vec<&str> = vec![source.as_str(), srcip.as_str()];
        let builder = route::Builder::new(&me);
        let (tx, rx) = mpsc::unbounded_channel();
        let inner = Arc::new(Inner {
            source: source.clone(),
            srcip: srcip.clone(),
            table: RwLock::new(Arc::new(RouteTable::default())),
            ready: false.into(),
            builder: Mutex::new(builder),
            out: tokio::sync::Mutex::new(HashMap::new()),
            conns: Mutex::new(HashMap::new()),
            next_conn: AtomicU64::new(1),
            inbound: AtomicUsize::new(0),
            tx,
            stats: RmrStats::default(),
            stop: tokio_util::sync::CancellationToken::new(),
            cfg,
        });
        let rmr = Rmr {
            inner,
            local,
            route_local,
        };
        if let Some(path) = rmr.inner.cfg.seed.clone() {
            let t = read_seed(&path, &me)?;
            rmr.install(t);
            rmr.spawn_seed_reload(path);
        }
        tokio::spawn(rmr.clone().accept(listener, Role::Data));
        if let Some(l) = route_listener {
            tokio::spawn(rmr.clone().accept(l, Role::Route));
        }
        Ok((rmr, rx))
    }

    /// The data port's address.
    pub fn local_addr(&self) -> SocketAddr {
        self.local
    }

    /// The route port's address, when one listens.
    pub fn route_addr(&self) -> Option<SocketAddr> {
        self.route_local
    }

    /// This endpoint's name (`src` of what it sends).
    pub fn source(&self) -> &str {
        &self.inner.source
    }

    /// True once a route table is loaded (librmr's `rmr_ready`).
    pub fn ready(&self) -> bool {
        self.inner.ready.load(Ordering::Acquire)
    }

    /// The live route table.
    pub fn table(&self) -> Arc<RouteTable> {
        self.inner
            .table
            .read()
            .unwrap_or_else(|p| p.into_inner())
            .clone()
    }

    /// Replaces the live route table (as a seed file or the routing manager would).
    pub fn install(&self, t: RouteTable) {
        *self.inner.table.write().unwrap_or_else(|p| p.into_inner()) = Arc::new(t.clone());
        self.inner
            .builder
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .live = Some(t);
        self.inner.ready.store(true, Ordering::Release);
        self.inner.stats.tables.fetch_add(1, Ordering::Relaxed);
    }

    /// Stops listening and closes every connection (their readers end, the peers read EOF).
    pub async fn shutdown(&self) {
        self.inner.stop.cancel();
        self.inner.out.lock().await.clear();
        self.inner
            .conns
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .clear();
    }

    /// The counters.
    pub fn stats(&self) -> &RmrStats {
        &self.inner.stats
    }

    /// Sends `msg` where the route table says (one endpoint of each group); returns how many
    /// endpoints took it.
    pub async fn send(&self, mut msg: Message) -> Result<usize, RmrError> {
        let to = self.table().destinations(msg.mtype, msg.sub_id, &msg.meid);
        if to.is_empty() {
            self.inner.stats.no_route.fetch_add(1, Ordering::Relaxed);
            return Err(RmrError::NoRoute {
                mtype: msg.mtype,
                sub_id: msg.sub_id,
                meid: msg.meid,
            });
        }
        self.stamp(&mut msg);
        let frame = msg.encode()?;
        let mut sent = 0;
        let mut last = None;
        for ep in &to {
            match self.write_to(ep, &frame).await {
                Ok(()) => sent += 1,
                Err(e) => last = Some((ep.clone(), e)),
            }
        }
        match (sent, last) {
            (0, Some((to, source))) => Err(RmrError::Send {
                mtype: msg.mtype,
                to,
                source,
            }),
            _ => Ok(sent),
        }
    }

    /// Sends `msg` to the endpoint `to` (`host:port`), whatever the route table says
    /// (librmr's wormhole).
    pub async fn send_to(&self, to: &str, mut msg: Message) -> Result<(), RmrError> {
        self.stamp(&mut msg);
        let frame = msg.encode()?;
        self.write_to(to, &frame)
            .await
            .map_err(|source| RmrError::Send {
                mtype: msg.mtype,
                to: to.to_string(),
                source,
            })
    }

    /// Whether `to` (`host:port`) can be reached: a connection to it is held, or one is made
    /// (and kept, as [`Rmr::send_to`] keeps it). A peer that went away closes the connection
    /// held; the next call tries a new one and fails.
    pub async fn reach(&self, to: &str) -> std::io::Result<()> {
        self.connection(to).await.map(|_| ())
    }

    /// Answers the sender of `to` with `msg`: over a connection to its `src`, else on the
    /// connection `to` came on (librmr's `rmr_rts_msg`).
    pub async fn rts(&self, to: &Received, mut msg: Message) -> Result<(), RmrError> {
        self.stamp(&mut msg);
        let frame = msg.encode()?;
        let src = to.msg.src.clone();
        if !src.is_empty() && self.write_to(&src, &frame).await.is_ok() {
            return Ok(());
        }
        let w = self
            .inner
            .conns
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .get(&to.via)
            .cloned();
        let Some(w) = w else {
            return Err(RmrError::Send {
                mtype: msg.mtype,
                to: src,
                source: std::io::Error::new(
                    std::io::ErrorKind::NotConnected,
                    "the sender is unreachable and its connection closed",
                ),
            });
        };
        let r = w.lock().await.write_all(&frame).await;
        r.map_err(|source| RmrError::Send {
            mtype: msg.mtype,
            to: src,
            source,
        })?;
        self.inner.stats.sent.fetch_add(1, Ordering::Relaxed);
        Ok(())
    }

    fn stamp(&self, msg: &mut Message) {
        msg.src.clone_from(&self.inner.source);
        msg.srcip.clone_from(&self.inner.srcip);
    }

    /// Writes one frame to `ep`, connecting if needed (and once more if a held connection
    /// turned out closed).
    async fn write_to(&self, ep: &str, frame: &[u8]) -> std::io::Result<()> {
        for attempt in 0..2 {
            let w = self.connection(ep).await?;
            let r = w.lock().await.write_all(frame).await;
            match r {
                Ok(()) => {
                    self.inner.stats.sent.fetch_add(1, Ordering::Relaxed);
                    return Ok(());
                }
                Err(e) => {
                    self.inner.out.lock().await.remove(ep);
                    if attempt == 1 {
                        return Err(e);
                    }
                }
            }
        }
        unreachable!("the loop returns on its second attempt")
    }

    async fn connection(&self, ep: &str) -> std::io::Result<Writer> {
        let mut out = self.inner.out.lock().await;
        if let Some(w) = out.get(ep) {
            return Ok(w.clone());
        }
        let s = tokio::time::timeout(self.inner.cfg.connect_timeout, TcpStream::connect(ep))
            .await
            .map_err(|_| {
                std::io::Error::new(std::io::ErrorKind::TimedOut, format!("connect to {ep}"))
            })??;
        let _ = s.set_nodelay(true);
        let (r, w) = s.into_split();
        let w: Writer = Arc::new(tokio::sync::Mutex::new(w));
        out.insert(ep.to_string(), w.clone());
        // librmr reads every connection, its own outbound ones too: a peer may answer on it.
        let id = self.register(w.clone());
        self.spawn_reader(r, id, Role::Data, Some((ep.to_string(), w.clone())));
        Ok(w)
    }

    /// A plain function between `connection` and `read` (which can call `connection`
    /// again), so that the futures' types are not recursive.
    fn spawn_reader(
        &self,
        r: OwnedReadHalf,
        id: u64,
        role: Role,
        outbound: Option<(String, Writer)>,
    ) {
        let me = self.clone();
        let fut: std::pin::Pin<Box<dyn std::future::Future<Output = ()> + Send>> =
            Box::pin(async move {
                me.clone().read(r, id, role).await;
                // The peer closed an outbound connection: the next send connects again
                // (a write to a closed socket can succeed once and lose the frame).
                if outbound.is_none() {
                    me.inner.inbound.fetch_sub(1, Ordering::AcqRel);
                }
                if let Some((ep, w)) = outbound {
                    let mut out = me.inner.out.lock().await;
                    if out.get(&ep).is_some_and(|held| Arc::ptr_eq(held, &w)) {
                        out.remove(&ep);
                    }
                }
            });
        tokio::spawn(fut);
    }

    fn register(&self, w: Writer) -> u64 {
        let id = self.inner.next_conn.fetch_add(1, Ordering::Relaxed);
        self.inner
            .conns
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .insert(id, w);
        id
    }

    async fn accept(self, l: TcpListener, role: Role) {
        loop {
            let accepted = tokio::select! {
                _ = self.inner.stop.cancelled() => return,
                a = l.accept() => a,
            };
            match accepted {
                Ok((s, peer)) => {
                    let open = self.inner.inbound.fetch_add(1, Ordering::AcqRel);
                    if open >= self.inner.cfg.max_connections {
                        self.inner.inbound.fetch_sub(1, Ordering::AcqRel);
                        self.inner
                            .stats
                            .refused_connections
                            .fetch_add(1, Ordering::Relaxed);
                        self.event(RmrEvent::ConnectionRefused);
                        tracing::warn!(
                            %peer,
                            "RMR connection closed: {open} open (max_connections)"
                        );
                        drop(s);
                        continue;
                    }
                    let _ = s.set_nodelay(true);
                    let (r, w) = s.into_split();
                    let id = self.register(Arc::new(tokio::sync::Mutex::new(w)));
                    self.spawn_reader(r, id, role, None);
                }
                Err(e) => {
                    tracing::warn!("RMR accept failed: {e}");
                    tokio::time::sleep(Duration::from_millis(100)).await;
                }
            }
        }
    }

    /// Reads frames until the connection ends or sends a length that cannot be trusted.
    async fn read(self, mut r: OwnedReadHalf, id: u64, role: Role) {
        let max = self.inner.cfg.max_message_bytes;
        let budget = self.inner.cfg.budget.clone();
        let mut head = [0u8; frame::TP_HDR_LEN];
        let mut body = Vec::new();
        let stop = self.inner.stop.clone();
        loop {
            let got = tokio::select! {
                _ = stop.cancelled() => break,
                g = r.read_exact(&mut head) => g,
            };
            if got.is_err() {
                break;
            }
            let len = match frame::frame_len(&head, max) {
                Ok(n) => n,
                Err(e) => {
                    self.inner
                        .stats
                        .streams_ended
                        .fetch_add(1, Ordering::Relaxed);
                    self.event(RmrEvent::StreamEnded);
                    tracing::warn!("RMR connection {id} ended: {e}");
                    break;
                }
            };
            let rest = len - frame::TP_HDR_LEN;
            let deadline = budget.deadline();
            // The frame's bytes are held from here until the application drops the message.
            let Some(held) = budget.hold_message(len + MESSAGE_OVERHEAD) else {
                match tokio::time::timeout(deadline, skip(&mut r, rest)).await {
                    Ok(Ok(mtype)) => {
                        self.inner.stats.shed.fetch_add(1, Ordering::Relaxed);
                        self.event(RmrEvent::Shed { mtype });
                        tracing::debug!(
                            "RMR frame of {len} bytes shed on connection {id}: the receive \
                             budget ({} bytes) is full",
                            budget.cap()
                        );
                        continue;
                    }
                    Ok(Err(_)) => {
                        self.inner.stats.shed.fetch_add(1, Ordering::Relaxed);
                        self.event(RmrEvent::Shed { mtype: None });
                        break;
                    }
                    Err(_) => {
                        self.ended_by_deadline(id, len);
                        break;
                    }
                }
            };
            body.clear();
            body.resize(rest, 0);
            match tokio::time::timeout(deadline, r.read_exact(&mut body)).await {
                Ok(Ok(_)) => {}
                Ok(Err(_)) => break,
                Err(_) => {
                    self.ended_by_deadline(id, len);
                    break;
                }
            }
            let decoded = Message::decode_body(&body);
            // A large frame's buffer is not kept for the next, small one (its bytes leave the
            // budget with the message, so a kept buffer is memory nobody counts: at most
            // KEPT_BUFFER_BYTES a connection). Up to that size it is reused: a fresh buffer for
            // every 60 kB indication of 500 UEs cost 19 % more xApp CPU per decision (bench).
            if body.capacity() > KEPT_BUFFER_BYTES {
                body = Vec::new();
            }
            let msg = match decoded {
                Ok(m) => m,
                Err(e) => {
                    self.inner.stats.bad_frames.fetch_add(1, Ordering::Relaxed);
                    self.event(RmrEvent::BadFrame);
                    tracing::warn!("RMR frame dropped on connection {id}: {e}");
                    continue;
                }
            };
            self.inner.stats.received.fetch_add(1, Ordering::Relaxed);
            let got = Received {
                msg,
                via: id,
                held: Some(held),
            };
            if role == Role::Route {
                self.route_message(got).await;
                continue;
            }
            if got.msg.mtype == mtype::RIC_HEALTH_CHECK_REQ && self.inner.cfg.answer_health_checks {
                self.inner
                    .stats
                    .health_checks
                    .fetch_add(1, Ordering::Relaxed);
                let mut ok = Message::new(mtype::RIC_HEALTH_CHECK_RESP, b"OK\n".to_vec());
                ok.xid = got.msg.xid;
                ok.d1 = got.msg.d1;
                ok.sub_id = got.msg.sub_id;
                if let Err(e) = self.rts(&got, ok).await {
                    tracing::debug!("RMR health check answer lost: {e}");
                }
                continue;
            }
            if self.inner.tx.send(got).is_err() {
                break;
            }
        }
        self.inner
            .conns
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .remove(&id);
    }

    fn event(&self, e: RmrEvent) {
        if let Some(o) = &self.inner.cfg.observer {
            (o.0)(e);
        }
    }

    fn ended_by_deadline(&self, id: u64, len: usize) {
        self.inner.stats.deadlines.fetch_add(1, Ordering::Relaxed);
        self.event(RmrEvent::Deadline);
        tracing::warn!(
            "RMR connection {id} ended: a {len}-byte frame stayed partial past {} ms",
            self.inner.cfg.budget.deadline().as_millis()
        );
    }

    /// A routing manager's table message: its records applied in order; each block that
    /// ends answered with type 22 (`OK <id> \n` or `ERR <id> <why>\n`, NUL-terminated).
    async fn route_message(&self, got: Received) {
        if got.msg.mtype != mtype::RMRRM_TABLE_DATA {
            tracing::debug!(
                "RMR route port: type {} ignored (only 20, table data)",
                got.msg.mtype
            );
            return;
        }
        let text = String::from_utf8_lossy(&got.msg.payload).into_owned();
        let mut answers = Vec::new();
        {
            let mut b = self.inner.builder.lock().unwrap_or_else(|p| p.into_inner());
            b.from_manager();
            for (i, line) in text.lines().enumerate() {
                match b.record(line.trim_end_matches('\0'), i + 1) {
                    Ok(Some(route::BlockEnd::Installed(id))) => {
                        if let Some(t) = b.live.clone() {
                            *self.inner.table.write().unwrap_or_else(|p| p.into_inner()) =
                                Arc::new(t);
                            self.inner.ready.store(true, Ordering::Release);
                            self.inner.stats.tables.fetch_add(1, Ordering::Relaxed);
                        }
                        answers.push(format!("OK {id} \n\0"));
                    }
                    Ok(Some(route::BlockEnd::Refused(id, why))) => {
                        answers.push(format!("ERR {id} {why}\n\0"));
                    }
                    Ok(None) => {}
                    Err(e) => {
                        tracing::warn!("RMR route table record refused: {e}");
                        answers.push(format!("ERR <id-missing> {e}\n\0"));
                    }
                }
            }
        }
        for a in answers {
            let m = Message::new(mtype::RMRRM_TABLE_STATE, a.into_bytes());
            if let Err(e) = self.rts(&got, m).await {
                tracing::debug!("RMR table acknowledgement lost: {e}");
            }
        }
    }

    fn spawn_seed_reload(&self, path: PathBuf) {
        let me = self.clone();
        tokio::spawn(async move {
            let mut seen = mtime(&path);
            let mut tick = tokio::time::interval(me.inner.cfg.seed_reload);
            tick.tick().await;
            loop {
                tick.tick().await;
                let now = mtime(&path);
                if now == seen {
                    continue;
                }
                seen = now;
                let names = [me.inner.source.as_str(), me.inner.srcip.as_str()];
                match read_seed(&path, &names) {
                    Ok(t) => me.install(t),
                    Err(e) => tracing::warn!("RMR seed table kept: {e}"),
                }
            }
        });
    }
}

/// Reads past `n` bytes holding at most 8 KiB; the message type, from the RMR header's first
/// word, when the frame has one.
async fn skip(r: &mut OwnedReadHalf, mut n: usize) -> std::io::Result<Option<i32>> {
    let mut buf = [0u8; 8192];
    let mut mtype = None;
    let mut first = true;
    while n > 0 {
        let k = n.min(buf.len());
        r.read_exact(&mut buf[..k]).await?;
        if first && k >= 4 {
            mtype = Some(i32::from_be_bytes([buf[0], buf[1], buf[2], buf[3]]));
        }
        first = false;
        n -= k;
    }
    Ok(mtype)
}

fn mtime(p: &std::path::Path) -> Option<SystemTime> {
    std::fs::metadata(p).and_then(|m| m.modified()).ok()
}

fn read_seed(path: &std::path::Path, me: &[&str]) -> Result<RouteTable, RmrError> {
    let text = std::fs::read_to_string(path).map_err(|e| RmrError::Seed {
        path: path.into(),
        why: e.to_string(),
    })?;
    // librmr accepts CR and CRLF line ends.
    RouteTable::parse(&text.replace('\r', "\n"), me).map_err(|e| RmrError::Seed {
        path: path.into(),
        why: e.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn local() -> RmrConfig {
        RmrConfig {
            listen: "127.0.0.1:0".parse().expect("addr"),
            ..RmrConfig::default()
        }
    }

    async fn recv(rx: &mut mpsc::UnboundedReceiver<Received>) -> Received {
        tokio::time::timeout(Duration::from_secs(5), rx.recv())
            .await
            .expect("in time")
            .expect("open")
    }

    /// 0 once `s` is closed (1 if a byte came first); fails the test if it stays open 5 s.
    async fn read_until_closed(s: &mut TcpStream) -> usize {
        let mut end = [0u8; 1];
        tokio::time::timeout(Duration::from_secs(5), s.read(&mut end))
            .await
            .expect("closed in time")
            .unwrap_or(0)
    }

    /// A peer's raw connection: frames read back by hand.
    async fn read_frame(s: &mut TcpStream) -> Message {
        let mut head = [0u8; frame::TP_HDR_LEN];
        s.read_exact(&mut head).await.expect("header");
        let len = frame::frame_len(&head, 1 << 20).expect("length");
        let mut body = vec![0; len - frame::TP_HDR_LEN];
        s.read_exact(&mut body).await.expect("body");
        Message::decode_body(&body).expect("decodes")
    }

    #[tokio::test]
    async fn a_message_goes_by_its_route_and_the_answer_comes_back() {
        let (b, mut brx) = Rmr::start(local()).await.expect("b");
        let (a, mut arx) = Rmr::start(local()).await.expect("a");
        let t = RouteTable::parse(
            &format!("newrt|start|t\nrte|12050|{}\nnewrt|end|1\n", b.local_addr()),
            &[],
        )
        .expect("table");
        a.install(t);
        assert!(a.ready());
        let mut m = Message::new(mtype::RIC_INDICATION, b"ind".to_vec());
        m.meid = "gnb_1".into();
        m.sub_id = 7;
        assert_eq!(a.send(m).await.expect("sent"), 1);
        let got = recv(&mut brx).await;
        assert_eq!(got.msg.payload, b"ind");
        assert_eq!(got.msg.sub_id, 7);
        assert_eq!(got.msg.src, a.source());
        b.rts(&got, Message::new(mtype::RIC_CONTROL_ACK, b"ack".to_vec()))
            .await
            .expect("answered");
        let back = recv(&mut arx).await;
        assert_eq!(back.msg.mtype, mtype::RIC_CONTROL_ACK);
        assert!(matches!(
            a.send(Message::new(999, vec![])).await,
            Err(RmrError::NoRoute { mtype: 999, .. })
        ));
    }

    #[tokio::test]
    async fn a_health_check_is_answered_on_the_connection_when_the_sender_is_unreachable() {
        let (x, _rx) = Rmr::start(local()).await.expect("x");
        let mut s = TcpStream::connect(x.local_addr()).await.expect("connect");
        let mut m = Message::new(mtype::RIC_HEALTH_CHECK_REQ, b"ping".to_vec());
        m.src = "127.0.0.1:1".into(); // refused: the answer comes on this connection
        m.set_xid("hc-1");
        s.write_all(&m.encode().expect("fits")).await.expect("sent");
        let ok = read_frame(&mut s).await;
        assert_eq!(ok.mtype, mtype::RIC_HEALTH_CHECK_RESP);
        assert_eq!(ok.payload, b"OK\n");
        assert_eq!(ok.xid_text(), "hc-1");
        assert_eq!(x.stats().health_checks.load(Ordering::Relaxed), 1);
    }

    #[tokio::test]
    async fn a_bad_header_drops_its_frame_and_a_bad_length_ends_its_connection_only() {
        let (x, mut rx) = Rmr::start(RmrConfig {
            max_message_bytes: 4096,
            ..local()
        })
        .await
        .expect("x");
        let good = Message::new(mtype::RIC_INDICATION, b"good".to_vec())
            .encode()
            .expect("fits");
        // plen past the frame: dropped, the connection goes on.
        let mut bad = good.clone();
        bad[frame::TP_HDR_LEN + 7] = 0xff;
        let mut s = TcpStream::connect(x.local_addr()).await.expect("connect");
        s.write_all(&bad).await.expect("sent");
        s.write_all(&good).await.expect("sent");
        assert_eq!(recv(&mut rx).await.msg.payload, b"good");
        assert_eq!(x.stats().bad_frames.load(Ordering::Relaxed), 1);
        // A length over the limit: that connection ends, another one works.
        let mut huge = good.clone();
        huge[..4].copy_from_slice(&100_000u32.to_le_bytes());
        s.write_all(&huge).await.expect("sent");
        let n = read_until_closed(&mut s).await;
        assert_eq!(n, 0, "the connection was closed");
        assert_eq!(x.stats().streams_ended.load(Ordering::Relaxed), 1);
        let mut s2 = TcpStream::connect(x.local_addr()).await.expect("connect");
        s2.write_all(&good).await.expect("sent");
        assert_eq!(recv(&mut rx).await.msg.payload, b"good");
    }

    #[tokio::test]
    async fn a_frame_without_room_is_read_past_and_shed_and_its_connection_goes_on() {
        let small = Message::new(mtype::RIC_INDICATION, b"small".to_vec())
            .encode()
            .expect("fits");
        // Room for one small frame (its length + MESSAGE_OVERHEAD), not for two.
        let cap = (small.len() + MESSAGE_OVERHEAD) * 3 / 2;
        let (x, mut rx) = Rmr::start(RmrConfig {
            budget: Arc::new(ReceiveBudget::new(cap, Duration::from_secs(5))),
            ..local()
        })
        .await
        .expect("x");
        let big = Message::new(mtype::RIC_INDICATION, vec![7; 64 << 10])
            .encode()
            .expect("fits");
        let mut s = TcpStream::connect(x.local_addr()).await.expect("connect");
        s.write_all(&big).await.expect("sent");
        s.write_all(&small).await.expect("sent");
        let held = recv(&mut rx).await;
        assert_eq!(held.msg.payload, b"small", "the big frame was read past");
        assert_eq!(x.stats().shed.load(Ordering::Relaxed), 1);
        // While the application holds it, another small frame finds no room either.
        s.write_all(&small).await.expect("sent");
        let mut second = Message::new(mtype::RIC_CONTROL_ACK, b"after".to_vec());
        second.sub_id = 2;
        tokio::time::sleep(Duration::from_millis(200)).await;
        assert_eq!(x.stats().shed.load(Ordering::Relaxed), 2);
        // Dropped, its bytes are given back: the connection delivers again.
        drop(held);
        s.write_all(&second.encode().expect("fits"))
            .await
            .expect("sent");
        assert_eq!(recv(&mut rx).await.msg.payload, b"after");
        assert_eq!(x.stats().streams_ended.load(Ordering::Relaxed), 0);
    }

    #[tokio::test]
    async fn a_frame_partial_past_the_deadline_ends_its_connection() {
        let (x, _rx) = Rmr::start(RmrConfig {
            budget: Arc::new(ReceiveBudget::new(1 << 20, Duration::from_millis(200))),
            ..local()
        })
        .await
        .expect("x");
        let whole = Message::new(mtype::RIC_INDICATION, vec![1; 1000])
            .encode()
            .expect("fits");
        let mut s = TcpStream::connect(x.local_addr()).await.expect("connect");
        s.write_all(&whole[..whole.len() / 2]).await.expect("sent");
        let n = read_until_closed(&mut s).await;
        assert_eq!(n, 0, "the connection was closed");
        assert_eq!(x.stats().deadlines.load(Ordering::Relaxed), 1);
    }

    #[tokio::test]
    async fn connections_past_the_limit_are_closed_and_counted() {
        let (x, mut rx) = Rmr::start(RmrConfig {
            max_connections: 2,
            ..local()
        })
        .await
        .expect("x");
        let good = Message::new(mtype::RIC_INDICATION, b"good".to_vec())
            .encode()
            .expect("fits");
        let mut a = TcpStream::connect(x.local_addr()).await.expect("a");
        let mut b = TcpStream::connect(x.local_addr()).await.expect("b");
        for s in [&mut a, &mut b] {
            s.write_all(&good).await.expect("sent");
            assert_eq!(recv(&mut rx).await.msg.payload, b"good");
        }
        let mut c = TcpStream::connect(x.local_addr()).await.expect("c");
        let n = read_until_closed(&mut c).await;
        assert_eq!(n, 0, "the third connection was closed");
        assert_eq!(x.stats().refused_connections.load(Ordering::Relaxed), 1);
        // One closed frees its place.
        drop(a);
        let mut d = None;
        for _ in 0..50 {
            tokio::time::sleep(Duration::from_millis(20)).await;
            if x.inner.inbound.load(Ordering::Acquire) < 2 {
                d = Some(TcpStream::connect(x.local_addr()).await.expect("d"));
                break;
            }
        }
        let mut d = d.expect("the closed connection's place came free");
        d.write_all(&good).await.expect("sent");
        assert_eq!(recv(&mut rx).await.msg.payload, b"good");
    }

    #[tokio::test]
    async fn a_table_pushed_to_the_route_port_is_installed_and_acknowledged() {
        let (x, _rx) = Rmr::start(RmrConfig {
            route_listen: Some("127.0.0.1:0".parse().expect("addr")),
            ..local()
        })
        .await
        .expect("x");
        assert!(!x.ready());
        let mut s = TcpStream::connect(x.route_addr().expect("route port"))
            .await
            .expect("connect");
        let table = "newrt|start|rt-7\nrte|12040|e2term:38000\nmse|12050|3|a:1;b:2\nnewrt|end|2\n";
        let mut m = Message::new(mtype::RMRRM_TABLE_DATA, table.as_bytes().to_vec());
        m.src = "127.0.0.1:1".into();
        s.write_all(&m.encode().expect("fits")).await.expect("sent");
        let ack = read_frame(&mut s).await;
        assert_eq!(ack.mtype, mtype::RMRRM_TABLE_STATE);
        assert_eq!(ack.payload, b"OK rt-7 \n\0");
        assert!(x.ready());
        assert_eq!(x.table().destinations(12050, 3, ""), vec!["a:1", "b:2"]);
        // A table whose count is wrong: refused, the live one stays.
        let mut m = Message::new(
            mtype::RMRRM_TABLE_DATA,
            b"newrt|start|rt-8\nrte|1|z:1\nnewrt|end|5\n".to_vec(),
        );
        m.src = "127.0.0.1:1".into();
        s.write_all(&m.encode().expect("fits")).await.expect("sent");
        let nack = read_frame(&mut s).await;
        assert!(nack.payload.starts_with(b"ERR rt-8 "), "{:?}", nack.payload);
        assert_eq!(x.table().id, "rt-7");
    }

    #[tokio::test]
    async fn a_seed_file_with_an_error_stops_start_up_naming_the_line() {
        let dir = tempfile::tempdir().expect("dir");
        let p = dir.path().join("rt");
        std::fs::write(&p, "newrt|start\nrte|x|a:1\nnewrt|end\n").expect("write");
        let e = Rmr::start(RmrConfig {
            seed: Some(p),
            ..local()
        })
        .await
        .err()
        .expect("refused");
        let e = e.to_string();
        assert!(
            e.contains("rmr.seed_route_table") && e.contains("line 2"),
            "{e}"
        );
    }
}
