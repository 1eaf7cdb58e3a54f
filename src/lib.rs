//! # uav-handover
//!
//! An O-RAN Near-RT RIC xApp, and its offline toolkit, for proactive handover management of
//! UAVs flying pre-filed flight plans (Qazzaz et al., "xApp Empowered Resource Management for
//! Non-Terrestrial Users in 5G O-RAN Networks").
//!
//! ## Layout
//!
//! A pure core that knows nothing of networks or files, and a shell around it that does the I/O.
//! Data flows one way: scenario -> channel + flight plan -> episode -> policy -> KPIs -> reports.
//!
//! - [`scenario`]: one typed configuration (network, radio, flights, thresholds, seeds).
//! - [`rng`]: named random streams derived from seeds and indices.
//! - [`geometry`]: positions in the local frame; [`series`]: values per step and cell.
//! - [`radio`]: the 3GPP aerial channel (pure).
//! - [`flight`]: 4-D flight plans, the mission generator, WGS84 <-> local frame (pure).
//! - [`policy`]: the handover schemes behind one trait (pure).
//! - [`sim`]: one UAV, one path, one policy; the KPIs (pure).
//! - [`learn`]: DQN/DDQN and PPO/A2C training, weight averaging, fine-tuning, ONNX export, the
//!   RL methods comparison.
//! - [`eval`]: the evaluator: paths x episodes x policies in parallel, tables, JSON, plots.
//! - [`plot`]: PNG rendering helpers shared by the evaluator and the CLI.
//! - [`figures`]: the paper's figures only `reproduce` draws (RL comparison, similarity, 3-D).
//! - [`models`]: the shipped DDQN models, embedded.
//! - [`e2`]: E2 as SD-RAN's E2T carries it: the generated E2T/topology APIs, the E2SM-KPM and
//!   E2SM-RC codecs, the topology, the control loop's decoded messages, NR CGI handling.
//! - [`wire`]: the A1-EI messages (flight plans, telemetry) with their validation, metric
//!   names, and the Prometheus text reader: what the xApp and the emulator share.
//! - [`xapp`]: the xApp service (an E2T client over gRPC, A1-EI and REST over HTTP, metrics).
//! - [`emulator`]: onos-e2t/onos-topo with E2 nodes behind them and a UTM feeder, flying UAVs
//!   through the channel, with ground truth.

#![warn(missing_docs)]

pub mod budget;
pub mod cpu;
pub mod e2;
pub mod emulator;
pub mod eval;
pub mod figures;
pub mod flight;
pub mod geometry;
pub mod learn;
pub mod models;
pub mod plot;
pub mod policy;
pub mod radio;
pub mod replica;
pub mod rmr;
pub mod rng;
pub mod scenario;
pub mod series;
pub mod sim;
pub mod wire;
pub mod xapp;
