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

use std::time::Duration;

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
