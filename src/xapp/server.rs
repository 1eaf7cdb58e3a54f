//! The E2 endpoint (tonic): each E2 node holds one bidirectional stream. The node must open
//! with E2 SETUP; the xApp answers, subscribes to E2SM-KPM UE-level reports at the configured
//! period, and then handles indications and control answers in order. A protocol violation
//! ends that stream only (ERROR INDICATION, then `FAILED_PRECONDITION`); every other stream
//! goes on.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use tokio::sync::mpsc;
use tokio_stream::wrappers::ReceiverStream;
use tokio_util::sync::CancellationToken;
use tonic::{Request, Response, Status, Streaming};

use crate::e2::{self, Cgi, pb};
use crate::xapp::control::NodeWorker;
use crate::xapp::metrics::Metrics;
use crate::xapp::state::{NodeInfo, Shared};

/// The tonic service.
#[derive(Debug, Clone)]
pub struct E2Service {
    shared: Arc<Shared>,
    cancel: CancellationToken,
    next_connection: Arc<AtomicU64>,
    /// One permit per open stream (`max_e2_streams`).
    streams: Arc<tokio::sync::Semaphore>,
}

impl E2Service {
    /// A service over `shared`, whose streams end when `cancel` fires.
    pub fn new(shared: Arc<Shared>, cancel: CancellationToken) -> Self {
        E2Service {
            streams: Arc::new(tokio::sync::Semaphore::new(shared.config.max_e2_streams)),
            shared,
            cancel,
            next_connection: Arc::new(AtomicU64::new(1)),
        }
    }
}

type Outbound = mpsc::Sender<Result<pb::RicMessage, Status>>;

#[tonic::async_trait]
impl pb::e2_server::E2 for E2Service {
    type SessionStream = ReceiverStream<Result<pb::RicMessage, Status>>;

    async fn session(
        &self,
        request: Request<Streaming<pb::E2NodeMessage>>,
    ) -> Result<Response<Self::SessionStream>, Status> {
        let peer = request.remote_addr();
        let Ok(permit) = self.streams.clone().try_acquire_owned() else {
            Metrics::reason(&self.shared.metrics.connections_refused, "max-e2-streams");
            return Err(Status::resource_exhausted(format!(
                "{} E2 streams are open (max_e2_streams)",
                self.shared.config.max_e2_streams
            )));
        };
        let inbound = request.into_inner();
        let (tx, rx) = mpsc::channel(256);
        let connection = self.next_connection.fetch_add(1, Ordering::Relaxed);
        let shared = self.shared.clone();
        let cancel = self.cancel.clone();
        tokio::spawn(async move {
            let _permit = permit;
            tracing::debug!(connection, ?peer, "E2 stream opened");
            let mut node = NodeStream {
                shared,
                connection,
                tx,
                registered: false,
            };
            let end = node.run(inbound, cancel).await;
            if node.registered {
                node.shared.node_disconnected(connection);
            }
            let log = node.shared.peer_log();
            match end {
                Ok(()) if log => tracing::info!(connection, "E2 stream ended"),
                Ok(()) => {}
                Err(StreamEnd::PeerGone(why)) => {
                    if log {
                        tracing::info!(connection, "E2 node went away: {}", why.escape_debug())
                    }
                }
                Err(StreamEnd::Protocol { reason, detail }) => {
                    if log {
                        tracing::warn!(
                            connection,
                            reason,
                            "E2 protocol error, closing this stream: {}",
                            detail.escape_debug()
                        );
                    }
                    Metrics::reason(&node.shared.metrics.protocol_errors, reason);
                    let cause = e2::cause(pb::cause::Group::Protocol, reason, detail.clone());
                    let _ = node
                        .tx
                        .send(Ok(msg(pb::ric_message::Msg::ErrorIndication(
                            pb::ErrorIndication {
                                ric_request_id: None,
                                cause: Some(cause),
                            },
                        ))))
                        .await;
                    let _ = node
                        .tx
                        .send(Err(Status::failed_precondition(format!(
                            "{reason}: {detail}"
                        ))))
                        .await;
                }
            }
        });
        Ok(Response::new(ReceiverStream::new(rx)))
    }
}

