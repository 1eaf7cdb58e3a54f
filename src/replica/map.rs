//! One radio map learned from every replica's reports.
//!
//! The map's sums are integer counts ([`crate::radio::map::CellStat`]), so adding maps is
//! exact and commutative ([`RadioMap::merge`]): a replica decides on its own reports plus
//! every other replica's, and the sum does not depend on the order they arrive in.
//!
//! Layout (after `{namespace},`):
//!
//! - `map:log`, a stream: one entry per replica per sync round with new reports (`from` = the
//!   replica's incarnation, `delta` = the [`RadioMap::to_json`] of the reports it mapped since
//!   its last entry). Every replica appends its own and merges the others' into its map.
//! - `map:base`, a hash: a whole map (`map`) that holds exactly the entries up to `cursor`
//!   plus the entry `skip`; written every `map_base_ms` (or when the log passes
//!   [`BASE_AT_ENTRIES`]) by the replica that claims it (`map:base:claim`, `SET NX`), which
//!   then trims the log up to the older of the previous and the new base's cursor. A replica that
//!   starts, or finds entries it never read trimmed away, loads the base and the entries after
//!   it, then adds what it has not published yet: its map is again exactly every published
//!   report.
//! - `map:epoch`: a token set with the first base. A Redis restarted empty has none; the first
//!   replica to notice founds a new epoch with its own map as the base (one that never was in
//!   an epoch and holds no map of its own waits [`FOUND_WAIT_ROUNDS`] first), and the others
//!   load it. What the founder's map lacks is lost with the old Redis: the other replicas'
//!   entries it had not read (about a sync round's), never a report counted twice.
//!
//! A report mapped by one replica informs another's decisions within two sync rounds (its
//! publisher's, then the reader's) plus the round trips.

use std::sync::Arc;

use redis::Script;

use crate::radio::map::RadioMap;

use super::ReplicaError;
use super::redis::{Redis, sdl_key, stream_field};

/// About how many entries the log keeps at most (`XADD MAXLEN ~`), a bound on Redis's memory
/// should no base be written for long (bases trim it far sooner; a replica whose place is
/// trimmed this way loads what is left).
pub const LOG_ENTRIES: usize = 10_000;

/// A log this long makes a base due whatever its age (many replicas, or short rounds).
pub const BASE_AT_ENTRIES: usize = 1000;

/// Tries at loading the base before going on without the entries trimmed after it.
const LOAD_ATTEMPTS: u32 = 3;

/// Most log entries read in one round trip (each is one replica's reports of one round).
const READ_BATCH: usize = 64;

/// Writes a base (and the delta taken with it), checking the epoch; `found` sets a new epoch
/// where there is none (then a delta must be given, empty or not: its entry is the base's
/// cursor). Returns the delta's entry id (`""`: no delta), or nil when the epoch
/// is not the one given (another replica founded one meanwhile, or Redis lost it).
const WRITE_BASE: &str = r"
local e = redis.call('GET', KEYS[3])
if ARGV[2] == 'found' then
  if e then return false end
  redis.call('SET', KEYS[3], ARGV[1])
elseif e ~= ARGV[1] then
  return false
end
local skip = ''
if ARGV[4] ~= '' then
  skip = redis.call('XADD', KEYS[1], 'MAXLEN', '~', ARGV[7], '*', 'from', ARGV[3], 'delta', ARGV[4])
  redis.call('SET', KEYS[4], ARGV[8], 'PX', 86400000)
end
local function id(s)
  local a, b = string.match(s, '^(%d+)-(%d+)$')
  return tonumber(a) or 0, tonumber(b) or 0
