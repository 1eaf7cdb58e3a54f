//! `rem-planner`: the planner's dynamic programme on a radio map learned from reports.
//!
//! In a frozen world the city is learnable from what UEs report. The radio environment map
//! (REM) holds, per 10 m square and per cell, the mean of `reported SINR - model-expected SINR`
//! over the training flights' reports, exactly the data the agents learn from. The rem-planner
//! predicts `expected + offset` along the filed plan (expected alone where the map has no data)
//! and runs the [`super::dp`] programme on it. It needs no neural network, so the DDQN is worth
//! shipping only if it holds up against it.
//!
//! SINR per cell does not depend on which cell serves (every cell transmits at full load), so
//! one offset per (square, cell) suffices. Height is not binned: the plans cruise at 20-30 m.

use std::collections::HashMap;
use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::dp::CostToGo;
use super::{Decision, EpisodeContext, Measurement, Policy, PolicyError, PolicyKind, StepContext};
use crate::geometry::Position;
use crate::series::Series;

/// The radio map.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RadioMap {
    /// Square size, metres.
    pub bin_m: f64,
    /// Number of cells.
    pub n_cells: usize,
    /// Network hash of the scenario the map was built in.
    pub network_hash: String,
    /// Squares with data: `(ix, iy, reports, mean offset per cell)`.
    pub bins: Vec<(i32, i32, u32, Vec<f32>)>,
    #[serde(skip)]
    index: HashMap<(i32, i32), usize>,
}

/// Accumulates reports into a [`RadioMap`].
#[derive(Debug, Clone)]
pub struct RadioMapBuilder {
    bin_m: f64,
    n_cells: usize,
    sums: HashMap<(i32, i32), (u32, Vec<f64>)>,
}

impl RadioMapBuilder {
    /// An empty map of `bin_m` squares for `n_cells` cells.
    pub fn new(bin_m: f64, n_cells: usize) -> Self {
        RadioMapBuilder {
            bin_m,
            n_cells,
            sums: HashMap::new(),
        }
    }

    /// Adds one report (`reported` and `expected` SINR of every cell, dB) at `p`.
    pub fn add(&mut self, p: &Position, reported: &[f64], expected: &[f64]) {
        let key = (
            (p.x / self.bin_m).floor() as i32,
            (p.y / self.bin_m).floor() as i32,
        );
        let e = self
            .sums
            .entry(key)
            .or_insert_with(|| (0, vec![0.0; self.n_cells]));
        e.0 += 1;
        for (s, (r, x)) in e.1.iter_mut().zip(reported.iter().zip(expected)) {
            *s += r - x;
        }
    }

    /// Adds every report of one flight.
    pub fn add_flight(&mut self, positions: &[Position], reported: &Series, expected: &Series) {
        for (t, p) in positions.iter().enumerate() {
            self.add(p, reported.row(t), expected.row(t));
        }
    }

    /// The map, squares in a stable order.
    pub fn finish(self, network_hash: String) -> RadioMap {
        let mut bins: Vec<(i32, i32, u32, Vec<f32>)> = self
            .sums
            .into_iter()
            .map(|((x, y), (n, s))| (x, y, n, s.iter().map(|v| (v / n as f64) as f32).collect()))
            .collect();
        bins.sort_by_key(|b| (b.0, b.1));
        RadioMap::from_parts(self.bin_m, self.n_cells, network_hash, bins)
    }
}

impl RadioMap {
    /// A map from its parts (builds the lookup index).
    pub fn from_parts(
        bin_m: f64,
        n_cells: usize,
        network_hash: String,
        bins: Vec<(i32, i32, u32, Vec<f32>)>,
    ) -> Self {
        let index = bins
            .iter()
            .enumerate()
            .map(|(i, b)| ((b.0, b.1), i))
            .collect();
        RadioMap {
            bin_m,
            n_cells,
            network_hash,
            bins,
            index,
        }
    }

    /// Parses a map from JSON, rebuilding the index.
    pub fn from_json(text: &str) -> Result<Self, serde_json::Error> {
        let m: RadioMap = serde_json::from_str(text)?;
        Ok(RadioMap::from_parts(
            m.bin_m,
            m.n_cells,
            m.network_hash,
            m.bins,
        ))
    }

    /// The offsets at `p`, if the map has data there.
    pub fn offsets(&self, p: &Position) -> Option<&[f32]> {
        let key = (
            (p.x / self.bin_m).floor() as i32,
            (p.y / self.bin_m).floor() as i32,
        );
        self.index.get(&key).map(|&i| self.bins[i].3.as_slice())
    }

    /// The map's prediction along a plan: `expected + offset` where known.
    pub fn predict(&self, plan: &[Position], expected: &Series) -> (Series, usize) {
        let mut out = expected.clone();
        let mut covered = 0;
        for (t, p) in plan.iter().enumerate() {
            if let Some(off) = self.offsets(p) {
                covered += 1;
                for (v, o) in out.row_mut(t).iter_mut().zip(off) {
                    *v += *o as f64;
                }
            }
        }
        (out, covered)
    }
}

/// The rem-planner.
#[derive(Debug, Clone)]
pub struct RemPlanner {
    map: Arc<RadioMap>,
    plan: Option<CostToGo>,
}

impl RemPlanner {
    /// A rem-planner over `map`.
    pub fn new(map: Arc<RadioMap>) -> Self {
        RemPlanner { map, plan: None }
    }
}

impl Policy for RemPlanner {
    fn needs_prediction(&self) -> bool {
        true
    }
    fn name(&self) -> &'static str {
        PolicyKind::RemPlanner.as_str()
    }
    fn reset(&mut self, ctx: &EpisodeContext) -> Result<(), PolicyError> {
        if self.map.n_cells != ctx.n_cells {
            return Err(PolicyError::BadContext {
                policy: PolicyKind::RemPlanner.as_str(),
                message: format!(
                    "radio map has {} cells, scenario {}",
                    self.map.n_cells, ctx.n_cells
                ),
            });
        }
        let (pred, _) = self.map.predict(&ctx.plan, &ctx.predicted_sinr_db);
        let p = &ctx.params;
        self.plan = Some(CostToGo::solve(&pred, p.sinr_threshold_db, p.alpha, p.beta));
        Ok(())
    }
    fn decide(&mut self, m: &Measurement<'_>, _ctx: &StepContext) -> Decision {
        self.plan.as_ref().map_or(Decision::Stay, |p| p.decide(m))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn map_learns_the_mean_offset_per_square_and_predicts_with_it() {
        let mut b = RadioMapBuilder::new(10.0, 2);
        let p = Position::new(15.0, 25.0, 25.0);
        b.add(&p, &[1.0, -4.0], &[0.0, 0.0]);
        b.add(&Position::new(19.0, 21.0, 25.0), &[3.0, -2.0], &[0.0, 0.0]);
        let map = b.finish("h".into());
        assert_eq!(map.offsets(&p), Some(&[2.0f32, -3.0][..]));
        assert_eq!(map.offsets(&Position::new(35.0, 25.0, 25.0)), None);
        let back = RadioMap::from_json(&serde_json::to_string(&map).unwrap()).unwrap();
        assert_eq!(back.offsets(&p), map.offsets(&p));
        let expected = Series::from_rows(2, vec![vec![0.0, 0.0], vec![5.0, 5.0]]);
        let (pred, covered) = map.predict(&[p, Position::new(500.0, 500.0, 25.0)], &expected);
        assert_eq!(covered, 1);
        assert_eq!(pred.row(0), &[2.0, -3.0]);
        assert_eq!(pred.row(1), &[5.0, 5.0]);
    }
}
