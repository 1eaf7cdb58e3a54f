//! A flight plan prepared in one world: sampled, with the world and the model's prediction
//! evaluated along it once, shared by every episode and policy that flies it.

use std::sync::Arc;

use crate::flight::FlightPlan;
use crate::policy::EpisodeContext;
use crate::radio::{Channel, PathWorld, Position, Realisation, Series};
use crate::scenario::HandoverParams;

/// One path in one world.
#[derive(Debug, Clone)]
pub struct PreparedPath {
    /// Path index.
    pub id: usize,
    /// The plan sampled at every step.
    pub positions: Arc<[Position]>,
    /// The world along it.
    pub world: PathWorld,
    /// The model's expected SINR along it (what the planner and MOP know), dB.
    pub predicted: Arc<Series>,
}

impl PreparedPath {
    /// Samples `plan` at `step_s` and evaluates `channel`'s world along it.
    pub fn new(channel: &Channel, plan: &FlightPlan, step_s: f64) -> Self {
        let positions: Arc<[Position]> = plan.sample(step_s).into();
        let world = channel.world_along(&positions);
        let predicted = Arc::new(channel.expected_sinr(&world));
        PreparedPath {
            id: plan.id,
            positions,
            world,
            predicted,
        }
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
            plan: self.positions.clone(),
            predicted_sinr_db: self.predicted.clone(),
            realised_sinr_db: future,
        }
    }
}
