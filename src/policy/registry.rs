//! The one table of handover policies: every name, what each needs, and one [`build`].
//!
//! Adding a policy touches this file only (plus the policy's own file): the evaluator, the
//! demo, the xApp and its configuration all read [`PolicyKind`], and construct through
//! [`build`].

use std::str::FromStr;
use std::sync::Arc;

use super::a3::A3;
use super::ddqn::{QModel, QPolicy};
use super::map_planner::MapPlanner;
use super::{Policy, PolicyError, greedy, mop, oracle, planner};
use crate::radio::map::MapView;
use crate::scenario::HandoverParams;

/// Every handover policy this crate knows, in the evaluator's default order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PolicyKind {
    /// Hand over when a neighbour beats the serving cell by the margin (paper).
    Greedy,
    /// Greedy at the margin tuned on the training paths (`tuned_margin_db`).
    GreedyTuned,
    /// TS 38.331 event A3 with time-to-trigger (paper: "hysteresis").
    A3,
    /// Minimum predicted outage over a short horizon (paper: MOP).
    Mop,
    /// Dynamic programme along the filed plan on the channel model's expectation.
    Planner,
    /// The same programme on the realised SINR: an offline bound, not deployable.
    Oracle,
    /// The programme on the probability of outage under the radio map learned from reports.
    MapPlanner,
    /// The global (weight-averaged) DDQN.
    Ddqn,
    /// The global DDQN observing the radio map ([`super::observation::Layout::Map`]).
    MapDdqn,
    /// The global (weight-averaged) DQN.
    Dqn,
    /// The DDQN fine-tuned on the held-out paths.
    DdqnFt,
    /// The DQN fine-tuned on the held-out paths.
    DqnFt,
    /// The global (weight-averaged) PPO actor, acting greedily ([`crate::learn::actor_critic`]).
    Ppo,
    /// The global (weight-averaged) A2C actor, acting greedily.
    A2c,
    /// The PPO actor fine-tuned on the held-out paths.
    PpoFt,
    /// The A2C actor fine-tuned on the held-out paths.
    A2cFt,
}

impl PolicyKind {
    /// Every kind, in the evaluator's default order.
    pub const ALL: [PolicyKind; 16] = [
        PolicyKind::Greedy,
        PolicyKind::GreedyTuned,
        PolicyKind::A3,
        PolicyKind::Mop,
        PolicyKind::Planner,
        PolicyKind::Oracle,
        PolicyKind::MapPlanner,
        PolicyKind::Ddqn,
        PolicyKind::MapDdqn,
        PolicyKind::Dqn,
        PolicyKind::DdqnFt,
        PolicyKind::DqnFt,
        PolicyKind::Ppo,
        PolicyKind::A2c,
        PolicyKind::PpoFt,
        PolicyKind::A2cFt,
    ];

