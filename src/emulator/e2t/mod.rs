//! The emulator as SD-RAN's `onos-e2t` and `onos-topo`: the server side of the vendored E2T
//! northbound API (`onos.e2t.e2.v1beta1` `SubscriptionService` and `ControlService`) and of
//! the topology API (`onos.topo.Topo/List`), with the emulated E2 nodes behind it, and the
//! emulator-only pacing side channel (`uav_handover.emulator.v1.Pacing`).
//!
//! The xApp dials this endpoint. Each accepted KPM subscription of node `i` becomes a
//! [`NodeHandle`] of the flight loop in [`super::run`]: what the loop sends the node as indications
//! and control answers is encoded here (E2SM-KPM indication in APER on the subscription's
//! stream; the pending `Control` call answered with an acknowledgement, or `ABORTED` with an
//! `onos.e2t.e2.v1beta1.Error` cause as onos-e2t answers a RIC CONTROL FAILURE, or
//! `UNAVAILABLE` when the subscription it came on was replaced before a node took it), and what
//! the xApp sends (decoded E2SM-RC handover controls, pacing notes) reaches the loop as events.

use std::collections::HashMap;
use std::net::SocketAddr;
use std::sync::atomic::{AtomicU32, AtomicU64};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use prost::Message;
use tokio::sync::{Notify, mpsc, oneshot};
use tokio_util::sync::CancellationToken;
use tonic::Status;

use super::node::{Arrivals, NodeEvent, NodeHandle, ToXapp};
use crate::e2::onos::e2t;
use crate::e2::topology::{CgiText, NodeTopology, Topology};
use crate::e2::{self, Cause, CauseValue, CellTable, Outcome, sm};

mod control;
mod pacing;
mod subscription;
mod topo;

/// Events the flight loop receives: (node index, generation, event).
pub type Events = mpsc::UnboundedSender<(usize, u32, NodeEvent)>;

/// The E2 node id E2T gives emulated node `i` (`e2:<node type>/<gNB id hex>`, as onos-e2t
/// names a gNB).
pub fn node_id(i: usize) -> String {
    format!("e2:1/{:x}", 1 + i)
}

/// A bound E2T endpoint, not yet serving: bind it first, give its address to the xApp, then
/// pass it to [`super::run`].
#[derive(Debug)]
pub struct E2tEndpoint {
    listener: tokio::net::TcpListener,
    tls: Option<tonic::transport::ServerTlsConfig>,
}

impl E2tEndpoint {
    /// Binds `addr` (port 0 picks one).
    pub async fn bind(addr: &str) -> std::io::Result<Self> {
        Ok(E2tEndpoint {
            listener: tokio::net::TcpListener::bind(addr).await?,
            tls: None,
        })
    }

    /// Serves TLS with `tls` (a server identity; with a client CA root, mutual TLS as SD-RAN
    /// deploys onos-e2t).
    pub fn with_tls(mut self, tls: tonic::transport::ServerTlsConfig) -> Self {
        self.tls = Some(tls);
        self
    }

    /// The bound address.
    pub fn local_addr(&self) -> std::io::Result<SocketAddr> {
        self.listener.local_addr()
    }
}

/// A subscription the xApp opened for a node.
struct Subscribed {
    node: usize,
    serial: u64,
    period_ms: u32,
    /// The subscription's measurement list, when it names one measurement per cell.
    layout: Option<Arc<sm::MeasurementLayout>>,
    stream: mpsc::Sender<Result<e2t::SubscribeResponse, Status>>,
    /// The xApp will note the control calls it settles ([`crate::e2::SETTLES_HEADER`]).
    settles: bool,
}

/// One node's side of the hub.
#[derive(Default)]
struct Slot {
    generation: u32,
    /// The subscription serving as this generation.
    serial: u64,
    /// Control requests the xApp sent on the current subscription.
    controls: u64,
}

/// What the services share.
struct Hub {
    topology: Topology,
    /// The scenario's cells by NR CGI.
    cells: CellTable,
    ids: HashMap<String, usize>,
    pace: bool,
    events: Events,
    subscribed: mpsc::UnboundedSender<Subscribed>,
    slots: Mutex<Vec<Slot>>,
    control_arrived: Notify,
    next_instance: AtomicU32,
    next_serial: AtomicU64,
    /// Control calls waiting for the node's answer, by instance.
    pending: Mutex<HashMap<u32, oneshot::Sender<Result<e2t::ControlResponse, Status>>>>,
}

/// The `UNAVAILABLE` answer to a control whose subscription ended before a node took it (at
/// its arrival, or in the flight loop: [`ToXapp::Unreached`]).
const SUBSCRIPTION_ENDED: &str =
    "the subscription this control was decided on has ended (E2 node reconnected)";

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

