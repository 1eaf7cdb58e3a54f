//! The learned policies (DQN, DDQN) served from their ONNX files by tract.
//!
//! Lifecycle, as tract spells it: `onnx().model_for_read` -> `into_optimized` ->
//! `into_runnable` gives one plan, shared (`Arc`) by every worker; each worker holds its own
//! state (`spawn`) and reuses it across calls. Before any of that, the file's metadata is
//! checked: the observation layout and the network hash must match the running scenario, or
//! loading fails with both values named.

use std::sync::Arc;

use prost::Message;
use tract_onnx::pb;
use tract_onnx::prelude::*;

use super::a3::A3;
use super::map_planner::MapPlanner;
use super::observation::{self, Lookahead, N_ACTIONS, Normalisation, Observation};
use super::{Decision, EpisodeContext, Measurement, Policy, PolicyError, Proposal, StepContext};
use crate::radio::map::MapView;
use crate::scenario::HandoverParams;
use crate::scenario::Scenario;

/// Metadata key of the network hash.
pub const KEY_NETWORK_HASH: &str = "uav_handover.network_hash";
/// Metadata key of the algorithm (`dqn`, `ddqn`, `ppo` or `a2c`).
pub const KEY_ALGO: &str = "uav_handover.algo";

/// Why a model cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    /// The file is not a usable model.
    #[error("{0}: {1}")]
    Invalid(String, String),
    /// The model was trained for another network.
    #[error(
        "{label}: trained for network {model_hash}, but the running scenario is {scenario_hash} \
         (preset, cells, carrier or area differ); train a model for this scenario or load the one \
         for its preset"
    )]
    WrongNetwork {
        /// The model.
        label: String,
        /// Hash stored in the model.
        model_hash: String,
        /// Hash of the running scenario.
        scenario_hash: String,
    },
    /// tract failed to load or run the model.
    #[error("{0}: tract: {1}")]
    Tract(String, String),
}

/// A loaded, optimised model: one per file, shared by every worker.
#[derive(Debug)]
pub struct QModel {
    label: String,
    algo: String,
    plan: Arc<TypedRunnableModel>,
    norm: Normalisation,
    metadata: Vec<(String, String)>,
}

impl QModel {
    /// Loads a model from its bytes (the caller reads the file: the policy core does no I/O);
    /// `label` names it in errors.
    pub fn from_bytes(bytes: &[u8], scenario: &Scenario, label: &str) -> Result<Self, ModelError> {
        let proto = pb::ModelProto::decode(bytes)
            .map_err(|e| ModelError::Invalid(label.into(), format!("not an ONNX model: {e}")))?;
        let metadata: Vec<(String, String)> = proto
            .metadata_props
            .iter()
            .map(|e| (e.key.clone(), e.value.clone()))
            .collect();
        let get = |k: &str| {
            metadata
                .iter()
                .find(|(a, _)| a == k)
                .map(|(_, v)| v.clone())
        };
        let model_hash = get(KEY_NETWORK_HASH).ok_or_else(|| {
            ModelError::Invalid(
                label.into(),
                format!("metadata key {KEY_NETWORK_HASH} missing"),
            )
        })?;
        let scenario_hash = scenario.network_hash();
        if model_hash != scenario_hash {
            return Err(ModelError::WrongNetwork {
                label: label.into(),
                model_hash,
                scenario_hash,
            });
        }
        let norm =
            Normalisation::from_metadata(get).map_err(|e| ModelError::Invalid(label.into(), e))?;
        let threshold = scenario.handover.sinr_threshold_db;
        if norm.layout != observation::Layout::Paper && norm.threshold_db != threshold {
            return Err(ModelError::Invalid(
                label.into(),
                format!(
                    "the model's observation judges predicted outage against {} dB \
                     (obs.threshold_db), the scenario's handover.sinr_threshold_db is {threshold} \
                     dB: train a model for this threshold or run with the model's",
                    norm.threshold_db
                ),
            ));
        }
        let algo = get(KEY_ALGO).unwrap_or_else(|| "unknown".into());
        let tract_err = |e: TractError| ModelError::Tract(label.into(), format!("{e:#}"));
        let plan = tract_onnx::onnx()
            .model_for_read(&mut std::io::Cursor::new(bytes))
            .map_err(tract_err)?
            .into_optimized()
            .map_err(tract_err)?
            .into_runnable()
            .map_err(tract_err)?;
        Ok(QModel {
            label: label.into(),
            algo,
            plan,
            norm,
            metadata,
        })
    }

