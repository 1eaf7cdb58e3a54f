//! The agents' observation and action mapping: the one place they are computed, for training,
//! evaluation and the xApp alike.
//!
//! The paper's State equation, `S_t = {p_t, p_(t+1), gamma_t, BS_t, BS_serving}`: 13 floats,
//!
//! | index | feature | normalisation |
//! |---|---|---|
//! | 0-2 | position now `x, y, z` | `2x/W - 1`, `2y/H - 1`, `z / z_max` |
//! | 3-5 | planned position at the next step | same |
//! | 6-8 | SINR report of the three candidates | `(clamp(sinr, -40, 40) - offset) / scale` |
//! | 9-11 | the candidates' cell indices | `index / (cells - 1)` |
//! | 12 | the serving cell's index | `index / (cells - 1)` |
//!
//! Candidates: the serving cell first, then the two strongest other cells (ties: lowest index).
//! Actions: 0 stay, 1 hand over to the strongest other cell, 2 to the second strongest.
//! The constants travel in the ONNX model's metadata ([`Normalisation::to_metadata`]).
//!
//! An optional variant, [`Layout::Predicted`] (not the paper's; the issue invites observation
//! variants "such as predicted SINR along the flight plan"), appends six features read from
//! the channel model's *expected* SINR along the filed plan (what MOP and the planner know, no
//! knowledge of the city's shadowing nor of the flight's noise):
//!
//! | index | feature | normalisation |
//! |---|---|---|
//! | 13-15 | predicted good run of each candidate: the steps from `t + 1` on, up to the horizon `H`, before its expected SINR first falls below the outage threshold (steps past the plan's end count as good) | `run / H` |
//! | 16-18 | expected SINR of each candidate at `t + 1` | as the reports |
//!
//! The runs are what makes the flight-plan planner optimal when the model is exact (the
//! `paper` preset): covering the plan with cells that stay above the threshold, the fewest
//! handovers come from switching, when the serving cell is about to fail, to the cell that
//! lasts longest.
//!
//! [`Layout::Map`] (`map-ddqn`) reads the radio map through the map-planner's
//! [`Advice`](super::map_planner::Advice), and nothing that only memorises a world (no
//! position, no cell index): 18 features, 6 per candidate `j`. Where the next step is mapped the
//! candidates are serving and the two others the programme likes best
//! ([`candidates_by_advice`]); elsewhere serving and the two strongest reports, as above:
//!
//! | index | feature | normalisation |
//! |---|---|---|
//! | 0-2 | SINR report (L3-filtered) | as the reports |
//! | 3-5 | the report de-filtered (the measurement) | as the reports |
//! | 6-8 | the map's mean at `t + 1` (0 where unmapped) | as the reports |
//! | 9-11 | the map's lowest mean over the next 10 steps | as the reports |
//! | 12-14 | the map's confidence: reports behind the mean | `min(n, 10) / 10`, 0 unmapped |
//! | 15-17 | the programme's advice: cost-to-go of moving to the candidate minus staying | `clamp(., -10, 10) / 10` |

use serde::{Deserialize, Serialize};

use super::map_planner::Advice;
use super::{CellId, Decision, Measurement, StepContext};
use crate::scenario::Scenario;

/// Width of the paper's observation ([`Layout::Paper`]).
pub const OBS_DIM: usize = 13;
/// Width of the widest layout ([`Layout::Predicted`]).
pub const MAX_OBS_DIM: usize = 19;
/// Number of actions.
pub const N_ACTIONS: usize = 3;
/// Version of the paper's layout; stored in every exported model and checked at load.
pub const LAYOUT_VERSION: &str = "uav-handover.observation.v1";
/// Width of [`Layout::Map`].
pub const MAP_OBS_DIM: usize = 18;
/// Version of the map layout.
pub const MAP_LAYOUT_VERSION: &str = "uav-handover.observation.map.v2";
/// Version of the predicted layout.
pub const PREDICTED_LAYOUT_VERSION: &str = "uav-handover.observation.predicted.v1";
/// Default look-ahead horizon of [`Layout::Predicted`], steps (30 s at 100 ms).
pub const DEFAULT_HORIZON_STEPS: usize = 300;
/// Longest look-ahead horizon, steps (runs are stored as `u16`).
pub const MAX_HORIZON_STEPS: usize = 60_000;