end
local cursor = ARGV[5]
-- A founding base holds what the new log held before it: whatever other replicas appended
-- to a Redis restarted empty before they learnt of the new epoch is lost with the old one
-- (never counted twice).
if ARGV[2] == 'found' then cursor = skip end
local old = redis.call('HGET', KEYS[2], 'cursor')
local t = redis.call('TIME')
local at = tostring(tonumber(t[1]) * 1000 + math.floor(tonumber(t[2]) / 1000))
redis.call('HSET', KEYS[2], 'cursor', cursor, 'skip', skip, 'map', ARGV[6], 'from', ARGV[3], 'at', at)
-- Trim what both the old and the new base hold (another writer's new base may be behind).
if old and ARGV[2] ~= 'found' then
  local oa, ob = id(old)
  local na, nb = id(cursor)
  local cut = old
  if na < oa or (na == oa and nb < ob) then cut = cursor end
  if cut ~= '0-0' then redis.call('XTRIM', KEYS[1], 'MINID', cut) end
end
return skip
";

/// Claims the next base write (KEYS: base, claim, log; ARGV: period ms, claimant, log
/// length): 1 if the base is older than the period (by Redis's clock) or the log longer
/// than the length, and the claim was free (it then lasts a period), else 0.
const CLAIM_BASE: &str = r"
local due = true
local at = redis.call('HGET', KEYS[1], 'at')
if at then
  local t = redis.call('TIME')
  local now = tonumber(t[1]) * 1000 + math.floor(tonumber(t[2]) / 1000)
  due = now - tonumber(at) >= tonumber(ARGV[1])
end
if not due and redis.call('XLEN', KEYS[3]) < tonumber(ARGV[3]) then return 0 end
if redis.call('SET', KEYS[2], ARGV[2], 'NX', 'PX', math.max(tonumber(ARGV[1]), 1)) then
  return 1
end
return 0
";

/// Appends one delta unless its `seq` was appended already (KEYS: log, the incarnation's
/// last seq; ARGV: seq, from, delta, maxlen). Returns the entry id, `""` for a repeat. The
/// seq key outlives a silent incarnation by a day.
const PUBLISH: &str = r"
local last = tonumber(redis.call('GET', KEYS[2]) or '0')
if last >= tonumber(ARGV[1]) then return '' end
local id = redis.call('XADD', KEYS[1], 'MAXLEN', '~', ARGV[4], '*', 'from', ARGV[2], 'delta', ARGV[3])
redis.call('SET', KEYS[2], ARGV[1], 'PX', 86400000)
return id
";

/// One entry of the log.
#[derive(Debug, Clone)]
pub struct Entry {
    /// Its stream id.
    pub id: String,
    /// The incarnation that wrote it.
    pub from: String,
    /// The reports it carries ([`RadioMap::to_json`]).
    pub delta: String,
}

/// Entries read after a cursor.
#[derive(Debug, Default)]
pub struct Read {
    /// The entries, oldest first.
    pub entries: Vec<Entry>,
    /// Entries after the cursor were trimmed before they were read: load the base again.
    pub gap: bool,
    /// A whole batch: read again.
    pub full: bool,
    /// The id of the last entry read, well-formed or not (where the reader is now).
    pub last: Option<String>,
}

/// A base read from Redis.
#[derive(Debug, Clone)]
pub struct Base {
    /// The map.
    pub map: String,
    /// It holds every entry up to this id ...
    pub cursor: String,
    /// ... and this one (`""`: none).
    pub skip: String,
}

/// One replica's side of the map exchange.
#[derive(Debug, Clone)]
pub struct MapLog {
    redis: Arc<Redis>,
    namespace: String,
    /// This process's incarnation (`<replica>/<nonce>`): entries of an earlier run of the same
    /// replica are someone else's to this one.
    me: String,
    publish: Arc<Script>,
    write_base: Arc<Script>,
    claim_base: Arc<Script>,
}

impl MapLog {
    /// The exchange of incarnation `me` in `namespace`, over `redis` (give the map its own
    /// connection with a longer deadline than the leases': a base is one large value, and on
    /// a shared multiplexed connection it would hold up the renewals behind it).
    pub fn new(redis: Arc<Redis>, namespace: &str, me: &str) -> Self {
        MapLog {
            redis,
            namespace: namespace.to_string(),
            me: me.to_string(),
            publish: Arc::new(Script::new(PUBLISH)),
            write_base: Arc::new(Script::new(WRITE_BASE)),
            claim_base: Arc::new(Script::new(CLAIM_BASE)),
        }
    }

    /// This incarnation.
    pub fn me(&self) -> &str {
        &self.me
    }

    fn key(&self, k: &str) -> String {
        sdl_key(&self.namespace, k)
    }

    /// The epoch now (`None`: no map exchange in this Redis yet, or a Redis restarted empty).
    pub async fn epoch(&self) -> Result<Option<String>, ReplicaError> {
        self.redis
            .run(
                "GET map:epoch",
                redis::cmd("GET").arg(self.key("map:epoch")),
            )
            .await
    }

    /// Appends `delta` (this incarnation's reports since its entry `seq - 1`), once: a retry
    /// of a `seq` already appended (its answer lost) appends nothing. True if appended now.
    pub async fn publish(&self, seq: u64, delta: &RadioMap) -> Result<bool, ReplicaError> {
        let (log, last) = (self.key("map:log"), self.seq_key());
        let (seq, maxlen) = (seq.to_string(), LOG_ENTRIES.to_string());
        let json = delta.to_json();
        let id: String = self
            .redis
            .script(
                "XADD map:log",
                &self.publish,
                &[&log, &last],
                &[&seq, &self.me, &json, &maxlen],
            )
            .await?;
        Ok(!id.is_empty())
    }

    /// The key holding the last `seq` this incarnation appended.
    fn seq_key(&self) -> String {
        self.key(&format!("map:seq:{}", self.me))
    }

    /// The entries after `cursor` (at most a batch), and whether some were trimmed unread.
    pub async fn read(&self, cursor: &str) -> Result<Read, ReplicaError> {
        let r = self
            .redis
            .read_stream("XRANGE map:log", &self.key("map:log"), cursor, READ_BATCH)
            .await?;
        let last = r.entries.last().map(|(id, _)| id.clone());
        let entries = r
            .entries
            .into_iter()
            .filter_map(|(id, fields)| {
                Some(Entry {
                    from: stream_field(&fields, "from")?.clone(),
                    delta: stream_field(&fields, "delta")?.clone(),
                    id,
                })
            })
            .collect();
        Ok(Read {
            entries,
            gap: r.gap,
            full: r.full,
            last,
        })
    }

    /// The base now, if any.
    pub async fn base(&self) -> Result<Option<Base>, ReplicaError> {
        let (map, cursor, skip): (Option<String>, Option<String>, Option<String>) = self
            .redis
            .run(
                "HMGET map:base",
                redis::cmd("HMGET")
                    .arg(self.key("map:base"))
                    .arg("map")
                    .arg("cursor")
                    .arg("skip"),
            )
            .await?;
        Ok(match (map, cursor) {
            (Some(map), Some(cursor)) => Some(Base {
                map,
                cursor,
                skip: skip.unwrap_or_default(),
            }),
            _ => None,
        })
    }

    /// Writes `map` as the base of `epoch`: it holds the entries up to `cursor` and `delta`,
    /// which is appended to the log in the same script (its id is the base's `skip`).
    /// `found`: set `epoch` first, only if there is none, and take the delta's entry as the
    /// cursor (give a delta, empty or not). Returns `None` when refused (the epoch is not
    /// `epoch`, or, founding, there is one already); else the delta's entry id (`""` without
    /// one).
    pub async fn write_base(
        &self,
        epoch: &str,
        found: bool,
        delta: Option<(u64, &RadioMap)>,
        cursor: &str,
        map: &str,
    ) -> Result<Option<String>, ReplicaError> {
        let (seq, delta) = delta.map_or((0, String::new()), |(s, d)| (s, d.to_json()));
        let (log, base, ep, last) = (
            self.key("map:log"),
            self.key("map:base"),
            self.key("map:epoch"),
            self.seq_key(),
        );
        let (maxlen, seq) = (LOG_ENTRIES.to_string(), seq.to_string());
        self.redis
            .script(
                "write map:base",
                &self.write_base,
                &[&log, &base, &ep, &last],
                &[
                    epoch,
                    if found { "found" } else { "base" },
                    &self.me,
                    &delta,
                    cursor,
                    map,
                    &maxlen,
                    &seq,
                ],
            )
            .await
    }

    /// True if this incarnation is to write the next base now: the base is older than
    /// `every` (by Redis's clock) or the log longer than [`BASE_AT_ENTRIES`], and no other
    /// replica claimed the write within `every`.
    pub async fn claim_base(&self, every: std::time::Duration) -> Result<bool, ReplicaError> {
        let (base, claim, log) = (
            self.key("map:base"),
            self.key("map:base:claim"),
            self.key("map:log"),
        );
        let (every, len) = (every.as_millis().to_string(), BASE_AT_ENTRIES.to_string());
        let n: i64 = self
            .redis
            .script(
                "claim map:base",
                &self.claim_base,
                &[&base, &claim, &log],
                &[&every, &self.me, &len],
            )
            .await?;
        Ok(n == 1)
    }
}

/// What one [`MapSync::round`] did.
#[derive(Debug, Default, Clone, PartialEq, Eq)]
pub struct Round {
    /// Reports this replica published.
    pub published: u64,
    /// Reports merged into this replica's map from Redis: the others' entries, and when it
    /// loaded, the base's reports and the entries after it.
    pub merged: u64,
    /// The base (and the log after it) was loaded in place of the map.
    pub loaded: bool,
    /// This replica wrote the base.
    pub wrote_base: bool,
    /// This replica founded a new epoch (a Redis with no map exchange yet, or restarted
    /// empty).
    pub founded: bool,
    /// Entries refused (another network, not a map), each with why.
    pub refused: Vec<String>,
}

/// A delta taken for the log and not yet acknowledged: sent again as it is (a repeat of an
/// appended seq appends nothing), so no report is published twice, and none is lost when a
/// round is cancelled or fails.
#[derive(Debug)]
struct Unsent {
    seq: u64,
    delta: RadioMap,
    /// The epoch it was first sent in (`None`: with a founding). Sent in another epoch it
    /// could be counted twice (the founder's map may hold it): dropped instead.
    epoch: Option<String>,
    /// When it was first sent: past [`UNSENT_MAX_AGE`] its seq key may have expired in
    /// Redis, so it is dropped and the map loaded again instead.
    since: std::time::Instant,
}

/// How long a delta is sent again before it is given up (half the seq key's life).
const UNSENT_MAX_AGE: std::time::Duration = std::time::Duration::from_secs(12 * 3600);

/// Rounds a replica that has never been in an epoch and holds no map of its own waits before
/// founding one: a replica with the fleet's map should found it, not a fresh pod with none.
const FOUND_WAIT_ROUNDS: u32 = 5;

/// Where a replica is in the exchange.
#[derive(Debug, Default)]
struct Place {
    epoch: Option<String>,
    cursor: String,
    unsent: Option<Unsent>,
    seq: u64,
    /// Rounds waited before founding ([`FOUND_WAIT_ROUNDS`]).
    found_wait: u32,
}

/// A replica's side of the map exchange: the reports it mapped and has not published yet,
/// and where it is in the log. The map itself is the caller's (the xApp's, under its lock).
#[derive(Debug)]
pub struct MapSync {
    log: MapLog,
    /// An empty map of the shape exchanged.
    shape: RadioMap,
    /// The reports mapped here since they were last taken for the log, as they came: kept raw
    /// (a copy) so that mapping pays no second map add; made into a delta by the round.
    pending: std::sync::Mutex<Raw>,
    place: tokio::sync::Mutex<Place>,
    base_every: std::time::Duration,
}

/// Raw reports kept at most before they are folded into a map (~4 MB of 5-cell reports):
/// a replica cut off from Redis for long holds a map's worth, not every report since.
const RAW_FOLD: usize = 65_536;

/// Reports as mapped: positions, and `n_cells` values each (and, past [`RAW_FOLD`], those
/// before them folded into a map).
#[derive(Debug, Default)]
struct Raw {
    positions: Vec<crate::geometry::Position>,
    values: Vec<f64>,
    folded: Option<RadioMap>,
}

impl Raw {
    /// Reports held.
    fn len(&self) -> u64 {
        self.positions.len() as u64 + self.folded.as_ref().map_or(0, RadioMap::reports)
    }

    /// Adds every report to `map`.
    fn add_to(&self, map: &mut RadioMap) {
        if let Some(f) = &self.folded {
            // Same shape: cannot fail.
            let _ = map.merge(f);
        }
        let n = map.n_cells().max(1);
        for (p, v) in self.positions.iter().zip(self.values.chunks_exact(n)) {
            map.add(p, v);
        }
    }
}

fn empty_like(m: &RadioMap) -> RadioMap {
    RadioMap::new(m.config().clone(), m.n_cells(), m.network_hash())
}

fn lock<T>(m: &std::sync::Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

impl MapSync {
    /// The exchange over `log` of a map shaped as `like`; a base is written about every
    /// `base_every` (by the replica that claims it first once it is that old).
    pub fn new(log: MapLog, like: &RadioMap, base_every: std::time::Duration) -> Self {
        MapSync {
            log,
            shape: empty_like(like),
            pending: std::sync::Mutex::new(Raw::default()),
            place: tokio::sync::Mutex::new(Place {
                cursor: "0-0".to_string(),
                ..Place::default()
            }),
            base_every,
        }
    }

    /// The log it uses.
    pub fn log(&self) -> &MapLog {
        &self.log
    }

    /// Maps measurement `m` at `p` into `map` (held under the caller's write lock) and into
    /// what this replica publishes next. True if mapped.
    pub fn add(&self, map: &mut RadioMap, p: &crate::geometry::Position, m: &[f64]) -> bool {
        m.len() == map.n_cells() && self.add_batch(map, std::slice::from_ref(p), m) == 1
    }

    /// [`MapSync::add`] for a batch (`values`: `n_cells` per position), under one lock of
    /// the pending reports. How many were mapped.
    pub fn add_batch(
        &self,
        map: &mut RadioMap,
        positions: &[crate::geometry::Position],
        values: &[f64],
    ) -> u64 {
        let n = map.n_cells().max(1);
        let mut raw = lock(&self.pending);
        let mut added = 0;
        for (p, v) in positions.iter().zip(values.chunks_exact(n)) {
            if map.add(p, v) {
                added += 1;
                raw.positions.push(*p);
                raw.values.extend_from_slice(v);
            }
        }
        if raw.positions.len() >= RAW_FOLD {
            let mut f = raw.folded.take().unwrap_or_else(|| self.shape.clone());
            raw.add_to(&mut f);
            *raw = Raw {
                folded: Some(f),
                ..Raw::default()
            };
        }
        added
    }

    /// True while reports mapped here are not yet published (pending, or sent without an
    /// answer).
    pub async fn has_unpublished(&self) -> bool {
        lock(&self.pending).len() > 0 || self.place.lock().await.unsent.is_some()
    }

    /// The pending reports, taken (`None`: none). Call under a lock of the map where the map
    /// must hold exactly the published reports plus the pending ones (mapping takes its write
    /// lock, so a read lock is enough); make them a delta with [`MapSync::delta`] after.
    fn take_raw(&self) -> Option<Raw> {
        let mut p = lock(&self.pending);
        if p.len() == 0 {
            return None;
        }
        Some(std::mem::take(&mut *p))
    }

    /// The reports `raw` as a map.
    fn delta(&self, raw: &Raw) -> RadioMap {
        let mut d = self.shape.clone();
        raw.add_to(&mut d);
        d
    }

    /// The pending reports, taken, as a delta.
    fn take_pending(&self) -> Option<RadioMap> {
        self.take_raw().map(|r| self.delta(&r))
    }

    /// One round: the epoch checked (a new one founded where Redis has none; the base loaded
    /// where it changed or this replica has not joined yet), what was mapped here published,
    /// the others' entries merged, and the base written when due. Cancel-safe, and on an
    /// error what was not acknowledged is kept for the next round: nothing is lost or
    /// published twice (within one Redis; see [`Unsent`]).
    pub async fn round(&self, map: &std::sync::RwLock<RadioMap>) -> Result<Round, ReplicaError> {
        let mut place = self.place.lock().await;
        let mut out = Round::default();
        if place
            .unsent
            .as_ref()
            .is_some_and(|u| u.since.elapsed() > UNSENT_MAX_AGE)
        {
            // Its seq key may be gone: whether it was appended cannot be told any more.
            place.unsent = None;
            place.epoch = None;
            out.refused.push(
                "reports sent without an answer for 12 h were given up; loading the map again"
                    .into(),
            );
        }
        match self.log.epoch().await? {
            None => {
                // A map worth founding with: this replica was in an epoch (it holds the
                // fleet's map) or holds more than its own new reports (restored from its
                // state_dir). Else others may have one: wait a few rounds first.
                let worth = place.epoch.is_some()
                    || map.read().unwrap_or_else(|p| p.into_inner()).reports()
                        > lock(&self.pending).len();
                if !worth && place.found_wait < FOUND_WAIT_ROUNDS {
                    place.found_wait += 1;
                    return Ok(out);
                }
                // The map this replica founds with holds whatever it sent without an answer,
                // and the founding base's cursor covers any entry that reached the new log.
                place.unsent = None;
                let token = format!("{}/{}", self.log.me(), nonce());
                let (json, raw) = {
                    let m = map.read().unwrap_or_else(|p| p.into_inner());
                    (m.to_json(), self.take_raw().unwrap_or_default())
                };
                place.seq += 1;
                place.unsent = Some(Unsent {
                    seq: place.seq,
                    delta: self.delta(&raw),
                    epoch: None,
                    since: std::time::Instant::now(),
                });
                let r = match &place.unsent {
                    Some(u) => {
                        self.log
                            .write_base(&token, true, Some((u.seq, &u.delta)), "", &json)
                            .await
                    }
                    None => Ok(None),
                };
                match r {
                    Ok(Some(cursor)) => {
                        out.published = place.unsent.take().map_or(0, |u| u.delta.reports());
                        place.epoch = Some(token);
                        place.cursor = cursor;
                        out.founded = true;
                        out.wrote_base = true;
                    }
                    // Refused (another replica founded it first: loaded next round) or
                    // unanswered: the delta is sent again as it is.
                    other => return other.map(|_| out),
                }
            }
            Some(e) if place.epoch.as_deref() == Some(e.as_str()) => {}
            Some(e) => {
                // Joining (or the epoch changed): publish what was mapped here first (the
                // load takes this incarnation's entries too), then load.
                out.published += self
                    .send_unsent(&mut place, Some(&e), &mut out.refused)
                    .await?;
                self.stage_pending(&mut place, Some(&e));
                out.published += self
                    .send_unsent(&mut place, Some(&e), &mut out.refused)
                    .await?;
                self.load(map, &mut place, &mut out).await?;
                place.epoch = Some(e);
                place.found_wait = 0;
                out.loaded = true;
            }
        }
        let epoch = place.epoch.clone();
        // What was mapped here since the last round.
        out.published += self
            .send_unsent(&mut place, epoch.as_deref(), &mut out.refused)
            .await?;
        self.stage_pending(&mut place, epoch.as_deref());
        out.published += self
            .send_unsent(&mut place, epoch.as_deref(), &mut out.refused)
            .await?;
        // The others'.
        loop {
            let read = self.log.read(&place.cursor).await?;
            if read.gap {
                tracing::warn!(
                    "radio map entries were trimmed before this replica read them; loading the \
                     base again"
                );
                self.load(map, &mut place, &mut out).await?;
                out.loaded = true;
                break;
            }
            let me = self.log.me().to_string();
            let others: Vec<&Entry> = read.entries.iter().filter(|e| e.from != me).collect();
            if !others.is_empty() {
                let mut m = map.write().unwrap_or_else(|p| p.into_inner());
                out.merged += merge_entries(&mut m, others, &mut out.refused);
            }
            if let Some(last) = read.last {
                place.cursor = last;
            }
            if !read.full {
                break;
            }
        }
        // The base, when due and claimed by this replica.
        if let Some(epoch) = epoch
            && self.log.claim_base(self.base_every).await?
        {
            // A copy taken under the lock (a memory copy, far shorter than serialising, so
            // reports wait to be mapped only that long) and serialised off the runtime.
            let (snapshot, raw) = {
                let m = map.read().unwrap_or_else(|p| p.into_inner());
                (m.clone(), self.take_raw())
            };
            let cursor = place.cursor.clone();
            if let Some(raw) = raw {
                place.seq += 1;
                place.unsent = Some(Unsent {
                    seq: place.seq,
                    delta: self.delta(&raw),
                    epoch: Some(epoch.clone()),
                    since: std::time::Instant::now(),
                });
            }
            let json = tokio::task::spawn_blocking(move || snapshot.to_json())
                .await
                .map_err(|e| ReplicaError::Redis {
                    op: "write map:base",
                    detail: format!("serialising the map: {e}"),
                })?;
            let r = self
                .log
                .write_base(
                    &epoch,
                    false,
                    place.unsent.as_ref().map(|u| (u.seq, &u.delta)),
                    &cursor,
                    &json,
                )
                .await?;
            if r.is_some() {
                out.published += place.unsent.take().map_or(0, |u| u.delta.reports());
                out.wrote_base = true;
            }
        }
        Ok(out)
    }

    /// Moves the pending reports into `unsent` (which must be empty), to send in `epoch`.
    fn stage_pending(&self, place: &mut Place, epoch: Option<&str>) {
        if place.unsent.is_some() {
            return;
        }
        if let Some(d) = self.take_pending() {
            place.seq += 1;
            place.unsent = Some(Unsent {
                seq: place.seq,
                delta: d,
                epoch: epoch.map(str::to_string),
                since: std::time::Instant::now(),
            });
        }
    }

    /// Sends the unacknowledged delta, if any, in `epoch` (the epoch Redis has now); the
    /// reports it carried (0 if none, or if an earlier try had appended it). A delta first
    /// sent in another epoch is dropped instead, noted in `refused`.
    async fn send_unsent(
        &self,
        place: &mut Place,
        epoch: Option<&str>,
        refused: &mut Vec<String>,
    ) -> Result<u64, ReplicaError> {
        let Some(u) = &place.unsent else {
            return Ok(0);
        };
        if u.epoch.is_some() && u.epoch.as_deref() != epoch {
            let n = u.delta.reports();
            place.unsent = None;
            refused.push(format!(
                "{n} reports sent without an answer before Redis lost the map exchange were \
                 dropped (they may be in the founder's map; never counted twice)"
            ));
            return Ok(0);
        }
        // Kept in place during the round trip: a cancelled round sends it again.
        let appended = self.log.publish(u.seq, &u.delta).await?;
        let n = place.unsent.take().map_or(0, |u| u.delta.reports());
        Ok(if appended { n } else { 0 })
    }

    /// Replaces the map by the base, the entries after it (this incarnation's own too: they
    /// are published reports) and the reports not yet published.
    async fn load(
        &self,
        map: &std::sync::RwLock<RadioMap>,
        place: &mut Place,
        out: &mut Round,
    ) -> Result<(), ReplicaError> {
        let like = self.shape.clone();
        let mut attempt = 0;
        let mut merged;
        let (mut fresh, cursor) = loop {
            attempt += 1;
            let (mut fresh, mut cursor, skip) = match self.log.base().await? {
                Some(b) => match RadioMap::from_json(&b.map, Some(like.network_hash())) {
                    Ok(m)
                        if m.n_cells() == like.n_cells()
                            && m.config().square_m == like.config().square_m
                            && m.config().band_m == like.config().band_m =>
                    {
                        (m, b.cursor, b.skip)
                    }
                    Ok(m) => {
                        out.refused.push(format!(
                            "the base is a map of {} cells in {} m squares and {} m bands, \
                             this one of {} in {} m and {} m",
                            m.n_cells(),
                            m.config().square_m,
                            m.config().band_m,
                            like.n_cells(),
                            like.config().square_m,
                            like.config().band_m
                        ));
                        (like.clone(), "0-0".to_string(), String::new())
                    }
                    Err(e) => {
                        out.refused.push(format!("the base: {e}"));
                        (like.clone(), "0-0".to_string(), String::new())
                    }
                },
                None => (like.clone(), "0-0".to_string(), String::new()),
            };
            let mut gap = false;
            merged = fresh.reports();
            loop {
                let read = self.log.read(&cursor).await?;
                gap |= read.gap;
                let entries: Vec<&Entry> = read.entries.iter().filter(|e| e.id != skip).collect();
                merged += merge_entries(&mut fresh, entries, &mut out.refused);
                if let Some(last) = read.last {
                    cursor = last;
                }
                if !read.full {
                    break;
                }
            }
            if !gap {
                break (fresh, cursor);
            }
            if attempt >= LOAD_ATTEMPTS {
                // The log lost entries after the base (trimmed by `LOG_ENTRIES` before a base
                // covered them: bases failing, or more entries a base period than the cap).
                // Go on without them rather than never loading.
                out.refused.push(format!(
                    "the log was trimmed past the base {attempt} times running: the reports of \
                     the entries trimmed are missing from this replica's map"
                ));
                break (fresh, cursor);
            }
            // A newer base trimmed the log while this one was read: read the newer one.
        };
        out.merged += merged;
        // Every caller has sent what was unacknowledged first (a delta whose answer was lost
        // may be in the log or not: only sending it again with its seq settles which).
        debug_assert!(place.unsent.is_none());
        let mut m = map.write().unwrap_or_else(|p| p.into_inner());
        lock(&self.pending).add_to(&mut fresh);
        *m = fresh;
        place.cursor = cursor;
        Ok(())
    }
}

/// Merges the entries' deltas into `map`; the reports merged. Entries that are not maps of
/// this network are left out, each noted in `refused`.
fn merge_entries(map: &mut RadioMap, entries: Vec<&Entry>, refused: &mut Vec<String>) -> u64 {
    let mut n = 0;
    for e in entries {
        match RadioMap::from_json(&e.delta, Some(map.network_hash()))
            .and_then(|d| map.merge(&d).map(|()| d.reports()))
        {
            Ok(r) => n += r,
            Err(err) => refused.push(format!("entry {} from {}: {err}", e.id, e.from)),
        }
    }
    n
}

/// A random token (std's per-process random hash keys), hex.
pub fn nonce() -> String {
    use std::hash::BuildHasher;
    let t = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    format!(
        "{:016x}",
        std::collections::hash_map::RandomState::new().hash_one(t)
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Position;
    use crate::radio::map::MapConfig;

    #[test]
    fn pending_reports_folded_past_the_raw_cap_make_the_same_delta() {
        let redis = Arc::new(
            Redis::open("redis://127.0.0.1:1/", std::time::Duration::from_secs(1)).expect("a URL"),
        );
        let mut map = RadioMap::new(MapConfig::default(), 2, "net");
        let sync = MapSync::new(
            MapLog::new(redis, "ns", "me/1"),
            &map,
            std::time::Duration::from_secs(30),
        );
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        let n = RAW_FOLD + RAW_FOLD / 2;
        for _ in 0..n {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let p = Position::new((x % 50) as f64, ((x >> 8) % 7) as f64, 30.0);
            let m = [
                ((x >> 16) % 4000) as f64 / 50.0 - 40.0,
                -(((x >> 32) % 30) as f64),
            ];
            assert!(sync.add(&mut map, &p, &m));
        }
        assert!(lock(&sync.pending).folded.is_some(), "folded once");
        assert_eq!(lock(&sync.pending).len(), n as u64);
        let delta = sync.take_pending().expect("pending");
        assert_eq!(delta.to_json(), map.to_json(), "bit for bit");
        assert!(sync.take_pending().is_none());
    }
}
