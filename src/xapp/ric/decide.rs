//! One indication's decisions and one node's hand-over between replicas, the same over either
//! RIC ([`super::e2t`], [`super::oransc`]): what the adapters share once an indication is
//! decoded, and before its commands are encoded for their transport.
//!
//! A single replica decides on its local state. Several replicas (`redis_address`, see
//! `docs/replicas.md`) add, around the same [`NodeWorker`] calls:
//!
//! 1. the sessions another replica may have decided on since this one did are taken up from
//!    their records in Redis before they are decided on ([`NodeWorker::stale`]);
//! 2. the commands are claimed in Redis and the session records due are written, in one round
//!    trip, before any is sent;
//! 3. a node whose lease lapsed while a round trip waited (the take-up's read, the claims)
//!    decides or sends nothing: its claims are given back and its last records written
//!    ([`Decided::LeaseLost`]);
//! 4. a command another replica's claim refused has its UE's record written again, as the
//!    session stands (it was written naming the refused command);
//! 5. a command claimed but found moved or in flight at its commit gives its claim back.

use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::cpu::{self, Stage};
use crate::e2::topology::NodeTopology;
use crate::e2::{Answer, Command, Outcome, UeId, sm};
use crate::replica::lease::Following;
use crate::xapp::control::NodeWorker;
use crate::xapp::state::Shared;

/// What an indication decided.
#[derive(Debug)]
pub(crate) enum Decided {
    /// The commands to send (each claimed first where several replicas run).
    Send(Vec<Command>),
    /// Several replicas: the node's lease lapsed (or was given back) while a round trip waited
    /// on Redis. Nothing is decided or sent, any claims are given back and the node's last
    /// records written: the caller ends the node's subscription.
    LeaseLost,
}

/// Sets `worker` (of `node`) up for the xApp's mode: several replicas claim each command in
/// Redis before it is committed and sent, and share the sessions' records. They also note the
/// worker as following the node: drop the guard returned once the node's last records are
/// written ([`final_records`]), as a lease given back meanwhile is deleted only then.
pub(crate) fn share(sh: &Shared, worker: &mut NodeWorker, node: &str) -> Option<Following> {
    let r = sh.replica.as_ref()?;
    worker.claim_before_commit();
    worker.share_sessions();
    Some(r.follow(node))
}

/// Several replicas: true while this replica holds `node`'s lease (one replica: always).
pub(crate) fn holds(sh: &Shared, node: &str) -> bool {
    sh.replica.as_ref().is_none_or(|r| r.holds(node))
}

/// The nodes of `all` (the topology's, as listed) to subscribe to: every one for a single
/// replica; several replicas tell the node share which nodes there are and take those whose
/// lease they hold, and note which cells other replicas serve.
pub(crate) fn held_nodes<'a>(sh: &Shared, all: &'a [NodeTopology]) -> Vec<&'a NodeTopology> {
    let Some(r) = &sh.replica else {
        return all.iter().collect();
    };
    r.set_nodes(all.iter().map(|n| n.id.clone()).collect());
    let wanted: Vec<&NodeTopology> = all.iter().filter(|n| r.holds(&n.id)).collect();
    let mut elsewhere = vec![false; sh.cells.len()];
    for n in all.iter().filter(|n| !r.holds(&n.id)) {
        for c in n.cells.iter().filter_map(|c| sh.cells.cell(c.0)) {
            elsewhere[c] = true;
        }
    }
    r.set_cells_elsewhere(elsewhere);
    sh.metrics.replica_nodes_held.set(wanted.len() as i64);
    tracing::debug!(replica = %r.id, held = wanted.len(), "E2 nodes held");
    wanted
}

