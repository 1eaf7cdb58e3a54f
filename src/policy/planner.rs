//! Flight-plan planner: the [`super::dp`] programme over the whole filed plan on the channel
//! model's *predicted* SINR, minimising `alpha * outage + beta * handovers`. It needs nothing a
//! real xApp lacks (the plan from UTM and a propagation model), so it is deployable; it is
//! closed-loop in the serving cell (it re-reads the programme from wherever the UAV is served,
//! so a failed handover does not derail it), open-loop in the radio (it ignores reports).

use super::dp::CostToGo;
use super::{Decision, EpisodeContext, Measurement, Policy, PolicyError, PolicyKind, StepContext};

/// The planner.
#[derive(Debug, Clone, Default)]
pub struct Planner {
    plan: Option<CostToGo>,
}

impl Planner {
    /// A planner; it solves its programme at `reset`.
    pub fn new() -> Self {
        Self::default()
    }
}

impl Policy for Planner {
    fn needs_prediction(&self) -> bool {
        true
    }
    fn name(&self) -> &'static str {
        PolicyKind::Planner.as_str()
    }
    fn reset(&mut self, ctx: &EpisodeContext) -> Result<(), PolicyError> {
        let p = &ctx.params;
        self.plan = Some(CostToGo::solve(
            &ctx.predicted_sinr_db,
            p.sinr_threshold_db,
            p.alpha,
            p.beta,
        ));
        Ok(())
    }
    fn decide(&mut self, m: &Measurement<'_>, _ctx: &StepContext) -> Decision {
        self.plan.as_ref().map_or(Decision::Stay, |p| p.decide(m))
    }
}
