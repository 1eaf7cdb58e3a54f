//! The xApp on O-RAN SC's Near-RT RIC (`ric = "oran-sc"`): E2 through RMR
//! ([`crate::rmr`]) with E2AP PDUs ([`crate::e2::e2ap`]), subscriptions through the
//! subscription manager's REST API, the nodes from the E2 manager (`docs/oran-sc/`).
//!
//! 1. The E2 manager lists the nodes (`GET /v1/nodeb/states`); each `CONNECTED` one that
//!    `topology_file` names (by inventory name: O-RAN SC publishes no cell list a KPM v03.00
//!    node is bound to declare) is followed by its own task.
//! 2. The task asks the subscription manager for the node's E2SM-KPM report
//!    (`POST /ric/v1/subscriptions`, the same event trigger and action definition as over
//!    E2T) and waits for the notification on `oran_sc_notify_listen` with its E2 event
//!    instance id.
//! 3. RMR type 12050 with that `sub_id` is the node's RIC indication: its E2SM octets go
//!    through the same decode and [`NodeWorker`] as E2T's. Each handover is a RIC control
//!    request (12040, MEID the node, `ricInstanceID` the subscription's so that the answer is
//!    routed back, `RICcallProcessID` the command's instance, which the node echoes in its
//!    acknowledgement, 12041, or failure, 12042).
//! 4. An answer from another node than the command's, or for an unknown instance, is counted
//!    and dropped (the same binding as over E2T). On shutdown the subscription is deleted.
//!
//! What RMR peers can make the xApp hold is bounded as over E2T: every frame's bytes, from its
//! length word until its decode ends, in `e2_receive_buffer_bytes` (a frame that finds no room
//! is shed, counted, and its connection goes on); a frame partial past
//! `e2_message_deadline_ms` ends its connection; decodes within `e2_decode_memory_bytes`
//! ([`super::intake`], shared with E2T). Nothing between the RMR readers and the node tasks
//! blocks: a node task waiting on its decode budget never stalls the connection that carries
//! another node's indications or its own answers.
//!
//! The E2 manager is asked again every `topology_refresh_ms`: a node that connects later is
//! followed from then on.

use std::collections::HashMap;
use std::net::SocketAddr;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use http_body_util::{BodyExt, Full};
use hyper::body::Bytes;
use tokio::sync::mpsc;
use tokio_util::sync::CancellationToken;

use super::Backoff;
use super::decide::{self, Decided};
use crate::cpu::{self, Stage};
use crate::e2::InvalidReport;
use crate::e2::e2ap::{self, Pdu, RequestId};
use crate::e2::oransc::{self, e2mgr, submgr};
use crate::e2::topology::{NodeTopology, Topology};
use crate::e2::{self, Answer, Cause, CauseGroup, CauseValue, Outcome, sm};
use crate::rmr::{self, Message, Received, Rmr, RmrConfig, route};
use crate::xapp::XappError;
use crate::xapp::config::Ric;
use crate::xapp::control::NodeWorker;
use crate::xapp::metrics::{ConnectionRefused, Metrics, ProtocolError, Shed};
use crate::xapp::nodes::NodeInfo;
use crate::xapp::state::Shared;

/// The xApp's `ricRequestorID` in its control requests.
pub const XAPP_REQUESTOR_ID: u16 = 1001;
/// Longest wait between two attempts to reach a manager.
const MAX_BACKOFF: Duration = Duration::from_secs(5);
/// Largest subscription notification read, bytes (one carries an instance or a few).
const NOTIFICATION_BYTES: usize = 64 << 10;
/// How long a subscription's notification may take.
const NOTIFY_DEADLINE: Duration = Duration::from_secs(30);

static NEXT_CONNECTION: AtomicU64 = AtomicU64::new(1 << 40);

type Http = hyper_util::client::legacy::Client<
    hyper_util::client::legacy::connect::HttpConnector,
    Full<Bytes>,
>;

fn http_client() -> Http {
    hyper_util::client::legacy::Client::builder(hyper_util::rt::TokioExecutor::new()).build_http()
}

