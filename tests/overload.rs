//! Overload over E2T: an E2T that offers indications several times faster than the xApp can
//! decode them. The xApp sheds what is older than `max_report_age_ms` unread (counted), decides
//! on fresh reports, accounts for every indication it was given, keeps its memory bounded and
//! keeps answering its probes. Alone in its test binary, so that the RSS it reads is its own.
//!
//! The E2T here is a minimal fake (`tests/common/fake_e2t.rs`: `SubscriptionService` only) that sends
//! pre-encoded E2SM-KPM indications, so that offering one costs far less than decoding it; the
//! emulator's E2T encodes each one, at about the xApp's decode cost, and could not overload it.

mod common;

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

use uav_handover::e2::cell_cgi;
use uav_handover::e2::sm::{self, CellMeasurement, Indication, UeReport};
use uav_handover::emulator;
use uav_handover::wire::metric_names as names;
use uav_handover::wire::prometheus::{histogram_quantile, sample};
use uav_handover::xapp::{self, XappConfig};

/// Indications the fake E2T holds for a subscriber that reads slowly; beyond, it drops.
const QUEUE: usize = 512;
/// UEs per indication (each one decoded by the xApp: about 11 us a UE of 5 cells).
const UES: u64 = 100;

fn unix_ms() -> i64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_millis() as i64)
}

/// An indication's message (the costly part, encoded once) and a header of `ms`.
fn encoded(ms: i64) -> (Vec<u8>, Vec<u8>) {
    let cells: Vec<CellMeasurement> = (0..5)
        .map(|c| CellMeasurement {
            cgi: cell_cgi(c),
            rsrp_dbm: -90.0 - c as f64,
            sinr_db: 3.0 - c as f64,
        })
        .collect();
    let ind = Indication {
        collection_time_ms: ms,
        ues: (1..=UES)
            .map(|ue| UeReport {
                ue,
                serving: cell_cgi(0),
                cells: cells.clone(),
            })
            .collect(),
    };
    sm::encode_indication(&ind, &emulator::e2t::node_id(0)).unwrap()
}

/// A header of collection time `ms` (the header alone is cheap to make).
fn header(ms: i64) -> Vec<u8> {
    let one = Indication {
        collection_time_ms: ms,
        ues: vec![UeReport {
            ue: 1,
            serving: cell_cgi(0),
            cells: vec![CellMeasurement {
                cgi: cell_cgi(0),
                rsrp_dbm: -90.0,
                sinr_db: 0.0,
            }],
        }],
    };
    sm::encode_indication(&one, &emulator::e2t::node_id(0))
        .unwrap()
        .0
}

/// What one overload run measured.
#[derive(Debug)]
struct Run {
    offered: u64,
    delivered: u64,
    dropped_at_e2t: u64,
    received: f64,
    shed: f64,
    reports: f64,
    age_p99_ms: Option<f64>,
    probe_worst_ms: f64,
    probe_failures: u64,
    rss_growth_mb: f64,
    wall_s: f64,
}

