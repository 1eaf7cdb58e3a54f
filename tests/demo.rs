//! The README's main command, `demo`, as a newcomer runs it: the closed loop over loopback
//! equals the offline evaluator's episode for every UAV, under both shipped presets, also when
//! the flights stop early (the xApp still holds the whole plan, and so does the offline twin).

use std::process::Command;

fn demo(preset: &str, max_steps: usize) -> serde_json::Value {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("demo.json");
    let out = Command::new(env!("CARGO_BIN_EXE_uav-handover"))
        .args(["demo", "--quiet", "--preset", preset, "--max-steps"])
        .arg(max_steps.to_string())
        .arg("--json")
        .arg(&json)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "demo --preset {preset} --max-steps {max_steps} failed:\n{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap()
}

fn assert_all_agree(rows: &serde_json::Value, preset: &str) {
    let rows = rows.as_array().unwrap();
    assert_eq!(rows.len(), 2, "ddqn and a3");
    for r in rows {
        assert_eq!(r["uavs"], 10, "{preset}: {r}");
        assert_eq!(
            r["agreeing"], 10,
            "{preset}: closed loop = offline evaluator: {r}"
        );
        assert_eq!(r["ground_truth_match"], true, "{preset}: {r}");
    }
}

#[test]
fn demo_stopped_after_300_steps_agrees_10_of_10_under_the_umi_preset() {
    assert_all_agree(&demo("3gpp-umi", 300), "3gpp-umi");
}

#[test]
fn demo_stopped_after_300_steps_agrees_10_of_10_under_the_paper_preset_with_its_predicted_model() {
    assert_all_agree(&demo("paper", 300), "paper");
}
