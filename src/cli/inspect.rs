//! `uav-handover inspect`: what is in a model file, and (for independent cross-checks) its
//! Q-values on random states, computed by tract.

use std::path::PathBuf;
use std::sync::Arc;

use anyhow::{Context, Result};
use clap::Args;
use rand::Rng;
use serde_json::json;

use uav_handover::policy::observation::N_ACTIONS;
use uav_handover::rng::{Purpose, stream};

use super::common::{ScenarioArgs, load_model, write_file};

/// Flags of `inspect`.
#[derive(Args, Debug)]
pub struct InspectArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// The ONNX model.
    #[arg(long, value_name = "FILE")]
    model: PathBuf,
    /// Also evaluate the model on this many random states (uniform in [-1.5, 1.5]).
    #[arg(long, default_value_t = 0)]
    qvalues: usize,
    /// Write metadata, states and Q-values as JSON to this file.
    #[arg(long, value_name = "FILE")]
    json: Option<PathBuf>,
}

/// Runs `inspect`.
pub fn run(a: InspectArgs) -> Result<()> {
    let scenario = a.scenario.load()?;
    let model = Arc::new(load_model(&a.model, &scenario)?);
    println!(
        "{}: {} model, tract-optimised",
        a.model.display(),
        model.algo()
    );
    for (k, v) in model.metadata() {
        let v = if v.chars().count() > 120 {
            format!("{}...", v.chars().take(117).collect::<String>())
        } else {
            v.clone()
        };
        println!("  {k} = {v}");
    }
    let dim = model.normalisation().dim();
    let mut states = Vec::new();
    let mut q = Vec::new();
    if a.qvalues > 0 {
        let mut rng = stream(Purpose::Other, &[0x696e_7370]);
        states = (0..a.qvalues * dim)
            .map(|_| rng.random_range(-1.5f32..1.5))
            .collect();
        model
            .session()?
            .q_values(&states, a.qvalues, &mut q)
            .context("running the model")?;
        println!(
            "q-values of {} random states computed (first: {:?})",
            a.qvalues,
            &q[..N_ACTIONS.min(q.len())]
        );
    }
    if let Some(p) = &a.json {
        let doc = json!({
            "model": a.model,
            "metadata": model.metadata().iter().map(|(k, v)| (k.clone(), v.clone())).collect::<std::collections::BTreeMap<_, _>>(),
            "states": states.chunks(dim).collect::<Vec<_>>(),
            "q_values": q.chunks(N_ACTIONS).collect::<Vec<_>>(),
        });
        write_file(p, serde_json::to_string(&doc)?.as_bytes())?;
    }
    Ok(())
}
