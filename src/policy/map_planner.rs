//! `map-planner`: the planner's dynamic programme on the probability of outage under the radio
//! map, with the best reactive rule where the plan is unmapped and the live report fused in.
//!
//! At reset it reads the map along the filed plan ([`RadioMap::along`]). A step where every cell
//! is mapped costs, for cell `k`, `alpha Phi((threshold - mu) / sigma)`: `mu` the map's mean
//! de-filtered SINR, `sigma^2 = s^2 / n` the uncertainty of that mean after `n` reports (`s^2` the
//! square's sample variance, or `map_prior_sd_db^2` below two reports). An unmapped step costs the
//! same for every cell (it cannot favour one), and there the tuned greedy rule decides
//! (`tuned_margin_db`, chosen on the training paths 0-7 only). The programme is
//! [`super::dp::CostToGo`]: `alpha * outage + beta * handovers`, as the KPIs count it.
//!
//! Closed loop: each report is de-filtered ([`Defilter`], TS 38.331 §5.5.3.2) and compared with
//! the map at the same step. The residual's running mean square `r` (an exponential average
//! with weight [`RESIDUAL_WEIGHT`]) beyond what the map's own noise explains, `e = max(0, r -
//! (sigma^2 + prior^2))`, is how wrong the map is along this flight (the UAV off its plan, a
//! changed city). It sets the gain of the live report in the next step's estimate, `mu' = (1 -
//! w) mu + w x_live` with `w = e / (e + map_step_sd_db^2)` (a Kalman gain: the live report of
//! step `t` predicts step `t + 1` only as well as the SINR's step-to-step change allows), and when
//! `e` has moved by half its value (and by at least [`MIN_EXCESS_DB2`]) since the programme
//! was solved (at most every [`REPLAN_EVERY`] steps) the programme is solved again with `sigma^2 + e`: it replans when map
//! and flight diverge. On an exact map `e` stays near 0 and the map decides alone.

use std::sync::Arc;

use super::dp::CostToGo;
use super::greedy::Greedy;
use super::{
    CellId, Decision, EpisodeContext, Measurement, Policy, PolicyError, PolicyKind, StepContext,
};
use crate::radio::field::normal_cdf;
use crate::radio::map::{Defilter, MapView, PlanEstimate};
use crate::scenario::HandoverParams;

/// Weight of the newest squared residual in the running mean `r`.
pub const RESIDUAL_WEIGHT: f64 = 0.1;
/// Fewest steps between two solutions of the programme.
pub const REPLAN_EVERY: usize = 10;
/// Excess error variance below which the map is taken at its word, dB² (and the least change
/// of it that replans).
pub const MIN_EXCESS_DB2: f64 = 4.0;

/// Steps ahead over which [`Advice::min_ahead`] looks (1 s at 100 ms).
pub const ADVICE_HORIZON_STEPS: usize = 10;

/// What the map says about the next step, per cell (see [`MapPlanner::advise`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Advice {
    /// Whether every cell is mapped at the next step (otherwise the rest is 0).
    pub mapped: bool,
    /// The live report de-filtered, dB.
    pub live: Vec<f64>,
    /// The map's mean at the next step, dB.
    pub next_mean: Vec<f64>,
    /// The map's lowest mean over the next [`ADVICE_HORIZON_STEPS`] mapped steps, dB.
    pub min_ahead: Vec<f64>,
    /// Reports behind the next step's mean.
    pub count: Vec<u32>,
    /// Cost-to-go of being served by each cell at the next step (the live report fused in).
    pub row: Vec<f64>,
    /// The programme's advice: `row[k] + beta [k != serving] - row[serving]`, what moving to
    /// `k` costs against staying (negative: go).
    pub relative: Vec<f64>,
}

/// The map-planner.
#[derive(Debug, Clone)]
pub struct MapPlanner {
    map: Arc<dyn MapView>,
    params: HandoverParams,
    fallback: Greedy,
    live: Defilter,
    episode: Option<Episode>,
    last_mapped: Option<bool>,
}

