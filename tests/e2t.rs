//! The xApp over SD-RAN's E2T northbound API: the emulator plays onos-e2t and onos-topo
//! (`emulator::e2t`), the xApp subscribes to E2SM-KPM in APER and sends E2SM-RC controls, and
//! the closed loop is still the offline evaluator's episode, through node drops too.

mod common;

use tokio_util::sync::CancellationToken;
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
    let ep = E2tEndpoint::bind("127.0.0.1:0").await.unwrap();
    let addr = ep.local_addr().unwrap().to_string();
    let x = common::start(
        XappConfig {
            policy: policy.into(),
            e2t_address: Some(addr.clone()),
            topo_address: Some(addr),
            ..XappConfig::default()
        },
        None,
    )
    .await;
    let mut o = common::fleet(&x.e2, &x.http, paths, steps);
    o.ue_prefix = String::new();
    (x, ep, o)
}

async fn fly_e2t(o: EmulatorOptions, ep: E2tEndpoint) -> emulator::EmulatorReport {
    emulator::run_with(
        &Scenario::default_scenario(),
        o,
        Some(ep),
        CancellationToken::new(),
        &|_, _| {},
    )
    .await
    .unwrap()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_closed_loop_over_e2t_with_aper_payloads_is_the_offline_episode() {
    let (x, ep, o) = over_e2t("greedy", vec![4, 0, 7], 1200).await;
    let s = Scenario::default_scenario();
    let offline = emulator::offline_kpis(&s, &o, PolicyKind::Greedy, &Artefacts::none()).unwrap();
    let r = fly_e2t(o, ep).await;
    assert!(r.handovers_applied > 0, "greedy hands over on path 4");
    assert!(
        r.ground_truth_match,
        "acknowledged {} applied {}",
        r.xapp_acknowledged, r.handovers_applied
    );
    assert_eq!(emulator::report::agreeing(&r.uavs, &offline), 3);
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
    let _server = emulator::e2t::E2tServer::start(ep, &layout, false, tx);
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
    assert_eq!(t, emulator::e2t::topology(&layout));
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
