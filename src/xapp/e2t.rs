//! The xApp as a client of SD-RAN's E2T northbound API (`onos.e2t.e2.v1beta1`, vendored
//! from onos-api) and of its topology service (`onos.topo`), the way an SD-RAN xApp reaches E2
//! nodes: it lists the E2 nodes and their cells (or reads `topology_file`), subscribes per
//! node to E2SM-KPM style 4 UE-level reports at `report_period_ms`, and sends each handover
//! as an E2SM-RC style 3 action 1 `Control` call; the call's answer is the node's (an
//! acknowledgement, or `ABORTED` with the E2AP cause, or the deadline `control_timeout_ms`).
//!
//! The decision loop is a network-free [`NodeWorker`] per subscription: each
//! indication is decoded from APER into the worker's messages, each command it returns is
//! encoded to APER. An undecodable indication ends that subscription (counted in
//! `protocol_errors_total`), which is opened again after a backoff, as is one the E2T ends;
//! the other nodes go on. A UE is named by its AMF UE NGAP ID in decimal.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Duration;

use tokio::sync::mpsc;
use tokio_util::sync::CancellationToken;
use tonic::transport::{Channel, Endpoint};

use crate::e2::onos::{e2t, topo};
use crate::e2::topology::{NodeTopology, Topology};
use crate::e2::{self, Cgi, pacing, pb, sm};
use crate::xapp::XappError;
use crate::xapp::control::NodeWorker;
use crate::xapp::metrics::Metrics;
use crate::xapp::state::{NodeInfo, Shared};

/// The xApp's application id in E2T request headers.
pub const APP_ID: &str = "uav-handover";
/// Longest wait between two attempts to reach E2T or the topology service.
const MAX_BACKOFF: Duration = Duration::from_secs(5);

/// Registry keys of E2T subscriptions (`NodeInfo.connection`), unique per process: one per
/// subscription opened. Answers are matched by the node's key, not by this.
static NEXT_CONNECTION: AtomicU64 = AtomicU64::new(1);