/// Which observation a model reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Layout {
    /// The paper's State equation (13 features).
    #[default]
    Paper,
    /// The paper's state plus the predicted good runs and next-step SINR of the candidates
    /// along the flight plan (19 features).
    Predicted,
    /// The candidates' reports and what the radio map says about them (18 features, no
    /// position or cell identity): `map-ddqn`.
    Map,
}

impl Layout {
    /// Number of features.
    pub fn dim(self) -> usize {
        match self {
            Layout::Paper => OBS_DIM,
            Layout::Predicted => MAX_OBS_DIM,
            Layout::Map => MAP_OBS_DIM,
        }
    }
    /// The version string stored in a model's metadata.
    pub fn version(self) -> &'static str {
        match self {
            Layout::Paper => LAYOUT_VERSION,
            Layout::Predicted => PREDICTED_LAYOUT_VERSION,
            Layout::Map => MAP_LAYOUT_VERSION,
        }
    }
    /// Whether the layout reads the prediction along the plan ([`Lookahead`]).
    pub fn needs_prediction(self) -> bool {
        self == Layout::Predicted
    }
}

impl std::str::FromStr for Layout {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "paper" => Ok(Layout::Paper),
            "predicted" => Ok(Layout::Predicted),
            "map" => Ok(Layout::Map),
            _ => Err(format!(
                "unknown observation `{s}`: expected paper, predicted or map"
            )),
        }
    }
}

/// Normalisation constants of the observation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Normalisation {
    /// Area width, metres.
    pub width_m: f64,
    /// Area height, metres.
    pub height_m: f64,
    /// Altitude scale, metres.
    pub z_scale_m: f64,
    /// SINR offset, dB.
    pub sinr_offset_db: f64,
    /// SINR scale, dB.
    pub sinr_scale_db: f64,
    /// Number of cells.
    pub n_cells: usize,
    /// Which layout.
    pub layout: Layout,
    /// Look-ahead horizon of [`Layout::Predicted`], steps.
    pub horizon_steps: usize,
    /// Outage threshold the predicted runs are judged against, dB (the paper layout does not
    /// store it: read back from its metadata, it is NaN).
    pub threshold_db: f64,
}

impl Normalisation {
    /// The constants for a scenario: the area, the maximum altitude, SINR centred on 0 dB and
    /// scaled by 20 dB; for [`Layout::Predicted`], the scenario's outage threshold and a 30 s
    /// horizon.
    pub fn for_scenario(s: &Scenario, layout: Layout) -> Self {
        Normalisation {
            width_m: s.area.width_m,
            height_m: s.area.height_m,
            z_scale_m: s.uav.max_altitude_m,
            sinr_offset_db: 0.0,
            sinr_scale_db: 20.0,
            n_cells: s.cells.len(),
            layout,
            horizon_steps: DEFAULT_HORIZON_STEPS,
            threshold_db: s.handover.sinr_threshold_db,
        }
    }

    /// Number of features.
    pub fn dim(&self) -> usize {
        self.layout.dim()
    }

    /// As `(key, value)` pairs for ONNX `metadata_props` (the paper's layout writes exactly the
    /// keys it always has).
    pub fn to_metadata(&self) -> Vec<(String, String)> {
        let mut md = vec![
            ("obs.layout".into(), self.layout.version().into()),
            ("obs.width_m".into(), self.width_m.to_string()),
            ("obs.height_m".into(), self.height_m.to_string()),
            ("obs.z_scale_m".into(), self.z_scale_m.to_string()),
            ("obs.sinr_offset_db".into(), self.sinr_offset_db.to_string()),
            ("obs.sinr_scale_db".into(), self.sinr_scale_db.to_string()),
            ("obs.n_cells".into(), self.n_cells.to_string()),
        ];
        if self.layout == Layout::Predicted {
            md.push(("obs.horizon_steps".into(), self.horizon_steps.to_string()));
        }
        if self.layout != Layout::Paper {
            md.push(("obs.threshold_db".into(), self.threshold_db.to_string()));
        }
        md
    }