/// One request to `addr`; the status and the body.
async fn request(
    http: &Http,
    method: hyper::Method,
    addr: &str,
    path: &str,
    body: Vec<u8>,
) -> Result<(u16, Vec<u8>), String> {
    let req = hyper::Request::builder()
        .method(method)
        .uri(format!("http://{addr}{path}"))
        .header("content-type", "application/json")
        .body(Full::new(Bytes::from(body)))
        .map_err(|e| e.to_string())?;
    let resp = tokio::time::timeout(Duration::from_secs(10), http.request(req))
        .await
        .map_err(|_| format!("{addr}{path}: no answer within 10 s"))?
        .map_err(|e| format!("{addr}{path}: {e}"))?;
    let status = resp.status().as_u16();
    let body = http_body_util::Limited::new(resp.into_body(), 8 << 20)
        .collect()
        .await
        .map_err(|e| format!("{addr}{path}: {e}"))?
        .to_bytes()
        .to_vec();
    Ok((status, body))
}

/// A node task waiting for its notification: where to say the outcome, and the inbox to
/// register under the E2 event instance before the notification is answered (the manager's
/// e2term may send the first indication as soon as it has its `200`).
type Waiter = (
    tokio::sync::oneshot::Sender<submgr::SubscriptionInstance>,
    mpsc::UnboundedSender<Received>,
);

/// Notifications awaited, by the xApp's event instance id (the node's index + 1).
type Waiters = Arc<Mutex<HashMap<u16, Waiter>>>;

/// Per E2 event instance: the node task's inbox (unbounded in messages: each holds its bytes
/// in the receive budget).
type Inboxes = Arc<Mutex<HashMap<u16, mpsc::UnboundedSender<Received>>>>;

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

/// Checks the O-RAN SC keys before start-up (the RMR seed table parses, the topology reads).
pub fn check(shared: &Shared) -> Result<(), XappError> {
    let c = &shared.config;
    if c.ric != Ric::OranSc {
        return Ok(());
    }
    if let Some(f) = &c.topology_file {
        Topology::from_file(f).map_err(|e| conf(format!("topology_file: {e}")))?;
    }
    if let Some(p) = &c.rmr_seed_route_table {
        let text = std::fs::read_to_string(p)
            .map_err(|e| conf(format!("rmr_seed_route_table {}: {e}", p.display())))?;
        route::RouteTable::parse(&text, &[])
            .map_err(|e| conf(format!("rmr_seed_route_table: {e}")))?;
    }
    Ok(())
}

