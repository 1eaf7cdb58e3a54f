//! The xApp as a client of SD-RAN's E2T northbound API (`onos.e2t.e2.v1beta1`, vendored from
//! onos-api) and of its topology service (`onos.topo`), the way an SD-RAN xApp reaches E2
//! nodes: it lists the E2 nodes and their cells (or reads `topology_file`), subscribes per
//! node to E2SM-KPM style 4 UE-level reports at `report_period_ms`, and sends each handover
//! as an E2SM-RC style 3 action 1 `Control` call ([`super::e2t_control`]).
//!
//! Per node, a [`Subscription`] holds one subscription's life: each indication is decoded
//! from APER ([`sm::decode_indication_message`]), resolved by the node's
//! [`NodeWorker::resolve`] and handed to [`NodeWorker::on_indication`]; each command it returns
//! is sent as its own `Control` call whose answer comes back on the node's answer channel.
//! An undecodable indication ends that subscription ([`SubscriptionEnd::is_protocol`], counted
//! in `protocol_errors_total`), which is opened again after a [`Backoff`], as is one E2T ends;
//! the other nodes go on. A UE is named by its AMF UE NGAP ID.

use std::collections::HashMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Duration;

use tokio::sync::mpsc;
use tokio_util::sync::CancellationToken;
use tonic::transport::{Channel, Endpoint};

use super::budget::{Bounded, ReceiveRefused};
use super::decide::{self, Decided};
use super::e2t_control;
pub use super::error::{E2tSetupError, SubscriptionError};
use super::{Backoff, Intake};
use crate::e2::onos::{e2t, topo};
use crate::e2::topology::{NodeTopology, Topology};
use crate::e2::{self, pacing, sm};
use crate::replica::lease::Following;
use crate::xapp::XappError;
use crate::xapp::control::NodeWorker;
use crate::xapp::metrics::{ConnectionRefused, Metrics, ProtocolError};
use crate::xapp::nodes::NodeInfo;
use crate::xapp::state::Shared;

/// The xApp's application id in E2T request headers.
pub const APP_ID: &str = "uav-handover";
/// Longest wait between two attempts to reach E2T or the topology service.
const MAX_BACKOFF: Duration = Duration::from_secs(5);
/// How long a topology List may take before it is tried again.
const LIST_DEADLINE: Duration = Duration::from_secs(10);
/// Longest wait for the emulator's answer to a pacing note (it waits up to 30 s itself for
/// the controls the note announces).
const PACING_DEADLINE: Duration = Duration::from_secs(40);
/// How long a Subscribe may go unanswered before it is tried again.
const SUBSCRIBE_DEADLINE: Duration = Duration::from_secs(10);
/// Largest control or pacing answer read, bytes.
const ANSWER_BYTES: usize = 64 << 10;
/// How long E2T may be unreachable before the xApp says so at info.
const UNREACHABLE_NOTICE: Duration = Duration::from_secs(5);

/// Registry keys of E2T subscriptions (`NodeInfo.connection`), unique per process: one per
/// subscription opened. Answers are matched by the node's key, not by this.
static NEXT_CONNECTION: AtomicU64 = AtomicU64::new(1);

/// A channel to `addr` (`HOST:PORT`), with TLS when the configuration gives a CA (and mutual
/// TLS with a client certificate).
fn endpoint(shared: &Shared, addr: &str, key: &'static str) -> Result<Endpoint, E2tSetupError> {
    let c = &shared.config;
    let tls = c.e2t_ca_file.is_some();
    let url = format!("{}://{addr}", if tls { "https" } else { "http" });
    let mut ep = Endpoint::from_shared(url)
        .map_err(|source| E2tSetupError::Address {
            key,
            addr: addr.to_string(),
            source,
        })?
        .tcp_nodelay(true)
        .connect_timeout(Duration::from_secs(5))
        .http2_keep_alive_interval(Duration::from_secs(c.e2_keepalive_s))
        .keep_alive_timeout(Duration::from_secs(10))
        .tcp_keepalive(Some(Duration::from_secs(c.e2_keepalive_s)));
    if let Some(ca) = &c.e2t_ca_file {
        let read = |key: &'static str, p: &std::path::Path| {
            std::fs::read(p).map_err(|source| E2tSetupError::File {
                key,
                path: p.to_path_buf(),
                source,
            })
        };
        let mut t = tonic::transport::ClientTlsConfig::new().ca_certificate(
            tonic::transport::Certificate::from_pem(read("e2t_ca_file", ca)?),
        );
        if let (Some(cert), Some(k)) = (&c.e2t_cert_file, &c.e2t_key_file) {
            t = t.identity(tonic::transport::Identity::from_pem(
                read("e2t_cert_file", cert)?,
                read("e2t_key_file", k)?,
            ));
        }
        ep = ep.tls_config(t).map_err(E2tSetupError::Tls)?;
    }
    Ok(ep)
}

