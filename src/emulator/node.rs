//! One emulated E2 node: dials the xApp, performs E2 SETUP, answers the KPM subscription, then
//! forwards everything the xApp sends to the emulator's event queue.

use tokio::sync::mpsc;
use tokio_stream::wrappers::ReceiverStream;

use crate::e2::{self, pb};

/// Why a node could not come up.
#[derive(Debug, thiserror::Error)]
pub enum NodeError {
    /// Could not reach the xApp.
    #[error("E2 node {node}: cannot reach the xApp at {addr}: {detail}")]
    Connect {
        /// Node index.
        node: usize,
        /// Address dialled.
        addr: String,
        /// The transport's message.
        detail: String,
    },
    /// The xApp did not follow the procedure.
    #[error("E2 node {node}: {detail}")]
    Procedure {
        /// Node index.
        node: usize,
        /// What happened.
        detail: String,
    },
    /// The xApp still holds this node's previous stream (it refuses a second registration of a
    /// global E2 node id until the first stream ends).
    #[error("E2 node {node}: the xApp still holds its previous E2 stream")]
    StillRegistered {
        /// Node index.
        node: usize,
    },
}

/// Setup attempts while the xApp still holds the node's previous stream (a reconnect races the
/// xApp seeing the old stream end), and the wait between them.
const SETUP_RETRIES: u32 = 50;
const SETUP_RETRY_WAIT: std::time::Duration = std::time::Duration::from_millis(20);

/// What a node's reader forwards.
#[derive(Debug)]
pub enum NodeEvent {
    /// A message from the xApp.
    Message(pb::RicMessage),
    /// The stream ended.
    Closed(String),
}

/// A node's sending side, after setup and subscription.
#[derive(Debug)]
pub struct NodeHandle {
    /// Node index.
    pub index: usize,
    /// Where its messages go.
    pub tx: mpsc::Sender<pb::E2NodeMessage>,
    /// The KPM subscription's request id.
    pub subscription: pb::RicRequestId,
    /// Report period the xApp asked for, ms.
    pub report_period_ms: u32,
    /// Next indication sequence number.
    pub sequence: u64,
    /// Cells served and declared neighbours, scenario indices.
    pub served: Vec<usize>,
    /// Declared neighbours.
    pub neighbours: Vec<usize>,
    /// Connection generation (increases on every reconnect).
    pub generation: u32,
}

fn node_msg(m: pb::e2_node_message::Msg) -> pb::E2NodeMessage {
    pb::E2NodeMessage { msg: Some(m) }
}

/// Dials `addr`, sets up node `index` serving `served` with `neighbours`, answers the
/// subscription, and spawns the reader forwarding `(index, generation, event)` to `events`.
/// While the xApp still holds the node's previous stream, the setup is retried (up to 1 s), as
/// an E2 node retries after an E2 SETUP FAILURE.
pub async fn connect(
    addr: &str,
    index: usize,
    generation: u32,
    served: Vec<usize>,
    neighbours: Vec<usize>,
    pace: bool,
    events: mpsc::UnboundedSender<(usize, u32, NodeEvent)>,
) -> Result<NodeHandle, NodeError> {
    let mut tries = 0;
    loop {
        let r = connect_once(
            addr,
            index,
            generation,
            served.clone(),
            neighbours.clone(),
            pace,
            events.clone(),
        )
        .await;
        match r {
            Err(NodeError::StillRegistered { .. }) if tries < SETUP_RETRIES => {
                tries += 1;
                tokio::time::sleep(SETUP_RETRY_WAIT).await;
            }
            r => return r,
        }
    }
}

