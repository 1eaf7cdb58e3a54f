//! The UAV sessions by UE id: sharded so that the streams of different nodes, each locking the
//! sessions of its own UEs one at a time, rarely wait for each other; with the accounting of
//! what they hold (sessions against `max_sessions`, plan memory against
//! `max_session_memory_bytes`), counted as sessions come and go rather than recounted per post.

use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Mutex, MutexGuard};

use crate::e2::{CellTable, UeId};
use crate::xapp::metrics::Metrics;
use crate::xapp::sessions::{SessionView, UavSession};

/// Shards of the session map: enough that five to a few dozen node streams rarely meet.
const SESSION_SHARDS: usize = 64;

/// Locks `m`. A panic while holding a lock is a bug; the data (counters, sessions) stays
/// usable, so a poisoned lock is taken over.
pub(crate) fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

/// A UE id from E2 as the session key A1 plans use (its decimal form), without allocating.
#[derive(Clone, Copy)]
pub struct UeKey {
    buf: [u8; 20],
    start: u8,
}

impl UeKey {
    /// The key of `ue`.
    pub fn new(mut ue: UeId) -> Self {
        let mut buf = [0u8; 20];
        let mut i = buf.len();
        loop {
            i -= 1;
            buf[i] = b'0' + (ue % 10) as u8;
            ue /= 10;
            if ue == 0 {
                break;
            }
        }
        UeKey {
            buf,
            start: i as u8,
        }
    }

    /// The key.
    pub fn as_str(&self) -> &str {
        std::str::from_utf8(&self.buf[self.start as usize..])
            .expect("only ASCII digits are written")
    }
}

/// One shard's sessions by UE key. Each report looks its UE up, so the key is held inline in
/// the table (up to 24 bytes, `CompactString`: a heap key cost a cache miss per report at
/// 10,000 UAVs, 4.9 % of the xApp's CPU in `memcmp`) and hashed by hashbrown's default
/// hasher (foldhash, seeded per process) in place of std's SipHash (2.8 %); docs/benchmarks.md,
/// "E2 at line rate".
pub(crate) type Shard = hashbrown::HashMap<compact_str::CompactString, UavSession>;

/// The sessions, and what they hold.
pub struct SessionStore {
    shards: Box<[Mutex<Shard>]>,
    /// Sessions held (bounded by `max_sessions`).
    held: AtomicUsize,
    /// Of them, sessions without a plan (`unplanned_ues = "a3"`; bounded by
    /// `max_unplanned_sessions`).
    unplanned: AtomicUsize,
    /// Memory the held plans take, bytes (bounded by `max_session_memory_bytes`).
    plan_bytes: AtomicU64,
}

impl Default for SessionStore {
    fn default() -> Self {
        SessionStore {
            shards: (0..SESSION_SHARDS)
                .map(|_| Mutex::new(Shard::default()))
                .collect(),
            held: AtomicUsize::new(0),
            unplanned: AtomicUsize::new(0),
            plan_bytes: AtomicU64::new(0),
        }
    }
}

