//! The xApp as one of several replicas over one Redis (`redis_address`; the design is
//! `docs/replicas.md`).
//!
//! - **Nodes**: the E2T client tells [`Replica::set_nodes`] which nodes the topology lists;
//!   [`crate::replica::share`] spreads their leases over the live replicas, and the client
//!   subscribes only to the nodes this replica holds ([`Replica::holds`]), ending a
//!   subscription the moment its lease is given back or lapses by this replica's clock.
//! - **UAVs**: a UE is decided on by the replica holding the node that reports it, so no two
//!   replicas command one UE at once; when a handover takes it to a node another replica holds
//!   (or its node is taken over), that replica's first report of it binds its session there
//!   and takes up the session record the last replica wrote to Redis: the UE's counters and
//!   its A3 timers ([`crate::replica::sessions`]). Each replica's metrics count what it
//!   decided: summed over replicas, they are the fleet's.
//! - **Plans**: a plan posted to any replica is written to Redis before the post is answered
//!   and taken by every other replica within `plan_sync_ms` ([`crate::replica::plans`]).
//!
//! - **The radio map**: each replica publishes the reports it mapped every `map_sync_ms` and
//!   merges the others' into its map ([`crate::replica::map`]): every replica decides on the
//!   map of every replica's reports, exact (integer sums), within two sync rounds.
//!
//! What does not move between replicas: the map planner's filter state and re-plans (rebuilt
//! from the shared map, as after a restart); the journal, each replica's own.

use std::sync::Arc;
use std::time::Duration;

use tokio::sync::watch;
use tokio_util::sync::CancellationToken;

use crate::replica::ReplicaError;
use crate::replica::claim::{Claim, Claims};
use crate::replica::counters::FleetCounters;
use crate::replica::lease::{Followers, Following, LeaseConfig, Leases};
use crate::replica::map::{MapLog, MapSync};
use crate::replica::plans::{Change, PlanExchange};
use crate::replica::redis::Redis;
use crate::replica::share::{self, HeldNodes, NodeShare};
use crate::wire::plan::PlanRecord;
use crate::xapp::XappConfig;
use crate::xapp::session_store::lock;
use crate::xapp::state::Shared;

/// SDL's namespace of the xApp's keys (its descriptor's `name`).
pub const NAMESPACE: &str = "uav-handover";

/// Most plans fetched from Redis in one round trip: a plan is at most one post's body
/// (`max_plan_bytes`, 1 MiB), so one answer holds at most 16 MiB of the pod's memory (256 held
/// up to 256 MiB, a quarter of `deploy/`'s limit).
const FETCH_BATCH: usize = 16;

/// How often, at most, plans in Redis that this replica refused (its `max_sessions` or
/// `max_session_memory_bytes`, or a state file that could not be written) are tried again:
/// once room was freed here since (a UAV deleted, a session expired, a smaller plan), or at
/// every period after a state file error.
const REFUSED_RETRY_EVERY: Duration = Duration::from_secs(5);

/// Most session records one script writes (~300 bytes each, a GET, a JSON decode and a SET
/// in Redis each): a script blocks Redis while it runs, and a node taken over writes a record
/// of every UE it serves at its first indication.
pub const RECORDS_PER_SCRIPT: usize = 256;

/// Longest a round trip of the map exchange may take: a base is the whole map in one value
/// (~50 bytes a cell: a million squares of 5 cells is ~250 MB), far more than a lease's
/// renewal, and it travels on a connection of its own so that it never holds a renewal up.
pub const MAP_DEADLINE: Duration = Duration::from_secs(30);