/// A channel to `addr` (`HOST:PORT`), with TLS when the configuration gives a CA (and mutual
/// TLS with a client certificate).
fn endpoint(shared: &Shared, addr: &str, key: &'static str) -> Result<Endpoint, XappError> {
    let c = &shared.config;
    let tls = c.e2t_ca_file.is_some();
    let url = format!("{}://{addr}", if tls { "https" } else { "http" });
    let mut ep = Endpoint::from_shared(url.clone())
        .map_err(|e| XappError::E2t(format!("{key}: `{addr}` is not HOST:PORT: {e}")))?
        .tcp_nodelay(true)
        .connect_timeout(Duration::from_secs(5))
        .http2_keep_alive_interval(Duration::from_secs(c.e2_keepalive_s))
        .keep_alive_timeout(Duration::from_secs(10))
        .tcp_keepalive(Some(Duration::from_secs(c.e2_keepalive_s)));
    if let Some(ca) = &c.e2t_ca_file {
        let read = |k: &str, p: &std::path::Path| {
            std::fs::read(p).map_err(|e| XappError::E2t(format!("{k}: {}: {e}", p.display())))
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
        ep = ep
            .tls_config(t)
            .map_err(|e| XappError::E2t(format!("e2t_ca_file: {e}")))?;
    }
    Ok(ep)
}

fn headers(node: &str, model: (&str, &str)) -> e2t::RequestHeaders {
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
        Topology::from_file(f).map_err(|e| XappError::E2t(e.to_string()))?;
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
        (Some(f), _) => Topology::from_file(f).map_err(|e| XappError::E2t(e.to_string()))?,
        (None, Some(t)) => {
            let ch = endpoint(&shared, t, "topo_address")?.connect_lazy();
            let Some(t) = list_topology(ch, &cancel).await else {
                return Ok(());
            };
            t
        }
        (None, None) => {
            return Err(XappError::E2t(
                "e2t_address needs topo_address or topology_file (where the E2 nodes are listed)"
                    .into(),
            ));
        }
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
            Metrics::reason(&shared.metrics.connections_refused, "max-e2-streams");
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
async fn list_topology(ch: Channel, cancel: &CancellationToken) -> Option<Topology> {
    let mut backoff = Duration::from_millis(50);
    loop {
        let mut client = topo::topo_client::TopoClient::new(ch.clone());
        let r = client.list(topo::ListRequest::default()).await;
        match r.map_err(|s| s.to_string()).and_then(|r| {
            Topology::from_objects(&r.into_inner().objects).map_err(|e| e.to_string())
        }) {
            Ok(t) => return Some(t),
            Err(e) => tracing::info!("topology not available yet ({e}); retrying"),
        }
        tokio::select! {
            _ = cancel.cancelled() => return None,
            _ = tokio::time::sleep(backoff) => {}
        }
        backoff = (backoff * 2).min(MAX_BACKOFF);
    }
}

/// One node: subscribe, handle, and subscribe again after a backoff when the stream ends.
async fn node_loop(
    shared: Arc<Shared>,
    ch: Channel,
    node: NodeTopology,
    cancel: CancellationToken,
) {
    let mut backoff = Duration::from_millis(20);
    // Answers to control calls outlive a subscription: an acknowledgement of a command sent on
    // one that has ended is handled by the next (the same node's key matches it).
    let (answers_tx, mut answers) = mpsc::unbounded_channel::<Answer>();
    while !cancel.is_cancelled() {
        let link = Link {
            answers_tx: &answers_tx,
            answers: &mut answers,
        };
        let mut healthy = false;
        let result = subscription(&shared, ch.clone(), &node, link, &cancel, &mut healthy).await;
        // A subscription that delivered indications and was ended by E2T (a node drop ends it
        // with UNAVAILABLE) was healthy: the next attempt starts from the shortest backoff. One
        // the xApp ended for a protocol error keeps doubling: the same E2T would likely send
        // the same again.
        if healthy {
            backoff = Duration::from_millis(20);
        }
        match result {
            Ok(()) => {}
            Err(why) => {
                if shared.peer_log() {
                    tracing::info!(node = %node.id, "E2T subscription: {}", why.escape_debug());
                }
            }
        }
        tokio::select! {
            _ = cancel.cancelled() => return,
            _ = tokio::time::sleep(backoff) => {}
        }
        backoff = (backoff * 2).min(MAX_BACKOFF);
    }
}

/// An answer to a control call, for the node's loop.
enum Answer {
    Ack(pb::RicControlAcknowledge),
    Failure(pb::RicControlFailure),
}

/// The node's answer channel, lent to each subscription in turn.
struct Link<'a> {
    answers_tx: &'a mpsc::UnboundedSender<Answer>,
    answers: &'a mut mpsc::UnboundedReceiver<Answer>,
}

/// One subscription's life; `healthy` set when it delivered indications and did not end for a
/// protocol error of E2T's (an undecodable or oversized message).
async fn subscription(
    shared: &Arc<Shared>,
    ch: Channel,
    node: &NodeTopology,
    link: Link<'_>,
    cancel: &CancellationToken,
    healthy: &mut bool,
) -> Result<(), String> {
    let cells = |v: &[crate::e2::topology::CgiText]| -> Vec<usize> {
        v.iter().filter_map(|c| shared.cell_of(c.0)).collect()
    };
    let served = cells(&node.cells);
    let neighbours = cells(&node.neighbours);
    if served.is_empty() {
        return Err(format!(
            "E2 node {} serves no cell of the scenario; check the xApp's --scenario",
            node.id
        ));
    }
    let max = shared.config.max_e2_message_bytes;
    let mut subs = e2t::subscription_service_client::SubscriptionServiceClient::new(ch.clone())
        .max_decoding_message_size(max);
    let control = e2t::control_service_client::ControlServiceClient::new(ch.clone());
    let (trigger, action) = sm::encode_kpm_subscription(&sm::KpmSubscription {
        period_ms: shared.config.report_period_ms,
        measurements: e2::KPM_MEASUREMENTS.map(String::from).to_vec(),
    })
    .map_err(|e| e.to_string())?;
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
        _ = cancel.cancelled() => return Ok(()),
        r = subs.subscribe(req) => r.map_err(|s| format!("Subscribe: {s}"))?,
    };
    // The emulator's pacing offer names the subscription (see `pacing.proto`).
    let pace = response
        .metadata()
        .get(e2::PACING_HEADER)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<u64>().ok());
    let mut stream = response.into_inner();
    let connection = NEXT_CONNECTION.fetch_add(1, Ordering::Relaxed);
    let info = NodeInfo {
        connection,
        global_e2_node_id: node.id.clone(),
        served: served.clone(),
        neighbours: neighbours.clone(),
        indications: 0,
    };
    if let Err(held) = shared.node_connected(info) {
        return Err(format!(
            "E2 node {} already subscribed on connection {}",
            node.id, held.connection
        ));
    }
    let result = handle(
        shared,
        ch,
        subs,
        control,
        node,
        &served,
        &neighbours,
        connection,
        pace,
        &mut stream,
        link,
        cancel,
    )
    .await;
    shared.node_disconnected(connection);
    let (delivered, result) = match result {
        Ok(indications) => (indications > 0, Ok(())),
        Err(end) => (end.indications > 0 && !end.protocol, Err(end.why)),
    };
    *healthy = delivered;
    result
}

