//! The fleet: which UAV flies what (one assignment rule, shared with the offline twin), each
//! UAV's realisation and ground truth (KPIs counted with the evaluator's code), the handovers
//! accepted and their execution, and the offline evaluator's KPIs for the same UAVs.
//!
//! UAV `u` flies path `paths[u % n]` in realisation `episode + u / n` (the evaluator's stream
//! `(seed, path, episode, 0)`), stopped after `max_steps` when given: with
//! `--ho-delay-steps 0` and `--speed max` a closed-loop run reproduces
//! [`offline_kpis`] exactly.

use std::collections::HashMap;

use crate::e2::{Answer, CellTable, Outcome, UeId, sm};
use crate::flight::FlightPlan;
use crate::policy::{self, Artefacts, PolicyKind};
use crate::radio::map::RadioMap;
use crate::radio::{Channel, Realisation};
use crate::scenario::Scenario;
use crate::sim::episode::{self, initial_cell};
use crate::sim::kpis::{KpiCounter, Kpis};
use crate::sim::prepared::PreparedPath;

use super::EmulatorError;
use super::judge::{Refusal, UeState};
use super::node::ToXapp;
use super::options::EmulatorOptions;
use super::report::UavOutcome;

/// What one UAV flies.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Assignment {
    /// Its E2 UE id: the AMF UE NGAP ID (`1`, `2`, ...).
    pub ue: UeId,
    /// The same in decimal: the UE id of its flight plan.
    pub ue_id: String,
    /// The path flown.
    pub path: usize,
    /// The realisation (episode) index.
    pub episode: u64,
}

/// Which path and realisation every UAV of `o` flies (the one rule, for the emulator and its
/// offline twin alike). `o` must have been validated ([`EmulatorOptions::validate`]).
pub fn assignments(o: &EmulatorOptions) -> Vec<Assignment> {
    let n = o.paths.len().max(1);
    (0..o.uavs)
        .map(|u| Assignment {
            // A UE is named by its AMF UE NGAP ID (1, 2, ...), as E2T reports it.
            ue: 1 + u as UeId,
            ue_id: (1 + u).to_string(),
            path: o.paths[u % n],
            episode: o.episode + (u / n) as u64,
        })
        .collect()
}

/// Every path of `o` prepared in `channel`'s world and stopped after `o.max_steps` (`o`
/// validated against `plans`).
pub fn prepare(
    channel: &Channel,
    plans: &[FlightPlan],
    o: &EmulatorOptions,
    step_s: f64,
) -> HashMap<usize, PreparedPath> {
    let mut prepared = HashMap::new();
    for &p in &o.paths {
        prepared.entry(p).or_insert_with(|| {
            PreparedPath::new(channel, &plans[p], step_s).stopped_after(o.max_steps)
        });
    }
    prepared
}

/// The offline evaluator's KPIs for every UAV of `o`, flown by policy `kind` (built from
/// `artefacts`) on the same world, path, realisation and truncation as the emulator flies it,
/// with the whole plan known to the policy as the xApp knows it.
pub fn offline_kpis(
    scenario: &Scenario,
    o: &EmulatorOptions,
    kind: PolicyKind,
    artefacts: &Artefacts,
) -> Result<Vec<Kpis>, EmulatorError> {
    Ok(offline_episodes(scenario, o, kind, artefacts, false)?
        .into_iter()
        .map(|e| e.kpis)
        .collect())
}

/// [`offline_kpis`] with each UAV's serving cell at every step when `record` (to find where a
/// closed loop first departs from its twin).
pub fn offline_episodes(
    scenario: &Scenario,
    o: &EmulatorOptions,
    kind: PolicyKind,
    artefacts: &Artefacts,
    record: bool,
) -> Result<Vec<episode::EpisodeOutcome>, EmulatorError> {
    let plans = crate::flight::generate(scenario, o.flight_seed);
    o.validate(plans.len())?;
    let params = scenario.handover_params();
    let channel = Channel::new(scenario, o.world_seed);
    let prepared = prepare(&channel, &plans, o, params.step_s);
    let mut out = Vec::with_capacity(o.uavs);
    for a in assignments(o) {
        let pp = &prepared[&a.path];
        let real = pp.realise(&channel, o.seed, a.episode, 0);
        let mut pol = policy::build(kind, &params, artefacts)?;
        // The oracle (the floor of the demo's table) is given the realised future.
        let future = pol
            .needs_future()
            .then(|| std::sync::Arc::new(real.true_sinr_db.clone()));
        let ctx = pp.context(scenario.cells.len(), &params, future);
        let r = episode::run(
            pol.as_mut(),
            &ctx,
            &real.true_sinr_db,
            &real.reported_sinr_db,
            record,
        )?;
        out.push(r);
    }
    Ok(out)
}