/// This process as one of several replicas.
pub struct Replica {
    /// Its id (`replica_id`, else `HOSTNAME`).
    pub id: String,
    redis: Arc<Redis>,
    leases: LeaseConfig,
    held: watch::Receiver<HeldNodes>,
    /// Taken by [`run`], which publishes the leases held on it.
    held_tx: std::sync::Mutex<Option<watch::Sender<HeldNodes>>>,
    nodes: watch::Sender<Vec<String>>,
    /// Taken by [`run`]: the node share reads the topology's nodes from it.
    nodes_rx: std::sync::Mutex<Option<watch::Receiver<Vec<String>>>>,
    /// The plan exchange.
    pub(crate) plans: PlanExchange,
    /// The commands in flight, claimed per UE.
    claims: Claims,
    /// This process's share of the fleet's durable counters.
    counters: FleetCounters,
    /// The durable counters as restored from the state file at start (counted by an earlier
    /// process, which added them to the fleet's): set once start-up has restored them.
    counts_base: std::sync::OnceLock<Vec<(&'static str, u64)>>,
    /// The map exchange (set by [`Replica::share_map`] once the map's shape is known).
    map: std::sync::OnceLock<MapSync>,
    /// The Redis the map exchange uses (its own connection, [`MAP_DEADLINE`]).
    map_redis: Arc<Redis>,
    /// Cells served by the nodes of the topology that this replica does not hold (by
    /// scenario index): a UE served there is another replica's.
    elsewhere: std::sync::RwLock<Vec<bool>>,
    /// The node tasks following held nodes: a lease given back is deleted once its node's
    /// task has let it go (its last session records written).
    followers: Followers,
    /// Bumped whenever `elsewhere` changes (a node taken over or given back): a session last
    /// heard under another epoch may have moved through nodes this replica did not hold.
    epoch: std::sync::atomic::AtomicU64,
}

impl std::fmt::Debug for Replica {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Replica").field("id", &self.id).finish()
    }
}

impl Replica {
    /// The replica `config` describes, `None` without `redis_address`. Nothing is connected
    /// yet: a Redis not up at start-up is waited for (nodes are taken once it answers).
    pub fn open(config: &XappConfig) -> Result<Option<Self>, ReplicaError> {
        let Some(url) = &config.redis_address else {
            return Ok(None);
        };
        let redis = Arc::new(Redis::open(
            url,
            Duration::from_millis(config.redis_timeout_ms),
        )?);
        let id = config.replica_name();
        let map_redis = Arc::new(Redis::open(url, MAP_DEADLINE.max(redis.deadline()))?);
        let (held_tx, held) = watch::channel(HeldNodes::default());
        let (nodes, nodes_rx) = watch::channel(Vec::new());
        let incarnation = format!("{id}/{}", crate::replica::map::nonce());
        // Claims on a connection of their own: a reconnect on it never holds a lease renewal up.
        let claims_redis = Arc::new(Redis::open(url, redis.deadline())?);
        Ok(Some(Replica {
            counters: FleetCounters::new(redis.clone(), NAMESPACE, &incarnation),
            counts_base: std::sync::OnceLock::new(),
            claims: Claims::new(claims_redis, NAMESPACE, &incarnation),
            plans: PlanExchange::new(redis.clone(), NAMESPACE, &id),
            map: std::sync::OnceLock::new(),
            map_redis,
            id,
            redis,
            leases: LeaseConfig {
                ttl: Duration::from_millis(config.lease_ttl_ms),
                margin: Duration::from_millis(config.lease_margin_ms),
            },
            held,
            held_tx: std::sync::Mutex::new(Some(held_tx)),
            nodes,
            nodes_rx: std::sync::Mutex::new(Some(nodes_rx)),
            elsewhere: std::sync::RwLock::new(Vec::new()),
            epoch: std::sync::atomic::AtomicU64::new(0),
            followers: Followers::default(),
        }))
    }

    /// True if this replica holds `node`'s lease now (check when acting: a lease given back
    /// or lapsed is seen at once).
    pub fn holds(&self, node: &str) -> bool {
        self.held.borrow().holds(node)
    }

