//! Criterion benchmark of the xApp's control loop without the network: one RIC indication of
//! 500 UE reports through `NodeWorker::on_indication` (cell lookup, session, plan position,
//! observation, policy, commands), for A3 and for the shipped DDQN (one batched tract call).
//!
//! Run: `cargo bench --bench control_loop`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use uav_handover::e2::{self, pb};
use uav_handover::policy::ddqn::QModel;
use uav_handover::scenario::Scenario;
use uav_handover::xapp::XappConfig;
use uav_handover::xapp::control::{NodeWorker, Shared};
use uav_handover::xapp::sessions::parse_plans;

const UES: usize = 500;
const T0_MS: i64 = 1_797_195_600_000; // 2026-12-13T21:00:00Z

fn worker(policy: &str) -> NodeWorker {
    let s = Scenario::default_scenario();
    let model = (policy == "ddqn").then(|| {
        let (b, l) = uav_handover::models::embedded_ddqn(s.radio.preset).unwrap();
        QModel::from_bytes(b, &s, l).unwrap()
    });
    let cfg = XappConfig {
        policy: policy.into(),
        ..XappConfig::default()
    };
    let shared = Shared::new(cfg, s.clone(), model).unwrap();
    let plans: Vec<String> = (0..UES)
        .map(|u| {
            format!(
                r#"{{"ue_id": "uav-{u:04}", "waypoints": [
                {{"x": 100, "y": {y}, "z": 40, "time": "2026-12-13T21:00:00Z"}},
                {{"x": 1900, "y": {y}, "z": 40, "time": "2026-12-13T21:03:00Z"}}]}}"#,
                y = 100 + u * 3
            )
        })
        .collect();
    let body = format!("[{}]", plans.join(","));
    shared.store_plans(parse_plans(body.as_bytes(), &s, "bench").unwrap());
    NodeWorker::new(shared, 1, &[0], &[1, 2, 3, 4]).unwrap()
}

fn indication(step: i64) -> pb::RicIndication {
    pb::RicIndication {
        ric_request_id: None,
        ran_function_id: e2::KPM_FUNCTION_ID,
        sequence_number: step as u64,
        collection_time_ms: T0_MS + 100 * step,
        ue_reports: (0..UES)
            .map(|u| pb::UeReport {
                ue_id: format!("uav-{u:04}"),
                serving: Some(e2::cell_cgi(0).to_pb()),
                cells: (0..5)
                    .map(|k| pb::CellMeasurement {
                        cgi: Some(e2::cell_cgi(k).to_pb()),
                        ss_rsrp_dbm: -90.0,
                        // Serving strongest: no handovers, so every iteration does the same work.
                        ss_sinr_db: if k == 0 {
                            5.0
                        } else {
                            -2.0 - k as f64 - (u % 7) as f64
                        },
                    })
                    .collect(),
            })
            .collect(),
    }
}

fn control_loop(c: &mut Criterion) {
    let ind = indication(10);
    for policy in ["a3", "ddqn"] {
        let mut w = worker(policy);
        c.bench_function(&format!("on_indication/{policy}/{UES}_ues"), |b| {
            b.iter(|| black_box(w.on_indication(black_box(&ind))))
        });
    }
}

criterion_group!(benches, control_loop);
criterion_main!(benches);
