//! The xApp over SD-RAN's E2T northbound API: the emulator plays onos-e2t and onos-topo
//! (`emulator::e2t`), the xApp subscribes to E2SM-KPM in APER and sends E2SM-RC controls, and
//! the closed loop is still the offline evaluator's episode, through node drops too.

use crate::common;

use crate::common::fake_e2t::FakeE2t;

use tokio_util::sync::CancellationToken;
use uav_handover::e2::CellTable;
use uav_handover::e2::onos::{e2t, topo};
use uav_handover::e2::topology::Topology;
use uav_handover::emulator::{self, EmulatorOptions, e2t::E2tEndpoint};
use uav_handover::policy::{Artefacts, PolicyKind};
use uav_handover::scenario::Scenario;
use uav_handover::xapp::XappConfig;

/// An xApp pointed at a bound emulator E2T, and the options flying against it.
async fn over_e2t(
    policy: &str,
    paths: Vec<usize>,
    steps: usize,
) -> (common::Running, E2tEndpoint, EmulatorOptions) {
    let (x, ep) = common::start_over_e2t(common::policy(policy), None).await;
    let o = common::e2t_fleet(&x, paths, steps);
    (x, ep, o)
}

/// Where each UAV's closed loop first departs from its offline twin's serving cells.
fn divergence(
    r: &emulator::EmulatorReport,
    twin: &[uav_handover::sim::episode::EpisodeOutcome],
) -> String {
    let mut out = String::new();
    for (u, e) in r.uavs.iter().zip(twin) {
        let t = e.serving.as_deref().unwrap_or_default();
        if let Some(f) = u.serving.iter().zip(t).position(|(a, b)| a != b) {
            let w = |v: &[usize]| v[f.saturating_sub(3)..(f + 3).min(v.len())].to_vec();
            out += &format!(
                "UAV {} (path {}): from step {f}, closed loop {:?}, offline {:?}\n",
                u.ue_id,
                u.path,
                w(&u.serving),
                w(t)
            );
        }
    }
    out
}

