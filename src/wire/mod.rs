//! What crosses the xApp's HTTP side, shared by the xApp and the emulator so that neither
//! depends on the other: the A1-EI messages with their validation, the metric names, and a
//! reader of the Prometheus text the xApp exports. (The E2 messages are [`crate::e2`].)
//!
//! - [`plan`]: EI type `utm.flightplan.v1` (flight plans), built by UTM and read by the xApp.
//! - [`telemetry`]: a UAV's position fix, overriding its plan while fresh.
//! - `label`: closed sets of metric label values (enums).
//! - [`metric_names`]: every metric's registered and exported name.
//! - [`prometheus`]: one sample's value, a histogram's quantile, from `/metrics` text.

pub(crate) mod label;
pub mod metric_names;
pub mod plan;
pub mod prometheus;
pub mod telemetry;
