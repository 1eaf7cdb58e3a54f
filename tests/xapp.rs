//! The xApp and the E2 node emulator over loopback, through SD-RAN's E2T API (the xApp a client
//! of the emulator's onos-e2t, APER payloads): the learned policies in the loop, their ground
//! truth, and the unhappy paths (a node that drops, bad flight plans, unknown UEs, refused
//! commands); the gRPC listener's health and reflection. The closed loop = offline evaluator
//! and the E2T protocol's faults are in `tests/e2t.rs`.

use std::sync::Arc;

use uav_handover::emulator::{self, EmulatorOptions, Speed, e2t::E2tEndpoint};
use uav_handover::policy::ddqn::QModel;
use uav_handover::policy::{Artefacts, PolicyKind};
use uav_handover::scenario::Scenario;

use crate::common;
use crate::common::Running;

async fn start(policy: &str) -> Running {
    common::start(common::policy(policy), None).await
}

/// An xApp running `policy` (with `model`) over the emulator's E2T, and that E2T.
async fn start_e2t(policy: &str, model: Option<QModel>) -> (Running, E2tEndpoint) {
    common::start_over_e2t(common::policy(policy), model).await
}

/// The shipped model of the default scenario's preset.
fn shipped() -> QModel {
    let scenario = Scenario::default_scenario();
    let (bytes, label) = uav_handover::models::embedded_ddqn(scenario.radio.preset).unwrap();
    QModel::from_bytes(bytes, &scenario, label).unwrap()
}

use crate::common::{e2t_fleet, fly_over_e2t};

