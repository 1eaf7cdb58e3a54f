//! Per-episode KPIs: handovers, outage, ping-pongs, radio link failures, mean serving SINR and
//! cost; and the paper's soft handover penalty.
//!
//! [`KpiCounter`] is fed one step at a time, so the evaluator and the E2 node emulator's ground
//! truth count with the same code.

use serde::Serialize;

use crate::policy::CellId;
use crate::scenario::HandoverParams;

/// The KPIs of one episode.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Default)]
pub struct Kpis {
    /// Steps flown.
    pub steps: u32,
    /// Handovers executed.
    pub handovers: u32,
    /// Steps whose true serving SINR was below the threshold (plus interruption steps).
    pub outage_steps: u32,
    /// `100 * outage_steps / steps`: the paper's empirical outage rate, in %.
    pub outage_pct: f64,
    /// Handovers back to the cell just left within the ping-pong window (TR 36.839 §5.2).
    pub ping_pongs: u32,
    /// Radio link failures: serving SINR below Qout for T310 (one per such run).
    pub rlf: u32,
    /// Mean true serving SINR, dB.
    pub mean_serving_sinr_db: f64,
    /// `alpha * outage_steps + beta * handovers`.
    pub cost: f64,
}

/// Counts the KPIs of one episode, step by step.
#[derive(Debug, Clone)]
pub struct KpiCounter {
    threshold_db: f64,
    qout_db: f64,
    t310_steps: usize,
    ping_pong_steps: usize,
    interruption_steps: u32,
    alpha: f64,
    beta: f64,
    steps: u32,
    handovers: u32,
    outage_steps: u32,
    ping_pongs: u32,
    rlf: u32,
    sinr_sum: f64,
    /// Consecutive steps below Qout so far, and whether this run was already counted.
    below_qout: usize,
    rlf_counted: bool,
    /// The last handover: step and the cell it left.
    last_handover: Option<(usize, CellId)>,
    /// Interruption steps still to count.
    interrupted: u32,
}

impl KpiCounter {
    /// A counter for `params`.
    pub fn new(params: &HandoverParams) -> Self {
        KpiCounter {
            threshold_db: params.sinr_threshold_db,
            qout_db: params.qout_db,
            t310_steps: params.timer_steps(params.t310_s).max(1),
            ping_pong_steps: params.steps(params.ping_pong_s),
            interruption_steps: params.interruption_steps,
            alpha: params.alpha,
            beta: params.beta,
            steps: 0,
            handovers: 0,
            outage_steps: 0,
            ping_pongs: 0,
            rlf: 0,
            sinr_sum: 0.0,
            below_qout: 0,
            rlf_counted: false,
            last_handover: None,
            interrupted: 0,
        }
    }

    /// Records step `t` served with true SINR `serving_sinr_db`.
    pub fn step(&mut self, serving_sinr_db: f64) {
        self.steps += 1;
        self.sinr_sum += serving_sinr_db;
        let interrupted = self.interrupted > 0;
        if interrupted {
            self.interrupted -= 1;
        }
        if serving_sinr_db < self.threshold_db || interrupted {
            self.outage_steps += 1;
        }
        if serving_sinr_db < self.qout_db {
            self.below_qout += 1;
            if self.below_qout >= self.t310_steps && !self.rlf_counted {
                self.rlf += 1;
                self.rlf_counted = true;
            }
        } else {
            self.below_qout = 0;
            self.rlf_counted = false;
        }
    }

    /// Records a handover from `from` to `to` taking effect at step `t`.
    pub fn handover(&mut self, t: usize, from: CellId, to: CellId) {
        self.handovers += 1;
        if let Some((t_last, left)) = self.last_handover
            && left == to
            && t - t_last < self.ping_pong_steps
        {
            self.ping_pongs += 1;
        }
        self.last_handover = Some((t, from));
        self.interrupted = self.interruption_steps;
    }

    /// The KPIs so far.
    pub fn finish(&self) -> Kpis {
        let steps = self.steps.max(1) as f64;
        Kpis {
            steps: self.steps,
            handovers: self.handovers,
            outage_steps: self.outage_steps,
            outage_pct: 100.0 * self.outage_steps as f64 / steps,
            ping_pongs: self.ping_pongs,
            rlf: self.rlf,
            mean_serving_sinr_db: self.sinr_sum / steps,
            cost: self.alpha * self.outage_steps as f64 + self.beta * self.handovers as f64,
        }
    }
}

/// The paper's soft handover penalty (Eq. soft_HO), for a handover from `k(t-1)` to `k(t)`:
/// `1(k(t) != k(t-1)) * eta * sigma((gamma_new - gamma_old - margin) / tau)`, with
/// `sigma(z) = 1 / (1 + e^-z)`; 0 when no handover happened.
///
/// As printed, the penalty *grows* with the SINR gain of the new cell (a handover to a much
/// better cell costs nearly `eta`, one to a worse cell nearly nothing); we implement the
/// equation as printed and leave reward design to the agents' issue.
pub fn soft_handover_penalty(
    handed_over: bool,
    new_sinr_db: f64,
    old_sinr_db: f64,
    margin_db: f64,
    eta: f64,
    tau_db: f64,
) -> f64 {
    if !handed_over {
        return 0.0;
    }
    let z = (new_sinr_db - old_sinr_db - margin_db) / tau_db;
    eta / (1.0 + (-z).exp())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;

    fn params() -> HandoverParams {
        Scenario::default_scenario().handover_params()
    }

    #[test]
    fn outage_ping_pong_and_rlf_are_counted_as_defined() {
        let p = params();
        let mut k = KpiCounter::new(&p);
        // 12 steps below Qout (-8): one RLF after 10 steps, 12 outage steps (threshold -8).
        for _ in 0..12 {
            k.step(-9.0);
        }
        for _ in 0..8 {
            k.step(0.0);
        }
        k.handover(20, 0, 1);
        k.handover(25, 1, 0); // back within 1 s: ping-pong
        k.handover(40, 0, 1); // 1.5 s later: not
        let kp = k.finish();
        assert_eq!(kp.steps, 20);
        assert_eq!(kp.outage_steps, 12);
        assert_eq!(kp.outage_pct, 60.0);
        assert_eq!(kp.rlf, 1);
        assert_eq!(kp.handovers, 3);
        assert_eq!(kp.ping_pongs, 1);
        assert_eq!(kp.cost, 15.0);
    }

    #[test]
    fn soft_penalty_is_half_eta_at_the_margin() {
        assert_eq!(soft_handover_penalty(false, 10.0, 0.0, 3.0, 1.0, 1.0), 0.0);
        assert!((soft_handover_penalty(true, 3.0, 0.0, 3.0, 2.0, 1.0) - 1.0).abs() < 1e-12);
        // sigma(2) = 0.880797 (independent: 1/(1+exp(-2))).
        assert!((soft_handover_penalty(true, 5.0, 0.0, 3.0, 1.0, 1.0) - 0.880_797).abs() < 1e-6);
    }
}
