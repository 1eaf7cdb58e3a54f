//! The emulator as O-RAN SC's Near-RT RIC platform, the parts an xApp talks to: e2term over
//! RMR (E2AP in APER: RIC indications out, RIC control requests in, their acknowledgements or
//! failures out), the subscription manager's REST API (`/ric/v1/subscriptions`, with the
//! notification POSTed back to the xApp) and the E2 manager's node list (`/v1/nodeb/...`),
//! both on one HTTP port. `docs/oran-sc/e2-interfaces.md` has the behaviour it follows.
//!
//! It gives the flight loop ([`super::run`]) the same [`NodeHandle`]s and [`NodeEvent`]s as
//! the E2T front ([`super::e2t`]): each accepted KPM subscription of node `i` becomes a handle
//! once its notification was delivered (the xApp then knows the E2 event instance id its
//! indications carry as RMR `sub_id` and E2AP `ricInstanceID`). A subscription DELETEd ends
//! the node's stream (the loop waits for the next). Paced runs (`--speed max`) take the
//! xApp's pacing note, an emulator-only RMR message ([`oransc::PACING_MTYPE`]) sent after the
//! controls it announces on the same connection, so it cannot overtake them.

use std::collections::HashMap;
use std::net::SocketAddr;
use std::sync::atomic::{AtomicU32, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use axum::extract::{Path, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use axum::routing::{delete, get, post};
use tokio::sync::mpsc;
use tokio_util::sync::CancellationToken;

use super::node::{Arrivals, ControlRequest, NodeEvent, NodeHandle, ToXapp};
use crate::e2::e2ap::{self, Pdu, RequestId};
use crate::e2::oransc::{self, e2mgr, submgr};
use crate::e2::{CellTable, Outcome, sm};
use crate::rmr::{self, Message, Received, Rmr, RmrConfig};

/// Events the flight loop receives: (node index, generation, event).
pub type Events = mpsc::UnboundedSender<(usize, u32, NodeEvent)>;

/// How long a notification may take to be accepted (`200`) before the subscription is given
/// up; the subscription manager retries 10 times, 5 s apart, and so does this (100 ms apart).
const NOTIFY_TRIES: u32 = 10;

/// How often a paced run checks that each subscriber can still be reached.
const REACH_EVERY: Duration = Duration::from_millis(100);

/// The bound ports, not yet serving: e2term's RMR data port and the REST port (subscription
/// manager and E2 manager).
#[derive(Debug)]
pub struct OranScEndpoint {
    rmr: SocketAddr,
    rmr_listener: tokio::net::TcpListener,
    http: tokio::net::TcpListener,
}

impl OranScEndpoint {
    /// Binds the REST port `http` and e2term's RMR port `rmr` (port 0 picks one); both serve
    /// from [`OranScServer::start`] on.
    pub async fn bind(rmr: &str, http: &str) -> std::io::Result<Self> {
        let rmr_listener = tokio::net::TcpListener::bind(rmr).await?;
        Ok(OranScEndpoint {
            rmr: rmr_listener.local_addr()?,
            rmr_listener,
            http: tokio::net::TcpListener::bind(http).await?,
        })
    }

    /// e2term's RMR address (where the xApp sends its controls).
    pub fn rmr_addr(&self) -> SocketAddr {
        self.rmr
    }

    /// The REST address (`submgr` and `e2mgr` base URL).
    pub fn http_addr(&self) -> std::io::Result<SocketAddr> {
        self.http.local_addr()
    }
}

/// One E2 subscription the subscription manager holds.
#[derive(Clone)]
struct Sub {
    node: usize,
    serial: u64,
    rest_id: String,
    /// The xApp's RMR endpoint (`Host` with `http` -> `rmr`, `:RMRPort`).
    xapp_rmr: String,
    ended: CancellationToken,
}

/// A subscription whose notification was delivered: the loop may take it.
struct Subscribed {
    node: usize,
    serial: u64,
    instance: u16,
    period_ms: u32,
    layout: Option<Arc<sm::MeasurementLayout>>,
    xapp_rmr: String,
    ended: CancellationToken,
}

/// A control request waiting for the node's answer.
struct Pending {
    xapp_rmr: String,
    meid: String,
    request: RequestId,
    ran_function: u16,
    call_process_id: Option<Vec<u8>>,
}

#[derive(Default)]
struct Slot {
    generation: u32,
    serial: u64,
}

struct Hub {
    names: Vec<String>,
    cells: CellTable,
    pace: bool,
    events: Events,
    subscribed: mpsc::UnboundedSender<Subscribed>,
    slots: Mutex<Vec<Slot>>,
    /// By E2 event instance id.
    subs: Mutex<HashMap<u16, Sub>>,
    pending: Mutex<HashMap<u32, Pending>>,
    next_instance: AtomicU32,
    next_serial: AtomicU64,
    next_e2_instance: Mutex<u16>,
    rmr: Rmr,
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

/// The serving platform: hands out node handles as the xApp subscribes.
pub struct OranScServer {
    hub: Arc<Hub>,
    /// The xApp's subscriptions, by node.
    arrivals: Arrivals<Subscribed>,
    stop: CancellationToken,
    task: Option<tokio::task::JoinHandle<()>>,
}

impl Drop for OranScServer {
    fn drop(&mut self) {
        self.stop.cancel();
        // The RMR listener too (what `shutdown` awaits, here without waiting).
        let rmr = self.hub.rmr.clone();
        if let Ok(h) = tokio::runtime::Handle::try_current() {
            h.spawn(async move { rmr.shutdown().await });
        }
    }
}

impl OranScServer {
    /// Serves `endpoint` for the nodes of `layout` (node `i` named
    /// [`oransc::inventory_name`]`(i)`); `pace` takes the xApp's pacing notes.
    pub async fn start(
        endpoint: OranScEndpoint,
        layout: &[(Vec<usize>, Vec<usize>)],
        cells: CellTable,
        pace: bool,
        events: Events,
    ) -> Result<Self, String> {
        let (rmr, rmr_rx) = Rmr::start_on(
            endpoint.rmr_listener,
            RmrConfig {
                listen: endpoint.rmr,
                source: endpoint.rmr.to_string(),
                ..RmrConfig::default()
            },
        )
        .await
        .map_err(|e| format!("emulator e2term: {e}"))?;
        let (tx, rx) = mpsc::unbounded_channel();
        let hub = Arc::new(Hub {
            names: (0..layout.len()).map(oransc::inventory_name).collect(),
            cells,
            pace,
            events,
            subscribed: tx,
            slots: Mutex::new((0..layout.len()).map(|_| Slot::default()).collect()),
            subs: Mutex::new(HashMap::new()),
            pending: Mutex::new(HashMap::new()),
            next_instance: AtomicU32::new(1),
            next_serial: AtomicU64::new(1),
            next_e2_instance: Mutex::new(0),
            rmr,
        });
        let stop = CancellationToken::new();
        tokio::spawn(receive(hub.clone(), rmr_rx, stop.clone()));
        let app = axum::Router::new()
            .route(e2mgr::STATES_PATH, get(node_states))
            .route("/v1/nodeb/{name}", get(nodeb))
            .route(
                submgr::SUBSCRIPTIONS_PATH,
                post(subscribe).get(list_subscriptions),
            )
            .route("/ric/v1/subscriptions/{id}", delete(unsubscribe))
            .with_state(hub.clone());
        let s = stop.clone();
        let task = tokio::spawn(async move {
            let served = axum::serve(endpoint.http, app)
                .with_graceful_shutdown(s.cancelled_owned())
                .await;
            if let Err(e) = served {
                tracing::warn!("emulator submgr/e2mgr REST: {e}");
            }
        });
        Ok(OranScServer {
            hub,
            arrivals: Arrivals::new(rx, |s| s.node),
            stop,
            task: Some(task),
        })
    }

    /// Stops serving: the REST port and e2term's RMR port close, and so do the xApp's RMR
    /// connections.
    pub async fn shutdown(mut self, within: Duration) {
        self.arrivals.close();
        self.stop.cancel();
        self.hub.rmr.shutdown().await;
        if let Some(task) = self.task.take() {
            let _ = tokio::time::timeout(within, task).await;
        }
    }

    /// Waits (up to `within`) for the xApp's subscription to node `index`; its handle.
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
                "the xApp did not subscribe to E2 node {} through the subscription manager \
                 within {} s",
                oransc::inventory_name(index),
                within.as_secs()
            )
        };
        let s = self
            .arrivals
            .take(
                index,
                within,
                late,
                "the emulator's subscription manager stopped",
            )
            .await?;
        Ok(self.attach(index, generation, served, neighbours, s))
    }

    /// [`Self::node`] without waiting.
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
        }
        let (tx, rx) = mpsc::channel::<ToXapp>(1024);
        let period_ms = s.period_ms;
        tokio::spawn(forward(self.hub.clone(), index, generation, rx, s));
        // Control answers come over RMR in order with the indications: nothing to settle.
        NodeHandle::new(index, tx, period_ms, served, neighbours, generation)
    }
}

