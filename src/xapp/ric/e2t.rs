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

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Duration;

use tokio::sync::mpsc;
use tokio_util::sync::CancellationToken;
use tonic::transport::{Channel, Endpoint};

use super::Backoff;
use super::e2t_control;
pub use super::error::{E2tSetupError, SubscriptionError};
use crate::e2::onos::{e2t, topo};
use crate::e2::topology::{NodeTopology, Topology};
use crate::e2::{self, Answer, pacing, sm};
use crate::xapp::XappError;
use crate::xapp::control::NodeWorker;
use crate::xapp::metrics::{ConnectionRefused, Metrics, ProtocolError, Shed};
use crate::xapp::nodes::NodeInfo;
use crate::xapp::state::Shared;

/// The xApp's application id in E2T request headers.
pub const APP_ID: &str = "uav-handover";
/// Longest wait between two attempts to reach E2T or the topology service.
const MAX_BACKOFF: Duration = Duration::from_secs(5);
/// How long a topology List may take before it is tried again.
const LIST_DEADLINE: Duration = Duration::from_secs(10);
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

/// Runs the E2T client until `cancel`: the topology, then one task per E2 node.
pub async fn run(shared: Arc<Shared>, cancel: CancellationToken) -> Result<(), XappError> {
    let Some(addr) = shared.config.e2t_address.clone() else {
        return Ok(());
    };
    let e2t_channel = endpoint(&shared, &addr, "e2t_address")?.connect_lazy();
    let topology = match (&shared.config.topology_file, &shared.config.topo_address) {
        (Some(f), _) => Topology::from_file(f).map_err(E2tSetupError::from)?,
        (None, Some(t)) => {
            let ch = endpoint(&shared, t, "topo_address")?.connect_lazy();
            let max = shared.config.max_topology_bytes;
            let Some(t) = list_topology(ch, max, &cancel).await else {
                return Ok(());
            };
            t
        }
        (None, None) => return Err(E2tSetupError::NoTopology.into()),
    };
    // `max_e2_streams` bounds the subscriptions (one stream each).
    let max = shared.config.max_e2_streams;
    if topology.nodes.len() > max {
        tracing::warn!(
            listed = topology.nodes.len(),
            max,
            "more E2 nodes than max_e2_streams: subscribing to the first {max}"
        );
        for _ in max..topology.nodes.len() {
            Metrics::reason(
                &shared.metrics.connections_refused,
                ConnectionRefused::MaxE2Streams,
            );
        }
    }
    tracing::info!(
        e2t = %addr,
        nodes = topology.nodes.len().min(max),
        "E2T client: subscribing to every E2 node"
    );
    let mut tasks = Vec::new();
    for node in topology.nodes.into_iter().take(max) {
        tasks.push(tokio::spawn(node_loop(
            shared.clone(),
            e2t_channel.clone(),
            node,
            cancel.clone(),
        )));
    }
    for t in tasks {
        let _ = t.await;
    }
    Ok(())
}

