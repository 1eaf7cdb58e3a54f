//! 4-D flight plans: waypoints with times, and their sampling at the simulation step.

use serde::{Deserialize, Serialize};

use crate::geometry::Position;

/// One waypoint of a 4-D plan in the local ENU frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Waypoint {
    /// East, metres.
    pub x_m: f64,
    /// North, metres.
    pub y_m: f64,
    /// Height above ground, metres.
    pub z_m: f64,
    /// Time since take-off, seconds.
    pub t_s: f64,
}

impl Waypoint {
    /// The waypoint's position.
    pub fn position(&self) -> Position {
        Position::new(self.x_m, self.y_m, self.z_m)
    }
}

/// What kind of mission a plan flies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Mission {
    /// Parcel delivery from A to B with a dogleg around a no-fly block.
    Delivery,
    /// A closed surveillance loop around a site.
    SurveillanceLoop,
    /// A lawnmower survey over a rectangle.
    LawnmowerSurvey,
    /// Inspection of a power line or pipeline: a kinked polyline.
    Inspection,
    /// Out and back along a stretch of cell border.
    BorderRun,
    /// A depot, several drops, back to the depot.
    MultiDrop,
    /// Zigzag across a cell border along its length.
    BorderZigzag,
    /// A perimeter patrol around a rectangular site.
    Perimeter,
    /// A full lap just outside one cell's border.
    CellEdgeTour,
    /// A delivery routed along a cell border, then across town.
    BorderDelivery,
    /// A plan from elsewhere (A1-EI / UTM, a file).
    External,
}

/// A 4-D flight plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlightPlan {
    /// Path index (0-9 for the generated missions).
    pub id: usize,
    /// Human-readable name.
    pub name: String,
    /// Mission kind.
    pub mission: Mission,
    /// Whether the path is held out from training (paths 8 and 9).
    pub held_out: bool,
    /// Waypoints with strictly increasing times.
    pub waypoints: Vec<Waypoint>,
}

/// Why a flight plan is not usable.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// Fewer than two waypoints.
    #[error("waypoints: a plan needs at least two waypoints, got {0}")]
    TooShort(usize),
    /// A coordinate or time is not finite.
    #[error("waypoints[{0}]: coordinates and time must be finite numbers")]
    NotFinite(usize),
    /// Times do not increase.
    #[error("waypoints[{0}].t_s: times must strictly increase")]
    TimeNotIncreasing(usize),
}

impl FlightPlan {
    /// A plan through `points` flown at constant `speed_mps` along the 3-D path, from `t = 0`.
    pub fn from_points(
        id: usize,
        name: impl Into<String>,
        mission: Mission,
        points: &[Position],
        speed_mps: f64,
    ) -> Self {
        let mut t = 0.0;
        let mut waypoints = Vec::with_capacity(points.len());
        for (i, p) in points.iter().enumerate() {
            if i > 0 {
                t += (p - points[i - 1]).norm() / speed_mps;
            }
            waypoints.push(Waypoint {
                x_m: p.x,
                y_m: p.y,
                z_m: p.z,
                t_s: t,
            });
        }
        FlightPlan {
            id,
            name: name.into(),
            mission,
            held_out: false,
            waypoints,
        }
    }

    /// Checks the plan is usable, naming the first bad waypoint.
    pub fn validate(&self) -> Result<(), PlanError> {
        if self.waypoints.len() < 2 {
            return Err(PlanError::TooShort(self.waypoints.len()));
        }
        for (i, w) in self.waypoints.iter().enumerate() {
            if ![w.x_m, w.y_m, w.z_m, w.t_s].iter().all(|v| v.is_finite()) {
                return Err(PlanError::NotFinite(i));
            }
            if i > 0 && w.t_s <= self.waypoints[i - 1].t_s {
                return Err(PlanError::TimeNotIncreasing(i));
            }
        }
        Ok(())
    }

    /// 3-D length of the path, metres.
    pub fn length_m(&self) -> f64 {
        self.waypoints
            .windows(2)
            .map(|w| (w[1].position() - w[0].position()).norm())
            .sum()
    }

    /// Duration from the first to the last waypoint, seconds.
    pub fn duration_s(&self) -> f64 {
        match (self.waypoints.first(), self.waypoints.last()) {
            (Some(a), Some(b)) => b.t_s - a.t_s,
            _ => 0.0,
        }
    }

    /// The planned position at time `t_s` (linear between waypoints, clamped at the ends).
    pub fn position_at(&self, t_s: f64) -> Position {
        let w = &self.waypoints;
        if w.is_empty() {
            return Position::origin();
        }
        if t_s <= w[0].t_s {
            return w[0].position();
        }
        // First waypoint later than t.
        let i = w.partition_point(|p| p.t_s <= t_s);
        if i >= w.len() {
            return w[w.len() - 1].position();
        }
        let (a, b) = (&w[i - 1], &w[i]);
        let f = (t_s - a.t_s) / (b.t_s - a.t_s);
        a.position() + (b.position() - a.position()) * f
    }

    /// Positions at every step `t = t0 + n * step_s`, `n = 0..=floor(duration / step_s)`
    /// (at 10 m/s and 0.1 s, one metre per step).
    pub fn sample(&self, step_s: f64) -> Vec<Position> {
        let t0 = self.waypoints.first().map_or(0.0, |w| w.t_s);
        let n = (self.duration_s() / step_s).floor() as usize;
        let mut out = Vec::with_capacity(n + 1);
        let w = &self.waypoints;
        let mut seg = 1usize;
        for k in 0..=n {
            let t = t0 + k as f64 * step_s;
            while seg + 1 < w.len() && w[seg].t_s < t {
                seg += 1;
            }
            let (a, b) = (&w[seg - 1], &w[seg]);
            let f = ((t - a.t_s) / (b.t_s - a.t_s)).clamp(0.0, 1.0);
            out.push(a.position() + (b.position() - a.position()) * f);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plan() -> FlightPlan {
        let pts = [
            Position::new(0.0, 0.0, 0.0),
            Position::new(0.0, 0.0, 20.0),
            Position::new(100.0, 0.0, 20.0),
        ];
        FlightPlan::from_points(0, "t", Mission::External, &pts, 10.0)
    }

    #[test]
    fn sampling_at_the_paper_step_gives_one_metre_per_step() {
        let p = plan();
        assert_eq!(p.duration_s(), 12.0);
        let s = p.sample(0.1);
        assert_eq!(s.len(), 121);
        for w in s.windows(2) {
            assert!(((w[1] - w[0]).norm() - 1.0).abs() < 1e-9);
        }
        assert!((s[120] - Position::new(100.0, 0.0, 20.0)).norm() < 1e-9);
    }

    #[test]
    fn position_at_interpolates_and_clamps() {
        let p = plan();
        assert!((p.position_at(1.0) - Position::new(0.0, 0.0, 10.0)).norm() < 1e-9);
        assert!((p.position_at(7.0) - Position::new(50.0, 0.0, 20.0)).norm() < 1e-9);
        assert_eq!(p.position_at(-3.0), Position::new(0.0, 0.0, 0.0));
        assert_eq!(p.position_at(99.0), Position::new(100.0, 0.0, 20.0));
    }

    #[test]
    fn validation_names_the_bad_waypoint() {
        let mut p = plan();
        p.waypoints[2].t_s = 1.0;
        assert_eq!(p.validate(), Err(PlanError::TimeNotIncreasing(2)));
        p.waypoints[1].z_m = f64::NAN;
        assert_eq!(p.validate(), Err(PlanError::NotFinite(1)));
    }
}
