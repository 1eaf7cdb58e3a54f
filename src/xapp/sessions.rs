//! UAV sessions: what the xApp holds per UAV (its flight plan, serving cell, policy state,
//! pending command, counters), and the A1-EI flight plan it is built from.
//!
//! EI type `utm.flightplan.v1` (one object, or an array of them, per job result):
//!
//! ```json
//! {"ue_id": "uav-0001", "flight_id": "F-0001",
//!  "waypoints": [{"lat": 53.7950, "lng": -1.5650, "alt_m": 60.0, "time": "2026-12-13T21:00:00Z"},
//!                {"lat": 53.7960, "lng": -1.5600, "alt_m": 60.0, "time": "2026-12-13T21:00:40.5Z"}]}
//! ```
//!
//! A waypoint is either WGS84 (`lat`, `lng` in degrees, `alt_m` above ground in metres) or in
//! the scenario's local ENU frame (`x`, `y`, `z` in metres from the scenario's origin), with an
//! RFC 3339 `time` (alias `t`); one plan uses one kind. Times strictly increase; positions lie in
//! the scenario's area and at most [`MAX_HEIGHT_M`] above ground.

use std::sync::Arc;
use std::time::Instant;

use serde::{Deserialize, Serialize};

use crate::flight::geo::LocalFrame;
use crate::flight::{FlightPlan, Mission, Waypoint};
use crate::policy::{CellId, EpisodeContext, Policy, a3::A3};
use crate::radio::{Position, Series};
use crate::scenario::{HandoverParams, Scenario};

/// Highest UAV height the channel models cover, m (TR 36.777 Table B-1: UMi-AV and UMa-AV are
/// defined for 22.5 m < h_UT <= 300 m; below, TR 38.901 applies).
pub const MAX_HEIGHT_M: f64 = 300.0;

/// Longest accepted plan, seconds (24 h): a plan is sampled at every report period, so its
/// duration bounds the memory it takes (24 h at 100 ms: 864,000 positions, ~20 MB).
pub const MAX_DURATION_S: f64 = 86_400.0;

/// A flight plan as posted (`utm.flightplan.v1`).
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct FlightPlanMessage {
    /// The UE the plan is for (its E2 UE id).
    pub ue_id: String,
    /// UTM's flight id.
    #[serde(default)]
    pub flight_id: Option<String>,
    /// The 4-D waypoints.
    pub waypoints: Vec<WaypointMessage>,
}

/// One waypoint as posted.
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct WaypointMessage {
    /// WGS84 latitude, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lat: Option<f64>,
    /// WGS84 longitude, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lng: Option<f64>,
    /// Height above ground, metres (with `lat`/`lng`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alt_m: Option<f64>,
    /// Local east, metres.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub x: Option<f64>,
    /// Local north, metres.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub y: Option<f64>,
    /// Local height above ground, metres.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub z: Option<f64>,
    /// RFC 3339 time.
    #[serde(alias = "t")]
    pub time: String,
}

/// A bad flight plan: the field (JSON path) and what is wrong with it.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{field}: {message}")]
pub struct PlanFieldError {
    /// JSON path of the bad field, e.g. `waypoints[2].time`.
    pub field: String,
    /// What is wrong and what is expected.
    pub message: String,
}

fn field_err(field: impl Into<String>, message: impl Into<String>) -> PlanFieldError {
    PlanFieldError {
        field: field.into(),
        message: message.into(),
    }
}

/// A validated plan in the local frame, times relative to its first waypoint.
#[derive(Debug, Clone)]
pub struct PlanRecord {
    /// The UE.
    pub ue_id: String,
    /// UTM's flight id (or the EI job id when none was given).
    pub flight_id: String,
    /// Time of the first waypoint, ns since the Unix epoch.
    pub t0_unix_ns: i128,
    /// The plan (local frame, `t_s` from 0).
    pub plan: FlightPlan,
}

