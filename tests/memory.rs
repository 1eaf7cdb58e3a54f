//! The worst inputs the limits allow keep the xApp's memory bounded: posting 2 h plans (the
//! longest allowed) until the session memory limit refuses them grows the resident set by
//! about the limit, not more; a session takes no more than it is counted; a hostile indication
//! decodes within what its decoding budget reserves. Alone in their test binary, so that no
//! other test shares the process, and one at a time ([`ONE_AT_A_TIME`]).

mod common;

use uav_handover::scenario::Scenario;
use uav_handover::wire::plan::parse_plans;
use uav_handover::xapp::{Shared, XappConfig};

/// The tests measure the process's memory: one at a time.
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// The heap, counted: what this binary holds now and at most since [`Heap::reset_peak`]
/// (the resident set cannot tell, as freed pages are reused without growing it).
struct Heap;

static HELD: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
static PEAK: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

impl Heap {
    fn held() -> usize {
        HELD.load(std::sync::atomic::Ordering::Relaxed)
    }
    fn peak() -> usize {
        PEAK.load(std::sync::atomic::Ordering::Relaxed)
    }
    fn reset_peak() {
        PEAK.store(Self::held(), std::sync::atomic::Ordering::Relaxed);
    }
    fn grew(by: usize) {
        let now = HELD.fetch_add(by, std::sync::atomic::Ordering::Relaxed) + by;
        PEAK.fetch_max(now, std::sync::atomic::Ordering::Relaxed);
    }
}

// SAFETY: every call is passed to the system allocator unchanged; only sizes are counted.
unsafe impl std::alloc::GlobalAlloc for Heap {
    unsafe fn alloc(&self, layout: std::alloc::Layout) -> *mut u8 {
        Self::grew(layout.size());
        // SAFETY: the caller's contract, passed on.
        unsafe { std::alloc::System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: std::alloc::Layout) -> *mut u8 {
        Self::grew(layout.size());
        // SAFETY: the caller's contract, passed on.
        unsafe { std::alloc::System.alloc_zeroed(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: std::alloc::Layout) {
        HELD.fetch_sub(layout.size(), std::sync::atomic::Ordering::Relaxed);
        // SAFETY: the caller's contract, passed on.
        unsafe { std::alloc::System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: std::alloc::Layout, new: usize) -> *mut u8 {
        if new > layout.size() {
            Self::grew(new - layout.size());
        } else {
            HELD.fetch_sub(layout.size() - new, std::sync::atomic::Ordering::Relaxed);
        }
        // SAFETY: the caller's contract, passed on.
        unsafe { std::alloc::System.realloc(ptr, layout, new) }
    }
}

#[global_allocator]
static GLOBAL: Heap = Heap;

#[test]
fn a_session_takes_no_more_than_it_is_counted() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|p| p.into_inner());
    // Many short sessions (the per-session state) and fewer long ones (the per-step state).
    for (policy, n, seconds) in [
        ("a3", 20_000, 20),
        ("planner", 20_000, 20),
        ("map-planner", 20_000, 20),
        ("planner", 200, 1800),
        ("map-planner", 200, 1800),
    ] {
        let before = Heap::held();
        // Room for every session: the point is what each takes, not the limit.
        let config = XappConfig {
            policy: policy.into(),
            max_sessions: 200_000,
            max_session_memory_bytes: 4 << 30,
            memory_limit_bytes: 8 << 30,
            ..XappConfig::default()
        };
        let sh = Shared::new(config, Scenario::default_scenario(), None).unwrap();
        let end = time::OffsetDateTime::from_unix_timestamp(1_797_195_600 + seconds)
            .unwrap()
            .format(&time::format_description::well_known::Rfc3339)
            .unwrap();
        let per = n.min(1000);
        for chunk in 0..n / per {
            let body: Vec<String> = (0..per)
                .map(|i| {
                    let ue = chunk * per + i;
                    format!(
                        r#"{{"ue_id": "{ue}", "waypoints": [
                        {{"x": 100, "y": 100, "z": 40, "time": "2026-12-13T21:00:00Z"}},
                        {{"x": 300, "y": 100, "z": 40, "time": "{end}"}}]}}"#
                    )
                })
                .collect();
            let body = format!("[{}]", body.join(","));
            let plans = parse_plans(body.as_bytes(), &sh.scenario, "j").unwrap();
            sh.store_plans(plans).unwrap();
        }
        let counted = sh.held_session_bytes();
        let grown = Heap::held().saturating_sub(before) as u64;
        eprintln!(
            "{policy}: {n} sessions of {seconds} s, {} B counted each, the heap grew {} B each",
            counted / n as u64,
            grown / n as u64
        );
        // The shared state (model, map, metrics) is in `grown` too: 8 MiB for it.
        assert!(
            grown <= counted + (8 << 20),
            "{policy}: the heap grew {grown} bytes for {counted} counted"
        );
        drop(sh);
    }
}

