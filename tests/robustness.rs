//! Hostile inputs on stable Rust: the inputs the fuzz targets (`fuzz/`, cargo-fuzz on nightly)
//! feed, driven here by proptest, so every machine runs them. Each property: no panic, and a
//! refusal is an error value, never a crash. Indications are also generated structurally (UE
//! ids, NR CGIs, SINR values including NaN and infinities), so the decoder is not the only part
//! that sees odd values.

use std::sync::Arc;

use proptest::prelude::*;
use uav_handover::e2::{self, Answer, Outcome, sm};
use uav_handover::scenario::Scenario;
use uav_handover::wire::plan::parse_plans;
use uav_handover::wire::telemetry::parse_telemetry;
use uav_handover::xapp::control::NodeWorker;
use uav_handover::xapp::{Shared, XappConfig};

fn shared() -> Arc<Shared> {
    let config = XappConfig {
        policy: "greedy".into(),
        ..XappConfig::default()
    };
    let sh = Shared::new(config, Scenario::default_scenario(), None).unwrap();
    let plan = br#"{"ue_id": "1", "waypoints": [
        {"x": 100, "y": 100, "z": 40, "time": "2026-12-13T21:00:00Z"},
        {"x": 900, "y": 100, "z": 40, "time": "2026-12-13T21:01:20Z"}]}"#;
    sh.store_plans(parse_plans(plan, &sh.scenario, "j").unwrap())
        .unwrap();
    sh
}

fn sinr() -> impl Strategy<Value = f64> {
    prop_oneof![
        -60.0..60.0f64,
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(-200.0),
        any::<f64>(),
    ]
}

fn cgi() -> impl Strategy<Value = e2::Cgi> {
    // Any valid NR CGI (TBCD digits, the MNC's third digit possibly the filler F, a 36-bit
    // NCI): the wire cannot carry another, the table must refuse the ones it does not know.
    let digit = || 0u8..10;
    prop_oneof![
        (0usize..7).prop_map(e2::cell_cgi),
        (
            [digit(), digit(), digit(), digit(), digit()],
            prop_oneof![digit(), Just(0xF)],
            0u64..(1 << 36),
        )
            .prop_map(|(d, mnc3, nci)| {
                let plmn = [d[1] << 4 | d[0], mnc3 << 4 | d[2], d[4] << 4 | d[3]];
                e2::Cgi::new(plmn, nci).expect("valid by construction")
            }),
    ]
}

