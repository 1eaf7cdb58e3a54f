//! State that survives a restart: `serve --state-dir` (a client of the emulator's E2T) is killed
//! with SIGKILL after a flight and started again; its plans, sessions (serving cell, counters)
//! and metric counters are back, and a second flight against the restarted xApp still ends with
//! counters = ground truth. A SIGKILL in the middle of a flight: the emulator's E2T takes the
//! restarted xApp's new subscriptions, and the flight ends with no plan and no session lost.

use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use tokio_util::sync::CancellationToken;
use uav_handover::emulator;
use uav_handover::scenario::Scenario;
use uav_handover::wire::prometheus::sample;

use crate::common;

/// A port for a listener bound, let go and bound again across restarts ([`common::free_addr`]).
fn free() -> String {
    common::free_addr()
}

/// `serve --state-dir state` over E2T at `e2t`, not yet ready.
fn spawn(state: &std::path::Path, grpc: &str, http: &str, e2t: &str) -> Child {
    spawn_on(state, grpc, http, &Ric::e2t(e2t))
}

/// How `serve` reaches its RIC: its flags, and the environment (keys without a flag).
struct Ric {
    args: Vec<String>,
    env: Vec<(&'static str, &'static str)>,
}

impl Ric {
    fn e2t(e2t: &str) -> Self {
        Ric {
            args: vec!["--e2t".into(), e2t.into()],
            env: vec![],
        }
    }
}

/// `serve --state-dir state` reaching its RIC with `ric`, not yet ready.
fn spawn_on(state: &std::path::Path, grpc: &str, http: &str, ric: &Ric) -> Child {
    let mut c = Command::new(env!("CARGO_BIN_EXE_uav-handover"));
    c.args([
        "serve",
        "--policy",
        "greedy",
        "--grpc-listen",
        grpc,
        "--http-listen",
        http,
    ])
    .args(&ric.args)
    .envs(ric.env.iter().copied())
    .arg("--state-dir")
    .arg(state);
    c.stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap()
}

fn serve(state: &std::path::Path, grpc: &str, http: &str, e2t: &str) -> Child {
    let child = spawn(state, grpc, http, e2t);
    ready(http);
    child
}