/// Runs the O-RAN SC adapter until `cancel`.
pub async fn run(shared: Arc<Shared>, cancel: CancellationToken) -> Result<(), XappError> {
    let c = shared.config.clone();
    if c.ric != Ric::OranSc {
        return Ok(());
    }
    let cfg_err = |k: &str| conf(format!("{k}: needed with ric = \"oran-sc\""));
    let listen: SocketAddr = c
        .rmr_listen
        .parse()
        .map_err(|_| conf(format!("rmr_listen: {:?} is not IP:PORT", c.rmr_listen)))?;
    let (rmr, mut rx) = Rmr::start(RmrConfig {
        listen,
        source: c.rmr_source.clone().unwrap_or_default(),
        route_listen: c.rmr_route_listen.as_ref().and_then(|a| a.parse().ok()),
        seed: c.rmr_seed_route_table.clone(),
        max_message_bytes: c.rmr_max_message_bytes,
        budget: shared.e2_receive.clone(),
        max_connections: c.rmr_max_connections,
        observer: Some(observer(&shared)),
        ..RmrConfig::default()
    })
    .await
    .map_err(|e| conf(e.to_string()))?;
    if let Some(e2term) = &c.rmr_e2term {
        // Controls (and the emulator's pacing notes) to e2term, over what a table says.
        let mut t = (*rmr.table()).clone();
        for mtype in [rmr::mtype::RIC_CONTROL_REQ, oransc::PACING_MTYPE] {
            if t.route(mtype, -1).is_none() {
                t.insert(
                    mtype,
                    -1,
                    route::Route::Groups(vec![route::Group::of(vec![e2term.clone()])]),
                );
            }
        }
        rmr.install(t);
    }
    let topology_file = c
        .topology_file
        .clone()
        .ok_or_else(|| cfg_err("topology_file"))?;
    let topology =
        Topology::from_file(&topology_file).map_err(|e| conf(format!("topology_file: {e}")))?;
    let e2mgr_addr = c
        .oran_sc_e2mgr
        .clone()
        .ok_or_else(|| cfg_err("oran_sc_e2mgr"))?;
    let notify_addr: SocketAddr = c.oran_sc_notify_listen.parse().map_err(|_| {
        conf(format!(
            "oran_sc_notify_listen: {:?} is not IP:PORT",
            c.oran_sc_notify_listen
        ))
    })?;
    // The notification endpoint.
    let waiters: Waiters = Arc::new(Mutex::new(HashMap::new()));
    let notify = tokio::net::TcpListener::bind(notify_addr)
        .await
        .map_err(|source| XappError::Listener {
            which: "oran_sc_notify_listen",
            source,
        })?;
    let notify_port = notify.local_addr().map(|a| a.port()).unwrap_or(0);
    let inboxes: Inboxes = Arc::new(Mutex::new(HashMap::new()));
    // Served with the A1 port's limits (connections, header and write timeouts); a
    // notification is a few hundred bytes, so a body over NOTIFICATION_BYTES is refused (413).
    let app = axum::Router::new()
        .route(submgr::NOTIFICATION_PATH, axum::routing::post(notification))
        .layer(axum::extract::DefaultBodyLimit::max(NOTIFICATION_BYTES))
        .with_state((waiters.clone(), inboxes.clone(), shared.clone()));
    let stop = cancel.clone();
    let sh = shared.clone();
    tokio::spawn(async move {
        if let Err(e) = crate::xapp::http::serve(notify, app, sh, None, stop).await {
            tracing::warn!("oran_sc_notify_listen ended: {e}");
        }
    });
    // The RMR dispatcher: each message to the task of its subscription.
    let ib = inboxes.clone();
    let sh = shared.clone();
    let stop = cancel.clone();
    tokio::spawn(async move {
        loop {
            let got = tokio::select! {
                _ = stop.cancelled() => return,
                g = rx.recv() => match g { Some(g) => g, None => return },
            };
            let to = u16::try_from(got.msg.sub_id)
                .ok()
                .and_then(|i| lock(&ib).get(&i).cloned());
            match to {
                Some(tx) => {
                    let _ = tx.send(got);
                }
                None => {
                    Metrics::reason(&sh.metrics.invalid_ue_reports, InvalidReport::OtherNodesUe);
                    tracing::debug!(
                        mtype = got.msg.mtype,
                        sub_id = got.msg.sub_id,
                        "RMR message of no subscription of this xApp: dropped"
                    );
                }
            }
        }
    });
    // The nodes: the E2 manager's connected ones that the topology names, followed as they
    // appear (asked again every `topology_refresh_ms`). Several replicas: only those whose
    // leases this replica holds, and a change of the leases held is acted on at once (with
    // the last listing).
    let http = http_client();
    let refresh = Duration::from_millis(c.topology_refresh_ms.max(10));
    let mut nodes = Followed {
        shared: shared.clone(),
        rmr: rmr.clone(),
        http: http.clone(),
        waiters,
        inboxes,
        notify_port,
        cancel: cancel.clone(),
        followed: HashMap::new(),
        leaving: HashMap::new(),
    };
    let mut held = shared.replica.as_ref().map(|r| r.held());
    // The last listing read (the nodes connected, as the topology names them).
    let mut connected: Option<Vec<(usize, NodeTopology)>> = None;
    let mut backoff = Backoff::new(Duration::from_millis(50), MAX_BACKOFF);
    // When to ask the E2 manager next: a fixed deadline, which a change of the leases (every
    // lease round renews them) does not put off.
    let mut next_ask = tokio::time::Instant::now();
    loop {
        if tokio::time::Instant::now() >= next_ask {
            let r = tokio::select! {
                _ = cancel.cancelled() => break,
                r = request(&http, hyper::Method::GET, &e2mgr_addr, e2mgr::STATES_PATH, Vec::new()) => r,
            };
            let listed: Option<Vec<e2mgr::NbIdentity>> = match r {
                Ok((200, body)) => match serde_json::from_slice(&body) {
                    Ok(v) => Some(v),
                    Err(e) => {
                        tracing::warn!("E2 manager's node list unreadable: {e}");
                        None
                    }
                },
                Ok((code, _)) => {
                    tracing::info!("E2 manager answered {code}; retrying");
                    None
                }
                Err(e) => {
                    tracing::info!("E2 manager not reachable ({e}); retrying");
                    None
                }
            };
            match listed {
                Some(listed) => {
                    backoff.reset();
                    next_ask = tokio::time::Instant::now() + refresh;
                    let wanted = to_follow(&topology.nodes, &listed, c.max_e2_streams);
                    connected = Some(wanted.into_iter().map(|(i, n)| (i, n.clone())).collect());
                }
                // The nodes followed go on; the listing is asked again sooner.
                None => next_ask = tokio::time::Instant::now() + backoff.next_wait(),
            }
        }
        if let Some(h) = held.as_mut() {
            h.borrow_and_update();
        }
        if let Some(connected) = &connected {
            nodes.follow(connected, &e2mgr_addr, c.max_e2_streams);
        }
        let leases_changed = crate::replica::share::changed(held.as_mut());
        tokio::select! {
            _ = cancel.cancelled() => break,
            _ = tokio::time::sleep_until(next_ask) => {}
            _ = leases_changed => {}
        }
    }
    nodes.end().await;
    Ok(())
}