/// The headers of a request about `node` in service model `model`.
pub(super) fn headers(node: &str, model: (&str, &str)) -> e2t::RequestHeaders {
    e2t::RequestHeaders {
        app_id: APP_ID.into(),
        app_instance_id: std::env::var("HOSTNAME").unwrap_or_else(|_| APP_ID.into()),
        e2_node_id: node.into(),
        service_model: Some(e2t::ServiceModel {
            name: model.0.into(),
            version: model.1.into(),
        }),
        encoding: e2t::Encoding::Asn1Per as i32,
    }
}

/// Checks what the E2T client needs before the xApp reports ready: the addresses parse, the
/// TLS files read, a topology file loads. An error names the key.
pub fn check(shared: &Shared) -> Result<(), XappError> {
    let c = &shared.config;
    if c.ric == crate::xapp::config::Ric::OranSc {
        return Ok(());
    }
    let Some(addr) = &c.e2t_address else {
        tracing::warn!(
            "e2t_address is not set: no E2 node will report (A1, REST, metrics and gRPC health \
             only); set it to SD-RAN's onos-e2t (e.g. onos-e2t:5150, or `serve --e2t HOST:PORT`)"
        );
        return Ok(());
    };
    endpoint(shared, addr, "e2t_address")?;
    if let Some(t) = &c.topo_address {
        endpoint(shared, t, "topo_address")?;
    }
    if let Some(f) = &c.topology_file {
        Topology::from_file(f).map_err(E2tSetupError::from)?;
    }
    Ok(())
}

/// Runs the E2T client until `cancel`: the topology, then one task per E2 node; with
/// `topo_address`, the topology is listed again every `topology_refresh_ms`, so that a node
/// that joins later is subscribed, one that leaves is let go and one whose cells changed is
/// subscribed again with them.
pub async fn run(shared: Arc<Shared>, cancel: CancellationToken) -> Result<(), XappError> {
    let Some(addr) = shared.config.e2t_address.clone() else {
        return Ok(());
    };
    let e2t_channel = endpoint(&shared, &addr, "e2t_address")?.connect_lazy();
    let topo = match (&shared.config.topology_file, &shared.config.topo_address) {
        (Some(_), _) => None,
        (None, Some(t)) => Some(endpoint(&shared, t, "topo_address")?.connect_lazy()),
        (None, None) => return Err(E2tSetupError::NoTopology.into()),
    };
    let refresh = Duration::from_millis(shared.config.topology_refresh_ms);
    let mut running: HashMap<String, Running> = HashMap::new();
    let (mut said_nodes, mut said_skipped, mut said_over) = (None, 0, 0);
    // Several replicas: only the nodes whose leases this replica holds are subscribed, and a
    // change of the leases held is acted on at once (not at the next listing).
    let mut held = shared.replica.as_ref().map(|r| r.held());
    // The last listing's nodes (within `max_e2_streams`), and when to list again.
    let mut listed: Option<Vec<NodeTopology>> = None;
    let mut next_listing = tokio::time::Instant::now();
    loop {
        // A file does not change under a running xApp: read once; onos-topo is listed again
        // every `topology_refresh_ms`.
        let due = topo.is_some() && tokio::time::Instant::now() >= next_listing;
        if listed.is_none() || due {
            let fresh = match (&shared.config.topology_file, &topo) {
                (Some(f), _) => Some((
                    Topology::from_file(f).map_err(E2tSetupError::from)?,
                    Vec::new(),
                )),
                (None, Some(ch)) => {
                    let max = shared.config.max_topology_bytes;
                    // The first listing is waited for (retried); later ones are tried once
                    // each period, the nodes running meanwhile.
                    if listed.is_none() {
                        match list_topology(ch.clone(), max, &cancel).await {
                            Some(t) => Some(t),
                            None => break, // cancelled
                        }
                    } else {
                        match list_once(ch.clone(), max).await {
                            Ok(t) => Some(t),
                            Err(e) => {
                                tracing::debug!("topology listing failed ({e}); the nodes go on");
                                None
                            }
                        }
                    }
                }
                (None, None) => return Err(E2tSetupError::NoTopology.into()),
            };
            next_listing = tokio::time::Instant::now() + refresh;
            if let Some((topology, skipped)) = fresh {
                listed = Some(take_listing(
                    &shared,
                    topology,
                    &skipped,
                    (&mut said_skipped, &mut said_over),
                ));
            }
        }
        let Some(all) = &listed else {
            continue;
        };
        shared.nodes.set_listed(all.len());
        if said_nodes != Some(all.len()) {
            said_nodes = Some(all.len());
            tracing::info!(e2t = %addr, nodes = all.len(), "E2T client: subscribing to every E2 node");
        }
        if let Some(h) = held.as_mut() {
            h.borrow_and_update();
        }
        let wanted = decide::held_nodes(&shared, all);
        // Nodes gone from the listing, listed with other cells, or no longer held: their task
        // ends. A task that ended by itself (its lease lapsed under it) is started again if
        // the node is held again.
        running.retain(|id, r| {
            let keep = !r.task.is_finished() && wanted.iter().any(|n| &n.id == id && **n == r.node);
            if !keep {
                r.cancel.cancel();
            }
            keep
        });
        for node in wanted {
            if running.contains_key(&node.id) {
                continue;
            }
            let token = cancel.child_token();
            let task = tokio::spawn(node_loop(
                shared.clone(),
                e2t_channel.clone(),
                node.clone(),
                token.clone(),
            ));
            running.insert(
                node.id.clone(),
                Running {
                    node: node.clone(),
                    cancel: token,
                    task,
                },
            );
        }
        // A file does not change under a running xApp: read once.
        let relist = async {
            if topo.is_some() {
                tokio::time::sleep_until(next_listing).await
            } else {
                std::future::pending::<()>().await
            }
        };
        let leases_changed = crate::replica::share::changed(held.as_mut());
        tokio::select! {
            _ = cancel.cancelled() => break,
            _ = relist => {}
            _ = leases_changed => {}
        }
    }
    for (_, r) in running {
        let _ = r.task.await;
    }
    Ok(())
}

