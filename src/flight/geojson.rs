//! GeoJSON (RFC 7946) views of plans and cells, for map tools.

use serde_json::{Value, json};

use super::geo::LocalFrame;
use super::plan::FlightPlan;
use crate::scenario::Scenario;

/// A FeatureCollection with the plan as a 3-D LineString (`[lon, lat, alt]`, RFC 7946 order)
/// and every cell as a Point.
pub fn plan_feature_collection(plan: &FlightPlan, scenario: &Scenario) -> Value {
    let frame = LocalFrame::new(scenario.area.origin_lat_deg, scenario.area.origin_lon_deg);
    let coords: Vec<Value> = plan
        .waypoints
        .iter()
        .map(|w| {
            let (lat, lon, alt) = frame.to_wgs84(&w.position());
            json!([round7(lon), round7(lat), (alt * 100.0).round() / 100.0])
        })
        .collect();
    let mut features = vec![json!({
        "type": "Feature",
        "geometry": {"type": "LineString", "coordinates": coords},
        "properties": {
            "id": plan.id,
            "name": plan.name,
            "mission": plan.mission,
            "held_out": plan.held_out,
            "length_m": (plan.length_m() * 10.0).round() / 10.0,
            "duration_s": (plan.duration_s() * 10.0).round() / 10.0,
            "times_s": plan.waypoints.iter().map(|w| (w.t_s * 100.0).round() / 100.0).collect::<Vec<_>>(),
        }
    })];
    for (i, c) in scenario.cells.iter().enumerate() {
        let (lat, lon, _) = frame.to_wgs84(&crate::geometry::Position::new(c.x_m, c.y_m, 0.0));
        features.push(json!({
            "type": "Feature",
            "geometry": {"type": "Point", "coordinates": [round7(lon), round7(lat)]},
            "properties": {"cell": i, "name": c.name, "tx_power_dbm": c.tx_power_dbm,
                           "height_m": scenario.bs_height_m(i)}
        }));
    }
    json!({"type": "FeatureCollection", "features": features})
}

fn round7(v: f64) -> f64 {
    (v * 1e7).round() / 1e7
}
