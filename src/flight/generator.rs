//! The ten generated missions.
//!
//! `generate(scenario, flight_seed)` draws ten distinct UAV missions over the scenario's area,
//! each from its own stream `(flight_seed, mission)`: delivery, surveillance loop, lawnmower
//! survey, inspection polyline, border run, multi-drop delivery, border zigzag, perimeter patrol
//! (paths 0-7, for training), and a cell-edge tour and a border delivery (paths 8 and 9, held
//! out). Paths 4, 6, 8 and 9 run long stretches along cell borders, where handover decisions
//! matter (the paper's "scenarios involving base station coverage overlap").
//!
//! Every plan takes off from and lands at ground level, climbs and descends gradually, cruises
//! between 20 m and `min(30 m, max_altitude_m)` with level changes as if avoiding buildings, is
//! 1.5 to 4 km long and stays inside the area.
//!
//! Length: ~470 lines: the ten missions, one builder each; the rest are its tests.

use nalgebra::Vector2;
use rand::Rng;

use super::plan::{FlightPlan, Mission};
use crate::geometry::Position;
use crate::rng::{Purpose, Stream, stream};
use crate::scenario::Scenario;

/// Number of generated missions.
pub const N_PATHS: usize = 10;
/// Paths used for training.
pub const TRAINING_PATHS: [usize; 8] = [0, 1, 2, 3, 4, 5, 6, 7];
/// Paths held out from training.
pub const HELD_OUT_PATHS: [usize; 2] = [8, 9];
/// Shortest and longest allowed plan, metres.
pub const LENGTH_RANGE_M: (f64, f64) = (1500.0, 4000.0);
/// Lowest cruise altitude, metres.
pub const MIN_CRUISE_M: f64 = 20.0;
/// Distance kept from the area's edge, metres.
const EDGE_MARGIN_M: f64 = 60.0;

type P2 = Vector2<f64>;

/// The ten missions for `flight_seed`.
pub fn generate(scenario: &Scenario, flight_seed: u64) -> Vec<FlightPlan> {
    let g = Geometry::new(scenario);
    let kinds = [
        Mission::Delivery,
        Mission::SurveillanceLoop,
        Mission::LawnmowerSurvey,
        Mission::Inspection,
        Mission::BorderRun,
        Mission::MultiDrop,
        Mission::BorderZigzag,
        Mission::Perimeter,
        Mission::CellEdgeTour,
        Mission::BorderDelivery,
    ];
    kinds
        .iter()
        .enumerate()
        .map(|(id, &kind)| {
            let mut rng = stream(Purpose::Plan, &[flight_seed, id as u64]);
            let track = g.fit_length(g.track(kind, flight_seed, &mut rng));
            let points = g.with_altitude(&track, &mut rng);
            let mut plan = FlightPlan::from_points(
                id,
                format!("path-{id}-{}", mission_name(kind)),
                kind,
                &points,
                scenario.uav.speed_mps,
            );
            plan.held_out = HELD_OUT_PATHS.contains(&id);
            plan
        })
        .collect()
}

fn mission_name(kind: Mission) -> &'static str {
    match kind {
        Mission::Delivery => "delivery",
        Mission::SurveillanceLoop => "surveillance-loop",
        Mission::LawnmowerSurvey => "lawnmower-survey",
        Mission::Inspection => "inspection",
        Mission::BorderRun => "border-run",
        Mission::MultiDrop => "multi-drop",
        Mission::BorderZigzag => "border-zigzag",
        Mission::Perimeter => "perimeter",
        Mission::CellEdgeTour => "cell-edge-tour",
        Mission::BorderDelivery => "border-delivery",
        Mission::External => "external",
    }
}

/// The area and the cell sites, with the geometric helpers the missions use.
struct Geometry {
    w: f64,
    h: f64,
    sites: Vec<P2>,
    max_alt: f64,
}

impl Geometry {
    fn new(s: &Scenario) -> Self {
        Geometry {
            w: s.area.width_m,
            h: s.area.height_m,
            sites: s.cells.iter().map(|c| P2::new(c.x_m, c.y_m)).collect(),
            max_alt: s.uav.max_altitude_m.clamp(MIN_CRUISE_M + 1.0, 30.0),
        }
    }