fn report() -> impl Strategy<Value = sm::UeReport> {
    (
        prop_oneof![Just(1u64), 0u64..(1 << 40)],
        cgi(),
        proptest::collection::vec((cgi(), sinr()), 0..8),
    )
        .prop_map(|(ue, serving, cells)| sm::UeReport {
            ue,
            serving,
            cells: cells
                .into_iter()
                .map(|(cgi, s)| sm::CellMeasurement {
                    cgi,
                    rsrp_dbm: -90.0,
                    sinr_db: s,
                })
                .collect(),
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// What an E2T peer sends, as the xApp's E2T client reads it: E2SM-KPM header and message
    /// bytes, decoded and, where they decode, fed to the control loop.
    #[test]
    fn arbitrary_bytes_as_e2sm_kpm_indications_never_panic_the_control_loop(
        frames in proptest::collection::vec(
            (proptest::collection::vec(any::<u8>(), 0..32), proptest::collection::vec(any::<u8>(), 0..256)),
            1..8,
        )
    ) {
        let sh = shared();
        let mut w = NodeWorker::new(sh, 1, "gnb-1", &[0], &[1, 2, 3, 4]).unwrap();
        for (header, message) in frames {
            if let Ok(ind) = e2::sm::decode_indication(&header, &message) {
                let r = w.resolve(&ind);
                w.on_indication(&r);
            }
        }
    }

    #[test]
    fn structured_hostile_indications_never_panic_and_never_target_undeclared_cells(
        t_ms in prop_oneof![Just(1_797_195_600_000i64), any::<i64>()],
        reports in proptest::collection::vec(report(), 0..16),
    ) {
        let sh = shared();
        let mut w = NodeWorker::new(sh, 1, "gnb-1", &[0], &[1, 2]).unwrap();
        let ind = sm::Indication {
            collection_time_ms: t_ms,
            ues: reports,
        };
        let resolved = w.resolve(&ind);
        for r in resolved.reports() {
            prop_assert_eq!(r.serving, 0, "only the node's own cell serves");
        }
        for c in w.on_indication(&resolved) {
            prop_assert!(c.target == 1 || c.target == 2, "commanded to undeclared cell {}", c.target);
        }
        // Answers naming anything are counted, not trusted.
        w.on_answer(&Answer { ue: 1, instance: 7, outcome: Outcome::Acked });
    }

    #[test]
    fn arbitrary_bytes_as_flight_plans_are_refused_without_panicking(
        body in proptest::collection::vec(any::<u8>(), 0..512),
        job in "[ -~]{0,40}",
    ) {
        let _ = parse_plans(&body, &Scenario::default_scenario(), &job);
    }

    #[test]
    fn json_shaped_flight_plans_with_odd_values_never_panic(
        ue in "[ -~\n]{0,70}",
        xs in proptest::collection::vec(prop_oneof![any::<f64>().prop_map(|v| v.to_string()), Just("1e309".to_string()), Just("\"x\"".to_string()), Just("null".to_string())], 0..6),
        times in proptest::collection::vec("[0-9T:Z.+-]{0,30}", 0..6),
    ) {
        let wps: Vec<String> = xs.iter().zip(times.iter().chain(std::iter::repeat(&String::new())))
            .map(|(x, t)| format!(r#"{{"x": {x}, "y": 10, "z": 30, "time": "{t}"}}"#))
            .collect();
        let body = format!(r#"{{"ue_id": {ue:?}, "waypoints": [{}]}}"#, wps.join(","));
        let _ = parse_plans(body.as_bytes(), &Scenario::default_scenario(), "j");
    }

    #[test]
    fn arbitrary_telemetry_is_refused_without_panicking(
        body in proptest::collection::vec(any::<u8>(), 0..256),
        x in any::<f64>(), lat in any::<f64>(), t in "[ -~]{0,30}",
    ) {
        let s = Scenario::default_scenario();
        let _ = parse_telemetry(&body, &s);
        let shaped = format!(r#"{{"ue_id": "u", "time": {t:?}, "x": {x}, "y": 1, "z": 30, "lat": {lat}}}"#);
        let _ = parse_telemetry(shaped.as_bytes(), &s);
    }

    #[test]
    fn arbitrary_scenario_and_xapp_toml_are_refused_without_panicking(
        text in "[ -~\n]{0,300}",
        key in prop_oneof![Just("uav.speed_mps"), Just("handover.sinr_threshold_db"), Just("radio.position_jitter_m"), Just("area.width_m")],
        value in prop_oneof![any::<f64>().prop_map(|v| v.to_string()), Just("nan".to_string()), Just("inf".to_string()), Just("-1e308".to_string()), Just("\"x\"".to_string())],
    ) {
        let _ = Scenario::from_toml_str(&text, "fuzz.toml");
        let (table, k) = key.split_once('.').unwrap();
        let _ = Scenario::from_toml_str(&format!("[{table}]\n{k} = {value}\n"), "fuzz.toml");
        let _ = XappConfig::from_toml_str(&text);
        let _ = XappConfig::from_toml_str(&format!("max_plan_duration_s = {value}\nreport_period_ms = {value}\n"));
    }
}

/// A valid E2SM-KPM indication of `ues` UEs over 5 cells (what the emulator's E2T sends).
fn kpm_indication(ues: usize) -> (Vec<u8>, Vec<u8>) {
    let ind = sm::Indication {
        collection_time_ms: 1_797_195_600_000,
        ues: (0..ues as u64)
            .map(|u| sm::UeReport {
                ue: u + 1,
                serving: e2::cell_cgi(0),
                cells: (0..5)
                    .map(|k| sm::CellMeasurement {
                        cgi: e2::cell_cgi(k),
                        rsrp_dbm: -90.0 - k as f64,
                        sinr_db: 3.5 - k as f64,
                    })
                    .collect(),
            })
            .collect(),
    };
    sm::encode_indication(&ind, "e2:1/1").unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// What an E2T peer controls on the SD-RAN path: the ASN.1 APER payloads. Random bytes and
    /// valid encodings with bytes overwritten, inserted or cut: each decoder answers a value or
    /// an error, never a panic (rasn's decoders run on peer bytes in the xApp's E2T client).
    #[test]
    fn arbitrary_and_mutated_e2sm_payloads_are_refused_without_panicking(
        header in proptest::collection::vec(any::<u8>(), 0..64),
        message in proptest::collection::vec(any::<u8>(), 0..512),
        edits in proptest::collection::vec((any::<u16>(), any::<u8>(), 0u8..3), 1..12),
        cut in any::<u16>(),
        ues in 1usize..6,
    ) {
        let _ = sm::decode_indication(&header, &message);
        let _ = sm::decode_handover(&header, &message);
        let _ = sm::decode_kpm_subscription(&header, &message);
        let (mut h, mut m) = kpm_indication(ues);
        for &(at, byte, op) in &edits {
            let target = if at % 5 == 0 { &mut h } else { &mut m };
            let i = usize::from(at) % target.len().max(1);
            match op {
                0 if i < target.len() => target[i] = byte,
                1 => target.insert(i.min(target.len()), byte),
                _ if i < target.len() => { target.remove(i); }
                _ => {}
            }
        }
        m.truncate(usize::from(cut).max(1) % (m.len() + 1));
        if let Ok(ind) = sm::decode_indication(&h, &m) {
            // Whatever decodes is bounded by the bytes it came from, and the control loop
            // takes it without panicking.
            prop_assert!(ind.ues.len() <= m.len());
            let mut w = NodeWorker::new(shared(), 1, "gnb-1", &[0], &[1, 2, 3, 4]).unwrap();
            let r = w.resolve(&ind);
            w.on_indication(&r);
        }
    }
}