/// The offline evaluator's handovers for UAV 0 of `o` under `kind` (the library's offline twin
/// of the emulator's fleet: the same assignment, realisation and truncation).
fn offline_handovers(o: &EmulatorOptions, kind: PolicyKind, artefacts: &Artefacts) -> u32 {
    emulator::offline_kpis(&Scenario::default_scenario(), o, kind, artefacts).unwrap()[0].handovers
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_shipped_ddqn_runs_in_the_loop_batched_through_tract() {
    let (x, ep) = start_e2t("ddqn", Some(shipped())).await;
    let r = fly_over_e2t(e2t_fleet(&x, vec![0, 4], 600), ep).await;
    assert!(r.ground_truth_match);
    assert!(x.metric("uav_handover_inference_latency_seconds_count") > 0.0);
    assert_eq!(x.metric("uav_handover_fallback_decisions_total"), 0.0);
    assert_eq!(
        x.metric("uav_handover_ue_decisions_total") as u64,
        r.ue_reports_sent
    );
    x.stop().await;
}

/// A hand-built network over the predicted layout: each candidate's Q-value is its predicted
/// good run plus its expected SINR at the next step (features 13-15 and 16-18, shifted by 2 to
/// stay positive through two ReLU layers); staying gets a bonus of 0.15 (3 dB). It hands over
/// when the prediction along the plan favours another candidate: a readable, deterministic
/// model to test the predicted path with.
fn predicted_rule_model(s: &Scenario) -> Vec<u8> {
    use uav_handover::learn::qnet::{Dense, QNet};
    use uav_handover::learn::trainer::{Algo, Hyper};
    use uav_handover::policy::observation::{Layout, MAX_OBS_DIM, OBS_DIM};
    let layer = |in_dim: usize, out_dim: usize, w: Vec<f32>, b: Vec<f32>| Dense {
        in_dim,
        out_dim,
        w,
        b,
    };
    let mut w0 = vec![0.0; 3 * MAX_OBS_DIM];
    for j in 0..3 {
        w0[j * MAX_OBS_DIM + OBS_DIM + j] = 1.0;
        w0[j * MAX_OBS_DIM + OBS_DIM + 3 + j] = 1.0;
    }
    let eye = vec![1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let net = QNet {
        layers: vec![
            layer(MAX_OBS_DIM, 3, w0, vec![2.0; 3]),
            layer(3, 3, eye.clone(), vec![0.0; 3]),
            layer(3, 3, eye, vec![0.15, 0.0, 0.0]),
        ],
    };
    let mut h = Hyper::defaults(Algo::Ddqn);
    h.observation = Layout::Predicted;
    let md = uav_handover::learn::onnx::metadata(s, Algo::Ddqn, "test", &h, "test", "none");
    uav_handover::learn::onnx::to_onnx_bytes(&net, &md)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_model_reading_the_predicted_observation_matches_the_offline_episode_in_the_loop() {
    let s = Scenario::default_scenario();
    let bytes = predicted_rule_model(&s);
    let model = QModel::from_bytes(&bytes, &s, "predicted-rule").unwrap();
    let offline_model = Arc::new(QModel::from_bytes(&bytes, &s, "predicted-rule").unwrap());
    let (x, ep) = start_e2t("ddqn", Some(model)).await;
    let o = e2t_fleet(&x, vec![4], 1500);
    let expected = offline_handovers(
        &o,
        PolicyKind::Ddqn,
        &Artefacts::with_model(PolicyKind::Ddqn, offline_model),
    );
    let r = fly_over_e2t(o, ep).await;
    assert!(expected > 0, "the predicted rule hands over on path 4");
    assert!(r.ground_truth_match);
    assert_eq!(x.metric("uav_handover_fallback_decisions_total"), 0.0);
    assert_eq!(
        r.uavs[0].kpis.handovers, expected,
        "closed loop = offline evaluator with the predicted observation"
    );
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_second_emulation_against_the_same_xapp_compares_only_its_own_counters() {
    let (x, ep) = start_e2t("greedy", None).await;
    let addr = ep.local_addr().unwrap().to_string();
    let first = fly_over_e2t(e2t_fleet(&x, vec![4], 600), ep).await;
    // A second emulator on the same address, once the first has drained its connections:
    // the xApp subscribes to it again.
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(10);
    let ep = loop {
        match E2tEndpoint::bind(&addr).await {
            Ok(ep) => break ep,
            Err(_) if std::time::Instant::now() < deadline => {
                tokio::time::sleep(std::time::Duration::from_millis(50)).await;
            }
            Err(e) => panic!("{addr} still taken: {e}"),
        }
    };
    let second = fly_over_e2t(e2t_fleet(&x, vec![4], 600), ep).await;
    assert!(first.ground_truth_match && second.ground_truth_match);
    assert_eq!(second.xapp_acknowledged as u64, second.handovers_applied);
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_node_that_drops_and_reconnects_keeps_the_uav_session() {
    // First flight: which node serves the UAV at step 400 (paced runs are deterministic).
    let (probe, ep) = start_e2t("greedy", None).await;
    let first = fly_over_e2t(e2t_fleet(&probe, vec![4], 1500), ep).await;
    probe.stop().await;
    let node = first.uavs[0].serving[400];
    let (x, ep) = start_e2t("greedy", None).await;
    let mut o = e2t_fleet(&x, vec![4], 1500);
    // E2T ends the xApp's subscription to the serving node at step 400; the xApp subscribes
    // again.
    o.faults.drop_node_at = Some((node, 400));
    let r = fly_over_e2t(o, ep).await;
    assert!(r.ground_truth_match);
    assert_eq!(
        r.uavs[0].kpis.handovers, first.uavs[0].kpis.handovers,
        "the drop changed nothing"
    );
    assert_eq!(x.metric("uav_handover_protocol_errors_total"), 0.0);
    let v = x
        .shared
        .session_view("1")
        .expect("session survives the drop");
    assert_eq!(
        v.stats.reports, r.ue_reports_sent,
        "every report after the new subscription reached the same session"
    );
    assert_eq!(v.stats.handovers, r.handovers_applied);
    // The xApp notices the emulator's subscriptions ending shortly after the run.
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(5);
    while x.metric("uav_handover_connected_e2_nodes") > 0.0 && std::time::Instant::now() < deadline
    {
        tokio::time::sleep(std::time::Duration::from_millis(20)).await;
    }
    assert_eq!(
        x.metric("uav_handover_connected_e2_nodes"),
        0.0,
        "all nodes gone after the run"
    );
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn refused_commands_are_counted_by_cause_and_ground_truth_still_matches() {
    let (x, ep) = start_e2t("greedy", None).await;
    let mut o = e2t_fleet(&x, vec![4, 6], 1500);
    o.faults.reject_every = Some(2);
    let r = fly_over_e2t(o, ep).await;
    let refused = r
        .commands_refused
        .get("e2-node/control-processing-overload")
        .copied()
        .unwrap_or(0);
    assert!(refused > 0);
    assert!(r.ground_truth_match);
    // onos-e2t's error model carries the node's overload as E2AP CauseMisc
    // control-processing-overload.
    assert_eq!(
        x.metric("uav_handover_handover_commands_failed_total{cause=\"misc/control-processing-overload\"}") as u64,
        refused
    );
    assert_eq!(
        x.metric("uav_handover_handover_commands_sent_total") as u64,
        r.handovers_applied + r.commands_refused.values().sum::<u64>()
    );
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_indication_for_an_unknown_ue_is_counted_and_ignored() {
    let (x, ep) = start_e2t("greedy", None).await;
    let mut o = e2t_fleet(&x, vec![0], 50);
    // An AMF UE NGAP ID nobody filed a plan for.
    o.faults.unknown_ue = Some(4242);
    let r = fly_over_e2t(o, ep).await;
    assert!(r.ground_truth_match);
    assert_eq!(x.metric("uav_handover_unknown_ue_reports_total"), 1.0);
    assert!(x.shared.session_view("4242").is_none());
    // Its strong neighbour would have made greedy hand over: nothing was commanded for it.
    assert_eq!(
        x.metric("uav_handover_handover_commands_sent_total") as u64,
        r.handovers_applied
    );
    x.stop().await;
}

async fn post(http: &str, path: &str, body: Vec<u8>) -> (u16, serde_json::Value) {
    common::request(http, hyper::Method::POST, path, body).await
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn malformed_plans_get_400_naming_the_field_and_oversized_ones_413() {
    let x = start("a3").await;
    let path = "/a1-ei/v1/ei-jobs/job-1/results";
    let bad = br#"{"ue_id": "uav-1", "waypoints": [
        {"x": 100, "y": 100, "z": 40, "time": "2026-12-13T21:00:00Z"},
        {"x": 200, "y": 100, "z": 40, "time": "21:00:10"}]}"#;
    let (code, body) = post(&x.http, path, bad.to_vec()).await;
    assert_eq!(code, 400);
    assert_eq!(body["field"], "waypoints[1].time", "{body}");
    let (code, body) = post(&x.http, path, br#"{"waypoints": []}"#.to_vec()).await;
    assert_eq!(code, 400);
    assert!(body["error"].as_str().unwrap().contains("ue_id"), "{body}");
    let big = vec![b' '; (1 << 20) + 10];
    let (code, _) = post(&x.http, path, big).await;
    assert_eq!(code, 413);
    assert!(
        x.shared.session_views().is_empty(),
        "nothing stored from bad requests"
    );
    let good = br#"{"ue_id": "uav-1", "waypoints": [
        {"x": 100, "y": 100, "z": 40, "time": "2026-12-13T21:00:00Z"},
        {"x": 200, "y": 100, "z": 40, "time": "2026-12-13T21:00:10Z"}]}"#;
    let (code, _) = post(&x.http, path, good.to_vec()).await;
    assert_eq!(code, 204);
    assert_eq!(x.metric("uav_handover_flight_plans"), 1.0);
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn grpc_health_and_reflection_are_served() {
    let (x, _ep) = start_e2t("a3", None).await;
    let channel = tonic::transport::Endpoint::from_shared(format!("http://{}", x.grpc))
        .unwrap()
        .connect()
        .await
        .unwrap();
    let mut health = tonic_health::pb::health_client::HealthClient::new(channel.clone());
    let r = health
        .check(tonic_health::pb::HealthCheckRequest::default())
        .await
        .unwrap()
        .into_inner();
    assert_eq!(
        r.status,
        tonic_health::pb::health_check_response::ServingStatus::Serving as i32
    );
    use tonic_reflection::pb::v1::{
        ServerReflectionRequest, server_reflection_client::ServerReflectionClient,
        server_reflection_request::MessageRequest, server_reflection_response::MessageResponse,
    };
    let mut refl = ServerReflectionClient::new(channel);
    let req = ServerReflectionRequest {
        host: String::new(),
        message_request: Some(MessageRequest::ListServices(String::new())),
    };
    let mut stream = refl
        .server_reflection_info(tokio_stream::iter(vec![req]))
        .await
        .unwrap()
        .into_inner();
    let resp = stream.message().await.unwrap().unwrap();
    let Some(MessageResponse::ListServicesResponse(list)) = resp.message_response else {
        panic!("{resp:?}");
    };
    let mut names: Vec<String> = list.service.into_iter().map(|s| s.name).collect();
    names.sort();
    // Exactly what the listener serves: no E2 (the xApp is E2T's client), no service it
    // only calls (onos.e2t, onos.topo).
    assert_eq!(
        names,
        [
            "grpc.health.v1.Health",
            "grpc.reflection.v1.ServerReflection"
        ],
    );
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn realtime_speed_without_pacing_still_matches_ground_truth() {
    let (x, ep) = start_e2t("greedy", None).await;
    let mut o = e2t_fleet(&x, vec![4], 25);
    o.speed = Speed::Realtime;
    o.ho_delay_steps = 1;
    let started = std::time::Instant::now();
    let r = fly_over_e2t(o, ep).await;
    // 25 steps of 100 ms of wall time each.
    assert!(started.elapsed() >= std::time::Duration::from_millis(2400));
    assert!(r.ground_truth_match);
    assert_eq!(r.ue_reports_sent, 24, "one report per step but the last");
    assert_eq!(
        x.metric("uav_handover_ue_reports_received_total") as u64,
        r.ue_reports_sent
    );
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_realtime_flight_takes_the_subscriptions_of_an_xapp_restarted_mid_flight() {
    use uav_handover::xapp::XappConfig;
    let dir = tempfile::tempdir().unwrap();
    let ep = E2tEndpoint::bind("127.0.0.1:0").await.unwrap();
    let e2t = ep.local_addr().unwrap().to_string();
    let config = || XappConfig {
        e2t_address: Some(e2t.clone()),
        topo_address: Some(e2t.clone()),
        state_dir: Some(dir.path().to_path_buf()),
        ..common::policy("greedy")
    };
    // Bound again after the restart: a port the kernel never hands out meanwhile.
    let http = tokio::net::TcpListener::bind(common::free_addr())
        .await
        .unwrap();
    let http_addr = http.local_addr().unwrap().to_string();
    let first = common::start_on(config(), None, http).await;
    let mut o = common::fleet(&http_addr, vec![4], 60);
    o.speed = Speed::Realtime;
    let flight = tokio::spawn(fly_over_e2t(o, ep));
    // Ten reports (1 s of the 6 s flight) with the first process, then a restart on the same
    // state and HTTP address; its subscriptions are new ones to the emulator's E2T, which
    // does not wait for them in real time.
    let received = "uav_handover_ue_reports_received_total";
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(20);
    while first.metric(received) < 10.0 {
        assert!(std::time::Instant::now() < deadline, "no reports");
        tokio::time::sleep(std::time::Duration::from_millis(10)).await;
    }
    first.stop().await;
    let rebound = std::time::Instant::now();
    let http = loop {
        match tokio::net::TcpListener::bind(&http_addr).await {
            Ok(l) => break l,
            Err(_) if rebound.elapsed() < std::time::Duration::from_secs(10) => {
                tokio::time::sleep(std::time::Duration::from_millis(20)).await;
            }
            Err(e) => panic!("{http_addr}: {e}"),
        }
    };
    let second = common::start_on(config(), None, http).await;
    let at_restart = second.metric(received);
    let r = flight.await.expect("the flight ended without stalling");
    assert_eq!(r.steps, 60);
    assert_eq!(r.uavs[0].serving.len(), 60, "the UAV flew its whole plan");
    // The counters continue across the restart (state_dir); the restarted process subscribed
    // again to every node and got the reports of the rest of the flight, less the few steps
    // of the restart itself (lost: the network did not wait).
    let after = second.metric(received) - at_restart;
    assert!(
        after >= 30.0,
        "{after} reports after the restart, {at_restart} before"
    );
    second.stop().await;
}
