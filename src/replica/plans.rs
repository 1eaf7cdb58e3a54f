//! Flight plans seen by every replica: a plan posted to one replica over A1 is written to Redis
//! as `{namespace},plan:<ue>` (the [`PlanRecord`] JSON, expiring when the plan has been over
//! for `keep`), and its UE appended to the stream `{namespace},plans` (`ue`, `op` = `put` or
//! `del`, `from` = the replica), trimmed to about [`LOG_ENTRIES`] entries. Every replica reads
//! the stream from where it left off every `plan_sync_ms` ([`PlanExchange::changes`], one
//! round trip) and fetches the plans it names ([`PlanExchange::plans`], one more): a plan
//! posted to any replica is seen by all within one sync period plus two round trips.
//!
//! A replica that starts, or finds that entries it never read were trimmed away (its place is
//! older than the stream's first entry), reads every plan key instead ([`PlanExchange::all`]).

use std::sync::Arc;

use crate::wire::plan::PlanRecord;

use super::ReplicaError;
use super::redis::{Redis, sdl_key, stream_field};

/// About how many entries the change stream keeps (`XADD MAXLEN ~`): a replica that falls
/// further behind reads every plan again.
pub const LOG_ENTRIES: usize = 100_000;

/// Most entries read from the stream in one round trip.
const READ_BATCH: usize = 1000;

/// What one stream entry says of a UE's plan.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Change {
    /// A plan was stored (new, or replacing the UE's plan).
    Put(String),
    /// The UE's plan was deleted.
    Removed(String),
}

/// Changes read from the stream, and where the reader is now.
#[derive(Debug, Default)]
pub struct Changes {
    /// The changes, oldest first (this replica's own included: what Redis holds now settles a
    /// race between two replicas' posts for one UE).
    pub changes: Vec<Change>,
    /// The id of the last entry read (pass it to the next [`PlanExchange::changes`]).
    pub last: Option<String>,
    /// Entries after `since` were trimmed before they were read: read every plan again
    /// ([`PlanExchange::all`]).
    pub gap: bool,
}

/// One replica's side of the plan exchange.
#[derive(Debug, Clone)]
pub struct PlanExchange {
    redis: Arc<Redis>,
    namespace: String,
    me: String,
}

impl PlanExchange {
    /// The exchange of replica `me` in `namespace`.
    pub fn new(redis: Arc<Redis>, namespace: &str, me: &str) -> Self {
        PlanExchange {
            redis,
            namespace: namespace.to_string(),
            me: me.to_string(),
        }
    }

    fn plan_key(&self, ue: &str) -> String {
        sdl_key(&self.namespace, &format!("plan:{ue}"))
    }

    fn log_key(&self) -> String {
        sdl_key(&self.namespace, "plans")
    }

    /// Writes `plans` and announces them, in one round trip. Each key expires `keep` after
    /// its plan ends (`now_unix_ns` is the wall clock now).
    pub async fn publish(
        &self,
        plans: &[PlanRecord],
        keep: std::time::Duration,
        now_unix_ns: i128,
    ) -> Result<(), ReplicaError> {
        if plans.is_empty() {
            return Ok(());
        }
        let mut pipe = redis::pipe();
        pipe.atomic();
        for p in plans {
            let json = serde_json::to_string(p).map_err(|e| ReplicaError::Redis {
                op: "SET plan",
                detail: format!("encoding the plan of {}: {e}", p.ue_id),
            })?;
            let end_ns = p.t0_unix_ns + (p.plan.duration_s() * 1e9) as i128;
            let left_ms = ((end_ns - now_unix_ns).max(0) / 1_000_000) as u128 + keep.as_millis();
            pipe.cmd("SET")
                .arg(self.plan_key(&p.ue_id))
                .arg(json)
                .arg("PX")
                .arg(left_ms.max(1).to_string())
                .ignore();
            self.announce(&mut pipe, &p.ue_id, "put");
        }
        self.redis.pipe("publish plans", &pipe).await
    }

