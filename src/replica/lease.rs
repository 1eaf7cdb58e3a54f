//! A named lease held by one replica at a time.
//!
//! Taken with `SET key me NX PX ttl`, renewed by a script that extends the key's expiry only if
//! it still names this replica, given back by one that deletes it only then. The holder keeps
//! its own deadline: the instant it **sent** the command that took or renewed the lease, plus
//! `ttl - margin`. Redis starts the key's `ttl` when the command **arrives**, later, so the
//! holder stops believing in its lease (`Lease::valid`) at least `margin` before Redis can
//! give it to another replica, whatever happens to the network in between (a partition, a
//! Redis restart, a slow answer): no two replicas hold one lease at once as long as their
//! clocks and Redis's advance at the same rate to within `margin` over one `ttl`, **and Redis
//! keeps every key for its whole `ttl`**. A Redis restarted without its data loses keys early;
//! [`crate::replica::share`] covers that by taking no lease from a Redis up for less than `ttl`
//! (by then every lease taken from the Redis before it has lapsed by its holder's clock). A
//! failover to a replica that missed the last writes is not covered: run one Redis (O-RAN SC's
//! dbaas is one), or one whose replicas acknowledge writes before they are answered.
//!
//! A lease given back ([`Leases::release_all`], [`Leases::give_back`]) is first marked revoked
//! (every [`crate::replica::share::HeldNodes`] snapshot sees that at once), then deleted from
//! Redis once every task acting on it has let it go ([`Followers`]: for a node, its last session
//! records written), and no sooner than `margin` after the mark. The wait ends at the lease's
//! own deadline by this replica's clock: past it this replica no longer counts on the lease,
//! and Redis lets it go `margin` later anyway.

use std::collections::{BTreeMap, BTreeSet};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use redis::Script;
use tokio::sync::watch;

use super::ReplicaError;
use super::redis::{Redis, sdl_key};

/// How long a lease lasts and how early its holder stops.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LeaseConfig {
    /// The key's expiry in Redis.
    pub ttl: Duration,
    /// How much earlier than Redis the holder gives up (clock rate differences, the time a
    /// decision already started takes to finish).
    pub margin: Duration,
}

impl Default for LeaseConfig {
    fn default() -> Self {
        LeaseConfig {
            ttl: Duration::from_secs(3),
            margin: Duration::from_millis(500),
        }
    }
}

/// A lease this replica holds, until [`Lease::valid`] says otherwise.
#[derive(Debug)]
pub struct Lease {
    name: String,
    valid_until: Instant,
    /// Set when it is given back: shared with every snapshot that names it.
    revoked: Arc<AtomicBool>,
}

impl Lease {
    /// Its name (e.g. `node:<id>`).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// True while the holder may act on it: until `ttl - margin` after the last take or
    /// renewal was sent.
    pub fn valid(&self) -> bool {
        !self.revoked() && Instant::now() < self.valid_until
    }

    /// True once it has been given back.
    pub fn revoked(&self) -> bool {
        self.revoked.load(Ordering::Acquire)
    }

    /// The flag [`Lease::revoked`] reads, for snapshots of the leases held.
    pub fn revocation(&self) -> Arc<AtomicBool> {
        self.revoked.clone()
    }

    /// The instant [`Lease::valid`] turns false (unless renewed before).
    pub fn valid_until(&self) -> Instant {
        self.valid_until
    }

    /// Time left before [`Lease::valid`] turns false.
    pub fn remaining(&self) -> Duration {
        self.valid_until.saturating_duration_since(Instant::now())
    }
}

/// The tasks acting on leases of this replica, by lease name: a lease given back is deleted
/// once none of them acts on it any more (each drops its [`Following`] when done).
#[derive(Debug, Clone)]
pub struct Followers {
    by_lease: Arc<watch::Sender<BTreeMap<String, usize>>>,
    /// Leases given back that reached their deadline with a follower still acting on them.
    late: Arc<std::sync::atomic::AtomicU64>,
}

impl Default for Followers {
    fn default() -> Self {
        Followers {
            by_lease: Arc::new(watch::channel(BTreeMap::new()).0),
            late: Arc::default(),
        }
    }
}

impl Followers {
    /// Notes a task acting on lease `name` until the returned guard is dropped.
    pub fn follow(&self, name: &str) -> Following {
        self.by_lease
            .send_modify(|m| *m.entry(name.to_string()).or_default() += 1);
        Following {
            of: self.clone(),
            name: name.to_string(),
        }
    }

    /// How many tasks act on lease `name` now.
    pub fn count(&self, name: &str) -> usize {
        self.by_lease.borrow().get(name).copied().unwrap_or(0)
    }

    /// How many leases given back reached their deadline with a task still acting on them
    /// (its node's last records may have been fenced off).
    pub fn late(&self) -> u64 {
        self.late.load(Ordering::Relaxed)
    }