    /// Notes the durable counters restored at start (`counts`): the fleet's totals get only
    /// what this process counts on top of them. Later calls are ignored.
    pub(crate) fn restored_counts(&self, counts: Vec<(&'static str, u64)>) {
        let _ = self.counts_base.set(counts);
    }

    /// Shares the radio map shaped as `like` (called once, at start-up; later calls are
    /// ignored): from then on [`Replica::map_sync`] maps reports for the exchange.
    pub(crate) fn share_map(&self, like: &crate::radio::map::RadioMap, base_every: Duration) {
        let me = format!("{}/{}", self.id, crate::replica::map::nonce());
        let log = MapLog::new(self.map_redis.clone(), NAMESPACE, &me);
        let _ = self.map.set(MapSync::new(log, like, base_every));
    }

    /// The map exchange, once shared.
    pub(crate) fn map_sync(&self) -> Option<&MapSync> {
        self.map.get()
    }

    /// Notes a task following `node` (its subscription, its sessions' records) until the
    /// guard is dropped: if the node's lease is given back meanwhile, it is deleted from Redis
    /// only then, so the replica taking the node over finds the node's last records.
    pub fn follow(&self, node: &str) -> Following {
        self.followers.follow(&share::lease_name(node))
    }

    /// The leases held, to wait on their changes.
    pub fn held(&self) -> watch::Receiver<HeldNodes> {
        self.held.clone()
    }

    /// The nodes the topology lists now (shared among the replicas from the next round).
    pub fn set_nodes(&self, mut ids: Vec<String>) {
        ids.sort();
        ids.dedup();
        self.nodes.send_if_modified(|n| {
            let changed = *n != ids;
            if changed {
                *n = ids;
            }
            changed
        });
    }

    /// Records which cells are served by nodes this replica does not hold (`elsewhere[c]`).
    pub(crate) fn set_cells_elsewhere(&self, elsewhere: Vec<bool>) {
        let mut e = self.elsewhere.write().unwrap_or_else(|p| p.into_inner());
        if *e != elsewhere {
            *e = elsewhere;
            self.epoch.fetch_add(1, std::sync::atomic::Ordering::AcqRel);
        }
    }

    /// The number of times the nodes held here have changed: a session last heard under an
    /// earlier epoch may have been decided on by another replica since.
    pub fn epoch(&self) -> u64 {
        self.epoch.load(std::sync::atomic::Ordering::Acquire)
    }

    /// True if cell `c` is served by a node of the topology that this replica does not hold:
    /// a UE this replica last saw there has been another replica's since (a handover it
    /// commanded, or a takeover), and the first report of it from a node held here binds it
    /// here at once.
    pub fn cell_elsewhere(&self, c: crate::policy::CellId) -> bool {
        self.elsewhere
            .read()
            .unwrap_or_else(|p| p.into_inner())
            .get(c)
            .copied()
            .unwrap_or(false)
    }

    /// This process's incarnation (`<replica>/<nonce>`): what its claims and session records
    /// name.
    pub fn incarnation(&self) -> &str {
        self.claims.me()
    }

    /// One indication's round trip to Redis: claims each of `commands`, whose calls give up
    /// after `timeout` ([`crate::replica::claim`]), and writes the session `records` of the UEs
    /// node `node` reported, fenced by its lease ([`crate::replica::sessions`]); whether each
    /// command may be sent, and whether the records landed (written, or standing back for a
    /// newer one: not fenced off, and Redis answered). A claim lasts `timeout` plus the round
    /// trip's own bound (the call's deadline starts once the claim is answered). A Redis that
    /// does not answer withholds no command and writes no record (both counted).
    /// `session_ttl`: how long a record lives. More than [`RECORDS_PER_SCRIPT`] records take
    /// one more round trip each such batch (a script blocks Redis while it runs).
    pub(crate) async fn round(
        &self,
        node: &str,
        commands: &[crate::e2::Command],
        timeout: Duration,
        records: &[crate::replica::sessions::Write],
        session_ttl: Duration,
        metrics: &crate::xapp::metrics::Metrics,
    ) -> (Vec<bool>, bool) {
        let ttl = timeout + self.claims.redis().deadline();
        use crate::xapp::session_store::UeKey;
        let keys: Vec<UeKey> = commands.iter().map(|c| UeKey::new(c.ue)).collect();
        let claims: Vec<Claim<'_>> = commands
            .iter()
            .zip(&keys)
            .map(|(c, k)| Claim {
                ue: k.as_str(),
                instance: c.instance,
                serving: c.serving,
                target: c.target,
            })
            .collect();
        let fence = crate::replica::sessions::node_lease_key(NAMESPACE, node);
        use crate::replica::sessions::Written;
        use crate::xapp::metrics::{ClaimOutcome, SessionRecordOutcome as R};
        let mut batches = records.chunks(RECORDS_PER_SCRIPT);
        let mut granted = None;
        let mut landed = true;
        loop {
            let batch = batches.next().unwrap_or_default();
            let claims = if granted.is_none() { &claims[..] } else { &[] };
            if granted.is_some() && batch.is_empty() {
                break;
            }
            let writes = crate::replica::sessions::Writes {
                fence: &fence,
                holder: &self.id,
                ttl: session_ttl,
                records: batch,
            };
            match self.claims.round(claims, ttl, Some(writes)).await {
                Ok((g, written)) => {
                    if granted.is_none() {
                        let n = g.iter().filter(|&&g| g).count() as u64;
                        metrics.claims(ClaimOutcome::Claimed, n);
                        metrics.claims(ClaimOutcome::HeldElsewhere, g.len() as u64 - n);
                        granted = Some(g);
                    }
                    match written {
                        Some(Written::Some(w)) => {
                            metrics.session_records(R::Written, w as u64);
                            let stood = batch.len().saturating_sub(w) as u64;
                            metrics.session_records(R::StoodNewer, stood);
                        }
                        Some(Written::Fenced) => {
                            metrics.session_records(R::Fenced, batch.len() as u64);
                            landed = false;
                        }
                        None => {}
                    }
                }
                Err(e) => {
                    metrics.redis_errors.inc();
                    metrics.session_records(R::Unwritten, batch.len() as u64);
                    landed = false;
                    if granted.is_none() {
                        metrics.claims(ClaimOutcome::Unclaimed, commands.len() as u64);
                        if !commands.is_empty() {
                            tracing::warn!("{} commands sent unclaimed: {e}", commands.len());
                        }
                        granted = Some(vec![true; commands.len()]);
                    }
                    tracing::debug!("{} session records not written: {e}", batch.len());
                }
            }
        }
        (granted.unwrap_or_default(), landed)
    }

    /// What Redis holds of the sessions of `ues` (another replica may have decided on them
    /// since this one did): one round trip, on the claims' connection. A Redis that does not
    /// answer finds nothing (counted): the sessions go on from what this replica holds.
    pub(crate) async fn fetch_sessions(
        &self,
        ues: &[(String, crate::policy::CellId)],
        metrics: &crate::xapp::metrics::Metrics,
    ) -> Vec<crate::replica::sessions::Found> {
        let ids: Vec<String> = ues.iter().map(|(u, _)| u.clone()).collect();
        match crate::replica::sessions::fetch(self.claims.redis(), NAMESPACE, &ids).await {
            Ok(found) => found,
            Err(e) => {
                metrics.redis_errors.inc();
                use crate::xapp::metrics::SessionRecordOutcome as R;
                metrics.session_records(R::Unread, ues.len() as u64);
                tracing::debug!("{} session records not read: {e}", ues.len());
                vec![Default::default(); ues.len()]
            }
        }
    }

    /// Gives back UE `ue`'s claim for command `instance` (if it is still this incarnation's).
    pub(crate) async fn release(
        &self,
        ue: crate::e2::UeId,
        instance: u32,
        metrics: &crate::xapp::metrics::Metrics,
    ) {
        let key = crate::xapp::session_store::UeKey::new(ue);
        if let Err(e) = self.claims.release(key.as_str(), instance).await {
            metrics.redis_errors.inc();
            tracing::debug!("claim of UE {ue} left to expire: {e}");
        }
    }

    /// Writes `plans` (just stored here) to Redis for the other replicas.
    pub(crate) async fn share_plans(
        &self,
        plans: &[PlanRecord],
        config: &XappConfig,
    ) -> Result<(), ReplicaError> {
        let now = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos() as i128);
        // Kept in Redis as long as a session may live after its plan: a replica that starts
        // meanwhile still learns it.
        let keep = Duration::from_secs(config.session_idle_expiry_s);
        self.plans.publish(plans, keep, now).await
    }
}

