//! The RIC adapters: how the xApp reaches E2 nodes through a RIC. Each adapter decodes what its
//! RIC sends, resolves it once into the E2 domain ([`crate::e2::domain`]) for a network-free
//! [`crate::xapp::control::NodeWorker`] per node, and encodes the worker's commands back.
//!
//! - [`e2t`]: SD-RAN's E2T northbound API and onos-topo (one subscription per E2 node).
//! - [`e2t_control`]: the E2SM-RC handover as an E2T `Control` call, and its answer.
//! - [`oransc`]: O-RAN SC's RIC: RMR, E2AP, its subscription and E2 managers.
//! - [`decide`]: one indication's decisions and a node's hand-over between replicas, for both.
//! - [`error`]: why the client cannot start, why a subscription ended.
//!
//! What they share: [`KpmPlan`] (what a node is subscribed with), [`intake`] (one indication
//! from its bytes to the worker's input, within the xApp's budgets) and [`Backoff`] (the
//! retry schedule).

pub mod budget;
pub(crate) mod decide;
pub mod e2t;
pub mod e2t_control;
pub mod error;
pub mod oransc;

use std::sync::Arc;
use std::time::Duration;

use tokio_util::sync::CancellationToken;

use crate::budget::HeldMessage;
use crate::cpu::{self, Stage};
use crate::e2::topology::NodeTopology;
use crate::e2::{self, sm};
use crate::policy::CellId;
use crate::xapp::config::{DECODE_AMPLIFICATION, KpmReportForm};
use crate::xapp::metrics::{Metrics, ProtocolError, Shed};
use crate::xapp::state::Shared;

/// Indications up to this size decode on the async worker that received them (the emulator's
/// 500 UEs are 267 kB: ~5 ms); larger ones (up to 21 ms, or 0.25 s for a hostile 1 MiB) go to
/// the blocking pool. The hop cost 15 % of the decisions and doubled p99 in `bench`.
const DECODE_IN_PLACE_BYTES: usize = 512 << 10;

/// One RIC indication as its adapter received it.
pub(crate) struct Arrived<'a> {
    /// The node's connection (its [`crate::xapp::nodes`] entry).
    pub connection: u64,
    /// E2SM-KPM indication header, APER.
    pub header: &'a [u8],
    /// E2SM-KPM indication message, APER.
    pub message: Vec<u8>,
    /// The subscription's measurement layout.
    pub layout: Option<&'a Arc<sm::MeasurementLayout>>,
    /// Paced by the emulator: its clock is simulated, nothing is shed by age.
    pub paced: bool,
    /// The message's place in the receive budget when its transport holds it already (RMR,
    /// from its length word); `None`: taken here (E2T, whose stream held it while partial).
    pub held: Option<HeldMessage>,
}

/// What became of an indication before the decisions.
pub(crate) enum Intake {
    /// Decoded: the worker's input.
    Decoded(sm::Indication),
    /// Counted as received and shed (`indications_shed_total`): collected longer ago than
    /// `max_report_age_ms`, or no room in `e2_receive_buffer_bytes` to wait for its decode.
    Shed,
    /// Its E2SM-KPM payload does not decode, or is over `max_e2_message_bytes` (counted as
    /// `undecodable-indication`).
    Undecodable(sm::SmError),
    /// The xApp is stopping.
    Cancelled,
}

/// Takes one indication from its bytes to the worker's input, the same over either RIC:
///
/// 1. its header once: the collection time decides shedding, and dates the reports;
/// 2. unpaced (a real RIC), collected longer ago than `max_report_age_ms`: shed before its
///    message is decoded (the costly part), so that an xApp that fell behind catches up on
///    fresh reports;
/// 3. waiting for its decode it holds its bytes in the receive budget; with no room (more
///    nodes send than the xApp decodes) it is shed;
/// 4. APER decoding (milliseconds for hundreds of UEs, 0.25 s for a hostile message at the
///    size limit) within `e2_decode_memory_bytes`: the message's size times
///    [`DECODE_AMPLIFICATION`] reserved before it starts; large messages off the async
///    workers, which answer the health probes.
pub(crate) async fn intake(sh: &Shared, a: Arrived<'_>, cancel: &CancellationToken) -> Intake {
    let undecodable = |e: sm::SmError| {
        Metrics::reason(
            &sh.metrics.protocol_errors,
            ProtocolError::UndecodableIndication,
        );
        Intake::Undecodable(e)
    };
    let shed = |why: Shed| {
        sh.metrics.indications_received.inc();
        sh.nodes.indication(a.connection);
        Metrics::reason(&sh.metrics.indications_shed, why);
        Intake::Shed
    };
    let collected_ms = match sm::decode_indication_time(a.header) {
        Ok(t) => t,
        Err(e) => return undecodable(e),
    };
    let max_age = sh.config.max_report_age_ms as i64;
    if !a.paced && max_age > 0 && unix_ms() - collected_ms > max_age {
        return shed(Shed::Stale);
    }
    if a.message.len() > sh.config.max_e2_message_bytes {
        return undecodable(sm::SmError::Unsupported {
            what: "indication",
            detail: format!(
                "its E2SM-KPM message is {} bytes, over max_e2_message_bytes ({})",
                a.message.len(),
                sh.config.max_e2_message_bytes
            ),
        });
    }
    let held = match a.held {
        Some(h) => h,
        None => match sh.e2_receive.hold_message(a.message.len()) {
            Some(h) => h,
            None => return shed(Shed::ReceiveBudget),
        },
    };
    let need = a
        .message
        .len()
        .saturating_mul(DECODE_AMPLIFICATION)
        .clamp(1, sh.config.e2_decode_memory_bytes.min(u32::MAX as usize)) as u32;
    let permit = tokio::select! {
        _ = cancel.cancelled() => return Intake::Cancelled,
        p = sh.decode_budget.clone().acquire_many_owned(need) => p,
    };
    let message = a.message;
    let decoded = if message.len() <= DECODE_IN_PLACE_BYTES {
        let _reserved = (permit, held);
        Ok(cpu::timed(Stage::XappDecode, || {
            sm::decode_indication_message_in(collected_ms, &message, a.layout.map(|l| &**l))
        }))
    } else {
        let layout = a.layout.cloned();
        tokio::task::spawn_blocking(move || {
            let _reserved = (permit, held);
            cpu::timed(Stage::XappDecode, || {
                sm::decode_indication_message_in(collected_ms, &message, layout.as_deref())
            })
        })
        .await
    };
    match decoded {
        Ok(Ok(d)) => Intake::Decoded(d),
        Ok(Err(e)) => undecodable(e),
        // The decoder panicked on this message: a protocol error like any other.
        Err(_) => undecodable(sm::SmError::Unsupported {
            what: "indication",
            detail: "the APER decoder failed on it".into(),
        }),
    }
}

/// Observes the age of the data behind a decision (unpaced; clocks NTP-synchronised).
pub(crate) fn observe_report_age(sh: &Shared, collected_ms: i64, paced: bool) {
    if !paced {
        let age_ms = (unix_ms() - collected_ms).max(0);
        sh.metrics.report_age_seconds.observe(age_ms as f64 / 1e3);
    }
}

/// The xApp's clock, Unix ms (what KPM collection times are compared with).
pub(crate) fn unix_ms() -> i64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_millis() as i64)
}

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
