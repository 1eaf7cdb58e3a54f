//! The evaluator end to end: determinism across thread counts, the deterministic preset, the
//! oracle bound on real realisations, the files it writes and its errors.

use std::process::Command;

use uav_handover::eval::{self, EvalOptions, Report};
use uav_handover::policy::PolicyKind;
use uav_handover::scenario::{Preset, Scenario};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_uav-handover"))
}

fn options(preset: Preset, paths: Vec<usize>, episodes: usize) -> EvalOptions {
    let mut scenario = Scenario::default_scenario();
    scenario.radio.preset = preset;
    EvalOptions {
        world_seed: scenario.seeds.world_seed,
        seed: scenario.seeds.seed,
        scenario,
        worlds: 1,
        flight_seed: 0,
        paths,
        episodes,
        policies: PolicyKind::baselines().collect(),
        sweep_threshold_db: vec![],
        sweep_margin_db: vec![],
        sweep_ttt_ms: vec![],
        plot_path: None,
        learned: Default::default(),
        prior_flights: vec![0],
        map_paths: (0..8).collect(),
        map_flights: 1,
    }
}

#[test]
fn json_is_identical_whatever_the_thread_count() {
    let dir = tempfile::tempdir().unwrap();
    let mut outputs = Vec::new();
    for threads in ["1", "2"] {
        let json = dir.path().join(format!("t{threads}.json"));
        let st = bin()
            .env("RAYON_NUM_THREADS", threads)
            .args([
                "evaluate",
                "--episodes",
                "4",
                "--paths",
                "4,8",
                "--worlds",
                "2",
                "--quiet",
            ])
            .args([
                "--sweep-threshold=-9:-7:1",
                "--sweep-margin",
                "0:2:1",
                "--sweep-ttt",
                "0,640",
            ])
            .arg("--json")
            .arg(&json)
            .status()
            .unwrap();
        assert!(st.success());
        outputs.push(std::fs::read_to_string(&json).unwrap());
    }
    assert_eq!(outputs[0], outputs[1]);
    let v: serde_json::Value = serde_json::from_str(&outputs[0]).unwrap();
    for key in ["scenario", "results", "per_path", "sweep", "frontier"] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    let r0 = &v["results"][0];
    for key in [
        "policy",
        "handovers",
        "outage_pct",
        "ping_pongs",
        "rlf",
        "cost",
    ] {
        assert!(r0.get(key).is_some(), "results[0] missing {key}");
    }
    for key in ["mean", "std", "ci95"] {
        assert!(r0["handovers"].get(key).is_some());
    }
    let sc = &v["scenario"];
    for key in [
        "preset",
        "world_seed",
        "worlds",
        "flight_seed",
        "seed",
        "sinr_threshold_db",
        "episodes",
        "paths",
    ] {
        assert!(sc.get(key).is_some(), "scenario missing {key}");
    }
}

#[test]
fn planner_equals_oracle_on_the_deterministic_paper_preset() {
    let o = options(Preset::Paper, (0..10).collect(), 2);
    let run = eval::run(&o, &|_| {}).unwrap();
    let planner = run
        .variants
        .iter()
        .position(|v| v.policy == PolicyKind::Planner)
        .unwrap();
    let oracle = run
        .variants
        .iter()
        .position(|v| v.policy == PolicyKind::Oracle)
        .unwrap();
    for (task, k) in run.kpis.iter().enumerate() {
        assert_eq!(
            k[planner].cost, k[oracle].cost,
            "task {task} ({:?})",
            run.tasks[task]
        );
    }
}

#[test]
fn paper_preset_gives_identical_episodes() {
    let o = options(Preset::Paper, vec![0, 4, 9], 5);
    let run = eval::run(&o, &|_| {}).unwrap();
    let report = Report::from_run(&run);
    for row in &report.per_path {
        assert_eq!(
            row.stats.handovers.std, 0.0,
            "{} on path {}",
            row.policy, row.path
        );
        assert_eq!(
            row.stats.outage_pct.std, 0.0,
            "{} on path {}",
            row.policy, row.path
        );
    }
}

#[test]
fn oracle_is_the_lowest_cost_on_every_realisation_of_the_3gpp_world() {
    let o = options(Preset::ThreeGppUmi, vec![1, 6, 9], 3);
    let run = eval::run(&o, &|_| {}).unwrap();
    let oracle = run
        .variants
        .iter()
        .position(|v| v.policy == PolicyKind::Oracle)
        .unwrap();
    for k in &run.kpis {
        for (i, x) in k.iter().enumerate() {
            assert!(
                k[oracle].cost <= x.cost,
                "{} beat the oracle",
                run.variants[i].policy
            );
        }
    }
    // Stochastic preset: episodes differ.
    let report = Report::from_run(&run);
    assert!(report.per_path.iter().any(|r| r.stats.handovers.std > 0.0));
}

