//! The learning pipeline end to end on a small budget: reproducible weights, the global model
//! is the average, fine-tuning leaves the frozen layers alone, and the exported model serves
//! the same Q-values through tract.

use std::sync::Arc;

use uav_handover::learn::averaging::average;
use uav_handover::learn::env::RewardKind;
use uav_handover::learn::onnx;
use uav_handover::learn::pipeline::{self, FineTune, TrainOptions};
use uav_handover::learn::qnet::Workspace;
use uav_handover::learn::trainer::{Algo, Hyper};
use uav_handover::policy::ddqn::QModel;
use uav_handover::scenario::{Preset, Scenario};

fn options(algo: Algo) -> TrainOptions {
    let mut scenario = Scenario::default_scenario();
    scenario.radio.preset = Preset::Paper;
    let mut hyper = Hyper::defaults(algo);
    hyper.episodes = 2;
    hyper.learning_starts = 200;
    hyper.train_freq = 8;
    TrainOptions {
        world_seed: 1,
        worlds: 1,
        scenario,
        hyper,
        paths: vec![0, 1],
        fine_tune: FineTune::new(vec![8], 1),
        reward: RewardKind::Cost,
        flight_seed: 0,
        seed: 3,
        sync_every: 0,
        select_every: 0,
        familiarity: uav_handover::learn::pipeline::DEFAULT_FAMILIARITY.to_vec(),
    }
}

#[test]
fn the_same_command_gives_the_same_weights() {
    let o = options(Algo::Ddqn);
    let a = pipeline::run(&o, &|_| {}).unwrap();
    let b = pipeline::run(&o, &|_| {}).unwrap();
    assert_eq!(a.global, b.global);
    assert_eq!(
        a.finetuned.as_ref().unwrap().0,
        b.finetuned.as_ref().unwrap().0
    );
    let mut o2 = o.clone();
    o2.hyper.seed = 4;
    let c = pipeline::run(&o2, &|_| {}).unwrap();
    assert_ne!(a.global, c.global);
}

#[test]
fn training_in_two_worlds_is_reproducible_and_learns_from_the_second_world() {
    // The paper preset has no world fields (every world is the same): use the realistic one.
    let mut one = options(Algo::Ddqn);
    one.scenario.radio.preset = Preset::ThreeGppUmi;
    let mut two = one.clone();
    two.worlds = 2;
    let a = pipeline::run(&two, &|_| {}).unwrap();
    let b = pipeline::run(&two, &|_| {}).unwrap();
    assert_eq!(a.global, b.global);
    // Episode 1 of each path flew world 2 instead of world 1.
    let c = pipeline::run(&one, &|_| {}).unwrap();
    assert_ne!(a.global, c.global);
    let mut none = one.clone();
    none.worlds = 0;
    let err = pipeline::run(&none, &|_| {}).unwrap_err().to_string();
    assert!(err.contains("--worlds"), "{err}");
}

#[test]
fn global_is_the_average_and_fine_tuning_keeps_the_frozen_layers() {
    let out = pipeline::run(&options(Algo::Dqn), &|_| {}).unwrap();
    let models: Vec<_> = out.individual.iter().map(|(_, m, _)| m.clone()).collect();
    assert_eq!(average(&models).unwrap(), out.global);
    assert_ne!(models[0], models[1], "paths train to different weights");
    let (ft, curve) = out.finetuned.unwrap();
    assert_eq!(curve.len(), 1);
    assert_eq!(ft.layers[0], out.global.layers[0]);
    assert_eq!(ft.layers[1], out.global.layers[1]);
    assert_ne!(ft.layers[3], out.global.layers[3]);
    assert_eq!(out.similarity.len(), 2);
    assert!(
        out.similarity
            .iter()
            .all(|s| s.cosine_before > 0.0 && s.cosine_after.is_some())
    );
}

/// A global model exported to ONNX serves through tract what the Rust forward pass computes:
/// the DDQN's Q-values, and the PPO actor's logits (under the same output, `q_values`).
#[test]
fn an_exported_global_model_serves_its_outputs_through_tract() {
    for (algo, o) in [
        (Algo::Ddqn, options(Algo::Ddqn)),
        (Algo::Ppo, pg_options(Algo::Ppo)),
    ] {
        let out = pipeline::run(&o, &|_| {}).unwrap();
        let md = onnx::metadata(&o.scenario, algo, "global", &o.hyper, "test", "none");
        let bytes = onnx::to_onnx_bytes(&out.global, &md);
        let model = Arc::new(QModel::from_bytes(&bytes, &o.scenario, "t").unwrap());
        assert_eq!(model.algo(), algo.as_str());
        let x = [
            0.1f32, -0.2, 0.8, 0.1, -0.2, 0.8, 0.3, -0.1, -0.4, 0.5, 0.0, 1.0, 0.5,
        ];
        let mut q = Vec::new();
        model.session().unwrap().q_values(&x, 1, &mut q).unwrap();
        let rust = out.global.q_values(&x, &mut Workspace::default());
        for k in 0..3 {
            assert!(
                (q[k] - rust[k]).abs() <= 1e-5,
                "{algo:?}: {q:?} vs {rust:?}"
            );
        }
    }
}