/// The nodes of a fresh listing to subscribe to (the first `max_e2_streams`), saying (and
/// counting) what was left out when that changes.
fn take_listing(
    shared: &Shared,
    topology: Topology,
    skipped: &[e2::topology::TopologyError],
    (said_skipped, said_over): (&mut usize, &mut usize),
) -> Vec<NodeTopology> {
    if skipped.len() != *said_skipped {
        *said_skipped = skipped.len();
        if let Some(first) = skipped.first() {
            tracing::warn!(
                skipped = skipped.len(),
                "onos-topo objects left out of the topology (the rest is used); the \
                 first: {}",
                first.to_string().escape_debug()
            );
        }
    }
    let over = topology
        .nodes
        .len()
        .saturating_sub(shared.config.max_e2_streams);
    if over != *said_over {
        *said_over = over;
        if over > 0 {
            tracing::warn!(
                listed = topology.nodes.len(),
                max = shared.config.max_e2_streams,
                "more E2 nodes than max_e2_streams: subscribing to the first max_e2_streams"
            );
            for _ in 0..over {
                Metrics::reason(
                    &shared.metrics.connections_refused,
                    ConnectionRefused::MaxE2Streams,
                );
            }
        }
    }
    topology
        .nodes
        .into_iter()
        .take(shared.config.max_e2_streams)
        .collect()
}

/// A node's task and what it was started for.
struct Running {
    node: NodeTopology,
    cancel: CancellationToken,
    task: tokio::task::JoinHandle<()>,
}

/// A listing: the topology and the objects left out of it.
type Listing = (Topology, Vec<e2::topology::TopologyError>);

/// One topology listing, within [`LIST_DEADLINE`].
async fn list_once(ch: Channel, max_bytes: usize) -> Result<Listing, String> {
    let mut client = topo::topo_client::TopoClient::new(ch).max_decoding_message_size(max_bytes);
    let mut req = tonic::Request::new(topo::ListRequest::default());
    // A List that is never answered is retried, not waited on for ever.
    req.set_timeout(LIST_DEADLINE);
    let r = client.list(req).await.map_err(|s| s.to_string())?;
    let objects = r.into_inner().objects;
    // Building it is CPU work on an untrusted listing: off the async workers.
    let built = tokio::task::spawn_blocking(move || Topology::from_objects_skipping(&objects))
        .await
        .map_err(|e| e.to_string())?;
    built.map_err(|e| e.to_string())
}