/// The node tasks the adapter runs, and what each needs.
struct Followed {
    shared: Arc<Shared>,
    rmr: Rmr,
    http: Http,
    waiters: Waiters,
    inboxes: Inboxes,
    notify_port: u16,
    cancel: CancellationToken,
    /// Each followed node's task, and what ends it when the node is let go.
    followed: HashMap<String, (tokio::task::JoinHandle<()>, CancellationToken)>,
    /// Tasks of nodes let go, until they have ended.
    leaving: HashMap<String, tokio::task::JoinHandle<()>>,
}

impl Followed {
    /// Follows the nodes of `connected` (the E2 manager's connected ones, with their place in
    /// the topology) that this replica holds, and lets the others go.
    fn follow(&mut self, connected: &[(usize, NodeTopology)], e2mgr: &str, max: usize) {
        let sh = &self.shared;
        let all: Vec<NodeTopology> = connected.iter().map(|(_, n)| n.clone()).collect();
        let wanted: Vec<String> = decide::held_nodes(sh, &all)
            .into_iter()
            .map(|n| n.id.clone())
            .collect();
        // A node no longer connected (or no longer held) is let go: its subscription deleted,
        // its sessions' node forgotten (subscribed again if it comes back). A task that ended
        // by itself (its lease lapsed under it) is let go too, and followed again if the node
        // is held again.
        let gone: Vec<String> = self
            .followed
            .iter()
            .filter(|(id, (task, _))| task.is_finished() || !wanted.contains(id))
            .map(|(id, _)| id.clone())
            .collect();
        for id in gone {
            if let Some((task, stop)) = self.followed.remove(&id) {
                if connected.iter().all(|(_, n)| n.id != id) {
                    tracing::info!(node = %id, "O-RAN SC: the E2 manager no longer lists the node as connected; let go");
                } else {
                    tracing::debug!(node = %id, "O-RAN SC: the node's lease is no longer held here; let go");
                }
                stop.cancel();
                self.leaving.insert(id, task);
            }
        }
        // A node let go is followed again only once its old task has ended (deleted its
        // subscription): two tasks of one node would share its instance id.
        self.leaving.retain(|_, t| !t.is_finished());
        sh.nodes.set_listed(connected.len());
        for (index, node) in connected {
            if !wanted.contains(&node.id)
                || self.followed.contains_key(&node.id)
                || self.leaving.contains_key(&node.id)
                || self.followed.len() >= max
            {
                continue;
            }
            tracing::info!(
                e2mgr,
                node = %node.id,
                rmr = %self.rmr.local_addr(),
                "O-RAN SC: following a connected E2 node of the topology"
            );
            let stop = self.cancel.child_token();
            let t = NodeTask {
                shared: sh.clone(),
                rmr: self.rmr.clone(),
                http: self.http.clone(),
                node: node.clone(),
                // Stable across listings: the node's place in the topology.
                xapp_event_instance_id: (index + 1) as u16,
                waiters: self.waiters.clone(),
                inboxes: self.inboxes.clone(),
                notify_port: self.notify_port,
                cancel: stop.clone(),
            };
            self.followed
                .insert(node.id.clone(), (tokio::spawn(t.run()), stop));
        }
    }

    /// Waits for every node task to end (the xApp stopping: each deletes its subscription).
    async fn end(self) {
        for (_, (t, _)) in self.followed {
            let _ = t.await;
        }
        for (_, t) in self.leaving {
            let _ = t.await;
        }
    }
}