/// What the flight loop sends node `index`, to the xApp over RMR: indications as E2AP RIC
/// indications (type 12050, `sub_id` the E2 event instance), answers as RIC control
/// acknowledgements (12041) or failures (12042).
async fn forward(
    hub: Arc<Hub>,
    index: usize,
    generation: u32,
    mut from_loop: mpsc::Receiver<ToXapp>,
    s: Subscribed,
) {
    let meid = hub.names[index].clone();
    let mut open = true;
    let mut sn: u16 = 0;
    // Paced: the flight waits for this subscriber's notes, so a subscriber that went away
    // (killed: it deleted nothing) must be noticed. Its endpoint is tried every
    // [`REACH_EVERY`]; one that refuses ends the subscription, as if deleted. (The real
    // subscription manager keeps it until the xApp or its deployment deletes it, and
    // e2term's messages to the dead endpoint are lost: a real run goes on in real time.)
    let mut reach = tokio::time::interval(REACH_EVERY);
    reach.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    loop {
        let m = tokio::select! {
            m = from_loop.recv() => m,
            _ = reach.tick(), if open && hub.pace => {
                if let Err(e) = hub.rmr.reach(&s.xapp_rmr).await {
                    tracing::info!(node = index, "the xApp at {} is gone ({e}): its subscription ended", s.xapp_rmr);
                    lock(&hub.subs).retain(|_, x| x.serial != s.serial);
                    s.ended.cancel();
                }
                continue;
            }
            _ = s.ended.cancelled(), if open => {
                open = false;
                let why = format!("the xApp deleted its subscription to E2 node {meid}");
                let _ = hub.events.send((index, generation, NodeEvent::Closed(why)));
                continue;
            }
        };
        let Some(m) = m else { break };
        match m {
            ToXapp::End => return,
            ToXapp::Indication(_) if !open => {}
            ToXapp::Indication(ind) => {
                if ind.ues.is_empty() {
                    continue;
                }
                let encoded = crate::cpu::timed(crate::cpu::Stage::EmulatorEncode, || {
                    sm::encode_indication_in(&ind, &meid, s.layout.as_deref()).map(
                        |(header, message)| {
                            e2ap::encode(&Pdu::Indication(e2ap::Indication {
                                request: RequestId {
                                    requestor: oransc::SUBMGR_REQUESTOR_ID,
                                    instance: s.instance,
                                },
                                ran_function: oransc::KPM_RAN_FUNCTION_ID,
                                action: 1,
                                sn: Some(sn),
                                report: true,
                                header,
                                message,
                                call_process_id: None,
                            }))
                        },
                    )
                });
                sn = sn.wrapping_add(1);
                let payload = match encoded {
                    Ok(p) => p,
                    Err(e) => {
                        tracing::warn!(node = index, "indication not encoded: {e}");
                        continue;
                    }
                };
                let mut msg = Message::new(rmr::mtype::RIC_INDICATION, payload);
                msg.meid.clone_from(&meid);
                msg.sub_id = i32::from(s.instance);
                if let Err(e) = hub.rmr.send_to(&s.xapp_rmr, msg).await {
                    tracing::debug!(node = index, "indication not delivered: {e}");
                }
            }
            ToXapp::Answer(a) => {
                let p = lock(&hub.pending).remove(&a.instance);
                let Some(p) = p else {
                    continue;
                };
                let pdu = match a.outcome {
                    Outcome::Acked => Pdu::ControlAck(e2ap::ControlAck {
                        request: p.request,
                        ran_function: p.ran_function,
                        call_process_id: p.call_process_id.clone(),
                        outcome: None,
                    }),
                    Outcome::Failed { cause } => Pdu::ControlFailure(e2ap::ControlFailure {
                        request: p.request,
                        ran_function: p.ran_function,
                        call_process_id: p.call_process_id.clone(),
                        cause: e2ap_cause(cause),
                        outcome: None,
                    }),
                };
                answer(&hub, &p, pdu).await;
            }
            ToXapp::Unreached(instance) => {
                let p = lock(&hub.pending).remove(&instance);
                if let Some(p) = p {
                    let pdu = Pdu::ControlFailure(e2ap::ControlFailure {
                        request: p.request,
                        ran_function: p.ran_function,
                        call_process_id: p.call_process_id.clone(),
                        cause: e2ap::Cause::misc(e2ap::r#gen::e2_ap_ies::CauseMisc::unspecified),
                        outcome: None,
                    });
                    answer(&hub, &p, pdu).await;
                }
            }
        }
    }
    // The loop dropped the node (an E2 node lost, `--drop-node`): as O-RAN SC's subscription
    // manager deletes the subscriptions of a node that went, so does this one; the xApp finds
    // it no longer listed and subscribes again.
    lock(&hub.subs).retain(|_, x| x.serial != s.serial);
}

async fn answer(hub: &Hub, p: &Pending, pdu: Pdu) {
    let mtype = match pdu {
        Pdu::ControlAck(_) => rmr::mtype::RIC_CONTROL_ACK,
        _ => rmr::mtype::RIC_CONTROL_FAILURE,
    };
    let mut msg = Message::new(mtype, e2ap::encode(&pdu));
    msg.meid.clone_from(&p.meid);
    msg.sub_id = i32::from(p.request.instance);
    if let Err(e) = hub.rmr.send_to(&p.xapp_rmr, msg).await {
        tracing::debug!("control answer not delivered: {e}");
    }
}

/// The E2AP cause a node answers a refused handover with (as the E2T front maps it).
fn e2ap_cause(cause: crate::e2::Cause) -> e2ap::Cause {
    use crate::e2::CauseValue;
    use e2ap::r#gen::e2_ap_ies::{CauseMisc, CauseRICrequest};
    match cause.value {
        CauseValue::ControlProcessingOverload => {
            e2ap::Cause::misc(CauseMisc::control_processing_overload)
        }
        CauseValue::UnknownUe | CauseValue::CellNotDeclared => {
            e2ap::Cause::ricRequest(CauseRICrequest::control_message_invalid)
        }
        _ => e2ap::Cause::ricRequest(CauseRICrequest::control_failed_to_execute),
    }
}

/// e2term's RMR side: control requests (12040) and pacing notes, in the order they came.
async fn receive(
    hub: Arc<Hub>,
    mut rx: mpsc::UnboundedReceiver<Received>,
    stop: CancellationToken,
) {
    loop {
        let got = tokio::select! {
            _ = stop.cancelled() => return,
            g = rx.recv() => match g { Some(g) => g, None => return },
        };
        match got.msg.mtype {
            rmr::mtype::RIC_CONTROL_REQ => control(&hub, got).await,
            oransc::PACING_MTYPE if hub.pace => {
                let Ok(note) = serde_json::from_slice::<oransc::PacingNote>(&got.msg.payload)
                else {
                    tracing::debug!("pacing note not JSON: dropped");
                    continue;
                };
                let Some(sub) = lock(&hub.subs).get(&note.instance).cloned() else {
                    continue;
                };
                let slots = lock(&hub.slots);
                if slots[sub.node].serial == sub.serial {
                    let g = slots[sub.node].generation;
                    let _ = hub.events.send((sub.node, g, NodeEvent::Processed));
                }
            }
            other => tracing::debug!("emulator e2term: RMR type {other} ignored"),
        }
    }
}

/// One RIC control request: decoded (E2AP, then E2SM-RC), matched to its subscription by
/// `ricInstanceID`, handed to the flight loop; refused at once (12042) when it cannot be.
async fn control(hub: &Hub, got: Received) {
    let req = match e2ap::decode(&got.msg.payload) {
        Ok(Pdu::ControlRequest(r)) => r,
        Ok(_) | Err(_) => {
            tracing::debug!("emulator e2term: a type-12040 message that is no RIC control request");
            return;
        }
    };
    let sub = lock(&hub.subs).get(&req.request.instance).cloned();
    let node = hub.names.iter().position(|n| *n == got.msg.meid);
    let xapp_rmr = sub
        .as_ref()
        .map(|s| s.xapp_rmr.clone())
        .unwrap_or_else(|| got.msg.src.clone());
    let pending = Pending {
        xapp_rmr,
        meid: got.msg.meid.clone(),
        request: req.request,
        ran_function: req.ran_function,
        call_process_id: req.call_process_id.clone(),
    };
    let refuse = |cause| {
        Pdu::ControlFailure(e2ap::ControlFailure {
            request: req.request,
            ran_function: req.ran_function,
            call_process_id: req.call_process_id.clone(),
            cause,
            outcome: None,
        })
    };
    use e2ap::r#gen::e2_ap_ies::{CauseMisc, CauseRICrequest};
    let (Some(sub), Some(node)) = (sub, node) else {
        answer(
            hub,
            &pending,
            refuse(e2ap::Cause::ricRequest(CauseRICrequest::request_id_unknown)),
        )
        .await;
        return;
    };
    let ho = match crate::cpu::timed(crate::cpu::Stage::EmulatorControlDecode, || {
        sm::decode_handover(&req.header, &req.message)
    }) {
        Ok(h) => h,
        Err(_) => {
            answer(
                hub,
                &pending,
                refuse(e2ap::Cause::ricRequest(
                    CauseRICrequest::control_message_invalid,
                )),
            )
            .await;
            return;
        }
    };
    let instance = hub.next_instance.fetch_add(1, Ordering::Relaxed);
    let generation = {
        let slots = lock(&hub.slots);
        if node != sub.node || slots[node].serial != sub.serial {
            None
        } else {
            Some(slots[node].generation)
        }
    };
    let Some(generation) = generation else {
        // A control on a subscription the node has dropped since: it reaches no node.
        answer(
            hub,
            &pending,
            refuse(e2ap::Cause::misc(CauseMisc::unspecified)),
        )
        .await;
        return;
    };
    lock(&hub.pending).insert(instance, pending);
    let ev = NodeEvent::Control(ControlRequest {
        instance,
        ue: ho.ue,
        target: hub.cells.cell(ho.target),
    });
    if hub.events.send((node, generation, ev)).is_err() {
        lock(&hub.pending).remove(&instance);
    }
}

async fn node_states(State(hub): State<Arc<Hub>>) -> Response {
    let v: Vec<e2mgr::NbIdentity> = hub
        .names
        .iter()
        .map(|n| e2mgr::NbIdentity {
            inventory_name: n.clone(),
            global_nb_id: None,
            connection_status: Some("CONNECTED".into()),
        })
        .collect();
    axum::Json(v).into_response()
}

async fn nodeb(State(hub): State<Arc<Hub>>, Path(name): Path<String>) -> Response {
    if !hub.names.contains(&name) {
        return (
            StatusCode::NOT_FOUND,
            axum::Json(serde_json::json!({"errorCode": 404, "errorMessage": "RNIB error"})),
        )
            .into_response();
    }
    let f = |id, oid: &str| e2mgr::RanFunction {
        ran_function_id: id,
        ran_function_definition: String::new(),
        ran_function_revision: 1,
        ran_function_oid: oid.into(),
    };
    axum::Json(e2mgr::NodebInfo {
        ran_name: name,
        connection_status: Some("CONNECTED".into()),
        global_nb_id: None,
        node_type: Some("GNB".into()),
        gnb: Some(e2mgr::Gnb {
            ran_functions: vec![
                f(oransc::KPM_RAN_FUNCTION_ID, oransc::KPM_OID),
                f(oransc::RC_RAN_FUNCTION_ID, oransc::RC_OID),
            ],
        }),
    })
    .into_response()
}

fn bad(why: String) -> Response {
    (
        StatusCode::BAD_REQUEST,
        axum::Json(serde_json::json!({ "error": why })),
    )
        .into_response()
}

async fn subscribe(State(hub): State<Arc<Hub>>, body: axum::body::Bytes) -> Response {
    let de = &mut serde_json::Deserializer::from_slice(&body);
    let p: submgr::SubscriptionParams = match serde_path_to_error::deserialize(de) {
        Ok(p) => p,
        Err(e) => return bad(format!("{}: {}", e.path(), e.inner())),
    };
    if let Err(e) = p.validate() {
        return bad(e);
    }
    let Some(node) = hub.names.iter().position(|n| *n == p.meid) else {
        return bad(format!("Meid {:?} is no E2 node here", p.meid));
    };
    if p.ran_function_id != oransc::KPM_RAN_FUNCTION_ID {
        return bad(format!(
            "RANFunctionID {}: this node's E2SM-KPM is {}",
            p.ran_function_id,
            oransc::KPM_RAN_FUNCTION_ID
        ));
    }
    let (Some(xapp_rmr), Some(http_port)) = (
        p.client_endpoint.rmr_endpoint(),
        p.client_endpoint.http_port,
    ) else {
        return bad("ClientEndpoint: HTTPPort and RMRPort are both needed here".into());
    };
    let d = &p.details[0];
    let action = d.actions[0]
        .action_definition
        .as_ref()
        .map(|o| o.0.clone())
        .unwrap_or_default();
    let kpm = match sm::decode_kpm_subscription(&d.event_triggers.0, &action) {
        Ok(k) => k,
        Err(e) => return bad(format!("SubscriptionDetails[0]: {e}")),
    };
    let serial = hub.next_serial.fetch_add(1, Ordering::Relaxed);
    let instance = {
        let mut n = lock(&hub.next_e2_instance);
        *n = if *n >= 65_534 { 1 } else { *n + 1 };
        *n
    };
    let rest_id = format!("emu{serial:024}");
    let ended = CancellationToken::new();
    let mut subs = lock(&hub.subs);
    // The same xApp endpoint subscribing to a node it holds a subscription to has restarted
    // (a process killed never deletes its own): the new subscription replaces the old, whose
    // end the flight loop sees as the node's subscription closing. (The real manager merges
    // identical requests instead; that is not modelled.)
    subs.retain(|_, old| {
        let replaced = old.node == node && old.xapp_rmr == xapp_rmr;
        if replaced {
            old.ended.cancel();
        }
        !replaced
    });
    subs.insert(
        instance,
        Sub {
            node,
            serial,
            rest_id: rest_id.clone(),
            xapp_rmr: xapp_rmr.clone(),
            ended: ended.clone(),
        },
    );
    drop(subs);
    let subscribed = Subscribed {
        node,
        serial,
        instance,
        period_ms: kpm.period_ms,
        layout: sm::MeasurementLayout::from_names(&kpm.measurements).map(Arc::new),
        xapp_rmr,
        ended,
    };
    let note = submgr::SubscriptionResponse {
        subscription_id: rest_id.clone(),
        instances: Some(vec![submgr::SubscriptionInstance {
            xapp_event_instance_id: d.xapp_event_instance_id,
            e2_event_instance_id: instance,
            error_cause: Some(" ".into()),
            error_source: Some("E2Node".into()),
            timeout_type: None,
        }]),
    };
    let to = format!("{}:{http_port}", p.client_endpoint.host);
    let h = hub.clone();
    tokio::spawn(async move {
        let body = serde_json::to_vec(&note).unwrap_or_default();
        let client = super::utm::Http::new(&to);
        for _ in 0..NOTIFY_TRIES {
            match client
                .request(hyper::Method::POST, submgr::NOTIFICATION_PATH, body.clone())
                .await
            {
                Ok((200, _)) => {
                    let _ = h.subscribed.send(subscribed);
                    return;
                }
                Ok((code, _)) => tracing::debug!("subscription notification answered {code}"),
                Err(e) => tracing::debug!("subscription notification: {e}"),
            }
            tokio::time::sleep(Duration::from_millis(100)).await;
        }
        tracing::warn!("the xApp at {to} took no notification: subscription given up");
    });
    (
        StatusCode::CREATED,
        axum::Json(submgr::SubscriptionResponse {
            subscription_id: rest_id,
            instances: None,
        }),
    )
        .into_response()
}

/// `GET /ric/v1/subscriptions`: every E2 subscription held (`SubscriptionData`: the E2 event
/// instance id, the node, the xApp's RMR endpoint).
async fn list_subscriptions(State(hub): State<Arc<Hub>>) -> Response {
    let v: Vec<submgr::SubscriptionData> = lock(&hub.subs)
        .iter()
        .map(|(&i, s)| submgr::SubscriptionData {
            subscription_id: i64::from(i),
            meid: hub.names[s.node].clone(),
            client_endpoint: vec![s.xapp_rmr.clone()],
        })
        .collect();
    axum::Json(v).into_response()
}

/// The topology of the emulated nodes as the xApp's `topology_file` names them for O-RAN SC
/// (by inventory name).
pub fn topology(
    layout: &[(Vec<usize>, Vec<usize>)],
    table: &CellTable,
) -> crate::e2::topology::Topology {
    let mut t = super::e2t::topology(layout, table);
    for (i, n) in t.nodes.iter_mut().enumerate() {
        n.id = oransc::inventory_name(i);
    }
    t
}

async fn unsubscribe(State(hub): State<Arc<Hub>>, Path(id): Path<String>) -> Response {
    let mut subs = lock(&hub.subs);
    let gone: Vec<u16> = subs
        .iter()
        .filter(|(_, s)| s.rest_id == id)
        .map(|(&i, _)| i)
        .collect();
    for i in gone {
        if let Some(s) = subs.remove(&i) {
            s.ended.cancel();
        }
    }
    // As the subscription manager: 204 for an unknown id too.
    StatusCode::NO_CONTENT.into_response()
}