impl SessionStore {
    /// The locked shard holding `ue` (FNV-1a of the id).
    pub(crate) fn shard(&self, ue: &str) -> MutexGuard<'_, Shard> {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for b in ue.bytes() {
            h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
        }
        lock(&self.shards[(h % self.shards.len() as u64) as usize])
    }

    /// Every shard, locked one after the other.
    pub(crate) fn each(&self) -> impl Iterator<Item = MutexGuard<'_, Shard>> {
        self.shards.iter().map(lock)
    }

    /// Runs `f` on `ue`'s session, if there is one, under its shard's lock.
    pub fn with_session<T>(&self, ue: &str, f: impl FnOnce(&mut UavSession) -> T) -> Option<T> {
        self.shard(ue).get_mut(ue).map(f)
    }

    /// Sessions held.
    pub fn held(&self) -> usize {
        self.held.load(Ordering::Acquire)
    }

    /// Memory the held plans take, bytes.
    pub fn plan_bytes(&self) -> u64 {
        self.plan_bytes.load(Ordering::Relaxed)
    }

    /// Reserves `need` bytes of plan memory of `cap`, counting `freed` bytes (of the plans
    /// they replace) as released; the bytes held before when refused.
    pub(crate) fn reserve_plan_bytes(&self, need: u64, freed: u64, cap: u64) -> Result<(), u64> {
        let held = self.plan_bytes.fetch_add(need, Ordering::AcqRel);
        if held.saturating_add(need).saturating_sub(freed) > cap {
            self.plan_bytes.fetch_sub(need, Ordering::AcqRel);
            return Err(held);
        }
        Ok(())
    }

    /// Returns `bytes` of plan memory.
    pub(crate) fn release_plan_bytes(&self, bytes: u64) {
        self.plan_bytes.fetch_sub(bytes, Ordering::AcqRel);
    }

    /// Sessions without a plan held.
    pub fn unplanned(&self) -> usize {
        self.unplanned.load(Ordering::Acquire)
    }

    /// Counts one more session without a plan if `max` (all sessions) and `max_unplanned`
    /// leave room.
    pub(crate) fn try_add_unplanned(&self, max: usize, max_unplanned: usize) -> bool {
        let unplanned = self.unplanned.fetch_add(1, Ordering::AcqRel);
        let held = self.held.fetch_add(1, Ordering::AcqRel);
        if held >= max || unplanned >= max_unplanned {
            self.forget_unplanned_count();
            return false;
        }
        true
    }

    /// Takes back a count of [`SessionStore::try_add_unplanned`] whose session was not made.
    pub(crate) fn forget_unplanned_count(&self) {
        self.held.fetch_sub(1, Ordering::AcqRel);
        self.unplanned.fetch_sub(1, Ordering::AcqRel);
    }

    /// A session without a plan was given one.
    pub(crate) fn planned(&self) {
        self.unplanned.fetch_sub(1, Ordering::AcqRel);
    }

    /// Counts one more session, already checked against the limit.
    pub(crate) fn add_session(&self) {
        self.held.fetch_add(1, Ordering::AcqRel);
    }

    /// Accounts for `s` leaving the store.
    fn forget(&self, s: &UavSession, m: &Metrics) {
        self.held.fetch_sub(1, Ordering::AcqRel);
        self.release_plan_bytes(s.plan_bytes);
        if s.plan.is_some() {
            m.flight_plans.dec();
        } else {
            self.unplanned.fetch_sub(1, Ordering::AcqRel);
        }
        if s.cmd.serving().is_some() {
            m.active_uavs.dec();
        }
        m.session_memory_bytes.set(self.plan_bytes() as i64);
    }

    /// Removes `ue`'s session; whether there was one.
    pub(crate) fn remove(&self, ue: &str, m: &Metrics) -> bool {
        let removed = self.shard(ue).remove(ue);
        if let Some(s) = &removed {
            self.forget(s, m);
        }
        removed.is_some()
    }

    /// Removes every session `hit` selects; their UE ids.
    pub(crate) fn remove_where(
        &self,
        hit: impl Fn(&UavSession) -> bool,
        m: &Metrics,
    ) -> Vec<String> {
        let mut removed = Vec::new();
        for mut shard in self.each() {
            shard.retain(|ue, s| {
                let h = hit(s);
                if h {
                    self.forget(s, m);
                    removed.push(ue.to_string());
                }
                !h
            });
        }
        removed
    }

    /// Sessions with a UE on a cell.
    pub(crate) fn active(&self) -> usize {
        self.each()
            .map(|sh| sh.values().filter(|s| s.cmd.serving().is_some()).count())
            .sum()
    }

    /// The views of the sessions from `offset` in UE id order, at most `limit`, and how many
    /// sessions there are: the ids are sorted, only the page's views built. A session removed
    /// between the two steps is left out of the page.
    pub fn page(
        &self,
        offset: usize,
        limit: usize,
        cells: &CellTable,
    ) -> (usize, Vec<SessionView>) {
        let mut ids: Vec<String> = Vec::new();
        for shard in self.each() {
            ids.extend(shard.keys().map(|k| k.to_string()));
        }
        let total = ids.len();
        ids.sort_unstable();
        let views = ids
            .iter()
            .skip(offset)
            .take(limit)
            .filter_map(|ue| self.with_session(ue, |s| s.view(false, cells)))
            .collect();
        (total, views)
    }

    /// JSON views of every session, sorted by UE id.
    pub fn views(&self, cells: &CellTable) -> Vec<SessionView> {
        let mut v: Vec<_> = Vec::new();
        for shard in self.each() {
            v.extend(shard.values().map(|s| s.view(false, cells)));
        }
        v.sort_by(|a, b| a.ue_id.cmp(&b.ue_id));
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ue_keys_are_the_decimal_form() {
        for ue in [0u64, 7, 42, 1 << 40, u64::MAX] {
            assert_eq!(UeKey::new(ue).as_str(), ue.to_string());
        }
    }

    #[test]
    fn plan_memory_is_reserved_all_or_nothing() {
        let s = SessionStore::default();
        s.reserve_plan_bytes(60, 0, 100).unwrap();
        assert_eq!(s.reserve_plan_bytes(50, 0, 100), Err(60));
        assert_eq!(s.plan_bytes(), 60);
        // Replacing a 20-byte plan frees it.
        s.reserve_plan_bytes(50, 20, 100).unwrap();
        assert!(s.try_add_unplanned(1, 10));
        assert!(!s.try_add_unplanned(1, 10));
        assert_eq!(s.held(), 1);
    }

    #[test]
    fn a_page_is_the_sessions_from_its_offset_in_ue_id_order() {
        let sh = crate::xapp::Shared::new(
            crate::xapp::XappConfig {
                policy: "a3".into(),
                ..Default::default()
            },
            crate::scenario::Scenario::default_scenario(),
            None,
        )
        .unwrap();
        let plans = (0..30)
            .map(|u| crate::wire::plan::test_plan(&format!("u{u:02}")))
            .collect();
        sh.store_plans(plans).unwrap();
        let (total, page) = sh.session_page(10, 5);
        assert_eq!(total, 30);
        let ids: Vec<_> = page.iter().map(|v| v.ue_id.as_str()).collect();
        assert_eq!(ids, ["u10", "u11", "u12", "u13", "u14"]);
        assert_eq!(sh.session_page(28, 5).1.len(), 2);
        assert!(sh.session_page(40, 5).1.is_empty());
    }
}