    /// Waits until no task acts on lease `name`, or until `until`: true if none does.
    async fn none_on(&self, name: &str, until: Instant) -> bool {
        let mut rx = self.by_lease.subscribe();
        let free = rx.wait_for(|m| !m.contains_key(name));
        matches!(
            tokio::time::timeout_at(tokio::time::Instant::from_std(until), free).await,
            Ok(Ok(_))
        )
    }
}

/// A task acting on a lease ([`Followers::follow`]); dropped when it has let the lease go.
#[derive(Debug)]
pub struct Following {
    of: Followers,
    name: String,
}

impl Drop for Following {
    fn drop(&mut self) {
        self.of.by_lease.send_modify(|m| {
            if let Some(n) = m.get_mut(&self.name) {
                *n = n.saturating_sub(1);
                if *n == 0 {
                    m.remove(&self.name);
                }
            }
        });
    }
}

/// A lease given back whose deletion is under way, until dropped.
#[derive(Debug)]
struct Pending {
    of: Arc<watch::Sender<BTreeSet<String>>>,
    name: String,
}

impl Drop for Pending {
    fn drop(&mut self) {
        self.of.send_modify(|p| {
            p.remove(&self.name);
        });
    }
}

/// Extends `KEYS[1]`'s expiry to `ARGV[2]` ms if it holds `ARGV[1]`: 1 if so, else 0.
const RENEW: &str = "if redis.call('get', KEYS[1]) == ARGV[1] then \
                     return redis.call('pexpire', KEYS[1], ARGV[2]) else return 0 end";
/// Deletes `KEYS[1]` if it holds `ARGV[1]`: 1 if so, else 0.
const RELEASE: &str = "if redis.call('get', KEYS[1]) == ARGV[1] then \
                       return redis.call('del', KEYS[1]) else return 0 end";

/// One replica's leases in one namespace.
#[derive(Debug, Clone)]
pub struct Leases {
    redis: Arc<Redis>,
    namespace: String,
    me: String,
    cfg: LeaseConfig,
    renew: Arc<Script>,
    release: Arc<Script>,
    /// Told each time leases are marked revoked, before they are deleted.
    revoked: Arc<tokio::sync::Notify>,
    /// The tasks acting on the leases: a lease given back is deleted once they have let go.
    followers: Followers,
    /// The leases given back and not yet deleted.
    pending: Arc<watch::Sender<BTreeSet<String>>>,
}

impl Leases {
    /// Leases of the replica `me` in `namespace` (SDL's namespace: the xApp's name).
    pub fn new(redis: Arc<Redis>, namespace: &str, me: &str, cfg: LeaseConfig) -> Self {
        Leases {
            redis,
            namespace: namespace.to_string(),
            me: me.to_string(),
            cfg,
            renew: Arc::new(Script::new(RENEW)),
            release: Arc::new(Script::new(RELEASE)),
            revoked: Arc::new(tokio::sync::Notify::new()),
            followers: Followers::default(),
            pending: Arc::new(watch::channel(BTreeSet::new()).0),
        }
    }

    /// These leases, with `followers` as the tasks acting on them (shared with whoever starts
    /// those tasks).
    pub fn with_followers(mut self, followers: Followers) -> Self {
        self.followers = followers;
        self
    }

    /// The tasks acting on the leases.
    pub fn followers(&self) -> &Followers {
        &self.followers
    }

    /// Told each time leases given back are marked revoked, before they are deleted: whoever
    /// acts on the leases held can let those nodes go while Redis still names this replica (a
    /// node's last session records are fenced by its lease).
    pub fn revocations(&self) -> Arc<tokio::sync::Notify> {
        self.revoked.clone()
    }

    /// This replica's id.
    pub fn me(&self) -> &str {
        &self.me
    }

    /// The configuration.
    pub fn config(&self) -> LeaseConfig {
        self.cfg
    }

    /// The Redis it uses.
    pub fn redis(&self) -> &Arc<Redis> {
        &self.redis
    }

    /// The namespace.
    pub fn namespace(&self) -> &str {
        &self.namespace
    }

    /// The Redis key of lease `name`: `{namespace},lease:<name>`.
    pub fn key(&self, name: &str) -> String {
        sdl_key(&self.namespace, &format!("lease:{name}"))
    }

    fn ttl_ms(&self) -> String {
        self.cfg.ttl.as_millis().to_string()
    }

    fn until(&self, sent: Instant) -> Instant {
        sent + self.cfg.ttl.saturating_sub(self.cfg.margin)
    }

    /// Takes lease `name` if no replica holds it (nor is this one still giving it back).
    pub async fn acquire(&self, name: &str) -> Result<Option<Lease>, ReplicaError> {
        if self.pending.borrow().contains(name) {
            return Ok(None);
        }
        let sent = Instant::now();
        let ok: Option<String> = self
            .redis
            .run(
                "SET NX PX",
                redis::cmd("SET")
                    .arg(self.key(name))
                    .arg(&self.me)
                    .arg("NX")
                    .arg("PX")
                    .arg(self.ttl_ms()),
            )
            .await?;
        Ok(ok.map(|_| Lease {
            name: name.to_string(),
            valid_until: self.until(sent),
            revoked: Arc::new(AtomicBool::new(false)),
        }))
    }

