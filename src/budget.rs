//! The bytes a peer can make the xApp hold while its messages arrive and wait to be decoded:
//! one [`ReceiveBudget`] shared by every E2 stream and connection of either RIC (the E2T gRPC
//! streams, `crate::xapp::ric::budget`; the RMR connections, [`crate::rmr`]), so that
//! `e2_receive_buffer_bytes` bounds them all together.

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;

/// The bytes of partial and waiting messages held, and their bound.
#[derive(Debug)]
pub struct ReceiveBudget {
    held: AtomicUsize,
    cap: usize,
    deadline: Duration,
}

impl ReceiveBudget {
    /// A budget of `cap` bytes; a message may stay partial for `deadline`.
    pub fn new(cap: usize, deadline: Duration) -> Self {
        ReceiveBudget {
            held: AtomicUsize::new(0),
            cap,
            deadline,
        }
    }

    /// Bytes of partial messages and of messages waiting to be decoded held now.
    pub fn held(&self) -> usize {
        self.held.load(Ordering::Acquire)
    }

    /// The bound, bytes.
    pub fn cap(&self) -> usize {
        self.cap
    }

    /// How long one message may stay partial.
    pub fn deadline(&self) -> Duration {
        self.deadline
    }

    /// Adds `n` bytes if they fit (true), else holds nothing more (false).
    pub(crate) fn try_add(&self, n: usize) -> bool {
        let total = self.held.fetch_add(n, Ordering::AcqRel) + n;
        if total > self.cap {
            self.held.fetch_sub(n, Ordering::AcqRel);
            return false;
        }
        true
    }

    /// Gives back `n` bytes held.
    pub(crate) fn release(&self, n: usize) {
        self.held.fetch_sub(n, Ordering::AcqRel);
    }

    /// Holds a received message of `len` bytes until it is decoded (the guard's drop), if the
    /// budget has room: one complete message per stream can wait for its decode, and 256
    /// streams of 1 MiB messages would hold 256 MiB outside any bound.
    pub fn hold_message(self: &Arc<Self>, len: usize) -> Option<HeldMessage> {
        self.try_add(len).then(|| HeldMessage {
            budget: self.clone(),
            len,
        })
    }
}

/// A received message's place in the [`ReceiveBudget`], given back on drop.
#[derive(Debug)]
pub struct HeldMessage {
    budget: Arc<ReceiveBudget>,
    len: usize,
}

impl HeldMessage {
    /// The bytes held.
    pub fn len(&self) -> usize {
        self.len
    }

    /// True when it holds nothing.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}

impl Drop for HeldMessage {
    fn drop(&mut self) {
        self.budget.release(self.len);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn held_messages_give_their_bytes_back_and_nothing_passes_the_cap() {
        let b = Arc::new(ReceiveBudget::new(100, Duration::from_secs(1)));
        let a = b.hold_message(60).expect("fits");
        assert!(b.hold_message(41).is_none());
        assert_eq!(b.held(), 60);
        let c = b.hold_message(40).expect("fits exactly");
        assert_eq!(b.held(), 100);
        drop(a);
        drop(c);
        assert_eq!(b.held(), 0);
    }
}