/// How a stream ended other than by a clean close.
enum StreamEnd {
    /// The node closed or broke the stream, or stopped reading (with the transport's reason).
    PeerGone(String),
    /// The node broke the protocol.
    Protocol {
        /// Stable reason (metric label, cause value).
        reason: &'static str,
        /// For people.
        detail: String,
    },
}

/// How an inbound error ends the stream: a message too large for `max_e2_message_bytes` or one
/// that does not decode is the node's protocol error (counted, answered with an ERROR
/// INDICATION); anything else is the transport going away.
fn inbound_error(status: &Status, shared: &Shared) -> StreamEnd {
    let text = status.message();
    match status.code() {
        tonic::Code::OutOfRange | tonic::Code::ResourceExhausted if text.contains("too large") => {
            protocol(
                "message-too-large",
                format!(
                    "an E2 message above max_e2_message_bytes ({} bytes): {text}",
                    shared.config.max_e2_message_bytes
                ),
            )
        }
        tonic::Code::Internal if text.contains("decode") => protocol(
            "undecodable-message",
            format!("not an E2NodeMessage: {text}"),
        ),
        _ => StreamEnd::PeerGone(status.to_string()),
    }
}

fn msg(m: pb::ric_message::Msg) -> pb::RicMessage {
    pb::RicMessage { msg: Some(m) }
}

fn protocol(reason: &'static str, detail: impl Into<String>) -> StreamEnd {
    StreamEnd::Protocol {
        reason,
        detail: detail.into(),
    }
}

/// One node's stream.
struct NodeStream {
    shared: Arc<Shared>,
    connection: u64,
    tx: Outbound,
    registered: bool,
}

enum Phase {
    AwaitSetup,
    AwaitSubscription(pb::RicRequestId),
    Running,
}

impl NodeStream {
    async fn send(&self, m: pb::ric_message::Msg) -> Result<(), StreamEnd> {
        self.tx
            .send(Ok(msg(m)))
            .await
            .map_err(|_| StreamEnd::PeerGone("it stopped reading".into()))
    }

    /// Sends the KPM subscription (UE-level reports at the configured period); returns its id.
    async fn subscribe(&self) -> Result<pb::RicRequestId, StreamEnd> {
        let id = pb::RicRequestId {
            requestor_id: self.shared.config.requestor_id,
            instance_id: self.connection as u32,
        };
        self.send(pb::ric_message::Msg::SubscriptionRequest(
            pb::RicSubscriptionRequest {
                ric_request_id: Some(id),
                ran_function_id: e2::KPM_FUNCTION_ID,
                report_period_ms: self.shared.config.report_period_ms,
                measurements: e2::KPM_MEASUREMENTS.iter().map(|s| s.to_string()).collect(),
            },
        ))
        .await?;
        Ok(id)
    }