    fn clamp(&self, p: P2) -> P2 {
        P2::new(
            p.x.clamp(EDGE_MARGIN_M, self.w - EDGE_MARGIN_M),
            p.y.clamp(EDGE_MARGIN_M, self.h - EDGE_MARGIN_M),
        )
    }

    fn rand_point(&self, rng: &mut Stream, fx: (f64, f64), fy: (f64, f64)) -> P2 {
        P2::new(
            self.w * rng.random_range(fx.0..fx.1),
            self.h * rng.random_range(fy.0..fy.1),
        )
    }

    /// The site nearest the area's centre.
    fn central_site(&self) -> usize {
        let c = P2::new(self.w / 2.0, self.h / 2.0);
        (0..self.sites.len())
            .min_by(|&a, &b| {
                (self.sites[a] - c)
                    .norm()
                    .total_cmp(&(self.sites[b] - c).norm())
            })
            .unwrap_or(0)
    }

    /// Distance from site `i` to its Voronoi boundary along direction `u` (unit), and whether
    /// that boundary is a cell border (true) or the area's edge (false).
    fn border_radius(&self, i: usize, u: P2) -> (f64, bool) {
        let b = self.sites[i];
        let mut r = f64::INFINITY;
        for (j, &o) in self.sites.iter().enumerate() {
            let d = o - b;
            let along = u.dot(&d);
            if j != i && along > 1e-9 {
                r = r.min(d.norm_squared() / (2.0 * along));
            }
        }
        // Distance to the area's box along u.
        let mut rb = f64::INFINITY;
        for (c, lo, hi) in [(0usize, 0.0, self.w), (1usize, 0.0, self.h)] {
            let (p, v) = (b[c], u[c]);
            if v > 1e-12 {
                rb = rb.min((hi - EDGE_MARGIN_M - p) / v);
            } else if v < -1e-12 {
                rb = rb.min((lo + EDGE_MARGIN_M - p) / v);
            }
        }
        if r <= rb { (r, true) } else { (rb, false) }
    }

    /// Points on the border of cell `i` at `n` angles starting from `theta0` over `sweep`
    /// radians, each pushed `offset(k)` metres outward; only the cell-border part (not the
    /// area's edge) when `borders_only`.
    fn border_arc(
        &self,
        i: usize,
        theta0: f64,
        sweep: f64,
        n: usize,
        offset: impl Fn(usize) -> f64,
        borders_only: bool,
    ) -> Vec<P2> {
        let mut out = Vec::new();
        for k in 0..=n {
            let th = theta0 + sweep * k as f64 / n as f64;
            let u = P2::new(th.cos(), th.sin());
            let (r, border) = self.border_radius(i, u);
            if borders_only && !border {
                continue;
            }
            out.push(self.clamp(self.sites[i] + u * (r + offset(k)).max(30.0)));
        }
        out
    }

    /// The longest contiguous run of angles (out of `n` around cell `i`) whose boundary is a
    /// cell border: returns `(start angle, sweep)`.
    fn longest_border_sweep(&self, i: usize, n: usize) -> (f64, f64) {
        let flags: Vec<bool> = (0..n)
            .map(|k| {
                let th = std::f64::consts::TAU * k as f64 / n as f64;
                self.border_radius(i, P2::new(th.cos(), th.sin())).1
            })
            .collect();
        if flags.iter().all(|&f| f) {
            return (0.0, std::f64::consts::TAU);
        }
        let (mut best, mut best_len) = (0usize, 0usize);
        for start in 0..n {
            if flags[start] && !flags[(start + n - 1) % n] {
                let len = (0..n).take_while(|&k| flags[(start + k) % n]).count();
                if len > best_len {
                    best = start;
                    best_len = len;
                }
            }
        }
        let step = std::f64::consts::TAU / n as f64;
        (best as f64 * step, best_len.saturating_sub(1) as f64 * step)
    }

    /// The outer (non-central) sites, rotated by the flight seed, so that the border
    /// missions 4, 6 and 9 follow the borders of three different cells.
    fn outer_site(&self, slot: usize, flight_seed: u64) -> usize {
        let c = self.central_site();
        let others: Vec<usize> = (0..self.sites.len()).filter(|&i| i != c).collect();
        if others.is_empty() {
            return c;
        }
        others[(slot + flight_seed as usize) % others.len()]
    }