#[test]
fn a_hostile_indication_decodes_within_its_decoding_budget() {
    use uav_handover::e2::sm;
    use uav_handover::xapp::config::DECODE_AMPLIFICATION;
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|p| p.into_inner());
    let max = XappConfig::default().max_e2_message_bytes;
    // 31 UEs of label-less measurements, just under the message limit.
    let (msg, items) = densest_message(max + 4096);
    let before = Heap::held();
    Heap::reset_peak();
    let t = std::time::Instant::now();
    let decoded = sm::decode_indication_message(0, &msg);
    let took = t.elapsed();
    let peak = Heap::peak().saturating_sub(before);
    let e = decoded.expect_err("its names name no cell: refused after decoding");
    assert!(
        e.to_string().contains("names no cell"),
        "refused before decoding all: {e}"
    );
    let reserved = msg.len() * DECODE_AMPLIFICATION;
    eprintln!(
        "{} bytes of {} x {items} measurements: decoding peaked {} bytes of heap ({:.0}x \
         the message) in {took:?}, {reserved} reserved",
        msg.len(),
        31,
        peak,
        peak as f64 / msg.len() as f64
    );
    assert!(
        peak <= reserved,
        "decoding took {peak} bytes, {reserved} reserved"
    );
}

#[test]
fn the_worst_allowed_plans_keep_the_heap_within_the_session_memory_limit() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|p| p.into_inner());
    let before = Heap::held();
    let cap: u64 = 64 << 20;
    let config = XappConfig {
        policy: "a3".into(),
        max_session_memory_bytes: cap,
        ..XappConfig::default()
    };
    let sh = Shared::new(config, Scenario::default_scenario(), None).unwrap();
    let (mut stored, mut refused) = (0, 0);
    for i in 0..200 {
        // 2 h (max_plan_duration_s) between two waypoints: 72,002 samples held.
        let body = format!(
            r#"{{"ue_id": "uav-{i}", "waypoints": [
                {{"x": 100, "y": 100, "z": 40, "time": "2026-12-13T21:00:00Z"}},
                {{"x": 900, "y": 100, "z": 40, "time": "2026-12-13T23:00:00Z"}}]}}"#
        );
        let plans = parse_plans(body.as_bytes(), &sh.scenario, "worst").unwrap();
        match sh.store_plans(plans) {
            Ok(()) => stored += 1,
            Err(_) => refused += 1,
        }
    }
    assert!(
        stored > 0 && refused > 0,
        "{stored} stored, {refused} refused"
    );
    assert!(sh.held_session_bytes() <= cap);
    let grown = Heap::held().saturating_sub(before) as u64;
    eprintln!(
        "{stored} plans of 2 h held ({} bytes counted), the heap grew {grown} bytes",
        sh.held_session_bytes()
    );
    assert!(
        grown <= cap + cap / 2 + (16 << 20),
        "the heap grew {grown} bytes for a {cap}-byte plan limit"
    );
}

/// The densest E2SM-KPM message (31 UEs of label-less measurements) with at most `limit`
/// bytes, 4 KiB left for the framing around it.
fn densest_message(limit: usize) -> (Vec<u8>, usize) {
    let mut items = 65_535;
    loop {
        let m = uav_handover::e2::sm::novalue_flood(31, items).unwrap();
        if m.len() + 4096 <= limit {
            return (m, items);
        }
        items = items * 9 / 10;
    }
}

/// A valid indication header (collected now) and [`densest_message`] under `max`.
fn densest_indication(max: usize) -> (Vec<u8>, Vec<u8>) {
    use uav_handover::e2::sm;
    let now_ms = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap()
        .as_millis() as i64;
    let small = sm::Indication {
        collection_time_ms: now_ms,
        ues: vec![sm::UeReport {
            ue: 1,
            serving: uav_handover::e2::cell_cgi(0),
            cells: vec![sm::CellMeasurement {
                cgi: uav_handover::e2::cell_cgi(0),
                rsrp_dbm: -90.0,
                sinr_db: 3.0,
            }],
        }],
    };
    let (header, _) = sm::encode_indication(&small, "n").unwrap();
    (header, densest_message(max).0)
}