    /// Reads the constants back from metadata, naming the missing or bad key.
    pub fn from_metadata(get: impl Fn(&str) -> Option<String>) -> Result<Self, String> {
        let version = get("obs.layout").ok_or("missing metadata key obs.layout")?;
        let layout = [Layout::Paper, Layout::Predicted, Layout::Map]
            .into_iter()
            .find(|l| l.version() == version)
            .ok_or_else(|| {
                format!(
                    "observation layout `{version}` is none of `{LAYOUT_VERSION}`, \
                     `{PREDICTED_LAYOUT_VERSION}`, `{MAP_LAYOUT_VERSION}`"
                )
            })?;
        let num = |k: &str| -> Result<f64, String> {
            get(k)
                .ok_or_else(|| format!("missing metadata key {k}"))?
                .parse::<f64>()
                .map_err(|e| format!("metadata key {k}: {e}"))
        };
        let (horizon_steps, threshold_db) = match layout {
            Layout::Paper => (DEFAULT_HORIZON_STEPS, f64::NAN),
            Layout::Predicted => {
                let h = num("obs.horizon_steps")?;
                if !(1.0..=MAX_HORIZON_STEPS as f64).contains(&h) {
                    return Err(format!(
                        "metadata key obs.horizon_steps: {h} is not 1..{MAX_HORIZON_STEPS}"
                    ));
                }
                (h as usize, num("obs.threshold_db")?)
            }
            Layout::Map => (DEFAULT_HORIZON_STEPS, num("obs.threshold_db")?),
        };
        Ok(Normalisation {
            width_m: num("obs.width_m")?,
            height_m: num("obs.height_m")?,
            z_scale_m: num("obs.z_scale_m")?,
            sinr_offset_db: num("obs.sinr_offset_db")?,
            sinr_scale_db: num("obs.sinr_scale_db")?,
            n_cells: num("obs.n_cells")? as usize,
            layout,
            horizon_steps,
            threshold_db,
        })
    }
}

/// What [`Layout::Predicted`] reads about a flight's future: the channel model's expected SINR
/// along the plan and, per step and cell, its good run (computed once per plan, backwards:
/// `O(steps x cells)`), so an observation costs the same as the paper's.
#[derive(Debug, Clone)]
pub struct Lookahead {
    predicted: std::sync::Arc<crate::series::Series>,
    /// `run[t * cells + k]`: steps from `t` on whose expected SINR of `k` is at or above the
    /// threshold, capped at the horizon + 1.
    run: Vec<u16>,
    cells: usize,
}

impl Lookahead {
    /// The look-ahead of `predicted` (steps x cells, dB) under `n`'s threshold and horizon.
    pub fn new(predicted: std::sync::Arc<crate::series::Series>, n: &Normalisation) -> Self {
        let (steps, cells) = (predicted.steps(), predicted.n_cells());
        let cap = n.horizon_steps.clamp(1, MAX_HORIZON_STEPS) as u16 + 1;
        let mut run = vec![0u16; steps * cells];
        for t in (0..steps).rev() {
            for k in 0..cells {
                // Past the plan's end the flight is over: count it as good.
                let after = if t + 1 < steps {
                    run[(t + 1) * cells + k]
                } else {
                    cap
                };
                run[t * cells + k] = if predicted.at(t, k) >= n.threshold_db {
                    (after + 1).min(cap)
                } else {
                    0
                };
            }
        }
        Lookahead {
            predicted,
            run,
            cells,
        }
    }

    /// The look-ahead `n`'s layout reads, if it reads one (only [`Layout::Predicted`]), over a
    /// non-empty prediction.
    pub fn when_needed(
        predicted: &std::sync::Arc<crate::series::Series>,
        n: &Normalisation,
    ) -> Option<Self> {
        (n.layout.needs_prediction() && predicted.steps() > 0)
            .then(|| Lookahead::new(predicted.clone(), n))
    }

