//! The A1-EI flight plan, EI type `utm.flightplan.v1` (one object, or an array of them, per job result):
//!
//! ```json
//! {"ue_id": "1", "flight_id": "F-0001",
//!  "waypoints": [{"lat": 53.7950, "lng": -1.5650, "alt_m": 60.0, "time": "2026-12-13T21:00:00Z"},
//!                {"lat": 53.7960, "lng": -1.5600, "alt_m": 60.0, "time": "2026-12-13T21:00:40.5Z"}]}
//! ```
//!
//! A waypoint is either WGS84 (`lat`, `lng` in degrees, `alt_m` above ground in metres) or in
//! the scenario's local ENU frame (`x`, `y`, `z` in metres from the scenario's origin), with an
//! RFC 3339 `time` (alias `t`); one plan uses one kind. Times strictly increase; positions lie in
//! the scenario's area and at most [`MAX_HEIGHT_M`] above ground.

use serde::{Deserialize, Serialize};

use crate::flight::geo::LocalFrame;
use crate::flight::{FlightPlan, Mission, Waypoint};
use crate::geometry::Position;
use crate::scenario::Scenario;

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
    /// The UE the plan is for: its E2 UE id, over E2T the AMF UE NGAP ID in decimal.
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

/// Frame of a posted plan's waypoints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Serialize)]
pub enum PlanFrame {
    /// WGS84 latitude, longitude, altitude.
    Wgs84,
    /// The scenario's local frame, metres.
    Local,
}

impl FlightPlanMessage {
    /// The message UTM posts for `plan` flown by `ue_id`, its first waypoint at `t0_unix_ns`,
    /// waypoints in `frame` (the emulator's UTM feeder; [`parse_plans`] reads it back).
    pub fn from_plan(
        plan: &FlightPlan,
        ue_id: &str,
        t0_unix_ns: i128,
        frame: PlanFrame,
        scenario: &Scenario,
    ) -> Self {
        let lf = LocalFrame::new(scenario.area.origin_lat_deg, scenario.area.origin_lon_deg);
        let t_first = plan.waypoints.first().map_or(0.0, |w| w.t_s);
        let waypoints = plan
            .waypoints
            .iter()
            .map(|w| {
                let time = rfc3339(t0_unix_ns + ((w.t_s - t_first) * 1e9).round() as i128);
                match frame {
                    PlanFrame::Wgs84 => {
                        let (lat, lng, alt) = lf.to_wgs84(&w.position());
                        WaypointMessage {
                            lat: Some(lat),
                            lng: Some(lng),
                            alt_m: Some(alt),
                            time,
                            ..WaypointMessage::default()
                        }
                    }
                    PlanFrame::Local => WaypointMessage {
                        x: Some(w.x_m),
                        y: Some(w.y_m),
                        z: Some(w.z_m),
                        time,
                        ..WaypointMessage::default()
                    },
                }
            })
            .collect();
        FlightPlanMessage {
            ue_id: ue_id.to_string(),
            flight_id: Some(format!("{ue_id}-path{}", plan.id)),
            waypoints,
        }
    }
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

/// A [`PlanFieldError`] for `field`.
pub(crate) fn field_err(field: impl Into<String>, message: impl Into<String>) -> PlanFieldError {
    PlanFieldError {
        field: field.into(),
        message: message.into(),
    }
}

/// Limits a receiver puts on plans (the xApp's come from its configuration). The defaults are
/// the wire format's own ceilings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanLimits {
    /// Longest plan, seconds (at most [`MAX_DURATION_S`]).
    pub max_duration_s: f64,
    /// Most plans in one job result.
    pub max_plans: usize,
}

impl Default for PlanLimits {
    fn default() -> Self {
        PlanLimits {
            max_duration_s: MAX_DURATION_S,
            max_plans: usize::MAX,
        }
    }
}

/// Earliest accepted time, ns since the Unix epoch (2000-01-01T00:00:00Z): an older plan or fix
/// is a clock or encoding error, not a flight.
pub const MIN_TIME_UNIX_NS: i128 = 946_684_800 * 1_000_000_000;
/// Latest accepted time, ns since the Unix epoch (2100-01-01T00:00:00Z).
pub const MAX_TIME_UNIX_NS: i128 = 4_102_444_800 * 1_000_000_000;

/// Checks an identifier a peer chose (UE ids, job ids): 1 to `max_len` bytes, printable, no
/// surrounding whitespace (`"  u1  "` is not `u1`: refused rather than silently trimmed).
pub fn check_id(field: &str, id: &str, max_len: usize) -> Result<(), PlanFieldError> {
    if id.is_empty() || id.len() > max_len || id.chars().any(|c| c.is_control()) {
        return Err(field_err(
            field,
            format!("must be 1 to {max_len} bytes of printable characters"),
        ));
    }
    if id.trim() != id {
        return Err(field_err(field, "must not start or end with whitespace"));
    }
    Ok(())
}

