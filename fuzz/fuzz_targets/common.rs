//! What the E2 fuzz targets share: an xApp state with one filed plan.

use std::sync::Arc;

use uav_handover::scenario::Scenario;
use uav_handover::wire::plan::parse_plans;
use uav_handover::xapp::{Shared, XappConfig};

/// A greedy xApp's state holding one 80 s plan for UE `ue`.
pub fn shared_with_plan(ue: &str) -> Arc<Shared> {
    let config = XappConfig {
        policy: "greedy".into(),
        ..XappConfig::default()
    };
    let sh = Shared::new(config, Scenario::default_scenario(), None).unwrap();
    let plan = format!(
        r#"{{"ue_id": "{ue}", "waypoints": [
        {{"x": 100, "y": 100, "z": 40, "time": "2026-12-13T21:00:00Z"}},
        {{"x": 900, "y": 100, "z": 40, "time": "2026-12-13T21:01:20Z"}}]}}"#
    );
    sh.store_plans(parse_plans(plan.as_bytes(), &sh.scenario, "j").unwrap())
        .unwrap();
    sh
}
