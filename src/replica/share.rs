//! The E2 nodes spread over the live replicas: each node's subscription belongs to the one
//! replica holding its lease (`lease:node:<id>`), and each replica holds at most its fair share,
//! `ceil(nodes / live replicas)`, where the live replicas are those whose heartbeat (a member
//! of the sorted set `{namespace},replicas` scored by when it lapses, renewed every round with
//! the leases' ttl) has not lapsed.
//!
//! A replica that dies stops renewing: its heartbeat and leases expire within `ttl`, and the
//! others take its nodes at their next round, so a node is without a holder for at most
//! `ttl + every` (3 s + 1 s with the defaults). A replica that joins raises the live count;
//! the others release what is above their new share at their next round and it takes them
//! once they have let those nodes go (their last session records written: see
//! [`crate::replica::lease::Followers`]).
//!
//! A Redis restarted without its data has lost every lease: no replica takes one from it
//! until it has been up for `ttl` (`INFO server`'s uptime), by which time every holder from
//! before has stopped by its own clock. The nodes are then without a holder for up to
//! `ttl + 1 s + every` after the restart (Redis counts its uptime in whole wall-clock seconds).

use std::collections::{BTreeMap, BTreeSet};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use tokio::sync::watch;
use tokio_util::sync::CancellationToken;

use super::ReplicaError;
use super::lease::{Lease, Leases};
use super::redis::sdl_key;

/// The nodes a replica holds and when each lease lapses by its clock. Check [`HeldNodes::holds`]
/// at the moment of acting: a snapshot taken earlier may name a lease that has lapsed or been
/// given back since (a give-back is seen by every snapshot at once; a lapse by the clock).
#[derive(Debug, Clone, Default)]
pub struct HeldNodes(BTreeMap<String, (Instant, Arc<AtomicBool>)>);

impl PartialEq for HeldNodes {
    fn eq(&self, other: &Self) -> bool {
        self.0.len() == other.0.len()
            && self
                .0
                .iter()
                .zip(&other.0)
                .all(|((a, (ta, ra)), (b, (tb, rb)))| a == b && ta == tb && Arc::ptr_eq(ra, rb))
    }
}

impl HeldNodes {
    /// True if `node`'s lease is held now: not given back, not lapsed.
    pub fn holds(&self, node: &str) -> bool {
        self.0.get(node).is_some_and(|(until, revoked)| {
            !revoked.load(Ordering::Acquire) && Instant::now() < *until
        })
    }

    /// The nodes held now.
    pub fn nodes(&self) -> BTreeSet<String> {
        self.0.keys().filter(|n| self.holds(n)).cloned().collect()
    }
}

/// The most nodes one of `live` replicas holds: `ceil(nodes / live)` (all with none counted).
pub fn fair_share(nodes: usize, live: usize) -> usize {
    if live == 0 {
        nodes
    } else {
        nodes.div_ceil(live)
    }
}

/// One replica's share of the nodes.
#[derive(Debug)]
pub struct NodeShare {
    leases: Leases,
    nodes: Vec<String>,
    held: BTreeMap<String, Lease>,
    /// Live replicas at the last heartbeat that counted them (0 before the first).
    live: usize,
    /// The heartbeat script ([`HEARTBEAT`]).
    heartbeat: Arc<redis::Script>,
}

/// Drops the lapsed heartbeats from `KEYS[1]` (a sorted set scored by lapse instant, ms of
/// Redis's clock), adds `ARGV[1]`'s lapsing `ARGV[2]` ms from now, and returns how many are live.
const HEARTBEAT: &str = "local t = redis.call('TIME') \
    local now = tonumber(t[1]) * 1000 + math.floor(tonumber(t[2]) / 1000) \
    redis.call('ZREMRANGEBYSCORE', KEYS[1], '-inf', now) \
    redis.call('ZADD', KEYS[1], now + tonumber(ARGV[2]), ARGV[1]) \
    redis.call('PEXPIRE', KEYS[1], 10 * tonumber(ARGV[2])) \
    return redis.call('ZCARD', KEYS[1])";

