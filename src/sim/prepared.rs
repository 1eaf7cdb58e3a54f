//! A flight plan prepared in one world: sampled, with the world and the model's prediction
//! evaluated along it once, shared by every episode and policy that flies it.
//!
//! The plan (what UTM files, what a policy is reset with) and the flight (the positions flown)
//! are kept apart: a flight may stop early ([`PreparedPath::stopped_after`], the one place a
//! flight is truncated), while the xApp, and so the offline twin, still holds the whole plan.

use std::sync::Arc;

use crate::flight::FlightPlan;
use crate::geometry::Position;
use crate::policy::EpisodeContext;
use crate::radio::{Channel, PathWorld, Realisation};
use crate::scenario::HandoverParams;
use crate::series::Series;

/// One path in one world.
#[derive(Debug, Clone)]
pub struct PreparedPath {
    /// Path index.
    pub id: usize,
    /// The filed plan sampled at every step: what a policy is reset with.
    pub plan: Arc<[Position]>,
    /// The model's expected SINR along the whole plan (what the planner and MOP know), dB.
    pub predicted: Arc<Series>,
    /// The positions flown: the plan, or its first steps when the flight stops early.
    pub positions: Arc<[Position]>,
    /// The world along the positions flown.
    pub world: PathWorld,
}

impl PreparedPath {
    /// Samples `plan` at `step_s` and evaluates `channel`'s world along it.
    pub fn new(channel: &Channel, plan: &FlightPlan, step_s: f64) -> Self {
        let positions: Arc<[Position]> = plan.sample(step_s).into();
        let world = channel.world_along(&positions);
        let predicted = Arc::new(channel.expected_sinr(&world));
        PreparedPath {
            id: plan.id,
            plan: positions.clone(),
            predicted,
            positions,
            world,
        }
    }

    /// The same plan flown for at most `max_steps` steps (`None`: the whole plan). The plan and
    /// its prediction stay whole: the UAV filed all of it, and stops early. Realisations of the
    /// shortened flight are the first steps of the whole flight's (every random draw runs
    /// forward in time).
    pub fn stopped_after(&self, max_steps: Option<usize>) -> PreparedPath {
        let Some(m) = max_steps.filter(|&m| m < self.positions.len()) else {
            return self.clone();
        };
        PreparedPath {
            id: self.id,
            plan: self.plan.clone(),
            predicted: self.predicted.clone(),
            positions: self.positions[..m].into(),
            world: self.world.truncated(m),
        }
    }

    /// Steps flown.
    pub fn steps(&self) -> usize {
        self.positions.len()
    }

    /// Draws episode `episode` of this path for UAV `uav` under per-flight seed `seed`.
    pub fn realise(&self, channel: &Channel, seed: u64, episode: u64, uav: u64) -> Realisation {
        channel.realise(
            &self.world,
            &self.positions,
            [seed, self.id as u64, episode, uav],
        )
    }

    /// The episode context a policy gets on this path (with the realised truth only when
    /// `future` is given).
    pub fn context(
        &self,
        n_cells: usize,
        params: &HandoverParams,
        future: Option<Arc<Series>>,
    ) -> EpisodeContext {
        EpisodeContext {
            n_cells,
            params: params.clone(),
            plan: self.plan.clone(),
            predicted_sinr_db: self.predicted.clone(),
            realised_sinr_db: future,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::{Preset, Scenario};

    #[test]
    fn a_flight_stopped_early_keeps_the_whole_plan_and_the_first_steps_of_its_realisation() {
        let mut s = Scenario::default_scenario();
        s.radio.preset = Preset::ThreeGppUmi;
        s.radio.fast_fading = true;
        s.radio.position_jitter_m = 1.0;
        let ch = Channel::new(&s, 1);
        let plan = &crate::flight::generate(&s, 0)[2];
        let whole = PreparedPath::new(&ch, plan, s.uav.step_s);
        let short = whole.stopped_after(Some(50));
        assert_eq!(short.steps(), 50);
        assert_eq!(short.plan.len(), whole.plan.len());
        let ctx = short.context(s.cells.len(), &s.handover_params(), None);
        assert_eq!(ctx.plan.len(), whole.plan.len());
        assert_eq!(ctx.predicted_sinr_db.steps(), whole.plan.len());
        let (a, b) = (whole.realise(&ch, 7, 3, 0), short.realise(&ch, 7, 3, 0));
        assert_eq!(b.true_sinr_db.steps(), 50);
        for t in 0..50 {
            assert_eq!(a.true_sinr_db.row(t), b.true_sinr_db.row(t));
            assert_eq!(a.reported_sinr_db.row(t), b.reported_sinr_db.row(t));
        }
        assert_eq!(whole.stopped_after(None).steps(), whole.steps());
        assert_eq!(whole.stopped_after(Some(1 << 30)).steps(), whole.steps());
    }
}