    /// Deletes the plans of `ues` and announces it, in one round trip.
    pub async fn remove(&self, ues: &[String]) -> Result<(), ReplicaError> {
        if ues.is_empty() {
            return Ok(());
        }
        let mut pipe = redis::pipe();
        pipe.atomic();
        for ue in ues {
            pipe.cmd("DEL").arg(self.plan_key(ue)).ignore();
            self.announce(&mut pipe, ue, "del");
        }
        self.redis.pipe("remove plans", &pipe).await
    }

    fn announce(&self, pipe: &mut redis::Pipeline, ue: &str, op: &str) {
        pipe.cmd("XADD")
            .arg(self.log_key())
            .arg("MAXLEN")
            .arg("~")
            .arg(LOG_ENTRIES)
            .arg("*")
            .arg("ue")
            .arg(ue)
            .arg("op")
            .arg(op)
            .arg("from")
            .arg(&self.me)
            .ignore();
    }

    /// The id of the stream's last entry now (`0-0` when empty): where a reader that has just
    /// read every plan starts from.
    pub async fn head(&self) -> Result<String, ReplicaError> {
        let last: Vec<(String, Vec<String>)> = self
            .redis
            .run(
                "XREVRANGE plans",
                redis::cmd("XREVRANGE")
                    .arg(self.log_key())
                    .arg("+")
                    .arg("-")
                    .arg("COUNT")
                    .arg(1),
            )
            .await?;
        Ok(last
            .into_iter()
            .next()
            .map_or_else(|| "0-0".to_string(), |(id, _)| id))
    }

    /// The changes after entry `since` (at most [`READ_BATCH`]; call again while it returns a
    /// full batch), with the stream's first entry to tell whether some were trimmed unread.
    pub async fn changes(&self, since: &str) -> Result<(Changes, bool), ReplicaError> {
        let r = self
            .redis
            .read_stream("XRANGE plans", &self.log_key(), since, READ_BATCH)
            .await?;
        // Trimmed unread (conservatively: a reader behind the stream's first entry reads
        // every plan again, which is harmless, as a plan already held is not stored again).
        let mut out = Changes {
            changes: Vec::with_capacity(r.entries.len()),
            last: r.entries.last().map(|(id, _)| id.clone()),
            gap: r.gap,
        };
        for (_, fields) in &r.entries {
            let (Some(ue), Some(op)) = (stream_field(fields, "ue"), stream_field(fields, "op"))
            else {
                continue; // not an entry of ours
            };
            match op.as_str() {
                "put" => out.changes.push(Change::Put(ue.clone())),
                "del" => out.changes.push(Change::Removed(ue.clone())),
                _ => {}
            }
        }
        Ok((out, r.full))
    }

    /// The plans of `ues` held in Redis now (a UE whose key has expired or been deleted since
    /// is left out; one whose JSON does not parse is returned as an error string).
    pub async fn plans(
        &self,
        ues: &[String],
    ) -> Result<Vec<Result<PlanRecord, String>>, ReplicaError> {
        if ues.is_empty() {
            return Ok(Vec::new());
        }
        let mut cmd = redis::cmd("MGET");
        for ue in ues {
            cmd.arg(self.plan_key(ue));
        }
        let texts: Vec<Option<String>> = self.redis.run("MGET plans", &cmd).await?;
        Ok(texts
            .into_iter()
            .zip(ues)
            .filter_map(|(t, ue)| {
                t.map(|t| {
                    serde_json::from_str::<PlanRecord>(&t)
                        .map_err(|e| format!("the plan of {ue} in Redis is not a plan: {e}"))
                })
            })
            .collect())
    }

    /// Every UE with a plan in Redis now.
    pub async fn all(&self) -> Result<Vec<String>, ReplicaError> {
        let prefix = sdl_key(&self.namespace, "plan:");
        let keys = self.redis.keys("SCAN plans", &format!("{prefix}*")).await?;
        Ok(keys
            .into_iter()
            .filter_map(|k| k.strip_prefix(&prefix).map(str::to_string))
            .collect())
    }
}