impl NodeShare {
    /// The share of `leases`' replica among `nodes` (it holds none yet).
    pub fn new(leases: Leases, nodes: Vec<String>) -> Self {
        NodeShare {
            leases,
            nodes,
            held: BTreeMap::new(),
            live: 0,
            heartbeat: Arc::new(redis::Script::new(HEARTBEAT)),
        }
    }

    /// Live replicas (this one included) at the last round that reached Redis; 0 before.
    pub fn live(&self) -> usize {
        self.live
    }

    /// This replica's id.
    pub fn me(&self) -> &str {
        self.leases.me()
    }

    /// The nodes to share from now on (a node no longer listed is given back next round).
    pub fn set_nodes(&mut self, nodes: Vec<String>) {
        self.nodes = nodes;
    }

    /// The nodes whose leases this replica holds now, each with the instant its lease lapses
    /// by this replica's clock.
    pub fn held(&self) -> HeldNodes {
        HeldNodes(
            self.held
                .values()
                .filter(|l| l.valid())
                .map(|l| {
                    (
                        node_of(l.name()).to_string(),
                        (l.valid_until(), l.revocation()),
                    )
                })
                .collect(),
        )
    }

    /// The instants the held leases lapse, earliest first, each once.
    fn lapses(&self) -> Vec<Instant> {
        let mut l: Vec<Instant> = self
            .held
            .values()
            .filter(|l| l.valid())
            .map(Lease::valid_until)
            .collect();
        l.sort();
        l.dedup();
        l
    }

    /// The earliest instant one of the held leases lapses.
    fn next_lapse(&self) -> Option<Instant> {
        self.held
            .values()
            .filter(|l| l.valid())
            .map(Lease::valid_until)
            .min()
    }

    /// Writes this replica's heartbeat and counts the live replicas (itself included), in one
    /// round trip: the sorted set `{namespace},replicas` scores each replica by the instant its
    /// heartbeat lapses (Redis's own clock), so counting does not walk the keyspace (a shared
    /// dbaas holds every xApp's keys).
    async fn heartbeat(&self) -> Result<usize, ReplicaError> {
        let key = sdl_key(self.leases.namespace(), "replicas");
        let ttl = self.leases.config().ttl.as_millis().to_string();
        let live: i64 = self
            .leases
            .redis()
            .script(
                "heartbeat",
                &self.heartbeat,
                &[&key],
                &[self.leases.me(), &ttl],
            )
            .await?;
        Ok((live.max(1)) as usize)
    }

    /// One round: the heartbeat, every held lease renewed (one lost or lapsed is dropped),
    /// those above the fair share given back, free nodes taken up to it. Returns the nodes
    /// held after it. On a Redis error the leases still valid stay held (they lapse by
    /// themselves if Redis stays away).
    pub async fn round(&mut self) -> Result<HeldNodes, ReplicaError> {
        // Redis away: no more round trips this round (each would wait its deadline while the
        // held leases run down); they stay held until they lapse by this replica's clock.
        let live = match self.heartbeat().await {
            Ok(n) => {
                self.live = n;
                n
            }
            Err(e) => {
                self.held.retain(|_, l| l.valid());
                return Err(e);
            }
        };
        let mut first_error: Option<String> = None;
        let mut give_back = Vec::new();
        let names: Vec<String> = self.held.keys().cloned().collect();
        for name in names {
            if first_error.is_some() {
                break;
            }
            let listed = self.nodes.iter().any(|n| *n == node_of(&name));
            let Some(mut lease) = self.held.remove(&name) else {
                continue;
            };
            if !listed {
                give_back.push(lease);
                continue;
            }
            match self.leases.renew(&mut lease).await {
                Ok(true) => {
                    self.held.insert(name, lease);
                }
                Ok(false) => {
                    tracing::warn!(lease = %name, "lease lost: another replica holds it");
                }
                Err(e) => {
                    first_error.get_or_insert_with(|| e.to_string());
                    if lease.valid() {
                        self.held.insert(name, lease);
                    }
                }
            }
        }
        self.held.retain(|_, l| l.valid());
        if let Some(detail) = first_error {
            self.leases.give_back(give_back);
            return Err(ReplicaError::Redis {
                op: "round",
                detail,
            });
        }
        let share = fair_share(self.nodes.len(), live);
        while self.held.len() > share {
            let Some((_, lease)) = self.held.pop_last() else {
                break;
            };
            give_back.push(lease);
        }
        // Deleted once their nodes are let go, by a task of their own: the round goes on.
        self.leases.give_back(give_back);
        // A Redis up for less than `ttl` may have lost keys that holders still count on (it
        // restarted without them): nothing is taken from it until every lease taken before has
        // lapsed by its holder's clock.
        let settled = self.redis_up_for_a_ttl().await;
        if let Err(e) = &settled {
            first_error.get_or_insert_with(|| e.to_string());
        }
        if settled.unwrap_or(false) && self.held.len() < share && !self.nodes.is_empty() {
            // Each replica starts looking at its own place in the list, so that replicas
            // joining together do not all race for the same nodes.
            let start = (fnv(self.leases.me()) % self.nodes.len() as u64) as usize;
            for i in 0..self.nodes.len() {
                if self.held.len() >= share {
                    break;
                }
                let node = &self.nodes[(start + i) % self.nodes.len()];
                let name = lease_name(node);
                if self.held.contains_key(&name) {
                    continue;
                }
                match self.leases.acquire(&name).await {
                    Ok(Some(lease)) => {
                        self.held.insert(name, lease);
                    }
                    Ok(None) => {}
                    Err(e) => {
                        first_error.get_or_insert_with(|| e.to_string());
                        break;
                    }
                }
            }
        }
        match first_error {
            None => Ok(self.held()),
            Some(detail) => Err(ReplicaError::Redis {
                op: "round",
                detail,
            }),
        }
    }