#[test]
fn synchronised_averaging_is_reproducible_and_ends_in_the_average() {
    let mut o = options(Algo::Ddqn);
    o.sync_every = 1;
    o.fine_tune = FineTune::none();
    let a = pipeline::run(&o, &|_| {}).unwrap();
    let b = pipeline::run(&o, &|_| {}).unwrap();
    assert_eq!(a.global, b.global);
    let models: Vec<_> = a.individual.iter().map(|(_, m, _)| m.clone()).collect();
    assert_eq!(average(&models).unwrap(), a.global);
    let single = pipeline::run(&options(Algo::Ddqn), &|_| {}).unwrap();
    assert_ne!(single.global, a.global, "rounds change the result");
}

/// PPO or A2C on the small budget, with rollouts short enough to learn within it.
fn pg_options(algo: Algo) -> TrainOptions {
    let mut o = options(algo);
    if let Some(pg) = o.hyper.pg.as_mut() {
        pg.n_steps = pg.n_steps.min(256);
    }
    o
}

#[test]
fn ppo_and_a2c_run_the_pipeline_with_the_same_weights_on_one_thread_and_two() {
    for algo in [Algo::Ppo, Algo::A2c] {
        let o = pg_options(algo);
        let pool = |n| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .unwrap()
        };
        let one = pool(1).install(|| pipeline::run(&o, &|_| {}).unwrap());
        let two = pool(2).install(|| pipeline::run(&o, &|_| {}).unwrap());
        assert_eq!(one.global, two.global, "{algo:?}");
        let (ft1, curve) = one.finetuned.unwrap();
        assert_eq!(ft1, two.finetuned.unwrap().0, "{algo:?}");
        // The actor is averaged, fine-tuned with its lower layers frozen, and logs entropy.
        let models: Vec<_> = one.individual.iter().map(|(_, m, _)| m.clone()).collect();
        assert_eq!(average(&models).unwrap(), one.global);
        assert_eq!(ft1.layers[0], one.global.layers[0]);
        assert_ne!(
            ft1.layers[3], one.global.layers[3],
            "{algo:?} fine-tuning learned"
        );
        for l in one.individual.iter().flat_map(|(_, _, c)| c).chain(&curve) {
            assert!(
                l.entropy > 0.0 && l.entropy <= 3f64.ln() + 1e-9,
                "{algo:?} entropy {}",
                l.entropy
            );
            assert!(l.value_loss.is_finite() && l.approx_kl.is_finite(), "{l:?}");
        }
        let mut o2 = o.clone();
        o2.hyper.seed = 4;
        assert_ne!(pipeline::run(&o2, &|_| {}).unwrap().global, one.global);
    }
}

#[test]
fn the_rl_comparison_reports_every_learner_over_its_seeds() {
    use uav_handover::learn::compare::{self, CompareOptions};
    let mut base = options(Algo::Ddqn);
    base.paths = vec![0];
    base.fine_tune = FineTune::none();
    base.reward = RewardKind::Paper;
    let mut o = CompareOptions {
        base,
        algos: vec![Algo::Dqn, Algo::Ddqn, Algo::Ppo, Algo::A2c],
        seeds: vec![0, 1],
        tuned: false,
        held_out: vec![8],
        held_out_flights: 1,
    };
    let c = compare::run(&o, &|_, _, _| {}).unwrap();
    assert_eq!(c.runs.len(), 8);
    assert_eq!(c.summary.len(), 4);
    assert!(c.runs.iter().all(|r| r.curve.len() == 2));
    // Never handing over is what a collapsed learner converges to: no handover, some outage.
    assert_eq!(c.stay_held_out.handovers, 0.0);
    assert!(c.stay_reward <= 0.0);
    // DQN's behaviour entropy falls with epsilon (uniform at first, ln 3), to epsilon 0.01's.
    let dqn = c.runs.iter().find(|r| r.algo == Algo::Dqn).unwrap();
    assert!(
        dqn.curve[0].entropy > dqn.curve[1].entropy,
        "{:?}",
        dqn.curve
    );
    assert!(
        (dqn.curve[1].entropy - 0.045).abs() < 0.01,
        "{:?}",
        dqn.curve
    );
    for r in &c.runs {
        assert!(
            r.curve
                .iter()
                .all(|e| e.entropy > 0.0 && e.entropy <= 3f64.ln() + 1e-9),
            "{:?}",
            r.curve
        );
    }
    // The tuned recipe reruns PPO and A2C only and shares the value-based runs.
    o.tuned = true;
    o.algos = vec![Algo::Ppo, Algo::A2c];
    let mut t = compare::run(&o, &|_, _, _| {}).unwrap();
    assert_eq!(t.runs.len(), 4);
    t.merge_value_based(&c);
    assert_eq!(t.runs.len(), 8);
    let order: Vec<Algo> = t.summary.iter().map(|s| s.algo).collect();
    assert_eq!(order, vec![Algo::Dqn, Algo::Ddqn, Algo::Ppo, Algo::A2c]);
    let csv = compare::to_csv(&t);
    assert_eq!(csv.lines().count(), 1 + 8 * 2);
}