/// The topology's nodes the E2 manager lists as connected, with their place in the topology,
/// at most `max` of them (the first in the topology's order).
fn to_follow<'a>(
    topology: &'a [NodeTopology],
    listed: &[e2mgr::NbIdentity],
    max: usize,
) -> Vec<(usize, &'a NodeTopology)> {
    topology
        .iter()
        .enumerate()
        .filter(|(_, n)| {
            listed
                .iter()
                .any(|l| l.inventory_name == n.id && l.connected())
        })
        .take(max)
        .collect()
}

/// The subscription manager's notification: handed to the node task that waits for it.
async fn notification(
    axum::extract::State((waiters, inboxes, shared)): axum::extract::State<(
        Waiters,
        Inboxes,
        Arc<Shared>,
    )>,
    body: axum::body::Bytes,
) -> axum::http::StatusCode {
    let Ok(n) = serde_json::from_slice::<submgr::SubscriptionResponse>(&body) else {
        Metrics::reason(
            &shared.metrics.protocol_errors,
            ProtocolError::UndecodableMessage,
        );
        return axum::http::StatusCode::BAD_REQUEST;
    };
    for i in n.instances.unwrap_or_default() {
        let w = lock(&waiters).remove(&i.xapp_event_instance_id);
        if let Some((said, inbox)) = w {
            // The inbox first: the node's indications may follow the 200 at once.
            if i.succeeded() {
                lock(&inboxes).insert(i.e2_event_instance_id, inbox);
            }
            let _ = said.send(i);
        }
    }
    // Exactly 200: anything else makes the manager send it again.
    axum::http::StatusCode::OK
}

struct NodeTask {
    shared: Arc<Shared>,
    rmr: Rmr,
    http: Http,
    node: NodeTopology,
    xapp_event_instance_id: u16,
    waiters: Waiters,
    inboxes: Inboxes,
    notify_port: u16,
    cancel: CancellationToken,
}

impl NodeTask {
    async fn run(self) {
        let mut backoff = Backoff::new(Duration::from_millis(50), MAX_BACKOFF);
        while !self.cancel.is_cancelled() {
            let followed = std::sync::atomic::AtomicBool::new(false);
            match self.subscribe_and_follow(&followed).await {
                Ok(()) => break,
                Err(e) => {
                    if self.shared.peer_log() {
                        tracing::info!(node = %self.node.id, "O-RAN SC subscription: {e}");
                    }
                }
            }
            // A subscription that was followed and then ended (a node that went) is opened
            // again from the shortest wait; failed attempts wait longer each time.
            if followed.load(Ordering::Relaxed) {
                backoff.reset();
            }
            tokio::select! {
                _ = self.cancel.cancelled() => break,
                _ = tokio::time::sleep(backoff.next_wait()) => {}
            }
        }
        decide::orphan(&self.shared, &self.node.id);
    }

