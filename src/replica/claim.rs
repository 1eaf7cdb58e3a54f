//! A UE's command in flight, visible to every replica: before a replica sends a handover it
//! claims the UE in Redis, and no other replica sends one while the claim stands.
//!
//! A UE is decided on by the replica holding the node that reports it, so two replicas decide
//! on one UE at once only around a move: a node's lease taken over while its old holder's
//! command is still in flight at the node, or a UE reported on another replica's node before
//! the first replica's command was answered. The claim closes that gap: `{namespace},cmd:<ue>`
//! holds `<incarnation> <instance> <source> <target>` (cells by scenario index) and expires
//! after `control_timeout_ms` plus the claim's round trip (the claimant's own timeout for the
//! command starts after it). A replica may claim a UE when:
//!
//! - no claim stands (none was made, or it expired, or its claimant released it: a command
//!   that failed, or was not sent after all);
//! - the claim is its own incarnation's (an earlier command its own session state has already
//!   settled: a replica's sessions never hold two commands for one UE);
//! - the UE is reported on a cell other than the claim's source: that command has run (the UE
//!   is on its target) or can no longer run (a node executes a handover only of a UE it still
//!   serves); its claimant may be dead, its acknowledgement lost. Only while the UE is still
//!   on the cell it was commanded from may that command yet move it: then it holds;
//! - its claimant's heartbeat (`{namespace},replicas`) has lapsed or was removed: a dead,
//!   partitioned or stopped replica's nodes are taken over only once its leases have expired,
//!   which the heartbeat does in the same round, so a claim protects the nodes a live replica
//!   hands over (a replica joining, a rolling update) and not a dead one's: there, as without
//!   claims, a command the dead replica left in flight meets the new holder's duplicate at the
//!   node, which refuses a handover of a UE already being handed over. Else a claim whose
//!   command was never sent (its claimant died between the claim and the send) would hold the
//!   UE back for its whole life.
//!
//! All claims of one indication are one script, one round trip, which also carries that
//! indication's session writes ([`crate::replica::sessions`]); a release (of a command that
//! failed, or was not sent after all) is one more. An acknowledged command's claim is not
//! released: the UE is on its target, which frees the claim by the third rule, and one round
//! trip per handover is saved (at 1,000 UAVs releasing every answer cost ~50 % more CPU per
//! decision than claiming alone). A UE that comes back to a claim's source through commands
//! the claim did not see (sent unclaimed while Redis was away) is held until it expires. A Redis that does not answer
//! withholds nothing: the caller sends its commands unclaimed (counted), as it decides from
//! local state while its leases last; such a command is invisible to the others, so the gap
//! the claims close is open again while Redis is away (the leases then lapse within
//! `ttl - margin`, and with them all commanding).
//!
//! One replica's claims of one UE overwrite each other (the second rule): two of its nodes
//! reporting one UE in the same instant would leave the first command's claim overwritten by
//! the second's, which is then dropped at the commit (the first is in flight) and its claim
//! given back, leaving the first unclaimed. A UE is reported by the node serving it, so this
//! does not arise with nodes that report only the UEs they serve.

use std::time::Duration;

use redis::Script;

use super::ReplicaError;
use super::redis::{Redis, sdl_key};
use super::sessions::{self, Writes, Written};

/// One indication's round trip: claims `KEYS[j + 1]` for command `ARGV[4 + 3(j-1)..]`
/// (instance, serving cell, target cell) of incarnation `ARGV[1]`, expiring in `ARGV[2]` ms,
/// for the `ARGV[3]` claims, where the rules of the module docs allow (`KEYS[1]`: the live
/// replicas' heartbeats, [`crate::replica::share`]); then, if a key follows the claims, the
/// session writes of [`crate::replica::sessions`]: that key is the reporting node's lease,
/// which must hold `ARGV[base]`; each session key after it is set to its value (`ARGV`
/// triples of generation, report count and JSON after `ARGV[base + 1]`, the records' ttl in
/// ms) unless the record standing is of a newer generation, or of the same one with as many
/// reports or more. Returns one 1 (claimed) or 0 (another's
/// command stands) per claim, then the records written, or -1 if the lease was not the
/// writer's.
const CLAIM: &str = r"
local me, ttl, n = ARGV[1], ARGV[2], tonumber(ARGV[3])
local t = redis.call('TIME')
local now = tonumber(t[1]) * 1000 + math.floor(tonumber(t[2]) / 1000)
local out = {}
for j = 1, n do
  local k = KEYS[j + 1]
  local a = 3 * j + 1
  local instance, serving, target = ARGV[a], ARGV[a + 1], ARGV[a + 2]
  local v = redis.call('get', k)
  local free = true
  if v then
    local owner, _, source = string.match(v, '^(%S+) (%S+) (%S+) %S+$')
    free = owner == nil or owner == me or source ~= serving
    if not free then
      local replica = string.match(owner, '^(.*)/[^/]*$') or owner
      local lapses = redis.call('zscore', KEYS[1], replica)
      free = not lapses or tonumber(lapses) <= now
    end
  end
  if free then
    redis.call('set', k, me .. ' ' .. instance .. ' ' .. serving .. ' ' .. target, 'PX', ttl)
    out[j] = 1
  else
    out[j] = 0
  end