/// Decides on one decoded indication of `node`, received at `received` (`paced`: the
/// emulator's next step waits for this one, so a claim given back is waited for).
pub(crate) async fn decide(
    sh: &Arc<Shared>,
    worker: &mut NodeWorker,
    node: &str,
    decoded: &sm::Indication,
    paced: bool,
) -> Decided {
    let collected_ms = decoded.collection_time_ms;
    let resolved = cpu::timed(Stage::XappDecide, || worker.resolve(decoded));
    let Some(r) = sh.replica.as_ref() else {
        return Decided::Send(cpu::timed(Stage::XappDecide, || {
            worker.on_indication(&resolved)
        }));
    };
    // A UE another replica may have decided on since this one did takes up the session
    // record it left in Redis before it is decided on here.
    let stale = worker.stale(&resolved);
    if !stale.is_empty() {
        let found = r.fetch_sessions(&stale, &sh.metrics).await;
        worker.take_up(&stale, found);
    }
    // The read (or the intake) may have waited on Redis past the lease: a node no longer held
    // decides nothing (another replica may hold it by now).
    if !r.holds(node) {
        final_records(sh, worker, node).await;
        return Decided::LeaseLost;
    }
    let commands = cpu::timed(Stage::XappDecide, || worker.on_indication(&resolved));
    let records = worker.take_records();
    if commands.is_empty() && records.is_empty() {
        return Decided::Send(commands);
    }
    // Sent only where no other replica's command for the UE stands; the session records due
    // are written in the same round trip.
    let timeout = Duration::from_millis(sh.config.control_timeout_ms);
    let session_ttl = Duration::from_secs(sh.config.session_idle_expiry_s);
    let (granted, landed) = r
        .round(node, &commands, timeout, &records, session_ttl, &sh.metrics)
        .await;
    if !landed {
        worker.unmark(&records);
    }
    // A command another replica's claim refused was written into its UE's record as in
    // flight: the record is written again as the session stands (one more round trip, only
    // around a takeover, while another replica's command may still run).
    let refused: Vec<UeId> = commands
        .iter()
        .zip(&granted)
        .filter(|(_, g)| !**g)
        .map(|(c, _)| c.ue)
        .collect();
    if landed && !refused.is_empty() {
        let again = worker.records_after_refusal(&refused);
        if !again.is_empty() {
            let (_, ok) = r
                .round(node, &[], timeout, &again, session_ttl, &sh.metrics)
                .await;
            if !ok {
                worker.unmark(&again);
            }
        }
    }
    let claimed: Vec<(UeId, u32)> = commands
        .iter()
        .zip(&granted)
        .filter(|(_, g)| **g)
        .map(|(c, _)| (c.ue, c.instance))
        .collect();
    // The claim waited on Redis: a lease that lapsed meanwhile sends nothing (and gives its
    // claims back).
    if !r.holds(node) {
        release_claims(sh, &claimed, false).await;
        final_records(sh, worker, node).await;
        return Decided::LeaseLost;
    }
    if commands.is_empty() {
        return Decided::Send(commands);
    }
    let sent = worker.commit_commands(collected_ms, Instant::now(), commands, &granted);
    // Claimed, then found moved or in flight at the commit: given back.
    let unsent: Vec<_> = claimed
        .into_iter()
        .filter(|&(_, i)| !sent.iter().any(|c| c.instance == i))
        .collect();
    release_claims(sh, &unsent, paced).await;
    Decided::Send(sent)
}

/// Applies a node's answer to a command. Several replicas: a failed command's claim is given
/// back (waited for when `paced`: the next step must find it free). An acknowledged one's is
/// left to expire: the UE has left its source, which frees it for anyone; a timed-out one's
/// expires.
pub(crate) async fn answered(sh: &Arc<Shared>, worker: &mut NodeWorker, a: &Answer, paced: bool) {
    worker.on_answer(a);
    if sh.replica.is_some() && a.outcome != Outcome::Acked {
        release_claims(sh, &[(a.ue, a.instance)], paced).await;
    }
}

/// Several replicas: writes the records of the sessions `node` serves that changed since
/// their last (the node given up: its lease is still this replica's in Redis for the lease
/// margin after it is given back, which fences the write; a lapsed one fences it off).
pub(crate) async fn final_records(sh: &Arc<Shared>, worker: &mut NodeWorker, node: &str) {
    let Some(r) = &sh.replica else {
        return;
    };
    let records = worker.final_records();
    if records.is_empty() {
        return;
    }
    let ttl = Duration::from_secs(sh.config.session_idle_expiry_s);
    let timeout = Duration::from_millis(sh.config.control_timeout_ms);
    r.round(node, &[], timeout, &records, ttl, &sh.metrics)
        .await;
}

/// Gives back this replica's claims of the commands `(ue, instance)`: waited for when `wait`
/// (paced: the next step must find them free), else off the node's loop.
pub(crate) async fn release_claims(sh: &Arc<Shared>, commands: &[(UeId, u32)], wait: bool) {
    if commands.is_empty() || sh.replica.is_none() {
        return;
    }
    let sh2 = sh.clone();
    let commands = commands.to_vec();
    let release = async move {
        if let Some(r) = &sh2.replica {
            for (ue, instance) in commands {
                r.release(ue, instance, &sh2.metrics).await;
            }
        }
    };
    if wait {
        release.await;
    } else {
        tokio::spawn(release);
    }
}

/// The node's subscription ended for good (the node let go: no longer held, listed, or the
/// xApp stopping). Several replicas: the answers to the commands in flight on it can no longer
/// come here; they are settled by the UEs' next reports, as after a restart.
pub(crate) fn orphan(sh: &Shared, node: &str) {
    if sh.replica.is_none() {
        return; // one replica: the node is let go only when it left the topology or at exit
    }
    let n = sh.orphan_commands(sh.nodes.key(node));
    if n > 0 {
        tracing::debug!(
            node,
            commands = n,
            "commands in flight on a node let go: settled by the next report"
        );
    }
}