    /// The file or label the model came from.
    pub fn label(&self) -> &str {
        &self.label
    }
    /// `dqn` or `ddqn` (from the metadata).
    pub fn algo(&self) -> &str {
        &self.algo
    }
    /// The observation's normalisation the model was trained with.
    pub fn normalisation(&self) -> &Normalisation {
        &self.norm
    }
    /// All metadata properties.
    pub fn metadata(&self) -> &[(String, String)] {
        &self.metadata
    }

    /// A per-worker session (its own tract state, reused across calls).
    pub fn session(self: &Arc<Self>) -> Result<QSession, ModelError> {
        let state = self
            .plan
            .spawn()
            .map_err(|e| ModelError::Tract(self.label.clone(), format!("{e:#}")))?;
        Ok(QSession {
            model: self.clone(),
            state,
        })
    }
}

/// One worker's tract state.
#[derive(Debug)]
pub struct QSession {
    model: Arc<QModel>,
    state: TypedSimpleState,
}

impl QSession {
    /// Q-values of `batch` states (`[batch, dim]` row-major, `dim` the model's observation
    /// width) into `out` (`[batch, 3]`).
    pub fn q_values(
        &mut self,
        states: &[f32],
        batch: usize,
        out: &mut Vec<f32>,
    ) -> Result<(), ModelError> {
        let label = &self.model.label;
        let err = |e: TractError| ModelError::Tract(label.clone(), format!("{e:#}"));
        let input = Tensor::from_shape(&[batch, self.model.norm.dim()], states).map_err(err)?;
        let result = self.state.run(tvec!(input.into())).map_err(err)?;
        let view = result[0].to_plain_array_view::<f32>().map_err(err)?;
        out.clear();
        out.extend(view.iter().copied());
        if out.len() != batch * N_ACTIONS {
            return Err(ModelError::Invalid(
                label.clone(),
                format!(
                    "output has {} values, expected {}",
                    out.len(),
                    batch * N_ACTIONS
                ),
            ));
        }
        Ok(())
    }

    /// The model.
    pub fn model(&self) -> &Arc<QModel> {
        &self.model
    }
}

/// Many learned decisions, one tract call: observations are pushed with the decision to take
/// if inference fails (the caller's fallback), then [`QBatch::decide`] runs the model once over
/// all of them. [`QPolicy::decide`] is a batch of one; the xApp fills one per indication.
#[derive(Debug)]
pub struct QBatch {
    session: QSession,
    features: Vec<f32>,
    queued: Vec<(Observation, Decision)>,
    q: Vec<f32>,
}

impl QBatch {
    /// An empty batch over its own tract state of `model`.
    pub fn new(model: &Arc<QModel>) -> Result<Self, ModelError> {
        Ok(QBatch {
            session: model.session()?,
            features: Vec::new(),
            queued: Vec::new(),
            q: Vec::with_capacity(N_ACTIONS),
        })
    }

    /// The model.
    pub fn model(&self) -> &Arc<QModel> {
        self.session.model()
    }

    /// Queues `obs`, with `fallback` as its decision should inference fail.
    pub fn push(&mut self, obs: Observation, fallback: Decision) {
        self.features.extend_from_slice(obs.state());
        self.queued.push((obs, fallback));
    }

    /// Observations queued.
    pub fn len(&self) -> usize {
        self.queued.len()
    }

    /// Whether nothing is queued.
    pub fn is_empty(&self) -> bool {
        self.queued.is_empty()
    }

    /// Decides every queued observation, in order, into `out` (cleared first), with one model
    /// call, and empties the batch. On an inference error every decision is its fallback and
    /// the error is returned beside them.
    pub fn decide(&mut self, out: &mut Vec<Decision>) -> Result<(), ModelError> {
        out.clear();
        if self.queued.is_empty() {
            return Ok(());
        }
        let result = self
            .session
            .q_values(&self.features, self.queued.len(), &mut self.q);
        out.extend(
            self.queued
                .iter()
                .enumerate()
                .map(|(j, (obs, fallback))| match &result {
                    Ok(()) => observation::decision(
                        observation::argmax(&self.q[j * N_ACTIONS..(j + 1) * N_ACTIONS]),
                        obs,
                    ),
                    Err(_) => *fallback,
                }),
        );
        self.features.clear();
        self.queued.clear();
        result
    }
}

