//! Criterion benchmarks of the simulator's hot paths: one channel step (the world evaluated at
//! one position, then SINR) for 5 and for 100 cells, one flight realisation per step, one
//! decision of each policy, and the radio map's per-report cost (de-filter and map one report,
//! what the xApp does for every KPM report) and a map-planner reset on a mapped plan.
//!
//! Run: `cargo bench --bench simulation`. Compare figures within one run; these machines are
//! shared and noisy.

use std::hint::black_box;
use std::sync::Arc;

use criterion::{Criterion, criterion_group, criterion_main};
use uav_handover::geometry::Position;
use uav_handover::policy::{self, Artefacts, EpisodeContext, Measurement, PolicyKind, StepContext};
use uav_handover::radio::{Channel, sinr_db};
use uav_handover::scenario::{Cell, Scenario};

fn scenario_with_cells(n: usize) -> Scenario {
    let mut s = Scenario::default_scenario();
    if n != s.cells.len() {
        let side = (n as f64).sqrt().ceil() as usize;
        s.cells = (0..n)
            .map(|i| Cell {
                name: format!("bs-{i}"),
                x_m: 100.0 + 1800.0 * (i % side) as f64 / (side - 1).max(1) as f64,
                y_m: 100.0 + 1800.0 * (i / side) as f64 / (side - 1).max(1) as f64,
                height_m: None,
                tx_power_dbm: 45.0,
                nr_cgi: None,
            })
            .collect();
    }
    s
}

fn channel_step(c: &mut Criterion) {
    for n in [5usize, 100] {
        let s = scenario_with_cells(n);
        let ch = Channel::new(&s, 1);
        let mut rx = vec![0.0; n];
        let mut sinr = vec![0.0; n];
        let mut x = 0.0;
        c.bench_function(&format!("channel_step/{n}_cells"), |b| {
            b.iter(|| {
                x = (x + 1.0) % 2000.0;
                ch.rx_power_dbm(&Position::new(x, 1000.0, 25.0), &mut rx);
                sinr_db(&rx, -100.0, &mut sinr);
                black_box(&sinr);
            })
        });
    }
    // One flight over a precomputed world, per step (measurement noise, L3 filter, SINR).
    let s = Scenario::default_scenario();
    let ch = Channel::new(&s, 1);
    let plan = &uav_handover::flight::generate(&s, 0)[8];
    let positions = plan.sample(s.uav.step_s);
    let world = ch.world_along(&positions);
    let steps = positions.len() as u64;
    let mut g = c.benchmark_group("realise");
    g.throughput(criterion::Throughput::Elements(steps));
    g.bench_function("flight_over_path_8_per_step", |b| {
        let mut e = 0;
        b.iter(|| {
            e += 1;
            black_box(ch.realise(&world, &positions, [0, 8, e, 0]));
        })
    });
    g.finish();
}

fn policy_decision(c: &mut Criterion) {
    let s = Scenario::default_scenario();
    let ch = Channel::new(&s, 1);
    let plan = &uav_handover::flight::generate(&s, 0)[8];
    let positions: Arc<[Position]> = plan.sample(s.uav.step_s).into();
    let world = ch.world_along(&positions);
    let real = ch.realise(&world, &positions, [0, 8, 0, 0]);
    let ctx = EpisodeContext {
        n_cells: ch.n_cells(),
        params: s.handover_params(),
        plan: positions.clone(),
        predicted_sinr_db: Arc::new(ch.expected_sinr(&world)),
        realised_sinr_db: Some(Arc::new(real.true_sinr_db.clone())),
    };
    let steps = positions.len();
    for kind in PolicyKind::baselines() {
        let name = kind.as_str();
        let mut p = policy::build(kind, &ctx.params, &Artefacts::none()).expect("known policy");
        p.reset(&ctx).expect("context fits");
        let mut t = 0usize;
        c.bench_function(&format!("decide/{name}"), |b| {
            b.iter(|| {
                t = (t + 1) % (steps - 1);
                let m = Measurement {
                    step: t,
                    serving: 2,
                    sinr_db: real.reported_sinr_db.row(t),
                };
                let sc = StepContext {
                    step: t,
                    position: positions[t],
                    next_position: positions[t + 1],
                };
                black_box(p.decide(&m, &sc))
            })
        });
    }
    c.bench_function("reset/planner_dp_path_8", |b| {
        let mut p = policy::build_named("planner", &ctx.params).expect("known policy");
        b.iter(|| p.reset(black_box(&ctx)))
    });
}

fn radio_map(c: &mut Criterion) {
    use uav_handover::radio::map::{MapView, RadioMap, ReportFeed};
    let s = Scenario::default_scenario();
    let ch = Channel::new(&s, 1);
    let plans = uav_handover::flight::generate(&s, 0);
    // A map of all ten paths, one flight each (~30 k squares), as a warm xApp would hold.
    let mut map = RadioMap::new(s.map.clone(), ch.n_cells(), s.network_hash());
    let mut flights = Vec::new();
    for plan in &plans {
        let positions: Vec<Position> = plan.sample(s.uav.step_s);
        let world = ch.world_along(&positions);
        let real = ch.realise(&world, &positions, [0, plan.id as u64, 0, 0]);
        map.add_flight(&positions, &real.reported_sinr_db, s.radio.l3_filter_k);
        flights.push((positions, real.reported_sinr_db));
    }
    let (positions, reported) = &flights[8];
    let steps = positions.len();
    let mut feed = ReportFeed::new(s.radio.l3_filter_k, ch.n_cells());
    let mut t = 0usize;
    c.bench_function("map/report_defilter_and_add", |b| {
        b.iter(|| {
            t = (t + 1) % steps;
            if let Some(m) = feed.push(t, reported.row(t)) {
                let m = m.to_vec();
                black_box(map.add(&positions[t], &m));
            }
        })
    });
    // What a replica's map base costs (`replica::map`): the whole map written as JSON under
    // the map's lock, and read back by a replica that starts (~30 k squares of 5 cells).
    let json = map.to_json();
    eprintln!(
        "map: {} squares, {} bytes of JSON ({:.0} a cell)",
        map.squares(),
        json.len(),
        json.len() as f64 / (map.squares() * ch.n_cells()) as f64
    );
    c.bench_function("map/clone_30k_squares", |b| {
        b.iter(|| black_box(map.clone().squares()))
    });
    c.bench_function("map/to_json_30k_squares", |b| {
        b.iter(|| black_box(map.to_json().len()))
    });
    c.bench_function("map/from_json_30k_squares", |b| {
        b.iter(|| black_box(RadioMap::from_json(&json, None).map(|m| m.squares())))
    });
    let map: Arc<dyn MapView> = Arc::new(map);
    let mut ctx_params = s.handover_params();
    ctx_params.l3_filter_k = s.radio.l3_filter_k;
    let artefacts = Artefacts {
        radio_map: Some(map),
        ..Artefacts::none()
    };
    let plan: Arc<[Position]> = positions.clone().into();
    let world = ch.world_along(&plan);
    let ctx = EpisodeContext {
        n_cells: ch.n_cells(),
        params: ctx_params.clone(),
        plan,
        predicted_sinr_db: Arc::new(ch.expected_sinr(&world)),
        realised_sinr_db: None,
    };
    let mut p = policy::build(PolicyKind::MapPlanner, &ctx_params, &artefacts).expect("builds");
    c.bench_function("reset/map_planner_path_8", |b| {
        b.iter(|| p.reset(black_box(&ctx)))
    });
}

criterion_group!(benches, channel_step, policy_decision, radio_map);
criterion_main!(benches);