end
local fence = KEYS[n + 2]
if fence then
  local base = 3 * n + 4
  if redis.call('get', fence) ~= ARGV[base] then
    out[n + 1] = -1
    return out
  end
  local rttl = ARGV[base + 1]
  local written = 0
  for i = n + 3, #KEYS do
    local a = base + 2 + 3 * (i - n - 3)
    local generation, reports = tonumber(ARGV[a]), tonumber(ARGV[a + 1])
    local old = redis.call('get', KEYS[i])
    local newer = true
    if old then
      local ok, rec = pcall(cjson.decode, old)
      if ok and type(rec) == 'table' and type(rec.stats) == 'table'
          and type(rec.stats.reports) == 'number' then
        local g = rec.generation
        if type(g) ~= 'number' then g = 0 end
        newer = generation > g or (generation == g and reports > rec.stats.reports)
      end
    end
    if newer then
      redis.call('set', KEYS[i], ARGV[a + 2], 'PX', rttl)
      written = written + 1
    end
  end
  out[n + 1] = written
end
return out
";

/// Deletes `KEYS[1]` if it is the claim of incarnation `ARGV[1]`'s command `ARGV[2]`: 1 if so.
const RELEASE: &str = r"
local v = redis.call('get', KEYS[1])
local mine = ARGV[1] .. ' ' .. ARGV[2] .. ' '
if v and string.sub(v, 1, #mine) == mine then return redis.call('del', KEYS[1]) end
return 0
";

/// One command to claim.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Claim<'a> {
    /// The UE (its E2 id as text).
    pub ue: &'a str,
    /// The command's instance id.
    pub instance: u32,
    /// The cell serving the UE when it was decided (scenario index).
    pub serving: usize,
    /// The command's target (scenario index).
    pub target: usize,
}

/// One incarnation's claims in one namespace.
#[derive(Debug)]
pub struct Claims {
    redis: std::sync::Arc<Redis>,
    namespace: String,
    me: String,
    claim: Script,
    release: Script,
}

impl Claims {
    /// The claims of incarnation `me` (unique per process: `<replica>/<nonce>`) in `namespace`.
    pub fn new(redis: std::sync::Arc<Redis>, namespace: &str, me: &str) -> Self {
        Claims {
            redis,
            namespace: namespace.to_string(),
            me: me.to_string(),
            claim: Script::new(CLAIM),
            release: Script::new(RELEASE),
        }
    }

    /// This incarnation.
    pub fn me(&self) -> &str {
        &self.me
    }

    /// The Redis it claims on.
    pub fn redis(&self) -> &Redis {
        &self.redis
    }

    /// The key of UE `ue`'s claim.
    pub fn key(&self, ue: &str) -> String {
        sdl_key(&self.namespace, &format!("cmd:{ue}"))
    }

    /// Claims each of `claims` for `ttl`: whether each may be sent, in order. One round trip.
    pub async fn claim(
        &self,
        claims: &[Claim<'_>],
        ttl: Duration,
    ) -> Result<Vec<bool>, ReplicaError> {
        if claims.is_empty() {
            return Ok(Vec::new());
        }
        Ok(self.round(claims, ttl, None).await?.0)
    }

    /// [`Claims::claim`] and, in the same round trip, the session `writes` (fenced by their
    /// node's lease, [`crate::replica::sessions`]): whether each claim may be sent, and what
    /// the writes did (`None` without writes).
    pub async fn round(
        &self,
        claims: &[Claim<'_>],
        ttl: Duration,
        writes: Option<Writes<'_>>,
    ) -> Result<(Vec<bool>, Option<Written>), ReplicaError> {
        let writes = writes.filter(|w| !w.records.is_empty());
        if claims.is_empty() && writes.is_none() {
            return Ok((Vec::new(), None));
        }
        let mut keys = vec![sdl_key(&self.namespace, "replicas")];
        keys.extend(claims.iter().map(|c| self.key(c.ue)));
        let mut args = vec![
            self.me.clone(),
            ttl.as_millis().max(1).to_string(),
            claims.len().to_string(),
        ];
        for c in claims {
            args.push(c.instance.to_string());
            args.push(c.serving.to_string());
            args.push(c.target.to_string());
        }
        if let Some(w) = &writes {
            keys.push(w.fence.to_string());
            args.push(w.holder.to_string());
            args.push(w.ttl.as_millis().max(1).to_string());
            for r in w.records {
                keys.push(sessions::key(&self.namespace, &r.ue));
                args.push(r.generation.to_string());
                args.push(r.reports.to_string());
                args.push(r.json.clone());
            }
        }
        let keys: Vec<&str> = keys.iter().map(String::as_str).collect();
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let mut got: Vec<i64> = self
            .redis
            .script("command claim", &self.claim, &keys, &args)
            .await?;
        let want = claims.len() + writes.is_some() as usize;
        if got.len() != want {
            return Err(ReplicaError::Redis {
                op: "command claim",
                detail: format!("{} answers for {want}", got.len()),
            });
        }
        let written = writes.map(|_| match got.pop() {
            Some(n) if n >= 0 => Written::Some(n as usize),
            _ => Written::Fenced,
        });
        Ok((got.into_iter().map(|g| g == 1).collect(), written))
    }

    /// Releases UE `ue`'s claim for command `instance` if it is still this incarnation's:
    /// true if it was.
    pub async fn release(&self, ue: &str, instance: u32) -> Result<bool, ReplicaError> {
        let key = self.key(ue);
        let instance = instance.to_string();
        let n: i64 = self
            .redis
            .script(
                "command release",
                &self.release,
                &[&key],
                &[&self.me, &instance],
            )
            .await?;
        Ok(n == 1)
    }
}