/// Waits for `serve` at `http` to answer ready.
fn ready(http: &str) {
    let t = Instant::now();
    while get(http, "/ric/v1/health/ready").map(|(c, _)| c) != Some(200) {
        assert!(
            t.elapsed() < Duration::from_secs(30),
            "serve did not get ready"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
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

/// Flies paths 4 and 8 with the emulator's E2T bound at `e2t` (where the xApp dials it).
fn fly(e2t: &str, http: &str) -> emulator::EmulatorReport {
    let s = Scenario::default_scenario();
    let o = common::fleet(http, vec![4, 8], 600);
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .unwrap();
    rt.block_on(async {
        // The previous flight's listener on the same port may still be closing.
        let t = Instant::now();
        let ep = loop {
            match emulator::e2t::E2tEndpoint::bind(e2t).await {
                Ok(ep) => break ep,
                Err(_) if t.elapsed() < Duration::from_secs(10) => {
                    tokio::time::sleep(Duration::from_millis(50)).await;
                }
                Err(e) => panic!("{e2t}: {e}"),
            }
        };
        emulator::run(&s, o, ep, CancellationToken::new(), &|_, _| {}).await
    })
    .unwrap()
}

#[test]
fn sigkill_and_restart_lose_no_plan_no_session_and_no_counter() {
    let dir = tempfile::tempdir().unwrap();
    let (grpc, http, e2t) = (free(), free(), free());
    let mut first = serve(dir.path(), &grpc, &http, &e2t);
    let r = fly(&e2t, &http);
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

    let mut second = serve(dir.path(), &grpc, &http, &e2t);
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
    let r2 = fly(&e2t, &http);
    assert!(r2.ground_truth_match);
    second.kill().unwrap();
    second.wait().unwrap();
}

#[test]
fn sigkill_mid_flight_over_e2t_loses_no_plan_no_session_and_no_count() {
    use uav_handover::emulator::e2t::E2tEndpoint;
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .unwrap();
    let ep = rt.block_on(E2tEndpoint::bind("127.0.0.1:0")).unwrap();
    let e2t = ep.local_addr().unwrap().to_string();
    kill_mid_flight(&rt, ep.into(), &Ric::e2t(&e2t));
}

#[test]
fn sigkill_mid_flight_over_oran_sc_loses_no_plan_no_session_and_no_count() {
    use uav_handover::emulator::oransc::OranScEndpoint;
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .unwrap();
    let ep = rt
        .block_on(OranScEndpoint::bind("127.0.0.1:0", "127.0.0.1:0"))
        .unwrap();
    let dir = tempfile::tempdir().unwrap();
    let (_, topology) = common::oran_sc_topology(dir.path());
    // The restarted xApp listens where the first did (RMR and notifications).
    let args: Vec<String> = [
        "--oran-sc",
        &ep.http_addr().unwrap().to_string(),
        "--rmr-e2term",
        &ep.rmr_addr().to_string(),
        "--rmr-listen",
        &free(),
        "--oran-sc-notify-listen",
        &free(),
        "--oran-sc-client-host",
        "127.0.0.1",
        "--topology-file",
        &topology.to_string_lossy(),
    ]
    .map(String::from)
    .to_vec();
    // Paced by the emulator, as `demo --ric oran-sc` sets it.
    let env = vec![
        ("UAV_HANDOVER_ORAN_SC_PACING", "true"),
        ("UAV_HANDOVER_ORAN_SC_AUDIT_MS", "100"),
    ];
    kill_mid_flight(&rt, ep.into(), &Ric { args, env });
}

/// `serve` (with `ric`, its RIC's flags) is killed with SIGKILL mid-flight and started again
/// on the same state directory: no plan, no session and no count lost.
fn kill_mid_flight(rt: &tokio::runtime::Runtime, ep: emulator::RicEndpoint, ric: &Ric) {
    use std::sync::Mutex;
    let dir = tempfile::tempdir().unwrap();
    let (grpc, http) = (free(), free());
    let first = spawn_on(dir.path(), &grpc, &http, ric);
    ready(&http);
    let child = Mutex::new(first);
    // The emulator reports progress every 50 steps; once past step 300 a killer thread sends
    // SIGKILL (no drain, no final snapshot) at once, so mostly in the middle of a step, and
    // starts `serve` again on the same state directory. The emulator's E2T waits for the new
    // process to subscribe and sends it the step's indications again.
    use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering::SeqCst};
    let reached = AtomicUsize::new(0);
    let killed = AtomicBool::new(false);
    let done = AtomicBool::new(false);
    // The first step reported after the kill: every handover from there on was commanded by
    // the restarted process.
    let after = AtomicUsize::new(usize::MAX);
    let progress = |t: usize, _: usize| {
        reached.store(t, SeqCst);
        if killed.load(SeqCst) && after.load(SeqCst) == usize::MAX {
            after.store(t, SeqCst);
        }
    };
    let killer = || {
        while reached.load(SeqCst) < 300 {
            if done.load(SeqCst) {
                return; // the flight ended (or failed) before step 300: asserted below
            }
            std::thread::sleep(Duration::from_millis(1));
        }
        let mut c = child.lock().unwrap();
        c.kill().unwrap();
        killed.store(true, SeqCst);
        c.wait().unwrap();
        *c = spawn_on(dir.path(), &grpc, &http, ric);
    };
    let o = common::fleet(&http, vec![4, 8], 600);
    let s = Scenario::default_scenario();
    let r = std::thread::scope(|scope| {
        scope.spawn(killer);
        let r = rt.block_on(emulator::run(
            &s,
            o,
            ep,
            CancellationToken::new(),
            &progress,
        ));
        done.store(true, SeqCst);
        r
    })
    .unwrap();
    assert!(killed.load(SeqCst), "the xApp was not killed");
    let kill_at = after.load(SeqCst);
    assert!(kill_at < 600, "no step reported after the kill");
    // Every UAV flew its whole plan, and the restarted xApp went on commanding handovers.
    assert_eq!(r.steps, 600);
    let after_kill: usize = r
        .uavs
        .iter()
        .map(|u| {
            assert_eq!(u.serving.len(), 600, "UAV {} did not finish", u.ue_id);
            u.serving[kill_at..]
                .windows(2)
                .filter(|w| w[0] != w[1])
                .count()
        })
        .sum();
    assert!(after_kill > 0, "no handover after the restart");
    // No plan and no session lost; each session's serving cell is where its UAV ended.
    let (_, uavs) = get(&http, "/v1/uavs").unwrap();
    let uavs: serde_json::Value = serde_json::from_str(&uavs).unwrap();
    let uavs = uavs.as_array().unwrap();
    assert_eq!(uavs.len(), 2, "{uavs:?}");
    for (view, truth) in uavs.iter().zip(&r.uavs) {
        assert_eq!(view["ue_id"], truth.ue_id.as_str());
        assert_eq!(
            view["serving_cell"].as_u64(),
            truth.serving.last().map(|&c| c as u64),
            "{view}"
        );
    }
    let (_, metrics) = get(&http, "/metrics").unwrap();
    assert_eq!(sample(&metrics, "uav_handover_flight_plans"), Some(2.0));
    // Counters = ground truth across the kill: every command and answer was written ahead to
    // the journal, and a command whose answer died with the killed process was settled by the
    // first report after it.
    let acked = sample(
        &metrics,
        "uav_handover_handover_commands_acknowledged_total",
    )
    .unwrap();
    let confirmed = sample(
        &metrics,
        "uav_handover_handovers_confirmed_after_restart_total",
    )
    .unwrap_or(0.0);
    eprintln!(
        "killed before step {kill_at}: {} handovers happened, {acked} acknowledged by the xApp's \
         counters ({confirmed} confirmed by a report after the restart); {after_kill} after the \
         restart",
        r.handovers_applied
    );
    assert_eq!(
        acked, r.handovers_applied as f64,
        "counters != ground truth"
    );
    for (view, truth) in uavs.iter().zip(&r.uavs) {
        let happened = truth.serving.windows(2).filter(|w| w[0] != w[1]).count();
        assert_eq!(
            view["stats"]["handovers"].as_u64(),
            Some(happened as u64),
            "{view}"
        );
    }
    let mut last = child.into_inner().unwrap();
    last.kill().unwrap();
    last.wait().unwrap();
}