    async fn run(
        &mut self,
        mut inbound: Streaming<pb::E2NodeMessage>,
        cancel: CancellationToken,
    ) -> Result<(), StreamEnd> {
        use pb::e2_node_message::Msg as In;
        let mut phase = Phase::AwaitSetup;
        let mut worker: Option<NodeWorker> = None;
        let mut pace = false;
        loop {
            let next = tokio::select! {
                _ = cancel.cancelled() => return Ok(()),
                m = inbound.message() => m,
            };
            let m = match next {
                Ok(Some(m)) => m,
                Ok(None) => return Ok(()),
                Err(status) => return Err(inbound_error(&status, &self.shared)),
            };
            let Some(m) = m.msg else {
                return Err(protocol("empty-message", "E2NodeMessage without a message"));
            };
            match (&phase, m) {
                (Phase::AwaitSetup, In::SetupRequest(req)) => {
                    match self.setup(&req).and_then(|(info, w)| {
                        match self.shared.node_connected(info.clone()) {
                            Ok(()) => Ok((info, w)),
                            Err(held) => Err(e2::cause(
                                pb::cause::Group::Misc,
                                "duplicate-e2-node-id",
                                format!(
                                    "E2 node {} is already set up on connection {}",
                                    held.global_e2_node_id, held.connection
                                ),
                            )),
                        }
                    }) {
                        Ok((info, w)) => {
                            pace = req.pace_indications;
                            tracing::info!(
                                connection = self.connection,
                                node = %info.global_e2_node_id,
                                served = ?info.served,
                                "E2 node set up"
                            );
                            self.registered = true;
                            worker = Some(w);
                            self.send(pb::ric_message::Msg::SetupResponse(pb::E2SetupResponse {
                                transaction_id: req.transaction_id,
                                accepted_ran_functions: vec![
                                    e2::KPM_FUNCTION_ID,
                                    e2::RC_FUNCTION_ID,
                                ],
                            }))
                            .await?;
                            let id = self.subscribe().await?;
                            phase = Phase::AwaitSubscription(id);
                        }
                        Err(cause) => {
                            if self.shared.peer_log() {
                                tracing::warn!(
                                    connection = self.connection,
                                    "E2 setup refused: {}",
                                    cause.detail.escape_debug()
                                );
                            }
                            Metrics::reason(&self.shared.metrics.protocol_errors, "setup-refused");
                            self.send(pb::ric_message::Msg::SetupFailure(pb::E2SetupFailure {
                                transaction_id: req.transaction_id,
                                cause: Some(cause),
                            }))
                            .await?;
                            return Ok(());
                        }
                    }
                }
                (Phase::AwaitSetup, other) => {
                    return Err(protocol(
                        "message-not-compatible-with-receiver-state",
                        format!("{} before E2 SETUP", name(&other)),
                    ));
                }
                (Phase::AwaitSubscription(id), In::SubscriptionResponse(r)) => {
                    if r.ric_request_id != Some(*id) {
                        return Err(protocol(
                            "unknown-ric-request-id",
                            format!(
                                "subscription response for {:?}, expected {id:?}",
                                r.ric_request_id
                            ),
                        ));
                    }
                    phase = Phase::Running;
                }
                (Phase::AwaitSubscription(_), In::SubscriptionFailure(f)) => {
                    if self.shared.peer_log() {
                        tracing::warn!(
                            connection = self.connection,
                            "KPM subscription refused: {}",
                            e2::cause_label(f.cause.as_ref()).escape_debug()
                        );
                    }
                    Metrics::reason(&self.shared.metrics.protocol_errors, "subscription-refused");
                    return Ok(());
                }
                (Phase::Running, In::Indication(ind)) => {
                    let Some(w) = worker.as_mut() else {
                        return Err(protocol("internal", "no worker"));
                    };
                    for c in w.on_indication(&ind) {
                        self.send(pb::ric_message::Msg::ControlRequest(c)).await?;
                    }
                    if pace {
                        self.send(pb::ric_message::Msg::IndicationProcessed(
                            pb::IndicationProcessed {
                                ric_request_id: ind.ric_request_id,
                                sequence_number: ind.sequence_number,
                            },
                        ))
                        .await?;
                    }
                }
                (_, In::ControlAcknowledge(a)) if worker.is_some() => {
                    if let Some(w) = worker.as_mut() {
                        w.on_control_ack(&a);
                    }
                }
                (_, In::ControlFailure(f)) if worker.is_some() => {
                    if let Some(w) = worker.as_mut() {
                        w.on_control_failure(&f);
                    }
                }
                (_, In::ErrorIndication(e)) => {
                    if self.shared.peer_log() {
                        tracing::warn!(
                            connection = self.connection,
                            "error indication from node: {}",
                            e2::cause_label(e.cause.as_ref()).escape_debug()
                        );
                    }
                    Metrics::reason(
                        &self.shared.metrics.protocol_errors,
                        "error-indication-received",
                    );
                }
                (_, In::SubscriptionDeleteResponse(_)) => {}
                (_, In::Reset(r)) if worker.is_some() => {
                    // E2AP 8.3.3: every subscription of the node is gone; subscribe again.
                    tracing::info!(
                        connection = self.connection,
                        "E2 reset by node, subscribing again"
                    );
                    self.send(pb::ric_message::Msg::ResetResponse(
                        pb::E2NodeResetResponse {
                            transaction_id: r.transaction_id,
                        },
                    ))
                    .await?;
                    let id = self.subscribe().await?;
                    phase = Phase::AwaitSubscription(id);
                }
                (_, other) => {
                    return Err(protocol(
                        "message-not-compatible-with-receiver-state",
                        format!("unexpected {}", name(&other)),
                    ));
                }
            }
        }
    }