async fn connect_once(
    addr: &str,
    index: usize,
    generation: u32,
    served: Vec<usize>,
    neighbours: Vec<usize>,
    pace: bool,
    events: mpsc::UnboundedSender<(usize, u32, NodeEvent)>,
) -> Result<NodeHandle, NodeError> {
    let url = format!("http://{addr}");
    let cerr = |e: &dyn std::fmt::Display| NodeError::Connect {
        node: index,
        addr: addr.to_string(),
        detail: e.to_string(),
    };
    let channel = tonic::transport::Endpoint::from_shared(url)
        .map_err(|e| cerr(&e))?
        .tcp_nodelay(true)
        .connect()
        .await
        .map_err(|e| cerr(&e))?;
    let mut client = pb::e2_client::E2Client::new(channel).max_decoding_message_size(64 << 20);
    let (tx, rx) = mpsc::channel::<pb::E2NodeMessage>(1024);
    let perr = |detail: String| NodeError::Procedure {
        node: index,
        detail,
    };
    tx.send(node_msg(pb::e2_node_message::Msg::SetupRequest(
        pb::E2SetupRequest {
            transaction_id: 1,
            global_e2_node_id: Some(pb::GlobalE2NodeId {
                plmn_id: e2::TEST_PLMN.to_vec(),
                gnb_id: 1 + index as u32,
            }),
            ran_functions: vec![
                pb::RanFunction {
                    ran_function_id: e2::KPM_FUNCTION_ID,
                    oid: e2::KPM_OID.into(),
                    revision: 1,
                },
                pb::RanFunction {
                    ran_function_id: e2::RC_FUNCTION_ID,
                    oid: e2::RC_OID.into(),
                    revision: 1,
                },
            ],
            cells: served.iter().map(|&c| e2::cell_cgi(c).to_pb()).collect(),
            pace_indications: pace,
            neighbour_cells: neighbours
                .iter()
                .map(|&c| e2::cell_cgi(c).to_pb())
                .collect(),
        },
    )))
    .await
    .map_err(|_| perr("stream closed before setup".into()))?;
    let mut inbound = client
        .session(ReceiverStream::new(rx))
        .await
        .map_err(|e| cerr(&e))?
        .into_inner();
    let mut next = async || -> Result<pb::ric_message::Msg, NodeError> {
        match inbound.message().await {
            Ok(Some(pb::RicMessage { msg: Some(m) })) => Ok(m),
            Ok(_) => Err(perr("the xApp closed the stream during setup".into())),
            Err(s) => Err(perr(format!("the xApp ended the stream during setup: {s}"))),
        }
    };
    match next().await? {
        pb::ric_message::Msg::SetupResponse(_) => {}
        pb::ric_message::Msg::SetupFailure(f)
            if f.cause
                .as_ref()
                .is_some_and(|c| c.value == "duplicate-e2-node-id") =>
        {
            return Err(NodeError::StillRegistered { node: index });
        }
        pb::ric_message::Msg::SetupFailure(f) => {
            return Err(perr(format!(
                "E2 setup refused: {}",
                e2::cause_label(f.cause.as_ref()).escape_debug()
            )));
        }
        other => return Err(perr(format!("expected E2SetupResponse, got {other:?}"))),
    }
    let (subscription, report_period_ms) = match next().await? {
        pb::ric_message::Msg::SubscriptionRequest(s) => {
            (s.ric_request_id.unwrap_or_default(), s.report_period_ms)
        }
        other => {
            return Err(perr(format!(
                "expected RicSubscriptionRequest, got {other:?}"
            )));
        }
    };
    tx.send(node_msg(pb::e2_node_message::Msg::SubscriptionResponse(
        pb::RicSubscriptionResponse {
            ric_request_id: Some(subscription),
            ran_function_id: e2::KPM_FUNCTION_ID,
        },
    )))
    .await
    .map_err(|_| perr("stream closed after setup".into()))?;
    tokio::spawn(async move {
        loop {
            let ev = match inbound.message().await {
                Ok(Some(m)) => NodeEvent::Message(m),
                Ok(None) => NodeEvent::Closed("closed by the xApp".into()),
                Err(s) => NodeEvent::Closed(s.to_string()),
            };
            let closed = matches!(ev, NodeEvent::Closed(_));
            if events.send((index, generation, ev)).is_err() || closed {
                break;
            }
        }
    });
    Ok(NodeHandle {
        index,
        tx,
        subscription,
        report_period_ms,
        sequence: 0,
        served,
        neighbours,
        generation,
    })
}

impl NodeHandle {
    /// Sends a message; false if the stream is gone.
    pub async fn send(&self, m: pb::e2_node_message::Msg) -> bool {
        self.tx.send(node_msg(m)).await.is_ok()
    }
}