/// The serving E2T: hands out node handles as the xApp subscribes.
pub struct E2tServer {
    hub: Arc<Hub>,
    /// The xApp's subscriptions, by node.
    arrivals: Arrivals<Subscribed>,
    stop: CancellationToken,
    /// The serving task (it ends once `stop` fires and the streams have ended).
    task: Option<tokio::task::JoinHandle<()>>,
}

impl Drop for E2tServer {
    fn drop(&mut self) {
        self.stop.cancel();
    }
}

/// The topology of the emulated nodes: node `i` serves `layout[i].0` with neighbours
/// `layout[i].1` (scenario cell indices, named by `table`).
pub fn topology(layout: &[(Vec<usize>, Vec<usize>)], table: &CellTable) -> Topology {
    let cells = |v: &[usize]| v.iter().map(|&c| CgiText(table.cgi(c))).collect();
    Topology {
        nodes: layout
            .iter()
            .enumerate()
            .map(|(i, (s, n))| NodeTopology {
                id: node_id(i),
                cells: cells(s),
                neighbours: cells(n),
            })
            .collect(),
    }
}

impl E2tServer {
    /// Serves `endpoint` for the nodes of `layout` serving the cells of `cells` (over TLS if
    /// the endpoint has it); `pace` offers the pacing side channel. Fails only on a bad TLS
    /// configuration.
    pub fn start(
        endpoint: E2tEndpoint,
        layout: &[(Vec<usize>, Vec<usize>)],
        cells: CellTable,
        pace: bool,
        events: Events,
    ) -> Result<Self, tonic::transport::Error> {
        let mut builder = tonic::transport::Server::builder();
        if let Some(t) = endpoint.tls.clone() {
            builder = builder.tls_config(t)?;
        }
        Ok(Self::serve(builder, endpoint, layout, cells, pace, events))
    }

    fn serve(
        builder: tonic::transport::Server,
        endpoint: E2tEndpoint,
        layout: &[(Vec<usize>, Vec<usize>)],
        cells: CellTable,
        pace: bool,
        events: Events,
    ) -> Self {
        let topology = topology(layout, &cells);
        let (tx, rx) = mpsc::unbounded_channel();
        let hub = Arc::new(Hub {
            ids: (0..layout.len()).map(|i| (node_id(i), i)).collect(),
            topology,
            cells,
            pace,
            events,
            subscribed: tx,
            slots: Mutex::new((0..layout.len()).map(|_| Slot::default()).collect()),
            control_arrived: Notify::new(),
            next_instance: AtomicU32::new(1),
            next_serial: AtomicU64::new(1),
            pending: Mutex::new(HashMap::new()),
        });
        let stop = CancellationToken::new();
        let svc = Svc(hub.clone());
        let server = builder
            .tcp_nodelay(true)
            .add_service(
                e2t::subscription_service_server::SubscriptionServiceServer::new(svc.clone()),
            )
            .add_service(e2t::control_service_server::ControlServiceServer::new(
                svc.clone(),
            ))
            .add_service(crate::e2::onos::topo::topo_server::TopoServer::new(
                svc.clone(),
            ))
            .add_service(crate::e2::pacing::pacing_server::PacingServer::new(svc))
            .serve_with_incoming_shutdown(
                // Nagle off on accepted connections too (the builder's `tcp_nodelay` does not
                // reach an incoming stream): small unary calls would wait ~40 ms for an ACK.
                tonic::transport::server::TcpIncoming::from(endpoint.listener)
                    .with_nodelay(Some(true)),
                stop.clone().cancelled_owned(),
            );
        let task = tokio::spawn(async move {
            if let Err(e) = server.await {
                tracing::warn!("emulator E2T server: {e}");
            }
        });
        E2tServer {
            task: Some(task),
            hub,
            arrivals: Arrivals::new(rx, |s| s.node),
            stop,
        }
    }

    /// Stops serving, as onos-e2t stops: the open streams end (after the nodes' `End`), and
    /// the connections close with HTTP/2's goodbye instead of a reset, waited for up to
    /// `within` (then the process may exit without the xApp reading a transport error).
    pub async fn shutdown(mut self, within: Duration) {
        // Subscriptions not taken yet end here (their streams' senders are dropped).
        self.arrivals.close();
        self.stop.cancel();
        if let Some(task) = self.task.take() {
            let _ = tokio::time::timeout(within, task).await;
        }
    }

    /// Waits (up to `within`) for the xApp to subscribe to node `index`; its handle, as
    /// generation `generation`. Subscriptions to other nodes meanwhile are kept for later.
    pub async fn node(
        &mut self,
        index: usize,
        generation: u32,
        served: Vec<usize>,
        neighbours: Vec<usize>,
        within: Duration,
    ) -> Result<NodeHandle, String> {
        let late = || {
            format!(
                "the xApp did not subscribe to E2 node {} within {} s",
                node_id(index),
                within.as_secs()
            )
        };
        let s = self
            .arrivals
            .take(index, within, late, "the E2T server stopped")
            .await?;
        Ok(self.attach(index, generation, served, neighbours, s))
    }