/// Lists E2 nodes, cells and `contains` relations until it works or `cancel` fires.
async fn list_topology(
    ch: Channel,
    max_bytes: usize,
    cancel: &CancellationToken,
) -> Option<Listing> {
    let mut backoff = Backoff::new(Duration::from_millis(50), MAX_BACKOFF);
    let mut said = false;
    loop {
        let r = tokio::select! {
            _ = cancel.cancelled() => return None,
            r = list_once(ch.clone(), max_bytes) => r,
        };
        match r {
            Ok(t) => return Some(t),
            // Said once at info (an xApp started before its RIC waits for it), then at debug.
            Err(e) if !said => {
                said = true;
                tracing::info!("topology not available yet ({e}); retrying");
            }
            Err(e) => tracing::debug!("topology not available yet ({e}); retrying"),
        }
        tokio::select! {
            _ = cancel.cancelled() => return None,
            _ = tokio::time::sleep(backoff.next_wait()) => {}
        }
    }
}

/// One node: subscribe, handle, and subscribe again after a backoff when the stream ends.
async fn node_loop(
    shared: Arc<Shared>,
    ch: Channel,
    node: NodeTopology,
    cancel: CancellationToken,
) {
    let mut backoff = Backoff::new(Duration::from_millis(20), MAX_BACKOFF);
    // Answers to control calls outlive a subscription: an acknowledgement of a command sent on
    // one that has ended is handled by the next (the same node's key matches it).
    let (answers_tx, mut answers) = mpsc::unbounded_channel::<e2t_control::Settled>();
    // Since when E2T has not let the node be subscribed (an outage is said once at info when
    // it lasts UNREACHABLE_NOTICE; shorter gaps, as between a demo's rounds, at debug).
    let mut unreachable_since: Option<std::time::Instant> = None;
    let mut said = false;
    while !cancel.is_cancelled() {
        let sub = Subscription {
            shared: shared.clone(),
            ch: ch.clone(),
            node: &node,
            answers_tx: &answers_tx,
            cancel: &cancel,
        };
        let end = sub.run(&mut answers).await;
        // A subscription that delivered indications and was ended by E2T (a node drop ends it
        // with UNAVAILABLE) was healthy: the next attempt starts from the shortest backoff. One
        // the xApp ended for a protocol error keeps doubling: the same E2T would likely send
        // the same again.
        if end.healthy() {
            backoff.reset();
        }
        if end.indications > 0 {
            unreachable_since = None;
            said = false;
        }
        match &end.reason {
            EndReason::Cancelled => {
                decide::orphan(&shared, &node.id);
                return;
            }
            EndReason::Error(SubscriptionError::Subscribe(s))
                if s.code() == tonic::Code::Unavailable =>
            {
                let since = *unreachable_since.get_or_insert_with(std::time::Instant::now);
                if !said && since.elapsed() >= UNREACHABLE_NOTICE && shared.peer_log() {
                    said = true;
                    tracing::info!(
                        node = %node.id,
                        "E2T has not been reachable for {} s ({}); still retrying",
                        since.elapsed().as_secs(),
                        s.message().escape_debug()
                    );
                } else {
                    tracing::debug!(node = %node.id, "E2T Subscribe: {s}");
                }
            }
            EndReason::Error(e) if end.expected() => {
                tracing::debug!(node = %node.id, "E2T subscription ended: {e}")
            }
            EndReason::Error(e) => {
                if shared.peer_log() {
                    tracing::info!(node = %node.id, "E2T subscription: {}", e.to_string().escape_debug());
                }
            }
            EndReason::Closed => tracing::debug!(node = %node.id, "E2T closed the subscription"),
        }
        tokio::select! {
            _ = cancel.cancelled() => {
                decide::orphan(&shared, &node.id);
                return;
            }
            _ = tokio::time::sleep(backoff.next_wait()) => {}
        }
    }
}

/// How a subscription ended.
#[derive(Debug)]
enum EndReason {
    /// The xApp is shutting down (it unsubscribed).
    Cancelled,
    /// E2T closed the stream.
    Closed,
    /// An error.
    Error(SubscriptionError),
}

