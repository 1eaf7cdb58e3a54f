//! The learned artefacts on disk: one place for their file names (what `train` writes and
//! `evaluate`/`serve` look for under `models/<preset>/`), and the shipped global DDQN models,
//! embedded in the binary so that `serve`, `demo` and the container work with no model file on
//! disk (see `models/MODEL_CARD.md`).

use std::path::{Path, PathBuf};

use crate::policy::PolicyKind;
use crate::scenario::Preset;

/// The directory of the shipped artefacts, relative to the repository root.
pub const MODELS_DIR: &str = "models";
/// The radio map `train` writes from the training paths' mapping flights (for `evaluate
/// --radio-map`), in a preset's directory.
pub const RADIO_MAP_FILE: &str = "radio_map.json";

/// The weight-averaged model of `algo` (`ddqn`, `dqn`, `map-ddqn`, `ppo`, `a2c`; for PPO and
/// A2C the actor).
pub fn global_model_file(algo: &str) -> String {
    format!("{algo}-global.onnx")
}

/// The model of `algo` fine-tuned on the held-out paths.
pub fn finetuned_model_file(algo: &str) -> String {
    format!("{algo}-finetuned.onnx")
}

/// The individual model of `algo` trained on path `path`, under `per-path/`.
pub fn per_path_model_file(algo: &str, path: usize) -> PathBuf {
    Path::new("per-path").join(format!("{algo}-path-{path}.onnx"))
}

/// The training summary of `algo` (hyperparameters, checkpoints, similarity), JSON.
pub fn training_summary_file(algo: &str) -> String {
    format!("{algo}-train.json")
}

/// The per-episode training log of `algo`, CSV.
pub fn training_log_file(algo: &str) -> String {
    format!("{algo}-training.csv")
}

/// The artefact file `kind` is served from, in a preset's directory (none for the baselines).
pub fn artefact_file(kind: PolicyKind) -> Option<String> {
    Some(match kind {
        PolicyKind::Ddqn => global_model_file("ddqn"),
        PolicyKind::MapDdqn => global_model_file("map-ddqn"),
        PolicyKind::Dqn => global_model_file("dqn"),
        PolicyKind::DdqnFt => finetuned_model_file("ddqn"),
        PolicyKind::DqnFt => finetuned_model_file("dqn"),
        PolicyKind::Ppo => global_model_file("ppo"),
        PolicyKind::A2c => global_model_file("a2c"),
        PolicyKind::PpoFt => finetuned_model_file("ppo"),
        PolicyKind::A2cFt => finetuned_model_file("a2c"),
        _ => return None,
    })
}

/// The global DDQN shipped for `paper`.
const PAPER_DDQN_GLOBAL: &[u8] = include_bytes!("../models/paper/ddqn-global.onnx");
/// The global DDQN shipped for `3gpp-umi`.
const UMI_DDQN_GLOBAL: &[u8] = include_bytes!("../models/3gpp-umi/ddqn-global.onnx");

/// The map-observing global DDQN shipped for `3gpp-umi` (`--observation map`).
const UMI_MAP_DDQN_GLOBAL: &[u8] = include_bytes!("../models/3gpp-umi/map-ddqn-global.onnx");

/// The embedded global DDQN for `preset` and its label, if one is shipped.
pub fn embedded_ddqn(preset: Preset) -> Option<(&'static [u8], &'static str)> {
    match preset {
        Preset::Paper => Some((PAPER_DDQN_GLOBAL, "embedded models/paper/ddqn-global.onnx")),
        Preset::ThreeGppUmi => Some((UMI_DDQN_GLOBAL, "embedded models/3gpp-umi/ddqn-global.onnx")),
        _ => None,
    }
}

/// The embedded model `kind` is served from under `preset`, if one is shipped in the binary
/// (the global DDQNs: paper-state for `paper` and `3gpp-umi`, map-observing for `3gpp-umi`;
/// the others are files under `models/`).
pub fn embedded(kind: PolicyKind, preset: Preset) -> Option<(&'static [u8], &'static str)> {
    match (kind, preset) {
        (PolicyKind::Ddqn, p) => embedded_ddqn(p),
        (PolicyKind::MapDdqn, Preset::ThreeGppUmi) => Some((
            UMI_MAP_DDQN_GLOBAL,
            "embedded models/3gpp-umi/map-ddqn-global.onnx",
        )),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_model_kind_has_a_file_and_no_other_kind_has_one() {
        // The map policies' map is learned where they run (the evaluator, the xApp), not
        // shipped.
        for k in PolicyKind::ALL {
            assert_eq!(artefact_file(k).is_some(), k.uses_model(), "{k}");
        }
    }

    #[test]
    fn only_the_ddqn_is_embedded_so_dqn_never_serves_ddqn_weights() {
        assert!(embedded(PolicyKind::Ddqn, Preset::Paper).is_some());
        assert!(embedded(PolicyKind::Dqn, Preset::Paper).is_none());
        assert!(embedded(PolicyKind::DdqnFt, Preset::ThreeGppUmi).is_none());
        assert!(embedded(PolicyKind::MapDdqn, Preset::Paper).is_none());
        let (bytes, _) = embedded(PolicyKind::MapDdqn, Preset::ThreeGppUmi).unwrap();
        let mut s = crate::scenario::Scenario::default_scenario();
        s.radio.preset = Preset::ThreeGppUmi;
        let m = crate::policy::ddqn::QModel::from_bytes(bytes, &s, "map-ddqn").unwrap();
        assert_eq!(
            m.normalisation().layout,
            crate::policy::observation::Layout::Map
        );
    }
}