    /// Subscribes and follows the node until the subscription ends; `followed` is set once
    /// the subscription is open. `Ok`: the node let go (the xApp stopping, the node no longer
    /// listed, or, several replicas, its lease no longer held here): its subscription deleted.
    async fn subscribe_and_follow(
        &self,
        followed: &std::sync::atomic::AtomicBool,
    ) -> Result<(), String> {
        let sh = &self.shared;
        let c = &sh.config;
        let node = &self.node;
        let super::KpmPlan {
            served,
            neighbours,
            layout,
            trigger,
            action,
        } = super::KpmPlan::for_node(sh, node).map_err(|e| e.to_string())?;
        if served.is_empty() {
            return Err(format!(
                "E2 node {} serves no cell of the scenario",
                node.id
            ));
        }
        let rmr_port = self.rmr.local_addr().port();
        let params = submgr::SubscriptionParams::report(
            submgr::ClientEndpoint {
                host: c.oran_sc_client_host.clone().unwrap_or_default(),
                http_port: Some(self.notify_port),
                rmr_port: Some(rmr_port),
            },
            &node.id,
            oransc::KPM_RAN_FUNCTION_ID,
            self.xapp_event_instance_id,
            trigger,
            action,
            2,
        );
        let (tx, rx) = tokio::sync::oneshot::channel();
        let (itx, mut inbox) = mpsc::unbounded_channel::<Received>();
        lock(&self.waiters).insert(self.xapp_event_instance_id, (tx, itx));
        let submgr_addr = c.oran_sc_submgr.clone().unwrap_or_default();
        let body = serde_json::to_vec(&params).map_err(|e| e.to_string())?;
        let (code, answer) = request(
            &self.http,
            hyper::Method::POST,
            &submgr_addr,
            submgr::SUBSCRIPTIONS_PATH,
            body,
        )
        .await?;
        if code != 201 {
            return Err(format!(
                "the subscription manager answered {code}: {}",
                String::from_utf8_lossy(&answer).escape_debug()
            ));
        }
        let created: submgr::SubscriptionResponse =
            serde_json::from_slice(&answer).map_err(|e| format!("its 201 body: {e}"))?;
        let waited = tokio::select! {
            // A node let go wins over a notification arriving at the same moment.
            biased;
            _ = self.cancel.cancelled() => Ok(None),
            r = tokio::time::timeout(NOTIFY_DEADLINE, rx) => match r {
                Ok(Ok(i)) if i.succeeded() => Ok(Some(i.e2_event_instance_id)),
                Ok(Ok(i)) => Err(format!(
                    "E2 subscription failed: {} ({})",
                    i.error_cause.unwrap_or_default(),
                    i.error_source.unwrap_or_default()
                )),
                _ => Err(format!(
                    "no notification within {} s",
                    NOTIFY_DEADLINE.as_secs()
                )),
            },
        };
        let instance = match waited {
            Ok(Some(instance)) => instance,
            other => {
                // Not followed: the subscription the manager made is deleted and the waiter
                // forgotten, so that neither outlives this attempt.
                lock(&self.waiters).remove(&self.xapp_event_instance_id);
                self.delete(&submgr_addr, &created.subscription_id).await;
                return other.map(|_| ());
            }
        };
        let connection = NEXT_CONNECTION.fetch_add(1, Ordering::Relaxed);
        let mut worker = NodeWorker::new(sh.clone(), connection, &node.id, &served, &neighbours)
            .map_err(|e| e.to_string())?;
        let following = decide::share(sh, &mut worker, &node.id);
        let info = NodeInfo {
            connection,
            global_e2_node_id: node.id.clone(),
            served,
            neighbours,
            indications: 0,
        };
        if sh.node_connected(info).is_err() {
            lock(&self.inboxes).remove(&instance);
            return Err(format!("E2 node {} already followed", node.id));
        }
        tracing::debug!(node = %node.id, instance, "O-RAN SC subscription open");
        followed.store(true, Ordering::Relaxed);
        // Commands in flight, by their instance: the UE and when they were sent.
        let mut pending: HashMap<u32, (e2::UeId, Instant)> = HashMap::new();
        let timeout = Duration::from_millis(c.control_timeout_ms);
        let mut audit = tokio::time::interval(Duration::from_millis(c.oran_sc_audit_ms.max(10)));
        audit.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
        audit.tick().await;
        let end = loop {
            let got = tokio::select! {
                _ = self.cancel.cancelled() => break Ok(()),
                _ = audit.tick() => {
                    if self.listed(&submgr_addr, instance).await == Some(false) {
                        break Err(format!(
                            "the subscription manager no longer lists E2 subscription {instance}; \
                             subscribing again"
                        ));
                    }
                    continue;
                }
                g = inbox.recv() => match g { Some(g) => g, None => break Ok(()) },
            };
            if got.msg.meid != node.id {
                Metrics::reason(&sh.metrics.invalid_ue_reports, InvalidReport::OtherNodesUe);
                continue;
            }
            match got.msg.mtype {
                // Several replicas: a node whose lease this replica no longer holds is
                // another's (or soon will be): not decided on here. Its task is being ended.
                rmr::mtype::RIC_INDICATION if !decide::holds(sh, &node.id) => break Ok(()),
                rmr::mtype::RIC_INDICATION => {
                    let Received { msg, held, .. } = got;
                    let ind = match e2ap::decode(&msg.payload) {
                        Ok(Pdu::Indication(i)) => i,
                        _ => {
                            Metrics::reason(
                                &sh.metrics.protocol_errors,
                                ProtocolError::UndecodableIndication,
                            );
                            continue;
                        }
                    };
                    // The frame's own bytes go; its budget share covers the E2SM octets.
                    drop(msg);
                    let arrived = super::Arrived {
                        connection,
                        header: &ind.header,
                        message: ind.message,
                        layout: layout.as_ref(),
                        paced: c.oran_sc_pacing,
                        held,
                    };
                    // One bad indication is counted; the subscription goes on (RMR has no
                    // stream of this node's to end).
                    let decoded = match super::intake(sh, arrived, &self.cancel).await {
                        super::Intake::Decoded(d) => d,
                        super::Intake::Shed | super::Intake::Undecodable(_) => continue,
                        super::Intake::Cancelled => break Ok(()),
                    };
                    let paced = c.oran_sc_pacing;
                    let commands =
                        match decide::decide(sh, &mut worker, &node.id, &decoded, paced).await {
                            Decided::Send(commands) => commands,
                            Decided::LeaseLost => break Ok(()),
                        };
                    super::observe_report_age(sh, decoded.collection_time_ms, c.oran_sc_pacing);
                    let now = Instant::now();
                    pending.retain(|_, (_, at)| now.duration_since(*at) < timeout * 2);
                    for cmd in commands {
                        let encoded = cpu::timed(Stage::XappControlEncode, || {
                            sm::encode_handover(&sm::Handover {
                                ue: cmd.ue,
                                target: sh.cells.cgi(cmd.target),
                            })
                            .map(|(header, message)| {
                                e2ap::encode(&Pdu::ControlRequest(e2ap::ControlRequest {
                                    request: RequestId {
                                        requestor: XAPP_REQUESTOR_ID,
                                        instance,
                                    },
                                    ran_function: oransc::RC_RAN_FUNCTION_ID,
                                    call_process_id: Some(cmd.instance.to_be_bytes().to_vec()),
                                    header,
                                    message,
                                    ack_request: Some(true),
                                }))
                            })
                        });
                        let payload = match encoded {
                            Ok(p) => p,
                            Err(e) => {
                                tracing::warn!(ue = cmd.ue, "handover not encoded: {e}");
                                worker.on_answer(&crate::xapp::control::undelivered(
                                    &cmd,
                                    CauseValue::ControlMessageInvalid,
                                ));
                                continue;
                            }
                        };
                        let mut m = Message::new(rmr::mtype::RIC_CONTROL_REQ, payload);
                        m.meid.clone_from(&node.id);
                        if let Err(e) = self.rmr.send(m).await {
                            tracing::debug!(node = %node.id, "control not sent: {e}");
                            continue;
                        }
                        pending.insert(cmd.instance, (cmd.ue, now));
                    }
                    if c.oran_sc_pacing {
                        let note = oransc::PacingNote {
                            meid: node.id.clone(),
                            instance,
                        };
                        let mut m = Message::new(
                            oransc::PACING_MTYPE,
                            serde_json::to_vec(&note).unwrap_or_default(),
                        );
                        m.meid.clone_from(&node.id);
                        if let Err(e) = self.rmr.send(m).await {
                            break Err(format!("pacing note: {e}"));
                        }
                    }
                }
                rmr::mtype::RIC_CONTROL_ACK | rmr::mtype::RIC_CONTROL_FAILURE => {
                    let (cpid, outcome) = match e2ap::decode(&got.msg.payload) {
                        Ok(Pdu::ControlAck(a)) if a.request.instance == instance => {
                            (a.call_process_id, Outcome::Acked)
                        }
                        Ok(Pdu::ControlFailure(f)) if f.request.instance == instance => (
                            f.call_process_id,
                            Outcome::Failed {
                                cause: cause_of(&f.cause),
                            },
                        ),
                        _ => {
                            Metrics::reason(
                                &sh.metrics.protocol_errors,
                                ProtocolError::UndecodableMessage,
                            );
                            continue;
                        }
                    };
                    let Some(cmd) = cpid
                        .as_deref()
                        .and_then(|b| <[u8; 4]>::try_from(b).ok())
                        .map(u32::from_be_bytes)
                    else {
                        continue;
                    };
                    if let Some((ue, _)) = pending.remove(&cmd) {
                        let answer = Answer {
                            ue,
                            instance: cmd,
                            outcome,
                        };
                        decide::answered(sh, &mut worker, &answer, c.oran_sc_pacing).await;
                    }
                }
                other => tracing::debug!(node = %node.id, "RMR type {other} ignored"),
            }
        };
        lock(&self.inboxes).remove(&instance);
        // Let go (not a subscription that ended under it): several replicas write the last
        // records of the node's sessions, for the replica taking it over, before the
        // subscription is deleted.
        if end.is_ok() {
            decide::final_records(sh, &mut worker, &node.id).await;
        }
        drop(following);
        sh.node_disconnected(connection);
        if end.is_ok() {
            self.delete(&submgr_addr, &created.subscription_id).await;
        }
        end
    }