    /// The name used on the command line, in configuration, reports and metrics.
    pub const fn as_str(self) -> &'static str {
        match self {
            PolicyKind::Greedy => "greedy",
            PolicyKind::GreedyTuned => "greedy-tuned",
            PolicyKind::A3 => "a3",
            PolicyKind::Mop => "mop",
            PolicyKind::Planner => "planner",
            PolicyKind::Oracle => "oracle",
            PolicyKind::MapPlanner => "map-planner",
            PolicyKind::Ddqn => "ddqn",
            PolicyKind::MapDdqn => "map-ddqn",
            PolicyKind::Dqn => "dqn",
            PolicyKind::DdqnFt => "ddqn-ft",
            PolicyKind::DqnFt => "dqn-ft",
            PolicyKind::Ppo => "ppo",
            PolicyKind::A2c => "a2c",
            PolicyKind::PpoFt => "ppo-ft",
            PolicyKind::A2cFt => "a2c-ft",
        }
    }

    /// Whether it needs a learned artefact (a radio map or an ONNX model).
    pub const fn learned(self) -> bool {
        !matches!(
            self,
            PolicyKind::Greedy
                | PolicyKind::GreedyTuned
                | PolicyKind::A3
                | PolicyKind::Mop
                | PolicyKind::Planner
                | PolicyKind::Oracle
        )
    }

    /// Whether it is served from an ONNX model (the DQN/DDQN family, and the PPO/A2C actors,
    /// whose logits are served as Q-values are: the argmax decides).
    pub const fn uses_model(self) -> bool {
        matches!(
            self,
            PolicyKind::Ddqn
                | PolicyKind::MapDdqn
                | PolicyKind::Dqn
                | PolicyKind::DdqnFt
                | PolicyKind::DqnFt
                | PolicyKind::Ppo
                | PolicyKind::A2c
                | PolicyKind::PpoFt
                | PolicyKind::A2cFt
        )
    }

    /// Whether it can run online: everything but the oracle, which needs the realised future.
    pub const fn deployable(self) -> bool {
        !matches!(self, PolicyKind::Oracle)
    }

    /// Whether the xApp can run it under this name: deployable, and not an offline label.
    /// `ddqn-ft`/`dqn-ft`/`ppo-ft`/`a2c-ft` name the evaluator's fine-tuned files, which the
    /// xApp serves as `ddqn`/`dqn`/`ppo`/`a2c` with `--model`. `map-planner` runs on the map
    /// the xApp learns online.
    pub const fn online(self) -> bool {
        self.deployable()
            && !matches!(
                self,
                PolicyKind::DdqnFt | PolicyKind::DqnFt | PolicyKind::PpoFt | PolicyKind::A2cFt
            )
    }

    /// The policy the xApp serves under `preset` when the configuration says `auto` (the
    /// default): the one the evidence favours on data no model or margin was selected on
    /// (docs/results.md, "The default policy"). `paper`: `planner` (equal to the oracle on the
    /// held-out paths 8 and 9, 7.0 vs 34.5 for the shipped DDQN); `3gpp-umi`: `map-ddqn`
    /// (best or tied at K = 0 on the held-out paths and worlds, 1.03-1.05x the oracle from the
    /// second flight; 1.40x cheaper than the paper-state `ddqn`); `3gpp-uma`: `map-planner`
    /// (no model is shipped for it; nothing measured, the model-free map policy).
    pub const fn default_for(preset: crate::scenario::Preset) -> PolicyKind {
        use crate::scenario::Preset;
        match preset {
            Preset::Paper => PolicyKind::Planner,
            Preset::ThreeGppUmi => PolicyKind::MapDdqn,
            Preset::ThreeGppUma => PolicyKind::MapPlanner,
        }
    }

    /// Whether it reads the radio map.
    pub const fn uses_map(self) -> bool {
        matches!(self, PolicyKind::MapPlanner | PolicyKind::MapDdqn)
    }

    /// The kinds that need no artefact (the evaluator's baselines).
    pub fn baselines() -> impl Iterator<Item = PolicyKind> {
        Self::ALL.into_iter().filter(|k| !k.learned())
    }

    /// The kinds the xApp can run, by name (for errors and the configuration schema).
    pub fn online_names() -> Vec<&'static str> {
        Self::ALL
            .into_iter()
            .filter(|k| k.online())
            .map(PolicyKind::as_str)
            .collect()
    }

    /// Every name, comma separated (for error messages).
    pub fn all_names() -> String {
        Self::ALL.map(PolicyKind::as_str).join(", ")
    }
}

impl std::fmt::Display for PolicyKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for PolicyKind {
    type Err = PolicyError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        if s == "rem-planner" {
            // The 10 m map planner it replaced; kept as an alias for old command lines.
            return Ok(PolicyKind::MapPlanner);
        }
        PolicyKind::ALL
            .into_iter()
            .find(|k| k.as_str() == s)
            .ok_or_else(|| PolicyError::Unknown(s.to_string()))
    }
}

/// The learned artefacts the learned kinds are built from.
#[derive(Debug, Clone, Default)]
pub struct Artefacts {
    /// ONNX models, by the kind that serves them.
    pub models: Vec<(PolicyKind, Arc<QModel>)>,
    /// The radio map of [`PolicyKind::MapPlanner`].
    pub radio_map: Option<Arc<dyn MapView>>,
}