/// Runs this replica's part until `stop`: the node share (leases given back at the end) and
/// the plan exchange. Returns at once for a single replica.
pub async fn run(shared: Arc<Shared>, stop: CancellationToken) {
    let Some(r) = &shared.replica else {
        return;
    };
    let (Some(held_tx), Some(nodes_rx)) = (lock(&r.held_tx).take(), lock(&r.nodes_rx).take())
    else {
        return; // already running
    };
    let c = &shared.config;
    let leases = Leases::new(r.redis.clone(), NAMESPACE, &r.id, r.leases)
        .with_followers(r.followers.clone());
    let node_share = NodeShare::new(leases, Vec::new());
    let metrics = &shared.metrics;
    tracing::info!(
        replica = %r.id,
        ttl_ms = c.lease_ttl_ms,
        round_ms = c.lease_round_ms,
        "one of several replicas: E2 nodes by lease, plans shared through Redis"
    );
    let nodes = share::run_following(
        node_share,
        Duration::from_millis(c.lease_round_ms),
        Some(nodes_rx),
        held_tx,
        stop.clone(),
        |s, result| {
            // `replica_nodes_held` is the E2T client's (the held nodes it subscribes to).
            late_give_backs(r, metrics);
            if result.is_err() {
                metrics.redis_errors.inc();
                // Unknown while Redis is away.
                metrics.replicas_live.set(0);
            } else {
                metrics.replicas_live.set(s.live() as i64);
            }
        },
    );
    let plans = sync_plans(shared.clone(), stop.clone());
    let map = sync_map(shared.clone(), stop.clone());
    let counters = sync_counters(shared.clone(), stop.clone());
    tokio::join!(nodes, plans, map, counters);
    // Those of the leases given back at the stop too.
    late_give_backs(r, metrics);
    metrics.replica_nodes_held.set(0);
}