/// A subscription's end and what it delivered.
#[derive(Debug)]
struct SubscriptionEnd {
    indications: u64,
    reason: EndReason,
}

impl SubscriptionEnd {
    /// Whether it delivered and was not ended for a protocol error of E2T's.
    fn healthy(&self) -> bool {
        self.indications > 0 && !matches!(&self.reason, EndReason::Error(e) if e.is_protocol())
    }

    /// Whether it ended as subscriptions normally do.
    fn expected(&self) -> bool {
        matches!(&self.reason, EndReason::Error(e) if e.is_expected())
    }
}

/// One subscription to one node: its life from `Subscribe` to the stream's end.
struct Subscription<'a> {
    shared: Arc<Shared>,
    ch: Channel,
    node: &'a NodeTopology,
    answers_tx: &'a mpsc::UnboundedSender<e2t_control::Settled>,
    cancel: &'a CancellationToken,
}

/// What an open subscription handles.
struct Open {
    stream: tonic::Streaming<e2t::SubscribeResponse>,
    subs: e2t::subscription_service_client::SubscriptionServiceClient<Bounded>,
    connection: u64,
    /// The emulator's pacing offer (the subscription's serial), if any.
    pace: Option<u64>,
    worker: NodeWorker,
    /// Several replicas: the worker following the node, until its last records are written.
    following: Option<Following>,
    /// The subscription's measurement list when it names one per cell (how nameless UE
    /// reports are read); `None` for a subscription of the base names.
    layout: Option<Arc<sm::MeasurementLayout>>,
}

