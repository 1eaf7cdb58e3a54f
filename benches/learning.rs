//! Criterion benchmarks of learning and inference: one DDQN training step (batch 64: forward
//! on s and s', double-DQN target, Huber loss, backward, Adam), the acting forward pass
//! (batch 1), one tract decision at batch 1 and 64, and tract's batch-1 floor
//! (`tract_floor/*`).
//!
//! Run: `cargo bench --bench learning`.

use std::hint::black_box;
use std::sync::Arc;

use criterion::{Criterion, criterion_group, criterion_main};
use rand::Rng;
use tract_onnx::prelude::*;
use uav_handover::learn::onnx;
use uav_handover::learn::qnet::{Adam, Grads, QNet, Workspace, huber};
use uav_handover::learn::trainer::{Algo, Hyper};
use uav_handover::policy::ddqn::QModel;
use uav_handover::policy::observation::{N_ACTIONS, OBS_DIM, argmax};
use uav_handover::rng::{Purpose, stream};
use uav_handover::scenario::Scenario;

fn training_step(c: &mut Criterion) {
    let h = Hyper::defaults(Algo::Ddqn);
    let mut rng = stream(Purpose::Other, &[1]);
    let mut online = QNet::new(&h.sizes(), &mut rng);
    let target = online.clone();
    let mut adam = Adam::new(&online, h.lr);
    let b = h.batch;
    let s: Vec<f32> = (0..b * OBS_DIM)
        .map(|_| rng.random_range(-1.0..1.0))
        .collect();
    let s2: Vec<f32> = (0..b * OBS_DIM)
        .map(|_| rng.random_range(-1.0..1.0))
        .collect();
    let a: Vec<usize> = (0..b).map(|_| rng.random_range(0..N_ACTIONS)).collect();
    let (mut ws, mut ws2, mut g, mut dl) = (
        Workspace::default(),
        Workspace::default(),
        Grads::default(),
        Vec::new(),
    );
    c.bench_function("ddqn_train_step/batch_64", |bench| {
        bench.iter(|| {
            let qo = online.forward(&s2, b, &mut ws).to_vec();
            let qt = target.forward(&s2, b, &mut ws2);
            let y: Vec<f32> = (0..b)
                .map(|j| {
                    -1.0 + 0.99
                        * qt[j * N_ACTIONS + argmax(&qo[j * N_ACTIONS..(j + 1) * N_ACTIONS])]
                })
                .collect();
            let q = online.forward(&s, b, &mut ws);
            let taken: Vec<f32> = (0..b).map(|j| q[j * N_ACTIONS + a[j]]).collect();
            huber(&taken, &y, &mut dl);
            let mut d = vec![0.0; b * N_ACTIONS];
            for j in 0..b {
                d[j * N_ACTIONS + a[j]] = dl[j];
            }
            online.backward(&s, b, &d, &mut ws, &mut g);
            adam.step(&mut online, &g, 0);
            black_box(&online);
        })
    });
    let x: Vec<f32> = s[..OBS_DIM].to_vec();
    c.bench_function("qnet_forward/batch_1", |bench| {
        bench.iter(|| black_box(online.q_values(&x, &mut ws)))
    });
}

fn tract_decision(c: &mut Criterion) {
    let s = Scenario::default_scenario();
    let h = Hyper::defaults(Algo::Ddqn);
    let net = QNet::new(&h.sizes(), &mut stream(Purpose::Other, &[2]));
    let md = onnx::metadata(&s, Algo::Ddqn, "bench", &h, "bench", "none");
    let model = Arc::new(
        QModel::from_bytes(&onnx::to_onnx_bytes(&net, &md), &s, "bench").expect("valid model"),
    );
    let mut session = model.session().expect("session");
    let mut rng = stream(Purpose::Other, &[3]);
    let mut out = Vec::new();
    for batch in [1usize, 64] {
        let x: Vec<f32> = (0..batch * OBS_DIM)
            .map(|_| rng.random_range(-1.0..1.0))
            .collect();
        c.bench_function(&format!("tract_decision/batch_{batch}"), |bench| {
            bench.iter(|| {
                session.q_values(&x, batch, &mut out).expect("inference");
                black_box(&out);
            })
        });
    }
}

/// Where tract's batch-1 floor lies: the shipped shape with a fixed `[1, 13]` input (tract
/// then plans matrix-vector products), and a one-`Gemm` model (13 -> 3, 39 multiply-adds)
/// whose time is all tract's per-call cost: input tensor, plan walk, output values.
fn tract_floor(c: &mut Criterion) {
    let h = Hyper::defaults(Algo::Ddqn);
    let mut rng = stream(Purpose::Other, &[4]);
    let x: Vec<f32> = (0..OBS_DIM).map(|_| rng.random_range(-1.0..1.0)).collect();
    let shapes: [(&str, Vec<usize>); 2] = [
        ("shipped_shape_fixed_batch_1", h.sizes()),
        ("one_gemm_13x3_fixed_batch_1", vec![OBS_DIM, N_ACTIONS]),
    ];
    for (name, sizes) in shapes {
        let net = QNet::new(&sizes, &mut rng);
        let s = Scenario::default_scenario();
        let md = onnx::metadata(&s, Algo::Ddqn, "bench", &h, "bench", "none");
        let bytes = onnx::to_onnx_bytes(&net, &md);
        let plan = tract_onnx::onnx()
            .model_for_read(&mut std::io::Cursor::new(bytes))
            .and_then(|m| m.with_input_fact(0, f32::fact([1, OBS_DIM]).into()))
            .and_then(|m| m.into_optimized())
            .and_then(|m| m.into_runnable())
            .expect("the bench's model loads");
        let mut state = plan.spawn().expect("state");
        c.bench_function(&format!("tract_floor/{name}"), |bench| {
            bench.iter(|| {
                let input = Tensor::from_shape(&[1, OBS_DIM], &x).expect("shape");
                let out = state.run(tvec!(input.into())).expect("inference");
                black_box(
                    out[0]
                        .to_plain_array_view::<f32>()
                        .map(|v| v.iter().sum::<f32>())
                        .unwrap_or(0.0),
                );
            })
        });
    }
}

criterion_group!(benches, training_step, tract_decision, tract_floor);
criterion_main!(benches);