/// Brings the give-backs the leases' tasks counted late into `lease_give_backs_late`.
fn late_give_backs(r: &Replica, metrics: &crate::xapp::metrics::Metrics) {
    let late = r.followers.late();
    let shown = metrics.lease_give_backs_late.get();
    if late > shown {
        metrics.lease_give_backs_late.inc_by(late - shown);
    }
}

/// Takes the plans the other replicas took, every `plan_sync_ms`, until `stop`.
async fn sync_plans(shared: Arc<Shared>, stop: CancellationToken) {
    let Some(r) = &shared.replica else {
        return;
    };
    let every = Duration::from_millis(shared.config.plan_sync_ms);
    // Where this replica is in the change stream; `None`: read every plan first.
    let mut since: Option<String> = None;
    let mut said = false;
    // Plans in Redis refused here, tried again every REFUSED_RETRY_EVERY.
    let mut refused = Refused::default();
    let mut retry_at = tokio::time::Instant::now() + REFUSED_RETRY_EVERY;
    loop {
        let step = async {
            match &since {
                None => {
                    // Where the stream is before the plans are read: a change made while they
                    // are read is read again next time (taking a plan twice stores it once).
                    let head = r.plans.head().await?;
                    let ues = r.plans.all().await?;
                    take_plans(&shared, r, ues, &mut refused).await?;
                    Ok::<_, ReplicaError>(Some(head))
                }
                Some(at) => {
                    let mut at = at.clone();
                    loop {
                        let (changes, full) = r.plans.changes(&at).await?;
                        if changes.gap {
                            tracing::warn!(
                                "plan changes were trimmed before this replica read them; \
                                 reading every plan again"
                            );
                            return Ok(None);
                        }
                        apply(&shared, r, changes.changes, &mut refused).await?;
                        if let Some(last) = changes.last {
                            at = last;
                        }
                        if !full {
                            break;
                        }
                    }
                    if tokio::time::Instant::now() >= retry_at && refused.worth_trying(&shared) {
                        retry_at = tokio::time::Instant::now() + REFUSED_RETRY_EVERY;
                        refused.durable = false;
                        let again: Vec<String> = refused.ues.iter().cloned().collect();
                        take_plans(&shared, r, again, &mut refused).await?;
                    }
                    Ok(Some(at))
                }
            }
        };
        let outcome = tokio::select! {
            _ = stop.cancelled() => return,
            o = step => o,
        };
        match outcome {
            Ok(at) => {
                if said {
                    tracing::info!("Redis answers again: plans shared");
                    said = false;
                }
                since = at;
            }
            Err(e) => {
                shared.metrics.redis_errors.inc();
                if !said {
                    said = true;
                    tracing::warn!(
                        "plans from the other replicas: {e}; retrying every {} ms (plans \
                         posted here meanwhile are answered 503)",
                        every.as_millis()
                    );
                }
            }
        }
        tokio::select! {
            _ = stop.cancelled() => return,
            _ = tokio::time::sleep(every) => {}
        }
    }
}