    /// The 2-D track of a mission (before length fitting and altitude).
    fn track(&self, kind: Mission, flight_seed: u64, rng: &mut Stream) -> Vec<P2> {
        use std::f64::consts::{PI, TAU};
        let c = self.central_site();
        match kind {
            Mission::Delivery => {
                let a = self.rand_point(rng, (0.05, 0.25), (0.05, 0.3));
                let b = self.rand_point(rng, (0.7, 0.95), (0.65, 0.95));
                let mid = (a + b) / 2.0;
                let n = P2::new(-(b - a).y, (b - a).x).normalize();
                let via = mid + n * rng.random_range(-300.0..300.0);
                vec![a, via, b]
            }
            Mission::SurveillanceLoop => {
                let centre = self.rand_point(rng, (0.3, 0.7), (0.3, 0.7));
                let r = rng.random_range(280.0..400.0);
                let k = rng.random_range(7..10);
                let phase = rng.random_range(0.0..TAU);
                let mut pts: Vec<P2> = (0..k)
                    .map(|j| {
                        let th = phase + TAU * j as f64 / k as f64;
                        let rr = r * rng.random_range(0.85..1.15);
                        centre + P2::new(th.cos(), th.sin()) * rr
                    })
                    .collect();
                pts.push(pts[0]);
                pts
            }
            Mission::LawnmowerSurvey => {
                let lanes = rng.random_range(4..6usize);
                let spacing = rng.random_range(70.0..100.0);
                let width = rng.random_range(380.0..560.0);
                let o = self.rand_point(rng, (0.1, 0.5), (0.1, 0.55));
                let mut pts = Vec::new();
                for l in 0..lanes {
                    let y = o.y + l as f64 * spacing;
                    let (x0, x1) = if l % 2 == 0 {
                        (o.x, o.x + width)
                    } else {
                        (o.x + width, o.x)
                    };
                    pts.push(P2::new(x0, y));
                    pts.push(P2::new(x1, y));
                }
                pts
            }
            Mission::Inspection => {
                let mut p = self.rand_point(rng, (0.1, 0.3), (0.4, 0.9));
                let mut heading = rng.random_range(-0.6..0.3f64);
                let mut pts = vec![p];
                for _ in 0..rng.random_range(7..10) {
                    heading += rng.random_range(-0.6..0.6);
                    let step = rng.random_range(180.0..320.0);
                    let mut q = p + P2::new(heading.cos(), heading.sin()) * step;
                    if q.x < EDGE_MARGIN_M || q.x > self.w - EDGE_MARGIN_M {
                        heading = PI - heading;
                    }
                    if q.y < EDGE_MARGIN_M || q.y > self.h - EDGE_MARGIN_M {
                        heading = -heading;
                    }
                    q = self.clamp(q);
                    pts.push(q);
                    p = q;
                }
                pts
            }
            Mission::BorderRun => {
                // Out and back along an outer cell's longest border, 15 m either side of it.
                let outer = self.outer_site(0, flight_seed);
                let (theta0, sweep) = self.longest_border_sweep(outer, 360);
                let out = self.border_arc(outer, theta0, sweep, 80, |_| 15.0, true);
                let back = self.border_arc(outer, theta0, sweep, 80, |_| -15.0, true);
                out.into_iter().chain(back.into_iter().rev()).collect()
            }
            Mission::MultiDrop => {
                let depot = self.rand_point(rng, (0.35, 0.65), (0.05, 0.2));
                let mut pts = vec![depot];
                for _ in 0..3 {
                    pts.push(self.rand_point(rng, (0.1, 0.9), (0.3, 0.9)));
                }
                pts.push(depot);
                pts
            }
            Mission::BorderZigzag => {
                // Zigzag +-40 m across the border of an outer cell, along its longest border.
                let outer = self.outer_site(1, flight_seed);
                let (theta0, sweep) = self.longest_border_sweep(outer, 360);
                let period = rng.random_range(10..16usize);
                self.border_arc(
                    outer,
                    theta0,
                    sweep,
                    80,
                    |k| {
                        if (k / (period / 2).max(1)) % 2 == 0 {
                            40.0
                        } else {
                            -40.0
                        }
                    },
                    true,
                )
            }
            Mission::Perimeter => {
                let w = rng.random_range(600.0..900.0);
                let h = rng.random_range(450.0..700.0);
                let o = self.rand_point(rng, (0.05, 0.5), (0.05, 0.55));
                vec![
                    o,
                    o + P2::new(w, 0.0),
                    o + P2::new(w, h),
                    o + P2::new(0.0, h),
                    o,
                ]
            }
            Mission::CellEdgeTour => {
                // A full lap 10 m outside the central cell's border, from a pad outside it.
                let theta0 = rng.random_range(0.0..TAU);
                let pad_dir = P2::new(theta0.cos(), theta0.sin());
                let (r, _) = self.border_radius(c, pad_dir);
                let pad = self.clamp(self.sites[c] + pad_dir * (r + 150.0));
                let lap = self.border_arc(c, theta0, TAU, 120, |_| 10.0, false);
                std::iter::once(pad)
                    .chain(lap)
                    .chain(std::iter::once(pad))
                    .collect()
            }
            Mission::BorderDelivery => {
                // Along an outer cell's longest border 5 m inside it, then across town.
                let outer = self.outer_site(2, flight_seed);
                let (theta0, sweep) = self.longest_border_sweep(outer, 360);
                let mut pts = self.border_arc(outer, theta0, sweep, 80, |_| -5.0, true);
                let last = *pts.last().unwrap_or(&self.sites[outer]);
                let dest = self.clamp(P2::new(self.w, self.h) - last);
                pts.push(dest);
                pts
            }
            Mission::External => vec![P2::new(0.0, 0.0), P2::new(1.0, 0.0)],
        }
    }