    /// Extends `lease` if Redis still names this replica: true if so. False, or an error, leaves
    /// its deadline where it was (it lapses by itself).
    pub async fn renew(&self, lease: &mut Lease) -> Result<bool, ReplicaError> {
        if !lease.valid() {
            // Redis may already have given it to another replica.
            return Ok(false);
        }
        let sent = Instant::now();
        let key = self.key(&lease.name);
        let ttl = self.ttl_ms();
        let n: i64 = self
            .redis
            .script("renew lease", &self.renew, &[&key], &[&self.me, &ttl])
            .await?;
        if n == 1 {
            lease.valid_until = self.until(sent);
        }
        Ok(n == 1)
    }

    /// Gives `lease` back: [`Leases::release_all`] of one.
    pub async fn release(&self, lease: Lease) -> Result<bool, ReplicaError> {
        Ok(self.release_all(vec![lease]).await? == 1)
    }

    /// Gives `leases` back: each marked revoked at once, then deleted from Redis where Redis
    /// still names this replica once its [`Followers`] have let it go (no sooner than `margin`
    /// after the mark, no later than its own deadline), each on its own; another replica may
    /// take them from then on, not after `ttl`. Returns how many were deleted.
    pub async fn release_all(&self, leases: Vec<Lease>) -> Result<usize, ReplicaError> {
        if leases.is_empty() {
            return Ok(0);
        }
        let pending = self.revoke(&leases);
        let mut each = tokio::task::JoinSet::new();
        for (l, p) in leases.into_iter().zip(pending) {
            let me = self.clone();
            each.spawn(async move { me.finish(l, p).await });
        }
        let (mut deleted, mut first_error) = (0, None);
        while let Some(r) = each.join_next().await {
            match r {
                Ok(Ok(true)) => deleted += 1,
                Ok(Ok(false)) => {}
                Ok(Err(e)) => {
                    first_error.get_or_insert(e);
                }
                Err(e) => tracing::warn!("a lease's give-back task failed: {e}"),
            }
        }
        match first_error {
            Some(e) if deleted == 0 => Err(e),
            _ => Ok(deleted),
        }
    }

    /// [`Leases::release_all`] without waiting: the leases are marked revoked now, and each is
    /// deleted by a task of its own (the caller goes on renewing the others meanwhile). Until
    /// it is, [`Leases::acquire`] does not take its name again (the deletion would remove the
    /// new key, which names this replica too); [`Leases::given_back`] waits for them all.
    pub fn give_back(&self, leases: Vec<Lease>) {
        if leases.is_empty() {
            return;
        }
        let pending = self.revoke(&leases);
        for (l, p) in leases.into_iter().zip(pending) {
            let me = self.clone();
            tokio::spawn(async move {
                let name = l.name.clone();
                if let Err(e) = me.finish(l, p).await {
                    tracing::debug!(lease = %name, "given back, not deleted (it expires by itself): {e}");
                }
            });
        }
    }

    /// Waits until every lease given back has been deleted (or found not this replica's).
    pub async fn given_back(&self) {
        let mut rx = self.pending.subscribe();
        let _ = rx.wait_for(BTreeSet::is_empty).await;
    }

    /// Marks `leases` revoked and their deletion pending (until each guard returned is
    /// dropped, by its deletion task: also if that task is aborted), and tells
    /// [`Leases::revocations`].
    fn revoke(&self, leases: &[Lease]) -> Vec<Pending> {
        self.pending
            .send_modify(|p| p.extend(leases.iter().map(|l| l.name.clone())));
        for l in leases {
            l.revoked.store(true, Ordering::Release);
        }
        self.revoked.notify_one();
        leases
            .iter()
            .map(|l| Pending {
                of: self.pending.clone(),
                name: l.name.clone(),
            })
            .collect()
    }

    /// Waits `margin`, then until no follower acts on `lease` or its deadline, deletes it
    /// where Redis still names this replica, and ends its pending deletion: true if deleted.
    async fn finish(&self, lease: Lease, pending: Pending) -> Result<bool, ReplicaError> {
        tokio::time::sleep(self.cfg.margin).await;
        if !self.followers.none_on(&lease.name, lease.valid_until).await {
            self.followers.late.fetch_add(1, Ordering::Relaxed);
            tracing::warn!(
                lease = %lease.name,
                "a lease given back reached its deadline before its node was let go: the \
                 node's last session records may be fenced off (the next holder then starts \
                 from the records before)"
            );
        }
        let key = self.key(&lease.name);
        let r = self
            .redis
            .script::<i64>("release lease", &self.release, &[&key], &[&self.me])
            .await;
        drop(pending);
        Ok(r? == 1)
    }

    /// The replica Redis names as the holder of `name`, if any.
    pub async fn holder(&self, name: &str) -> Result<Option<String>, ReplicaError> {
        self.redis
            .run("GET", redis::cmd("GET").arg(self.key(name)))
            .await
    }
}