/// Adds this process's durable counts to the fleet's in Redis every `state_snapshot_ms`
/// (and sets `fleet_counts` to the totals), until `stop`. The last sync is
/// [`last_counter_sync`], once the E2 clients have stopped counting.
async fn sync_counters(shared: Arc<Shared>, stop: CancellationToken) {
    let every = Duration::from_millis(shared.config.state_snapshot_ms);
    let mut said = false;
    loop {
        tokio::select! {
            _ = stop.cancelled() => return,
            _ = tokio::time::sleep(every) => {}
        }
        match counter_sync(&shared).await {
            Some(Ok(())) => {
                if said {
                    tracing::info!("Redis answers again: the fleet's counters are added to");
                    said = false;
                }
            }
            Some(Err(e)) => {
                if !said {
                    said = true;
                    tracing::warn!(
                        "the fleet's counters: {e}; retrying every {} ms (nothing is counted \
                         twice: each sync sends this process's whole counts)",
                        every.as_millis()
                    );
                }
            }
            None => return,
        }
    }
}

/// One sync of the fleet's counters (`None` for a single replica).
async fn counter_sync(shared: &Shared) -> Option<Result<(), ReplicaError>> {
    let r = shared.replica.as_ref()?;
    let base = r.counts_base.get().cloned().unwrap_or_default();
    let own = crate::replica::counters::own_counts(&shared.metrics.durable_counters(), &base);
    Some(match r.counters.add(&own).await {
        Ok(totals) => {
            shared.metrics.set_fleet_counts(&totals);
            Ok(())
        }
        Err(e) => {
            shared.metrics.redis_errors.inc();
            Err(e)
        }
    })
}

/// The last sync of the fleet's counters, as the xApp stops: called once its E2 clients have
/// ended, so that what they counted last is added too.
pub async fn last_counter_sync(shared: &Shared) {
    if let Some(Err(e)) = counter_sync(shared).await {
        tracing::warn!(
            "the fleet's counters: the last sync failed ({e}); what was counted since the one before is missing from them"
        );
    }
}

