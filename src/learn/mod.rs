//! Learning: the environment over the simulator ([`env`]), the replay buffer ([`replay`]), the
//! hand-written Q-network and Adam ([`qnet`]), DQN/DDQN ([`trainer`]), PPO/A2C
//! ([`actor_critic`]), one interface over both ([`learner`]), weight averaging and similarity
//! ([`averaging`]), and ONNX export ([`onnx`]).
//!
//! The pipeline: train one model per training path -> average into a global model ->
//! fine-tune on a held-out path with the lower layers frozen -> export to ONNX -> serve with
//! tract ([`crate::policy::ddqn`]).

pub mod actor_critic;
pub mod averaging;
pub mod compare;
pub mod env;
pub mod learner;
pub mod onnx;
pub mod pipeline;
pub mod qnet;
pub mod replay;
pub mod trainer;
