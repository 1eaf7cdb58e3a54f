//! How rough the world is along a path, measured: how often each cell's LoS state flips, how
//! the flips cluster (the gaps between two flips of one cell), and how much each cell's SINR
//! moves from one step to the next. `uav-handover realism` prints them for the paths of a
//! world, beside what TR 38.901 §7.6.3 intends (docs/simulator.md, "Realism of the world").
//!
//! The LoS decorrelation distance (TR 38.901 Table 7.6.3.1-2: 50 m in UMi) is the distance over
//! which the LoS state's underlying Gaussian decorrelates, not the spacing of flips: a
//! threshold on a field with the exponential covariance (an AR(1) process when sampled every
//! `D` metres) is crossed with probability `arccos(exp(-D/d)) / pi` per sample near the
//! median, about 6 per 100 m at `D` = 1 m, `d` = 50 m, and more the finer it is sampled; the
//! crossings come in bursts at the sampling scale.

use serde::Serialize;

use super::channel::{PathWorld, sinr_db};
use crate::geometry::Position;

/// The tally over any number of paths.
#[derive(Debug, Clone, Default)]
pub struct RealismTally {
    metres: f64,
    cell_metres: f64,
    flips: u64,
    gaps_m: Vec<f64>,
    sq_step_db: f64,
    steps: u64,
    steps_with_flip: u64,
}

/// What the tally found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Realism {
    /// Path length measured, metres.
    pub metres: f64,
    /// LoS-state flips per cell per 100 m.
    pub flips_per_cell_per_100m: f64,
    /// Median distance between two consecutive flips of one cell, metres.
    pub median_gap_m: f64,
    /// Fraction of those gaps of at most 1 m.
    pub gaps_within_1m: f64,
    /// Fraction of at most 3 m.
    pub gaps_within_3m: f64,
    /// RMS change of a cell's (noiseless) SINR from one step to the next, dB.
    pub sinr_step_rms_db: f64,
    /// Fraction of steps where some cell's LoS state flips.
    pub steps_with_a_flip: f64,
}

impl RealismTally {
    /// Adds the world along one path (`positions` as sampled, `noise_dbm` the noise floor).
    pub fn add(&mut self, world: &PathWorld, positions: &[Position], noise_dbm: f64) {
        let n = world.rx_dbm.n_cells();
        let steps = world.rx_dbm.steps().min(positions.len());
        if steps < 2 || n == 0 {
            return;
        }
        let mut sinr = vec![vec![0.0; n]; steps];
        for (t, row) in sinr.iter_mut().enumerate() {
            sinr_db(world.rx_dbm.row(t), noise_dbm, row);
        }
        let mut along = vec![0.0; steps];
        for t in 1..steps {
            along[t] = along[t - 1] + nalgebra::distance(&positions[t], &positions[t - 1]);
        }
        self.metres += along[steps - 1];
        self.cell_metres += along[steps - 1] * n as f64;
        let mut last_flip: Vec<Option<f64>> = vec![None; n];
        for t in 1..steps {
            let mut any = false;
            for k in 0..n {
                self.sq_step_db += (sinr[t][k] - sinr[t - 1][k]).powi(2);
                if world.los[t * n + k] != world.los[(t - 1) * n + k] {
                    any = true;
                    self.flips += 1;
                    if let Some(prev) = last_flip[k] {
                        self.gaps_m.push(along[t] - prev);
                    }
                    last_flip[k] = Some(along[t]);
                }
            }
            self.steps += 1;
            self.steps_with_flip += any as u64;
        }
    }

    /// The figures.
    pub fn finish(&self) -> Realism {
        let mut gaps = self.gaps_m.clone();
        gaps.sort_by(f64::total_cmp);
        let frac = |lim: f64| {
            if gaps.is_empty() {
                0.0
            } else {
                gaps.iter().filter(|&&g| g <= lim + 1e-9).count() as f64 / gaps.len() as f64
            }
        };
        let n_cells_steps = if self.metres > 0.0 {
            self.cell_metres / self.metres
        } else {
            0.0
        };
        Realism {
            metres: self.metres,
            flips_per_cell_per_100m: if self.cell_metres > 0.0 {
                100.0 * self.flips as f64 / self.cell_metres
            } else {
                0.0
            },
            median_gap_m: gaps.get(gaps.len() / 2).copied().unwrap_or(f64::NAN),
            gaps_within_1m: frac(1.0),
            gaps_within_3m: frac(3.0),
            sinr_step_rms_db: (self.sq_step_db / (self.steps as f64 * n_cells_steps).max(1.0))
                .sqrt(),
            steps_with_a_flip: self.steps_with_flip as f64 / self.steps.max(1) as f64,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::radio::Channel;
    use crate::scenario::{Preset, Scenario};

    fn tally(los_min_wavelength_m: f64) -> Realism {
        let mut s = Scenario::default_scenario();
        s.radio.preset = Preset::ThreeGppUmi;
        s.radio.los_min_wavelength_m = los_min_wavelength_m;
        let ch = Channel::new(&s, 1);
        let mut t = RealismTally::default();
        for plan in crate::flight::generate(&s, 0).iter().take(4) {
            let pos = plan.sample(s.uav.step_s);
            t.add(&ch.world_along(&pos), &pos, ch.noise_dbm());
        }
        t.finish()
    }

    #[test]
    fn a_smooth_los_field_flips_less_often_and_in_fewer_bursts() {
        let rough = tally(0.0);
        let smooth = tally(10.0);
        assert!(rough.flips_per_cell_per_100m > 1.5, "{rough:?}");
        assert!(rough.median_gap_m <= 5.0, "{rough:?}");
        assert!(
            smooth.flips_per_cell_per_100m < 0.6 * rough.flips_per_cell_per_100m,
            "{smooth:?} vs {rough:?}"
        );
        assert!(smooth.median_gap_m > 2.0 * rough.median_gap_m);
        assert!(smooth.gaps_within_1m < rough.gaps_within_1m);
    }
}
