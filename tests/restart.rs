//! State that survives a restart: `serve --state-dir` is killed with SIGKILL after a flight and
//! started again; its plans, sessions (serving cell, counters) and metric counters are back, and
//! a second flight against the restarted xApp still ends with counters = ground truth.

use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use tokio_util::sync::CancellationToken;
use uav_handover::emulator;
use uav_handover::scenario::Scenario;
use uav_handover::wire::prometheus::sample;

mod common;

fn free() -> String {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .to_string()
}

fn serve(state: &std::path::Path, e2: &str, http: &str) -> Child {
    let child = Command::new(env!("CARGO_BIN_EXE_uav-handover"))
        .args([
            "serve",
            "--policy",
            "greedy",
            "--e2-listen",
            e2,
            "--http-listen",
            http,
        ])
        .arg("--state-dir")
        .arg(state)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let t = Instant::now();
    while get(http, "/ric/v1/health/ready").map(|(c, _)| c) != Some(200) {
        assert!(
            t.elapsed() < Duration::from_secs(30),
            "serve did not get ready"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    child
}

/// A plain HTTP/1.0 GET; status and body.
fn get(http: &str, path: &str) -> Option<(u16, String)> {
    use std::io::{Read, Write};
    let mut s = std::net::TcpStream::connect(http).ok()?;
    s.write_all(format!("GET {path} HTTP/1.0\r\nHost: x\r\n\r\n").as_bytes())
        .ok()?;
    let mut out = String::new();
    s.read_to_string(&mut out).ok()?;
    let code = out.split_whitespace().nth(1)?.parse().ok()?;
    let body = out.split_once("\r\n\r\n").map(|(_, b)| b.to_string())?;
    Some((code, body))
}

fn fly(e2: &str, http: &str) -> emulator::EmulatorReport {
    let s = Scenario::default_scenario();
    let o = common::fleet(e2, http, vec![4, 8], 600);
    tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .unwrap()
        .block_on(emulator::run(&s, o, CancellationToken::new(), &|_, _| {}))
        .unwrap()
}

#[test]
fn sigkill_and_restart_lose_no_plan_no_session_and_no_counter() {
    let dir = tempfile::tempdir().unwrap();
    let (e2, http) = (free(), free());
    let mut first = serve(dir.path(), &e2, &http);
    let r = fly(&e2, &http);
    assert!(r.ground_truth_match && r.handovers_applied > 0);
    // One snapshot period (1 s) for the sessions and counters.
    std::thread::sleep(Duration::from_millis(1500));
    let (_, uavs_before) = get(&http, "/v1/uavs").unwrap();
    let (_, metrics_before) = get(&http, "/metrics").unwrap();
    let acked = |m: &str| sample(m, "uav_handover_handover_commands_acknowledged_total");
    let acked_before = acked(&metrics_before).unwrap();
    assert_eq!(acked_before as u64, r.handovers_applied);
    first.kill().unwrap(); // SIGKILL: no drain, no final snapshot
    first.wait().unwrap();

    let mut second = serve(dir.path(), &e2, &http);
    let (_, uavs_after) = get(&http, "/v1/uavs").unwrap();
    let before: serde_json::Value = serde_json::from_str(&uavs_before).unwrap();
    let after: serde_json::Value = serde_json::from_str(&uavs_after).unwrap();
    assert_eq!(after.as_array().unwrap().len(), 2, "{after}");
    for (b, a) in before
        .as_array()
        .unwrap()
        .iter()
        .zip(after.as_array().unwrap())
    {
        for field in [
            "ue_id",
            "serving_cell",
            "stats",
            "plan_start",
            "plan_duration_s",
        ] {
            assert_eq!(a[field], b[field], "{field} after the restart");
        }
    }
    let (_, metrics_after) = get(&http, "/metrics").unwrap();
    assert_eq!(acked(&metrics_after), Some(acked_before));
    assert_eq!(
        sample(&metrics_after, "uav_handover_flight_plans"),
        Some(2.0)
    );
    // The restarted xApp serves a new flight, its counters continuing.
    let r2 = fly(&e2, &http);
    assert!(r2.ground_truth_match);
    second.kill().unwrap();
    second.wait().unwrap();
}
