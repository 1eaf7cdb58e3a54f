//! Minimum Outage Probability (paper, "MOP Scheme"): `k* = argmin_i P_out,i` over a prediction
//! horizon of `H` steps (paper: 5).
//!
//! The paper leaves the predictor open ("based on UAV trajectory and historical network
//! performance"). Ours uses only what a deployed xApp has and never the realised future: the
//! current L3-filtered report of each cell, moved along the filed plan by the channel model's
//! expected change, `mu_i(t+h) = r_i(t) + (pred_i(t+h) - pred_i(t))`, and
//! `P_out,i = (1/H) sum_(h=1..H) 1(mu_i(t+h) < gamma_th)`. It hands over only when some cell's
//! predicted outage is strictly lower than the serving cell's; among the best it takes the one
//! with the highest current report.

use std::sync::Arc;

use super::{Decision, EpisodeContext, Measurement, Policy, PolicyError, PolicyKind, StepContext};
use crate::series::Series;

/// The MOP scheme.
#[derive(Debug, Clone, Default)]
pub struct Mop {
    predicted: Option<Arc<Series>>,
    horizon: usize,
    threshold_db: f64,
    p_out: Vec<f64>,
}

impl Mop {
    /// A MOP scheme; horizon and threshold come from the episode context.
    pub fn new() -> Self {
        Self::default()
    }

    /// Predicted outage fraction of every cell over the horizon from step `t`.
    fn predict(&mut self, t: usize, r: &[f64]) {
        self.p_out.clear();
        self.p_out.resize(r.len(), 0.0);
        let Some(pred) = &self.predicted else { return };
        let last = pred.steps().saturating_sub(1);
        let now = pred.row(t.min(last));
        for h in 1..=self.horizon {
            let ahead = pred.row((t + h).min(last));
            for (k, p) in self.p_out.iter_mut().enumerate() {
                if r[k] + (ahead[k] - now[k]) < self.threshold_db {
                    *p += 1.0 / self.horizon as f64;
                }
            }
        }
    }
}

impl Policy for Mop {
    fn needs_prediction(&self) -> bool {
        true
    }
    fn name(&self) -> &'static str {
        PolicyKind::Mop.as_str()
    }
    fn reset(&mut self, ctx: &EpisodeContext) -> Result<(), PolicyError> {
        if ctx.predicted_sinr_db.n_cells() != ctx.n_cells {
            return Err(PolicyError::BadContext {
                policy: PolicyKind::Mop.as_str(),
                message: "prediction and cell count disagree".into(),
            });
        }
        self.predicted = Some(ctx.predicted_sinr_db.clone());
        self.horizon = ctx.params.mop_horizon_steps.max(1);
        self.threshold_db = ctx.params.sinr_threshold_db;
        Ok(())
    }
    fn decide(&mut self, m: &Measurement<'_>, _ctx: &StepContext) -> Decision {
        self.predict(m.step, m.sinr_db);
        let serving = self.p_out[m.serving];
        let mut best: Option<usize> = None;
        for k in 0..self.p_out.len() {
            if k == m.serving || self.p_out[k] >= serving {
                continue;
            }
            let better = match best {
                None => true,
                Some(b) => {
                    self.p_out[k] < self.p_out[b]
                        || (self.p_out[k] == self.p_out[b] && m.sinr_db[k] > m.sinr_db[b])
                }
            };
            if better {
                best = Some(k);
            }
        }
        best.map_or(Decision::Stay, Decision::HandoverTo)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::policy::testutil::{context, drive, params};

    #[test]
    fn mop_hands_over_before_a_predicted_outage_and_not_otherwise() {
        // Cell 0 is predicted to fall to -12 dB from step 20; cell 1 stays at -2 dB.
        let rows = (0..40).map(|t| {
            if t < 20 {
                vec![0.0, -2.0]
            } else {
                vec![-12.0, -2.0]
            }
        });
        let s = Series::from_rows(2, rows);
        let mut mop = Mop::new();
        mop.reset(&context(&s, params())).unwrap();
        let (hos, _) = drive(&mut mop, &s, 0);
        // Horizon 5: at step 15 the prediction for 20 is already below threshold.
        assert_eq!(hos, vec![15]);
    }
}
