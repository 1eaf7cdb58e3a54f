//! The emulator-only pacing side channel (`uav_handover.emulator.v1.Pacing`): the xApp's note
//! that it handled an indication, passed to the flight loop once every control it announces
//! has arrived; and its note that it settled its control calls (applied the answers), passed
//! on at once.

use std::time::Duration;

use tonic::{Request, Response, Status};

use super::{Svc, lock};
use crate::e2::pacing;
use crate::emulator::node::NodeEvent;

impl Svc {
    /// The index of the node a note names.
    fn node_index(&self, id: &str) -> Result<usize, Status> {
        self.0
            .ids
            .get(id)
            .copied()
            .ok_or_else(|| Status::not_found(format!("E2 node {id:?} unknown")))
    }
}

#[tonic::async_trait]
impl pacing::pacing_server::Pacing for Svc {
    async fn processed(
        &self,
        request: Request<pacing::ProcessedRequest>,
    ) -> Result<Response<pacing::ProcessedResponse>, Status> {
        let req = request.into_inner();
        let node = self.node_index(&req.e2_node_id)?;
        // Every control the xApp sent before this note reaches the loop first.
        let deadline = tokio::time::Instant::now() + Duration::from_secs(30);
        let generation = loop {
            let arrived = self.0.control_arrived.notified();
            {
                let slots = lock(&self.0.slots);
                if slots[node].serial != req.subscription {
                    // A note of a dropped subscription: nothing to pace.
                    return Ok(Response::new(pacing::ProcessedResponse {}));
                }
                if slots[node].controls >= req.controls {
                    break slots[node].generation;
                }
            }
            if tokio::time::timeout_at(deadline, arrived).await.is_err() {
                return Err(Status::deadline_exceeded(format!(
                    "{} control requests announced, fewer arrived",
                    req.controls
                )));
            }
        };
        let _ = self.0.events.send((node, generation, NodeEvent::Processed));
        Ok(Response::new(pacing::ProcessedResponse {}))
    }

    async fn settled(
        &self,
        request: Request<pacing::SettledRequest>,
    ) -> Result<Response<pacing::SettledResponse>, Status> {
        let req = request.into_inner();
        let node = self.node_index(&req.e2_node_id)?;
        let generation = {
            let slots = lock(&self.0.slots);
            // Of a dropped subscription: its answers are not waited for.
            (slots[node].serial == req.subscription).then_some(slots[node].generation)
        };
        if let Some(g) = generation {
            let _ = self
                .0
                .events
                .send((node, g, NodeEvent::Settled(req.settled)));
        }
        Ok(Response::new(pacing::SettledResponse {}))
    }
}
