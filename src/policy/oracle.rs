//! Oracle: the [`super::dp`] programme on the episode's *realised* true SINR. Its cost is the
//! lowest any policy can reach on that realisation (with zero handover interruption): an
//! offline bound, not deployable, since it needs the future. The xApp refuses it.

use super::dp::CostToGo;
use super::{Decision, EpisodeContext, Measurement, Policy, PolicyError, PolicyKind, StepContext};

/// The oracle.
#[derive(Debug, Clone, Default)]
pub struct Oracle {
    plan: Option<CostToGo>,
}

impl Oracle {
    /// An oracle; it solves its programme at `reset` from the realised SINR.
    pub fn new() -> Self {
        Self::default()
    }
}

impl Policy for Oracle {
    fn needs_prediction(&self) -> bool {
        true
    }
    fn name(&self) -> &'static str {
        PolicyKind::Oracle.as_str()
    }
    fn needs_future(&self) -> bool {
        true
    }
    fn reset(&mut self, ctx: &EpisodeContext) -> Result<(), PolicyError> {
        let real = ctx
            .realised_sinr_db
            .as_ref()
            .ok_or(PolicyError::NeedsFuture(PolicyKind::Oracle.as_str()))?;
        let p = &ctx.params;
        self.plan = Some(CostToGo::solve(real, p.sinr_threshold_db, p.alpha, p.beta));
        Ok(())
    }
    fn decide(&mut self, m: &Measurement<'_>, _ctx: &StepContext) -> Decision {
        self.plan.as_ref().map_or(Decision::Stay, |p| p.decide(m))
    }
}