impl Subscription<'_> {
    /// Subscribes, registers the node, handles the stream until it ends, and unregisters.
    async fn run(
        self,
        answers: &mut mpsc::UnboundedReceiver<e2t_control::Settled>,
    ) -> SubscriptionEnd {
        let open = match self.open().await {
            Ok(Some(o)) => o,
            Ok(None) => {
                return SubscriptionEnd {
                    indications: 0,
                    reason: EndReason::Cancelled,
                };
            }
            Err(e) => {
                return SubscriptionEnd {
                    indications: 0,
                    reason: EndReason::Error(e),
                };
            }
        };
        let connection = open.connection;
        let end = self.handle(open, answers).await;
        self.shared.node_disconnected(connection);
        end
    }

    /// Opens the subscription and registers the node; `None` when cancelled first.
    async fn open(&self) -> Result<Option<Open>, SubscriptionError> {
        let sh = &self.shared;
        let node = self.node;
        let super::KpmPlan {
            served,
            neighbours,
            layout,
            trigger,
            action,
        } = super::KpmPlan::for_node(sh, node).map_err(SubscriptionError::Encode)?;
        if served.is_empty() {
            return Err(SubscriptionError::NoScenarioCell(node.id.clone()));
        }
        let max = sh.config.max_e2_message_bytes;
        // Its partial messages count against `e2_receive_buffer_bytes` with every other
        // stream's, and must complete within `e2_message_deadline_ms` ([`Bounded`]).
        let bounded = Bounded::new(self.ch.clone(), sh.e2_receive.clone());
        let mut subs = e2t::subscription_service_client::SubscriptionServiceClient::new(bounded)
            .max_decoding_message_size(max);
        let req = e2t::SubscribeRequest {
            headers: Some(headers(&node.id, sm::KPM_SM)),
            transaction_id: format!("{APP_ID}-kpm"),
            subscription: Some(e2t::SubscriptionSpec {
                event_trigger: Some(e2t::EventTrigger { payload: trigger }),
                actions: vec![e2t::Action {
                    id: 1,
                    r#type: e2t::ActionType::Report as i32,
                    payload: action,
                    subsequent_action: None,
                }],
            }),
            transaction_timeout: Some(prost_types::Duration {
                seconds: 60,
                nanos: 0,
            }),
        };
        let mut request = tonic::Request::new(req);
        if sh.replica.is_some() {
            // One of several replicas: a paced emulator waits for its answers to be applied.
            request.metadata_mut().insert(
                e2::SETTLES_HEADER,
                tonic::metadata::MetadataValue::from_static("1"),
            );
        }
        // A Subscribe that E2T never answers is tried again, not waited on for ever (the
        // deadline is on the answer's headers; the stream itself lives as long as E2T keeps it).
        let response = tokio::select! {
            _ = self.cancel.cancelled() => return Ok(None),
            r = tokio::time::timeout(SUBSCRIBE_DEADLINE, subs.subscribe(request)) => match r {
                Ok(r) => r.map_err(SubscriptionError::Subscribe)?,
                Err(_) => {
                    return Err(SubscriptionError::Subscribe(tonic::Status::deadline_exceeded(
                        format!("no answer within {} s", SUBSCRIBE_DEADLINE.as_secs()),
                    )));
                }
            },
        };
        // The emulator's pacing offer names the subscription (see `pacing.proto`).
        let pace = response
            .metadata()
            .get(e2::PACING_HEADER)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.parse::<u64>().ok());
        let stream = response.into_inner();
        let connection = NEXT_CONNECTION.fetch_add(1, Ordering::Relaxed);
        let mut worker = NodeWorker::new(sh.clone(), connection, &node.id, &served, &neighbours)?;
        let following = decide::share(sh, &mut worker, &node.id);
        let info = NodeInfo {
            connection,
            global_e2_node_id: node.id.clone(),
            served,
            neighbours,
            indications: 0,
        };
        if let Err(held) = sh.node_connected(info) {
            return Err(SubscriptionError::AlreadySubscribed {
                node: node.id.clone(),
                connection: held.connection,
            });
        }
        Ok(Some(Open {
            stream,
            subs,
            connection,
            pace,
            worker,
            following,
            layout,
        }))
    }

    /// Handles the open subscription's indications and the node's answers until the stream
    /// ends or the xApp shuts down (then it unsubscribes).
    async fn handle(
        &self,
        mut open: Open,
        answers: &mut mpsc::UnboundedReceiver<e2t_control::Settled>,
    ) -> SubscriptionEnd {
        let sh = &self.shared;
        let node = &self.node.id;
        // Their answers are a few hundred bytes: a larger one is E2T's protocol error.
        let control = e2t::control_service_client::ControlServiceClient::new(self.ch.clone())
            .max_decoding_message_size(ANSWER_BYTES);
        let mut pacing = pacing::pacing_client::PacingClient::new(self.ch.clone())
            .max_decoding_message_size(ANSWER_BYTES);
        let timeout = Duration::from_millis(sh.config.control_timeout_ms);
        let (mut indications, mut controls, mut settled) = (0u64, 0u64, 0u64);
        let end = |indications, reason| SubscriptionEnd {
            indications,
            reason,
        };
        loop {
            // Answers before indications: an acknowledgement that came in before a report is
            // applied before the report is decided on.
            let next = tokio::select! {
                biased;
                _ = self.cancel.cancelled() => {
                    decide::final_records(sh, &mut open.worker, node).await;
                    drop(open.following.take());
                    unsubscribe(open.subs, node).await;
                    return end(indications, EndReason::Cancelled);
                }
                a = answers.recv() => {
                    let Some(a) = a else { continue };
                    if let Some(answer) = &a.answer {
                        decide::answered(sh, &mut open.worker, answer, open.pace.is_some()).await;
                    }
                    // Paced: the emulator's next step waits until this subscription's
                    // answers are applied (those it gave: not a call it refused unread).
                    if let Some(subscription) = open
                        .pace
                        .filter(|&p| a.paced == Some(p) && a.by_node && sh.replica.is_some())
                    {
                        settled += 1;
                        let mut note = tonic::Request::new(pacing::SettledRequest {
                            e2_node_id: node.clone(),
                            settled,
                            subscription,
                        });
                        note.set_timeout(PACING_DEADLINE);
                        if let Err(s) = pacing.settled(note).await {
                            return end(indications, EndReason::Error(SubscriptionError::Pacing(s)));
                        }
                    }
                    continue;
                }
                m = open.stream.message() => m,
            };
            let m = match next {
                Ok(Some(m)) => m,
                Ok(None) => return end(indications, EndReason::Closed),
                Err(s) => {
                    let reason = match ReceiveRefused::of(&s) {
                        Some(ReceiveRefused::Budget { .. }) => Some(ProtocolError::ReceiveBudget),
                        Some(ReceiveRefused::Deadline(_)) => Some(ProtocolError::MessageDeadline),
                        None => None,
                    };
                    let e = SubscriptionError::Stream(s);
                    if let Some(r) =
                        reason.or(e.is_protocol().then_some(ProtocolError::UndecodableMessage))
                    {
                        Metrics::reason(&sh.metrics.protocol_errors, r);
                    }
                    return end(indications, EndReason::Error(e));
                }
            };
            let Some(e2t::subscribe_response::Message::Indication(ind)) = m.message else {
                continue;
            };
            // Several replicas: a node whose lease this replica no longer holds is another's
            // (or soon will be): not decided on here. Its task is being ended.
            if !decide::holds(sh, node) {
                decide::final_records(sh, &mut open.worker, node).await;
                drop(open.following.take());
                unsubscribe(open.subs, node).await;
                return end(indications, EndReason::Cancelled);
            }
            indications += 1;
            let arrived = super::Arrived {
                connection: open.connection,
                header: &ind.header,
                message: ind.payload,
                layout: open.layout.as_ref(),
                paced: open.pace.is_some(),
                held: None,
            };
            let decoded = match super::intake(sh, arrived, self.cancel).await {
                Intake::Decoded(d) => d,
                Intake::Shed => continue,
                Intake::Undecodable(e) => {
                    return end(
                        indications,
                        EndReason::Error(SubscriptionError::Indication(e)),
                    );
                }
                Intake::Cancelled => {
                    decide::final_records(sh, &mut open.worker, node).await;
                    drop(open.following.take());
                    unsubscribe(open.subs, node).await;
                    return end(indications, EndReason::Cancelled);
                }
            };
            let collected_ms = decoded.collection_time_ms;
            let paced = open.pace.is_some();
            let commands = match decide::decide(sh, &mut open.worker, node, &decoded, paced).await {
                Decided::Send(commands) => commands,
                Decided::LeaseLost => {
                    // Its last records are written (`decide` wrote them).
                    drop(open.following.take());
                    unsubscribe(open.subs, node).await;
                    return end(indications, EndReason::Cancelled);
                }
            };
            super::observe_report_age(sh, collected_ms, open.pace.is_some());
            controls += commands.len() as u64;
            for c in commands {
                tokio::spawn(e2t_control::send(
                    control.clone(),
                    node.clone(),
                    sh.cells.cgi(c.target),
                    c,
                    timeout,
                    open.pace,
                    self.answers_tx.clone(),
                ));
            }
            if let Some(subscription) = open.pace {
                let mut note = tonic::Request::new(pacing::ProcessedRequest {
                    e2_node_id: node.clone(),
                    indications,
                    controls,
                    subscription,
                });
                // An E2T that offers pacing and never answers the note ends this subscription
                // (it is opened again after a backoff), not the node's loop for ever.
                note.set_timeout(PACING_DEADLINE);
                if let Err(s) = pacing.processed(note).await {
                    return end(indications, EndReason::Error(SubscriptionError::Pacing(s)));
                }
            }
        }
    }
}