#[test]
fn the_worst_allowed_e2t_input_stays_within_its_budgets() {
    use uav_handover::emulator;
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|p| p.into_inner());
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .unwrap();
    rt.block_on(async {
        let (fake, addr) = common::fake_e2t::FakeE2t::serve(2).await;
        let dir = tempfile::tempdir().unwrap();
        // More nodes than the receive budget holds messages of (32 MiB / 1 MiB).
        let nodes = 40;
        let layout: Vec<_> = (0..nodes).map(|k| (vec![k % 5], vec![])).collect();
        let topology = common::fake_e2t::topology_file(dir.path(), &layout);
        let config = XappConfig {
            policy: "a3".into(),
            e2t_address: Some(addr),
            topology_file: Some(topology),
            // A hostile E2T dates its indications now: shedding by age is not what is tested.
            max_report_age_ms: 0,
            ..XappConfig::default()
        };
        let max = config.max_e2_message_bytes;
        let x = common::start(config, None).await;
        // A valid header (collected now) and the densest message under the size limit (room
        // left for E2T's own framing around it).
        let (header, flood) = densest_indication(max);
        let ready = |k: usize, n: usize| {
            let fake = fake.clone();
            async move { fake.subscription(&emulator::e2t::node_id(k), n).await }
        };
        for k in 0..nodes {
            ready(k, 1).await;
        }
        let before = Heap::held();
        Heap::reset_peak();
        // Every node sends a flood at once: each is refused after decoding (one at a time:
        // each reserves the whole decoding budget) or shed when the messages waiting to be
        // decoded hold the receive budget.
        let mut probe_worst = std::time::Duration::ZERO;
        let mut sent = 0;
        for _ in 0..1 {
            for k in 0..nodes {
                for _ in 0..50 {
                    let tx = ready(k, 1).await;
                    let m = emulator::e2t::indication_response(header.clone(), flood.clone());
                    if tx.send(Ok(m)).await.is_ok() {
                        sent += 1;
                        break;
                    }
                    tokio::time::sleep(std::time::Duration::from_millis(20)).await;
                }
            }
            let t = std::time::Instant::now();
            let (code, _) =
                common::request(&x.http, hyper::Method::GET, "/ric/v1/health/alive", vec![]).await;
            assert_eq!(code, 200);
            probe_worst = probe_worst.max(t.elapsed());
        }
        // Refused after decoding, shed waiting, or its stream ended while it arrived.
        let counted = |x: &common::Running| {
            x.metric("uav_handover_protocol_errors_total{reason=\"undecodable-indication\"}")
                + x.metric("uav_handover_indications_shed_total{reason=\"receive-budget\"}")
                + x.metric("uav_handover_protocol_errors_total{reason=\"receive-budget\"}")
        };
        let deadline = std::time::Instant::now() + std::time::Duration::from_secs(120);
        while counted(&x) < nodes as f64 && std::time::Instant::now() < deadline {
            tokio::time::sleep(std::time::Duration::from_millis(50)).await;
        }
        // Messages sent to a subscription as it ended are lost on the way: at least a round's.
        let text = uav_handover::xapp::metrics::render(&x.shared.registry);
        let seen: Vec<&str> = text
            .lines()
            .filter(|l| l.contains("protocol_errors_total{") || l.contains("indications_"))
            .collect();
        assert!(
            counted(&x) >= nodes as f64,
            "{} of {sent} refused or shed: {seen:?}",
            counted(&x)
        );
        let shed = x.metric("uav_handover_indications_shed_total{reason=\"receive-budget\"}");
        let cut = x.metric("uav_handover_protocol_errors_total{reason=\"receive-budget\"}");
        let peak = Heap::peak().saturating_sub(before);
        eprintln!(
            "{nodes} nodes, {sent} floods of {} bytes sent: heap peak +{} MB (the fake E2T's \
             copies included), {} refused after decoding, {shed} shed waiting, {cut} streams \
             ended arriving, health probe at worst {probe_worst:?}",
            flood.len(),
            peak >> 20,
            counted(&x) - shed - cut
        );
        // The budgets: 32 MiB received, 160 MiB decoding; the fake E2T holds up to three
        // copies of each node's message on its side of the loopback.
        let bound = (32 + 160 + 3 * nodes as u64 + 64) << 20;
        assert!(peak as u64 <= bound, "peak +{peak} bytes, bound {bound}");
        x.stop().await;
    });
}

