//! The fleet's durable counters in Redis: what every replica counted, each count added once.
//!
//! One replica keeps its durable counters (handover commands sent and acknowledged, reports,
//! decisions, outages: [`crate::xapp::metrics::Metrics::durable_counters`]) in its state file.
//! With several, each replica's are its own, and a replica that dies takes its process's
//! counts with it. So each replica also adds what it counted to the fleet's totals in Redis:
//!
//! - `{ns},counters` (hash): the fleet's total of each counter, by its registered name.
//! - `{ns},counters:<incarnation>` (hash, expiring [`INCARNATION_TTL`] after its last write):
//!   what this process has added so far, by name.
//!
//! Every sync sends the process's own counts (its counters now, less what it restored from
//! its state file at start: those were added by the incarnation that counted them). The
//! script adds to the total only the part of each count it has not added before, so a sync
//! sent twice (an answer lost, a retry) adds nothing the second time, and a count that went
//! back (it never does) takes nothing away. What a replica counted after its last sync is
//! missing from the fleet's totals if it is killed: at most one sync period of its counts.

use std::sync::Arc;

use redis::Script;

use super::ReplicaError;
use super::redis::{Redis, sdl_key};

/// How long an incarnation's record of what it added outlives its last sync: a process
/// cut off from Redis longer than this, and then back, would add its counts again (its record
/// gone). A week; the record is a few hundred bytes.
pub const INCARNATION_TTL: std::time::Duration = std::time::Duration::from_secs(7 * 24 * 3600);

/// Adds an incarnation's counts to the fleet's totals, once; returns the totals.
///
/// `KEYS[1]`: the totals; `KEYS[2]`: what the incarnation has added. `ARGV[1]`: the TTL of
/// `KEYS[2]`, ms; then name and count pairs (decimal integers). Lua numbers are doubles:
/// exact to 2^53, which no counter here reaches.
const ADD: &str = r#"
for i = 2, #ARGV, 2 do
  local name = ARGV[i]
  local v = tonumber(ARGV[i + 1])
  local old = tonumber(redis.call('HGET', KEYS[2], name) or '0')
  local total = redis.call('HGET', KEYS[1], name)
  -- A total that is not a count (written by something else: HINCRBY would refuse it) is left
  -- alone, and so is what this incarnation added to it: the other counters still sync.
  if v and old and v > old and string.match(ARGV[i + 1], '^%d+$')
      and (not total or string.match(total, '^%d+$')) then
    redis.call('HINCRBY', KEYS[1], name, string.format('%.0f', v - old))
    redis.call('HSET', KEYS[2], name, ARGV[i + 1])
  end
end
redis.call('PEXPIRE', KEYS[2], ARGV[1])
return redis.call('HGETALL', KEYS[1])
"#;

/// The key of the fleet's totals in `namespace`.
pub fn totals_key(namespace: &str) -> String {
    sdl_key(namespace, "counters")
}

/// The key of what incarnation `me` has added, in `namespace`.
pub fn added_key(namespace: &str, me: &str) -> String {
    sdl_key(namespace, &format!("counters:{me}"))
}

/// One process's share of the fleet's counters.
pub struct FleetCounters {
    redis: Arc<Redis>,
    totals: String,
    added: String,
    script: Script,
}

impl std::fmt::Debug for FleetCounters {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FleetCounters")
            .field("added", &self.added)
            .finish()
    }
}

impl FleetCounters {
    /// Incarnation `me`'s share of the totals in `namespace`.
    pub fn new(redis: Arc<Redis>, namespace: &str, me: &str) -> Self {
        FleetCounters {
            redis,
            totals: totals_key(namespace),
            added: added_key(namespace, me),
            script: Script::new(ADD),
        }
    }

    /// Adds what of `counts` (this process's own, by name) the totals do not hold yet, and
    /// returns the totals, by name (one round trip).
    pub async fn add(&self, counts: &[(&str, u64)]) -> Result<Vec<(String, u64)>, ReplicaError> {
        let ttl = INCARNATION_TTL.as_millis().to_string();
        let mut args: Vec<String> = vec![ttl];
        for (name, v) in counts {
            args.push((*name).to_string());
            args.push(v.to_string());
        }
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let flat: Vec<String> = self
            .redis
            .script(
                "fleet counters",
                &self.script,
                &[&self.totals, &self.added],
                &args,
            )
            .await?;
        Ok(parse_totals(&flat))
    }

    /// The totals, by name, without adding (`HGETALL`).
    pub async fn totals(&self) -> Result<Vec<(String, u64)>, ReplicaError> {
        let flat: Vec<String> = self
            .redis
            .run("fleet counters", redis::cmd("HGETALL").arg(&self.totals))
            .await?;
        Ok(parse_totals(&flat))
    }
}

/// A hash's fields and values in turn as `(name, count)`, sorted by name; a value that is not
/// a count (written by something else) is left out.
fn parse_totals(flat: &[String]) -> Vec<(String, u64)> {
    let mut out: Vec<(String, u64)> = flat
        .chunks(2)
        .filter_map(|kv| match kv {
            [k, v] => v.parse().ok().map(|v| (k.clone(), v)),
            _ => None,
        })
        .collect();
    out.sort();
    out
}

/// `now` less `base`, counter by counter (a process's own counts: `base` is what it
/// restored at start). A counter not in `base` counts from zero.
pub fn own_counts<'a>(now: &[(&'a str, u64)], base: &[(&str, u64)]) -> Vec<(&'a str, u64)> {
    now.iter()
        .map(|(n, v)| {
            let b = base.iter().find(|(m, _)| m == n).map_or(0, |(_, b)| *b);
            (*n, v.saturating_sub(b))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_processs_own_counts_leave_out_what_it_restored() {
        let now = [("sent", 10), ("acked", 7), ("new", 3)];
        let base = [("sent", 4), ("acked", 9)];
        assert_eq!(
            own_counts(&now, &base),
            vec![("sent", 6), ("acked", 0), ("new", 3)]
        );
    }

    #[test]
    fn totals_read_back_sorted_and_without_what_is_not_a_count() {
        let flat: Vec<String> = ["b", "2", "a", "1", "c", "x", "d"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        assert_eq!(
            parse_totals(&flat),
            vec![("a".to_string(), 1), ("b".to_string(), 2)]
        );
    }
}
