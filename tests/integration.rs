//! The integration tests, one module per part of the system, linked into one test binary.
//!
//! One binary instead of one per file: each links the whole crate (tract, tonic, axum, ...),
//! about 40 MB apiece, and a dozen of them filled a CI machine's disk and took minutes of
//! linking on 2 cores. The tests that read the process's resident set size (`tests/memory.rs`,
//! `tests/overload.rs`) stay alone in binaries of their own, so no other test shares their
//! process. Run one module with `cargo test --release --test integration xapp::`.

mod common;

mod demo;
mod deploy;
mod e2sm_fixtures;
mod e2t;
mod evaluate;
mod hardening;
mod learning;
mod map;
mod restart;
mod robustness;
mod tls;
mod xapp;