#[test]
fn the_worst_allowed_rmr_input_stays_within_its_budgets() {
    use tokio::io::AsyncWriteExt;
    use uav_handover::e2::e2ap::{self, Pdu, RequestId};
    use uav_handover::e2::{CellTable, oransc};
    use uav_handover::emulator::oransc::{OranScEndpoint, OranScServer};
    use uav_handover::rmr::{Message, mtype};
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|p| p.into_inner());
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
        .unwrap();
    rt.block_on(async {
        // The emulator's subscription and E2 managers (unpaced, no flight): the xApp follows
        // its five nodes, then hostile peers flood its RMR port.
        let ep = OranScEndpoint::bind("127.0.0.1:0", "127.0.0.1:0")
            .await
            .unwrap();
        let rest = ep.http_addr().unwrap().to_string();
        let e2term = ep.rmr_addr().to_string();
        let s = Scenario::default_scenario();
        let dir = tempfile::tempdir().unwrap();
        let (layout, path) = common::oran_sc_topology(dir.path());
        let (tx, _rx) = tokio::sync::mpsc::unbounded_channel();
        let server = OranScServer::start(ep, &layout, CellTable::new(&s), false, tx)
            .await
            .unwrap();
        let rmr = common::free_addr();
        let config = XappConfig {
            policy: "a3".into(),
            ric: uav_handover::xapp::config::Ric::OranSc,
            oran_sc_submgr: Some(rest.clone()),
            oran_sc_e2mgr: Some(rest.clone()),
            oran_sc_client_host: Some("127.0.0.1".into()),
            oran_sc_notify_listen: "127.0.0.1:0".into(),
            rmr_listen: rmr.clone(),
            rmr_e2term: Some(e2term),
            topology_file: Some(path),
            // A hostile peer dates its indications now: shedding by age is not what is tested.
            max_report_age_ms: 0,
            e2_message_deadline_ms: 1000,
            ..XappConfig::default()
        };
        let max_frame = config.rmr_max_message_bytes;
        let max_e2sm = config.max_e2_message_bytes;
        let max_conns = config.rmr_max_connections;
        let x = common::start(config, None).await;
        let t = std::time::Instant::now();
        while x.shared.nodes().len() < 5 {
            assert!(
                t.elapsed() < std::time::Duration::from_secs(20),
                "nodes not followed"
            );
            tokio::time::sleep(std::time::Duration::from_millis(20)).await;
        }
        // The E2 event instance of each node's subscription, from the manager's list.
        let (_, subs) =
            common::request(&rest, hyper::Method::GET, "/ric/v1/subscriptions", vec![]).await;
        let subs: Vec<(i32, String)> = subs
            .as_array()
            .unwrap()
            .iter()
            .map(|d| {
                (
                    d["SubscriptionId"].as_i64().unwrap() as i32,
                    d["Meid"].as_str().unwrap().to_string(),
                )
            })
            .collect();
        assert_eq!(subs.len(), 5, "{subs:?}");
        // The densest E2SM-KPM message under the limit, in a valid E2AP indication.
        let (header, flood) = densest_indication(max_e2sm);
        let frames: std::sync::Arc<Vec<Vec<u8>>> = subs
            .iter()
            .map(|(instance, meid)| {
                let pdu = e2ap::encode(&Pdu::Indication(e2ap::Indication {
                    request: RequestId {
                        requestor: 1,
                        instance: *instance as u16,
                    },
                    ran_function: oransc::KPM_RAN_FUNCTION_ID,
                    action: 1,
                    sn: None,
                    report: true,
                    header: header.clone(),
                    message: flood.clone(),
                    call_process_id: None,
                }));
                let mut m = Message::new(mtype::RIC_INDICATION, pdu);
                m.sub_id = *instance;
                m.meid.clone_from(meid);
                m.encode().unwrap()
            })
            .collect::<Vec<_>>()
            .into();
        drop(flood);
        let before = Heap::held();
        Heap::reset_peak();
        // 1. Slow peers: each declares a frame at the size limit, sends half and stalls. Each
        //    holds its frame's bytes until the deadline ends its connection (or finds no room
        //    and is read past).
        let mut slow = Vec::new();
        for _ in 0..20 {
            let mut c = tokio::net::TcpStream::connect(&rmr).await.unwrap();
            let mut head = vec![0u8; 50];
            head[..4].copy_from_slice(&(max_frame as u32).to_le_bytes());
            head[4..8].copy_from_slice(&(max_frame as u32).to_be_bytes());
            head[8] = b'$';
            let _ = c.write_all(&head).await;
            let _ = c.write_all(&vec![0u8; max_frame / 2]).await;
            slow.push(c);
        }
        // 2. Fast peers: 40 connections, each two floods to every subscription, at once.
        let mut fast = Vec::new();
        for k in 0..40 {
            let frames = frames.clone();
            let rmr = rmr.clone();
            fast.push(tokio::spawn(async move {
                let Ok(mut c) = tokio::net::TcpStream::connect(&rmr).await else {
                    return 0;
                };
                let mut sent = 0;
                for _ in 0..2 {
                    let f = &frames[k % frames.len()];
                    if c.write_all(f).await.is_ok() {
                        sent += 1;
                    }
                }
                let _ = c.shutdown().await;
                sent
            }));
        }
        let mut sent = 0;
        for f in fast {
            sent += f.await.unwrap_or(0);
        }
        // 3. More connections than allowed: the extra ones are closed at accept.
        let mut extra = Vec::new();
        for _ in 0..max_conns + 5 {
            if let Ok(c) = tokio::net::TcpStream::connect(&rmr).await {
                extra.push(c);
            }
        }
        let probe = std::time::Instant::now();
        let (code, _) =
            common::request(&x.http, hyper::Method::GET, "/ric/v1/health/alive", vec![]).await;
        assert_eq!(code, 200);
        let probe = probe.elapsed();
        let m = |name: &str| x.metric(name);
        // Received (decided on, or shed) or refused as undecodable.
        let decided = || {
            m("uav_handover_indications_received_total")
                + m("uav_handover_protocol_errors_total{reason=\"undecodable-indication\"}")
        };
        let deadline = std::time::Instant::now() + std::time::Duration::from_secs(120);
        // Every flood received ends as decoded-and-refused (no UE of the scenario: nothing to
        // decide), shed or undecodable; the slow peers by their deadline.
        while (decided() < sent as f64
            || m("uav_handover_protocol_errors_total{reason=\"message-deadline\"}") < 1.0)
            && std::time::Instant::now() < deadline
        {
            tokio::time::sleep(std::time::Duration::from_millis(50)).await;
        }
        let shed = m("uav_handover_indications_shed_total{reason=\"receive-budget\"}");
        let deadlines = m("uav_handover_protocol_errors_total{reason=\"message-deadline\"}");
        let refused = m("uav_handover_connections_refused_total{reason=\"max-rmr-connections\"}");
        let peak = Heap::peak().saturating_sub(before);
        eprintln!(
            "RMR: {sent} floods of {} bytes sent over 40 connections, 20 slow peers, {} extra \
             connections: heap peak +{} MB (the test's own frames included), {} received, \
             {shed} shed, {deadlines} connections ended at the deadline, {refused} refused at \
             accept, health probe {probe:?}",
            frames[0].len(),
            extra.len(),
            peak >> 20,
            decided(),
        );
        assert!(decided() >= sent as f64, "{} of {sent} received", decided());
        assert!(shed >= 1.0, "nothing shed: the budget was not reached");
        assert!(deadlines >= 1.0, "no slow peer was ended at the deadline");
        assert!(
            refused >= 1.0,
            "no connection refused at rmr_max_connections"
        );
        // The budgets: 32 MiB received (frames waiting and partial), 160 MiB decoding; the
        // test holds its five frames and one half-frame buffer at a time.
        let ours = 6 * frames[0].len() as u64;
        let bound = (32 + 160 + 64) << 20;
        assert!(
            peak as u64 <= bound + ours,
            "peak +{peak} bytes, bound {bound} + the test's {ours}"
        );
        drop((slow, extra));
        x.stop().await;
        server.shutdown(std::time::Duration::from_secs(1)).await;
    });
}