/// Why a subscription's handling ended with an error.
struct Ended {
    /// Indications delivered before.
    indications: u64,
    /// A protocol error of the peer's (counted in `protocol_errors_total`).
    protocol: bool,
    /// What happened.
    why: String,
}

#[allow(clippy::too_many_arguments)]
async fn handle(
    shared: &Arc<Shared>,
    ch: Channel,
    subs: e2t::subscription_service_client::SubscriptionServiceClient<Channel>,
    control: e2t::control_service_client::ControlServiceClient<Channel>,
    node: &NodeTopology,
    served: &[usize],
    neighbours: &[usize],
    connection: u64,
    pace: Option<u64>,
    stream: &mut tonic::Streaming<e2t::SubscribeResponse>,
    link: Link<'_>,
    cancel: &CancellationToken,
) -> Result<u64, Ended> {
    let ended = |indications: u64, protocol: bool, why: String| Ended {
        indications,
        protocol,
        why,
    };
    let mut worker = NodeWorker::new(shared.clone(), connection, &node.id, served, neighbours)
        .map_err(|e| ended(0, false, e.to_string()))?;
    let mut pacing = pacing::pacing_client::PacingClient::new(ch);
    let Link {
        answers_tx,
        answers,
    } = link;
    let timeout = Duration::from_millis(shared.config.control_timeout_ms);
    let (mut indications, mut controls) = (0u64, 0u64);
    loop {
        let next = tokio::select! {
            _ = cancel.cancelled() => {
                unsubscribe(subs, &node.id).await;
                return Ok(indications);
            }
            a = answers.recv() => {
                match a {
                    Some(Answer::Ack(a)) => worker.on_control_ack(&a),
                    Some(Answer::Failure(f)) => worker.on_control_failure(&f),
                    None => {}
                }
                continue;
            }
            m = stream.message() => m,
        };
        let m = match next {
            Ok(Some(m)) => m,
            Ok(None) => return Ok(indications),
            Err(s) => {
                let protocol =
                    s.message().contains("too large") || s.code() == tonic::Code::Internal;
                if protocol {
                    Metrics::reason(&shared.metrics.protocol_errors, "undecodable-message");
                }
                return Err(ended(indications, protocol, format!("stream ended: {s}")));
            }
        };
        let Some(e2t::subscribe_response::Message::Indication(ind)) = m.message else {
            continue;
        };
        indications += 1;
        // Unpaced (a real E2T), an indication collected longer ago than `max_report_age_ms` is
        // shed before its message is decoded (the costly part): an xApp that fell behind
        // catches up on fresh reports. Paced, the emulator's clock is simulated.
        let undecodable = |e: sm::SmError| {
            Metrics::reason(&shared.metrics.protocol_errors, "undecodable-indication");
            ended(indications, true, format!("indication: {e}"))
        };
        // The header once: its collection time decides shedding, and dates the reports.
        let collected_ms = sm::decode_indication_time(&ind.header).map_err(undecodable)?;
        let max_age = shared.config.max_report_age_ms as i64;
        if pace.is_none() && max_age > 0 && unix_ms() - collected_ms > max_age {
            shared.metrics.indications_received.inc();
            shared.node_indication(connection);
            Metrics::reason(&shared.metrics.indications_shed, "stale");
            continue;
        }
        let decoded =
            sm::decode_indication_message(collected_ms, &ind.payload).map_err(undecodable)?;
        let commands = worker.on_indication(&e2::indication_to_pb(&decoded, indications));
        if pace.is_none() {
            // The age of the data behind these decisions (clocks NTP-synchronised).
            let age_ms = (unix_ms() - collected_ms).max(0);
            shared
                .metrics
                .report_age_seconds
                .observe(age_ms as f64 / 1e3);
        }
        controls += commands.len() as u64;
        for c in commands {
            tokio::spawn(send_control(
                control.clone(),
                node.id.clone(),
                c,
                timeout,
                pace,
                answers_tx.clone(),
            ));
        }
        if let Some(subscription) = pace {
            let note = pacing::ProcessedRequest {
                e2_node_id: node.id.clone(),
                indications,
                controls,
                subscription,
            };
            if let Err(s) = pacing.processed(note).await {
                return Err(ended(indications, false, format!("pacing: {s}")));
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
        tracing::info!(node, "E2T Unsubscribe: {s}");
    }
}

/// Sends one handover as an E2SM-RC control and reports the node's answer.
async fn send_control(
    mut client: e2t::control_service_client::ControlServiceClient<Channel>,
    node: String,
    c: pb::RicControlRequest,
    timeout: Duration,
    paced: Option<u64>,
    answers: mpsc::UnboundedSender<Answer>,
) {
    let failure = |value: &str, detail: String| {
        Answer::Failure(pb::RicControlFailure {
            ric_request_id: c.ric_request_id,
            ran_function_id: e2::RC_FUNCTION_ID,
            ue_id: c.ue_id.clone(),
            cause: Some(e2::cause(pb::cause::Group::RicRequest, value, detail)),
        })
    };
    let target = Cgi::from_pb(c.target_cell.as_ref(), "target_cell");
    let (Ok(ue), Ok(target)) = (c.ue_id.parse::<u64>(), target) else {
        // A UE planned under a name that is not an AMF UE NGAP ID cannot be addressed.
        let _ = answers.send(failure(
            "control-message-invalid",
            format!("UE {:?} is not an AMF UE NGAP ID", c.ue_id),
        ));
        return;
    };
    let (header, payload) = match sm::encode_handover(&sm::Handover { ue, target }) {
        Ok(x) => x,
        Err(e) => {
            let _ = answers.send(failure("control-message-invalid", e.to_string()));
            return;
        }
    };
    let mut req = tonic::Request::new(e2t::ControlRequest {
        headers: Some(headers(&node, sm::RC_SM)),
        message: Some(e2t::ControlMessage { header, payload }),
        call_process_id: Vec::new(),
    });
    req.set_timeout(timeout);
    if let Some(s) = paced {
        req.metadata_mut().insert(
            e2::SUBSCRIPTION_HEADER,
            tonic::metadata::MetadataValue::from(s),
        );
    }
    let answer = match client.control(req).await {
        Ok(_) => Answer::Ack(pb::RicControlAcknowledge {
            ric_request_id: c.ric_request_id,
            ran_function_id: e2::RC_FUNCTION_ID,
            ue_id: c.ue_id.clone(),
        }),
        // The deadline: the session's own timeout counts it (the call is gone: no late ack).
        Err(s)
            if s.code() == tonic::Code::DeadlineExceeded || s.code() == tonic::Code::Cancelled =>
        {
            return;
        }
        Err(s) => failure_of(&c, &s),
    };
    let _ = answers.send(answer);
}

/// An onos RIC cause by its E2AP name (E2AP §9.2.1 CauseRICrequest, spaces as dashes), the
/// names [`e2::KNOWN_CAUSE_VALUES`] keeps as metric labels.
fn e2ap_ric_cause(t: e2t::error::cause::ric::Type) -> &'static str {
    use e2t::error::cause::ric::Type as T;
    match t {
        T::Unspecified => "unspecified",
        T::RanFunctionIdInvalid => "ran-function-id-invalid",
        T::ActionNotSupported => "action-not-supported",
        T::ExcessiveActions => "excessive-actions",
        T::DuplicateAction => "duplicate-action",
        T::DuplicateEvent => "duplicate-event-trigger",
        T::FunctionResourceLimit => "function-resource-limit",
        T::RequestIdUnknown => "request-id-unknown",
        T::InconsistentActionSubsequentActionSequence => {
            "inconsistent-action-subsequent-action-sequence"
        }
        T::ControlMessageInvalid => "control-message-invalid",
        T::CallProcessIdInvalid => "ric-call-process-id-invalid",
        T::ControlTimerExpired => "control-timer-expired",
        T::ControlFailedToExecute => "control-failed-to-execute",
        T::ControlSystemNotReady => "system-not-ready",
    }
}

/// A failed control call as the E2AP failure it reports: the cause from the
/// `onos.e2t.e2.v1beta1.Error` detail when there is one.
fn failure_of(c: &pb::RicControlRequest, s: &tonic::Status) -> Answer {
    use prost::Message;
    let cause = e2::RpcStatus::decode(s.details())
        .ok()
        .and_then(|st| {
            st.details
                .into_iter()
                .find(|d| d.type_url.ends_with("onos.e2t.e2.v1beta1.Error"))
        })
        .and_then(|d| e2t::Error::decode(d.value.as_slice()).ok())
        .and_then(|e| e.cause)
        .and_then(|c| c.cause);
    use e2t::error::cause::Cause as K;
    let (group, value) = match cause {
        Some(K::Ric(r)) => (
            pb::cause::Group::RicRequest,
            e2t::error::cause::ric::Type::try_from(r.r#type)
                .map(e2ap_ric_cause)
                .unwrap_or("unspecified")
                .to_string(),
        ),
        Some(K::Misc(m)) => (
            pb::cause::Group::Misc,
            e2t::error::cause::misc::Type::try_from(m.r#type)
                .map(|t| t.as_str_name().to_ascii_lowercase().replace('_', "-"))
                .unwrap_or_else(|_| "unspecified".into()),
        ),
        Some(K::Protocol(_)) => (pb::cause::Group::Protocol, "unspecified".into()),
        Some(K::RicService(_)) => (pb::cause::Group::RicService, "unspecified".into()),
        Some(K::Transport(_)) => (pb::cause::Group::Transport, "unspecified".into()),
        Some(K::Unknown(_)) | None => (pb::cause::Group::Misc, "unspecified".into()),
    };
    Answer::Failure(pb::RicControlFailure {
        ric_request_id: c.ric_request_id,
        ran_function_id: e2::RC_FUNCTION_ID,
        ue_id: c.ue_id.clone(),
        cause: Some(e2::cause(group, &value, s.message().to_string())),
    })
}