/// Parses and validates one posted plan or an array of them; `job` names the EI job.
pub fn parse_plans(
    body: &[u8],
    scenario: &Scenario,
    job: &str,
) -> Result<Vec<PlanRecord>, PlanFieldError> {
    let value: serde_json::Value = serde_json::from_slice(body).map_err(|e| {
        field_err(
            "$",
            format!("not JSON ({e}); expected a utm.flightplan.v1 object or an array of them"),
        )
    })?;
    let (items, prefix): (Vec<serde_json::Value>, bool) = match value {
        serde_json::Value::Array(a) => (a, true),
        v => (vec![v], false),
    };
    if items.is_empty() {
        return Err(field_err("$", "empty array: no flight plan given"));
    }
    let mut out = Vec::with_capacity(items.len());
    for (i, item) in items.into_iter().enumerate() {
        let at = |f: &str| {
            if prefix {
                format!("[{i}].{f}")
            } else {
                f.to_string()
            }
        };
        let msg: FlightPlanMessage = serde_path_to_error::deserialize(item).map_err(|e| {
            let path = e.path().to_string();
            let path = if path == "." { String::new() } else { path };
            field_err(
                if path.is_empty() {
                    if prefix { format!("[{i}]") } else { "$".into() }
                } else {
                    at(&path)
                },
                e.into_inner().to_string(),
            )
        })?;
        out.push(validate(msg, scenario, job).map_err(|e| PlanFieldError {
            field: at(&e.field),
            message: e.message,
        })?);
    }
    Ok(out)
}

/// Validates one plan.
pub fn validate(
    msg: FlightPlanMessage,
    scenario: &Scenario,
    job: &str,
) -> Result<PlanRecord, PlanFieldError> {
    let ue = msg.ue_id.trim();
    if ue.is_empty() || ue.len() > 64 || ue.chars().any(|c| c.is_control()) {
        return Err(field_err("ue_id", "must be 1 to 64 printable characters"));
    }
    if msg.waypoints.len() < 2 {
        return Err(field_err(
            "waypoints",
            format!(
                "a plan needs at least two waypoints, got {}",
                msg.waypoints.len()
            ),
        ));
    }
    let frame = LocalFrame::new(scenario.area.origin_lat_deg, scenario.area.origin_lon_deg);
    let (w_m, h_m, z_max) = (scenario.area.width_m, scenario.area.height_m, MAX_HEIGHT_M);
    let geo = msg.waypoints[0].lat.is_some();
    let mut times: Vec<i128> = Vec::with_capacity(msg.waypoints.len());
    let mut points: Vec<Position> = Vec::with_capacity(msg.waypoints.len());
    for (i, w) in msg.waypoints.iter().enumerate() {
        let f = |name: &str| format!("waypoints[{i}].{name}");
        let need = |v: Option<f64>, name: &str| -> Result<f64, PlanFieldError> {
            let v = v.ok_or_else(|| {
                field_err(
                    f(name),
                    if geo {
                        "missing: a WGS84 plan gives lat, lng and alt_m on every waypoint"
                    } else {
                        "missing: give lat/lng/alt_m (WGS84) or x/y/z (local frame) on every waypoint"
                    },
                )
            })?;
            if !v.is_finite() {
                return Err(field_err(f(name), "must be a finite number"));
            }
            Ok(v)
        };
        let p = if geo {
            if w.x.is_some() || w.y.is_some() || w.z.is_some() {
                return Err(field_err(
                    f("x"),
                    "a plan uses WGS84 (lat/lng/alt_m) or local (x/y/z) waypoints, not both",
                ));
            }
            let lat = need(w.lat, "lat")?;
            let lng = need(w.lng, "lng")?;
            let alt = need(w.alt_m, "alt_m")?;
            if !(-90.0..=90.0).contains(&lat) {
                return Err(field_err(
                    f("lat"),
                    format!("{lat} is not in [-90, 90] degrees"),
                ));
            }
            if !(-180.0..=180.0).contains(&lng) {
                return Err(field_err(
                    f("lng"),
                    format!("{lng} is not in [-180, 180] degrees"),
                ));
            }
            frame.to_local(lat, lng, alt)
        } else {
            if w.lat.is_some() || w.lng.is_some() || w.alt_m.is_some() {
                return Err(field_err(
                    f("lat"),
                    "a plan uses WGS84 (lat/lng/alt_m) or local (x/y/z) waypoints, not both",
                ));
            }
            Position::new(need(w.x, "x")?, need(w.y, "y")?, need(w.z, "z")?)
        };
        let (hname, xname) = if geo { ("alt_m", "lng") } else { ("z", "x") };
        if !(0.0..=z_max).contains(&p.z) {
            return Err(field_err(
                f(hname),
                format!(
                    "{:.1} m is outside [0, {z_max}] m (the scenario's maximum altitude)",
                    p.z
                ),
            ));
        }
        if !(0.0..=w_m).contains(&p.x) || !(0.0..=h_m).contains(&p.y) {
            return Err(field_err(
                f(xname),
                format!(
                    "position ({:.1}, {:.1}) m is outside the modelled area [0, {w_m}] x [0, {h_m}] m",
                    p.x, p.y
                ),
            ));
        }
        let t =
            time::OffsetDateTime::parse(&w.time, &time::format_description::well_known::Rfc3339)
                .map_err(|e| {
                    field_err(
                        f("time"),
                        format!(
                            "`{}` is not an RFC 3339 time ({e}), e.g. 2026-12-13T21:00:00Z",
                            w.time
                        ),
                    )
                })?
                .unix_timestamp_nanos();
        if let Some(&prev) = times.last() {
            if t <= prev {
                return Err(field_err(f("time"), "times must strictly increase"));
            }
        }
        if let Some(&first) = times.first() {
            if (t - first) as f64 * 1e-9 > MAX_DURATION_S {
                return Err(field_err(
                    f("time"),
                    format!("the plan would last more than {MAX_DURATION_S} s (24 h); split it"),
                ));
            }
        }
        times.push(t);
        points.push(p);
    }
    let t0 = times[0];
    let waypoints = points
        .iter()
        .zip(&times)
        .map(|(p, &t)| Waypoint {
            x_m: p.x,
            y_m: p.y,
            z_m: p.z,
            t_s: (t - t0) as f64 * 1e-9,
        })
        .collect();
    let flight_id = msg.flight_id.unwrap_or_else(|| job.to_string());
    Ok(PlanRecord {
        ue_id: ue.to_string(),
        flight_id: flight_id.clone(),
        t0_unix_ns: t0,
        plan: FlightPlan {
            id: usize::MAX,
            name: flight_id,
            mission: Mission::External,
            held_out: true,
            waypoints,
        },
    })
}

