//! Hardening (issue "bounded resources, authenticated peers, ..."): each finding of the
//! red-team table has a test here, named for the behaviour it proves, over loopback.

use uav_handover::emulator;
use uav_handover::scenario::Scenario;
use uav_handover::xapp::XappConfig;

use crate::common;
use crate::common::{Running, request};

async fn start(config: XappConfig) -> Running {
    common::start(config, None).await
}

fn a3() -> XappConfig {
    common::policy("a3")
}

/// A plan for `ue` from 21:00 lasting `seconds`.
fn plan(ue: &str, seconds: u64) -> String {
    let end = time::OffsetDateTime::from_unix_timestamp(1_797_195_600 + seconds as i64)
        .unwrap()
        .format(&time::format_description::well_known::Rfc3339)
        .unwrap();
    format!(
        r#"{{"ue_id": "{ue}", "waypoints": [
            {{"x": 100, "y": 100, "z": 40, "time": "2026-12-13T21:00:00Z"}},
            {{"x": 900, "y": 100, "z": 40, "time": "{end}"}}]}}"#
    )
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_24h_plan_is_refused_naming_the_limit() {
    let x = start(a3()).await;
    let path = "/a1-ei/v1/ei-jobs/j/results";
    let (code, body) = request(
        &x.http,
        hyper::Method::POST,
        path,
        plan("u1", 86_400).into_bytes(),
    )
    .await;
    assert_eq!(code, 400, "{body}");
    assert_eq!(body["field"], "waypoints[1].time");
    assert!(
        body["error"]
            .as_str()
            .unwrap()
            .contains("max_plan_duration_s"),
        "{body}"
    );
    assert_eq!(
        x.metric("uav_handover_plans_refused_total{reason=\"invalid\"}"),
        1.0
    );
    assert_eq!(x.metric("uav_handover_session_memory_bytes"), 0.0);
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn held_plans_stay_under_the_memory_limit_and_deleting_a_job_frees_them() {
    // 1 MiB of plans: a 2 h plan at 100 ms is 72,000 samples x 24 B = 1.7 MB, too much; 20
    // minutes (12,002 samples, 288 kB) fits three times.
    let cap = 1 << 20;
    let x = start(XappConfig {
        max_session_memory_bytes: cap,
        ..a3()
    })
    .await;
    let post = |job: &str, ue: &str, s: u64| {
        let (http, path, body) = (
            x.http.clone(),
            format!("/a1-ei/v1/ei-jobs/{job}/results"),
            plan(ue, s),
        );
        async move { request(&http, hyper::Method::POST, &path, body.into_bytes()).await }
    };
    let (code, body) = post("big", "u0", 7200).await;
    assert_eq!(code, 507, "{body}");
    assert!(
        body["error"]
            .as_str()
            .unwrap()
            .contains("max_session_memory_bytes"),
        "{body}"
    );
    for i in 0..3 {
        assert_eq!(post("a", &format!("u{i}"), 1200).await.0, 204);
    }
    assert_eq!(
        post("b", "u9", 1200).await.0,
        507,
        "the fourth does not fit"
    );
    let held = x.metric("uav_handover_session_memory_bytes");
    assert!(held > 0.0 && held <= cap as f64, "{held}");
    assert_eq!(x.shared.held_session_bytes() as f64, held);
    assert_eq!(
        x.metric("uav_handover_plans_refused_total{reason=\"memory\"}"),
        2.0
    );
    // A replaced plan is not counted twice.
    assert_eq!(post("a", "u0", 1200).await.0, 204);
    assert_eq!(x.metric("uav_handover_session_memory_bytes"), held);
    let (code, _) = request(
        &x.http,
        hyper::Method::DELETE,
        "/a1-ei/v1/ei-jobs/a",
        vec![],
    )
    .await;
    assert_eq!(code, 204);
    assert_eq!(x.metric("uav_handover_session_memory_bytes"), 0.0);
    assert_eq!(x.metric("uav_handover_flight_plans"), 0.0);
    let (code, body) = request(
        &x.http,
        hyper::Method::DELETE,
        "/a1-ei/v1/ei-jobs/a",
        vec![],
    )
    .await;
    assert_eq!((code, body["field"].as_str()), (404, Some("ei_job_id")));
    assert_eq!(post("b", "u9", 1200).await.0, 204, "room again");
    let (code, _) = request(&x.http, hyper::Method::DELETE, "/v1/uavs/u9", vec![]).await;
    assert_eq!(code, 204);
    assert_eq!(x.metric("uav_handover_session_memory_bytes"), 0.0);
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_body_limit_and_a_bad_path_answer_json_naming_the_field() {
    let x = start(a3()).await;
    let big = vec![b' '; (1 << 20) + 10];
    let (code, body) = request(
        &x.http,
        hyper::Method::POST,
        "/a1-ei/v1/ei-jobs/j/results",
        big,
    )
    .await;
    assert_eq!(code, 413);
    assert_eq!(body["field"], "$");
    assert!(
        body["error"].as_str().unwrap().contains("max_plan_bytes"),
        "{body}"
    );
    // A job id that is not UTF-8 once percent-decoded, and one with CR/LF.
    for job in ["%FF", "a%0D%0Ab"] {
        let (code, body) = request(
            &x.http,
            hyper::Method::POST,
            &format!("/a1-ei/v1/ei-jobs/{job}/results"),
            plan("u1", 60).into_bytes(),
        )
        .await;
        assert_eq!(code, 400, "{job}: {body}");
        assert_eq!(body["field"], "ei_job_id", "{job}: {body}");
    }
    x.stop().await;
}

#[test]
fn sigterm_drains_and_exits_cleanly_within_5_s() {
    use std::process::{Command, Stdio};
    use std::time::{Duration, Instant};
    let (grpc, http) = (crate::common::free_addr(), crate::common::free_addr());
    let mut child = Command::new(env!("CARGO_BIN_EXE_uav-handover"))
        .args([
            "serve",
            "--policy",
            "a3",
            "--grpc-listen",
            &grpc,
            "--http-listen",
            &http,
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let ready = Instant::now();
    loop {
        if std::net::TcpStream::connect(&http).is_ok() {
            break;
        }
        assert!(
            ready.elapsed() < Duration::from_secs(30),
            "serve did not start"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    let sent = Instant::now();
    let kill = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        assert!(
            sent.elapsed() < Duration::from_secs(5),
            "still running 5 s after SIGTERM"
        );
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut log = String::new();
    use std::io::Read;
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut log)
        .unwrap();
    assert!(status.success(), "{status:?}: {log}");
    assert!(log.contains("SIGTERM"), "{log}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_connection_that_never_sends_its_headers_is_closed() {
    use tokio::io::{AsyncReadExt, AsyncWriteExt};
    let x = start(XappConfig {
        http_header_read_timeout_ms: 300,
        ..a3()
    })
    .await;
    let mut slow = tokio::net::TcpStream::connect(&x.http).await.unwrap();
    slow.write_all(b"GET /ric/v1/health/alive HTTP/1.1\r\nHost: x\r\n")
        .await
        .unwrap();
    let started = std::time::Instant::now();
    let mut buf = Vec::new();
    let read = tokio::time::timeout(
        std::time::Duration::from_secs(5),
        slow.read_to_end(&mut buf),
    )
    .await;
    assert!(read.is_ok(), "still open 5 s later");
    assert!(started.elapsed() < std::time::Duration::from_secs(3));
    // A well-behaved client is still served.
    let (code, _) = request(&x.http, hyper::Method::GET, "/ric/v1/health/ready", vec![]).await;
    assert_eq!(code, 200);
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn http_connections_beyond_the_limit_are_closed_and_counted() {
    use tokio::io::AsyncReadExt;
    let x = start(XappConfig {
        max_http_connections: 2,
        ..a3()
    })
    .await;
    let _a = tokio::net::TcpStream::connect(&x.http).await.unwrap();
    let _b = tokio::net::TcpStream::connect(&x.http).await.unwrap();
    tokio::time::sleep(std::time::Duration::from_millis(100)).await;
    let mut c = tokio::net::TcpStream::connect(&x.http).await.unwrap();
    let mut buf = [0u8; 16];
    let n = tokio::time::timeout(std::time::Duration::from_secs(2), c.read(&mut buf))
        .await
        .expect("closed at once")
        .unwrap_or(0);
    assert_eq!(n, 0, "the third connection is closed");
    assert_eq!(
        x.metric("uav_handover_connections_refused_total{reason=\"max-http-connections\"}"),
        1.0
    );
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn clients_that_stop_reading_are_closed_after_the_write_timeout_and_free_their_slots() {
    use tokio::io::AsyncWriteExt;
    let x = start(XappConfig {
        max_http_connections: 3,
        http_write_timeout_ms: 300,
        ..a3()
    })
    .await;
    // Three slow readers take every slot: each pipelines far more /metrics responses than
    // the socket buffers hold, and never reads one.
    let burst = "GET /metrics HTTP/1.1\r\nHost: x\r\n\r\n".repeat(20_000);
    let mut readers = Vec::new();
    for _ in 0..3 {
        let mut s = tokio::net::TcpStream::connect(&x.http).await.unwrap();
        s.write_all(burst.as_bytes()).await.unwrap();
        readers.push(s);
    }
    // Still held open by the clients; the xApp closes them once their responses stall, and a
    // well-behaved client is served again.
    let t = std::time::Instant::now();
    let served = loop {
        let health =
            common::try_request(&x.http, hyper::Method::GET, "/ric/v1/health/alive", vec![]);
        if let Ok(Ok((200, _))) =
            tokio::time::timeout(std::time::Duration::from_secs(1), health).await
        {
            break true;
        }
        if t.elapsed() > std::time::Duration::from_secs(10) {
            break false;
        }
        tokio::time::sleep(std::time::Duration::from_millis(100)).await;
    };
    assert!(
        served,
        "the slow readers still hold every connection after 10 s"
    );
    assert!(
        x.metric("uav_handover_connections_refused_total{reason=\"http-write-timeout\"}") >= 1.0
    );
    drop(readers);
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sessions_beyond_the_limit_are_refused_and_idle_ones_expire() {
    let x = start(XappConfig {
        max_sessions: 2,
        session_idle_expiry_s: 1,
        ..a3()
    })
    .await;
    let post = |ue: &str| {
        let (http, body) = (x.http.clone(), plan(ue, 60));
        async move {
            request(
                &http,
                hyper::Method::POST,
                "/a1-ei/v1/ei-jobs/j/results",
                body.into_bytes(),
            )
            .await
        }
    };
    assert_eq!(post("u1").await.0, 204);
    assert_eq!(post("u2").await.0, 204);
    let (code, body) = post("u3").await;
    assert_eq!(code, 507, "{body}");
    assert!(body["error"].as_str().unwrap().contains("max_sessions"));
    assert_eq!(
        post("u1").await.0,
        204,
        "a known UE's new plan is no new session"
    );
    assert_eq!(x.shared.session_count(), 2);
    // A plan still in the future (2099) is not expired, however idle.
    assert!(x.shared.remove_uav("u2"));
    let future = r#"{"ue_id": "u9", "waypoints": [
        {"x": 100, "y": 100, "z": 40, "time": "2099-01-01T00:00:00Z"},
        {"x": 900, "y": 100, "z": 40, "time": "2099-01-01T00:01:00Z"}]}"#
        .to_string();
    let (code, body) = request(
        &x.http,
        hyper::Method::POST,
        "/a1-ei/v1/ei-jobs/j/results",
        future.into_bytes(),
    )
    .await;
    assert_eq!(code, 204, "{body}");
    // The other plan (2026-12-13, one minute) is over: the sweep (every second here) removes
    // it once it has been idle for a second.
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(5);
    while x.shared.session_count() > 1 && std::time::Instant::now() < deadline {
        tokio::time::sleep(std::time::Duration::from_millis(100)).await;
    }
    assert_eq!(x.shared.session_count(), 1);
    assert!(
        x.shared.session_view("u9").is_some(),
        "the future plan stays"
    );
    assert_eq!(x.metric("uav_handover_sessions_expired_total"), 1.0);
    assert_eq!(x.metric("uav_handover_flight_plans"), 1.0);
    x.stop().await;
}

#[test]
fn log_format_json_writes_one_json_object_per_line() {
    let dir = tempfile::tempdir().unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_uav-handover"))
        .args(["--log-format", "json", "paths", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success());
    let log = String::from_utf8(out.stderr).unwrap();
    let lines: Vec<&str> = log.lines().collect();
    assert!(!lines.is_empty());
    for l in lines {
        let v: serde_json::Value = serde_json::from_str(l).unwrap_or_else(|e| panic!("{e}: {l}"));
        assert!(
            v["level"].is_string() && v["message"].is_string() && v.get("fields").is_none(),
            "{l}"
        );
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn chaos_100_subscription_drops_over_e2t_lose_nothing() {
    use uav_handover::policy::{Artefacts, PolicyKind};
    let (x, ep) = common::start_over_e2t(common::policy("greedy"), None).await;
    let s = Scenario::default_scenario();
    let mut o = common::e2t_fleet(&x, (0..10).collect(), 1500);
    // Every 15 steps the emulator's E2T ends one node's subscription (UNAVAILABLE) and waits
    // for the xApp to subscribe again: 99 drops in 1,500 steps.
    o.faults.drop_every = Some(15);
    let offline = emulator::offline_kpis(&s, &o, PolicyKind::Greedy, &Artefacts::none()).unwrap();
    let started = std::time::Instant::now();
    let r = common::fly_over_e2t(o, ep).await;
    common::assert_lost_nothing(&r, &offline);
    // Each drop is followed by a subscription at the shortest backoff (about 6 s in all here;
    // 324 s when the backoff doubled with every drop).
    assert!(
        started.elapsed() < std::time::Duration::from_secs(90),
        "{:?}",
        started.elapsed()
    );
    assert_eq!(x.metric("uav_handover_protocol_errors_total"), 0.0);
    assert_eq!(x.shared.session_count(), 10);
    eprintln!(
        "chaos over E2T: {} handovers through 99 subscription drops; decision latency p99 {:?} ms",
        r.handovers_applied, r.decision_latency_p99_ms
    );
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_body_that_drips_is_answered_408_and_its_connection_closed() {
    use tokio::io::{AsyncReadExt, AsyncWriteExt};
    let x = start(XappConfig {
        http_body_read_timeout_ms: 400,
        ..a3()
    })
    .await;
    let mut slow = tokio::net::TcpStream::connect(&x.http).await.unwrap();
    // Headers at once, then the body a byte at a time, too slowly.
    slow.write_all(
        b"POST /a1-ei/v1/ei-jobs/j/results HTTP/1.1\r\nHost: x\r\n\
          Content-Type: application/json\r\nContent-Length: 1000\r\n\r\n{",
    )
    .await
    .unwrap();
    let started = std::time::Instant::now();
    let drip = async {
        for _ in 0..20 {
            tokio::time::sleep(std::time::Duration::from_millis(150)).await;
            if slow.write_all(b" ").await.is_err() {
                break;
            }
        }
    };
    drip.await;
    let mut buf = Vec::new();
    let read = tokio::time::timeout(
        std::time::Duration::from_secs(5),
        slow.read_to_end(&mut buf),
    )
    .await;
    assert!(read.is_ok(), "the connection is still open");
    let text = String::from_utf8_lossy(&buf);
    assert!(text.starts_with("HTTP/1.1 408"), "{text}");
    assert!(text.contains("http_body_read_timeout_ms"), "{text}");
    assert!(started.elapsed() < std::time::Duration::from_secs(4));
    assert_eq!(
        x.metric("uav_handover_connections_refused_total{reason=\"http-body-timeout\"}"),
        1.0
    );
    assert_eq!(x.shared.session_count(), 0);
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn one_peer_cannot_hold_every_connection_slot() {
    let x = start(XappConfig {
        max_http_connections_per_peer: 3,
        ..a3()
    })
    .await;
    let mut held = Vec::new();
    for _ in 0..3 {
        held.push(tokio::net::TcpStream::connect(&x.http).await.unwrap());
    }
    // The fourth from the same address is closed on accept ...
    let mut fourth = tokio::net::TcpStream::connect(&x.http).await.unwrap();
    let mut buf = [0u8; 1];
    use tokio::io::AsyncReadExt;
    let closed =
        tokio::time::timeout(std::time::Duration::from_secs(3), fourth.read(&mut buf)).await;
    assert!(
        matches!(closed, Ok(Ok(0)) | Ok(Err(_))),
        "not closed: {closed:?}"
    );
    assert_eq!(
        x.metric(
            "uav_handover_connections_refused_total{reason=\"max-http-connections-per-peer\"}"
        ),
        1.0
    );
    // ... and one slot frees as soon as one of the three goes.
    drop(held.pop());
    tokio::time::sleep(std::time::Duration::from_millis(200)).await;
    let (code, _) = request(&x.http, hyper::Method::GET, "/ric/v1/health/alive", vec![]).await;
    assert_eq!(code, 200);
    x.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn grpc_connections_beyond_the_cap_are_closed_and_counted() {
    use tokio::io::AsyncReadExt;
    let x = start(a3()).await;
    let cap = uav_handover::xapp::GRPC_CONNECTIONS;
    let mut held = Vec::new();
    for _ in 0..cap {
        held.push(tokio::net::TcpStream::connect(&x.grpc).await.unwrap());
    }
    tokio::time::sleep(std::time::Duration::from_millis(300)).await;
    let mut over = tokio::net::TcpStream::connect(&x.grpc).await.unwrap();
    let mut buf = [0u8; 64];
    let r = tokio::time::timeout(std::time::Duration::from_secs(3), over.read(&mut buf)).await;
    assert!(matches!(r, Ok(Ok(0)) | Ok(Err(_))), "not closed: {r:?}");
    assert_eq!(
        x.metric("uav_handover_connections_refused_total{reason=\"max-grpc-connections\"}"),
        1.0
    );
    x.stop().await;
}

#[test]
fn a_start_up_error_is_one_json_line_with_its_message_at_the_top_when_json_is_asked() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_uav-handover"))
        .args(["--log-format", "json", "serve", "--policy", "nonsense"])
        .env("UAV_HANDOVER_HTTP_LISTEN", "127.0.0.1:0")
        .env("UAV_HANDOVER_GRPC_LISTEN", "127.0.0.1:0")
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    let last = err.lines().last().unwrap_or_default();
    let v: serde_json::Value = serde_json::from_str(last).unwrap_or_else(|e| panic!("{e}: {err}"));
    assert_eq!(v["level"], "ERROR");
    assert!(v["message"].as_str().unwrap().contains("policy"), "{v}");
}

#[test]
fn serving_beyond_loopback_in_plaintext_without_a_token_says_so_at_start_up() {
    use std::io::{BufRead, BufReader};
    use std::process::{Command, Stdio};
    let warned = |http: &str| {
        let mut child = Command::new(env!("CARGO_BIN_EXE_uav-handover"))
            .args(["serve", "--policy", "a3", "--grpc-listen", "127.0.0.1:0"])
            .args(["--http-listen", http])
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut said = false;
        for line in BufReader::new(child.stderr.take().unwrap()).lines() {
            let line = line.unwrap();
            said |= line.contains("listening beyond loopback without TLS");
            // The warning comes before readiness: the serving line is the last to wait for.
            if line.contains("xApp serving") {
                break;
            }
        }
        let _ = child.kill();
        let _ = child.wait();
        said
    };
    assert!(warned("0.0.0.0:0"), "no warning on 0.0.0.0");
    assert!(!warned("127.0.0.1:0"), "a warning on loopback");
}
