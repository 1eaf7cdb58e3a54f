//! The xApp's radio map: learned online from the KPM reports it receives, the same map (bit for
//! bit) and the same decisions as the offline evaluator's map of the same reports, and kept
//! across a restart through `state_dir`.

use crate::common;

use std::sync::Arc;

use uav_handover::emulator::{self, EmulatorOptions};
use uav_handover::policy::{Artefacts, PolicyKind};
use uav_handover::radio::map::MapView;
use uav_handover::scenario::Scenario;
use uav_handover::wire::metric_names as names;
use uav_handover::xapp::XappConfig;

/// Two UAVs on the held-out paths, 300 steps, realisation `round`.
fn round(http: &str, round: u64) -> EmulatorOptions {
    let mut o = common::fleet(http, vec![8, 9], 300);
    o.episode = round;
    o
}

use crate::common::fly_over_e2t as fly;

/// The offline twin of `o` on the map the flights of `before` build.
fn offline(o: &EmulatorOptions, before: &[EmulatorOptions]) -> Vec<uav_handover::sim::Kpis> {
    let s = Scenario::default_scenario();
    let map = emulator::flown_map(&s, before, s.radio.l3_filter_k).unwrap();
    let artefacts = Artefacts {
        radio_map: Some(Arc::new(map) as Arc<dyn MapView>),
        ..Artefacts::none()
    };
    emulator::offline_kpis(&s, o, PolicyKind::MapPlanner, &artefacts).unwrap()
}

fn config(state: &std::path::Path) -> XappConfig {
    XappConfig {
        state_dir: Some(state.to_path_buf()),
        ..common::policy("map-planner")
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_online_map_equals_the_offline_map_and_decides_alike_across_a_restart() {
    let s = Scenario::default_scenario();
    let dir = tempfile::tempdir().unwrap();

    // Round 1: the map starts empty, so map-planner decides as tuned greedy throughout.
    let (x, ep) = common::start_over_e2t(config(dir.path()), None).await;
    let r1 = round(&x.http, 0);
    let report = fly(r1.clone(), ep).await;
    assert!(report.ground_truth_match);
    let twin = offline(&r1, &[]);
    assert_eq!(emulator::report::agreeing(&report.uavs, &twin), 2);
    let greedy =
        emulator::offline_kpis(&s, &r1, PolicyKind::GreedyTuned, &Artefacts::none()).unwrap();
    assert_eq!(emulator::report::agreeing(&report.uavs, &greedy), 2);
    assert!(x.metric(names::MAP_REPORTS_TOTAL) >= 2.0 * 299.0);
    let squares = x.metric(names::MAP_SQUARES_SAMPLE);
    assert!(squares > 300.0, "{squares} squares");
    // The xApp's map is the offline map of the same flights, bit for bit.
    let online = x.shared.map_json();
    let flown = emulator::flown_map(&s, std::slice::from_ref(&r1), s.radio.l3_filter_k)
        .unwrap()
        .to_json();
    assert_eq!(online, flown);
    x.stop().await;

    // Restart on the same state: the map comes back whole.
    let (x, ep) = common::start_over_e2t(config(dir.path()), None).await;
    assert_eq!(x.shared.map_json(), online);
    assert_eq!(x.metric(names::MAP_SQUARES_SAMPLE), squares);

    // Round 2 on the restored map: decisions as the offline twin's on round 1's map, and the
    // map decides (most steps mapped).
    let r2 = round(&x.http, 1);
    let report = fly(r2.clone(), ep).await;
    assert!(report.ground_truth_match);
    let twin = offline(&r2, std::slice::from_ref(&r1));
    assert_eq!(emulator::report::agreeing(&report.uavs, &twin), 2);
    let text = uav_handover::xapp::metrics::render(&x.shared.registry);
    let mapped = uav_handover::wire::prometheus::sample(
        &text,
        &format!("{}{{step=\"mapped\"}}", names::MAP_DECISIONS_TOTAL),
    )
    .unwrap_or(0.0);
    assert!(mapped > 2.0 * 250.0, "{mapped} decisions on mapped steps");
    x.stop().await;
}

#[test]
fn a_corrupt_map_in_the_state_file_stops_start_up_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    {
        let store = uav_handover::xapp::store::Store::open(
            dir.path(),
            &Scenario::default_scenario().network_hash(),
        )
        .unwrap();
        store.put_map("{\"format_version\":1,\"squares\":").unwrap();
    }
    let err =
        uav_handover::xapp::Shared::new(config(dir.path()), Scenario::default_scenario(), None)
            .unwrap_err()
            .to_string();
    assert!(err.contains("uav-handover.redb"), "{err}");
    assert!(err.contains("radio map"), "{err}");
}
