//! A1-EI telemetry: where a UAV is now, overriding its plan's position while fresh.
//!
//! `POST /a1-ei/v1/ei-jobs/{ei_job_id}/telemetry` with one object:
//!
//! ```json
//! {"ue_id": "1", "time": "2026-12-13T21:00:05Z", "lat": 53.7951, "lng": -1.5648, "alt_m": 60.0}
//! ```
//!
//! A position is WGS84 (`lat`, `lng`, `alt_m`) or local (`x`, `y`, `z`), with the same checks a
//! flight plan's waypoint gets ([`crate::wire::plan::waypoint_position`]): inside the scenario's
//! area, at most [`crate::wire::plan::MAX_HEIGHT_M`] above ground, finite.

use serde::Serialize;

use crate::flight::geo::LocalFrame;
use crate::geometry::Position;
use crate::scenario::Scenario;
use crate::wire::plan::{
    MAX_UE_ID_BYTES, PlanFieldError, WaypointMessage, check_id, field_err, parse_time,
    waypoint_position,
};

/// A telemetry report as posted: the UE, and one fix whose fields are a plan waypoint's.
#[derive(Debug, Clone, Default, Serialize)]
pub struct TelemetryMessage {
    /// The UE (its E2 UE id).
    pub ue_id: String,
    /// Where and when: `time` and `lat`/`lng`/`alt_m` or `x`/`y`/`z`.
    #[serde(flatten)]
    pub fix: WaypointMessage,
}

/// A validated fix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Telemetry {
    /// Position, local frame.
    pub position: Position,
    /// Time, ns since the Unix epoch.
    pub unix_ns: i128,
}

/// Parses and validates one telemetry report: the UE id and its fix, or the bad field.
pub fn parse_telemetry(
    body: &[u8],
    scenario: &Scenario,
) -> Result<(String, Telemetry), PlanFieldError> {
    let value: serde_json::Value = serde_json::from_slice(body).map_err(|e| {
        field_err(
            "$",
            format!("not JSON ({e}); expected {{ue_id, time, ...}}"),
        )
    })?;
    let serde_json::Value::Object(mut fields) = value else {
        return Err(field_err(
            "$",
            "expected an object {ue_id, time, lat/lng/alt_m or x/y/z}",
        ));
    };
    let ue_id = match fields.remove("ue_id") {
        Some(serde_json::Value::String(u)) => u,
        Some(_) => return Err(field_err("ue_id", "must be a string")),
        None => return Err(field_err("ue_id", "missing")),
    };
    // The same rule as a plan's `ue_id`.
    check_id("ue_id", &ue_id, MAX_UE_ID_BYTES)?;
    let ue = ue_id;
    let point: WaypointMessage =
        serde_path_to_error::deserialize(serde_json::Value::Object(fields)).map_err(|e| {
            let p = e.path().to_string();
            field_err(if p == "." { "$" } else { &p }, e.into_inner().to_string())
        })?;
    let geo = point.lat.is_some() || point.lng.is_some() || point.alt_m.is_some();
    let frame = LocalFrame::new(scenario.area.origin_lat_deg, scenario.area.origin_lon_deg);
    let position = waypoint_position(&point, geo, &frame, scenario, &|f| f.to_string())?;
    let unix_ns = parse_time(&point.time, "time")?;
    Ok((ue, Telemetry { position, unix_ns }))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(body: &str) -> Result<(String, Telemetry), PlanFieldError> {
        parse_telemetry(body.as_bytes(), &Scenario::default_scenario())
    }

    #[test]
    fn a_local_fix_is_read() {
        let (ue, t) =
            parse(r#"{"ue_id": "u1", "time": "2026-12-13T21:00:00Z", "x": 10, "y": 20, "z": 50}"#)
                .unwrap();
        assert_eq!(ue, "u1");
        assert_eq!(t.position, Position::new(10.0, 20.0, 50.0));
    }

    #[test]
    fn a_telemetry_message_reads_back_as_its_fix() {
        let msg = TelemetryMessage {
            ue_id: "uav-7".into(),
            fix: WaypointMessage {
                x: Some(100.0),
                y: Some(200.0),
                z: Some(25.0),
                time: "2026-12-13T21:00:01.5Z".into(),
                ..WaypointMessage::default()
            },
        };
        let (ue, t) = parse(&serde_json::to_string(&msg).unwrap()).unwrap();
        assert_eq!(ue, "uav-7");
        assert_eq!(t.position, Position::new(100.0, 200.0, 25.0));
        assert_eq!(t.unix_ns, 1_797_195_601_500_000_000);
    }

    #[test]
    fn telemetry_gets_the_checks_a_plan_gets() {
        let cases = [
            (
                r#"{"ue_id": "u1", "time": "2026-12-13T21:00:00Z", "x": 1e300, "y": 20, "z": 50}"#,
                "x",
            ),
            (
                r#"{"ue_id": "u1", "time": "2026-12-13T21:00:00Z", "lat": 1000, "lng": 0, "alt_m": 50}"#,
                "lat",
            ),
            (
                r#"{"ue_id": "u1", "time": "2026-12-13T21:00:00Z", "x": 1, "y": 2, "z": -1e9}"#,
                "z",
            ),
            (
                r#"{"ue_id": "u1", "time": "noon", "x": 1, "y": 2, "z": 50}"#,
                "time",
            ),
            (
                r#"{"ue_id": "", "time": "2026-12-13T21:00:00Z", "x": 1, "y": 2, "z": 50}"#,
                "ue_id",
            ),
            (
                r#"{"ue_id": "  u1  ", "time": "2026-12-13T21:00:00Z", "x": 1, "y": 2, "z": 50}"#,
                "ue_id",
            ),
            (
                r#"{"ue_id": "u1", "time": "9999-12-31T00:00:00Z", "x": 1, "y": 2, "z": 50}"#,
                "time",
            ),
            (
                r#"{"ue_id": "u1", "time": "2026-12-13T21:00:00Z", "x": 1, "y": 2}"#,
                "z",
            ),
            (
                r#"{"ue_id": "u1", "time": "2026-12-13T21:00:00Z", "x": 1, "y": 2, "z": 5, "lat": 1}"#,
                "x",
            ),
            (r#"{"ue_id": "u1", "when": "x"}"#, "when"),
        ];
        for (body, field) in cases {
            let e = parse(body).unwrap_err();
            assert_eq!(e.field, field, "{body}: {e}");
        }
    }
}