/// Longest UE id, bytes (E2SM UE ids are short: an AMF UE NGAP id is 40 bits).
pub const MAX_UE_ID_BYTES: usize = 64;
/// Longest EI job id, bytes.
pub const MAX_JOB_ID_BYTES: usize = 128;

/// A validated plan in the local frame, times relative to its first waypoint.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PlanRecord {
    /// The UE.
    pub ue_id: String,
    /// The EI job it was posted under.
    pub job: String,
    /// UTM's flight id (or the EI job id when none was given).
    pub flight_id: String,
    /// Time of the first waypoint, ns since the Unix epoch.
    pub t0_unix_ns: i128,
    /// The plan (local frame, `t_s` from 0).
    pub plan: FlightPlan,
}

/// Parses and validates one posted plan or an array of them; `job` names the EI job. The wire
/// format's ceilings apply ([`PlanLimits::default`]).
pub fn parse_plans(
    body: &[u8],
    scenario: &Scenario,
    job: &str,
) -> Result<Vec<PlanRecord>, PlanFieldError> {
    parse_plans_limited(body, scenario, job, &PlanLimits::default())
}

/// [`parse_plans`] under a receiver's `limits`.
pub fn parse_plans_limited(
    body: &[u8],
    scenario: &Scenario,
    job: &str,
    limits: &PlanLimits,
) -> Result<Vec<PlanRecord>, PlanFieldError> {
    check_id("ei_job_id", job, MAX_JOB_ID_BYTES)?;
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
    if items.len() > limits.max_plans {
        return Err(field_err(
            "$",
            format!(
                "{} plans in one job result; at most {} (max_plans_per_request): post them in \
                 several",
                items.len(),
                limits.max_plans
            ),
        ));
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
        out.push(
            validate(msg, scenario, job, limits).map_err(|e| PlanFieldError {
                field: at(&e.field),
                message: e.message,
            })?,
        );
    }
    Ok(out)
}

