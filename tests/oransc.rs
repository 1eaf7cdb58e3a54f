//! The xApp on O-RAN SC's RIC: the emulator plays e2term (RMR, E2AP), the subscription manager
//! and the E2 manager (`emulator::oransc`); the xApp subscribes through the manager's REST API
//! and the closed loop over RMR is still the offline evaluator's episode, through node drops
//! too (the twins of `e2t.rs`' first two tests).

use crate::common;

use uav_handover::e2::CellTable;
use uav_handover::emulator::{self, EmulatorOptions, oransc::OranScEndpoint};
use uav_handover::policy::{Artefacts, PolicyKind};
use uav_handover::scenario::Scenario;
use uav_handover::xapp::config::Ric;

/// An xApp pointed at a bound emulator of O-RAN SC (its topology file written to `dir`), and
/// the options flying against it.
async fn over_oran_sc(
    policy: &str,
    paths: Vec<usize>,
    steps: usize,
    dir: &tempfile::TempDir,
) -> (common::Running, OranScEndpoint, EmulatorOptions) {
    over_oran_sc_on(policy, paths, steps, dir, "127.0.0.1:0").await
}

/// [`over_oran_sc`], the xApp's RMR data port on `rmr_listen`.
async fn over_oran_sc_on(
    policy: &str,
    paths: Vec<usize>,
    steps: usize,
    dir: &tempfile::TempDir,
    rmr_listen: &str,
) -> (common::Running, OranScEndpoint, EmulatorOptions) {
    let ep = OranScEndpoint::bind("127.0.0.1:0", "127.0.0.1:0")
        .await
        .unwrap();
    let (_, path) = common::oran_sc_topology(dir.path());
    let rest = ep.http_addr().unwrap().to_string();
    let config = uav_handover::xapp::XappConfig {
        ric: Ric::OranSc,
        oran_sc_submgr: Some(rest.clone()),
        oran_sc_e2mgr: Some(rest),
        oran_sc_client_host: Some("127.0.0.1".into()),
        oran_sc_notify_listen: "127.0.0.1:0".into(),
        oran_sc_pacing: true,
        oran_sc_audit_ms: 50,
        rmr_listen: rmr_listen.into(),
        rmr_e2term: Some(ep.rmr_addr().to_string()),
        topology_file: Some(path),
        ..common::policy(policy)
    };
    let x = common::start(config, None).await;
    let o = common::e2t_fleet(&x, paths, steps);
    (x, ep, o)
}