/// Lists E2 nodes, cells and `contains` relations until it works or `cancel` fires.
async fn list_topology(
    ch: Channel,
    max_bytes: usize,
    cancel: &CancellationToken,
) -> Option<Topology> {
    let mut backoff = Backoff::new(Duration::from_millis(50), MAX_BACKOFF);
    let mut said = false;
    loop {
        let mut client =
            topo::topo_client::TopoClient::new(ch.clone()).max_decoding_message_size(max_bytes);
        let mut req = tonic::Request::new(topo::ListRequest::default());
        // A List that is never answered is retried, not waited on for ever.
        req.set_timeout(LIST_DEADLINE);
        let r = client.list(req).await;
        match r.map_err(|s| s.to_string()).and_then(|r| {
            Topology::from_objects_skipping(&r.into_inner().objects).map_err(|e| e.to_string())
        }) {
            Ok((t, skipped)) => {
                if let Some(first) = skipped.first() {
                    tracing::warn!(
                        skipped = skipped.len(),
                        "onos-topo objects left out of the topology (the rest is used); the \
                         first: {}",
                        first.to_string().escape_debug()
                    );
                }
                return Some(t);
            }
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
    let (answers_tx, mut answers) = mpsc::unbounded_channel::<Answer>();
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
            EndReason::Cancelled => return,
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
            _ = cancel.cancelled() => return,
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
    answers_tx: &'a mpsc::UnboundedSender<Answer>,
    cancel: &'a CancellationToken,
}

/// What an open subscription handles.
struct Open {
    stream: tonic::Streaming<e2t::SubscribeResponse>,
    subs: e2t::subscription_service_client::SubscriptionServiceClient<Channel>,
    connection: u64,
    /// The emulator's pacing offer (the subscription's serial), if any.
    pace: Option<u64>,
    worker: NodeWorker,
}

impl Subscription<'_> {
    /// Subscribes, registers the node, handles the stream until it ends, and unregisters.
    async fn run(self, answers: &mut mpsc::UnboundedReceiver<Answer>) -> SubscriptionEnd {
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
        let cells = |v: &[e2::topology::CgiText]| -> Vec<usize> {
            v.iter().filter_map(|c| sh.cells.cell(c.0)).collect()
        };
        let served = cells(&node.cells);
        let neighbours = cells(&node.neighbours);
        if served.is_empty() {
            return Err(SubscriptionError::NoScenarioCell(node.id.clone()));
        }
        let max = sh.config.max_e2_message_bytes;
        let mut subs =
            e2t::subscription_service_client::SubscriptionServiceClient::new(self.ch.clone())
                .max_decoding_message_size(max);
        let (trigger, action) = sm::encode_kpm_subscription(&sm::KpmSubscription {
            period_ms: sh.config.report_period_ms,
            measurements: e2::KPM_MEASUREMENTS.map(String::from).to_vec(),
        })
        .map_err(SubscriptionError::Encode)?;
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
        let response = tokio::select! {
            _ = self.cancel.cancelled() => return Ok(None),
            r = subs.subscribe(req) => r.map_err(SubscriptionError::Subscribe)?,
        };
        // The emulator's pacing offer names the subscription (see `pacing.proto`).
        let pace = response
            .metadata()
            .get(e2::PACING_HEADER)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.parse::<u64>().ok());
        let stream = response.into_inner();
        let connection = NEXT_CONNECTION.fetch_add(1, Ordering::Relaxed);
        let worker = NodeWorker::new(sh.clone(), connection, &node.id, &served, &neighbours)?;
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
        }))
    }

    /// Handles the open subscription's indications and the node's answers until the stream
    /// ends or the xApp shuts down (then it unsubscribes).
    async fn handle(
        &self,
        mut open: Open,
        answers: &mut mpsc::UnboundedReceiver<Answer>,
    ) -> SubscriptionEnd {
        let sh = &self.shared;
        let node = &self.node.id;
        let control = e2t::control_service_client::ControlServiceClient::new(self.ch.clone());
        let mut pacing = pacing::pacing_client::PacingClient::new(self.ch.clone());
        let timeout = Duration::from_millis(sh.config.control_timeout_ms);
        let (mut indications, mut controls) = (0u64, 0u64);
        let end = |indications, reason| SubscriptionEnd {
            indications,
            reason,
        };
        loop {
            let next = tokio::select! {
                _ = self.cancel.cancelled() => {
                    unsubscribe(open.subs, node).await;
                    return end(indications, EndReason::Cancelled);
                }
                a = answers.recv() => {
                    if let Some(a) = a {
                        open.worker.on_answer(&a);
                    }
                    continue;
                }
                m = open.stream.message() => m,
            };
            let m = match next {
                Ok(Some(m)) => m,
                Ok(None) => return end(indications, EndReason::Closed),
                Err(s) => {
                    let e = SubscriptionError::Stream(s);
                    if e.is_protocol() {
                        Metrics::reason(
                            &sh.metrics.protocol_errors,
                            ProtocolError::UndecodableMessage,
                        );
                    }
                    return end(indications, EndReason::Error(e));
                }
            };
            let Some(e2t::subscribe_response::Message::Indication(ind)) = m.message else {
                continue;
            };
            indications += 1;
            let undecodable = |e: sm::SmError| {
                Metrics::reason(
                    &sh.metrics.protocol_errors,
                    ProtocolError::UndecodableIndication,
                );
                end(
                    indications,
                    EndReason::Error(SubscriptionError::Indication(e)),
                )
            };
            // The header once: its collection time decides shedding, and dates the reports.
            let collected_ms = match sm::decode_indication_time(&ind.header) {
                Ok(t) => t,
                Err(e) => return undecodable(e),
            };
            // Unpaced (a real E2T), an indication collected longer ago than
            // `max_report_age_ms` is shed before its message is decoded (the costly part): an
            // xApp that fell behind catches up on fresh reports. Paced, the emulator's clock is
            // simulated.
            let max_age = sh.config.max_report_age_ms as i64;
            if open.pace.is_none() && max_age > 0 && unix_ms() - collected_ms > max_age {
                sh.metrics.indications_received.inc();
                sh.nodes.indication(open.connection);
                Metrics::reason(&sh.metrics.indications_shed, Shed::Stale);
                continue;
            }
            let decoded = match sm::decode_indication_message(collected_ms, &ind.payload) {
                Ok(d) => d,
                Err(e) => return undecodable(e),
            };
            let resolved = open.worker.resolve(&decoded);
            let commands = open.worker.on_indication(&resolved);
            if open.pace.is_none() {
                // The age of the data behind these decisions (clocks NTP-synchronised).
                let age_ms = (unix_ms() - collected_ms).max(0);
                sh.metrics.report_age_seconds.observe(age_ms as f64 / 1e3);
            }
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
                let note = pacing::ProcessedRequest {
                    e2_node_id: node.clone(),
                    indications,
                    controls,
                    subscription,
                };
                if let Err(s) = pacing.processed(note).await {
                    return end(indications, EndReason::Error(SubscriptionError::Pacing(s)));
                }
            }
        }
    }
}

/// The xApp's clock, Unix ms (what KPM collection times are compared with).
fn unix_ms() -> i64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_millis() as i64)
}

/// Ends the subscription at E2T on shutdown (best effort, 1 s), so that it does not outlive the
/// xApp until its transaction timeout.
async fn unsubscribe(
    mut subs: e2t::subscription_service_client::SubscriptionServiceClient<Channel>,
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