    /// Whether the subscription manager lists E2 subscription `instance` for this node (`None`:
    /// it could not be asked).
    async fn listed(&self, submgr_addr: &str, instance: u16) -> Option<bool> {
        let r = request(
            &self.http,
            hyper::Method::GET,
            submgr_addr,
            submgr::SUBSCRIPTIONS_PATH,
            Vec::new(),
        )
        .await;
        let Ok((200, body)) = r else {
            return None;
        };
        let list: Vec<submgr::SubscriptionData> = serde_json::from_slice(&body).ok()?;
        Some(
            list.iter()
                .any(|d| d.subscription_id == i64::from(instance) && d.meid == self.node.id),
        )
    }

    /// Deletes the subscription (best effort, on shutdown).
    async fn delete(&self, submgr_addr: &str, id: &str) {
        let path = format!("{}/{id}", submgr::SUBSCRIPTIONS_PATH);
        let r = tokio::time::timeout(
            Duration::from_secs(1),
            request(
                &self.http,
                hyper::Method::DELETE,
                submgr_addr,
                &path,
                Vec::new(),
            ),
        )
        .await;
        if !matches!(r, Ok(Ok((204, _)))) {
            tracing::debug!(node = %self.node.id, "subscription {id} not deleted: {r:?}");
        }
    }
}