/// What the planner knows of the current plan.
#[derive(Debug, Clone)]
struct Episode {
    estimate: PlanEstimate,
    /// Standard deviation of the map's mean, dB, per step and cell.
    sigma: Vec<f64>,
    plan: CostToGo,
    /// Running mean square of the live-minus-map residual per cell, dB².
    residual: Vec<f64>,
    /// The excess `e` per cell the programme was last solved with, dB².
    planned_excess: Vec<f64>,
    /// Step of the last solution.
    planned_at: usize,
    /// Solutions so far this plan (the first included).
    pub solutions: usize,
}

impl Episode {
    /// The map's error variance beyond its own noise for cell `k`, dB².
    fn excess(&self, prior: f64, t: usize, k: usize) -> f64 {
        let m = self.estimate.mean.n_cells();
        (self.residual[k] - self.sigma[t * m + k].powi(2) - prior).max(0.0)
    }
}

/// The outage cost per (step, cell) under the map with cell `k`'s error variance raised by
/// `extra[k]`, for steps `from..` (the rows before stay 0).
fn outage_costs(
    estimate: &PlanEstimate,
    sigma: &[f64],
    extra: &[f64],
    p: &HandoverParams,
    from: usize,
) -> Vec<f64> {
    let m = estimate.mean.n_cells();
    let mut cost = vec![0.0; sigma.len()];
    for t in from..estimate.mean.steps() {
        if !estimate.mapped(t) {
            continue;
        }
        for k in 0..m {
            let sd = (sigma[t * m + k].powi(2) + extra[k]).sqrt();
            let mu = estimate.mean.at(t, k);
            cost[t * m + k] = p.alpha * normal_cdf((p.sinr_threshold_db - mu) / sd);
        }
    }
    cost
}

impl MapPlanner {
    /// A map-planner over `map` with `params` (threshold, cost weights, the map and fallback
    /// settings).
    pub fn new(map: Arc<dyn MapView>, params: &HandoverParams) -> Self {
        MapPlanner {
            live: Defilter::new(params.l3_filter_k, map.n_cells()),
            fallback: Greedy::tuned_from_params(params),
            map,
            params: params.clone(),
            episode: None,
            last_mapped: None,
        }
    }

    /// What the map says about the step after report `me`, with the live report fused in (and
    /// the residual tracked, replanning when map and flight diverge): what `decide` acts on and
    /// what `map-ddqn` observes. `None` before a plan or for a report of another shape.
    pub fn advise(&mut self, me: &Measurement<'_>) -> Option<Advice> {
        let x = self.live.push(me.sinr_db).to_vec();
        let prior = self.params.map_prior_sd_db.powi(2);
        let step_var = self.params.map_step_sd_db.powi(2);
        let ep = self.episode.as_mut()?;
        let t = me.step;
        let m = x.len();
        if m != ep.estimate.mean.n_cells() || me.serving >= m {
            return None;
        }
        if ep.estimate.mapped(t) {
            for (k, r) in ep.residual.iter_mut().enumerate() {
                let r2 = (x[k] - ep.estimate.mean.at(t, k)).powi(2);
                *r = (1.0 - RESIDUAL_WEIGHT) * *r + RESIDUAL_WEIGHT * r2;
            }
            // Below MIN_EXCESS_DB2 the excess is noise: the map is as good as it says.
            let e: Vec<f64> = (0..m)
                .map(|k| ep.excess(prior, t, k))
                .map(|e| if e < MIN_EXCESS_DB2 { 0.0 } else { e })
                .collect();
            let moved = e
                .iter()
                .zip(&ep.planned_excess)
                .any(|(&now, &then)| (now - then).abs() > MIN_EXCESS_DB2.max(then / 2.0));
            if moved && t >= ep.planned_at + REPLAN_EVERY {
                let cost = outage_costs(&ep.estimate, &ep.sigma, &e, &self.params, t + 1);
                ep.plan.resolve_from(&cost, t + 1);
                ep.planned_excess = e;
                ep.planned_at = t;
                ep.solutions += 1;
            }
        }
        let mapped = ep.estimate.mapped(t + 1);
        let steps = ep.estimate.mean.steps();
        let mut a = Advice {
            mapped,
            live: x,
            next_mean: vec![0.0; m],
            min_ahead: vec![0.0; m],
            count: vec![0; m],
            row: vec![0.0; m],
            relative: vec![0.0; m],
        };
        if !mapped {
            return Some(a);
        }
        let (alpha, th) = (self.params.alpha, self.params.sinr_threshold_db);
        for j in 0..m {
            let e = ep.planned_excess[j];
            let w = self.params.map_live_weight * e / (e + step_var);
            let sd = (ep.sigma[(t + 1) * m + j].powi(2) + e).sqrt();
            let mu = ep.estimate.mean.at(t + 1, j);
            let fused = (1.0 - w) * mu + w * a.live[j];
            let out = |v: f64| alpha * normal_cdf((th - v) / sd);
            a.row[j] = ep.plan.cost_from(t + 1, j) + out(fused) - out(mu);
            a.next_mean[j] = mu;
            a.count[j] = ep.estimate.count(t + 1, j);
            a.min_ahead[j] = (t + 1..(t + 1 + ADVICE_HORIZON_STEPS).min(steps))
                .filter(|&u| ep.estimate.mapped(u))
                .map(|u| ep.estimate.mean.at(u, j))
                .fold(mu, f64::min);
        }
        for j in 0..m {
            let beta = if j == me.serving {
                0.0
            } else {
                self.params.beta
            };
            a.relative[j] = a.row[j] + beta - a.row[me.serving];
        }
        Some(a)
    }