/// Formats ns since the Unix epoch as RFC 3339 (UTC).
pub fn rfc3339(unix_ns: i128) -> String {
    time::OffsetDateTime::from_unix_timestamp_nanos(unix_ns)
        .ok()
        .and_then(|t| {
            t.format(&time::format_description::well_known::Rfc3339)
                .ok()
        })
        .unwrap_or_else(|| unix_ns.to_string())
}

/// A handover command sent and not yet answered.
#[derive(Debug, Clone, Copy)]
pub struct Pending {
    /// Target cell.
    pub target: CellId,
    /// RIC request instance id of the control.
    pub instance: u32,
    /// When it was sent.
    pub sent: Instant,
}

/// Counters of one UAV.
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct SessionStats {
    /// UE reports received.
    pub reports: u64,
    /// Handovers acknowledged.
    pub handovers: u64,
    /// Reports with the serving SINR below the outage threshold.
    pub outage_reports: u64,
    /// Decisions taken by the A3 fallback.
    pub fallbacks: u64,
    /// Commands that failed or timed out.
    pub commands_failed: u64,
}

/// Last telemetry of a UAV.
#[derive(Debug, Clone, Copy)]
pub struct Telemetry {
    /// Position, local frame.
    pub position: Position,
    /// Time, ns since the Unix epoch.
    pub unix_ns: i128,
}