    /// Brings the track within the length range: too long, it is cut; too short, it is flown
    /// back (reversed, with a 25 m lateral offset) until long enough.
    fn fit_length(&self, mut pts: Vec<P2>) -> Vec<P2> {
        pts.dedup_by(|a, b| (*a - *b).norm() < 1.0);
        // Leave room for climb/descent adding length in 3-D.
        let (lo, hi) = (LENGTH_RANGE_M.0 + 80.0, LENGTH_RANGE_M.1 - 150.0);
        let mut guard = 0;
        while polyline_length(&pts) < lo && guard < 8 {
            let back: Vec<P2> = pts
                .iter()
                .rev()
                .map(|&p| self.clamp(p + P2::new(25.0, 25.0)))
                .collect();
            pts.extend(back);
            guard += 1;
        }
        if polyline_length(&pts) > hi {
            pts = truncate(&pts, hi);
        }
        pts
    }

    /// Adds the altitude profile: a gradual climb from the ground, cruise levels between 20 m
    /// and the maximum with changes every 150-400 m, a gradual descent to the ground.
    fn with_altitude(&self, track: &[P2], rng: &mut Stream) -> Vec<Position> {
        let total = polyline_length(track);
        let climb = rng.random_range(50.0..80.0);
        let descent = rng.random_range(50.0..80.0);
        let transition = 40.0;
        // Altitude key points (s along track, z).
        let mut keys = vec![(0.0, 0.0)];
        let mut s = climb;
        let mut level = rng.random_range(MIN_CRUISE_M..self.max_alt);
        keys.push((s, level));
        while s + transition < total - descent {
            let hold = rng.random_range(150.0..400.0);
            s += hold;
            if s + transition >= total - descent {
                break;
            }
            keys.push((s, level));
            level = rng.random_range(MIN_CRUISE_M..self.max_alt);
            s += transition;
            keys.push((s, level));
        }
        keys.push((total - descent, level));
        keys.push((total, 0.0));
        // Merge the track's vertices with the key points.
        let mut stations: Vec<f64> = keys.iter().map(|k| k.0).collect();
        let mut acc = 0.0;
        for w in track.windows(2) {
            acc += (w[1] - w[0]).norm();
            stations.push(acc);
        }
        stations.sort_by(f64::total_cmp);
        stations.dedup_by(|a, b| (*a - *b).abs() < 0.5);
        stations
            .into_iter()
            .map(|s| {
                let xy = point_at(track, s);
                Position::new(xy.x, xy.y, interp(&keys, s))
            })
            .collect()
    }
}

fn polyline_length(p: &[P2]) -> f64 {
    p.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
}

