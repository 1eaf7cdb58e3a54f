//! What an emulation reports: per-UAV ground truth, the xApp's counters read back and compared,
//! throughput and latency, and the ground-truth table.

use std::collections::HashMap;

use serde::Serialize;

use crate::sim::kpis::Kpis;
use crate::wire::metric_names as names;
use crate::wire::prometheus::sample;

use super::options::EmulatorOptions;

/// One UAV's ground truth.
#[derive(Debug, Clone, Serialize)]
pub struct UavOutcome {
    /// UE id.
    pub ue_id: String,
    /// Path flown.
    pub path: usize,
    /// Realisation index.
    pub episode: u64,
    /// KPIs, as the evaluator counts them.
    pub kpis: Kpis,
    /// Serving cell at every step.
    #[serde(skip)]
    pub serving: Vec<usize>,
}

/// The run's result.
#[derive(Debug, Clone, Serialize)]
pub struct EmulatorReport {
    /// The options.
    pub options: EmulatorOptions,
    /// Per UAV.
    pub uavs: Vec<UavOutcome>,
    /// Steps simulated.
    pub steps: usize,
    /// Handovers applied (sum over UAVs).
    pub handovers_applied: u64,
    /// Commands refused, by cause.
    pub commands_refused: HashMap<String, u64>,
    /// UE reports sent.
    pub ue_reports_sent: u64,
    /// Wall time of the flight loop, s.
    pub flight_wall_s: f64,
    /// The xApp's `uav_handover_handover_commands_acknowledged_total` gained during the run.
    pub xapp_acknowledged: f64,
    /// The xApp's failed commands (all causes).
    pub xapp_failed: f64,
    /// The xApp's UE decisions during the run.
    pub xapp_ue_decisions: f64,
    /// UE decisions per second of flight wall time.
    pub ue_decisions_per_s: f64,
    /// Decision latency p50 from the xApp's histogram (over the xApp's lifetime), ms.
    pub decision_latency_p50_ms: Option<f64>,
    /// Decision latency p99, ms.
    pub decision_latency_p99_ms: Option<f64>,
    /// Whether the xApp's counters equal the ground truth.
    pub ground_truth_match: bool,
    /// CPU time of both sides over the flight ([`crate::cpu`]): the xApp's from its
    /// `/metrics`, the emulator's from this process (in one process, `bench` puts each
    /// runtime's threads' instead).
    pub cpu: crate::cpu::CpuBreakdown,
    /// The `/metrics` text read at the end.
    #[serde(skip)]
    pub metrics_text: String,
}

/// The xApp's counters that the emulator compares, read from its `/metrics` text (they live as
/// long as the xApp does: a run compares what changed during it).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Counters {
    /// Handover commands acknowledged.
    pub acknowledged: f64,
    /// Handover commands failed, every cause.
    pub failed: f64,
    /// UE decisions.
    pub decisions: f64,
    /// The xApp's stages' CPU seconds (`decode`, `decide`, `control_encode`).
    pub cpu_stages_s: [f64; 3],
    /// The xApp process's CPU seconds (`None`: not exported).
    pub process_cpu_s: Option<f64>,
}

/// The xApp's timed stages, in [`Counters::cpu_stages_s`]' order.
pub const XAPP_STAGES: [crate::cpu::Stage; 3] = [
    crate::cpu::Stage::XappDecode,
    crate::cpu::Stage::XappDecide,
    crate::cpu::Stage::XappControlEncode,
];

impl Counters {
    /// The counters in `text`.
    pub fn read(text: &str) -> Self {
        let count = |name: &str| sample(text, name).unwrap_or(0.0);
        Counters {
            acknowledged: count(names::HANDOVER_COMMANDS_ACKNOWLEDGED_TOTAL),
            failed: count(names::HANDOVER_COMMANDS_FAILED_TOTAL),
            decisions: count(names::UE_DECISIONS_TOTAL),
            cpu_stages_s: XAPP_STAGES.map(|st| {
                count(&format!(
                    "{}{{stage=\"{}\"}}",
                    names::CPU_SECONDS_TOTAL,
                    st.label()
                ))
            }),
            process_cpu_s: sample(text, names::PROCESS_CPU_SECONDS_TOTAL),
        }
    }