/// Offers indications at `rate_per_ms` for `secs` to an xApp with `max_age_ms`, then one more
/// after the backlog has drained; returns what the xApp counted.
async fn overload(max_age_ms: u64, rate_per_ms: u64, secs: u64) -> Run {
    let (fake, addr) = common::fake_e2t::FakeE2t::serve(QUEUE).await;
    let dir = tempfile::tempdir().unwrap();
    let topo = dir.path().join("topology.json");
    let layout = vec![((0..5).collect::<Vec<usize>>(), Vec::new())];
    let json = serde_json::to_string(&emulator::e2t::topology(
        &layout,
        &uav_handover::e2::CellTable::numbered(5),
    ))
    .unwrap();
    std::fs::write(&topo, json).unwrap();
    let x = common::start(
        XappConfig {
            policy: "greedy".into(),
            e2t_address: Some(addr),
            topology_file: Some(topo),
            max_report_age_ms: max_age_ms,
            ..XappConfig::default()
        },
        None,
    )
    .await;
    let tx = fake.subscription(&emulator::e2t::node_id(0), 1).await;
    let (_, payload) = encoded(unix_ms());
    let rss_before = common::rss_bytes();
    // The probes an orchestrator sends stay answered through the overload.
    let probe_worst_us = Arc::new(AtomicU64::new(0));
    let probe_failures = Arc::new(AtomicU64::new(0));
    let probing = {
        let (http, worst) = (x.http.clone(), probe_worst_us.clone());
        let failures = probe_failures.clone();
        tokio::spawn(async move {
            loop {
                let t = Instant::now();
                let r = common::try_request(
                    &http,
                    hyper::Method::GET,
                    "/ric/v1/health/alive",
                    Vec::new(),
                )
                .await;
                if !matches!(r, Ok((200, _))) {
                    failures.fetch_add(1, Ordering::Relaxed);
                }
                worst.fetch_max(t.elapsed().as_micros() as u64, Ordering::Relaxed);
                tokio::time::sleep(Duration::from_millis(50)).await;
            }
        })
    };
    let start = Instant::now();
    let (mut offered, mut dropped) = (0u64, 0u64);
    let mut tick = tokio::time::interval(Duration::from_millis(1));
    tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Burst);
    let mut peak_rss = rss_before.unwrap_or(0);
    while start.elapsed() < Duration::from_secs(secs) {
        tick.tick().await;
        let h = header(unix_ms());
        for _ in 0..rate_per_ms {
            offered += 1;
            // An overloaded E2T drops what it cannot buffer (counted here, not by the xApp).
            if tx
                .try_send(Ok(emulator::e2t::indication_response(
                    h.clone(),
                    payload.clone(),
                )))
                .is_err()
            {
                dropped += 1;
            }
        }
        if offered % 1000 < rate_per_ms {
            peak_rss = peak_rss.max(common::rss_bytes().unwrap_or(0));
        }
    }
    let wall_s = start.elapsed().as_secs_f64();
    // Every delivered indication is accounted for (decided on or shed) once the backlog drains.
    let delivered = offered - dropped;
    let counted = |n: &str| x.metric(n);
    let deadline = Instant::now() + Duration::from_secs(60);
    while counted(names::INDICATIONS_RECEIVED_TOTAL) < delivered as f64 && Instant::now() < deadline
    {
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    // A fresh indication after the overload is decided on.
    let reports_before = counted(names::UE_REPORTS_RECEIVED_TOTAL);
    tx.send(Ok(emulator::e2t::indication_response(
        header(unix_ms()),
        payload.clone(),
    )))
    .await
    .unwrap();
    let deadline = Instant::now() + Duration::from_secs(10);
    while counted(names::UE_REPORTS_RECEIVED_TOTAL) < reports_before + UES as f64
        && Instant::now() < deadline
    {
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
    assert_eq!(
        counted(names::UE_REPORTS_RECEIVED_TOTAL),
        reports_before + UES as f64,
        "the fresh indication after the overload was not decided on"
    );
    probing.abort();
    let text = xapp::metrics::render(&x.shared.registry);
    let shed_name = format!("{}{{reason=\"stale\"}}", names::INDICATIONS_SHED_TOTAL);
    let run = Run {
        offered,
        delivered: delivered + 1,
        dropped_at_e2t: dropped,
        received: counted(names::INDICATIONS_RECEIVED_TOTAL),
        shed: sample(&text, &shed_name).unwrap_or(0.0),
        reports: counted(names::UE_REPORTS_RECEIVED_TOTAL),
        age_p99_ms: histogram_quantile(&text, names::REPORT_AGE_SECONDS, 0.99).map(|s| s * 1e3),
        probe_worst_ms: probe_worst_us.load(Ordering::Relaxed) as f64 / 1e3,
        probe_failures: probe_failures.load(Ordering::Relaxed),
        rss_growth_mb: rss_before.map_or(0.0, |b| peak_rss.saturating_sub(b) as f64 / 1e6),
        wall_s,
    };
    drop(tx);
    x.stop().await;
    run
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_overloaded_xapp_sheds_stale_indications_counts_each_and_decides_on_fresh_ones() {
    let max_age_ms = 100;
    // 10 indications of 100 UEs a millisecond: 1,000,000 UE reports/s offered, against the
    // ~28,000 UE decisions/s the xApp reaches over E2T in `bench` (about 35x).
    let r = overload(max_age_ms, 10, 3).await;
    let decided = r.received - r.shed;
    eprintln!(
        "offered {} indications in {:.1} s ({:.0}/s), {} dropped by the fake E2T's queue, \
         {} delivered; the xApp decided on {decided} ({:.0}/s: the offer is {:.1}x that), \
         shed {}; p99 age of what it decided on {:?} ms; worst probe {:.1} ms; RSS +{:.0} MB",
        r.offered,
        r.wall_s,
        r.offered as f64 / r.wall_s,
        r.dropped_at_e2t,
        r.delivered,
        decided / r.wall_s,
        r.offered as f64 / decided.max(1.0),
        r.shed,
        r.age_p99_ms,
        r.probe_worst_ms,
        r.rss_growth_mb
    );
    // Nothing lost inside the xApp: every delivered indication was decided on or counted shed,
    // and every report of a decided one was read.
    assert_eq!(r.received, r.delivered as f64, "{r:?}");
    assert_eq!(r.reports, decided * UES as f64, "{r:?}");
    assert!(
        r.offered as f64 / r.wall_s >= 5.0 * decided / r.wall_s,
        "not an overload: {r:?}"
    );
    assert!(r.shed > 0.0, "nothing shed under overload: {r:?}");
    // What it decided on was fresh: within the age limit plus one decode (a bucket's width of
    // histogram interpolation and a loaded machine's scheduling on top).
    let p99 = r.age_p99_ms.expect("report ages observed");
    assert!(p99 < (max_age_ms + 150) as f64, "{r:?}");
    assert!(
        r.probe_failures == 0 && r.probe_worst_ms < 1000.0,
        "probes starved: {r:?}"
    );
    assert!(r.rss_growth_mb < 300.0, "memory grew: {r:?}");

    // The same offer with shedding off: the xApp works through the E2T's backlog, every
    // decision on reports older than the queue is long.
    let off = overload(0, 10, 3).await;
    eprintln!(
        "shedding off: decided on {} of {} delivered, p99 age {:?} ms",
        off.received, off.delivered, off.age_p99_ms
    );
    assert_eq!(off.shed, 0.0, "{off:?}");
    assert_eq!(off.received, off.delivered as f64, "{off:?}");
    let p99_off = off.age_p99_ms.expect("report ages observed");
    assert!(
        p99_off > p99,
        "shedding did not make decisions fresher: {r:?} {off:?}"
    );
}
