//! One UAV, one path, one policy.
//!
//! At step `t` the UAV is served by `s_t`; the KPIs count the true SINR of `s_t`; the policy sees
//! the L3-filtered report of step `t` and its decision sets `s_(t+1)`. The initial cell is the
//! strongest reported at step 0, the same for every policy.

use crate::policy::{
    CellId, Decision, EpisodeContext, Measurement, Policy, PolicyError, StepContext,
};
use crate::series::Series;
use crate::sim::kpis::{KpiCounter, Kpis};

/// Why an episode could not be run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// The policy refused the episode.
    #[error(transparent)]
    Policy(#[from] PolicyError),
    /// The policy commanded a handover to the cell already serving.
    #[error("policy `{policy}` commanded a handover to its serving cell {cell} at step {step}")]
    HandoverToServing {
        /// Policy name.
        policy: &'static str,
        /// Step.
        step: usize,
        /// The serving cell.
        cell: CellId,
    },
    /// The policy named a cell that does not exist.
    #[error("policy `{policy}` commanded a handover to unknown cell {cell} at step {step}")]
    UnknownCell {
        /// Policy name.
        policy: &'static str,
        /// Step.
        step: usize,
        /// The cell named.
        cell: CellId,
    },
}

/// What an episode produced.
#[derive(Debug, Clone)]
pub struct EpisodeOutcome {
    /// The KPIs.
    pub kpis: Kpis,
    /// The serving cell at every step, when recording was asked for.
    pub serving: Option<Vec<CellId>>,
}

/// The strongest reported cell at the first step: the initial attachment.
pub fn initial_cell(reported: &Series) -> CellId {
    let row = reported.row(0);
    (0..row.len())
        .max_by(|&a, &b| row[a].total_cmp(&row[b]).then(b.cmp(&a)))
        .unwrap_or(0)
}

/// Runs `policy` over one realisation: `true_sinr` (what outage is judged on) and `reported`
/// (what the policy sees). `ctx` must describe the same plan.
pub fn run(
    policy: &mut dyn Policy,
    ctx: &EpisodeContext,
    true_sinr: &Series,
    reported: &Series,
    record: bool,
) -> Result<EpisodeOutcome, SimError> {
    policy.reset(ctx)?;
    let steps = true_sinr.steps();
    let mut kpi = KpiCounter::new(&ctx.params);
    let mut serving = initial_cell(reported);
    let mut trace = record.then(|| Vec::with_capacity(steps));
    for t in 0..steps {
        kpi.step(true_sinr.at(t, serving));
        if let Some(tr) = trace.as_mut() {
            tr.push(serving);
        }
        if t + 1 == steps {
            break;
        }
        let m = Measurement {
            step: t,
            serving,
            sinr_db: reported.row(t),
        };
        let here = ctx
            .plan
            .get(t)
            .copied()
            .unwrap_or_else(crate::geometry::Position::origin);
        let next = ctx.plan.get(t + 1).copied().unwrap_or(here);
        let sc = StepContext {
            step: t,
            position: here,
            next_position: next,
        };
        if let Decision::HandoverTo(k) = policy.decide(&m, &sc) {
            let policy_name = policy.name();
            if k == serving {
                return Err(SimError::HandoverToServing {
                    policy: policy_name,
                    step: t,
                    cell: k,
                });
            }
            if k >= true_sinr.n_cells() {
                return Err(SimError::UnknownCell {
                    policy: policy_name,
                    step: t,
                    cell: k,
                });
            }
            kpi.handover(t + 1, serving, k);
            serving = k;
        }
    }
    Ok(EpisodeOutcome {
        kpis: kpi.finish(),
        serving: trace,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::policy::{self, PolicyKind, testutil};
    use proptest::prelude::*;
    use std::sync::Arc;

    /// A random trace: a smooth random walk per cell plus noise in the reports.
    fn random_trace(seed: u64, steps: usize, cells: usize) -> (Series, Series) {
        use rand::Rng;
        let mut rng = crate::rng::stream(crate::rng::Purpose::Other, &[seed]);
        let mut level: Vec<f64> = (0..cells).map(|_| rng.random_range(-15.0..10.0)).collect();
        let mut truth = Series::zeros(steps, cells);
        let mut rep = Series::zeros(steps, cells);
        for t in 0..steps {
            for (k, l) in level.iter_mut().enumerate() {
                *l = (*l + rng.random_range(-1.5..1.5)).clamp(-25.0, 20.0);
                truth.row_mut(t)[k] = *l;
                rep.row_mut(t)[k] = *l + rng.random_range(-2.0..2.0);
            }
        }
        (truth, rep)
    }

    fn ctx_for(truth: &Series, rep: &Series) -> EpisodeContext {
        let mut ctx = testutil::context(rep, testutil::params());
        ctx.realised_sinr_db = Some(Arc::new(truth.clone()));
        ctx
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        #[test]
        fn oracle_cost_is_never_above_any_other_policy(seed in 0u64..10_000, cells in 2usize..6) {
            let (truth, rep) = random_trace(seed, 400, cells);
            let ctx = ctx_for(&truth, &rep);
            let mut oracle = policy::build_named("oracle", &ctx.params).unwrap();
            let best = run(oracle.as_mut(), &ctx, &truth, &rep, false).unwrap().kpis.cost;
            for kind in PolicyKind::baselines() {
                let mut p = policy::build(kind, &ctx.params, &policy::Artefacts::none()).unwrap();
                let c = run(p.as_mut(), &ctx, &truth, &rep, false).unwrap().kpis.cost;
                prop_assert!(best <= c + 1e-9, "oracle {best} > {kind} {c}");
            }
        }

        #[test]
        fn no_policy_ever_hands_over_to_its_serving_cell(seed in 0u64..10_000, cells in 2usize..6) {
            let (truth, rep) = random_trace(seed, 300, cells);
            let ctx = ctx_for(&truth, &rep);
            for kind in PolicyKind::baselines() {
                let mut p = policy::build(kind, &ctx.params, &policy::Artefacts::none()).unwrap();
                prop_assert!(run(p.as_mut(), &ctx, &truth, &rep, false).is_ok(), "{kind}");
            }
        }
    }

    #[test]
    fn oracle_without_the_future_is_refused() {
        let (truth, rep) = random_trace(1, 50, 3);
        let mut ctx = ctx_for(&truth, &rep);
        ctx.realised_sinr_db = None;
        let mut o = policy::build_named("oracle", &ctx.params).unwrap();
        assert!(matches!(
            run(o.as_mut(), &ctx, &truth, &rep, false),
            Err(SimError::Policy(PolicyError::NeedsFuture(_)))
        ));
    }

    #[test]
    fn the_oracle_reaches_its_programme_cost() {
        let (truth, rep) = random_trace(7, 500, 4);
        let ctx = ctx_for(&truth, &rep);
        let s0 = initial_cell(&rep);
        let p = &ctx.params;
        let dp = policy::dp::CostToGo::solve(&truth, p.sinr_threshold_db, p.alpha, p.beta);
        let mut o = policy::build_named("oracle", p).unwrap();
        let k = run(o.as_mut(), &ctx, &truth, &rep, false).unwrap().kpis;
        assert_eq!(k.cost, dp.cost_from(0, s0));
    }
}
