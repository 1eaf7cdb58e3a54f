//! A UAV's session, carried between replicas through Redis: when a UE comes to a node another
//! replica held (a handover that replica commanded, or a node taken over), the replica now
//! holding it takes up the session where the last one left it, its counters and its policy's
//! memory (A3's time-to-trigger timer), instead of starting afresh.
//!
//! `{namespace},session:<ue>` holds a [`SessionRecord`] as JSON (readable by SDL's tools):
//! the serving cell, the UE's counters ([`SessionStats`]) and the memory of its A3 fallback
//! and of its policy, as the replica deciding on it last wrote them. It expires
//! `session_idle_expiry_s` after its last write, as an idle session does.
//!
//! - **Written** by the replica deciding on the UE, in the round trip each indication already
//!   makes for its command claims ([`super::claim`]), for the UEs whose serving cell, handover
//!   or failure counts or policy memory changed at that report, or whose report count is
//!   [`REPORT_LAG`] past the last record, or that are about to be sent a command (the record
//!   then names its instance). A write is **fenced**: it lands only while Redis names the
//!   writer as the holder of the node that reported the UE (its lease), so a replica that lost
//!   the node never overwrites its new holder's record; and it lands only over a record of an
//!   older generation, or of the same generation with fewer reports ([`SessionRecord::generation`]),
//!   so a late write from the old holder (a report it still got after its command was sent)
//!   never replaces the newer holder's.
//! - **Read** ([`fetch`]) before a replica decides on a UE it may not have the latest state
//!   of: the first report after the UE was served by a cell of a node this replica does not
//!   hold, or after the nodes held here changed. One `MGET` per indication that has such UEs,
//!   with each UE's command claim: a record naming the claimed command as in flight, from its
//!   source, while the UE is reported on its target, was written before that handover, which
//!   is then counted (the old holder counts its acknowledgement in its own metrics). A record
//!   is taken up only by a session of the same plan.
//!
//! What is exact: the handovers and failed commands, written at the report after they are
//! counted, or with the claim of the command that moves the UE, which precede the move. Not
//! carried: a UE without a plan (its session is made at its first report on each replica),
//! and a late acknowledgement of a timed-out command after the UE moved. What may be short: a replica killed with `kill -9`
//! takes the reports it counted since its last record (fewer than [`REPORT_LAG`] a UE) and a
//! timer change of its last report with it. The journal stays each replica's own; the
//! fleet's counters are the sum of the replicas' metrics, as before.

use std::time::Duration;

use serde::{Deserialize, Serialize};

use super::ReplicaError;
use super::redis::{Redis, sdl_key};
use crate::policy::Memory;
use crate::xapp::sessions::SessionStats;

/// Reports after which a session's counters are written again though nothing else changed:
/// what a replica killed with `kill -9` loses of a UE's report counts, at most (one second at
/// the default report period).
pub const REPORT_LAG: u64 = 10;

/// What a replica shares of one UAV's session.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SessionRecord {
    /// The incarnation that wrote it (`<replica>/<nonce>`).
    pub by: String,
    /// The serving cell (scenario index) at the report it was written for.
    pub serving: Option<usize>,
    /// The UE's counters, over every replica that decided on it.
    pub stats: SessionStats,
    /// The memory of the session's A3 fallback.
    #[serde(default)]
    pub fallback: Option<Memory>,
    /// The memory of the configured policy, if it keeps one.
    #[serde(default)]
    pub policy: Option<Memory>,
    /// The instance of the command in flight (or about to be sent) when it was written.
    #[serde(default)]
    pub pending: Option<u32>,
    /// The moves the session has made between replicas: each take-up writes on at one more,
    /// and a record of an older generation never replaces a newer one (report counts of two
    /// replicas are not comparable: the one taking up may start from a record a few reports
    /// behind the real count).
    #[serde(default)]
    pub generation: u64,
    /// The plan it was kept under ([`plan_id`]): a record of an earlier plan of the UE is not
    /// taken up by a session of a new one.
    #[serde(default)]
    pub plan: Option<String>,
    /// The collection time (Unix ms, the KPM indication header's) of the last report `stats`
    /// counts: a replica taking the record up does not count that report again if the node's
    /// new subscription delivers it once more.
    #[serde(default)]
    pub heard_ms: Option<i64>,
}

/// The identity of a plan as a session record names it: `<flight id>@<first waypoint, ns>`.
pub fn plan_id(plan: &crate::wire::plan::PlanRecord) -> String {
    format!("{}@{}", plan.flight_id, plan.t0_unix_ns)
}

/// A record to write: the UE (its id as text), its generation and report count (what orders
/// records), and the record's JSON.
#[derive(Debug, Clone, PartialEq)]
pub struct Write {
    /// The UE.
    pub ue: String,
    /// [`SessionRecord::generation`] of the record.
    pub generation: u64,
    /// [`SessionStats::reports`] of the record.
    pub reports: u64,
    /// The record, as JSON.
    pub json: String,
}