/// Validates one plan under `limits`.
pub fn validate(
    msg: FlightPlanMessage,
    scenario: &Scenario,
    job: &str,
    limits: &PlanLimits,
) -> Result<PlanRecord, PlanFieldError> {
    let ue = msg.ue_id.as_str();
    check_id("ue_id", ue, MAX_UE_ID_BYTES)?;
    if let Some(f) = &msg.flight_id {
        check_id("flight_id", f, MAX_JOB_ID_BYTES)?;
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
    let geo = msg.waypoints[0].lat.is_some();
    let mut times: Vec<i128> = Vec::with_capacity(msg.waypoints.len());
    let mut points: Vec<Position> = Vec::with_capacity(msg.waypoints.len());
    for (i, w) in msg.waypoints.iter().enumerate() {
        let f = |name: &str| format!("waypoints[{i}].{name}");
        let p = waypoint_position(w, geo, &frame, scenario, &f)?;
        let t = parse_time(&w.time, &f("time"))?;
        if let Some(&prev) = times.last() {
            if t <= prev {
                return Err(field_err(f("time"), "times must strictly increase"));
            }
        }
        if let Some(&first) = times.first() {
            let max = limits.max_duration_s.min(MAX_DURATION_S);
            if (t - first) as f64 * 1e-9 > max {
                return Err(field_err(
                    f("time"),
                    format!(
                        "the plan would last more than {max} s (max_plan_duration_s; a plan is \
                         held sampled at every report period): split it"
                    ),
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
        job: job.to_string(),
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

/// The local-frame position of waypoint `w` (WGS84 when `geo`, else local), checked against
/// the scenario's area and [`MAX_HEIGHT_M`]; `f` names its fields in errors. Shared by flight
/// plans and telemetry, so both get the same checks.
pub fn waypoint_position(
    w: &WaypointMessage,
    geo: bool,
    frame: &LocalFrame,
    scenario: &Scenario,
    f: &dyn Fn(&str) -> String,
) -> Result<Position, PlanFieldError> {
    let (w_m, h_m, z_max) = (scenario.area.width_m, scenario.area.height_m, MAX_HEIGHT_M);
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
    Ok(p)
}

/// An RFC 3339 time as ns since the Unix epoch; `field` names it in the error.
pub fn parse_time(text: &str, field: &str) -> Result<i128, PlanFieldError> {
    let t = time::OffsetDateTime::parse(text, &time::format_description::well_known::Rfc3339)
        .map(|t| t.unix_timestamp_nanos())
        .map_err(|e| {
            field_err(
                field,
                format!("`{text}` is not an RFC 3339 time ({e}), e.g. 2026-12-13T21:00:00Z"),
            )
        })?;
    if !(MIN_TIME_UNIX_NS..MAX_TIME_UNIX_NS).contains(&t) {
        return Err(field_err(
            field,
            format!("`{text}` is outside 2000-01-01 .. 2100-01-01: a clock or encoding error"),
        ));
    }
    Ok(t)
}

/// A valid 80 s plan for `ue` in the default scenario (unit-test fixture).
#[cfg(test)]
pub(crate) fn test_plan(ue: &str) -> PlanRecord {
    let body = format!(
        r#"{{"ue_id": "{ue}", "waypoints": [
            {{"x": 100, "y": 100, "z": 50, "time": "2026-12-13T21:00:00Z"}},
            {{"x": 900, "y": 100, "z": 50, "time": "2026-12-13T21:01:20Z"}}]}}"#
    );
    parse_plans(body.as_bytes(), &Scenario::default_scenario(), "j")
        .expect("a valid plan")
        .remove(0)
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
    fn a_plan_message_reads_back_as_the_plan_in_either_frame() {
        let s = scenario();
        let plan = &crate::flight::generate(&s, 0)[3];
        for frame in [PlanFrame::Wgs84, PlanFrame::Local] {
            let t0 = 1_797_195_600_000_000_000;
            let msg = FlightPlanMessage::from_plan(plan, "uav-3", t0, frame, &s);
            let body = serde_json::to_vec(&msg).unwrap();
            let back = parse_plans(&body, &s, "job").unwrap().remove(0);
            assert_eq!(back.ue_id, "uav-3");
            assert_eq!(back.flight_id, "uav-3-path3");
            assert_eq!(back.t0_unix_ns, t0);
            assert_eq!(back.plan.waypoints.len(), plan.waypoints.len());
            for (a, b) in back.plan.waypoints.iter().zip(&plan.waypoints) {
                assert!(
                    (a.x_m - b.x_m).abs() < 1e-6 && (a.y_m - b.y_m).abs() < 1e-6,
                    "{frame:?}"
                );
                assert!(
                    (a.z_m - b.z_m).abs() < 1e-6
                        && (a.t_s - (b.t_s - plan.waypoints[0].t_s)).abs() < 1e-6
                );
            }
        }
    }

    #[test]
    fn ids_with_whitespace_control_characters_or_too_long_are_refused() {
        let s = scenario();
        let wps = r#"{"x": 10, "y": 10, "z": 50, "t": "2026-12-13T21:00:00Z"}, {"x": 20, "y": 10, "z": 50, "t": "2026-12-13T21:00:10Z"}"#;
        let plan = |ue: &str| format!(r#"{{"ue_id": {ue:?}, "waypoints": [{wps}]}}"#).into_bytes();
        for bad in ["  u1  ", "u\n1", &"u".repeat(65)] {
            let e = parse_plans(&plan(bad), &s, "job").unwrap_err();
            assert_eq!(e.field, "ue_id", "{bad:?}: {e}");
        }
        for job in ["", "a\r\nb", &"j".repeat(129)] {
            let e = parse_plans(&plan("u1"), &s, job).unwrap_err();
            assert_eq!(e.field, "ei_job_id", "{job:?}: {e}");
        }
        assert_eq!(parse_plans(&plan("u1"), &s, "job").unwrap()[0].job, "job");
    }

    #[test]
    fn a_24h_plan_is_refused_under_the_receivers_duration_limit() {
        let s = scenario();
        let body = br#"{"ue_id": "u1", "waypoints": [{"x": 10, "y": 10, "z": 50, "t": "2026-12-13T00:00:00Z"}, {"x": 20, "y": 10, "z": 50, "t": "2026-12-14T00:00:00Z"}]}"#;
        assert!(
            parse_plans(body, &s, "job").is_ok(),
            "the wire ceiling is 24 h"
        );
        let limits = PlanLimits {
            max_duration_s: 7200.0,
            ..PlanLimits::default()
        };
        let e = parse_plans_limited(body, &s, "job", &limits).unwrap_err();
        assert_eq!(e.field, "waypoints[1].time");
        assert!(e.message.contains("max_plan_duration_s"), "{e}");
        let two = format!(
            "[{}, {}]",
            std::str::from_utf8(body).unwrap(),
            std::str::from_utf8(body).unwrap()
        );
        let limits = PlanLimits {
            max_plans: 1,
            ..PlanLimits::default()
        };
        let e = parse_plans_limited(two.as_bytes(), &s, "job", &limits).unwrap_err();
        assert!(e.message.contains("max_plans_per_request"), "{e}");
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
            (
                r#"{"x": 10, "y": 10, "z": 50, "t": "0000-01-01T00:00:00Z"}, {"x": 20, "y": 10, "z": 50, "t": "0000-01-01T00:01:00Z"}"#.to_string(),
                "waypoints[0].time",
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
