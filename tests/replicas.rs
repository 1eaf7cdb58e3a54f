//! Several replicas over one real `redis-server` (`uav_handover::replica`): a node's lease is
//! held by one replica at a time, a dead replica's nodes are taken within the stated bound, a
//! replica cut off from Redis stops before another starts, and live replicas split the nodes
//! evenly (issue 26; `docs/replicas.md`).

use std::collections::BTreeSet;
use std::sync::Arc;
use std::time::{Duration, Instant};

use tokio::net::{TcpListener, TcpStream};
use tokio_util::sync::CancellationToken;
use uav_handover::replica::lease::{LeaseConfig, Leases};
use uav_handover::replica::redis::{Redis, sdl_key};
use uav_handover::replica::share::{self, HeldNodes, NodeShare};

use crate::common::redis_server::RedisServer;
use uav_handover::policy::PolicyKind;

const NS: &str = "uav-handover";

fn cfg() -> LeaseConfig {
    LeaseConfig {
        ttl: Duration::from_millis(1000),
        margin: Duration::from_millis(200),
    }
}

fn leases(url: &str, me: &str) -> Leases {
    let redis = Arc::new(Redis::open(url, Duration::from_millis(300)).expect("a redis URL"));
    Leases::new(redis, NS, me, cfg())
}

/// A TCP relay to `upstream` that can be cut: from then on it forwards nothing and answers
/// nothing (a partition, not a refused connection), on old connections and new ones alike.
struct Relay {
    addr: String,
    cut: CancellationToken,
}