/// The radio map an xApp holds after the closed-loop flights of `rounds` (each round's UAVs, in
/// their worlds, paths and realisations as [`assignments`] gives them), every report sent (all
/// steps but the last) mapped
/// from the plan position it was sampled at and de-filtered with `l3_filter_k`: the offline
/// twin of the xApp's online map (which sums exactly, so report order does not matter).
pub fn flown_map(
    scenario: &Scenario,
    rounds: &[EmulatorOptions],
    l3_filter_k: u32,
) -> Result<RadioMap, EmulatorError> {
    let plans = crate::flight::generate(scenario, rounds.first().map_or(0, |o| o.flight_seed));
    let mut map = RadioMap::new(
        scenario.map.clone(),
        scenario.cells.len(),
        scenario.network_hash(),
    );
    for o in rounds {
        o.validate(plans.len())?;
        let channel = Channel::new(scenario, o.world_seed);
        let prepared = prepare(&channel, &plans, o, scenario.uav.step_s);
        for a in assignments(o) {
            let pp = &prepared[&a.path];
            let real = pp.realise(&channel, o.seed, a.episode, 0);
            // A UAV reports every step but its last (nothing is decided after it).
            let reported = pp.steps().saturating_sub(1);
            map.add_flight(
                &pp.positions[..reported],
                &real.reported_sinr_db,
                l3_filter_k,
            );
        }
    }
    Ok(map)
}

/// A command a node accepted: when it takes effect, where to, and how to answer it.
#[derive(Debug, Clone, Copy)]
pub struct Accepted {
    /// The step it takes effect from.
    pub at: usize,
    /// The target cell.
    pub target: usize,
    /// The node it came through (where the acknowledgement goes).
    pub via: usize,
    /// The node's subscription generation it came on.
    pub generation: u32,
    /// The instance id of its pending `Control` call.
    pub instance: u32,
}

/// One UAV in flight.
#[derive(Debug)]
pub struct Uav {
    /// What it flies.
    pub assignment: Assignment,
    /// Steps it flies.
    pub len: usize,
    /// Its realisation: true SINR (ground truth), reports (what its nodes send).
    pub real: Realisation,
    /// The serving cell now.
    pub serving: usize,
    /// Its KPIs so far.
    pub kpi: KpiCounter,
    /// The command accepted and not yet executed.
    pub pending: Option<Accepted>,
    /// Serving cell at every step so far.
    pub trace: Vec<usize>,
}

/// Every UAV, with the cell-to-node layout its reports and commands go through.
#[derive(Debug)]
pub struct Fleet {
    /// The UAVs, in UE id order.
    pub uavs: Vec<Uav>,
    /// UE id to index.
    ue_index: HashMap<UeId, usize>,
    /// The node serving each cell.
    pub node_of_cell: Vec<usize>,
    /// The scenario's cells by NR CGI (what the reports name).
    pub cells: CellTable,
}

impl Fleet {
    /// The fleet of `o` (its assignments realised on `prepared`), with `node_of_cell`.
    pub fn new(
        scenario: &Scenario,
        o: &EmulatorOptions,
        channel: &Channel,
        prepared: &HashMap<usize, PreparedPath>,
        node_of_cell: Vec<usize>,
    ) -> Self {
        let params = scenario.handover_params();
        let uavs: Vec<Uav> = assignments(o)
            .into_iter()
            .map(|a| {
                let real = prepared[&a.path].realise(channel, o.seed, a.episode, 0);
                let len = real.true_sinr_db.steps();
                Uav {
                    assignment: a,
                    len,
                    serving: initial_cell(&real.reported_sinr_db),
                    real,
                    kpi: KpiCounter::new(&params),
                    pending: None,
                    trace: Vec::with_capacity(len),
                }
            })
            .collect();
        let ue_index = uavs
            .iter()
            .enumerate()
            .map(|(i, u)| (u.assignment.ue, i))
            .collect();
        Fleet {
            uavs,
            ue_index,
            node_of_cell,
            cells: CellTable::new(scenario),
        }
    }

    /// The longest flight, steps.
    pub fn total_steps(&self) -> usize {
        self.uavs.iter().map(|u| u.len).max().unwrap_or(0)
    }

    /// The UAV of UE `ue`.
    pub fn index(&self, ue: UeId) -> Option<usize> {
        self.ue_index.get(&ue).copied()
    }

    /// What a node knows of UAV `u` at step `t` (for the [`super::judge`]).
    pub fn ue_state(&self, u: usize, t: usize) -> UeState {
        let uav = &self.uavs[u];
        UeState {
            serving: uav.serving,
            serving_node: self.node_of_cell[uav.serving],
            pending: uav.pending.is_some(),
            flight_over: t + 1 >= uav.len,
        }
    }