    /// [`Self::node`] without waiting: the handle of a subscription to node `index` that has
    /// arrived (the newest), or `None` (a real-time run goes on without the node meanwhile).
    pub fn try_node(
        &mut self,
        index: usize,
        generation: u32,
        served: Vec<usize>,
        neighbours: Vec<usize>,
    ) -> Option<NodeHandle> {
        let s = self.arrivals.try_take(index)?;
        Some(self.attach(index, generation, served, neighbours, s))
    }

    /// Node `index`'s handle on subscription `s`, as generation `generation`.
    fn attach(
        &mut self,
        index: usize,
        generation: u32,
        served: Vec<usize>,
        neighbours: Vec<usize>,
        s: Subscribed,
    ) -> NodeHandle {
        {
            let mut slots = lock(&self.hub.slots);
            slots[index].generation = generation;
            slots[index].serial = s.serial;
            slots[index].controls = 0;
        }
        let (tx, rx) = mpsc::channel::<ToXapp>(1024);
        tokio::spawn(forward(
            self.hub.clone(),
            index,
            generation,
            rx,
            s.stream,
            s.layout,
        ));
        let mut h = NodeHandle::new(index, tx, s.period_ms, served, neighbours, generation);
        // Paced, an xApp that said so on Subscribe notes when it has applied the answers.
        h.settles = self.hub.pace && s.settles;
        h
    }
}

/// An indication on a subscription's stream, as onos-e2t relays it: the E2SM header and message
/// (`ASN1_PER`).
pub fn indication_response(header: Vec<u8>, payload: Vec<u8>) -> e2t::SubscribeResponse {
    e2t::SubscribeResponse {
        headers: Some(e2t::ResponseHeaders {
            encoding: e2t::Encoding::Asn1Per as i32,
        }),
        message: Some(e2t::subscribe_response::Message::Indication(
            e2t::Indication {
                header,
                payload,
                call_process_id: Vec::new(),
            },
        )),
    }
}

/// Forwards what the flight loop sends node `index` to the xApp: indications on the
/// subscription's stream, answers to the pending control calls. Ends the stream
/// (`UNAVAILABLE`, as E2T does when a node goes) when the loop drops the node; when the xApp
/// ends the subscription (it went away), tells the loop (`NodeEvent::Closed` of `generation`),
/// which waits for the xApp to subscribe again, and goes on answering the control calls (an
/// xApp that ended one subscription may still be waiting for them) until the loop drops it.
async fn forward(
    hub: Arc<Hub>,
    index: usize,
    generation: u32,
    mut from_loop: mpsc::Receiver<ToXapp>,
    stream: mpsc::Sender<Result<e2t::SubscribeResponse, Status>>,
    layout: Option<Arc<sm::MeasurementLayout>>,
) {
    let sender = node_id(index);
    let mut open = true;
    let closed = |hub: &Hub| {
        let why = format!("the xApp ended its subscription to E2 node {sender}");
        let _ = hub.events.send((index, generation, NodeEvent::Closed(why)));
    };
    loop {
        let m = tokio::select! {
            m = from_loop.recv() => m,
            _ = stream.closed(), if open => {
                open = false;
                closed(&hub);
                continue;
            }
        };
        let Some(m) = m else { break };
        match m {
            ToXapp::End => {
                // Ends the stream without a status: the run is over, the node is not lost.
                return;
            }
            ToXapp::Indication(_) if !open => {}
            ToXapp::Indication(ind) => {
                if ind.ues.is_empty() {
                    continue;
                }
                let (header, payload) =
                    match crate::cpu::timed(crate::cpu::Stage::EmulatorEncode, || {
                        sm::encode_indication_in(&ind, &sender, layout.as_deref())
                    }) {
                        Ok(x) => x,
                        Err(e) => {
                            tracing::warn!(node = index, "indication not encoded: {e}");
                            continue;
                        }
                    };
                let r = indication_response(header, payload);
                if open && stream.send(Ok(r)).await.is_err() {
                    open = false;
                    closed(&hub);
                }
            }
            ToXapp::Answer(a) => {
                let Some(call) = lock(&hub.pending).remove(&a.instance) else {
                    continue;
                };
                let _ = call.send(match a.outcome {
                    Outcome::Acked => Ok(e2t::ControlResponse {
                        headers: Some(e2t::ResponseHeaders {
                            encoding: e2t::Encoding::Asn1Per as i32,
                        }),
                        outcome: Some(e2t::ControlOutcome {
                            payload: Vec::new(),
                        }),
                    }),
                    Outcome::Failed { cause } => Err(failure_status(cause)),
                });
            }
            ToXapp::Unreached(instance) => {
                if let Some(call) = lock(&hub.pending).remove(&instance) {
                    let _ = call.send(Err(Status::unavailable(SUBSCRIPTION_ENDED)));
                }
            }
        }
    }
    let _ = stream
        .send(Err(Status::unavailable(format!(
            "E2 node {sender} disconnected"
        ))))
        .await;
}