/// Publishes the reports mapped here and merges the other replicas', every `map_sync_ms`,
/// until `stop`; once more at the end, so that a replica stopping publishes what it mapped.
async fn sync_map(shared: Arc<Shared>, stop: CancellationToken) {
    let Some(sync) = shared.replica.as_ref().and_then(Replica::map_sync) else {
        return;
    };
    let every = Duration::from_millis(shared.config.map_sync_ms);
    let mut said = false;
    loop {
        let round = tokio::select! {
            _ = stop.cancelled() => break,
            r = sync.round(&shared.map) => r,
        };
        note_round(&shared, round, &mut said);
        tokio::select! {
            _ = stop.cancelled() => break,
            _ = tokio::time::sleep(every) => {}
        }
    }
    if sync.has_unpublished().await {
        let r = tokio::time::timeout(MAP_DEADLINE, sync.round(&shared.map)).await;
        match r {
            Ok(r) => note_round(&shared, r, &mut said),
            Err(_) => tracing::warn!("the last radio map reports were not published at stop"),
        }
    }
}

/// Counts what a map round did, and says when Redis goes away or comes back.
fn note_round(
    shared: &Shared,
    round: Result<crate::replica::map::Round, ReplicaError>,
    said: &mut bool,
) {
    match round {
        Ok(r) => {
            if *said {
                tracing::info!("Redis answers again: radio map shared");
                *said = false;
            }
            shared.metrics.map_reports_from_replicas.inc_by(r.merged);
            if r.merged > 0 || r.loaded {
                shared.note_map();
            }
            if r.founded {
                tracing::info!("radio map exchange founded in Redis with this replica's map");
            } else if r.loaded {
                tracing::info!("radio map loaded from Redis (the base and the log after it)");
            }
            for why in r.refused {
                shared.metrics.redis_errors.inc();
                tracing::warn!("radio map from Redis left out: {why}");
            }
        }
        Err(e) => {
            shared.metrics.redis_errors.inc();
            if !*said {
                *said = true;
                tracing::warn!(
                    "radio map exchange: {e}; retrying every {} ms (reports mapped here \
                     meanwhile are kept and published once Redis answers)",
                    shared.config.map_sync_ms
                );
            }
        }
    }
}

/// Applies the changes in order (this replica's own too: a plan it posted and another replica
/// replaced or deleted meanwhile is settled by what Redis holds now): plans put are fetched
/// and stored when they differ from the one held, plans removed are removed here unless Redis
/// holds a plan for the UE again.
async fn apply(
    shared: &Arc<Shared>,
    r: &Replica,
    changes: Vec<Change>,
    refused: &mut Refused,
) -> Result<(), ReplicaError> {
    let mut puts: Vec<String> = Vec::new();
    for c in changes {
        match c {
            Change::Put(ue) => puts.push(ue),
            Change::Removed(ue) => {
                take_plans(shared, r, std::mem::take(&mut puts), refused).await?;
                // A plan posted again after this is a new one (counted if refused).
                refused.ues.remove(&ue);
                // Posted again since (by any replica): the put that follows brings it back.
                if r.plans.plans(std::slice::from_ref(&ue)).await?.is_empty() {
                    shared.remove_uav(&ue);
                }
            }
        }
    }
    take_plans(shared, r, puts, refused).await
}

/// The UEs whose plans in Redis this replica refused (its own limits, or its state file), to
/// be tried again; each counted once in `plans_refused`, when first refused.
#[derive(Debug, Default)]
struct Refused {
    ues: std::collections::BTreeSet<String>,
    /// [`room`] after the last refusal.
    room: (usize, u64),
    /// A refusal was the state file's (not written): tried again every period, room or not.
    durable: bool,
}

impl Refused {
    /// True when a retry may store some: room was freed since the last refusal, or the state
    /// file refused one.
    fn worth_trying(&self, shared: &Shared) -> bool {
        let (sessions, bytes) = room(shared);
        !self.ues.is_empty() && (self.durable || sessions < self.room.0 || bytes < self.room.1)
    }
}