    /// These and `o`'s added (several replicas' counters).
    pub fn plus(self, o: Counters) -> Counters {
        Counters {
            acknowledged: self.acknowledged + o.acknowledged,
            failed: self.failed + o.failed,
            decisions: self.decisions + o.decisions,
            cpu_stages_s: std::array::from_fn(|i| self.cpu_stages_s[i] + o.cpu_stages_s[i]),
            process_cpu_s: match (self.process_cpu_s, o.process_cpu_s) {
                (Some(a), Some(b)) => Some(a + b),
                (a, b) => a.or(b),
            },
        }
    }

    /// What changed since `before`.
    pub fn since(self, before: Counters) -> Counters {
        Counters {
            acknowledged: self.acknowledged - before.acknowledged,
            failed: self.failed - before.failed,
            decisions: self.decisions - before.decisions,
            cpu_stages_s: std::array::from_fn(|i| self.cpu_stages_s[i] - before.cpu_stages_s[i]),
            process_cpu_s: self
                .process_cpu_s
                .zip(before.process_cpu_s)
                .map(|(a, b)| a - b),
        }
    }
}

/// Both sides' CPU over the flight, from the snapshots taken at its start (`stages0`,
/// `process0`, `sides0`: [`crate::cpu`]'s stage counters, this process's CPU, and the sides'
/// threads' when one process holds both) and the xApp's counters `during` it. In one process
/// (`bench`) each side's total is its threads'; else the xApp's is its process's (its
/// `/metrics`) and the emulator's this process's.
pub(crate) fn cpu_breakdown(
    during: &Counters,
    stages0: [u64; 6],
    process0: u64,
    sides0: Option<(Option<u64>, Option<u64>)>,
) -> crate::cpu::CpuBreakdown {
    use crate::cpu::{self, CpuBreakdown, SideCpu, Stage};
    let stages = cpu::stage_ns();
    let secs = |a: u64, b: u64| b.saturating_sub(a) as f64 / 1e9;
    let (xapp_total, emulator_total) = match (sides0, cpu::side_threads_ns()) {
        (Some((x0, e0)), Some((x1, e1))) => (
            x0.zip(x1).map(|(a, b)| secs(a, b)),
            e0.zip(e1).map(|(a, b)| secs(a, b)),
        ),
        _ => (
            during.process_cpu_s,
            Some(secs(process0, cpu::process_ns())),
        ),
    };
    CpuBreakdown {
        decisions: during.decisions,
        xapp: SideCpu {
            total_s: xapp_total,
            stages: XAPP_STAGES
                .iter()
                .zip(during.cpu_stages_s)
                .map(|(st, v)| (st.label().to_string(), v))
                .collect(),
        },
        emulator: SideCpu {
            total_s: emulator_total,
            stages: Stage::ALL
                .into_iter()
                .filter(|st| !st.is_xapp())
                .map(|st| {
                    (
                        st.label().to_string(),
                        secs(stages0[st as usize], stages[st as usize]),
                    )
                })
                .collect(),
        },
    }
}

/// Prints the ground-truth table (mean KPIs per path).
pub fn table(report: &EmulatorReport) -> String {
    let mut by_path: std::collections::BTreeMap<usize, Vec<&Kpis>> = Default::default();
    for u in &report.uavs {
        by_path.entry(u.path).or_default().push(&u.kpis);
    }
    let mut s = String::from("path  uavs  handovers  outage %  ping-pong  rlf      cost\n");
    let mut all: Vec<&Kpis> = Vec::new();
    for (p, ks) in &by_path {
        all.extend(ks.iter().copied());
        s += &row(&p.to_string(), ks);
    }
    s += &row("all", &all);
    s
}

fn row(label: &str, ks: &[&Kpis]) -> String {
    let n = ks.len().max(1) as f64;
    let m = |f: &dyn Fn(&Kpis) -> f64| ks.iter().map(|k| f(k)).sum::<f64>() / n;
    format!(
        "{label:>4}  {:>4}  {:>9.2}  {:>8.2}  {:>9.2}  {:>3.2}  {:>8.1}\n",
        ks.len(),
        m(&|k| k.handovers as f64),
        m(&|k| k.outage_pct),
        m(&|k| k.ping_pongs as f64),
        m(&|k| k.rlf as f64),
        m(&|k| k.cost),
    )
}

/// How many UAVs' ground truth equals `offline` (the offline evaluator's KPIs of the same
/// UAVs, [`super::offline_kpis`]): same handovers and same outage steps.
pub fn agreeing(uavs: &[UavOutcome], offline: &[Kpis]) -> usize {
    uavs.iter()
        .zip(offline)
        .filter(|(u, k)| u.kpis.handovers == k.handovers && u.kpis.outage_steps == k.outage_steps)
        .count()
}
