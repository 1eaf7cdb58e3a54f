//! One emulated E2 node as the flight loop sees it: what the loop sends the xApp through the
//! node (indications, answers to control requests), and what reaches the loop from the xApp
//! (decoded control requests, pacing notes, the end of a subscription). The emulator's E2T
//! ([`super::e2t`]) turns both into E2T northbound messages; nothing here touches the network.

use tokio::sync::mpsc;

use crate::e2::pb;

/// What the flight loop sends the xApp through a node.
#[derive(Debug, Clone)]
pub enum ToXapp {
    /// An E2SM-KPM indication (encoded to APER on the subscription's stream).
    Indication(pb::RicIndication),
    /// The node executed a handover: the pending `Control` call is acknowledged.
    Ack(pb::RicControlAcknowledge),
    /// The node refused a handover: the pending `Control` call fails with the cause.
    Failure(pb::RicControlFailure),
    /// A control request (RIC request instance) that reached the flight loop after the
    /// subscription it came on had been replaced: no node takes it, and its pending `Control`
    /// call fails `UNAVAILABLE` at once instead of hanging until the xApp's timeout.
    Unreached(u32),
}

/// What reaches the flight loop from the xApp through a node.
#[derive(Debug)]
pub enum NodeEvent {
    /// A handover control request (decoded from E2SM-RC).
    Control(pb::RicControlRequest),
    /// Pacing: the xApp has handled an indication and sent every control it caused.
    Processed,
    /// The xApp ended its subscription to the node.
    Closed(String),
}

/// A node's sending side, once the xApp has subscribed to it.
#[derive(Debug)]
pub struct NodeHandle {
    /// Node index.
    pub index: usize,
    /// Where its messages go (the E2T server's forwarder of this subscription).
    pub tx: mpsc::Sender<ToXapp>,
    /// Report period the xApp asked for, ms.
    pub report_period_ms: u32,
    /// Next indication sequence number.
    pub sequence: u64,
    /// Cells served, scenario indices.
    pub served: Vec<usize>,
    /// Declared neighbours.
    pub neighbours: Vec<usize>,
    /// Subscription generation (increases every time the xApp subscribes to it anew).
    pub generation: u32,
}

impl NodeHandle {
    /// Sends a message; false if the subscription is gone.
    pub async fn send(&self, m: ToXapp) -> bool {
        self.tx.send(m).await.is_ok()
    }
}
