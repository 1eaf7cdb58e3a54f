//! Greedy handover (paper, "Greedy Handover Scheme"): hand over to the strongest neighbour as
//! soon as its SINR exceeds the serving cell's by more than the margin `Psi`:
//! `gamma_i(t) > gamma_k(t) + Psi`.
//!
//! Optionally gated by event A2 (TS 38.331 §5.5.4.3, "serving becomes worse than threshold"):
//! with a gate `G` it hands over only while `gamma_k(t) < G`, as networks that configure A2 to
//! start the neighbour evaluation do. Under `3gpp-umi` on the training paths 0-7 a gate of -5 dB
//! with a 5 dB margin costs 307.4 against 314.2 for the best ungated margin (docs/results.md,
//! "Familiarity").

use super::{
    Decision, EpisodeContext, Measurement, Policy, PolicyError, PolicyKind, StepContext, best_other,
};
use crate::scenario::HandoverParams;

/// The greedy scheme.
#[derive(Debug, Clone)]
pub struct Greedy {
    margin_db: f64,
    kind: PolicyKind,
    gate_db: Option<f64>,
}

impl Greedy {
    /// Greedy with margin `margin_db` (paper: 3 dB).
    pub fn new(margin_db: f64) -> Self {
        Greedy {
            margin_db,
            kind: PolicyKind::Greedy,
            gate_db: None,
        }
    }

    /// The same rule at the margin tuned on the training paths, named `greedy-tuned`.
    pub fn tuned(margin_db: f64) -> Self {
        Greedy {
            margin_db,
            kind: PolicyKind::GreedyTuned,
            gate_db: None,
        }
    }

    /// The same rule gated by event A2 at `gate_db` (`None`: ungated).
    pub fn gated(self, gate_db: Option<f64>) -> Self {
        Greedy { gate_db, ..self }
    }

    /// `greedy` as the scenario configures it: `margin_db`, and the A2 gate if set.
    pub fn from_params(p: &HandoverParams) -> Self {
        Greedy::new(p.margin_db).gated(p.greedy_a2_threshold_db)
    }

    /// `greedy-tuned` as the scenario configures it: `tuned_margin_db`, and the A2 gate if
    /// set (also map-planner's rule where its map knows nothing).
    pub fn tuned_from_params(p: &HandoverParams) -> Self {
        Greedy::tuned(p.tuned_margin_db).gated(p.greedy_a2_threshold_db)
    }
}

impl Policy for Greedy {
    fn name(&self) -> &'static str {
        self.kind.as_str()
    }
    fn reset(&mut self, _ctx: &EpisodeContext) -> Result<(), PolicyError> {
        Ok(())
    }
    fn decide(&mut self, m: &Measurement<'_>, _ctx: &StepContext) -> Decision {
        if self.gate_db.is_some_and(|g| m.sinr_db[m.serving] >= g) {
            return Decision::Stay;
        }
        match best_other(m.sinr_db, m.serving) {
            Some(k) if m.sinr_db[k] > m.sinr_db[m.serving] + self.margin_db => {
                Decision::HandoverTo(k)
            }
            _ => Decision::Stay,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::policy::testutil::step;

    /// `g`'s decision on a report `r` served by cell 0.
    fn decide(g: &mut Greedy, r: &[f64]) -> Decision {
        let m = Measurement {
            step: 0,
            serving: 0,
            sinr_db: r,
        };
        g.decide(&m, &step(0))
    }

    #[test]
    fn greedy_switches_exactly_above_the_margin() {
        let mut g = Greedy::new(3.0);
        assert_eq!(
            decide(&mut g, &[0.0, 3.0, -5.0]),
            Decision::Stay,
            "exactly at the margin stays"
        );
        assert_eq!(
            decide(&mut g, &[0.0, 3.0001, -5.0]),
            Decision::HandoverTo(1)
        );
    }

    #[test]
    fn an_a2_gate_holds_the_serving_cell_while_it_is_above_the_gate() {
        let mut g = Greedy::new(3.0).gated(Some(-5.0));
        assert_eq!(
            decide(&mut g, &[-5.0, 10.0]),
            Decision::Stay,
            "at the gate: A2 not met"
        );
        assert_eq!(decide(&mut g, &[-5.1, 10.0]), Decision::HandoverTo(1));
        assert_eq!(
            decide(&mut g, &[-6.0, -3.5]),
            Decision::Stay,
            "the margin still applies"
        );
    }

    #[test]
    fn greedy_picks_the_strongest_neighbour() {
        let mut g = Greedy::new(3.0);
        assert_eq!(decide(&mut g, &[0.0, 4.0, 9.0]), Decision::HandoverTo(2));
    }
}
