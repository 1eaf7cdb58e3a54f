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
//! records written and its subscription ended), and no sooner than `margin` after the mark. The
//! wait ends at the lease's own deadline by this replica's clock: past it the lease fences
//! nothing, and Redis lets it go `margin` later anyway.

use std::collections::BTreeMap;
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
pub struct Followers(Arc<watch::Sender<BTreeMap<String, usize>>>);

impl Default for Followers {
    fn default() -> Self {
        Followers(Arc::new(watch::channel(BTreeMap::new()).0))
    }
}

impl Followers {
    /// Notes a task acting on lease `name` until the returned guard is dropped.
    pub fn follow(&self, name: &str) -> Following {
        self.0
            .send_modify(|m| *m.entry(name.to_string()).or_default() += 1);
        Following {
            of: self.clone(),
            name: name.to_string(),
        }
    }

    /// How many tasks act on lease `name` now.
    pub fn count(&self, name: &str) -> usize {
        self.0.borrow().get(name).copied().unwrap_or(0)
    }

    /// Waits until no task acts on any of `names`, or until `until`: true if none does.
    async fn none_of(&self, names: &[&str], until: Instant) -> bool {
        let mut rx = self.0.subscribe();
        let free = rx.wait_for(|m| names.iter().all(|n| !m.contains_key(*n)));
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
        self.of.0.send_modify(|m| {
            if let Some(n) = m.get_mut(&self.name) {
                *n = n.saturating_sub(1);
                if *n == 0 {
                    m.remove(&self.name);
                }
            }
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

    /// Takes lease `name` if no replica holds it.
    pub async fn acquire(&self, name: &str) -> Result<Option<Lease>, ReplicaError> {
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
    /// after the mark, no later than its own deadline); another replica may take them from
    /// then on, not after `ttl`. Returns how many were deleted.
    pub async fn release_all(&self, leases: Vec<Lease>) -> Result<usize, ReplicaError> {
        if leases.is_empty() {
            return Ok(0);
        }
        self.revoke(&leases);
        self.settle(&leases).await;
        self.delete(leases).await
    }

    /// [`Leases::release_all`] without waiting: the leases are marked revoked now, and deleted
    /// by a task of their own (the caller goes on renewing the others meanwhile).
    pub fn give_back(&self, leases: Vec<Lease>) {
        if leases.is_empty() {
            return;
        }
        self.revoke(&leases);
        let me = self.clone();
        tokio::spawn(async move {
            me.settle(&leases).await;
            if let Err(e) = me.delete(leases).await {
                tracing::debug!("leases given back, not deleted (they expire by themselves): {e}");
            }
        });
    }

    fn revoke(&self, leases: &[Lease]) {
        for l in leases {
            l.revoked.store(true, Ordering::Release);
        }
        self.revoked.notify_one();
    }

    /// Waits `margin`, then until no follower acts on `leases`, or their deadline.
    async fn settle(&self, leases: &[Lease]) {
        tokio::time::sleep(self.cfg.margin).await;
        let names: Vec<&str> = leases.iter().map(|l| l.name.as_str()).collect();
        let Some(until) = leases.iter().map(|l| l.valid_until).min() else {
            return;
        };
        if !self.followers.none_of(&names, until).await {
            tracing::warn!(
                leases = ?names,
                "a lease given back reached its deadline before its node was let go: the \
                 node's last session records may be fenced off (the next holder then starts \
                 from the records before)"
            );
        }
    }

    /// Deletes `leases` where Redis still names this replica.
    async fn delete(&self, leases: Vec<Lease>) -> Result<usize, ReplicaError> {
        let mut deleted = 0;
        let mut first_error = None;
        for l in leases {
            let key = self.key(&l.name);
            match self
                .redis
                .script::<i64>("release lease", &self.release, &[&key], &[&self.me])
                .await
            {
                Ok(n) => deleted += n as usize,
                // Not deleted (nor the rest): they expire by themselves.
                Err(e) => {
                    first_error = Some(e);
                    break;
                }
            }
        }
        match first_error {
            Some(e) if deleted == 0 => Err(e),
            _ => Ok(deleted),
        }
    }

    /// The replica Redis names as the holder of `name`, if any.
    pub async fn holder(&self, name: &str) -> Result<Option<String>, ReplicaError> {
        self.redis
            .run("GET", redis::cmd("GET").arg(self.key(name)))
            .await
    }
}