#[test]
fn evaluate_out_writes_plots_report_and_csv() {
    let dir = tempfile::tempdir().unwrap();
    let st = bin()
        .args([
            "evaluate",
            "--episodes",
            "2",
            "--paths",
            "8",
            "--quiet",
            "--sweep-margin",
            "0:3:3",
        ])
        .args([
            "--sweep-threshold=-8:-6:2",
            "--policies",
            "greedy,a3,mop,planner,oracle",
        ])
        .arg("--out")
        .arg(dir.path())
        .status()
        .unwrap();
    assert!(st.success());
    for f in [
        "report.json",
        "episodes.csv",
        "handover_distribution.png",
        "handovers_mean.png",
        "outage_vs_threshold.png",
        "frontier.png",
        "map_serving.png",
        "sinr_time.png",
    ] {
        let p = dir.path().join(f);
        assert!(
            p.exists() && std::fs::metadata(&p).unwrap().len() > 100,
            "{f}"
        );
    }
    let csv = std::fs::read_to_string(dir.path().join("episodes.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 2 * 5);
}

#[test]
fn a_bad_scenario_file_names_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("bad.toml");
    std::fs::write(&f, "[[cells]]\nname = \"a\"\nx_m = 1.0\ny_m = 1.0\ntx_power_dbm = 45.0\n[[cells]]\nname = \"b\"\nx_m = 5.0\ny_m = 5.0\ntx_power_dbm = nan\n").unwrap();
    let out = bin()
        .args(["evaluate", "--quiet", "--scenario"])
        .arg(&f)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("cells[1].tx_power_dbm: must be finite"),
        "{err}"
    );

    std::fs::write(&f, "[uav]\nspeed = 3.0\n").unwrap();
    let out = bin()
        .args(["evaluate", "--quiet", "--scenario"])
        .arg(&f)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("speed") && err.contains("uav"), "{err}");
}

#[test]
fn paths_writes_json_geojson_and_a_map() {
    let dir = tempfile::tempdir().unwrap();
    let st = bin()
        .args(["paths", "--out"])
        .arg(dir.path())
        .status()
        .unwrap();
    assert!(st.success());
    for i in 0..10 {
        let plan: uav_handover::flight::FlightPlan = serde_json::from_str(
            &std::fs::read_to_string(dir.path().join(format!("path-{i}.json"))).unwrap(),
        )
        .unwrap();
        assert_eq!(plan.id, i);
        assert_eq!(plan.held_out, i >= 8);
        let gj: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(dir.path().join(format!("path-{i}.geojson"))).unwrap(),
        )
        .unwrap();
        assert_eq!(gj["type"], "FeatureCollection");
        assert_eq!(gj["features"][0]["geometry"]["type"], "LineString");
    }
    assert!(dir.path().join("paths.png").exists());
    assert!(dir.path().join("channel_vs_height.png").exists());
}

#[test]
fn evaluate_serves_a_learned_model_and_refuses_one_for_another_preset() {
    use uav_handover::learn::onnx;
    use uav_handover::learn::qnet::QNet;
    use uav_handover::learn::trainer::{Algo, Hyper};
    let dir = tempfile::tempdir().unwrap();
    let s = Scenario::default_scenario();
    let h = Hyper::defaults(Algo::Ddqn);
    let net = QNet::new(
        &h.sizes(),
        &mut uav_handover::rng::stream(uav_handover::rng::Purpose::Other, &[9]),
    );
    let file = dir.path().join("m.onnx");
    std::fs::write(
        &file,
        onnx::to_onnx_bytes(&net, &onnx::metadata(&s, Algo::Ddqn, "t", &h, "t", "t")),
    )
    .unwrap();
    let json = dir.path().join("r.json");
    let st = bin()
        .args([
            "evaluate",
            "--episodes",
            "2",
            "--paths",
            "8",
            "--quiet",
            "--policies",
            "greedy,ddqn",
            "--model",
        ])
        .arg(&file)
        .arg("--json")
        .arg(&json)
        .status()
        .unwrap();
    assert!(st.success());
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["results"][1]["policy"], "ddqn");
    let out = bin()
        .args([
            "evaluate",
            "--preset",
            "paper",
            "--episodes",
            "1",
            "--quiet",
            "--policies",
            "ddqn",
            "--model",
        ])
        .arg(&file)
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("trained for network"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn the_shipped_ppo_and_a2c_actors_are_evaluated_and_served() {
    use std::io::{Read, Write};
    let models = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/3gpp-umi");
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("r.json");
    let st = bin()
        .args([
            "evaluate",
            "--preset",
            "3gpp-umi",
            "--episodes",
            "1",
            "--paths",
            "8",
            "--quiet",
            "--policies",
            "greedy,ppo,a2c,ppo-ft,a2c-ft",
            "--json",
        ])
        .arg(&json)
        .status()
        .unwrap();
    assert!(st.success());
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let names: Vec<&str> = v["results"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["policy"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["greedy", "ppo", "a2c", "ppo-ft", "a2c-ft"]);

    // `serve --policy ppo` needs the file (only the DDQNs are embedded) and says so ...
    let out = bin()
        .args(["serve", "--preset", "3gpp-umi", "--policy", "ppo"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--model") && err.contains("ppo-global.onnx"),
        "{err}"
    );
    // ... and serves the shipped actor given it.
    let (grpc, http) = (crate::common::free_addr(), crate::common::free_addr());
    let mut child = bin()
        .args([
            "serve", "--preset", "3gpp-umi", "--policy", "ppo", "--model",
        ])
        .arg(models.join("ppo-global.onnx"))
        .args(["--grpc-listen", &grpc, "--http-listen", &http])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let started = std::time::Instant::now();
    let body = loop {
        if let Ok(mut s) = std::net::TcpStream::connect(&http) {
            s.write_all(b"GET /ric/v1/config HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n")
                .unwrap();
            let mut b = String::new();
            s.read_to_string(&mut b).unwrap();
            break b;
        }
        assert!(started.elapsed().as_secs() < 30, "serve did not start");
        std::thread::sleep(std::time::Duration::from_millis(50));
    };
    let _ = child.kill();
    let _ = child.wait();
    assert!(body.contains("\"policy\":\"ppo\""), "{body}");
    assert!(body.contains("\"algo\":\"ppo\""), "{body}");
}