    /// True once Redis has been up for at least the leases' ttl. `INFO server`'s
    /// `uptime_in_seconds` is the difference of two whole-second wall-clock readings, so an
    /// uptime of N s may be barely more than N - 1 s (seen here: 1 reported less than 0.8 s
    /// after a restart): a ttl of T ms needs N >= T/1000 + 1.
    async fn redis_up_for_a_ttl(&self) -> Result<bool, ReplicaError> {
        let info: String = self
            .leases
            .redis()
            .run("INFO server", redis::cmd("INFO").arg("server"))
            .await?;
        let up_s = info
            .lines()
            .find_map(|l| l.strip_prefix("uptime_in_seconds:"))
            .and_then(|v| v.trim().parse::<u64>().ok())
            .ok_or_else(|| ReplicaError::Redis {
                op: "INFO server",
                detail: "no uptime_in_seconds in its answer".into(),
            })?;
        Ok(u128::from(up_s) * 1000 >= self.leases.config().ttl.as_millis() + 1000)
    }

    /// Gives every held lease back and deletes the heartbeat (a replica shutting down: the
    /// others take its nodes at their next round instead of after `ttl`). Bounded by `margin`
    /// and two Redis deadlines (the nodes' last records, then the deletions): a lease not
    /// deleted by then (Redis away, a node's task slow) lapses by itself.
    pub async fn release_all(&mut self) {
        let all: Vec<Lease> = std::mem::take(&mut self.held).into_values().collect();
        let bound = self.leases.config().margin + 2 * self.leases.redis().deadline();
        let give_back = async {
            let _ = self.leases.release_all(all).await;
            // And those given back at earlier rounds whose deletion is still under way.
            self.leases.given_back().await;
        };
        if tokio::time::timeout(bound, give_back).await.is_err() {
            tracing::warn!(
                "node leases not all given back within {bound:?}: the rest lapse by themselves"
            );
        }
        // Not live any more: the others' shares grow at their next round, not after `ttl`.
        let key = sdl_key(self.leases.namespace(), "replicas");
        let _: Result<i64, _> = self
            .leases
            .redis()
            .run(
                "ZREM heartbeat",
                redis::cmd("ZREM").arg(key).arg(self.leases.me()),
            )
            .await;
    }
}

/// Waits for `rx` to change; for ever without one, or once its sender is gone (for a
/// `select!` arm that is optional).
pub async fn changed<T>(rx: Option<&mut watch::Receiver<T>>) {
    let open = match rx {
        Some(rx) => rx.changed().await.is_ok(),
        None => false,
    };
    if !open {
        std::future::pending::<()>().await
    }
}