impl Relay {
    async fn start(upstream: String) -> Relay {
        let l = TcpListener::bind("127.0.0.1:0").await.expect("bind");
        let addr = l.local_addr().expect("addr").to_string();
        let cut = CancellationToken::new();
        let c = cut.clone();
        tokio::spawn(async move {
            loop {
                let Ok((mut down, _)) = l.accept().await else {
                    return;
                };
                let c = c.clone();
                let upstream = upstream.clone();
                tokio::spawn(async move {
                    if c.is_cancelled() {
                        // Held open, never answered.
                        c.cancelled().await;
                        tokio::time::sleep(Duration::from_secs(3600)).await;
                        drop(down);
                        return;
                    }
                    let Ok(mut up) = TcpStream::connect(&upstream).await else {
                        return;
                    };
                    tokio::select! {
                        _ = tokio::io::copy_bidirectional(&mut down, &mut up) => {}
                        _ = c.cancelled() => {
                            tokio::time::sleep(Duration::from_secs(3600)).await;
                        }
                    }
                });
            }
        });
        Relay { addr, cut }
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_ues_command_claim_holds_others_back_while_it_may_still_run() {
    use uav_handover::replica::claim::{Claim, Claims};
    let _watchdog = crate::common::Watchdog::arm(
        "a_ues_command_claim_holds_others_back_while_it_may_still_run",
        Duration::from_secs(240),
    );
    let Some(r) = RedisServer::start() else {
        return;
    };
    let redis = Arc::new(Redis::open(&r.url(), Duration::from_millis(300)).expect("a redis URL"));
    let a = Claims::new(redis.clone(), NS, "r1/aa");
    let b = Claims::new(redis.clone(), NS, "r2/bb");
    let ttl = Duration::from_secs(10);
    let c = |ue, instance, serving, target| Claim {
        ue,
        instance,
        serving,
        target,
    };
    // Both replicas live: their heartbeats lapse in an hour (ms of Redis's clock).
    let live = |id: &'static str| {
        let redis = redis.clone();
        async move {
            let (s, _): (u64, u64) = redis.run("TIME", &redis::cmd("TIME")).await.expect("TIME");
            let _: i64 = redis
                .run(
                    "ZADD",
                    redis::cmd("ZADD")
                        .arg(sdl_key(NS, "replicas"))
                        .arg(s * 1000 + 3_600_000)
                        .arg(id),
                )
                .await
                .expect("ZADD");
        }
    };
    live("r1").await;
    live("r2").await;
    // a's command for UE 1 (cell 0 -> 1) stands: b may not command it, from the same cell.
    assert_eq!(
        a.claim(&[c("1", 7, 0, 1)], ttl).await.expect("redis"),
        [true]
    );
    assert_eq!(
        b.claim(&[c("1", 3, 0, 2)], ttl).await.expect("redis"),
        [false]
    );
    // In SDL's layout, naming its claimant, instance and target.
    let raw: Option<String> = redis
        .run("GET", redis::cmd("GET").arg("{uav-handover},cmd:1"))
        .await
        .expect("redis");
    assert_eq!(raw.as_deref(), Some("r1/aa 7 0 1"));
    assert_eq!(a.key("1"), sdl_key(NS, "cmd:1"));
    // a's own later command overwrites it (its sessions never hold two for one UE).
    assert_eq!(
        a.claim(&[c("1", 8, 0, 2)], ttl).await.expect("redis"),
        [true]
    );
    // Reported off the claim's source (on its target, cell 2), the command ran or cannot run
    // any more: b may command.
    assert_eq!(
        b.claim(&[c("1", 4, 2, 0)], ttl).await.expect("redis"),
        [true]
    );
    // a's answer comes late: its release leaves b's claim alone; b's own release frees it.
    assert!(!a.release("1", 8).await.expect("redis"));
    assert!(
        !b.release("1", 5).await.expect("redis"),
        "another instance's"
    );
    assert!(b.release("1", 4).await.expect("redis"));
    assert_eq!(
        a.claim(&[c("1", 9, 0, 1)], ttl).await.expect("redis"),
        [true]
    );
    // One round trip for several UEs, each decided on its own.
    let got = b
        .claim(&[c("1", 6, 0, 2), c("2", 6, 0, 2), c("3", 6, 1, 0)], ttl)
        .await
        .expect("redis");
    assert_eq!(got, [false, true, true]);
    // A claimant that dies holds the UE only until the claim expires.
    let short = Duration::from_millis(300);
    assert_eq!(
        a.claim(&[c("4", 1, 0, 1)], short).await.expect("redis"),
        [true]
    );
    assert_eq!(
        b.claim(&[c("4", 1, 0, 2)], short).await.expect("redis"),
        [false]
    );
    tokio::time::sleep(Duration::from_millis(400)).await;
    assert_eq!(
        b.claim(&[c("4", 2, 0, 2)], short).await.expect("redis"),
        [true]
    );
    assert!(
        b.claim(&[], short)
            .await
            .expect("nothing to claim")
            .is_empty()
    );
    // A claimant whose heartbeat is gone (dead, cut off, stopped) holds nothing: its nodes
    // are taken over only once its leases expired with it.
    assert_eq!(
        a.claim(&[c("6", 1, 0, 1)], ttl).await.expect("redis"),
        [true]
    );
    assert_eq!(
        b.claim(&[c("6", 1, 0, 2)], ttl).await.expect("redis"),
        [false]
    );
    let _: i64 = redis
        .run(
            "ZREM",
            redis::cmd("ZREM").arg(sdl_key(NS, "replicas")).arg("r1"),
        )
        .await
        .expect("ZREM");
    assert_eq!(
        b.claim(&[c("6", 2, 0, 2)], ttl).await.expect("redis"),
        [true]
    );
    live("r1").await;
    // Reported on a third cell, too: a node hands over only a UE it still serves.
    assert_eq!(
        a.claim(&[c("5", 1, 0, 1)], ttl).await.expect("redis"),
        [true]
    );
    assert_eq!(
        b.claim(&[c("5", 1, 3, 4)], ttl).await.expect("redis"),
        [true]
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_fleets_counters_add_each_processs_counts_once_however_often_it_syncs() {
    use uav_handover::replica::counters::{self, FleetCounters};
    let _watchdog = crate::common::Watchdog::arm(
        "the_fleets_counters_add_each_processs_counts_once_however_often_it_syncs",
        Duration::from_secs(60),
    );
    let Some(r) = RedisServer::start() else {
        return;
    };
    let redis = Arc::new(Redis::open(&r.url(), Duration::from_millis(300)).expect("a redis URL"));
    let a = FleetCounters::new(redis.clone(), NS, "r1/aa");
    let b = FleetCounters::new(redis.clone(), NS, "r2/bb");
    let t = |v: &[(&str, u64)]| -> Vec<(String, u64)> {
        v.iter().map(|(n, v)| (n.to_string(), *v)).collect()
    };
    assert_eq!(a.totals().await.expect("redis"), t(&[]));
    assert_eq!(
        a.add(&[("sent", 3), ("acked", 1)]).await.expect("redis"),
        t(&[("acked", 1), ("sent", 3)])
    );
    // The same sync again (its answer lost, say): nothing more.
    assert_eq!(
        a.add(&[("sent", 3), ("acked", 1)]).await.expect("redis"),
        t(&[("acked", 1), ("sent", 3)])
    );
    // Grown counts add what grew; another process adds its own.
    a.add(&[("sent", 5), ("acked", 1)]).await.expect("redis");
    assert_eq!(
        b.add(&[("sent", 2), ("acked", 2)]).await.expect("redis"),
        t(&[("acked", 3), ("sent", 7)])
    );
    // A count that went back takes nothing away.
    assert_eq!(
        a.add(&[("sent", 4), ("acked", 0)]).await.expect("redis"),
        t(&[("acked", 3), ("sent", 7)])
    );
    // SDL's layout, and what each process added, expiring.
    let conn = Redis::open(&r.url(), Duration::from_secs(1)).expect("a redis URL");
    // A total that is not a count (written by hand) stays as it is; the others still sync.
    let _: () = conn
        .run(
            "HSET",
            redis::cmd("HSET")
                .arg(counters::totals_key(NS))
                .arg("bogus")
                .arg("x")
                .arg("half")
                .arg("1.5"),
        )
        .await
        .expect("HSET");
    assert_eq!(
        b.add(&[("bogus", 9), ("half", 4), ("sent", 3), ("acked", 2)])
            .await
            .expect("redis"),
        t(&[("acked", 3), ("sent", 8)])
    );
    assert_eq!(counters::totals_key(NS), sdl_key(NS, "counters"));
    let added: Vec<String> = conn
        .run(
            "HGETALL",
            redis::cmd("HGETALL").arg(counters::added_key(NS, "r1/aa")),
        )
        .await
        .expect("HGETALL");
    assert_eq!(added.len(), 4, "{added:?}");
    let added_b: Vec<String> = conn
        .run(
            "HGETALL",
            redis::cmd("HGETALL").arg(counters::added_key(NS, "r2/bb")),
        )
        .await
        .expect("HGETALL");
    assert!(
        !added_b.iter().any(|f| f == "bogus" || f == "half"),
        "nothing noted as added to a total that is not a count: {added_b:?}"
    );
    let left: Vec<Option<String>> = conn
        .run(
            "HMGET",
            redis::cmd("HMGET")
                .arg(counters::totals_key(NS))
                .arg("bogus")
                .arg("half"),
        )
        .await
        .expect("HMGET");
    assert_eq!(left, [Some("x".to_string()), Some("1.5".to_string())]);
    let ttl: i64 = conn
        .run(
            "PTTL",
            redis::cmd("PTTL").arg(counters::added_key(NS, "r2/bb")),
        )
        .await
        .expect("PTTL");
    assert!(ttl > 0, "what a process added expires: {ttl}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_session_record_is_written_only_by_its_nodes_holder_and_never_over_a_newer_one() {
    use uav_handover::policy::Memory;
    use uav_handover::replica::claim::{Claim, Claims};
    use uav_handover::replica::sessions::{self, SessionRecord, Write, Writes, Written};
    use uav_handover::xapp::sessions::SessionStats;
    let _watchdog = crate::common::Watchdog::arm(
        "a_session_record_is_written_only_by_its_nodes_holder_and_never_over_a_newer_one",
        Duration::from_secs(240),
    );
    let Some(r) = RedisServer::start() else {
        return;
    };
    let redis = Arc::new(Redis::open(&r.url(), Duration::from_millis(300)).expect("a redis URL"));
    let a = Claims::new(redis.clone(), NS, "r1/aa");
    let b = Claims::new(redis.clone(), NS, "r2/bb");
    // r1 holds node n1, r2 holds n2 (the lease values are the replica ids).
    let la = leases(&r.url(), "r1");
    let lb = leases(&r.url(), "r2");
    la.acquire("node:n1").await.expect("redis").expect("free");
    lb.acquire("node:n2").await.expect("redis").expect("free");
    let fence1 = sessions::node_lease_key(NS, "n1");
    let fence2 = sessions::node_lease_key(NS, "n2");
    assert_eq!(fence1, la.key("node:n1"), "the fence is the node's lease");
    let record = |by: &str, serving, generation, reports, timer| SessionRecord {
        by: by.into(),
        serving: Some(serving),
        stats: SessionStats {
            reports,
            handovers: reports / 10,
            ..Default::default()
        },
        fallback: Some(Memory { timer }),
        policy: None,
        pending: None,
        generation,
        plan: Some("f7@0".into()),
        heard_ms: Some(1_000 + i64::try_from(reports).unwrap_or(0) * 100),
    };
    let write = |ue: &str, rec: &SessionRecord| Write {
        ue: ue.into(),
        generation: rec.generation,
        reports: rec.stats.reports,
        json: serde_json::to_string(rec).expect("json"),
    };
    fn writes<'a>(fence: &'a str, holder: &'a str, records: &'a [Write]) -> Writes<'a> {
        Writes {
            fence,
            holder,
            ttl: Duration::from_secs(3600),
            records,
        }
    }
    let ttl = Duration::from_secs(10);
    // r1 claims UE 7's handover from cell 0 to cell 3 and writes its record, one round trip.
    let r7 = SessionRecord {
        pending: Some(1),
        ..record("r1/aa", 0, 0, 20, Some((3, 18)))
    };
    let claim = [Claim {
        ue: "7",
        instance: 1,
        serving: 0,
        target: 3,
    }];
    let (granted, written) = a
        .round(&claim, ttl, Some(writes(&fence1, "r1", &[write("7", &r7)])))
        .await
        .expect("redis");
    assert_eq!((granted, written), (vec![true], Some(Written::Some(1))));
    // r2, which does not hold n1, cannot write a record of a UE n1 reported.
    let forged = record("r2/bb", 0, 5, 99, None);
    let (_, written) = b
        .round(
            &[],
            ttl,
            Some(writes(&fence1, "r2", &[write("7", &forged)])),
        )
        .await
        .expect("redis");
    assert_eq!(written, Some(Written::Fenced));
    // r2 reads what r1 left: the record, and the claim naming the handover's cells.
    let found = sessions::fetch(&redis, NS, &["7".to_string(), "8".to_string()])
        .await
        .expect("redis");
    assert_eq!(found[0].record.as_ref(), Some(&r7));
    assert_eq!(found[0].command, Some((1, 0, 3)));
    assert_eq!(found[1], sessions::Found::default(), "nothing of UE 8");
    // r2 takes the UE up on n2 (the next generation) and writes on, from the 20 reports of
    // r1's record; r1's late records of reports it still got (more than r2 counted since, but
    // of the generation before) do not replace it.
    let r2_first = record("r2/bb", 3, 1, 21, None);
    let (_, written) = b
        .round(
            &[],
            ttl,
            Some(writes(&fence2, "r2", &[write("7", &r2_first)])),
        )
        .await
        .expect("redis");
    assert_eq!(written, Some(Written::Some(1)));
    let late = record("r1/aa", 0, 0, 21, Some((3, 18)));
    let same = record("r1/aa", 0, 0, 30, None);
    let (_, written) = a
        .round(
            &[],
            ttl,
            Some(writes(
                &fence1,
                "r1",
                &[write("7", &late), write("7", &same)],
            )),
        )
        .await
        .expect("redis");
    assert_eq!(
        written,
        Some(Written::Some(0)),
        "an older record stands back"
    );
    let found = sessions::fetch(&redis, NS, &["7".to_string()])
        .await
        .expect("redis");
    assert_eq!(found[0].record.as_ref(), Some(&r2_first));
    // Within one generation, more reports replace fewer, and not the other way round.
    let r2_next = record("r2/bb", 3, 1, 31, None);
    let (_, written) = b
        .round(
            &[],
            ttl,
            Some(writes(
                &fence2,
                "r2",
                &[write("7", &r2_next), write("7", &r2_first)],
            )),
        )
        .await
        .expect("redis");
    assert_eq!(written, Some(Written::Some(1)));
    let found = sessions::fetch(&redis, NS, &["7".to_string()])
        .await
        .expect("redis");
    assert_eq!(found[0].record.as_ref(), Some(&r2_next));
    // A record that does not parse is replaced, and reads as none.
    let key = sessions::key(NS, "9");
    assert_eq!(key, sdl_key(NS, "session:9"), "SDL's layout");
    let _: () = redis
        .run("SET", redis::cmd("SET").arg(&key).arg("not json"))
        .await
        .expect("SET");
    let found = sessions::fetch(&redis, NS, &["9".to_string()])
        .await
        .expect("redis");
    assert_eq!(found[0].record, None);
    let r9 = record("r2/bb", 4, 0, 1, None);
    let (_, written) = b
        .round(&[], ttl, Some(writes(&fence2, "r2", &[write("9", &r9)])))
        .await
        .expect("redis");
    assert_eq!(written, Some(Written::Some(1)));
    // Records expire with their ttl, as an idle session does.
    let pttl: i64 = redis
        .run("PTTL", redis::cmd("PTTL").arg(&key))
        .await
        .expect("PTTL");
    assert!(pttl > 3_500_000 && pttl <= 3_600_000, "{pttl}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_node_lease_is_held_by_one_replica_and_taken_within_its_ttl_after_its_holder_dies() {
    let _watchdog = crate::common::Watchdog::arm(
        "a_node_lease_is_held_by_one_replica_and_taken_within_its_ttl_after_its_holder_dies",
        Duration::from_secs(240),
    );
    let Some(r) = RedisServer::start() else {
        return;
    };
    let a = leases(&r.url(), "a");
    let b = leases(&r.url(), "b");
    let mut held = a.acquire("node:n1").await.expect("redis").expect("free");
    assert!(b.acquire("node:n1").await.expect("redis").is_none());
    assert_eq!(
        a.holder("node:n1").await.expect("redis").as_deref(),
        Some("a")
    );
    // In SDL's layout: `{namespace},key`.
    let raw: Option<String> = a
        .redis()
        .run("GET", redis::cmd("GET").arg("{uav-handover},lease:node:n1"))
        .await
        .expect("redis");
    assert_eq!(raw.as_deref(), Some("a"));
    assert_eq!(a.key("node:n1"), sdl_key(NS, "lease:node:n1"));
    // Renewed past its ttl, it stays a's.
    for _ in 0..4 {
        tokio::time::sleep(Duration::from_millis(300)).await;
        assert!(a.renew(&mut held).await.expect("redis"));
        assert!(b.acquire("node:n1").await.expect("redis").is_none());
    }
    // a dies: no more renewals. b takes it once Redis lets it go, never while a could act.
    let a_stops = held.valid_until();
    let renewed = Instant::now();
    let taken = loop {
        if let Some(l) = b.acquire("node:n1").await.expect("redis") {
            break (Instant::now(), l);
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    };
    assert!(
        taken.0 > a_stops,
        "b took the lease before a's own clock gave it up"
    );
    let gap = taken.0 - renewed;
    assert!(
        gap <= cfg().ttl + Duration::from_millis(150),
        "taken {gap:?} after the last renewal (ttl {:?})",
        cfg().ttl
    );
    // A renewal of a lease another replica now holds fails; a given-back lease is free at once.
    assert!(!a.renew(&mut held).await.expect("redis"));
    assert!(b.release(taken.1).await.expect("redis"));
    assert!(a.acquire("node:n1").await.expect("redis").is_some());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_lease_given_back_is_deleted_once_its_node_is_let_go_and_at_its_deadline_at_the_latest() {
    let _watchdog = crate::common::Watchdog::arm(
        "a_lease_given_back_is_deleted_once_its_node_is_let_go_and_at_its_deadline_at_the_latest",
        Duration::from_secs(240),
    );
    let Some(r) = RedisServer::start() else {
        return;
    };
    // A ttl long enough that a loaded machine's timer and round trip stay well inside each
    // bound below.
    let cfg = LeaseConfig {
        ttl: Duration::from_millis(2000),
        margin: Duration::from_millis(500),
    };
    let redis = Arc::new(Redis::open(&r.url(), Duration::from_millis(300)).expect("a redis URL"));
    let a = Leases::new(redis, NS, "a", cfg);
    let holder = async |name: &str| a.holder(name).await.expect("redis");
    let slack = Duration::from_millis(400);
    // A task follows the node (its last records not yet written): the lease given back stays
    // a's, marked revoked at once, until the task lets go.
    let lease = a.acquire("node:n1").await.expect("redis").expect("free");
    let (revoked, deadline) = (lease.revocation(), lease.valid_until());
    let task = a.followers().follow("node:n1");
    assert_eq!(a.followers().count("node:n1"), 1);
    let given = Instant::now();
    a.give_back(vec![lease]);
    assert!(revoked.load(std::sync::atomic::Ordering::Acquire));
    tokio::time::sleep(cfg.margin + Duration::from_millis(100)).await;
    assert_eq!(
        holder("node:n1").await.as_deref(),
        Some("a"),
        "deleted under its follower"
    );
    // Not taken again while its deletion is pending, even with the key gone from Redis (the
    // pending deletion would remove the new key, which names this replica too).
    let _: i64 = a
        .redis()
        .run("DEL", redis::cmd("DEL").arg(a.key("node:n1")))
        .await
        .expect("redis");
    assert!(
        a.acquire("node:n1").await.expect("redis").is_none(),
        "taken while pending"
    );
    let _: () = a
        .redis()
        .run("SET", redis::cmd("SET").arg(a.key("node:n1")).arg("a"))
        .await
        .expect("redis");
    let dropped = Instant::now();
    drop(task);
    let deleted = loop {
        if holder("node:n1").await.is_none() {
            break dropped.elapsed();
        }
        tokio::time::sleep(Duration::from_millis(5)).await;
    };
    let after_give = given.elapsed();
    // Woken by the follower's drop, well before the lease's deadline would have ended the wait.
    assert!(
        deleted < slack && dropped + deleted < deadline,
        "deleted {deleted:?} after its follower let go"
    );
    a.given_back().await;
    assert!(
        a.acquire("node:n1").await.expect("redis").is_some(),
        "free again"
    );
    // Nobody follows it: deleted `margin` after the give-back.
    let lease = a.acquire("node:n2").await.expect("redis").expect("free");
    let t = Instant::now();
    assert_eq!(a.release_all(vec![lease]).await.expect("redis"), 1);
    let unfollowed = t.elapsed();
    assert!(
        unfollowed >= cfg.margin && unfollowed < cfg.margin + slack,
        "{unfollowed:?}"
    );
    // A follower that never lets go: deleted at the lease's own deadline, before Redis's ttl;
    // counted as late. The other lease of the same give-back goes at its margin.
    let stuck_lease = a.acquire("node:n3").await.expect("redis").expect("free");
    let free_lease = a.acquire("node:n4").await.expect("redis").expect("free");
    let deadline = stuck_lease.valid_until();
    let _stuck = a.followers().follow("node:n3");
    let t = Instant::now();
    a.give_back(vec![stuck_lease, free_lease]);
    let n4 = loop {
        if holder("node:n4").await.is_none() {
            break t.elapsed();
        }
        tokio::time::sleep(Duration::from_millis(5)).await;
    };
    assert!(
        n4 < cfg.margin + slack,
        "the lease not followed waited {n4:?}"
    );
    a.given_back().await;
    let at = Instant::now();
    assert!(
        at >= deadline,
        "deleted {:?} before its deadline",
        deadline - at
    );
    assert!(holder("node:n3").await.is_none());
    assert_eq!(a.followers().late(), 1);
    eprintln!(
        "replicas: a lease given back under a follower deleted {deleted:?} after it let go \
         ({after_give:?} after the give-back); with none, {unfollowed:?} (margin {:?})",
        cfg.margin
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_replica_cut_off_from_redis_stops_holding_before_another_takes_its_node() {
    let _watchdog = crate::common::Watchdog::arm(
        "a_replica_cut_off_from_redis_stops_holding_before_another_takes_its_node",
        Duration::from_secs(240),
    );
    let Some(r) = RedisServer::start() else {
        return;
    };
    let relay = Relay::start(r.addr.clone()).await;
    let a = leases(&format!("redis://{}/", relay.addr), "a");
    let b = leases(&r.url(), "b");
    let mut held = a.acquire("node:n1").await.expect("redis").expect("free");
    tokio::time::sleep(Duration::from_millis(300)).await;
    assert!(a.renew(&mut held).await.expect("redis"));
    relay.cut.cancel();
    // a goes on trying to renew; through the cut every try waits its deadline and fails, and
    // its lease lapses by its own clock, never extended.
    let a_stops = held.valid_until();
    let renewing = tokio::spawn(async move {
        while held.valid() {
            assert!(
                a.renew(&mut held).await.is_err(),
                "no answer through the cut"
            );
        }
        held.valid_until()
    });
    // b tries from the moment of the cut.
    let taken = loop {
        if b.acquire("node:n1").await.expect("redis").is_some() {
            break Instant::now();
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    };
    assert_eq!(renewing.await.expect("renewals end"), a_stops);
    assert!(
        taken > a_stops,
        "b took the node {:?} before a stopped believing it held it (split brain)",
        a_stops - taken
    );
    assert!(
        taken - a_stops <= cfg().margin + Duration::from_millis(150),
        "a stopped {:?} before b took over (the margin is {:?})",
        taken - a_stops,
        cfg().margin
    );
}

/// What a test sees of one replica: the nodes it holds.
type View = tokio::sync::watch::Receiver<HeldNodes>;
/// A condition on every replica's view.
type Want = Box<dyn Fn(&[View]) -> bool + Send>;

/// The nodes held by more than one replica at once (must stay empty; checked every 10 ms).
fn overlap(views: &[View]) -> BTreeSet<String> {
    let mut seen = BTreeSet::new();
    let mut twice = BTreeSet::new();
    for v in views {
        for n in v.borrow().nodes() {
            if !seen.insert(n.clone()) {
                twice.insert(n);
            }
        }
    }
    twice
}

/// Every node some replica holds now.
fn union(vs: &[View]) -> BTreeSet<String> {
    vs.iter().flat_map(|v| v.borrow().nodes()).collect()
}

/// Waits until `want` holds of the views, checking every 10 ms that no node is held twice;
/// how long it took.
async fn wait_for(vs: Vec<View>, want: Want, within: Duration) -> Duration {
    let t = Instant::now();
    loop {
        assert!(
            overlap(&vs).is_empty(),
            "a node held twice: {:?}",
            overlap(&vs)
        );
        if want(&vs) {
            return t.elapsed();
        }
        assert!(t.elapsed() < within, "not within {within:?}");
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
}

/// A replica sharing `nodes` through the Redis at `url`, in rounds every `every`: what it
/// holds, what stops it, its task.
fn replica(
    url: &str,
    me: &str,
    nodes: &[String],
    every: Duration,
) -> (View, CancellationToken, tokio::task::JoinHandle<()>) {
    let (tx, rx) = tokio::sync::watch::channel(HeldNodes::default());
    let stop = CancellationToken::new();
    let s = NodeShare::new(leases(url, me), nodes.to_vec());
    let task = tokio::spawn(share::run(s, every, tx, stop.clone()));
    (rx, stop, task)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_redis_restarted_empty_gives_no_lease_until_every_old_holder_has_stopped() {
    let _watchdog = crate::common::Watchdog::arm(
        "a_redis_restarted_empty_gives_no_lease_until_every_old_holder_has_stopped",
        Duration::from_secs(240),
    );
    let Some(mut r) = RedisServer::start() else {
        return;
    };
    // Redis up for a ttl before anything is taken from it (the quarantine below).
    tokio::time::sleep(cfg().ttl + Duration::from_millis(100)).await;
    let a = leases(&r.url(), "a");
    let held = a
        .acquire("node:gnb_001")
        .await
        .expect("redis")
        .expect("free");
    // Redis restarts empty: the lease is gone from it while a still believes in it.
    tokio::task::block_in_place(|| r.restart());
    let restarted = Instant::now();
    let a_stops = held.valid_until();
    let nodes = vec!["gnb_001".to_string()];
    let (view, stop, task) = replica(&r.url(), "b", &nodes, Duration::from_millis(100));
    let taken = loop {
        if view.borrow().holds("gnb_001") {
            break Instant::now();
        }
        assert!(
            restarted.elapsed() < Duration::from_secs(5),
            "b never took it"
        );
        tokio::time::sleep(Duration::from_millis(5)).await;
    };
    assert!(
        taken > a_stops,
        "b took the node {:?} before a stopped believing it held it",
        a_stops - taken
    );
    eprintln!(
        "replicas: after Redis restarted empty, the node was taken {:?} later ({:?} after its old holder stopped)",
        taken - restarted,
        taken - a_stops
    );
    stop.cancel();
    task.await.expect("stops");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn live_replicas_split_the_nodes_evenly_and_take_a_dead_ones_within_the_bound() {
    let _watchdog = crate::common::Watchdog::arm(
        "live_replicas_split_the_nodes_evenly_and_take_a_dead_ones_within_the_bound",
        Duration::from_secs(240),
    );
    let Some(r) = RedisServer::start() else {
        return;
    };
    let nodes: Vec<String> = (1..=9).map(|i| format!("gnb_{i:03}")).collect();
    let every = Duration::from_millis(200);
    let start = |me: &str| replica(&r.url(), me, &nodes, every);
    let replicas: Vec<_> = ["r1", "r2", "r3"].iter().map(|m| start(m)).collect();
    let views: Vec<_> = replicas.iter().map(|r| r.0.clone()).collect();
    let all: BTreeSet<String> = nodes.iter().cloned().collect();
    let even = {
        let all = all.clone();
        move |vs: &[View]| vs.iter().all(|v| v.borrow().nodes().len() == 3) && union(vs) == all
    };
    wait_for(views.clone(), Box::new(even), Duration::from_secs(10)).await;
    // The heartbeats are in SDL's namespace too: one sorted set, a member per live replica.
    let probe = leases(&r.url(), "probe");
    let mut hb: Vec<String> = probe
        .redis()
        .run(
            "ZRANGE",
            redis::cmd("ZRANGE")
                .arg(sdl_key(NS, "replicas"))
                .arg(0)
                .arg(-1),
        )
        .await
        .expect("redis");
    hb.sort();
    assert_eq!(hb, ["r1", "r2", "r3"]);
    // r3 dies (its task aborted: nothing given back). r1 and r2 take its nodes.
    let mut replicas = replicas;
    let (_, _, dead) = replicas.pop().expect("three");
    dead.abort();
    let died = Instant::now();
    let survivors: Vec<_> = replicas.iter().map(|r| r.0.clone()).collect();
    let covered = {
        let all = all.clone();
        move |vs: &[View]| union(vs) == all
    };
    let took = wait_for(survivors.clone(), Box::new(covered), Duration::from_secs(5)).await;
    // The bound: the dead replica's leases and heartbeat expire within ttl, the survivors' next
    // round comes within `every`.
    assert!(
        died.elapsed() <= cfg().ttl + every + Duration::from_millis(300),
        "took {took:?}"
    );
    eprintln!(
        "replicas: a dead replica's 3 of 9 nodes taken over in {took:?} (ttl {:?}, rounds every {every:?})",
        cfg().ttl
    );
    // A replica that joins takes its share from the others without a node held twice.
    let back = start("r4");
    let mut views = survivors;
    views.push(back.0.clone());
    let even = {
        let all = all.clone();
        move |vs: &[View]| vs.iter().all(|v| v.borrow().nodes().len() == 3) && union(vs) == all
    };
    wait_for(views.clone(), Box::new(even), Duration::from_secs(10)).await;
    // Stopped gracefully, a replica gives its leases back: the others cover at once.
    back.1.cancel();
    back.2.await.expect("stops");
    let covered = move |vs: &[View]| union(vs) == all;
    let after = wait_for(
        views[..2].to_vec(),
        Box::new(covered),
        Duration::from_secs(5),
    )
    .await;
    assert!(after <= every * 2 + Duration::from_millis(300), "{after:?}");
    for (_, stop, task) in replicas {
        stop.cancel();
        task.await.expect("stops");
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn replicas_maps_shared_through_redis_equal_the_one_map_of_all_reports() {
    let _watchdog = crate::common::Watchdog::arm(
        "replicas_maps_shared_through_redis_equal_the_one_map_of_all_reports",
        Duration::from_secs(240),
    );
    use std::sync::RwLock;
    use uav_handover::geometry::Position;
    use uav_handover::radio::map::{MapConfig, RadioMap};
    use uav_handover::replica::map::{MapLog, MapSync};
    let Some(mut r) = RedisServer::start() else {
        return;
    };
    let url = r.url();
    let new_map = || RadioMap::new(MapConfig::default(), 3, "net-1");
    // Bases written every round: trimming, and so gaps, come soon.
    let replica = |me: &str| {
        let redis = Arc::new(Redis::open(&url, Duration::from_secs(5)).expect("url"));
        let log = MapLog::new(redis, NS, &format!("{me}/1"));
        (
            MapSync::new(log, &new_map(), Duration::ZERO),
            RwLock::new(new_map()),
        )
    };
    // Several histories: which replica sees a report and which replicas round when are
    // drawn from the seed.
    for seed in [
        0x2545_f491_4f6c_dd1d_u64,
        7,
        0x9e37_79b9_7f4a_7c15,
        12345,
        0xdead_beef,
    ] {
        let flush = Redis::open(&url, Duration::from_secs(1)).expect("url");
        let _: () = flush
            .run("FLUSHALL", &redis::cmd("FLUSHALL"))
            .await
            .expect("redis");
        let mut rs = vec![replica("r1"), replica("r2"), replica("r3")];
        let mut all = new_map();
        let mut x: u64 = seed;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        async fn round(r: &(MapSync, RwLock<RadioMap>)) -> uav_handover::replica::map::Round {
            r.0.round(&r.1).await.expect("a round")
        }
        // Twice round every replica: each has published, then each has read the others'.
        async fn settle(rs: &[(MapSync, RwLock<RadioMap>)]) {
            for _ in 0..2 {
                for r in rs {
                    round(r).await;
                }
            }
        }
        let mut gap_loaded = false;
        for chunk in 0..30 {
            // 100 reports over a few squares, each seen by one replica.
            for _ in 0..100 {
                let v = next();
                let p = Position::new((v % 11) as f64, ((v >> 8) % 3) as f64, 30.0);
                let m = [
                    ((v >> 16) % 3000) as f64 / 41.0 - 40.0,
                    ((v >> 28) % 3000) as f64 / 43.0 - 40.0,
                    if v % 7 == 0 {
                        f64::NAN
                    } else {
                        ((v >> 40) % 3000) as f64 / 47.0 - 40.0
                    },
                ];
                all.add(&p, &m);
                let r = &rs[(v >> 52) as usize % rs.len()];
                r.0.add(&mut r.1.write().expect("lock"), &p, &m);
            }
            // Replicas round at random, except r3 silent from chunk 8 to 15 while the others
            // write bases (and trim): it comes back to find its place trimmed away.
            let v = next();
            for (i, r) in rs.iter().enumerate() {
                if (v >> (i * 3)) % 3 == 0 || (i == 2 && (8..16).contains(&chunk)) {
                    continue;
                }
                let done = round(r).await;
                if i == 2 && chunk >= 16 {
                    gap_loaded |= done.loaded;
                }
            }
            match chunk {
                10 => {
                    // A replica joins with an empty map: it loads the base and the log after it.
                    rs.push(replica("r4"));
                    let joined = round(&rs[3]).await;
                    assert!(joined.loaded, "{joined:?}");
                }
                20 => {
                    // Redis restarts empty once every replica is up to date: one founds a new
                    // epoch with its map, the others load it; nothing is lost.
                    settle(&rs).await;
                    tokio::task::block_in_place(|| r.restart());
                    let mut founded = Vec::new();
                    for x in &rs {
                        // The first round trip finds the old connection broken; the next
                        // connects again.
                        let mut tries = 0;
                        let done = loop {
                            match x.0.round(&x.1).await {
                                Ok(d) => break d,
                                Err(e) => {
                                    tries += 1;
                                    assert!(tries < 3, "after the restart: {e}");
                                }
                            }
                        };
                        founded.push(done.founded);
                    }
                    assert_eq!(founded.iter().filter(|f| **f).count(), 1, "{founded:?}");
                }
                _ => {}
            }
        }
        assert!(gap_loaded, "r3 never found its place trimmed away");
        // An entry of another network (a replica of another scenario) is left out, named.
        let stray = Redis::open(&url, Duration::from_secs(1)).expect("url");
        let _: String = stray
            .run(
                "XADD",
                redis::cmd("XADD")
                    .arg(sdl_key(NS, "map:log"))
                    .arg("*")
                    .arg("from")
                    .arg("stray/1")
                    .arg("delta")
                    .arg(RadioMap::new(MapConfig::default(), 3, "net-2").to_json()),
            )
            .await
            .expect("redis");
        let mut refused = 0;
        for _ in 0..2 {
            for r in &rs {
                refused += round(r).await.refused.len();
            }
        }
        // Read by one replica at least (the others may load a base past it, which holds none of
        // it: bases are written every round here).
        assert!(refused >= 1, "the stray entry was merged or never read");
        for (i, (_, m)) in rs.iter().enumerate() {
            assert_eq!(
                m.read().expect("lock").to_json(),
                all.to_json(),
                "replica {i}'s map, bit for bit"
            );
        }
        // A publish repeated (its answer lost) appends nothing; the log is trimmed; SDL's layout.
        let log = MapLog::new(
            Arc::new(Redis::open(&url, Duration::from_secs(1)).expect("url")),
            NS,
            "r9/1",
        );
        assert!(log.publish(7, &all).await.expect("redis"));
        assert!(!log.publish(7, &all).await.expect("redis"));
        let (len, base): (i64, i64) = stray
            .pipe(
                "XLEN",
                redis::pipe()
                    .cmd("XLEN")
                    .arg(sdl_key(NS, "map:log"))
                    .cmd("EXISTS")
                    .arg("{uav-handover},map:base"),
            )
            .await
            .expect("redis");
        assert!(len < 20, "the log keeps {len} entries");
        assert_eq!(base, 1);
    }
}

/// A plan another replica took that this replica's own limits refuse is not lost here: the
/// plans of the same batch that fit are stored, and the refused ones once room is freed,
/// each refusal counted once however often it is tried.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn plans_one_replicas_limits_refuse_are_stored_there_once_it_has_room() {
    let _watchdog = crate::common::Watchdog::arm(
        "plans_one_replicas_limits_refuse_are_stored_there_once_it_has_room",
        Duration::from_secs(240),
    );
    let Some(redis) = RedisServer::start() else {
        return;
    };
    // No RIC: the plan exchange alone.
    let config = |id: &str, max_sessions: usize| uav_handover::xapp::XappConfig {
        redis_address: Some(redis.url()),
        replica_id: Some(id.into()),
        max_sessions,
        ..crate::common::policy("greedy")
    };
    let roomy = crate::common::start(config("r1", 100), None).await;
    let small = crate::common::start(config("r2", 3), None).await;
    // Five plans in one post to r1: r2 takes them in one batch, of which three fit.
    let now = time::OffsetDateTime::now_utc();
    let at = |s: i64| {
        (now + time::Duration::seconds(s))
            .format(&time::format_description::well_known::Rfc3339)
            .expect("a time")
    };
    let plans: Vec<String> = (0..5)
        .map(|i| {
            format!(
                r#"{{"ue_id": "u{i}", "waypoints": [
                {{"x": 100, "y": 100, "z": 40, "time": "{}"}},
                {{"x": 900, "y": 100, "z": 40, "time": "{}"}}]}}"#,
                at(0),
                at(600)
            )
        })
        .collect();
    let (code, body) = crate::common::request(
        &roomy.http,
        hyper::Method::POST,
        "/a1-ei/v1/ei-jobs/j/results",
        format!("[{}]", plans.join(",")).into_bytes(),
    )
    .await;
    assert_eq!(code, 204, "{body}");
    let refused = "uav_handover_plans_refused_total{reason=\"sessions\"}";
    let held = |x: &crate::common::Running| x.metric("uav_handover_flight_plans");
    until(
        Duration::from_secs(10),
        "r2 holding what fits",
        async || held(&small) == 3.0 && small.metric(refused) == 2.0,
    )
    .await;
    assert_eq!(held(&roomy), 5.0);
    // Past a retry period with no room freed: not tried, nor counted, again.
    tokio::time::sleep(Duration::from_secs(6)).await;
    assert_eq!(held(&small), 3.0);
    assert_eq!(
        small.metric(refused),
        2.0,
        "the two that did not fit, counted once"
    );
    // Room for one freed on r2 (a UAV deleted through r1, so everywhere): the refused plans
    // are tried again, one stored, the other refused again and not counted again.
    let delete = async |ue: &str| {
        let (code, _) = crate::common::request(
            &roomy.http,
            hyper::Method::DELETE,
            &format!("/v1/uavs/{ue}"),
            vec![],
        )
        .await;
        assert_eq!(code, 204, "DELETE {ue}");
    };
    let has = |ue: &str| small.shared.session_view(ue).is_some();
    delete("u0").await;
    let took = until(Duration::from_secs(20), "r2 taking u3", async || has("u3")).await;
    assert!(!has("u4") && held(&small) == 3.0);
    assert_eq!(
        small.metric(refused),
        2.0,
        "u4 refused again, not counted again"
    );
    // Room for the last.
    delete("u1").await;
    until(Duration::from_secs(20), "r2 taking u4", async || has("u4")).await;
    assert!(["u2", "u3", "u4"].iter().all(|ue| has(ue)));
    assert_eq!((held(&roomy), held(&small)), (3.0, 3.0));
    assert_eq!(small.metric(refused), 2.0, "each refusal counted once");
    eprintln!(
        "replicas: plans refused by a replica's limits stored there {took:?} after room was freed"
    );
    roomy.stop().await;
    small.stop().await;
}

/// The xApp configuration of replica `id` over the emulator's E2T at `e2t` and the Redis at
/// `redis`: greedy, leases of 1 s renewed every 200 ms.
fn replica_config(id: &str, e2t: &str, redis: &str) -> uav_handover::xapp::XappConfig {
    replica_config_with(id, e2t, redis, "greedy")
}

/// [`replica_config`] with `policy`.
fn replica_config_with(
    id: &str,
    e2t: &str,
    redis: &str,
    policy: &str,
) -> uav_handover::xapp::XappConfig {
    uav_handover::xapp::XappConfig {
        e2t_address: Some(e2t.into()),
        topo_address: Some(e2t.into()),
        redis_address: Some(redis.into()),
        replica_id: Some(id.into()),
        lease_ttl_ms: 1000,
        lease_margin_ms: 200,
        lease_round_ms: 200,
        redis_timeout_ms: 300,
        map_sync_ms: 200,
        map_base_ms: 2000,
        // The fleet's counters synced several times a flight.
        state_snapshot_ms: 200,
        ..crate::common::policy(policy)
    }
}

/// Waits until `f` holds, at most `within`; how long it took.
async fn until(within: Duration, what: &str, mut f: impl AsyncFnMut() -> bool) -> Duration {
    let t = Instant::now();
    while !f().await {
        assert!(t.elapsed() < within, "{what}: not within {within:?}");
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    t.elapsed()
}

/// One metric sample of the xApp serving HTTP at `http` (`None`: it did not answer).
async fn metric_at(http: &str, name: &str) -> Option<f64> {
    let (code, _) =
        crate::common::try_request(http, hyper::Method::GET, "/ric/v1/health/alive", Vec::new())
            .await
            .ok()?;
    if code != 200 {
        return None;
    }
    let text = metrics_text(http).await?;
    Some(uav_handover::wire::prometheus::sample(&text, name).unwrap_or(0.0))
}

/// The `/metrics` text of the xApp at `http`.
async fn metrics_text(http: &str) -> Option<String> {
    use http_body_util::{BodyExt, Empty};
    let client = hyper_util::client::legacy::Client::builder(hyper_util::rt::TokioExecutor::new())
        .build_http::<Empty<hyper::body::Bytes>>();
    let resp = client
        .get(format!("http://{http}/metrics").parse().ok()?)
        .await
        .ok()?;
    let body = resp.into_body().collect().await.ok()?.to_bytes();
    String::from_utf8(body.to_vec()).ok()
}

/// The UEs each replica decided on (reports counted in its session).
fn reported_here(x: &crate::common::Running, uavs: usize) -> BTreeSet<String> {
    (1..=uavs)
        .map(|u| u.to_string())
        .filter(|ue| {
            x.shared
                .session_view(ue)
                .is_some_and(|v| v.stats.reports > 0)
        })
        .collect()
}

/// Where the episodes differ from the offline ones, and the replicas' refusals: a failure's
/// explanation.
fn differences(
    r: &uav_handover::emulator::EmulatorReport,
    offline: &[uav_handover::sim::Kpis],
    xs: &[crate::common::Running],
) -> String {
    let diff: Vec<String> = r
        .uavs
        .iter()
        .zip(offline)
        .filter(|(u, k)| u.kpis.handovers != k.handovers || u.kpis.outage_steps != k.outage_steps)
        .map(|(u, k)| {
            format!(
                "UE {}: handovers {} vs {}, outage {} vs {}",
                u.ue_id, u.kpis.handovers, k.handovers, u.kpis.outage_steps, k.outage_steps
            )
        })
        .collect();
    let why: Vec<String> = xs
        .iter()
        .map(|x| {
            uav_handover::xapp::metrics::render(&x.shared.registry)
                .lines()
                .filter(|l| {
                    !l.starts_with('#')
                        && !l.ends_with(" 0")
                        && (l.contains("failed")
                            || l.contains("suppressed")
                            || l.contains("invalid"))
                })
                .collect::<Vec<_>>()
                .join("; ")
        })
        .collect();
    format!("{}\nreplicas: {}", diff.join("\n"), why.join(" | "))
}

/// Waits until every replica of `xs` counts them all live; their HTTP endpoints.
async fn all_live(xs: &[crate::common::Running]) -> Vec<String> {
    let n = xs.len() as f64;
    until(Duration::from_secs(10), "every replica live", async || {
        xs.iter()
            .all(|x| x.metric("uav_handover_replicas_live") == n)
    })
    .await;
    xs.iter().map(|x| x.http.clone()).collect()
}

/// Starts a paced flight of `uavs` UAVs (one per path, 1200 steps) against the replicas at
/// `http` over the emulator's E2T `ep`; the offline twin's KPIs, and the flight's task.
#[allow(clippy::type_complexity)]
fn fly_in_background(
    http: &[String],
    uavs: usize,
    ep: uav_handover::emulator::RicEndpoint,
    policy: uav_handover::policy::PolicyKind,
) -> (
    Vec<uav_handover::sim::Kpis>,
    tokio::task::JoinHandle<
        Result<uav_handover::emulator::EmulatorReport, uav_handover::emulator::EmulatorError>,
    >,
) {
    use uav_handover::policy::Artefacts;
    let o = crate::common::fleet(&http.join(","), (0..uavs).collect(), 1200);
    let s = uav_handover::scenario::Scenario::default_scenario();
    let offline = uav_handover::emulator::offline_kpis(&s, &o, policy, &Artefacts::none())
        .expect("offline twin");
    fn quiet(_: usize, _: usize) {}
    let flight = tokio::spawn(async move {
        let s = uav_handover::scenario::Scenario::default_scenario();
        uav_handover::emulator::run(&s, o, ep, CancellationToken::new(), &quiet).await
    });
    (offline, flight)
}

/// Flies `o` against the emulator's front `ep` (the default scenario).
async fn fly(
    o: uav_handover::emulator::EmulatorOptions,
    ep: uav_handover::emulator::RicEndpoint,
) -> uav_handover::emulator::EmulatorReport {
    let s = uav_handover::scenario::Scenario::default_scenario();
    uav_handover::emulator::run(&s, o, ep, CancellationToken::new(), &|_, _| {})
        .await
        .expect("flight")
}

/// The E2 nodes the replicas `xs` hold, summed.
fn nodes_held(xs: &[crate::common::Running]) -> f64 {
    xs.iter()
        .map(|x| x.metric("uav_handover_replica_nodes_held"))
        .sum()
}

/// Per UE, the session counters of the replica that decided on it last (the one counting
/// the most reports: each takes up the record of the one before) against the emulator's: the
/// UEs whose handovers differ, and the reports those sessions count, summed.
fn session_counts(
    r: &uav_handover::emulator::EmulatorReport,
    xs: &[crate::common::Running],
) -> (Vec<String>, u64) {
    let mut reports = 0;
    let off = r
        .uavs
        .iter()
        .filter_map(|u| {
            let Some(last) = xs
                .iter()
                .filter_map(|x| x.shared.session_view(&u.ue_id))
                .map(|v| v.stats)
                .max_by_key(|s| s.reports)
            else {
                return Some(format!("UE {}: no session", u.ue_id));
            };
            reports += last.reports;
            (last.handovers != u64::from(u.kpis.handovers)).then(|| {
                format!(
                    "UE {}: handovers {} (emulator {})",
                    u.ue_id, last.handovers, u.kpis.handovers
                )
            })
        })
        .collect();
    (off, reports)
}

/// The replicas' `session_records_total`, by outcome, summed.
fn session_record_counts(xs: &[crate::common::Running]) -> String {
    let mut by: std::collections::BTreeMap<String, f64> = Default::default();
    for x in xs {
        let text = uav_handover::xapp::metrics::render(&x.shared.registry);
        for l in text
            .lines()
            .filter(|l| l.starts_with("uav_handover_session_records_total{"))
        {
            let outcome = l.split('"').nth(1).unwrap_or("?").to_string();
            let v: f64 = l
                .rsplit(' ')
                .next()
                .and_then(|v| v.parse().ok())
                .unwrap_or(0.0);
            *by.entry(outcome).or_default() += v;
        }
    }
    let parts: Vec<String> = by.iter().map(|(k, v)| format!("{k} {v}")).collect();
    format!("session records: {}", parts.join(", "))
}

/// The durable counters the fleet's totals are checked on: (registered name, exported name).
const FLEET_CHECKED: [(&str, &str); 5] = [
    (
        "handover_commands_sent",
        "uav_handover_handover_commands_sent_total",
    ),
    (
        "handover_commands_acknowledged",
        "uav_handover_handover_commands_acknowledged_total",
    ),
    (
        "ue_reports_received",
        "uav_handover_ue_reports_received_total",
    ),
    ("ue_decisions", "uav_handover_ue_decisions_total"),
    ("outage_reports", "uav_handover_outage_reports_total"),
];

/// Waits (up to 10 s) until the fleet's counters in the Redis at `url` are, for each of
/// [`FLEET_CHECKED`], the sum over the replicas `xs` plus `gone` (counted by replicas no longer
/// in `xs`, by registered name; absent: none), and every replica's `fleet_counts` says so;
/// the totals, by registered name. Panics naming the counters that differ.
async fn fleet_in_step(
    url: &str,
    xs: &[crate::common::Running],
    gone: &[(&str, u64)],
) -> std::collections::BTreeMap<String, u64> {
    use uav_handover::replica::counters::FleetCounters;
    let redis = Arc::new(Redis::open(url, Duration::from_secs(1)).expect("a redis URL"));
    let reader = FleetCounters::new(redis, NS, "test/reader");
    let started = Instant::now();
    loop {
        let totals: std::collections::BTreeMap<String, u64> =
            reader.totals().await.expect("redis").into_iter().collect();
        let off: Vec<String> = FLEET_CHECKED
            .iter()
            .filter_map(|(name, exported)| {
                let own: f64 = xs.iter().map(|x| x.metric(exported)).sum();
                let extra = gone.iter().find(|(n, _)| n == name).map_or(0, |(_, v)| *v);
                let want = own as u64 + extra;
                let got = totals.get(*name).copied().unwrap_or(0);
                let gauge = format!("uav_handover_fleet_counts{{counter=\"{name}\"}}");
                let shown: Vec<f64> = xs.iter().map(|x| x.metric(&gauge)).collect();
                (got != want || shown.iter().any(|&g| g as u64 != got))
                    .then(|| format!("{name}: redis {got}, replicas' sum {want}, shown {shown:?}"))
            })
            .collect();
        if off.is_empty() {
            return totals;
        }
        assert!(
            started.elapsed() < Duration::from_secs(10),
            "the fleet's counters: {off:?}"
        );
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
}

/// The RIC the replicas reach their E2 nodes through (the emulator plays either).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Over {
    /// SD-RAN's E2T (gRPC) and onos-topo.
    E2t,
    /// O-RAN SC: e2term over RMR with E2AP, the subscription and E2 managers' REST.
    OranSc,
}

/// The emulator's front, bound (not yet serving), and what a replica's configuration needs
/// of it.
struct Front {
    ep: uav_handover::emulator::RicEndpoint,
    /// E2T's address, or O-RAN SC's REST address (subscription and E2 managers).
    addr: String,
    /// O-RAN SC: e2term's RMR address, and the directory of the topology file.
    rmr: String,
    topology: Option<(tempfile::TempDir, std::path::PathBuf)>,
}

impl Front {
    async fn bind(over: Over) -> Self {
        match over {
            Over::E2t => {
                let ep = uav_handover::emulator::e2t::E2tEndpoint::bind("127.0.0.1:0")
                    .await
                    .expect("bind E2T");
                let addr = ep.local_addr().expect("addr").to_string();
                Front {
                    ep: ep.into(),
                    addr,
                    rmr: String::new(),
                    topology: None,
                }
            }
            Over::OranSc => {
                let ep = uav_handover::emulator::oransc::OranScEndpoint::bind(
                    "127.0.0.1:0",
                    "127.0.0.1:0",
                )
                .await
                .expect("bind O-RAN SC");
                let dir = tempfile::tempdir().expect("a directory");
                let (_, path) = crate::common::oran_sc_topology(dir.path());
                let addr = ep.http_addr().expect("addr").to_string();
                let rmr = ep.rmr_addr().to_string();
                Front {
                    ep: ep.into(),
                    addr,
                    rmr,
                    topology: Some((dir, path)),
                }
            }
        }
    }

    /// Replica `id`'s configuration (as [`replica_config_with`]) over this front.
    fn config(&self, id: &str, redis: &str, policy: &str) -> uav_handover::xapp::XappConfig {
        let c = replica_config_with(id, &self.addr, redis, policy);
        let Some((_, path)) = &self.topology else {
            return c;
        };
        uav_handover::xapp::XappConfig {
            ric: uav_handover::xapp::config::Ric::OranSc,
            e2t_address: None,
            topo_address: None,
            oran_sc_submgr: Some(self.addr.clone()),
            oran_sc_e2mgr: Some(self.addr.clone()),
            oran_sc_client_host: Some("127.0.0.1".into()),
            oran_sc_notify_listen: "127.0.0.1:0".into(),
            oran_sc_pacing: true,
            oran_sc_audit_ms: 200,
            rmr_listen: "127.0.0.1:0".into(),
            rmr_e2term: Some(self.rmr.clone()),
            topology_file: Some(path.clone()),
            ..c
        }
    }

    /// The arguments and environment of a `serve` process over this front.
    fn serve_args(&self) -> (Vec<String>, Vec<(String, String)>) {
        match &self.topology {
            None => (vec!["--e2t".into(), self.addr.clone()], Vec::new()),
            Some((_, path)) => {
                let env = [
                    ("RIC", "oran-sc".to_string()),
                    ("ORAN_SC_SUBMGR", self.addr.clone()),
                    ("ORAN_SC_E2MGR", self.addr.clone()),
                    ("ORAN_SC_CLIENT_HOST", "127.0.0.1".into()),
                    ("ORAN_SC_NOTIFY_LISTEN", "127.0.0.1:0".into()),
                    ("ORAN_SC_PACING", "true".into()),
                    ("ORAN_SC_AUDIT_MS", "200".into()),
                    ("RMR_LISTEN", "127.0.0.1:0".into()),
                    ("RMR_E2TERM", self.rmr.clone()),
                    ("TOPOLOGY_FILE", path.display().to_string()),
                ];
                let env = env
                    .into_iter()
                    .map(|(k, v)| (format!("UAV_HANDOVER_{k}"), v))
                    .collect();
                (Vec::new(), env)
            }
        }
    }
}

/// Replicas `ids` (in this process) over a front of `over`, bound for the flight.
async fn replicas_over(
    over: Over,
    ids: &[&str],
    redis: &str,
    policy: &str,
) -> (Vec<crate::common::Running>, Front) {
    let front = Front::bind(over).await;
    let mut xs = Vec::new();
    for id in ids {
        xs.push(crate::common::start(front.config(id, redis, policy), None).await);
    }
    (xs, front)
}

/// [`replicas_over`] E2T: the replicas, the bound E2T and its address.
async fn replicas_over_e2t(
    ids: &[&str],
    redis: &str,
    policy: &str,
) -> (
    Vec<crate::common::Running>,
    uav_handover::emulator::RicEndpoint,
    String,
) {
    let (xs, front) = replicas_over(Over::E2t, ids, redis, policy).await;
    (xs, front.ep, front.addr)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn three_replicas_share_the_nodes_and_their_uavs_fly_the_offline_episodes() {
    let _watchdog = crate::common::Watchdog::arm(
        "three_replicas_share_the_nodes_and_their_uavs_fly_the_offline_episodes",
        Duration::from_secs(240),
    );
    fly_three_replicas(uav_handover::policy::PolicyKind::Greedy, Over::E2t).await;
}

/// The same over O-RAN SC: each replica subscribes through the subscription manager to the
/// nodes whose leases it holds, over its own RMR port, and a UAV handed to a node another
/// replica holds is decided on there.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn three_replicas_over_oran_sc_share_the_nodes_and_their_uavs_fly_the_offline_episodes() {
    let _watchdog = crate::common::Watchdog::arm(
        "three_replicas_over_oran_sc_share_the_nodes_and_their_uavs_fly_the_offline_episodes",
        Duration::from_secs(240),
    );
    fly_three_replicas(uav_handover::policy::PolicyKind::Greedy, Over::OranSc).await;
}

/// A3 keeps a memory (its time-to-trigger timer) that does not move with a UE; a UE moves to
/// another replica only through a handover, which ends the timer on either side: the
/// episodes are still the offline ones.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn three_replicas_fly_a3_the_offline_episodes_as_each_handover_ends_its_timer() {
    let _watchdog = crate::common::Watchdog::arm(
        "three_replicas_fly_a3_the_offline_episodes_as_each_handover_ends_its_timer",
        Duration::from_secs(240),
    );
    fly_three_replicas(uav_handover::policy::PolicyKind::A3, Over::E2t).await;
}

/// Three replicas fly 10 UAVs under `policy`: nodes spread, counters summed = ground truth,
/// every episode the offline one, plans and the map shared.
async fn fly_three_replicas(policy: uav_handover::policy::PolicyKind, over: Over) {
    use uav_handover::emulator;
    use uav_handover::policy::Artefacts;
    let Some(redis) = RedisServer::start() else {
        return;
    };
    let (xs, front) = replicas_over(over, &["r1", "r2", "r3"], &redis.url(), policy.as_str()).await;
    let ep = front.ep;
    // Every replica counts the three live before the nodes are listed: they split them at
    // once instead of the first taking all and giving them back.
    let http = all_live(&xs).await;
    let uavs = 10;
    let o = crate::common::fleet(&http.join(","), (0..uavs).collect(), 600);
    let s = uav_handover::scenario::Scenario::default_scenario();
    let twin = emulator::fleet::offline_episodes(&s, &o, policy, &Artefacts::none(), true)
        .expect("offline twin");
    let offline: Vec<_> = twin.iter().map(|e| e.kpis).collect();
    let commands = Redis::open(&redis.url(), Duration::from_secs(1)).expect("a redis URL");
    let processed = async || -> u64 {
        let info: String = commands
            .run("INFO stats", redis::cmd("INFO").arg("stats"))
            .await
            .expect("INFO stats");
        info.lines()
            .find_map(|l| l.strip_prefix("total_commands_processed:"))
            .and_then(|v| v.trim().parse().ok())
            .expect("total_commands_processed")
    };
    let before = processed().await;
    let r = fly(o, ep).await;
    let redis_commands = processed().await - before;
    let held: Vec<f64> = xs
        .iter()
        .map(|x| x.metric("uav_handover_replica_nodes_held"))
        .collect();
    let mut sorted = held.clone();
    sorted.sort_by(f64::total_cmp);
    assert_eq!(
        sorted,
        [1.0, 2.0, 2.0],
        "5 nodes over 3 replicas ({over:?}): {held:?}"
    );
    assert!(
        r.handovers_applied > 0,
        "{policy} hands over on these paths"
    );
    assert!(
        r.ground_truth_match,
        "handovers acknowledged, summed over the replicas, {} = applied {}",
        r.xapp_acknowledged, r.handovers_applied
    );
    assert_eq!(
        uav_handover::emulator::report::agreeing(&r.uavs, &offline),
        uavs,
        "every UAV's episode equals the offline evaluator's: {}",
        differences(&r, &offline, &xs)
    );
    // UAVs were handed between replicas: some were decided on by two or three.
    let seen: Vec<BTreeSet<String>> = xs.iter().map(|x| reported_here(x, uavs)).collect();
    let moved = (1..=uavs)
        .filter(|u| seen.iter().filter(|s| s.contains(&u.to_string())).count() > 1)
        .count();
    assert!(moved > 0, "no UAV moved between replicas: {seen:?}");
    // Each UE's session counters moved with it from replica to replica: those of the one
    // that decided on it last are the emulator's, exact.
    let (off, reports) = session_counts(&r, &xs);
    assert!(off.is_empty(), "session counters: {off:?}");
    assert_eq!(
        reports, r.ue_reports_sent,
        "the UEs' sessions count every report"
    );
    eprintln!(
        "three replicas ({policy}, {over:?}): {}",
        session_record_counts(&xs)
    );
    // Each replica's reports counted once: their sum is what the emulator sent.
    let reports: f64 = xs
        .iter()
        .map(|x| x.metric("uav_handover_ue_reports_received_total"))
        .sum();
    assert_eq!(reports as u64, r.ue_reports_sent);
    // The plans posted to one replica were taken by the others.
    for x in &xs {
        assert_eq!(
            x.shared.session_count(),
            uavs,
            "every replica holds every UAV's plan"
        );
        assert!(x.metric("uav_handover_plans_from_replicas_total") > 0.0);
    }
    // Every command was claimed in Redis; an acknowledged one's claim stays until it expires,
    // but names the cell the UE went to, which frees it: no decision was held back by
    // another's claim. At most one claim a UE.
    let claims = commands
        .keys("SCAN", &format!("{{{NS}}},cmd:*"))
        .await
        .expect("SCAN");
    assert!(!claims.is_empty() && claims.len() <= uavs, "{claims:?}");
    let claimed: f64 = xs
        .iter()
        .map(|x| {
            let text = uav_handover::xapp::metrics::render(&x.shared.registry);
            text.lines()
                .filter(|l| l.starts_with("uav_handover_command_claims_total{outcome=\"claimed\"}"))
                .filter_map(|l| l.rsplit(' ').next()?.parse::<f64>().ok())
                .sum::<f64>()
        })
        .sum();
    let sent: f64 = xs
        .iter()
        .map(|x| x.metric("uav_handover_handover_commands_sent_total"))
        .sum();
    assert!(sent > 0.0);
    assert_eq!(claimed, sent, "every command sent was claimed first");
    for x in &xs {
        let held_back = uav_handover::xapp::metrics::render(&x.shared.registry)
            .lines()
            .any(|l| l.contains("claimed-elsewhere") && !l.ends_with(" 0"));
        assert!(!held_back, "a paced decision held back by a claim");
    }
    // One radio map from every replica's reports: each report mapped by one replica is in
    // every replica's map once, and the three maps are one, bit for bit.
    let mapped: f64 = xs
        .iter()
        .map(|x| x.metric("uav_handover_map_reports_total"))
        .sum();
    assert!(mapped > 0.0);
    let map_reports = |x: &crate::common::Running| {
        uav_handover::radio::map::RadioMap::from_json(&x.shared.map_json(), None)
            .expect("a map")
            .reports()
    };
    let synced = until(
        Duration::from_secs(10),
        "every map holding every report",
        async || xs.iter().all(|x| map_reports(x) == mapped as u64),
    )
    .await;
    let maps: Vec<String> = xs.iter().map(|x| x.shared.map_json()).collect();
    assert!(
        maps.iter().all(|m| *m == maps[0]),
        "the replicas' maps differ"
    );
    for x in &xs {
        assert!(x.metric("uav_handover_map_reports_from_replicas_total") > 0.0);
    }
    // The fleet's counters in Redis: every replica's counts added once, exact.
    let fleet = fleet_in_step(&redis.url(), &xs, &[]).await;
    assert_eq!(
        fleet.get("handover_commands_acknowledged").copied(),
        Some(r.handovers_applied),
        "the fleet's acknowledgements are the handovers applied: {fleet:?}"
    );
    assert_eq!(
        fleet.get("ue_reports_received").copied(),
        Some(r.ue_reports_sent),
        "{fleet:?}"
    );
    // Redis is off the decision path: its commands come from the lease rounds and the plan
    // reads, whatever the decisions.
    eprintln!(
        "three replicas ({policy}, {over:?}): {mapped} reports mapped, every map holding all of them {:.2} s after \
         the flight",
        synced.as_secs_f64()
    );
    eprintln!(
        "three replicas ({policy}, {over:?}): nodes held {held:?}; {moved} of {uavs} UAVs decided on by more than \
         one replica; {} handovers; {redis_commands} Redis commands over {} UE decisions in \
         {:.2} s ({:.4} a decision, {:.0} a second)",
        r.handovers_applied,
        r.xapp_ue_decisions,
        r.flight_wall_s,
        redis_commands as f64 / r.xapp_ue_decisions.max(1.0),
        redis_commands as f64 / r.flight_wall_s.max(1e-9),
    );
    for x in xs {
        x.stop().await;
    }
}

/// `serve` as replica `id` over `front`, its HTTP on `http`.
fn spawn_replica(
    id: &str,
    http: &str,
    front: &Front,
    redis: &str,
    policy: PolicyKind,
) -> std::process::Child {
    let (args, env) = front.serve_args();
    std::process::Command::new(env!("CARGO_BIN_EXE_uav-handover"))
        .args([
            "serve",
            "--policy",
            policy.as_str(),
            "--grpc-listen",
            "127.0.0.1:0",
            "--http-listen",
            http,
            "--redis",
            redis,
            "--replica-id",
            id,
        ])
        .args(args)
        .envs(env)
        .envs([
            ("UAV_HANDOVER_LEASE_TTL_MS", "1000"),
            ("UAV_HANDOVER_LEASE_MARGIN_MS", "200"),
            ("UAV_HANDOVER_LEASE_ROUND_MS", "200"),
            ("UAV_HANDOVER_REDIS_TIMEOUT_MS", "300"),
        ])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("serve")
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_replica_killed_mid_flight_has_its_nodes_taken_over_and_no_handover_is_lost_or_doubled() {
    let _watchdog = crate::common::Watchdog::arm(
        "a_replica_killed_mid_flight_has_its_nodes_taken_over_and_no_handover_is_lost_or_doubled",
        Duration::from_secs(240),
    );
    kill_one_of_three(PolicyKind::Greedy, Over::E2t).await;
}

/// The same over O-RAN SC: the killed replica deleted none of its subscriptions; the nodes'
/// new holders subscribe through the subscription manager.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_replica_killed_mid_flight_over_oran_sc_has_its_nodes_taken_over_and_loses_nothing() {
    let _watchdog = crate::common::Watchdog::arm(
        "a_replica_killed_mid_flight_over_oran_sc_has_its_nodes_taken_over_and_loses_nothing",
        Duration::from_secs(240),
    );
    kill_one_of_three(PolicyKind::Greedy, Over::OranSc).await;
}

/// A record left by an earlier plan of a UE (another flight) is not taken up by the session
/// of its new plan, which writes past it: the new flight's counters start from nothing.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_session_record_of_an_earlier_plan_is_superseded_not_taken_up() {
    use uav_handover::replica::sessions::{self, SessionRecord};
    use uav_handover::xapp::sessions::SessionStats;
    let _watchdog = crate::common::Watchdog::arm(
        "a_session_record_of_an_earlier_plan_is_superseded_not_taken_up",
        Duration::from_secs(240),
    );
    let Some(redis) = RedisServer::start() else {
        return;
    };
    let (xs, ep, _) = replicas_over_e2t(&["r1"], &redis.url(), "greedy").await;
    let http = all_live(&xs).await;
    // UE 1's record from an earlier flight, of a later generation and with more reports
    // than this flight will have.
    let conn = Redis::open(&redis.url(), Duration::from_secs(1)).expect("a redis URL");
    let old = SessionRecord {
        by: "r9/old".into(),
        serving: Some(0),
        stats: SessionStats {
            reports: 100_000,
            handovers: 5_000,
            ..Default::default()
        },
        fallback: None,
        policy: None,
        pending: None,
        generation: 3,
        plan: Some("an-earlier-flight@0".into()),
        heard_ms: None,
    };
    let _: () = conn
        .run(
            "SET",
            redis::cmd("SET")
                .arg(sessions::key(NS, "1"))
                .arg(serde_json::to_string(&old).expect("json")),
        )
        .await
        .expect("SET");
    let o = crate::common::fleet(&http.join(","), vec![0], 300);
    let r = fly(o, ep).await;
    let (off, reports) = session_counts(&r, &xs);
    assert!(off.is_empty(), "the new flight's counters: {off:?}");
    assert_eq!(
        reports, r.ue_reports_sent,
        "from nothing, not from the old record"
    );
    let counts = session_record_counts(&xs);
    for x in xs {
        x.stop().await;
    }
    let found = sessions::fetch(&conn, NS, &["1".to_string()])
        .await
        .expect("redis");
    let rec = found[0].record.as_ref().expect("the new flight's record");
    assert_eq!(rec.generation, 4, "written past the old record");
    assert_ne!(rec.plan, old.plan);
    // Its counts are the new flight's, as of its last record (the session's own are exact,
    // above; a record may miss the acknowledgements after the UE's last report when the
    // flight's end closed the streams before the stop: seen in 2 runs of 8).
    assert!(
        rec.stats.handovers <= u64::from(r.uavs[0].kpis.handovers)
            && rec.stats.reports <= r.ue_reports_sent,
        "{rec:?}; {counts}"
    );
}

/// A replica that joins mid-flight takes its share of the nodes from the others, which write
/// the records of the sessions they give up before their leases go: every UAV's episode is the
/// offline one, its handovers and reports exact.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_replica_joining_mid_flight_takes_its_share_and_every_uavs_handovers_stay_exact() {
    let _watchdog = crate::common::Watchdog::arm(
        "a_replica_joining_mid_flight_takes_its_share_and_every_uavs_handovers_stay_exact",
        Duration::from_secs(240),
    );
    let Some(redis) = RedisServer::start() else {
        return;
    };
    let policy = PolicyKind::A3;
    let (mut xs, ep, e2t) = replicas_over_e2t(&["r1", "r2"], &redis.url(), policy.as_str()).await;
    let http = all_live(&xs).await;
    let uavs = 10;
    let (offline, flight) = fly_in_background(&http, uavs, ep, policy);
    until(
        Duration::from_secs(60),
        "the flight under way",
        async || {
            xs.iter()
                .map(|x| x.metric("uav_handover_ue_decisions_total"))
                .sum::<f64>()
                > 2000.0
        },
    )
    .await;
    let joiner = crate::common::start(
        replica_config_with("r3", &e2t, &redis.url(), policy.as_str()),
        None,
    )
    .await;
    xs.push(joiner);
    let joined = Instant::now();
    let took = until(
        Duration::from_secs(20),
        "the joiner holding its share",
        async || xs[2].metric("uav_handover_replica_nodes_held") >= 1.0,
    )
    .await;
    let r = flight.await.expect("flight task").expect("flight");
    assert!(
        xs[2].metric("uav_handover_ue_decisions_total") > 0.0,
        "the joiner decided before the flight ended"
    );
    assert_eq!(
        uav_handover::emulator::report::agreeing(&r.uavs, &offline),
        uavs,
        "every UAV's episode equals the offline evaluator's through the join: {}",
        differences(&r, &offline, &xs)
    );
    // The emulator reads the acknowledgements of the replicas it was given; the joiner's are
    // counted here.
    let acked: f64 = xs
        .iter()
        .map(|x| x.metric("uav_handover_handover_commands_acknowledged_total"))
        .sum();
    assert_eq!(
        acked as u64, r.handovers_applied,
        "handovers acknowledged, summed over the three, = applied"
    );
    // Handovers and reports exact: a lease given back is deleted only once its node's task
    // has written the node's last records, so the joiner takes each session up where it was
    // left (before 2026-12-24 the lease went after a fixed margin, and a loaded machine's last
    // record could come after it: reports were then missing).
    let (off, reports) = session_counts(&r, &xs);
    assert!(off.is_empty(), "session counters: {off:?}");
    // A lease whose node's task was not done by the lease's deadline (a stalled machine) is
    // deleted then, and counted: only then may the joiner start from an earlier record.
    let late: f64 = xs
        .iter()
        .map(|x| x.metric("uav_handover_lease_give_backs_late_total"))
        .sum();
    if late == 0.0 {
        assert_eq!(
            reports, r.ue_reports_sent,
            "the UEs' sessions count every report sent through the join"
        );
    } else {
        let lag = uav_handover::replica::sessions::REPORT_LAG;
        assert!(
            reports <= r.ue_reports_sent && r.ue_reports_sent - reports < lag * uavs as u64,
            "{late} late give-backs: the sessions count {reports} reports of {}",
            r.ue_reports_sent
        );
        eprintln!(
            "a replica joining mid-flight: {late} give-backs past their deadline, {} reports \
             missing from the sessions",
            r.ue_reports_sent - reports
        );
    }
    eprintln!(
        "a replica joining mid-flight ({policy}): its share held {:.2} s after it started \
         ({:.2} s measured from the join); every episode the offline one; {}",
        took.as_secs_f64(),
        joined.elapsed().as_secs_f64(),
        session_record_counts(&xs)
    );
    for x in xs {
        x.stop().await;
    }
}

/// A3's timer runs across a takeover: the node's new holder takes the UE's session up from
/// the record the killed replica left in Redis, its timer and counters with it.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_replica_killed_mid_flight_under_a3_hands_its_uavs_timers_and_counters_to_the_next() {
    let _watchdog = crate::common::Watchdog::arm(
        "a_replica_killed_mid_flight_under_a3_hands_its_uavs_timers_and_counters_to_the_next",
        Duration::from_secs(240),
    );
    kill_one_of_three(PolicyKind::A3, Over::E2t).await;
}

/// Polls the replica at `http` until a UE it is deciding on (its report count grew since the
/// last poll) has its policy's timer running: that UE and its timer. Panics after 30 s.
async fn running_timer(http: &str) -> (String, serde_json::Value) {
    let started = Instant::now();
    let mut last: std::collections::HashMap<String, u64> = Default::default();
    loop {
        assert!(
            started.elapsed() < Duration::from_secs(30),
            "no UE of the victim ran an A3 timer"
        );
        let Ok((200, body)) =
            crate::common::try_request(http, hyper::Method::GET, "/v1/uavs", Vec::new()).await
        else {
            continue;
        };
        for v in body.as_array().into_iter().flatten() {
            let ue = v["ue_id"].as_str().unwrap_or_default().to_string();
            let reports = v["stats"]["reports"].as_u64().unwrap_or(0);
            let grew = last.get(&ue).is_some_and(|&r| reports > r);
            let timer = &v["policy_memory"]["timer"];
            if grew && !timer.is_null() {
                return (ue, timer.clone());
            }
            last.insert(ue, reports);
        }
    }
}

/// Three replicas fly 10 UAVs under `policy`; one, a process of its own, is killed with
/// `kill -9` mid-flight: its nodes are taken over within the bound, every episode is the
/// offline one, and every UE's session counters are the emulator's.
async fn kill_one_of_three(policy: PolicyKind, over: Over) {
    let Some(redis) = RedisServer::start() else {
        return;
    };
    let (xs, front) = replicas_over(over, &["r1", "r2"], &redis.url(), policy.as_str()).await;
    // The third is a process of its own, to be killed with SIGKILL.
    let victim_http = crate::common::free_addr();
    let mut victim = spawn_replica("r3", &victim_http, &front, &redis.url(), policy);
    until(Duration::from_secs(30), "three live replicas", async || {
        xs.iter()
            .all(|x| x.metric("uav_handover_replicas_live") == 3.0)
            && metric_at(&victim_http, "uav_handover_replicas_live").await == Some(3.0)
    })
    .await;
    let mut http: Vec<String> = xs.iter().map(|x| x.http.clone()).collect();
    http.push(victim_http.clone());
    let uavs = 10;
    let (offline, flight) = fly_in_background(&http, uavs, front.ep, policy);
    // Mid-flight: once the victim has decided a while, and holds nodes.
    until(Duration::from_secs(60), "the victim deciding", async || {
        metric_at(&victim_http, "uav_handover_ue_decisions_total")
            .await
            .is_some_and(|d| d > 500.0)
    })
    .await;
    let victim_nodes = metric_at(&victim_http, "uav_handover_replica_nodes_held")
        .await
        .unwrap_or(0.0);
    assert!(victim_nodes >= 1.0, "the victim holds nodes");
    // A policy with a memory: killed while it runs a timer for a UE it decides on (its
    // reports growing), so that the takeover must carry that timer.
    let timer = if policy == PolicyKind::A3 {
        Some(running_timer(&victim_http).await)
    } else {
        None
    };
    victim.kill().expect("kill -9");
    let killed = Instant::now();
    let _ = victim.wait();
    // Its nodes are taken over: the survivors hold all five.
    until(
        Duration::from_secs(10),
        "the victim's nodes taken over",
        async || nodes_held(&xs) == 5.0,
    )
    .await;
    let takeover = killed.elapsed();
    let r = flight.await.expect("flight task").expect("flight");
    assert_eq!(
        uav_handover::emulator::report::agreeing(&r.uavs, &offline),
        uavs,
        "every UAV's episode equals the offline evaluator's through the kill: no handover \
         lost or doubled: {}",
        differences(&r, &offline, &xs)
    );
    // ttl (1 s) + a round (0.2 s), and the slack of a loaded machine.
    assert!(
        takeover < Duration::from_millis(2500),
        "takeover took {takeover:?}"
    );
    // Each UE's counters moved with it: its handovers are exact; of its reports, the victim
    // took those it counted since its last record with it (fewer than REPORT_LAG a UE).
    let lag = uav_handover::replica::sessions::REPORT_LAG;
    let (off, reports) = session_counts(&r, &xs);
    assert!(off.is_empty(), "session counters: {off:?}");
    assert!(
        reports <= r.ue_reports_sent && r.ue_reports_sent - reports < lag * uavs as u64,
        "the UEs' sessions count {reports} reports of {} sent",
        r.ue_reports_sent
    );
    // The fleet's counters hold every survivor's acknowledgements and the victim's up to its
    // last sync, each once: never more than the handovers applied.
    let reader = uav_handover::replica::counters::FleetCounters::new(
        Arc::new(Redis::open(&redis.url(), Duration::from_secs(1)).expect("a redis URL")),
        NS,
        "test/reader",
    );
    let acked = async || {
        reader
            .totals()
            .await
            .expect("redis")
            .into_iter()
            .find(|(n, _)| n == "handover_commands_acknowledged")
            .map_or(0, |(_, v)| v)
    };
    let survivors: f64 = xs
        .iter()
        .map(|x| x.metric("uav_handover_handover_commands_acknowledged_total"))
        .sum();
    until(
        Duration::from_secs(10),
        "the survivors' acknowledgements in the fleet's counters",
        async || acked().await >= survivors as u64,
    )
    .await;
    let fleet_acked = acked().await;
    assert!(
        fleet_acked <= r.handovers_applied,
        "the fleet's counters hold {fleet_acked} acknowledgements of {} handovers",
        r.handovers_applied
    );
    eprintln!(
        "kill -9 of a replica holding {victim_nodes} nodes ({policy}, {over:?}, timer running at the \
         kill: {timer:?}): taken over in {:.2} s; {} handovers applied, every episode the \
         offline one; {}",
        takeover.as_secs_f64(),
        r.handovers_applied,
        session_record_counts(&xs)
    );
    for x in xs {
        x.stop().await;
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_replica_cut_off_from_redis_mid_flight_stops_commanding_before_its_nodes_are_taken() {
    let _watchdog = crate::common::Watchdog::arm(
        "a_replica_cut_off_from_redis_mid_flight_stops_commanding_before_its_nodes_are_taken",
        Duration::from_secs(240),
    );
    let Some(redis) = RedisServer::start() else {
        return;
    };
    // r3 reaches Redis through a relay that can be cut: a partition (packets unanswered, no
    // reset), while its E2T connection stays up.
    let relay = Relay::start(redis.addr.clone()).await;
    let ep = uav_handover::emulator::e2t::E2tEndpoint::bind("127.0.0.1:0")
        .await
        .expect("bind E2T");
    let e2t = ep.local_addr().expect("addr").to_string();
    let mut xs = Vec::new();
    for (id, url) in [
        ("r1", redis.url()),
        ("r2", redis.url()),
        ("r3", format!("redis://{}/", relay.addr)),
    ] {
        xs.push(crate::common::start(replica_config(id, &e2t, &url), None).await);
    }
    let http = all_live(&xs).await;
    let uavs = 10;
    let (offline, flight) = fly_in_background(&http, uavs, ep.into(), PolicyKind::Greedy);
    until(Duration::from_secs(60), "r3 deciding", async || {
        xs[2].metric("uav_handover_ue_decisions_total") > 500.0
            && xs[2].metric("uav_handover_replica_nodes_held") >= 1.0
    })
    .await;
    relay.cut.cancel();
    let cut = Instant::now();
    // Every 2 ms until the others hold all five nodes: never more than five held at once (a
    // node held twice), and r3 holds none before the others hold all.
    let mut r3_stopped = None;
    let mut worst = 0.0f64;
    let taken = loop {
        let held: Vec<f64> = xs
            .iter()
            .map(|x| x.metric("uav_handover_replica_nodes_held"))
            .collect();
        worst = worst.max(held.iter().sum());
        if held[2] == 0.0 && r3_stopped.is_none() {
            r3_stopped = Some(cut.elapsed());
        }
        if held[0] + held[1] == 5.0 {
            break cut.elapsed();
        }
        assert!(cut.elapsed() < Duration::from_secs(10), "not taken over");
        tokio::time::sleep(Duration::from_millis(2)).await;
    };
    assert!(
        worst <= 5.0,
        "{worst} nodes held at once: a node held twice"
    );
    let stopped = r3_stopped.expect("r3 stopped holding its nodes before they were taken");
    // Cut off, r3 decides no more.
    let decided = xs[2].metric("uav_handover_ue_decisions_total");
    let r = flight.await.expect("flight task").expect("flight");
    assert_eq!(xs[2].metric("uav_handover_ue_decisions_total"), decided);
    assert_eq!(
        uav_handover::emulator::report::agreeing(&r.uavs, &offline),
        uavs,
        "every UAV's episode equals the offline evaluator's through the partition: {}",
        differences(&r, &offline, &xs)
    );
    // A command r3 sent just before its leases lapsed may be executed by the node while its
    // acknowledgement is dropped with the subscription (settled as after a restart): never
    // counted twice, and at most one per UE missing.
    let missing = r.handovers_applied as f64 - r.xapp_acknowledged;
    assert!(
        (0.0..=uavs as f64).contains(&missing),
        "acknowledged {} of {} applied",
        r.xapp_acknowledged,
        r.handovers_applied
    );
    eprintln!(
        "partition: r3 cut off from Redis stopped holding its nodes {:.2} s after the cut, \
         the others held them {:.2} s after it ({:.0} ms later); never more than {worst} of 5 \
         held at once; {missing} of {} handovers applied unacknowledged",
        stopped.as_secs_f64(),
        taken.as_secs_f64(),
        (taken - stopped).as_secs_f64() * 1000.0,
        r.handovers_applied
    );
    for x in xs {
        x.stop().await;
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn redis_restarted_empty_mid_flight_stops_control_until_its_leases_are_safe_and_loses_nothing()
 {
    let _watchdog = crate::common::Watchdog::arm(
        "redis_restarted_empty_mid_flight_stops_control_until_its_leases_are_safe_and_loses_nothing",
        Duration::from_secs(240),
    );
    let Some(mut redis) = RedisServer::start() else {
        return;
    };
    let (xs, ep, _) = replicas_over_e2t(&["r1", "r2", "r3"], &redis.url(), "greedy").await;
    let xs = Arc::new(xs);
    let http = all_live(&xs).await;
    let uavs = 10;
    let (offline, flight) = fly_in_background(&http, uavs, ep, PolicyKind::Greedy);
    let decisions = |xs: &[crate::common::Running]| -> f64 {
        xs.iter()
            .map(|x| x.metric("uav_handover_ue_decisions_total"))
            .sum()
    };
    until(
        Duration::from_secs(60),
        "the flight under way",
        async || decisions(&xs) > 1000.0,
    )
    .await;
    redis.restart();
    let restarted = Instant::now();
    // Every replica stops: no node is held until its lease is safe to take again.
    until(Duration::from_secs(5), "control stopped", async || {
        xs.iter()
            .all(|x| x.metric("uav_handover_replica_nodes_held") == 0.0)
    })
    .await;
    let stopped = decisions(&xs);
    let ended_before = flight.is_finished();
    let gap = until(
        Duration::from_secs(15),
        "the nodes held again",
        async || nodes_held(&xs) == 5.0,
    )
    .await;
    let back = restarted.elapsed();
    let r = flight.await.expect("flight task").expect("flight");
    assert!(
        decisions(&xs) > stopped,
        "control came back: {stopped} decisions when it stopped, {} at the end; the flight \
         had ended before it stopped: {ended_before}",
        decisions(&xs)
    );
    assert!(
        xs.iter()
            .any(|x| x.metric("uav_handover_redis_errors_total") > 0.0),
        "the outage was counted"
    );
    assert_eq!(
        uav_handover::emulator::report::agreeing(&r.uavs, &offline),
        uavs,
        "every UAV's episode equals the offline evaluator's through the Redis restart: {}",
        differences(&r, &offline, &xs)
    );
    // ttl + 1 s of quarantine (Redis counts its uptime in whole seconds) + a round, and slack.
    assert!(
        back < Duration::from_secs(6),
        "nodes held again {back:?} after the restart"
    );
    // One replica founded the map exchange again with its map; the others loaded it: the
    // maps are one again (reports in the old log that the founder had not read are lost with
    // the old Redis, at most a sync round's).
    let mapped: f64 = xs
        .iter()
        .map(|x| x.metric("uav_handover_map_reports_total"))
        .sum();
    let one_map = until(Duration::from_secs(10), "the maps one again", async || {
        let maps: Vec<String> = xs.iter().map(|x| x.shared.map_json()).collect();
        maps.iter().all(|m| *m == maps[0])
    })
    .await;
    let held = uav_handover::radio::map::RadioMap::from_json(&xs[0].shared.map_json(), None)
        .expect("a map")
        .reports();
    assert!(
        held as f64 <= mapped,
        "{held} reports in the map, {mapped} mapped"
    );
    eprintln!(
        "Redis restarted empty mid-flight: control stopped, the nodes held again {:.2} s after \
         the restart ({:.2} s after control stopped); every episode the offline one; the \
         maps one again {:.2} s after the flight, holding {held} of the {mapped} reports mapped",
        back.as_secs_f64(),
        gap.as_secs_f64(),
        one_map.as_secs_f64()
    );
    for x in Arc::try_unwrap(xs).ok().expect("the only owner") {
        x.stop().await;
    }
}
