//! One emulated E2 node as the flight loop sees it: what the loop sends the xApp through the
//! node (indications, answers to control requests), and what reaches the loop from the xApp
//! (decoded control requests, pacing notes, the end of a subscription). The emulator's E2T
//! ([`super::e2t`]) turns both into E2T northbound messages; nothing here touches the network.

use tokio::sync::mpsc;

use crate::e2::{Answer, UeId, sm};
use crate::policy::CellId;

/// What the flight loop sends the xApp through a node.
#[derive(Debug, Clone)]
pub enum ToXapp {
    /// An E2SM-KPM indication (encoded to APER on the subscription's stream).
    Indication(sm::Indication),
    /// The node's answer to a handover: the pending `Control` call is acknowledged, or fails
    /// with the cause.
    Answer(Answer),
    /// A control request (RIC request instance) that reached the flight loop after the
    /// subscription it came on had been replaced: no node takes it, and its pending `Control`
    /// call fails `UNAVAILABLE` at once instead of hanging until the xApp's timeout.
    Unreached(u32),
    /// The run is over: the subscription's stream ends normally (not `UNAVAILABLE`, which
    /// says a node went away).
    End,
}

/// A handover control request as the node received it (decoded from E2SM-RC): the E2T's
/// instance id for the call, the UE, and the target if it names a scenario cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ControlRequest {
    /// The pending call's instance id (its answer names it).
    pub instance: u32,
    /// The UE.
    pub ue: UeId,
    /// The target cell, `None` when its NR CGI is no cell of the scenario.
    pub target: Option<CellId>,
}

/// What reaches the flight loop from the xApp through a node.
#[derive(Debug)]
pub enum NodeEvent {
    /// A handover control request.
    Control(ControlRequest),
    /// Pacing: the xApp has handled an indication and sent every control it caused.
    Processed,
    /// Pacing: the xApp has settled this many of the subscription's control calls in all
    /// (applied their answers, or given them up at their deadline).
    Settled(u64),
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
    /// Whether the xApp tells this node when it has settled its control calls
    /// ([`NodeEvent::Settled`]): the paced E2T front. A step then waits for every answer
    /// given on it to be applied.
    pub settles: bool,
    /// Answers given on this subscription.
    pub answered: u64,
    /// Control calls the xApp says it has settled on this subscription.
    pub settled: u64,
}

impl NodeHandle {
    /// A handle on `tx` for subscription generation `generation`, nothing sent yet.
    pub fn new(
        index: usize,
        tx: mpsc::Sender<ToXapp>,
        report_period_ms: u32,
        served: Vec<usize>,
        neighbours: Vec<usize>,
        generation: u32,
    ) -> Self {
        NodeHandle {
            index,
            tx,
            report_period_ms,
            sequence: 0,
            served,
            neighbours,
            generation,
            settles: false,
            answered: 0,
            settled: 0,
        }
    }

    /// Sends a message; false if the subscription is gone. An answer (to a control of this
    /// subscription) is counted.
    pub async fn send(&mut self, m: ToXapp) -> bool {
        let answer = matches!(m, ToXapp::Answer(_));
        let sent = self.tx.send(m).await.is_ok();
        self.answered += (sent && answer) as u64;
        sent
    }

    /// Sends `m`, the answer to a control that came on subscription generation `generation`:
    /// one of an earlier subscription is not counted (the xApp settles it as that one's).
    pub async fn send_answer(&mut self, m: ToXapp, generation: u32) -> bool {
        if generation == self.generation {
            self.send(m).await
        } else {
            self.tx.send(m).await.is_ok()
        }
    }

    /// Whether an answer given on this subscription waits for the xApp to apply it.
    pub fn unsettled(&self) -> bool {
        self.settles && self.settled < self.answered
    }
}

/// The xApp's subscriptions as a front receives them, handed to the flight loop by node:
/// those to a node the loop is not waiting for yet are kept (the newest per node). Shared by
/// the E2T and O-RAN SC fronts.
pub(crate) struct Arrivals<S> {
    rx: mpsc::UnboundedReceiver<S>,
    early: std::collections::HashMap<usize, S>,
    node_of: fn(&S) -> usize,
}

impl<S> Arrivals<S> {
    /// Subscriptions from `rx`, each for node `node_of(s)`.
    pub(crate) fn new(rx: mpsc::UnboundedReceiver<S>, node_of: fn(&S) -> usize) -> Self {
        Arrivals {
            rx,
            early: std::collections::HashMap::new(),
            node_of,
        }
    }

    /// The next subscription to node `index`, waited for up to `within`; `late` says what
    /// did not come in time, `stopped` that the front stopped.
    pub(crate) async fn take(
        &mut self,
        index: usize,
        within: std::time::Duration,
        late: impl FnOnce() -> String,
        stopped: &str,
    ) -> Result<S, String> {
        let deadline = tokio::time::Instant::now() + within;
        loop {
            if let Some(s) = self.early.remove(&index) {
                return Ok(s);
            }
            let s = match tokio::time::timeout_at(deadline, self.rx.recv()).await {
                Err(_) => return Err(late()),
                Ok(None) => return Err(stopped.to_string()),
                Ok(Some(s)) => s,
            };
            let n = (self.node_of)(&s);
            if n == index {
                return Ok(s);
            }
            self.early.insert(n, s);
        }
    }

    /// A subscription to node `index` that has arrived (the newest), without waiting.
    pub(crate) fn try_take(&mut self, index: usize) -> Option<S> {
        while let Ok(s) = self.rx.try_recv() {
            self.early.insert((self.node_of)(&s), s);
        }
        self.early.remove(&index)
    }

    /// Drops what waits and takes no more.
    pub(crate) fn close(&mut self) {
        self.early.clear();
        self.rx.close();
        while self.rx.try_recv().is_ok() {}
    }
}