    /// Fraction of the current plan's steps that are mapped (0 before a plan).
    pub fn coverage(&self) -> f64 {
        self.episode.as_ref().map_or(0.0, |e| e.estimate.coverage())
    }
}

impl Policy for MapPlanner {
    fn name(&self) -> &'static str {
        PolicyKind::MapPlanner.as_str()
    }
    fn reset(&mut self, ctx: &EpisodeContext) -> Result<(), PolicyError> {
        if self.map.n_cells() != ctx.n_cells {
            return Err(PolicyError::BadContext {
                policy: PolicyKind::MapPlanner.as_str(),
                message: format!(
                    "radio map has {} cells, scenario {}",
                    self.map.n_cells(),
                    ctx.n_cells
                ),
            });
        }
        let estimate = self.map.along(&ctx.plan);
        let m = ctx.n_cells;
        let steps = ctx.plan.len();
        let prior = self.params.map_prior_sd_db.powi(2);
        let mut sigma = vec![1.0; steps * m];
        for t in (0..steps).filter(|&t| estimate.mapped(t)) {
            for k in 0..m {
                let n = estimate.count(t, k) as f64;
                let v = estimate.variance.at(t, k);
                let s2 = if v.is_finite() { v } else { prior };
                sigma[t * m + k] = (s2 / n).sqrt().max(1e-3);
            }
        }
        let cost = outage_costs(&estimate, &sigma, &vec![0.0; m], &self.params, 0);
        let plan = CostToGo::from_outage(&cost, m, self.params.beta);
        self.live = Defilter::new(self.params.l3_filter_k, m);
        self.episode = Some(Episode {
            estimate,
            sigma,
            plan,
            residual: vec![2.0 * prior; m],
            planned_excess: vec![0.0; m],
            planned_at: 0,
            solutions: 1,
        });
        Ok(())
    }
    fn used_map(&self) -> Option<bool> {
        self.last_mapped
    }
    fn decide(&mut self, me: &Measurement<'_>, sc: &StepContext) -> Decision {
        self.last_mapped = Some(false);
        match self.advise(me) {
            Some(a) if a.mapped => {
                self.last_mapped = Some(true);
                let next = best_next(&a.row, me.serving, self.params.beta);
                if next != me.serving {
                    Decision::HandoverTo(next)
                } else {
                    Decision::Stay
                }
            }
            _ => self.fallback.decide(me, sc),
        }
    }
}