/// A RIC CONTROL FAILURE as onos-e2t answers it: `ABORTED` with an
/// `onos.e2t.e2.v1beta1.Error` in the status details, and the cause label in the message.
pub fn failure_status(cause: Cause) -> Status {
    use e2t::error::Cause as C;
    use e2t::error::cause::Cause as K;
    use e2t::error::cause::{Misc, Ric};
    let kind = match cause.value {
        CauseValue::ControlProcessingOverload => K::Misc(Misc {
            r#type: e2t::error::cause::misc::Type::ControlProcessingOverload as i32,
        }),
        CauseValue::UnknownUe | CauseValue::CellNotDeclared => K::Ric(Ric {
            r#type: e2t::error::cause::ric::Type::ControlMessageInvalid as i32,
        }),
        _ => K::Ric(Ric {
            r#type: e2t::error::cause::ric::Type::ControlFailedToExecute as i32,
        }),
    };
    let err = e2t::Error {
        cause: Some(C { cause: Some(kind) }),
    };
    let details = e2::RpcStatus {
        code: tonic::Code::Aborted as i32,
        message: "an E2AP failure occurred".into(),
        details: vec![prost_types::Any {
            type_url: "type.googleapis.com/onos.e2t.e2.v1beta1.Error".into(),
            value: err.encode_to_vec(),
        }],
    };
    Status::with_details(
        tonic::Code::Aborted,
        format!("an E2AP failure occurred: {cause}"),
        details.encode_to_vec().into(),
    )
}

#[derive(Clone)]
struct Svc(Arc<Hub>);

impl Svc {
    /// The node a request is for, with its headers checked against the service model.
    fn node_of(
        &self,
        headers: Option<&e2t::RequestHeaders>,
        model: (&str, &str),
    ) -> Result<usize, Status> {
        let h = headers.ok_or_else(|| Status::invalid_argument("headers missing"))?;
        let sm = h.service_model.as_ref();
        if sm.map(|s| s.name.as_str()) != Some(model.0) {
            return Err(Status::not_found(format!(
                "service model {:?}: this E2T offers {} {} and {} {}",
                sm.map(|s| s.name.as_str()).unwrap_or(""),
                sm::KPM_SM.0,
                sm::KPM_SM.1,
                sm::RC_SM.0,
                sm::RC_SM.1
            )));
        }
        if h.encoding != e2t::Encoding::Asn1Per as i32 {
            return Err(Status::invalid_argument(
                "encoding: this E2T relays ASN1_PER payloads only",
            ));
        }
        self.0
            .ids
            .get(&h.e2_node_id)
            .copied()
            .ok_or_else(|| Status::not_found(format!("E2 node {:?} unknown", h.e2_node_id)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test]
    async fn an_unreached_control_fails_its_pending_call_unavailable_and_leaves_no_entry() {
        let endpoint = E2tEndpoint::bind("127.0.0.1:0").await.unwrap();
        let (events, _events_rx) = mpsc::unbounded_channel();
        let layout = vec![(vec![0, 1], vec![2])];
        let server =
            E2tServer::start(endpoint, &layout, CellTable::numbered(3), false, events).unwrap();
        let hub = server.hub.clone();
        let (call_tx, call_rx) = oneshot::channel();
        lock(&hub.pending).insert(7, call_tx);
        let (to_node, from_loop) = mpsc::channel(4);
        let (stream, _stream_rx) = mpsc::channel(4);
        let fwd = tokio::spawn(forward(hub.clone(), 0, 1, from_loop, stream, None));

        // An instance with no pending call is ignored; call 7's own answer fails it at once.
        to_node.send(ToXapp::Unreached(8)).await.unwrap();
        to_node.send(ToXapp::Unreached(7)).await.unwrap();
        let answer = tokio::time::timeout(Duration::from_secs(5), call_rx)
            .await
            .expect("the pending call was answered")
            .expect("answered, not dropped");
        let status = answer.expect_err("a control no node took is not acknowledged");
        assert_eq!(status.code(), tonic::Code::Unavailable, "{status:?}");
        assert_eq!(status.message(), SUBSCRIPTION_ENDED);
        assert!(lock(&hub.pending).is_empty());
        drop(to_node);
        fwd.await.unwrap();
    }
}