/// Everything the xApp holds for one UAV.
pub struct UavSession {
    /// The UE.
    pub ue_id: String,
    /// The plan, when one was received.
    pub plan: Option<Arc<PlanRecord>>,
    /// The plan sampled at the report period, with the model's prediction when the policy
    /// needs it: what the policy was reset with.
    pub ctx: EpisodeContext,
    /// The configured policy's state (`None` for the learned policies, which are batched).
    pub policy: Option<Box<dyn Policy>>,
    /// A3, stepped on every report, deciding when the configured policy cannot.
    pub fallback: A3,
    /// The serving cell as last reported.
    pub serving: Option<CellId>,
    /// The command in flight.
    pub pending: Option<Pending>,
    /// Commands whose effect a report showed before their acknowledgement arrived.
    pub awaiting_ack: Vec<Pending>,
    /// Counters.
    pub stats: SessionStats,
    /// Last telemetry, overriding the plan's position while fresh.
    pub telemetry: Option<Telemetry>,
    /// What a learned model with the predicted observation reads along the plan.
    pub ahead: Option<crate::policy::observation::Lookahead>,
}

impl UavSession {
    /// A session for `ue_id` with `plan` (or none), its policy reset.
    pub fn new(
        ue_id: &str,
        plan: Option<Arc<PlanRecord>>,
        policy: Option<Box<dyn Policy>>,
        fallback: A3,
        ctx: EpisodeContext,
    ) -> Self {
        UavSession {
            ue_id: ue_id.to_string(),
            plan,
            ctx,
            policy,
            fallback,
            ahead: None,
            serving: None,
            pending: None,
            awaiting_ack: Vec::new(),
            stats: SessionStats::default(),
            telemetry: None,
        }
    }
}

/// The episode context of a received plan: sampled at the step, and the model's prediction
/// along it when `predict` is given (MOP, planner).
pub fn plan_context(
    plan: Option<&PlanRecord>,
    n_cells: usize,
    params: &HandoverParams,
    predict: Option<&crate::radio::Channel>,
) -> EpisodeContext {
    let positions: Arc<[Position]> = match plan {
        Some(p) => p.plan.sample(params.step_s).into(),
        None => Arc::from(Vec::new()),
    };
    let predicted = match predict {
        Some(ch) => ch.expected_sinr_along(&positions),
        None => Series::zeros(0, n_cells),
    };
    EpisodeContext {
        n_cells,
        params: params.clone(),
        plan: positions,
        predicted_sinr_db: Arc::new(predicted),
        realised_sinr_db: None,
    }
}

/// A session's JSON view (`GET /v1/uavs/{ue_id}`).
#[derive(Debug, Clone, Serialize)]
pub struct SessionView {
    /// The UE.
    pub ue_id: String,
    /// UTM's flight id.
    pub flight_id: Option<String>,
    /// Serving cell index and name.
    pub serving_cell: Option<usize>,
    /// Serving cell NR CGI.
    pub serving_nr_cgi: Option<String>,
    /// Target of the command in flight.
    pub pending_target: Option<usize>,
    /// Counters.
    pub stats: SessionStats,
    /// Plan start, RFC 3339.
    pub plan_start: Option<String>,
    /// Plan duration, s.
    pub plan_duration_s: Option<f64>,
    /// Plan waypoints (local frame) when asked for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub plan: Option<Vec<Waypoint>>,
}

