//! The E2 nodes the xApp holds a subscription to (a registry with one entry per open
//! subscription, and a stable small key per node identity that commands record), and the
//! budget for log lines about peers.

use std::collections::HashMap;
use std::sync::Mutex;

use prometheus_client::metrics::counter::Counter;
use prometheus_client::metrics::gauge::Gauge;

use crate::policy::CellId;
use crate::xapp::session_store::lock;

/// A budget for log lines about peers (subscription ends, protocol errors): at most
/// [`PeerLog::LINES`] per [`PeerLog::WINDOW`], the rest counted and summarised, so that many
/// misbehaving streams cannot flood the log.
#[derive(Debug)]
pub struct PeerLog {
    window: Mutex<(std::time::Instant, u32, u64)>,
}

impl Default for PeerLog {
    fn default() -> Self {
        PeerLog::new()
    }
}

impl PeerLog {
    /// Lines allowed per window.
    pub const LINES: u32 = 20;
    /// The window.
    pub const WINDOW: std::time::Duration = std::time::Duration::from_secs(10);

    /// A fresh budget.
    pub fn new() -> Self {
        PeerLog {
            window: Mutex::new((std::time::Instant::now(), 0, 0)),
        }
    }

    /// Whether one more peer log line may be written now; when a window closes with lines
    /// suppressed, says how many. `suppressed` counts each one refused.
    pub fn allow(&self, suppressed: &Counter) -> bool {
        let mut w = lock(&self.window);
        if w.0.elapsed() >= Self::WINDOW {
            if w.2 > 0 {
                tracing::warn!(
                    suppressed = w.2,
                    "peer log lines suppressed in the last {} s (budget {} per window)",
                    Self::WINDOW.as_secs(),
                    Self::LINES
                );
            }
            *w = (std::time::Instant::now(), 0, 0);
        }
        if w.1 < Self::LINES {
            w.1 += 1;
            true
        } else {
            w.2 += 1;
            suppressed.inc();
            false
        }
    }
}

/// One connected E2 node, as the registry shows it.
#[derive(Debug, Clone, serde::Serialize)]
pub struct NodeInfo {
    /// Connection id (unique per xApp run).
    pub connection: u64,
    /// The E2 node id as E2T names it (`e2:<type>/<gNB id hex>`).
    pub global_e2_node_id: String,
    /// Cells served, scenario indices.
    pub served: Vec<CellId>,
    /// Neighbour cells declared, scenario indices.
    pub neighbours: Vec<CellId>,
    /// Indications received from it.
    pub indications: u64,
}

/// The connected nodes and the keys of every node identity seen.
#[derive(Debug, Default)]
pub struct NodeRegistry {
    /// Connected nodes by connection id.
    nodes: Mutex<HashMap<u64, NodeInfo>>,
    /// A small key per node identity ever seen (global E2 node id), stable across reconnects:
    /// what a command records as the node that may answer it.
    keys: Mutex<HashMap<String, u32>>,
    /// Nodes the last topology listing gave (within `max_e2_streams`), once one was read.
    listed: Mutex<Option<usize>>,
}

impl NodeRegistry {
    /// Records that the topology lists `n` nodes to subscribe to.
    pub(crate) fn set_listed(&self, n: usize) {
        *lock(&self.listed) = Some(n);
    }

    /// Nodes the last topology listing gave, `None` before the first.
    pub fn listed(&self) -> Option<usize> {
        *lock(&self.listed)
    }

    /// Nodes subscribed now.
    pub fn subscribed(&self) -> usize {
        lock(&self.nodes).len()
    }

    /// The connected nodes, by connection id.
    pub fn list(&self) -> Vec<NodeInfo> {
        let mut v: Vec<_> = lock(&self.nodes).values().cloned().collect();
        v.sort_by_key(|n| n.connection);
        v
    }

    /// Registers a node once its subscription is open. A second subscription claiming a
    /// registered E2 node id is refused (the first holds until its stream ends): one worker
    /// per node at a time; the registered node is returned. `gauge` is set to the count.
    pub fn connected(&self, info: NodeInfo, gauge: &Gauge) -> Result<(), NodeInfo> {
        let mut nodes = lock(&self.nodes);
        if let Some(n) = nodes
            .values()
            .find(|n| n.global_e2_node_id == info.global_e2_node_id)
        {
            return Err(n.clone());
        }
        nodes.insert(info.connection, info);
        gauge.set(nodes.len() as i64);
        Ok(())
    }

    /// Forgets a node whose subscription ended. Its UAVs' sessions stay: they continue when
    /// the node (or another) reports them again.
    pub fn disconnected(&self, connection: u64, gauge: &Gauge) {
        let mut nodes = lock(&self.nodes);
        nodes.remove(&connection);
        gauge.set(nodes.len() as i64);
    }

    /// The key of node identity `id` (assigned on first sight, kept for the xApp's life; at
    /// most one per node E2T or the topology lists, bounded by `max_e2_streams`).
    pub fn key(&self, id: &str) -> u32 {
        let mut keys = lock(&self.keys);
        let next = keys.len() as u32;
        *keys.entry(id.to_string()).or_insert(next)
    }

    /// Counts one indication from the node on `connection`.
    pub fn indication(&self, connection: u64) {
        if let Some(n) = lock(&self.nodes).get_mut(&connection) {
            n.indications += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn info(connection: u64) -> NodeInfo {
        NodeInfo {
            connection,
            global_e2_node_id: "e2:1/1".into(),
            served: vec![0],
            neighbours: vec![1],
            indications: 0,
        }
    }

    #[test]
    fn a_second_registration_of_a_node_id_is_refused_until_the_first_ends() {
        let r = NodeRegistry::default();
        let g = Gauge::default();
        r.connected(info(1), &g).unwrap();
        let held = r.connected(info(2), &g).unwrap_err();
        assert_eq!(held.connection, 1, "the first registration holds");
        assert_eq!((r.list().len(), g.get()), (1, 1));
        r.disconnected(1, &g);
        r.connected(info(2), &g).unwrap();
        assert_eq!(r.list()[0].connection, 2);
    }

    #[test]
    fn node_keys_are_stable_per_identity() {
        let r = NodeRegistry::default();
        let a = r.key("e2:1/1");
        let b = r.key("e2:1/2");
        assert_ne!(a, b);
        assert_eq!(r.key("e2:1/1"), a);
    }

    #[test]
    fn the_peer_log_budget_counts_what_it_refuses() {
        let log = PeerLog::new();
        let c = Counter::default();
        let allowed = (0..PeerLog::LINES + 5).filter(|_| log.allow(&c)).count();
        assert_eq!(allowed as u32, PeerLog::LINES);
        assert_eq!(c.get(), 5);
    }
}