impl Artefacts {
    /// No artefacts: only the baselines can be built.
    pub fn none() -> Self {
        Self::default()
    }

    /// Just `model`, served as `kind`.
    pub fn with_model(kind: PolicyKind, model: Arc<QModel>) -> Self {
        Artefacts {
            models: vec![(kind, model)],
            radio_map: None,
        }
    }

    /// The model served as `kind`, if loaded.
    pub fn model(&self, kind: PolicyKind) -> Option<&Arc<QModel>> {
        self.models.iter().find(|(k, _)| *k == kind).map(|(_, m)| m)
    }
}

/// Builds the policy `kind` with `params` from `artefacts` (learned kinds need theirs).
pub fn build(
    kind: PolicyKind,
    params: &HandoverParams,
    artefacts: &Artefacts,
) -> Result<Box<dyn Policy>, PolicyError> {
    let missing = |what: &str| PolicyError::BadContext {
        policy: kind.as_str(),
        message: format!("needs {what} (see `uav-handover train`)"),
    };
    Ok(match kind {
        PolicyKind::Greedy => Box::new(greedy::Greedy::from_params(params)),
        PolicyKind::GreedyTuned => Box::new(greedy::Greedy::tuned_from_params(params)),
        PolicyKind::A3 => Box::new(A3::from_params(params)),
        PolicyKind::Mop => Box::new(mop::Mop::new()),
        PolicyKind::Planner => Box::new(planner::Planner::new()),
        PolicyKind::Oracle => Box::new(oracle::Oracle::new()),
        PolicyKind::MapPlanner => {
            let map = artefacts
                .radio_map
                .as_ref()
                .ok_or_else(|| missing("a radio map"))?;
            Box::new(MapPlanner::new(map.clone(), params))
        }
        k => {
            let model = artefacts
                .model(k)
                .ok_or_else(|| missing(&format!("a model (--model {k}=FILE)")))?;
            let q = QPolicy::new(k.as_str(), model, A3::from_params(params));
            match (k.uses_map(), &artefacts.radio_map) {
                (false, _) => Box::new(q),
                (true, Some(map)) => Box::new(q.with_map(map.clone(), params)),
                (true, None) => return Err(missing("a radio map")),
            }
        }
    })
}

/// Builds a baseline by name (no artefacts): a shorthand for tests and benches.
pub fn build_named(name: &str, params: &HandoverParams) -> Result<Box<dyn Policy>, PolicyError> {
    build(name.parse()?, params, &Artefacts::none())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;

    #[test]
    fn every_name_parses_back_to_its_kind() {
        for k in PolicyKind::ALL {
            assert_eq!(k.as_str().parse::<PolicyKind>().unwrap(), k);
        }
        assert!(matches!(
            "ddqn2".parse::<PolicyKind>(),
            Err(PolicyError::Unknown(_))
        ));
    }

    #[test]
    fn baselines_build_without_artefacts_and_learned_kinds_ask_for_theirs() {
        let p = Scenario::default_scenario().handover_params();
        for k in PolicyKind::ALL {
            let built = build(k, &p, &Artefacts::none());
            assert_eq!(built.is_ok(), !k.learned(), "{k}");
            if let Ok(b) = built {
                assert_eq!(b.name(), k.as_str());
                assert_eq!(b.needs_future(), !k.deployable());
            }
        }
    }

    #[test]
    fn only_the_oracle_is_not_deployable_and_the_xapp_runs_no_offline_artefact() {
        let not: Vec<_> = PolicyKind::ALL
            .into_iter()
            .filter(|k| !k.deployable())
            .collect();
        assert_eq!(not, vec![PolicyKind::Oracle]);
        assert!(PolicyKind::MapPlanner.online() && !PolicyKind::DdqnFt.online());
        assert_eq!(
            "rem-planner".parse::<PolicyKind>().unwrap(),
            PolicyKind::MapPlanner
        );
        assert!(PolicyKind::Ddqn.online() && PolicyKind::A3.online());
    }
}
