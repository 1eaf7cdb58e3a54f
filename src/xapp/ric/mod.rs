//! The RIC adapters: how the xApp reaches E2 nodes through a RIC. Each adapter decodes what its
//! RIC sends, resolves it once into the E2 domain ([`crate::e2::domain`]) for a network-free
//! [`crate::xapp::control::NodeWorker`] per node, and encodes the worker's commands back.
//!
//! - [`e2t`]: SD-RAN's E2T northbound API and onos-topo (one subscription per E2 node).
//! - [`e2t_control`]: the E2SM-RC handover as an E2T `Control` call, and its answer.
//! - [`error`]: why the client cannot start, why a subscription ended.
//!
//! [`Backoff`] is the retry schedule they share.

pub mod budget;
pub mod e2t;
pub mod e2t_control;
pub mod error;
pub mod oransc;

use std::sync::Arc;
use std::time::Duration;

use crate::e2::topology::NodeTopology;
use crate::e2::{self, sm};
use crate::policy::CellId;
use crate::xapp::config::KpmReportForm;
use crate::xapp::state::Shared;

/// What both adapters subscribe a node with: its scenario cells, the E2SM-KPM event trigger
/// and action definition (one measurement per cell and quantity of the node's cells and
/// neighbours, reported in that order without names, or the four base names with
/// `kpm_report_form = "named"`), and the layout its nameless UE reports are read in.
pub struct KpmPlan {
    /// Cells the node serves, scenario indices (empty: none of the scenario's).
    pub served: Vec<CellId>,
    /// Its declared neighbours, scenario indices.
    pub neighbours: Vec<CellId>,
    /// The measurement layout, when the subscription names one measurement per cell.
    pub layout: Option<Arc<sm::MeasurementLayout>>,
    /// E2SM-KPM event trigger definition, APER.
    pub trigger: Vec<u8>,
    /// E2SM-KPM action definition, APER.
    pub action: Vec<u8>,
}

impl KpmPlan {
    /// The plan for `node` under `shared`'s scenario and configuration.
    pub fn for_node(shared: &Shared, node: &NodeTopology) -> Result<Self, sm::SmError> {
        let cgis =
            |v: &[e2::topology::CgiText]| -> Vec<e2::Cgi> { v.iter().map(|c| c.0).collect() };
        let cells = |v: &[e2::Cgi]| -> Vec<CellId> {
            v.iter().filter_map(|&c| shared.cells.cell(c)).collect()
        };
        let served_cgis = cgis(&node.cells);
        let neighbour_cgis = cgis(&node.neighbours);
        let measured: Vec<e2::Cgi> = served_cgis.iter().chain(&neighbour_cgis).copied().collect();
        let (layout, measurements) = match shared.config.kpm_report_form {
            KpmReportForm::SubscriptionOrder => {
                let l = sm::MeasurementLayout::for_cells(&served_cgis, &measured);
                let names = l.names();
                (Some(Arc::new(l)), names)
            }
            KpmReportForm::Named => (None, e2::KPM_MEASUREMENTS.map(String::from).to_vec()),
        };
        let (trigger, action) = sm::encode_kpm_subscription(&sm::KpmSubscription {
            period_ms: shared.config.report_period_ms,
            measurements,
        })?;
        Ok(KpmPlan {
            served: cells(&served_cgis),
            neighbours: cells(&neighbour_cgis),
            layout,
            trigger,
            action,
        })
    }
}

/// Exponential backoff between attempts: from `first`, doubling per failed attempt, at most
/// `max`; [`Backoff::reset`] after an attempt that worked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Backoff {
    first: Duration,
    max: Duration,
    next: Duration,
}

impl Backoff {
    /// A schedule from `first` to at most `max`.
    pub const fn new(first: Duration, max: Duration) -> Self {
        Backoff {
            first,
            max,
            next: first,
        }
    }

    /// The wait before the next attempt (and doubles the one after).
    pub fn next_wait(&mut self) -> Duration {
        let w = self.next;
        self.next = (self.next * 2).min(self.max);
        w
    }

    /// The next attempt follows one that worked: back to the first wait.
    pub fn reset(&mut self) {
        self.next = self.first;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn backoff_doubles_to_its_bound_and_resets() {
        let ms = Duration::from_millis;
        let mut b = Backoff::new(ms(20), ms(100));
        let waits: Vec<_> = (0..5).map(|_| b.next_wait()).collect();
        assert_eq!(waits, [ms(20), ms(40), ms(80), ms(100), ms(100)]);
        b.reset();
        assert_eq!(b.next_wait(), ms(20));
    }
}