/// The name of `node`'s lease (`node:<id>`): what a task following the node names in
/// [`crate::replica::lease::Followers::follow`].
pub fn lease_name(node: &str) -> String {
    format!("node:{node}")
}

/// The node a lease of [`NodeShare`] names.
fn node_of(lease: &str) -> &str {
    lease.strip_prefix("node:").unwrap_or(lease)
}

/// FNV-1a of `s`: a replica's stable starting place among the nodes.
fn fnv(s: &str) -> u64 {
    s.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ b as u64).wrapping_mul(0x0100_0000_01b3)
    })
}

/// Runs rounds every `every` until `stop`, publishing the nodes held on `held` after each (and
/// when a lease lapses between rounds; readers still check [`HeldNodes::holds`] when they act).
/// Gives every lease back at the end. Without `nodes`, the share's own list is kept.
pub async fn run(
    share: NodeShare,
    every: Duration,
    held: watch::Sender<HeldNodes>,
    stop: CancellationToken,
) {
    run_following(share, every, None, held, stop, |_, _| {}).await
}

/// [`run`], the nodes to share read from `nodes` (a change is taken at once, not at the next
/// round), and `after_round` called with the share after every round (its metrics).
pub async fn run_following(
    mut share: NodeShare,
    every: Duration,
    mut nodes: Option<watch::Receiver<Vec<String>>>,
    held: watch::Sender<HeldNodes>,
    stop: CancellationToken,
    after_round: impl Fn(&NodeShare, &Result<HeldNodes, ReplicaError>),
) {
    let mut next_round = Instant::now();
    loop {
        if let Some(n) = nodes.as_mut() {
            if n.has_changed().unwrap_or(false) {
                share.set_nodes(n.borrow_and_update().clone());
                next_round = Instant::now();
            }
        }
        let now = Instant::now();
        if now >= next_round {
            // A round through a Redis that does not answer waits out its deadlines: a lease
            // that lapses meanwhile is announced at its instant, not when the round returns
            // (readers check the clock; the E2T client ends that node's subscription).
            let mut lapses = share.lapses().into_iter();
            let mut lapse = lapses.next();
            // A lease given back is announced when it is marked revoked, not when the round
            // returns: it is deleted once the node is let go (its last records written).
            let revoked = share.leases.revocations();
            let r = {
                let mut round = std::pin::pin!(share.round());
                loop {
                    let at = lapse.map(tokio::time::Instant::from_std);
                    tokio::select! {
                        r = &mut round => break r,
                        _ = revoked.notified() => held.send_modify(|_| {}),
                        _ = async { tokio::time::sleep_until(at.unwrap_or_else(tokio::time::Instant::now)).await }, if at.is_some() => {
                            held.send_modify(|_| {});
                            lapse = lapses.next();
                        }
                    }
                }
            };
            if let Err(e) = &r {
                tracing::warn!("node leases: {e}");
            }
            after_round(&share, &r);
            next_round = Instant::now() + every;
        }
        let now_held = share.held();
        held.send_if_modified(|h| {
            let changed = *h != now_held;
            if changed {
                *h = now_held;
            }
            changed
        });
        let wake = share.next_lapse().map_or(next_round, |l| l.min(next_round));
        let changed = changed(nodes.as_mut());
        tokio::select! {
            _ = stop.cancelled() => break,
            _ = tokio::time::sleep_until(tokio::time::Instant::from_std(wake)) => {}
            _ = changed => {
                // Taken at the top of the loop (`changed` marked it seen: read it now).
                if let Some(n) = nodes.as_mut() {
                    share.set_nodes(n.borrow_and_update().clone());
                    next_round = Instant::now();
                }
            }
        }
    }
    share.release_all().await;
    held.send_replace(HeldNodes::default());
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fair_share_is_the_ceiling_of_nodes_over_live_replicas() {
        assert_eq!(fair_share(9, 3), 3);
        assert_eq!(fair_share(10, 3), 4);
        assert_eq!(fair_share(9, 2), 5);
        assert_eq!(fair_share(9, 0), 9);
        assert_eq!(fair_share(0, 3), 0);
    }
}