async fn fly(o: EmulatorOptions, ep: OranScEndpoint) -> emulator::EmulatorReport {
    emulator::run(
        &Scenario::default_scenario(),
        o,
        ep,
        tokio_util::sync::CancellationToken::new(),
        &|_, _| {},
    )
    .await
    .unwrap()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_closed_loop_over_rmr_with_e2ap_is_the_offline_episode() {
    let dir = tempfile::tempdir().unwrap();
    let (x, ep, o) = over_oran_sc("greedy", vec![4, 0, 7], 1200, &dir).await;
    let s = Scenario::default_scenario();
    let offline = emulator::offline_kpis(&s, &o, PolicyKind::Greedy, &Artefacts::none()).unwrap();
    let r = fly(o, ep).await;
    assert!(r.handovers_applied > 0, "greedy hands over on path 4");
    assert!(
        r.ground_truth_match,
        "acknowledged {} applied {}",
        r.xapp_acknowledged, r.handovers_applied
    );
    assert_eq!(emulator::report::agreeing(&r.uavs, &offline), 3);
    assert_eq!(x.metric("uav_handover_unknown_ue_reports_total"), 0.0);
    assert_eq!(x.metric("uav_handover_connected_e2_nodes"), 5.0);
    assert_eq!(x.shared.session_count(), 3);
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn dropped_nodes_are_subscribed_again_through_the_manager_and_lose_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let (x, ep, mut o) = over_oran_sc("greedy", (0..6).collect(), 600, &dir).await;
    o.faults.drop_every = Some(40);
    let s = Scenario::default_scenario();
    let offline = emulator::offline_kpis(&s, &o, PolicyKind::Greedy, &Artefacts::none()).unwrap();
    let r = fly(o, ep).await;
    assert!(r.ground_truth_match);
    assert_eq!(
        emulator::report::agreeing(&r.uavs, &offline),
        6,
        "every UAV's episode equals the offline evaluator's despite the drops"
    );
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_emulated_subscription_manager_refuses_a_bad_request_naming_the_field() {
    let ep = OranScEndpoint::bind("127.0.0.1:0", "127.0.0.1:0")
        .await
        .unwrap();
    let rest = ep.http_addr().unwrap().to_string();
    let s = Scenario::default_scenario();
    let layout = emulator::node_cells(emulator::options::NodeLayout::PerCell, s.cells.len());
    let (tx, _rx) = tokio::sync::mpsc::unbounded_channel();
    let server = emulator::oransc::OranScServer::start(ep, &layout, CellTable::new(&s), false, tx)
        .await
        .unwrap();
    let (code, body) =
        common::request(&rest, hyper::Method::GET, "/v1/nodeb/states", Vec::new()).await;
    assert_eq!(code, 200);
    assert_eq!(body.as_array().map(Vec::len), Some(5));
    let bad = br#"{"ClientEndpoint": {"Host": "x", "HTTPPort": 1, "RMRPort": 2}, "Meid": "gnb_001_001_00000001",
        "RANFunctionID": "two", "SubscriptionDetails": []}"#;
    let r = common::try_request(
        &rest,
        hyper::Method::POST,
        "/ric/v1/subscriptions",
        bad.to_vec(),
    )
    .await;
    let (code, body) = r.unwrap_or((0, serde_json::Value::Null));
    assert_eq!(code, 400, "RANFunctionID is not an integer");
    assert!(
        body["error"]
            .as_str()
            .unwrap_or("")
            .contains("RANFunctionID"),
        "{body}"
    );
    server.shutdown(std::time::Duration::from_secs(1)).await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn hostile_rmr_frames_mid_flight_end_their_connection_or_are_counted_and_lose_nothing() {
    use tokio::io::AsyncWriteExt;
    use uav_handover::rmr::{Message, mtype};
    // A free port for the xApp's RMR (bound, then let go).
    let rmr = common::free_addr();
    let dir = tempfile::tempdir().unwrap();
    let (x, ep, o) = over_oran_sc_on("greedy", vec![4, 0, 7], 600, &dir, &rmr).await;
    let s = Scenario::default_scenario();
    let offline = emulator::offline_kpis(&s, &o, PolicyKind::Greedy, &Artefacts::none()).unwrap();
    let flight = tokio::spawn(fly(o, ep));
    // Once the xApp follows every node (mid-flight: the plans are posted after that).
    for _ in 0..500 {
        if x.metric("uav_handover_connected_e2_nodes") == 5.0 {
            break;
        }
        tokio::time::sleep(std::time::Duration::from_millis(5)).await;
    }
    // A length that cannot be a frame: that connection ends.
    if let Ok(mut c) = tokio::net::TcpStream::connect(&rmr).await {
        let _ = c.write_all(&[0xff; 60]).await;
    }
    // Well-framed RMR, not E2AP, for every node on subscription 1; and an answer of garbage.
    let mut c = tokio::net::TcpStream::connect(&rmr).await.unwrap();
    for i in 0..5 {
        for t in [mtype::RIC_INDICATION, mtype::RIC_CONTROL_ACK] {
            let mut m = Message::new(t, b"not E2AP".to_vec());
            m.meid = uav_handover::e2::oransc::inventory_name(i);
            m.sub_id = 1;
            c.write_all(&m.encode().unwrap()).await.unwrap();
        }
    }
    let r = flight.await.unwrap();
    assert!(r.ground_truth_match);
    assert_eq!(emulator::report::agreeing(&r.uavs, &offline), 3);
    assert!(
        x.metric("uav_handover_protocol_errors_total{reason=\"undecodable-indication\"}") >= 1.0,
        "the garbage indication was counted"
    );
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_node_that_joins_the_e2_manager_later_is_followed_and_one_that_leaves_let_go() {
    joins_and_leaves(None).await;
}

/// The same as one of several replicas (`redis_address`): the node's lease is taken once the
/// E2 manager lists it, and the listing is asked again every `topology_refresh_ms` however
/// often the lease rounds (here twice as often) renew the leases.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_node_that_joins_later_is_followed_by_a_replica_whose_leases_renew_meanwhile() {
    let Some(redis) = common::redis_server::RedisServer::start() else {
        return;
    };
    joins_and_leaves(Some(redis.url())).await;
}

/// A node connects to the E2 manager after the xApp started, and later disconnects: followed,
/// then let go (its subscription deleted). `redis`: as one replica over that Redis.
async fn joins_and_leaves(redis: Option<String>) {
    use std::sync::{Arc, Mutex};
    use uav_handover::e2::oransc::{e2mgr, inventory_name};
    // The emulator's subscription manager, and an E2 manager the test controls: it lists the
    // first `n` nodes as connected, the others as disconnected.
    let ep = OranScEndpoint::bind("127.0.0.1:0", "127.0.0.1:0")
        .await
        .unwrap();
    let rest = ep.http_addr().unwrap().to_string();
    let e2term = ep.rmr_addr().to_string();
    let s = Scenario::default_scenario();
    let dir = tempfile::tempdir().unwrap();
    let (layout, path) = common::oran_sc_topology(dir.path());
    let (tx, _rx) = tokio::sync::mpsc::unbounded_channel();
    let server = emulator::oransc::OranScServer::start(ep, &layout, CellTable::new(&s), false, tx)
        .await
        .unwrap();
    let connected = Arc::new(Mutex::new(1usize));
    let n = connected.clone();
    let app = axum::Router::new().route(
        e2mgr::STATES_PATH,
        axum::routing::get(move || {
            let n = *n.lock().unwrap();
            async move {
                axum::Json(
                    (0..5)
                        .map(|i| e2mgr::NbIdentity {
                            inventory_name: inventory_name(i),
                            global_nb_id: None,
                            connection_status: Some(
                                if i < n { "CONNECTED" } else { "DISCONNECTED" }.into(),
                            ),
                        })
                        .collect::<Vec<_>>(),
                )
            }
        }),
    );
    let l = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let e2mgr_addr = l.local_addr().unwrap().to_string();
    tokio::spawn(async move { axum::serve(l, app).await });
    let x = common::start(
        uav_handover::xapp::XappConfig {
            ric: Ric::OranSc,
            oran_sc_submgr: Some(rest.clone()),
            oran_sc_e2mgr: Some(e2mgr_addr),
            oran_sc_client_host: Some("127.0.0.1".into()),
            oran_sc_notify_listen: "127.0.0.1:0".into(),
            rmr_listen: "127.0.0.1:0".into(),
            rmr_e2term: Some(e2term),
            topology_file: Some(path),
            topology_refresh_ms: 200,
            lease_ttl_ms: 1000,
            lease_margin_ms: 200,
            lease_round_ms: 100,
            redis_timeout_ms: 300,
            replica_id: redis.as_ref().map(|_| "r1".into()),
            redis_address: redis,
            ..common::policy("a3")
        },
        None,
    )
    .await;
    let wait_nodes = |n: usize| {
        let sh = x.shared.clone();
        async move {
            let deadline = std::time::Instant::now() + std::time::Duration::from_secs(10);
            while sh.nodes().len() != n && std::time::Instant::now() < deadline {
                tokio::time::sleep(std::time::Duration::from_millis(20)).await;
            }
            sh.nodes().len()
        }
    };
    let subscribed = |meid: String| {
        let rest = rest.clone();
        async move {
            let (_, v) =
                common::request(&rest, hyper::Method::GET, "/ric/v1/subscriptions", vec![]).await;
            v.as_array()
                .unwrap()
                .iter()
                .filter(|d| d["Meid"] == meid.as_str())
                .count()
        }
    };
    assert_eq!(wait_nodes(1).await, 1);
    // A second node connects to the RIC: followed from the next listing.
    *connected.lock().unwrap() = 2;
    assert_eq!(wait_nodes(2).await, 2);
    assert_eq!(subscribed(inventory_name(1)).await, 1);
    // It disconnects: let go, its subscription deleted, and not subscribed again.
    *connected.lock().unwrap() = 1;
    assert_eq!(wait_nodes(1).await, 1);
    tokio::time::sleep(std::time::Duration::from_millis(600)).await;
    assert_eq!(subscribed(inventory_name(1)).await, 0);
    assert_eq!(subscribed(inventory_name(0)).await, 1);
    x.stop().await;
    server.shutdown(std::time::Duration::from_secs(1)).await;
}

/// The twin of `hardening::chaos_100_subscription_drops_over_e2t_lose_nothing`: every 15 steps
/// the emulated subscription manager forgets one node's subscription and e2term stops
/// delivering it; the xApp's audit finds it gone and subscribes again through the manager.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn chaos_100_subscription_drops_over_oran_sc_lose_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let (x, ep, mut o) = over_oran_sc("greedy", (0..10).collect(), 1500, &dir).await;
    o.faults.drop_every = Some(15);
    let s = Scenario::default_scenario();
    let offline = emulator::offline_kpis(&s, &o, PolicyKind::Greedy, &Artefacts::none()).unwrap();
    let started = std::time::Instant::now();
    let r = fly(o, ep).await;
    common::assert_lost_nothing(&r, &offline);
    // Each drop is found by the next audit (50 ms here) and subscribed again at the shortest
    // backoff: seconds in all, not the minutes a doubling backoff would take.
    assert!(
        started.elapsed() < std::time::Duration::from_secs(120),
        "{:?}",
        started.elapsed()
    );
    assert_eq!(x.metric("uav_handover_protocol_errors_total"), 0.0);
    assert_eq!(x.shared.session_count(), 10);
    eprintln!(
        "chaos over O-RAN SC: {} handovers through 99 subscription drops in {:?}",
        r.handovers_applied,
        started.elapsed()
    );
    x.stop().await;
}