    /// Step `t`: counts every flying UAV's ground truth, and files the report each sends at
    /// `t` (every `report_every` steps; none at its last step, where nothing is decided) with
    /// the node serving it.
    pub fn step(&mut self, t: usize, report_every: usize, by_node: &mut [Vec<sm::UeReport>]) {
        let cells = &self.cells;
        for u in self.uavs.iter_mut() {
            if t >= u.len {
                continue;
            }
            u.kpi.step(u.real.true_sinr_db.at(t, u.serving));
            u.trace.push(u.serving);
            if t + 1 == u.len || t % report_every != 0 {
                continue;
            }
            let rep = u.real.reported_sinr_db.row(t);
            let rx = u.real.rx_dbm.row(t);
            by_node[self.node_of_cell[u.serving]].push(sm::UeReport {
                ue: u.assignment.ue,
                serving: cells.cgi(u.serving),
                cells: (0..rep.len())
                    .map(|k| sm::CellMeasurement {
                        cgi: cells.cgi(k),
                        rsrp_dbm: rx[k],
                        sinr_db: rep[k],
                    })
                    .collect(),
            });
        }
    }

    /// Executes the handovers due from step `t + 1`; returns the answers to send, per node
    /// (an acknowledgement, or a failure when the flight ended first), and counts those
    /// failures in `refused`.
    pub fn execute_due(
        &mut self,
        t: usize,
        refused: &mut HashMap<String, u64>,
    ) -> Vec<(usize, u32, ToXapp)> {
        let mut out = Vec::new();
        for u in self.uavs.iter_mut() {
            let Some(c) = u.pending else {
                continue;
            };
            if c.at <= t + 1 && t + 1 < u.len {
                u.kpi.handover(t + 1, u.serving, c.target);
                u.serving = c.target;
                u.pending = None;
                let ack = Answer {
                    ue: u.assignment.ue,
                    instance: c.instance,
                    outcome: Outcome::Acked,
                };
                out.push((c.via, c.generation, ToXapp::Answer(ack)));
            } else if t + 1 >= u.len {
                // The flight ended first: the UE is gone.
                let r = Refusal::UnknownUe;
                let f = Answer {
                    ue: u.assignment.ue,
                    instance: c.instance,
                    outcome: Outcome::Failed { cause: r.cause() },
                };
                *refused.entry(r.label()).or_default() += 1;
                out.push((c.via, c.generation, ToXapp::Answer(f)));
                u.pending = None;
            }
        }
        out
    }

    /// Handovers executed so far, all UAVs.
    pub fn handovers(&self) -> u64 {
        self.uavs
            .iter()
            .map(|u| u.kpi.finish().handovers as u64)
            .sum()
    }

    /// Every UAV's ground truth.
    pub fn outcomes(self) -> Vec<UavOutcome> {
        self.uavs
            .into_iter()
            .map(|u| UavOutcome {
                ue_id: u.assignment.ue_id,
                path: u.assignment.path,
                episode: u.assignment.episode,
                kpis: u.kpi.finish(),
                serving: u.trace,
            })
            .collect()
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::emulator::{Faults, NodeLayout, Speed};
    use crate::wire::plan::PlanFrame;

    /// Options of a short paced flight of `uavs` UAVs on `paths` (the emulator's unit tests).
    pub(crate) fn options(uavs: usize, paths: Vec<usize>) -> EmulatorOptions {
        EmulatorOptions {
            xapp_http: String::new(),
            uavs,
            paths,
            speed: Speed::Max,
            layout: NodeLayout::PerCell,
            ho_delay_steps: 0,
            max_steps: Some(40),
            episode: 5,
            world_seed: 1,
            seed: 0,
            plan_frame: PlanFrame::Wgs84,
            faults: Faults::default(),
            flight_seed: 0,
            ues_per_indication: 0,
        }
    }

    #[test]
    fn uavs_take_the_paths_in_turn_and_the_next_realisation_each_round() {
        let a = assignments(&options(5, vec![8, 9]));
        let got: Vec<(usize, u64)> = a.iter().map(|a| (a.path, a.episode)).collect();
        assert_eq!(got, [(8, 5), (9, 5), (8, 6), (9, 6), (8, 7)]);
        assert_eq!(a[4].ue_id, "5");
    }

    #[test]
    fn the_fleet_flies_what_the_offline_twin_flies() {
        let s = Scenario::default_scenario();
        let o = options(3, vec![0, 4]);
        let plans = crate::flight::generate(&s, 0);
        let ch = Channel::new(&s, o.world_seed);
        let prepared = prepare(&ch, &plans, &o, s.uav.step_s);
        let fleet = Fleet::new(&s, &o, &ch, &prepared, vec![0; s.cells.len()]);
        assert_eq!(fleet.total_steps(), 40);
        let offline = offline_kpis(&s, &o, PolicyKind::Greedy, &Artefacts::none()).unwrap();
        assert_eq!(offline.len(), 3);
        assert!(offline.iter().all(|k| k.steps == 40));
        assert_eq!(fleet.index(3), Some(2));
    }
}
