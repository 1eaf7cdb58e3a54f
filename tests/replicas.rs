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
async fn a_node_lease_is_held_by_one_replica_and_taken_within_its_ttl_after_its_holder_dies() {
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
async fn a_replica_cut_off_from_redis_stops_holding_before_another_takes_its_node() {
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
    // The heartbeat keys are SDL's too.
    let probe = leases(&r.url(), "probe");
    let hb: Option<String> = probe
        .redis()
        .run("GET", redis::cmd("GET").arg(sdl_key(NS, "replica:r2")))
        .await
        .expect("redis");
    assert_eq!(hb.as_deref(), Some("r2"));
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
async fn three_replicas_maps_gathered_through_redis_equal_the_one_map_of_all_reports() {
    use uav_handover::geometry::Position;
    use uav_handover::radio::map::{MapConfig, RadioMap};
    use uav_handover::replica::map::MapExchange;
    let Some(r) = RedisServer::start() else {
        return;
    };
    let redis = |_: ()| Arc::new(Redis::open(&r.url(), Duration::from_millis(300)).expect("url"));
    let new_map = || RadioMap::new(MapConfig::default(), 3, "net-1");
    // 3,000 reports over a few squares, each seen by one of three replicas.
    let mut all = new_map();
    let mut own = [new_map(), new_map(), new_map()];
    let mut x: u64 = 0x2545_f491_4f6c_dd1d;
    for _ in 0..3000 {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        let p = Position::new((x % 11) as f64, ((x >> 8) % 3) as f64, 30.0);
        let m = [
            ((x >> 16) % 3000) as f64 / 41.0 - 40.0,
            ((x >> 28) % 3000) as f64 / 43.0 - 40.0,
            if x % 7 == 0 {
                f64::NAN
            } else {
                ((x >> 40) % 3000) as f64 / 47.0 - 40.0
            },
        ];
        all.add(&p, &m);
        own[((x >> 52) % 3) as usize].add(&p, &m);
    }
    let ex: Vec<MapExchange> = ["r1", "r2", "r3"]
        .iter()
        .map(|me| MapExchange::new(redis(()), "uav-handover", me, Duration::from_secs(60)))
        .collect();
    for (e, m) in ex.iter().zip(&own) {
        e.publish(m).await.expect("published");
    }
    // A contribution of another network (a replica of another scenario) is left out, named.
    let stray = MapExchange::new(redis(()), "uav-handover", "stray", Duration::from_secs(60));
    stray
        .publish(&RadioMap::new(MapConfig::default(), 3, "net-2"))
        .await
        .expect("published");
    for (e, m) in ex.iter().zip(&own) {
        let g = e.gather(m).await.expect("gathered");
        assert_eq!(g.merged.len(), 2, "{:?}", g.merged);
        assert_eq!(g.skipped.len(), 1);
        assert_eq!(g.skipped[0].0, "stray");
        assert_eq!(g.map.to_json(), all.to_json(), "bit for bit");
    }
    // In SDL's layout.
    let n: i64 = ex[0]
        .redis()
        .run("EXISTS", redis::cmd("EXISTS").arg("{uav-handover},map:r2"))
        .await
        .expect("redis");
    assert_eq!(n, 1);
}