impl UavSession {
    /// The JSON view; with the plan's waypoints when `with_plan`.
    pub fn view(&self, with_plan: bool) -> SessionView {
        SessionView {
            ue_id: self.ue_id.clone(),
            flight_id: self.plan.as_ref().map(|p| p.flight_id.clone()),
            serving_cell: self.serving,
            serving_nr_cgi: self.serving.map(|c| crate::e2::cell_cgi(c).to_string()),
            pending_target: self.pending.map(|p| p.target),
            stats: self.stats,
            plan_start: self.plan.as_ref().map(|p| rfc3339(p.t0_unix_ns)),
            plan_duration_s: self.plan.as_ref().map(|p| p.plan.duration_s()),
            plan: if with_plan {
                self.plan.as_ref().map(|p| p.plan.waypoints.clone())
            } else {
                None
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scenario() -> Scenario {
        Scenario::default_scenario()
    }

    fn body(waypoints: &str) -> Vec<u8> {
        format!(r#"{{"ue_id": "uav-1", "flight_id": "F1", "waypoints": [{waypoints}]}}"#)
            .into_bytes()
    }

    #[test]
    fn a_wgs84_plan_is_converted_to_the_local_frame() {
        let s = scenario();
        let frame = LocalFrame::new(s.area.origin_lat_deg, s.area.origin_lon_deg);
        let (lat, lng, _) = frame.to_wgs84(&Position::new(100.0, 200.0, 0.0));
        let (lat2, lng2, _) = frame.to_wgs84(&Position::new(300.0, 200.0, 0.0));
        let b = body(&format!(
            r#"{{"lat": {lat}, "lng": {lng}, "alt_m": 60, "time": "2026-12-13T21:00:00Z"}},
               {{"lat": {lat2}, "lng": {lng2}, "alt_m": 60, "time": "2026-12-13T21:00:20.5Z"}}"#
        ));
        let p = parse_plans(&b, &s, "job").unwrap().remove(0);
        assert_eq!(p.ue_id, "uav-1");
        let w = &p.plan.waypoints;
        assert!((w[0].x_m - 100.0).abs() < 1e-6 && (w[0].y_m - 200.0).abs() < 1e-6);
        assert!((w[1].t_s - 20.5).abs() < 1e-9);
        assert_eq!(rfc3339(p.t0_unix_ns), "2026-12-13T21:00:00Z");
    }

    #[test]
    fn each_bad_field_is_named() {
        let s = scenario();
        let ok = r#"{"x": 10, "y": 10, "z": 50, "t": "2026-12-13T21:00:00Z"}"#;
        let cases = [
            (
                format!(r#"{ok}, {{"x": 20, "y": 10, "z": 50, "time": "yesterday"}}"#),
                "waypoints[1].time",
            ),
            (
                format!(r#"{ok}, {{"x": 20, "y": 10, "time": "2026-12-13T21:00:01Z"}}"#),
                "waypoints[1].z",
            ),
            (
                format!(r#"{ok}, {{"x": 20, "y": 10, "z": 500, "time": "2026-12-13T21:00:01Z"}}"#),
                "waypoints[1].z",
            ),
            (
                format!(r#"{ok}, {{"x": -50, "y": 10, "z": 50, "time": "2026-12-13T21:00:01Z"}}"#),
                "waypoints[1].x",
            ),
            (
                format!(r#"{ok}, {{"x": 20, "y": 10, "z": 50, "time": "2026-12-13T20:00:01Z"}}"#),
                "waypoints[1].time",
            ),
            (
                format!(
                    r#"{ok}, {{"x": "far", "y": 10, "z": 50, "time": "2026-12-13T21:00:01Z"}}"#
                ),
                "waypoints[1].x",
            ),
            (
                format!(
                    r#"{ok}, {{"x": 1, "y": 10, "z": 50, "speed": 3, "time": "2026-12-13T21:00:01Z"}}"#
                ),
                "waypoints[1].speed",
            ),
            (ok.to_string(), "waypoints"),
            (
                format!(r#"{ok}, {{"x": 20, "y": 10, "z": 50, "time": "9999-12-31T00:00:00Z"}}"#),
                "waypoints[1].time",
            ),
        ];
        for (wps, field) in cases {
            let e = parse_plans(&body(&wps), &s, "job").unwrap_err();
            assert_eq!(e.field, field, "{e}");
        }
        let e = parse_plans(br#"{"flight_id": "x", "waypoints": []}"#, &s, "j").unwrap_err();
        assert!(e.to_string().contains("ue_id"), "{e}");
        let e = parse_plans(b"{not json", &s, "j").unwrap_err();
        assert_eq!(e.field, "$");
        let e = parse_plans(
            format!(
                "[{}, 3]",
                String::from_utf8(body(&format!("{ok}, {ok}"))).unwrap()
            )
            .as_bytes(),
            &s,
            "j",
        )
        .unwrap_err();
        assert!(
            e.field.starts_with("[0]") || e.field.starts_with("[1]"),
            "{e}"
        );
    }
}