    /// Validates a setup request: identity, RAN functions (KPM and RC by OID), cells known to
    /// the scenario.
    fn setup(&self, req: &pb::E2SetupRequest) -> Result<(NodeInfo, NodeWorker), pb::Cause> {
        use pb::cause::Group;
        let sh = &self.shared;
        let id = req.global_e2_node_id.as_ref().ok_or_else(|| {
            e2::cause(
                Group::Protocol,
                "missing-global-e2-node-id",
                "global_e2_node_id missing",
            )
        })?;
        let plmn = Cgi::from_pb(
            Some(&pb::NrCgi {
                plmn_id: id.plmn_id.clone(),
                nr_cell_id: 0,
            }),
            "global_e2_node_id.plmn_id",
        )
        .map_err(|e| e2::cause(Group::Protocol, "bad-plmn", e.to_string()))?;
        for oid in [e2::KPM_OID, e2::RC_OID] {
            if !req.ran_functions.iter().any(|f| f.oid == oid) {
                return Err(e2::cause(
                    Group::RicService,
                    "ran-function-not-supported",
                    format!(
                        "the node must offer RAN function {oid} (E2SM-KPM and E2SM-RC are both needed)"
                    ),
                ));
            }
        }
        let cells = |list: &[pb::NrCgi], field: &'static str| -> Result<Vec<usize>, pb::Cause> {
            list.iter()
                .map(|c| {
                    let cgi = Cgi::from_pb(Some(c), field)
                        .map_err(|e| e2::cause(Group::Protocol, "bad-nr-cgi", e.to_string()))?;
                    sh.cell_of(cgi).ok_or_else(|| {
                        e2::cause(
                            Group::Misc,
                            "cell-not-in-scenario",
                            format!(
                                "{field}: cell {cgi} is not one of the xApp's {} scenario cells \
                                 ({} .. {}); start the xApp with the node's --scenario",
                                sh.scenario.cells.len(),
                                e2::cell_cgi(0),
                                e2::cell_cgi(sh.scenario.cells.len().saturating_sub(1))
                            ),
                        )
                    })
                })
                .collect()
        };
        let served = cells(&req.cells, "cells")?;
        if served.is_empty() {
            return Err(e2::cause(
                Group::Protocol,
                "no-cells",
                "the node declares no served cell",
            ));
        }
        let neighbours = cells(&req.neighbour_cells, "neighbour_cells")?;
        let info = NodeInfo {
            connection: self.connection,
            global_e2_node_id: format!("{}/gnb-{}", plmn.plmn_string(), id.gnb_id),
            served: served.clone(),
            neighbours: neighbours.clone(),
            indications: 0,
        };
        let w = NodeWorker::new(
            sh.clone(),
            self.connection,
            &info.global_e2_node_id,
            &served,
            &neighbours,
        )
        .map_err(|e| e2::cause(Group::Misc, "internal", e.to_string()))?;
        Ok((info, w))
    }
}

fn name(m: &pb::e2_node_message::Msg) -> &'static str {
    use pb::e2_node_message::Msg as In;
    match m {
        In::SetupRequest(_) => "E2SetupRequest",
        In::SubscriptionResponse(_) => "RicSubscriptionResponse",
        In::SubscriptionFailure(_) => "RicSubscriptionFailure",
        In::Indication(_) => "RicIndication",
        In::ControlAcknowledge(_) => "RicControlAcknowledge",
        In::ControlFailure(_) => "RicControlFailure",
        In::SubscriptionDeleteResponse(_) => "RicSubscriptionDeleteResponse",
        In::ErrorIndication(_) => "ErrorIndication",
        In::Reset(_) => "E2NodeReset",
    }
}