    /// Steps of the plan.
    pub fn steps(&self) -> usize {
        self.predicted.steps()
    }

    /// The good run of cell `k` from step `t` on (steps past the plan's end are good).
    fn run_from(&self, t: usize, k: CellId, cap: u32) -> u32 {
        if t >= self.steps() || k >= self.cells {
            return cap;
        }
        u32::from(self.run[t * self.cells + k])
    }
}

/// One observation and the cells its actions refer to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Observation {
    /// The normalised features; only the first [`Layout::dim`] are used (the rest are 0).
    pub features: [f32; MAX_OBS_DIM],
    /// How many features the layout has.
    pub dim: usize,
    /// Serving cell first, then the two other candidates ([`candidates`], or
    /// [`candidates_by_advice`] where the map layout is mapped).
    pub candidates: [CellId; 3],
}

impl Observation {
    /// The features the network reads.
    pub fn state(&self) -> &[f32] {
        &self.features[..self.dim]
    }
}

/// The candidates of [`Layout::Map`] where the next step is mapped: serving first, then the two
/// others the programme likes best (lowest `relative`, the stronger report on ties). Ranking by
/// report instead would hide the programme's choice whenever its best cell is weak now but
/// lasts: restricted to the report's candidates, the map-planner costs 138.1 instead of 131.4
/// on the training paths 0-7 (K = 1, 30 episodes, world 1).
pub fn candidates_by_advice(relative: &[f64], sinr_db: &[f64], serving: CellId) -> [CellId; 3] {
    serving_and_best_two(relative.len(), serving, |a, b| {
        relative[a] < relative[b] || (relative[a] == relative[b] && sinr_db[a] > sinr_db[b])
    })
}

/// Serving first, then the two other cells of `0..n` ranked first by `better(a, b)` ("a before
/// b"; the earlier cell on ties); with one other cell it is repeated, with none serving is.
fn serving_and_best_two(
    n: usize,
    serving: CellId,
    better: impl Fn(CellId, CellId) -> bool,
) -> [CellId; 3] {
    let (mut first, mut second): (Option<CellId>, Option<CellId>) = (None, None);
    for k in (0..n).filter(|&k| k != serving) {
        if first.is_none_or(|f| better(k, f)) {
            second = first;
            first = Some(k);
        } else if second.is_none_or(|s| better(k, s)) {
            second = Some(k);
        }
    }
    let first = first.unwrap_or(serving);
    [serving, first, second.unwrap_or(first)]
}

/// The candidates of a report: serving first, then the two strongest others.
pub fn candidates(sinr_db: &[f64], serving: CellId) -> [CellId; 3] {
    serving_and_best_two(sinr_db.len(), serving, |a, b| sinr_db[a] > sinr_db[b])
}