/// What a replica finds in Redis of a UE it takes up.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Found {
    /// The last record written of its session.
    pub record: Option<SessionRecord>,
    /// The UE's command claim standing, as `(instance, source, target)`.
    pub command: Option<(u32, usize, usize)>,
    /// The incarnation that claimed it.
    pub claimant: Option<String>,
}

/// The key of UE `ue`'s session record.
pub fn key(namespace: &str, ue: &str) -> String {
    sdl_key(namespace, &format!("session:{ue}"))
}

/// The key of node `node`'s lease ([`super::lease::Leases::key`] of `node:<id>`): what fences
/// a session write.
pub fn node_lease_key(namespace: &str, node: &str) -> String {
    sdl_key(namespace, &format!("lease:node:{node}"))
}

/// The records and claims of `ues`: one round trip.
pub async fn fetch(
    redis: &Redis,
    namespace: &str,
    ues: &[String],
) -> Result<Vec<Found>, ReplicaError> {
    if ues.is_empty() {
        return Ok(Vec::new());
    }
    let mut cmd = redis::cmd("MGET");
    for ue in ues {
        cmd.arg(key(namespace, ue));
        cmd.arg(sdl_key(namespace, &format!("cmd:{ue}")));
    }
    let values: Vec<Option<String>> = redis.run("MGET sessions", &cmd).await?;
    if values.len() != 2 * ues.len() {
        return Err(ReplicaError::Redis {
            op: "MGET sessions",
            detail: format!("{} values for {} keys", values.len(), 2 * ues.len()),
        });
    }
    Ok(values
        .chunks(2)
        .map(|pair| Found {
            // A record that does not parse (written by a newer version, or by hand) is
            // ignored: the session goes on from what this replica holds.
            record: pair[0]
                .as_deref()
                .and_then(|v| serde_json::from_str(v).ok()),
            command: pair[1].as_deref().and_then(parse_claim),
            claimant: pair[1].as_deref().and_then(claimant),
        })
        .collect())
}

/// `(instance, source, target)` of a claim's value (`<incarnation> <instance> <source>
/// <target>`).
fn parse_claim(v: &str) -> Option<(u32, usize, usize)> {
    let mut it = v.split(' ').skip(1);
    let instance = it.next()?.parse().ok()?;
    let source = it.next()?.parse().ok()?;
    let target = it.next()?.parse().ok()?;
    Some((instance, source, target))
}

/// The incarnation of a claim's value, if the value is a claim.
fn claimant(v: &str) -> Option<String> {
    parse_claim(v)?;
    v.split(' ').next().map(str::to_string)
}

/// Session writes to make in an indication's round trip, fenced by a node's lease.
#[derive(Debug, Clone, Copy)]
pub struct Writes<'a> {
    /// The key of the lease of the node that reported the UEs.
    pub fence: &'a str,
    /// The value the lease holds while this replica holds it (its id).
    pub holder: &'a str,
    /// How long a record lives after its write.
    pub ttl: Duration,
    /// The records.
    pub records: &'a [Write],
}

/// What the session part of a round trip did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Written {
    /// These many records were written; the rest stood newer.
    Some(usize),
    /// The node's lease names another replica (or none): nothing was written.
    Fenced,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_claims_value_gives_its_commands_source_and_target() {
        assert_eq!(parse_claim("r1/ab12 7 3 4"), Some((7, 3, 4)));
        assert_eq!(parse_claim("r1/ab12 7 3"), None);
        assert_eq!(parse_claim("garbage"), None);
        assert_eq!(claimant("r1/ab12 7 3 4").as_deref(), Some("r1/ab12"));
        assert_eq!(claimant("r1/ab12 7"), None);
    }

    #[test]
    fn a_record_reads_back_as_written_and_without_its_optional_memories() {
        let r = SessionRecord {
            by: "r1/x".into(),
            serving: Some(2),
            stats: SessionStats {
                reports: 12,
                handovers: 1,
                ..Default::default()
            },
            fallback: Some(Memory {
                timer: Some((3, 9)),
            }),
            policy: None,
            pending: Some(7),
            generation: 2,
            plan: Some("f1@5".into()),
            heard_ms: Some(1_797_195_600_500),
        };
        let json = serde_json::to_string(&r).unwrap();
        assert_eq!(serde_json::from_str::<SessionRecord>(&json).unwrap(), r);
        let bare = r#"{"by":"r2/y","serving":null,"stats":{"reports":1,"handovers":0,
            "outage_reports":0,"fallbacks":0,"commands_failed":0}}"#;
        let b: SessionRecord = serde_json::from_str(bare).unwrap();
        assert_eq!((b.fallback, b.policy, b.pending), (None, None, None));
        assert_eq!(b.heard_ms, None);
        assert_eq!((b.generation, b.plan), (0, None));
    }
}