/// Fetches the plans of `ues` and stores those this replica does not hold yet (a plan it
/// holds already, the same flight, is left as it is: storing it again would reset its
/// policy).
async fn take_plans(
    shared: &Arc<Shared>,
    r: &Replica,
    mut ues: Vec<String>,
    refused: &mut Refused,
) -> Result<(), ReplicaError> {
    ues.sort();
    ues.dedup();
    for chunk in ues.chunks(FETCH_BATCH) {
        // Refused before (not counted again); left in the set should the fetch fail.
        let again: std::collections::BTreeSet<String> = chunk
            .iter()
            .filter(|ue| refused.ues.contains(*ue))
            .cloned()
            .collect();
        let fetched = r.plans.plans(chunk).await?;
        // Gone from Redis since, held here, or stored now: nothing to try again (one refused
        // again below goes back in).
        for ue in chunk {
            refused.ues.remove(ue);
        }
        let mut new = Vec::new();
        for p in fetched {
            // What Redis holds is checked as a posted plan is: another writer of the keys may
            // not be a replica of ours.
            let p = p.and_then(|p| {
                p.plan
                    .validate()
                    .map(|()| p)
                    .map_err(|e| format!("a plan in Redis is not usable: {e}"))
            });
            match p {
                Ok(p) if !shared.holds_plan(&p) => new.push(p),
                Ok(_) => {}
                Err(e) => {
                    shared.metrics.redis_errors.inc();
                    tracing::warn!("{e}");
                }
            }
        }
        if new.is_empty() {
            continue;
        }
        let sh = shared.clone();
        match tokio::task::spawn_blocking(move || store_taken(&sh, new)).await {
            Ok((n, refusals)) => {
                shared.metrics.plans_from_replicas.inc_by(n);
                // Counted, and said, once per plan: a retry refused again is quiet.
                let mut first = None;
                for (ue, e) in &refusals {
                    shared.count_plan_refused(e, again.contains(ue));
                    if !again.contains(ue) {
                        first.get_or_insert(e);
                    }
                }
                if let Some(e) = first {
                    tracing::warn!(
                        "plans from another replica not stored here (tried again once room \
                         is freed here): the first: {e}"
                    );
                }
                refused.durable |= refusals
                    .iter()
                    .any(|(_, e)| matches!(e, crate::xapp::state::StoreError::Durable(_)));
                refused.ues.extend(refusals.into_iter().map(|(ue, _)| ue));
                refused.room = room(shared);
            }
            Err(e) => tracing::warn!("storing plans from another replica: {e}"),
        }
    }
    Ok(())
}

/// Stores plans taken from Redis: all at once, or, when this replica refuses them together
/// (all or nothing: [`Shared::store_plans`]), each one that fits. Returns how many were stored
/// and the refused ones with why (not counted in `plans_refused`: the caller counts each once).
fn store_taken(
    sh: &Shared,
    plans: Vec<crate::wire::plan::PlanRecord>,
) -> (u64, Vec<(String, crate::xapp::state::StoreError)>) {
    let n = plans.len() as u64;
    let Err(first) = sh.store_plans_uncounted(plans.clone()) else {
        return (n, Vec::new());
    };
    if plans.len() == 1 {
        return (0, vec![(plans[0].ue_id.clone(), first)]);
    }
    let (mut stored, mut refusals) = (0, Vec::new());
    for p in plans {
        let ue = p.ue_id.clone();
        match sh.store_plans_uncounted(vec![p]) {
            Ok(()) => stored += 1,
            Err(e) => refusals.push((ue, e)),
        }
    }
    (stored, refusals)
}

/// What room this replica's plans leave (sessions held, plan bytes held): a refused plan is
/// tried again once either is lower than when it was refused.
fn room(shared: &Shared) -> (usize, u64) {
    (shared.sessions.held(), shared.held_session_bytes())
}