/// A learned policy: greedy in the model's Q-values, with A3 as the fallback when inference
/// fails (counted in [`QPolicy::fallbacks`]). Its per-flight state is the look-ahead along the
/// plan and the fallback's timer; its tract state is made on the first [`Policy::decide`], so
/// a caller that only batches ([`Policy::propose`], the xApp) holds none per UAV.
#[derive(Debug)]
pub struct QPolicy {
    name: &'static str,
    model: Arc<QModel>,
    batch: Option<QBatch>,
    fallback: A3,
    fallbacks: u64,
    decided: Vec<Decision>,
    ahead: Option<Lookahead>,
    /// The map-planner whose advice a [`observation::Layout::Map`] model observes.
    map: Option<MapPlanner>,
    last_mapped: Option<bool>,
}

impl QPolicy {
    /// A policy named `name` (`ddqn`, `dqn`, ...) over `model`, with A3 as fallback.
    pub fn new(name: &'static str, model: &Arc<QModel>, fallback: A3) -> Self {
        QPolicy {
            name,
            model: model.clone(),
            batch: None,
            fallback,
            fallbacks: 0,
            decided: Vec::with_capacity(1),
            ahead: None,
            map: None,
            last_mapped: None,
        }
    }

    /// The same, observing the radio map `map` through a map-planner built with `params`
    /// (what a [`observation::Layout::Map`] model reads).
    pub fn with_map(mut self, map: Arc<dyn MapView>, params: &HandoverParams) -> Self {
        self.map = Some(MapPlanner::new(map, params));
        self
    }

    /// Decisions that fell back to A3 so far.
    pub fn fallbacks(&self) -> u64 {
        self.fallbacks
    }

    /// The model.
    pub fn model(&self) -> &Arc<QModel> {
        &self.model
    }

    fn observe(&mut self, m: &Measurement<'_>, ctx: &StepContext) -> Observation {
        let advice = self.map.as_mut().and_then(|p| p.advise(m));
        self.last_mapped = advice.as_ref().map(|a| a.mapped);
        observation::observe(
            m,
            ctx,
            self.model.normalisation(),
            self.ahead.as_ref(),
            advice.as_ref(),
        )
    }

    /// One decision through a batch of one.
    fn infer(&mut self, obs: Observation, fallback: Decision) -> Result<Decision, ModelError> {
        if self.batch.is_none() {
            self.batch = Some(QBatch::new(&self.model)?);
        }
        let batch = self.batch.as_mut().expect("made above");
        batch.push(obs, fallback);
        batch.decide(&mut self.decided)?;
        Ok(self.decided.first().copied().unwrap_or(fallback))
    }
}

impl Policy for QPolicy {
    fn name(&self) -> &'static str {
        self.name
    }
    fn needs_prediction(&self) -> bool {
        self.model.normalisation().layout.needs_prediction()
    }
    fn used_map(&self) -> Option<bool> {
        self.last_mapped
    }
    fn reset(&mut self, ctx: &EpisodeContext) -> Result<(), PolicyError> {
        let norm = self.model.normalisation();
        let n = norm.n_cells;
        if n != ctx.n_cells {
            return Err(PolicyError::BadContext {
                policy: self.name,
                message: format!("model trained for {n} cells, scenario has {}", ctx.n_cells),
            });
        }
        self.ahead = None;
        if norm.layout == observation::Layout::Map {
            match self.map.as_mut() {
                Some(p) => p.reset(ctx)?,
                None => {
                    return Err(PolicyError::BadContext {
                        policy: self.name,
                        message: "the model observes the radio map, and none was given".into(),
                    });
                }
            }
        }
        if norm.layout.needs_prediction() {
            let p = &ctx.predicted_sinr_db;
            if p.steps() != ctx.plan.len() || p.n_cells() != n {
                return Err(PolicyError::BadContext {
                    policy: self.name,
                    message: format!(
                        "the model reads the prediction along the plan, which has {} steps x {} \
                         cells for a plan of {} steps",
                        p.steps(),
                        p.n_cells(),
                        ctx.plan.len()
                    ),
                });
            }
            self.ahead = Lookahead::when_needed(p, norm);
        }
        self.fallback.reset(ctx)
    }
    fn decide(&mut self, m: &Measurement<'_>, ctx: &StepContext) -> Decision {
        let fallback = self.fallback.decide(m, ctx);
        let obs = self.observe(m, ctx);
        match self.infer(obs, fallback) {
            Ok(d) => d,
            Err(e) => {
                if self.fallbacks == 0 {
                    tracing::warn!("{}: inference failed, falling back to a3: {e}", self.name);
                }
                self.fallbacks += 1;
                fallback
            }
        }
    }
    /// The observation, for the caller's batch; the caller brings the fallback (the xApp runs
    /// A3 on every report of every UAV, planned or not).
    fn propose(&mut self, m: &Measurement<'_>, ctx: &StepContext) -> Proposal {
        Proposal::Infer(self.observe(m, ctx))
    }
}