use crate::common::fly_over_e2t as fly_e2t;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_closed_loop_over_e2t_with_aper_payloads_is_the_offline_episode() {
    let (x, ep, o) = over_e2t("greedy", vec![4, 0, 7], 1200).await;
    let s = Scenario::default_scenario();
    let twin =
        emulator::fleet::offline_episodes(&s, &o, PolicyKind::Greedy, &Artefacts::none(), true)
            .unwrap();
    let offline: Vec<_> = twin.iter().map(|e| e.kpis).collect();
    let r = fly_e2t(o, ep).await;
    assert!(r.handovers_applied > 0, "greedy hands over on path 4");
    assert!(
        r.ground_truth_match,
        "acknowledged {} applied {}",
        r.xapp_acknowledged, r.handovers_applied
    );
    assert_eq!(
        emulator::report::agreeing(&r.uavs, &offline),
        3,
        "{}",
        divergence(&r, &twin)
    );
    assert_eq!(x.metric("uav_handover_unknown_ue_reports_total"), 0.0);
    assert_eq!(x.shared.session_count(), 3);
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn dropped_nodes_are_subscribed_again_and_lose_nothing() {
    let (x, ep, mut o) = over_e2t("greedy", (0..6).collect(), 600).await;
    o.faults.drop_every = Some(40);
    let s = Scenario::default_scenario();
    let offline = emulator::offline_kpis(&s, &o, PolicyKind::Greedy, &Artefacts::none()).unwrap();
    let r = fly_e2t(o, ep).await;
    assert!(r.ground_truth_match);
    assert_eq!(
        emulator::report::agreeing(&r.uavs, &offline),
        6,
        "every UAV's episode equals the offline evaluator's despite 14 drops"
    );
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_emulators_e2t_lists_the_topology_and_refuses_bad_requests() {
    let ep = E2tEndpoint::bind("127.0.0.1:0").await.unwrap();
    let addr = format!("http://{}", ep.local_addr().unwrap());
    let layout: Vec<(Vec<usize>, Vec<usize>)> = (0..5)
        .map(|c| (vec![c], (0..5).filter(|&k| k != c).collect()))
        .collect();
    let (tx, _rx) = tokio::sync::mpsc::unbounded_channel();
    let _server =
        emulator::e2t::E2tServer::start(ep, &layout, CellTable::numbered(5), false, tx).unwrap();
    let mut topo_client = loop {
        match topo::topo_client::TopoClient::connect(addr.clone()).await {
            Ok(c) => break c,
            Err(_) => tokio::time::sleep(std::time::Duration::from_millis(20)).await,
        }
    };
    let listed = topo_client
        .list(topo::ListRequest::default())
        .await
        .unwrap()
        .into_inner();
    let t = Topology::from_objects(&listed.objects).unwrap();
    assert_eq!(t, emulator::e2t::topology(&layout, &CellTable::numbered(5)));
    let mut control = e2t::control_service_client::ControlServiceClient::connect(addr)
        .await
        .unwrap();
    let headers = |node: &str, model: &str| e2t::RequestHeaders {
        app_id: "test".into(),
        app_instance_id: "t".into(),
        e2_node_id: node.into(),
        service_model: Some(e2t::ServiceModel {
            name: model.into(),
            version: "v1".into(),
        }),
        encoding: e2t::Encoding::Asn1Per as i32,
    };
    let call = |h: e2t::RequestHeaders, payload: Vec<u8>| e2t::ControlRequest {
        headers: Some(h),
        message: Some(e2t::ControlMessage {
            header: vec![0xff, 0x00],
            payload,
        }),
        call_process_id: Vec::new(),
    };
    let node = emulator::e2t::node_id(0);
    let e = control
        .control(call(headers(&node, "oran-e2sm-rc"), vec![1, 2, 3]))
        .await
        .unwrap_err();
    assert_eq!(e.code(), tonic::Code::InvalidArgument, "{e}");
    assert!(e.message().contains("E2SM-RC-ControlHeader"), "{e}");
    let e = control
        .control(call(headers("e2:1/999", "oran-e2sm-rc"), Vec::new()))
        .await
        .unwrap_err();
    assert_eq!(e.code(), tonic::Code::NotFound, "{e}");
    let e = control
        .control(call(headers(&node, "oran-e2sm-mho"), Vec::new()))
        .await
        .unwrap_err();
    assert_eq!(e.code(), tonic::Code::NotFound, "{e}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_missing_e2t_certificate_stops_start_up_naming_the_key() {
    use uav_handover::xapp::{self, Listeners, Shared};
    let config = XappConfig {
        policy: "greedy".into(),
        e2t_address: Some("127.0.0.1:1".into()),
        topo_address: Some("127.0.0.1:1".into()),
        e2t_ca_file: Some("/nonexistent/ca.crt".into()),
        ..XappConfig::default()
    };
    let shared = Shared::new(config, Scenario::default_scenario(), None).unwrap();
    let listeners = Listeners {
        grpc: tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap(),
        http: tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap(),
    };
    let e = xapp::run(shared, listeners, CancellationToken::new())
        .await
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("e2t_ca_file") && e.contains("/nonexistent/ca.crt"),
        "{e}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_static_topology_file_replaces_the_topology_service() {
    let ep = E2tEndpoint::bind("127.0.0.1:0").await.unwrap();
    let addr = ep.local_addr().unwrap().to_string();
    let layout: Vec<(Vec<usize>, Vec<usize>)> = (0..5)
        .map(|c| (vec![c], (0..5).filter(|&k| k != c).collect()))
        .collect();
    let dir = tempfile::tempdir().unwrap();
    let file = common::fake_e2t::topology_file(dir.path(), &layout);
    let x = common::start(
        XappConfig {
            policy: "greedy".into(),
            e2t_address: Some(addr),
            topology_file: Some(file),
            ..XappConfig::default()
        },
        None,
    )
    .await;
    let o = common::fleet(&x.http, vec![4], 300);
    let r = fly_e2t(o, ep).await;
    assert!(r.ground_truth_match && r.handovers_applied > 0);
    x.stop().await;
}

/// A CA, and a leaf certificate (PEM) it signs for `names`.
fn pki() -> (rcgen::CertifiedIssuer<'static, rcgen::KeyPair>, String) {
    let mut p = rcgen::CertificateParams::new(Vec::<String>::new()).unwrap();
    p.is_ca = rcgen::IsCa::Ca(rcgen::BasicConstraints::Unconstrained);
    let ca = rcgen::CertifiedIssuer::self_signed(p, rcgen::KeyPair::generate().unwrap()).unwrap();
    let pem = ca.pem();
    (ca, pem)
}

fn leaf(ca: &rcgen::CertifiedIssuer<'static, rcgen::KeyPair>, names: &[&str]) -> (String, String) {
    let key = rcgen::KeyPair::generate().unwrap();
    let cert =
        rcgen::CertificateParams::new(names.iter().map(|s| s.to_string()).collect::<Vec<_>>())
            .unwrap()
            .signed_by(&key, ca)
            .unwrap();
    (cert.pem(), key.serialize_pem())
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_closed_loop_runs_over_mutual_tls_toward_e2t_and_a_stranger_is_refused() {
    use tonic::transport::{Certificate, Identity, ServerTlsConfig};
    let (ca, ca_pem) = pki();
    let (server_cert, server_key) = leaf(&ca, &["127.0.0.1", "localhost"]);
    let (client_cert, client_key) = leaf(&ca, &["uav-handover"]);
    let tls = ServerTlsConfig::new()
        .identity(Identity::from_pem(&server_cert, &server_key))
        .client_ca_root(Certificate::from_pem(&ca_pem));
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, text: &str| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p
    };
    let ep = E2tEndpoint::bind("127.0.0.1:0")
        .await
        .unwrap()
        .with_tls(tls);
    let addr = ep.local_addr().unwrap().to_string();
    let x = common::start(
        XappConfig {
            policy: "greedy".into(),
            e2t_address: Some(addr.clone()),
            topo_address: Some(addr.clone()),
            e2t_ca_file: Some(write("ca.pem", &ca_pem)),
            e2t_cert_file: Some(write("client.crt", &client_cert)),
            e2t_key_file: Some(write("client.key", &client_key)),
            ..XappConfig::default()
        },
        None,
    )
    .await;
    let o = common::fleet(&x.http, vec![4], 300);
    let s = Scenario::default_scenario();
    let offline = emulator::offline_kpis(&s, &o, PolicyKind::Greedy, &Artefacts::none()).unwrap();
    let r = fly_e2t(o, ep).await;
    assert!(r.ground_truth_match && r.handovers_applied > 0);
    assert_eq!(emulator::report::agreeing(&r.uavs, &offline), 1);
    x.stop().await;

    // A client without a certificate of the CA gets no answer from a mutual-TLS E2T.
    let ep = E2tEndpoint::bind("127.0.0.1:0").await.unwrap().with_tls(
        ServerTlsConfig::new()
            .identity(Identity::from_pem(&server_cert, &server_key))
            .client_ca_root(Certificate::from_pem(&ca_pem)),
    );
    let url = format!("https://{}", ep.local_addr().unwrap());
    let layout = vec![(vec![0], vec![1]), (vec![1], vec![0])];
    let (tx, _rx) = tokio::sync::mpsc::unbounded_channel();
    let _server =
        emulator::e2t::E2tServer::start(ep, &layout, CellTable::numbered(5), false, tx).unwrap();
    let (other_ca, _) = pki();
    let (stranger_cert, stranger_key) = leaf(&other_ca, &["stranger"]);
    let channel = tonic::transport::Endpoint::from_shared(url)
        .unwrap()
        .tls_config(
            tonic::transport::ClientTlsConfig::new()
                .ca_certificate(Certificate::from_pem(&ca_pem))
                .identity(Identity::from_pem(&stranger_cert, &stranger_key)),
        )
        .unwrap()
        .connect_lazy();
    let listed = topo::topo_client::TopoClient::new(channel)
        .list(topo::ListRequest::default())
        .await;
    assert!(listed.is_err(), "a stranger's certificate was accepted");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn nodes_beyond_the_subscription_limit_are_not_subscribed_and_are_counted() {
    // Five nodes listed, `max_e2_streams = 2`: the xApp subscribes to the first two only.
    let ep = E2tEndpoint::bind("127.0.0.1:0").await.unwrap();
    let addr = ep.local_addr().unwrap().to_string();
    let layout: Vec<(Vec<usize>, Vec<usize>)> = (0..5)
        .map(|c| (vec![c], (0..5).filter(|&k| k != c).collect()))
        .collect();
    let dir = tempfile::tempdir().unwrap();
    let file = common::fake_e2t::topology_file(dir.path(), &layout);
    let x = common::start(
        XappConfig {
            policy: "greedy".into(),
            e2t_address: Some(addr),
            topology_file: Some(file),
            max_e2_streams: 2,
            ..XappConfig::default()
        },
        None,
    )
    .await;
    let refused = "uav_handover_connections_refused_total{reason=\"max-e2-streams\"}";
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(5);
    while x.metric(refused) < 3.0 && std::time::Instant::now() < deadline {
        tokio::time::sleep(std::time::Duration::from_millis(20)).await;
    }
    assert_eq!(x.metric(refused), 3.0);
    // The emulator's E2T, serving all five, sees two subscriptions.
    let mut server = emulator::e2t::E2tServer::start(
        ep,
        &layout,
        CellTable::numbered(5),
        false,
        tokio::sync::mpsc::unbounded_channel().0,
    )
    .unwrap();
    // Held, so that the two subscriptions stay open while node 2 is waited for.
    let mut held = Vec::new();
    for (n, (served, neighbours)) in layout.iter().take(2).enumerate() {
        let wait = std::time::Duration::from_secs(10);
        held.push(
            server
                .node(n, 0, served.clone(), neighbours.clone(), wait)
                .await
                .unwrap(),
        );
    }
    let third = server
        .node(
            2,
            0,
            layout[2].0.clone(),
            layout[2].1.clone(),
            std::time::Duration::from_millis(500),
        )
        .await;
    assert!(third.is_err(), "node 2 was subscribed");
    assert_eq!(x.metric("uav_handover_connected_e2_nodes"), 2.0);
    x.stop().await;
}

/// An xApp subscribed through the fake E2T (`tests/common/fake_e2t.rs`) to two nodes, serving
/// cells 0-2 and 3-4; the fake and the directory of its topology file.
async fn over_fake_e2t(config: XappConfig) -> (common::Running, FakeE2t, tempfile::TempDir) {
    let (fake, addr) = FakeE2t::serve(64).await;
    let dir = tempfile::tempdir().unwrap();
    let layout = vec![(vec![0, 1, 2], vec![3, 4]), (vec![3, 4], vec![0, 1, 2])];
    let topology = common::fake_e2t::topology_file(dir.path(), &layout);
    let x = common::start(
        XappConfig {
            e2t_address: Some(addr),
            topology_file: Some(topology),
            ..config
        },
        None,
    )
    .await;
    (x, fake, dir)
}

/// A well-formed indication from node `node` (UE 1 on its first cell), collected now.
fn good_indication(node: usize, serving: usize) -> e2t::SubscribeResponse {
    use uav_handover::e2::sm::{self, CellMeasurement, Indication, UeReport};
    let now_ms = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap()
        .as_millis() as i64;
    let ind = Indication {
        collection_time_ms: now_ms,
        ues: vec![UeReport {
            ue: 1,
            serving: uav_handover::e2::cell_cgi(serving),
            cells: vec![CellMeasurement {
                cgi: uav_handover::e2::cell_cgi(serving),
                rsrp_dbm: -90.0,
                sinr_db: 3.0,
            }],
        }],
    };
    let (h, m) = sm::encode_indication(&ind, &emulator::e2t::node_id(node)).unwrap();
    emulator::e2t::indication_response(h, m)
}

/// Waits up to 5 s for `metric` of `x` to reach `value`.
async fn wait_metric(x: &common::Running, metric: &str, value: f64) {
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(5);
    while x.metric(metric) < value && std::time::Instant::now() < deadline {
        tokio::time::sleep(std::time::Duration::from_millis(10)).await;
    }
    assert_eq!(x.metric(metric), value, "{metric}");
}

/// Sends `bad` on node a's subscription: it ends that subscription only, counted as protocol
/// error `reason`; node a is subscribed again, node b's subscription goes on delivering.
async fn ends_that_subscription_only(
    config: XappConfig,
    bad: e2t::SubscribeResponse,
    reason: &str,
) {
    let (x, fake, _dir) = over_fake_e2t(config).await;
    let (a, b) = (emulator::e2t::node_id(0), emulator::e2t::node_id(1));
    let ta = fake.subscription(&a, 1).await;
    let tb = fake.subscription(&b, 1).await;
    ta.send(Ok(bad)).await.unwrap();
    let counted = format!("uav_handover_protocol_errors_total{{reason=\"{reason}\"}}");
    wait_metric(&x, &counted, 1.0).await;
    fake.subscription(&a, 2).await;
    tb.send(Ok(good_indication(1, 3))).await.unwrap();
    wait_metric(&x, "uav_handover_indications_received_total", 1.0).await;
    assert_eq!(fake.subscriptions(&b), 1);
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_undecodable_indication_ends_that_subscription_only_and_is_counted() {
    let garbage = emulator::e2t::indication_response(vec![0xff; 7], vec![0xff; 9]);
    ends_that_subscription_only(common::policy("a3"), garbage, "undecodable-indication").await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_indication_above_the_message_limit_ends_that_subscription_only() {
    let config = XappConfig {
        max_e2_message_bytes: 64 << 10,
        ..common::policy("a3")
    };
    // 100 kB: over the 64 KiB limit, refused before it is decoded.
    let big = emulator::e2t::indication_response(vec![0; 8], vec![0; 100_000]);
    ends_that_subscription_only(config, big, "undecodable-message").await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_flapping_e2t_cannot_flood_the_log() {
    let started = std::time::Instant::now();
    let (x, fake, _dir) = over_fake_e2t(common::policy("a3")).await;
    let a = emulator::e2t::node_id(0);
    for k in 1..=60 {
        let tx = fake.subscription(&a, k).await;
        // A subscription that delivers and is then ended by E2T with a status worth a line
        // at info (UNAVAILABLE, a node drop, is logged at debug): the xApp subscribes again
        // after the shortest backoff (20 ms), logging the end within its budget.
        tx.send(Ok(good_indication(0, 0))).await.unwrap();
        tx.send(Err(tonic::Status::aborted("E2T aborted the subscription")))
            .await
            .unwrap();
    }
    fake.subscription(&a, 61).await;
    assert_eq!(x.metric("uav_handover_protocol_errors_total"), 0.0);
    // 60 ends, logged within the budget of 20 lines per 10 s window (a run may span a
    // window's boundary), the rest counted.
    let windows = started.elapsed().as_secs() / 10 + 2;
    let written = 60.0 - x.metric("uav_handover_log_lines_suppressed_total");
    assert!(
        written <= (20 * windows) as f64,
        "{written} lines in {windows} windows"
    );
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_e2t_that_sends_garbage_is_retried_with_a_growing_backoff() {
    let (x, fake, _dir) = over_fake_e2t(common::policy("a3")).await;
    let a = emulator::e2t::node_id(0);
    let garbage = || emulator::e2t::indication_response(vec![0xff; 7], vec![0xff; 9]);
    let tx = fake.subscription(&a, 1).await;
    let t = std::time::Instant::now();
    tx.send(Ok(garbage())).await.unwrap();
    for k in 2..=5 {
        let tx = fake.subscription(&a, k).await;
        tx.send(Ok(garbage())).await.unwrap();
    }
    fake.subscription(&a, 6).await;
    // 20 + 40 + 80 + 160 + 320 ms at least; a fixed 20 ms would take about 100 ms.
    assert!(
        t.elapsed() >= std::time::Duration::from_millis(600),
        "{:?}",
        t.elapsed()
    );
    assert_eq!(x.metric("uav_handover_protocol_errors_total"), 5.0);
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_xapp_refuses_an_e2t_whose_certificate_is_not_from_its_ca() {
    use tonic::transport::{Identity, ServerTlsConfig};
    let (_ca, ca_pem) = pki();
    // The E2T presents a certificate of another CA (an impostor on the E2T's address).
    let (other_ca, _) = pki();
    let (cert, key) = leaf(&other_ca, &["127.0.0.1", "localhost"]);
    let ep = E2tEndpoint::bind("127.0.0.1:0")
        .await
        .unwrap()
        .with_tls(ServerTlsConfig::new().identity(Identity::from_pem(&cert, &key)));
    let addr = ep.local_addr().unwrap().to_string();
    let layout: Vec<(Vec<usize>, Vec<usize>)> = vec![(vec![0, 1, 2, 3, 4], Vec::new())];
    let dir = tempfile::tempdir().unwrap();
    let ca_file = dir.path().join("ca.pem");
    std::fs::write(&ca_file, &ca_pem).unwrap();
    let x = common::start(
        XappConfig {
            policy: "a3".into(),
            e2t_address: Some(addr),
            topology_file: Some(common::fake_e2t::topology_file(dir.path(), &layout)),
            e2t_ca_file: Some(ca_file),
            ..XappConfig::default()
        },
        None,
    )
    .await;
    let (tx, _rx) = tokio::sync::mpsc::unbounded_channel();
    let mut server =
        emulator::e2t::E2tServer::start(ep, &layout, CellTable::numbered(5), false, tx).unwrap();
    let subscribed = server
        .node(
            0,
            0,
            layout[0].0.clone(),
            Vec::new(),
            std::time::Duration::from_secs(2),
        )
        .await;
    assert!(subscribed.is_err(), "the xApp subscribed to an impostor");
    assert_eq!(x.metric("uav_handover_connected_e2_nodes"), 0.0);
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_network_with_operator_cgis_resolves_through_the_cell_table() {
    // Another PLMN and 32-bit gNB ids: nothing like the test network's numbering.
    let mut s = Scenario::default_scenario();
    for (i, c) in s.cells.iter_mut().enumerate() {
        let nci = (0x5153a_u64 + i as u64) << 4 | 1;
        c.nr_cgi = Some(uav_handover::e2::Cgi::parse(&format!("310-410-{nci:#x}")).unwrap());
    }
    assert!(s.validate().is_empty(), "{:?}", s.validate());
    let ep = E2tEndpoint::bind("127.0.0.1:0").await.unwrap();
    let addr = ep.local_addr().unwrap().to_string();
    let config = XappConfig {
        e2t_address: Some(addr.clone()),
        topo_address: Some(addr),
        ..common::policy("greedy")
    };
    let http = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let x = common::start_in(s.clone(), config, None, http).await;
    let o = common::e2t_fleet(&x, vec![0, 3], 300);
    let r = emulator::run(&s, o, ep, CancellationToken::new(), &|_, _| {})
        .await
        .unwrap();
    assert!(r.handovers_applied > 0, "no handover to check");
    assert!(r.ground_truth_match, "{} applied", r.handovers_applied);
    assert_eq!(
        x.metric("uav_handover_invalid_ue_reports_total"),
        0.0,
        "every report resolved"
    );
    let (_, cells) = common::request(&x.http, hyper::Method::GET, "/v1/cells", Vec::new()).await;
    assert!(cells.to_string().contains("310-410-0x0005153a1"), "{cells}");
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_node_that_joins_later_is_subscribed_and_one_that_leaves_let_go() {
    let (fake, topo, addr) = common::fake_e2t::FakeE2t::serve_with_topo(8).await;
    let layout = |n: usize| -> Topology {
        let l: Vec<_> = (0..n).map(|k| (vec![k], vec![])).collect();
        emulator::e2t::topology(&l, &uav_handover::e2::CellTable::numbered(5))
    };
    topo.set(&layout(1));
    let x = common::start(
        XappConfig {
            e2t_address: Some(addr.clone()),
            topo_address: Some(addr),
            topology_refresh_ms: 200,
            ..common::policy("a3")
        },
        None,
    )
    .await;
    let wait_nodes = |n: usize| {
        let sh = x.shared.clone();
        async move {
            let deadline = std::time::Instant::now() + std::time::Duration::from_secs(5);
            while sh.nodes().len() != n && std::time::Instant::now() < deadline {
                tokio::time::sleep(std::time::Duration::from_millis(20)).await;
            }
            sh.nodes().len()
        }
    };
    // The xApp registers a node once E2T answered its Subscribe.
    fake.subscription(&emulator::e2t::node_id(0), 1).await;
    assert_eq!(wait_nodes(1).await, 1);
    // A second node joins the RIC: subscribed at the next listing.
    topo.set(&layout(2));
    fake.subscription(&emulator::e2t::node_id(1), 1).await;
    assert_eq!(wait_nodes(2).await, 2);
    // It leaves again: let go (and not subscribed again).
    topo.set(&layout(1));
    assert_eq!(wait_nodes(1).await, 1);
    tokio::time::sleep(std::time::Duration::from_millis(600)).await;
    assert_eq!(fake.subscriptions(&emulator::e2t::node_id(1)), 1);
    x.stop().await;
}