/// Computes the observation of report `m` at `ctx`. `ahead` is read only by
/// [`Layout::Predicted`], at the plan step `ctx.step`; without one (no plan) its features take
/// the neutral values "no outage predicted" and "the next SINR equals the report".
pub fn observe(
    m: &Measurement<'_>,
    ctx: &StepContext,
    n: &Normalisation,
    ahead: Option<&Lookahead>,
    advice: Option<&Advice>,
) -> Observation {
    let c = match advice {
        Some(a) if n.layout == Layout::Map && a.mapped && a.relative.len() == m.sinr_db.len() => {
            candidates_by_advice(&a.relative, m.sinr_db, m.serving)
        }
        _ => candidates(m.sinr_db, m.serving),
    };
    let cell = |k: CellId| (k as f64 / (n.n_cells.max(2) - 1) as f64) as f32;
    let norm_sinr = |v: f64| ((v.clamp(-40.0, 40.0) - n.sinr_offset_db) / n.sinr_scale_db) as f32;
    let sinr = |k: CellId| norm_sinr(m.sinr_db[k]);
    let px = |v: f64, s: f64| (2.0 * v / s - 1.0) as f32;
    let (p, q) = (ctx.position, ctx.next_position);
    let mut features = [0.0f32; MAX_OBS_DIM];
    if n.layout == Layout::Map {
        for (j, &k) in c.iter().enumerate() {
            features[j] = sinr(k);
            features[3 + j] = sinr(k);
            if let Some(a) = advice.filter(|a| k < a.live.len()) {
                features[3 + j] = norm_sinr(a.live[k]);
                if a.mapped {
                    features[6 + j] = norm_sinr(a.next_mean[k]);
                    features[9 + j] = norm_sinr(a.min_ahead[k]);
                    features[12 + j] = a.count[k].min(10) as f32 / 10.0;
                    features[15 + j] = (a.relative[k].clamp(-10.0, 10.0) / 10.0) as f32;
                }
            }
        }
        return Observation {
            features,
            dim: n.dim(),
            candidates: c,
        };
    }
    let paper = [
        px(p.x, n.width_m),
        px(p.y, n.height_m),
        (p.z / n.z_scale_m) as f32,
        px(q.x, n.width_m),
        px(q.y, n.height_m),
        (q.z / n.z_scale_m) as f32,
        sinr(c[0]),
        sinr(c[1]),
        sinr(c[2]),
        cell(c[0]),
        cell(c[1]),
        cell(c[2]),
        cell(m.serving),
    ];
    features[..OBS_DIM].copy_from_slice(&paper);
    if n.layout == Layout::Predicted {
        let h = n.horizon_steps.clamp(1, MAX_HORIZON_STEPS) as u32;
        for (j, &k) in c.iter().enumerate() {
            let (run, next) = match ahead {
                Some(a) => {
                    let next_step = (ctx.step + 1).min(a.steps().saturating_sub(1));
                    let next = if a.steps() > 0 && k < a.cells {
                        norm_sinr(a.predicted.at(next_step, k))
                    } else {
                        sinr(k)
                    };
                    (a.run_from(ctx.step + 1, k, h + 1).min(h), next)
                }
                None => (h, sinr(k)),
            };
            features[OBS_DIM + j] = run as f32 / h as f32;
            features[OBS_DIM + 3 + j] = next;
        }
    }
    Observation {
        features,
        dim: n.dim(),
        candidates: c,
    }
}

/// The decision an action stands for (an action naming the serving cell, possible only with
/// fewer than three cells, is a stay).
pub fn decision(action: usize, obs: &Observation) -> Decision {
    match action {
        1 | 2 if obs.candidates[action] != obs.candidates[0] => {
            Decision::HandoverTo(obs.candidates[action])
        }
        _ => Decision::Stay,
    }
}

