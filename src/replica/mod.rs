//! Several xApp replicas over one Redis, O-RAN SC's Shared Data Layer (issue 26; the design and
//! what of it is built: `docs/replicas.md`).
//!
//! - [`redis`]: one reconnecting connection with a deadline on every round trip, and keys in
//!   SDL's layout (`{namespace},key`, [`redis::sdl_key`]) so that SDL's own tools read them.
//! - [`lease`]: a named lease held by one replica at a time (`SET NX PX`, renewed by compare
//!   and extend), and the holder's own clock that stops it before Redis lets another take it.
//! - [`share`]: the E2 nodes spread over the live replicas, each node's lease held by one.
//! - [`map`]: one radio map from every replica's reports (each publishes its own
//!   contribution; each decides on the exact merge of all).
//! - [`plans`]: flight plans posted to any replica, seen by all.
//! - [`claim`]: a UE's command in flight, claimed in Redis: no two replicas command one UE at
//!   once.
//! - [`sessions`]: a UAV's session (counters, policy memory) carried to the replica a UE
//!   moves to.
//! - [`counters`]: the fleet's durable counters, each replica's counts added once.
//!
//! `serve` runs them with `redis_address` set (`crate::xapp::replicas`): over E2T, each
//! replica subscribes only to the nodes whose leases it holds, and shares its A1 plans.

pub mod claim;
pub mod counters;
pub mod lease;
pub mod map;
pub mod plans;
pub mod redis;
pub mod sessions;
pub mod share;

/// What a replica could not do with Redis.
#[derive(Debug, thiserror::Error)]
pub enum ReplicaError {
    /// The address is not a Redis URL.
    #[error("redis address {url:?}: {detail} (give redis://HOST:PORT[/DB])")]
    Address {
        /// What was given.
        url: String,
        /// Why it was refused.
        detail: String,
    },
    /// A round trip failed (the connection is opened again on the next one).
    #[error("redis {op}: {detail}")]
    Redis {
        /// The command.
        op: &'static str,
        /// What went wrong.
        detail: String,
    },
    /// A round trip took longer than its deadline.
    #[error("redis {op}: no answer within {ms} ms")]
    Timeout {
        /// The command.
        op: &'static str,
        /// The deadline, ms.
        ms: u128,
    },
}