/// Ends the subscription at E2T on shutdown (best effort, 1 s), so that it does not outlive the
/// xApp until its transaction timeout.
async fn unsubscribe(
    mut subs: e2t::subscription_service_client::SubscriptionServiceClient<Bounded>,
    node: &str,
) {
    let mut req = tonic::Request::new(e2t::UnsubscribeRequest {
        headers: Some(headers(node, sm::KPM_SM)),
        transaction_id: format!("{APP_ID}-kpm"),
    });
    req.set_timeout(Duration::from_secs(1));
    if let Err(s) = subs.unsubscribe(req).await {
        // An E2T already gone (the emulator ending its run) answers with a transport error.
        tracing::debug!(node, "E2T Unsubscribe: {s}");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn subscription_ends_are_classified_by_grpc_code_not_by_message() {
        let oversized = SubscriptionError::Stream(tonic::Status::out_of_range("whatever"));
        let garbled = SubscriptionError::Stream(tonic::Status::internal("h2"));
        let node_gone = SubscriptionError::Stream(tonic::Status::unavailable("too large"));
        assert!(oversized.is_protocol() && garbled.is_protocol());
        assert!(!node_gone.is_protocol() && node_gone.is_expected());
        assert!(!oversized.is_expected());
        let bad = SubscriptionError::Indication(sm::SmError::Unsupported {
            what: "x",
            detail: "y".into(),
        });
        assert!(bad.is_protocol());
        let delivered = |reason| SubscriptionEnd {
            indications: 3,
            reason,
        };
        assert!(delivered(EndReason::Error(node_gone)).healthy());
        assert!(!delivered(EndReason::Error(oversized)).healthy());
        assert!(
            !SubscriptionEnd {
                indications: 0,
                reason: EndReason::Closed
            }
            .healthy()
        );
    }
}
