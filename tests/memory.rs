//! The worst inputs the limits allow keep the xApp's memory bounded: posting 2 h plans (the
//! longest allowed) until the plan memory limit refuses them grows the resident set by about
//! the limit, not more. Alone in its test binary, so that no other test shares the process.

mod common;

use uav_handover::scenario::Scenario;
use uav_handover::wire::plan::parse_plans;
use uav_handover::xapp::{Shared, XappConfig};

#[test]
fn the_worst_allowed_plans_keep_rss_within_the_plan_memory_limit() {
    let Some(before) = common::rss_bytes() else {
        eprintln!("no /proc/self/statm here: skipping the RSS measurement");
        return;
    };
    let cap: u64 = 64 << 20;
    let config = XappConfig {
        policy: "a3".into(),
        max_plan_memory_bytes: cap,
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
    assert!(sh.held_plan_bytes() <= cap);
    let after = common::rss_bytes().unwrap();
    let grown = after.saturating_sub(before);
    eprintln!(
        "{stored} plans of 2 h held ({} bytes counted), RSS grew {grown} bytes",
        sh.held_plan_bytes()
    );
    assert!(
        grown <= cap + cap / 2 + (16 << 20),
        "RSS grew {grown} bytes for a {cap}-byte plan limit"
    );
}