/// The domain's cause of an E2AP cause (E2AP §9.2.1), into the closed set.
pub fn cause_of(c: &e2ap::Cause) -> Cause {
    use e2ap::r#gen::e2_ap_ies::{CauseMisc, CauseRICrequest};
    match c {
        e2ap::Cause::ricRequest(v) => Cause::new(
            CauseGroup::RicRequest,
            match v {
                CauseRICrequest::control_message_invalid => CauseValue::ControlMessageInvalid,
                CauseRICrequest::control_failed_to_execute => CauseValue::ControlFailedToExecute,
                CauseRICrequest::request_id_unknown => CauseValue::RequestIdUnknown,
                CauseRICrequest::ran_function_id_invalid => CauseValue::RanFunctionIdInvalid,
                CauseRICrequest::control_timer_expired => CauseValue::ControlTimerExpired,
                _ => CauseValue::Unspecified,
            },
        ),
        e2ap::Cause::misc(v) => Cause::new(
            CauseGroup::Misc,
            match v {
                CauseMisc::control_processing_overload => CauseValue::ControlProcessingOverload,
                _ => CauseValue::Unspecified,
            },
        ),
        e2ap::Cause::ricService(_) => Cause::new(CauseGroup::RicService, CauseValue::Unspecified),
        e2ap::Cause::e2Node(_) => Cause::new(CauseGroup::E2Node, CauseValue::Unspecified),
        e2ap::Cause::transport(_) => Cause::new(CauseGroup::Transport, CauseValue::Unspecified),
        e2ap::Cause::protocol(_) => Cause::new(CauseGroup::Protocol, CauseValue::Unspecified),
    }
}

/// The RMR endpoint's refusals, in the xApp's metrics.
fn observer(shared: &Arc<Shared>) -> rmr::Observer {
    let sh = shared.clone();
    rmr::Observer(Arc::new(move |e| {
        let m = &sh.metrics;
        match e {
            rmr::RmrEvent::StreamEnded | rmr::RmrEvent::BadFrame => {
                Metrics::reason(&m.protocol_errors, ProtocolError::UndecodableMessage);
            }
            rmr::RmrEvent::Shed {
                mtype: Some(rmr::mtype::RIC_INDICATION),
            } => {
                m.indications_received.inc();
                Metrics::reason(&m.indications_shed, Shed::ReceiveBudget);
            }
            rmr::RmrEvent::Shed { .. } => {
                Metrics::reason(&m.protocol_errors, ProtocolError::ReceiveBudget);
            }
            rmr::RmrEvent::Deadline => {
                Metrics::reason(&m.protocol_errors, ProtocolError::MessageDeadline);
            }
            rmr::RmrEvent::ConnectionRefused => {
                Metrics::reason(&m.connections_refused, ConnectionRefused::MaxRmrConnections);
            }
        }
    }))
}

/// A start-up error naming its key.
fn conf(msg: String) -> XappError {
    XappError::Config(crate::xapp::config::ConfigError::Invalid(vec![msg]))
}