fn point_at(p: &[P2], s: f64) -> P2 {
    let mut acc = 0.0;
    for w in p.windows(2) {
        let l = (w[1] - w[0]).norm();
        if acc + l >= s && l > 0.0 {
            return w[0] + (w[1] - w[0]) * ((s - acc) / l);
        }
        acc += l;
    }
    *p.last().unwrap_or(&P2::zeros())
}

fn truncate(p: &[P2], len: f64) -> Vec<P2> {
    let mut out = vec![p[0]];
    let mut acc = 0.0;
    for w in p.windows(2) {
        let l = (w[1] - w[0]).norm();
        if acc + l >= len {
            out.push(w[0] + (w[1] - w[0]) * ((len - acc) / l));
            return out;
        }
        acc += l;
        out.push(w[1]);
    }
    out
}

fn interp(keys: &[(f64, f64)], s: f64) -> f64 {
    for w in keys.windows(2) {
        if s <= w[1].0 {
            let span = w[1].0 - w[0].0;
            if span <= 0.0 {
                return w[1].1;
            }
            return w[0].1 + (w[1].1 - w[0].1) * ((s - w[0].0) / span).clamp(0.0, 1.0);
        }
    }
    keys.last().map_or(0.0, |k| k.1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ten_missions_meet_the_constraints_for_many_seeds() {
        let s = Scenario::default_scenario();
        for seed in 0..12 {
            let plans = generate(&s, seed);
            assert_eq!(plans.len(), N_PATHS);
            for p in &plans {
                p.validate().unwrap();
                let len = p.length_m();
                assert!(
                    (LENGTH_RANGE_M.0..=LENGTH_RANGE_M.1).contains(&len),
                    "seed {seed} {}: {len} m",
                    p.name
                );
                let first = p.waypoints.first().unwrap();
                let last = p.waypoints.last().unwrap();
                assert_eq!(first.z_m, 0.0, "{} takes off from the ground", p.name);
                assert_eq!(last.z_m, 0.0, "{} lands", p.name);
                for w in &p.waypoints {
                    assert!(w.x_m >= 0.0 && w.x_m <= 2000.0 && w.y_m >= 0.0 && w.y_m <= 2000.0);
                    assert!(w.z_m <= 30.0 + 1e-9, "{} too high", p.name);
                }
                // Cruise: away from the ends, between 20 and 30 m.
                let samples = p.sample(0.1);
                let n = samples.len();
                for q in &samples[n / 10..n - n / 10] {
                    assert!(
                        q.z >= MIN_CRUISE_M - 1e-9 && q.z <= 30.0 + 1e-9,
                        "{} at {}",
                        p.name,
                        q.z
                    );
                }
            }
            assert_eq!(
                plans
                    .iter()
                    .filter(|p| p.held_out)
                    .map(|p| p.id)
                    .collect::<Vec<_>>(),
                vec![8, 9]
            );
        }
    }

    #[test]
    fn missions_are_distinct_and_reproducible() {
        let s = Scenario::default_scenario();
        let a = generate(&s, 0);
        let b = generate(&s, 0);
        let c = generate(&s, 1);
        assert_eq!(a, b);
        assert_ne!(a, c);
        for i in 0..a.len() {
            for j in i + 1..a.len() {
                assert_ne!(a[i].waypoints, a[j].waypoints);
            }
        }
    }

    #[test]
    fn border_missions_spend_long_stretches_near_a_cell_border() {
        // Near a border: the two nearest sites are within 60 m of equidistant.
        let s = Scenario::default_scenario();
        let sites: Vec<P2> = s.cells.iter().map(|c| P2::new(c.x_m, c.y_m)).collect();
        for p in generate(&s, 0) {
            let pts = p.sample(0.1);
            let near = pts
                .iter()
                .filter(|q| {
                    let mut d: Vec<f64> = sites
                        .iter()
                        .map(|b| (b - P2::new(q.x, q.y)).norm())
                        .collect();
                    d.sort_by(f64::total_cmp);
                    d[1] - d[0] < 60.0
                })
                .count() as f64
                / pts.len() as f64;
            if matches!(
                p.mission,
                Mission::BorderRun
                    | Mission::BorderZigzag
                    | Mission::CellEdgeTour
                    | Mission::BorderDelivery
            ) {
                assert!(
                    near > 0.5,
                    "{}: only {:.0} % near a border",
                    p.name,
                    near * 100.0
                );
            }
        }
    }
}