/// The index of the largest value (ties: the lowest index), for greedy action selection.
pub fn argmax(q: &[f32]) -> usize {
    let mut best = 0;
    for (i, &v) in q.iter().enumerate() {
        if v > q[best] {
            best = i;
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use super::*;
    use crate::geometry::Position;
    use crate::series::Series;

    #[test]
    fn candidates_are_serving_then_the_two_strongest_others() {
        assert_eq!(candidates(&[0.0, 5.0, -3.0, 7.0, 1.0], 2), [2, 3, 1]);
        assert_eq!(candidates(&[0.0, 5.0], 0), [0, 1, 1]);
    }

    #[test]
    fn the_map_layout_reads_neither_position_nor_cell_identity() {
        let s = Scenario::default_scenario();
        let n = Normalisation::for_scenario(&s, Layout::Map);
        let advice = |perm: &[usize]| Advice {
            mapped: true,
            live: perm
                .iter()
                .map(|&k| [1.0, 6.0, -2.0, 8.0, 0.5][k])
                .collect(),
            next_mean: perm
                .iter()
                .map(|&k| [0.0, 5.0, -4.0, 9.0, 1.0][k])
                .collect(),
            min_ahead: perm
                .iter()
                .map(|&k| [-1.0, 2.0, -9.0, 7.0, 0.0][k])
                .collect(),
            count: perm.iter().map(|&k| [1, 2, 3, 40, 5][k]).collect(),
            row: vec![0.0; 5],
            relative: perm
                .iter()
                .map(|&k| [0.0, -1.5, 3.0, -20.0, 2.0][k])
                .collect(),
        };
        let sinr = [0.0, 5.0, -3.0, 7.0, 1.0];
        let m = Measurement {
            step: 3,
            serving: 2,
            sinr_db: &sinr,
        };
        let a = observe(
            &m,
            &crate::policy::testutil::step(3),
            &n,
            None,
            Some(&advice(&[0, 1, 2, 3, 4])),
        );
        // The same radio picture with the cells renumbered, somewhere else.
        let perm = [4, 3, 2, 1, 0];
        let sinr2: Vec<f64> = perm.iter().map(|&k| sinr[k]).collect();
        let m2 = Measurement {
            step: 900,
            serving: 2,
            sinr_db: &sinr2,
        };
        let far = StepContext {
            step: 900,
            position: crate::geometry::Position::new(1900.0, 30.0, 28.0),
            next_position: crate::geometry::Position::new(1901.0, 30.0, 28.0),
        };
        let b = observe(&m2, &far, &n, None, Some(&advice(&perm)));
        assert_eq!(a.state().len(), MAP_OBS_DIM);
        assert_eq!(a.state(), b.state());
        assert_eq!(a.candidates, [2, 3, 1]);
        // Confidence and advice as documented: 40 reports cap at 1, -20 clamps to -1.
        assert_eq!(a.state()[12 + 1], 1.0);
        assert_eq!(a.state()[15 + 1], -1.0);
        // Unmapped: the map's features are 0, the reports stay.
        let mut unmapped = advice(&[0, 1, 2, 3, 4]);
        unmapped.mapped = false;
        let u = observe(
            &m,
            &crate::policy::testutil::step(3),
            &n,
            None,
            Some(&unmapped),
        );
        assert!(u.state()[6..].iter().all(|&v| v == 0.0));
        assert_eq!(u.state()[..6], a.state()[..6]);
    }

    #[test]
    fn where_mapped_the_candidates_are_the_cells_the_programme_likes_best() {
        let s = Scenario::default_scenario();
        let n = Normalisation::for_scenario(&s, Layout::Map);
        // Cell 4 is the weakest report but the programme's choice; cell 1 the strongest.
        let sinr = [0.0, 9.0, -3.0, 7.0, -6.0];
        let m = Measurement {
            step: 3,
            serving: 2,
            sinr_db: &sinr,
        };
        let mut a = Advice {
            mapped: true,
            live: sinr.to_vec(),
            next_mean: sinr.to_vec(),
            min_ahead: sinr.to_vec(),
            count: vec![3; 5],
            row: vec![0.0; 5],
            relative: vec![1.0, 0.5, 0.0, 0.5, -4.0],
        };
        let step = crate::policy::testutil::step(3);
        let o = observe(&m, &step, &n, None, Some(&a));
        // 4 first; 1 and 3 tie on advice, the stronger report (1) wins.
        assert_eq!(o.candidates, [2, 4, 1]);
        assert_eq!(decision(1, &o), Decision::HandoverTo(4));
        // Unmapped, the report ranks them as the paper's layout does.
        a.mapped = false;
        assert_eq!(observe(&m, &step, &n, None, Some(&a)).candidates, [2, 1, 3]);
    }

    #[test]
    fn observation_is_normalised_as_documented() {
        let s = Scenario::default_scenario();
        let n = Normalisation::for_scenario(&s, Layout::Paper);
        let sinr = [0.0, 5.0, -3.0, 7.0, 1.0];
        let m = Measurement {
            step: 0,
            serving: 2,
            sinr_db: &sinr,
        };
        let ctx = StepContext {
            step: 0,
            position: Position::new(1000.0, 500.0, 15.0),
            next_position: Position::new(1001.0, 500.0, 15.0),
        };
        let o = observe(&m, &ctx, &n, None, None);
        assert_eq!(o.state().len(), OBS_DIM);
        assert_eq!(o.features[0], 0.0);
        assert_eq!(o.features[1], -0.5);
        assert_eq!(o.features[2], 0.5);
        assert_eq!(&o.features[6..9], &[-0.15, 0.35, 0.25]);
        assert_eq!(&o.features[9..13], &[0.5, 0.75, 0.25, 0.5]);
        assert_eq!(decision(0, &o), Decision::Stay);
        assert_eq!(decision(1, &o), Decision::HandoverTo(3));
        assert_eq!(decision(2, &o), Decision::HandoverTo(1));
    }

    #[test]
    fn predicted_runs_count_good_steps_ahead_up_to_the_horizon_and_past_the_plan_end() {
        let s = Scenario::default_scenario();
        let mut n = Normalisation::for_scenario(&s, Layout::Predicted);
        n.threshold_db = 0.0;
        n.horizon_steps = 4;
        // Cell 0 fails at step 3; cell 1 is good throughout; cell 2 fails at 1 and recovers.
        let pred = Series::from_rows(
            3,
            vec![
                vec![5.0, 1.0, 2.0],
                vec![5.0, 1.0, -1.0],
                vec![5.0, 1.0, 3.0],
                vec![-5.0, 1.0, 3.0],
                vec![5.0, 1.0, 3.0],
                vec![5.0, 1.0, 3.0],
            ],
        );
        let ahead = Lookahead::new(Arc::new(pred), &n);
        let sinr = [4.0, 2.0, 0.0];
        let obs_at = |t: usize| {
            let m = Measurement {
                step: t,
                serving: 0,
                sinr_db: &sinr,
            };
            let ctx = StepContext {
                step: t,
                position: Position::new(0.0, 0.0, 15.0),
                next_position: Position::new(1.0, 0.0, 15.0),
            };
            observe(&m, &ctx, &n, Some(&ahead), None)
        };
        let o = obs_at(0);
        assert_eq!(o.state().len(), MAX_OBS_DIM);
        assert_eq!(o.candidates, [0, 1, 2]);
        // From step 1: cell 0 good at 1, 2 then fails (2 of 4); cell 1 good for the whole
        // horizon; cell 2 fails at once.
        assert_eq!(&o.features[13..16], &[0.5, 1.0, 0.0]);
        assert_eq!(&o.features[16..19], &[0.25, 0.05, -0.05]);
        // From step 4 on only two plan steps remain; past the end counts as good.
        let o = obs_at(3);
        assert_eq!(&o.features[13..16], &[1.0, 1.0, 1.0]);
        // Without a plan: neutral values.
        let m = Measurement {
            step: 0,
            serving: 0,
            sinr_db: &sinr,
        };
        let o = observe(&m, &crate::policy::testutil::step(0), &n, None, None);
        assert_eq!(&o.features[13..19], &[1.0, 1.0, 1.0, 0.2, 0.1, 0.0]);
    }

    #[test]
    fn metadata_round_trips_and_rejects_another_layout() {
        let n = Normalisation::for_scenario(&Scenario::default_scenario(), Layout::Paper);
        let md = n.to_metadata();
        assert!(md.iter().all(|(k, _)| k != "obs.horizon_steps"));
        let get = |k: &str| md.iter().find(|(a, _)| a == k).map(|(_, v)| v.clone());
        let back = Normalisation::from_metadata(get).unwrap();
        assert_eq!((back.layout, back.width_m), (Layout::Paper, n.width_m));
        let p = Normalisation::for_scenario(&Scenario::default_scenario(), Layout::Predicted);
        let md = p.to_metadata();
        let get = |k: &str| md.iter().find(|(a, _)| a == k).map(|(_, v)| v.clone());
        assert_eq!(Normalisation::from_metadata(get).unwrap(), p);
        let bad = |k: &str| {
            if k == "obs.layout" {
                Some("v0".to_string())
            } else {
                get(k)
            }
        };
        assert!(Normalisation::from_metadata(bad).is_err());
    }
}