/// `argmin_j (row[j] + beta [j != serving])`, staying on ties.
fn best_next(row: &[f64], serving: CellId, beta: f64) -> CellId {
    let mut best = serving;
    let mut best_cost = row[serving];
    for (j, &c) in row.iter().enumerate() {
        if c + beta < best_cost {
            best = j;
            best_cost = c + beta;
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Position;
    use crate::policy::testutil;
    use crate::radio::map::{MapConfig, RadioMap};
    use crate::series::Series;

    /// Cell 0 dips to -20 dB on steps 4..7, cell 1 on steps 9..12; otherwise 5 and 0 dB.
    fn dip() -> Series {
        Series::from_rows(
            2,
            (0..12).map(|t| match t {
                4..7 => vec![-20.0, 0.0],
                9.. => vec![5.0, -20.0],
                _ => vec![5.0, 0.0],
            }),
        )
    }

    fn map_of(s: &Series, steps: std::ops::Range<usize>) -> RadioMap {
        let mut map = RadioMap::new(MapConfig::default(), 2, "net");
        for t in steps {
            map.add(&Position::new(t as f64 + 0.5, 0.5, 25.0), s.row(t));
        }
        map
    }

    fn on_plan(ctx: &mut EpisodeContext) {
        ctx.plan = (0..ctx.plan.len())
            .map(|i| Position::new(i as f64 + 0.5, 0.5, 25.0))
            .collect();
    }

    #[test]
    fn on_a_mapped_plan_it_hands_over_before_the_dip_and_back_after() {
        let s = dip();
        let mut p = testutil::params();
        p.beta = 1.0;
        p.l3_filter_k = 0;
        let mut pol = MapPlanner::new(Arc::new(map_of(&s, 0..12)), &p);
        let mut ctx = testutil::context(&s, p.clone());
        on_plan(&mut ctx);
        pol.reset(&ctx).unwrap();
        assert_eq!(pol.coverage(), 1.0);
        let (hos, seq) = testutil::drive(&mut pol, &s, 0);
        // Away before the dip, back before cell 1's (when exactly is a tie: 6, 7 or 8).
        assert_eq!(hos.len(), 2, "serving {seq:?}");
        assert_eq!(hos[0], 3);
        assert_eq!(&seq[4..7], &[1, 1, 1]);
        assert_eq!(&seq[9..], &[0, 0, 0]);
    }

    #[test]
    fn where_the_plan_is_unmapped_the_tuned_greedy_rule_decides() {
        let s = dip();
        let mut p = testutil::params();
        p.l3_filter_k = 0;
        p.tuned_margin_db = 3.0;
        // Nothing mapped: the map never pretends; greedy sees cell 1 beat cell 0 by 20 dB at 4.
        let mut pol = MapPlanner::new(Arc::new(map_of(&s, 0..0)), &p);
        let mut ctx = testutil::context(&s, p.clone());
        on_plan(&mut ctx);
        pol.reset(&ctx).unwrap();
        assert_eq!(pol.coverage(), 0.0);
        let (hos, _) = testutil::drive(&mut pol, &s, 0);
        let mut greedy = Greedy::new(3.0);
        let (g, _) = testutil::drive(&mut greedy, &s, 0);
        assert_eq!(hos, g);
        assert_eq!(hos, vec![4, 7]);
    }

    #[test]
    fn a_map_of_another_cell_count_is_refused() {
        let s = dip();
        let p = testutil::params();
        let map = RadioMap::new(MapConfig::default(), 3, "net");
        let mut pol = MapPlanner::new(Arc::new(map), &p);
        let ctx = testutil::context(&s, p);
        assert!(matches!(
            pol.reset(&ctx),
            Err(PolicyError::BadContext { .. })
        ));
    }

    #[test]
    fn it_replans_when_the_live_reports_diverge_from_the_map() {
        // The map says cell 0 is fine everywhere; the flight finds it at -30 dB throughout. The
        // residual grows from the first report; at the first replan (step REPLAN_EVERY) the
        // map's error is part of the programme and the live report's gain, and it leaves.
        let n = 30;
        let mut p = testutil::params();
        p.l3_filter_k = 0;
        let flat = Series::from_rows(2, (0..n).map(|_| vec![5.0, 0.0]));
        let live = Series::from_rows(2, (0..n).map(|_| vec![-30.0, 0.0]));
        let mut pol = MapPlanner::new(Arc::new(map_of(&flat, 0..n)), &p);
        let mut ctx = testutil::context(&flat, p.clone());
        on_plan(&mut ctx);
        pol.reset(&ctx).unwrap();
        let (hos, _) = testutil::drive(&mut pol, &live, 0);
        assert_eq!(hos, vec![REPLAN_EVERY]);
        assert_eq!(pol.episode.as_ref().map(|e| e.solutions), Some(2));
        // On the map's own world it never replans.
        pol.reset(&ctx).unwrap();
        let (hos, _) = testutil::drive(&mut pol, &flat, 0);
        assert!(hos.is_empty());
        assert_eq!(pol.episode.as_ref().map(|e| e.solutions), Some(1));
    }
}
