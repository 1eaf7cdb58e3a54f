//! The shipped DDQN models, embedded in the binary so that `serve`, `demo` and the container
//! work with no model file on disk (`models/<preset>/ddqn-global.onnx`, see
//! `models/MODEL_CARD.md`).

use crate::scenario::Preset;

/// The global DDQN shipped for `paper`.
const PAPER_DDQN_GLOBAL: &[u8] = include_bytes!("../models/paper/ddqn-global.onnx");
/// The global DDQN shipped for `3gpp-umi`.
const UMI_DDQN_GLOBAL: &[u8] = include_bytes!("../models/3gpp-umi/ddqn-global.onnx");

/// The embedded global DDQN for `preset` and its label, if one is shipped.
pub fn embedded_ddqn(preset: Preset) -> Option<(&'static [u8], &'static str)> {
    match preset {
        Preset::Paper => Some((PAPER_DDQN_GLOBAL, "embedded models/paper/ddqn-global.onnx")),
        Preset::ThreeGppUmi => Some((UMI_DDQN_GLOBAL, "embedded models/3gpp-umi/ddqn-global.onnx")),
        _ => None,
    }
}
