//! Event A3 with time-to-trigger (TS 38.331 §5.5.4.4; paper "Hysteresis-Based Handover").
//!
//! Entering condition, with the cell-specific offsets at 0: `Mn - Hys > Mp + Off`. The
//! condition must hold for the best neighbour for the whole time-to-trigger; when the best
//! neighbour satisfying it changes, the timer restarts for the new one (3GPP keeps one TTT per
//! neighbour; the strongest is what a handover would target). When no neighbour satisfies it,
//! the timer stops. The handover fires at the first report where the condition has held for
//! `TTT`, i.e. `ttt_steps` reports after the first one (`TTT = 0` is greedy with margin
//! `Hys + Off`). Reports come once a step (100 ms), so a TTT is rounded up to whole steps:
//! 40 and 80 ms both expire at the next report.
//!
//! The paper's 2 s is not a 3GPP `TimeToTrigger` value; the nearest are 1280 and 2560 ms
//! (0, 40, 64, 80, 100, 128, 160, 256, 320, 480, 512, 640, 1024, 1280, 2560, 5120 ms).

use super::{
    CellId, Decision, EpisodeContext, Measurement, Memory, Policy, PolicyError, PolicyKind,
    StepContext, best_other,
};

/// The A3 scheme.
#[derive(Debug, Clone)]
pub struct A3 {
    offset_db: f64,
    hysteresis_db: f64,
    ttt_steps: usize,
    /// The neighbour the timer runs for, and since which step.
    timer: Option<(CellId, usize)>,
}

impl A3 {
    /// A3 with `a3-Offset`, hysteresis and time-to-trigger in steps.
    pub fn new(offset_db: f64, hysteresis_db: f64, ttt_steps: usize) -> Self {
        A3 {
            offset_db,
            hysteresis_db,
            ttt_steps,
            timer: None,
        }
    }

    /// A3 as the scenario configures it: `a3-Offset`, the margin as hysteresis, and the
    /// time-to-trigger rounded up to whole steps.
    pub fn from_params(p: &crate::scenario::HandoverParams) -> Self {
        A3::new(p.a3_offset_db, p.margin_db, p.timer_steps(p.ttt_s))
    }
}

impl Policy for A3 {
    fn name(&self) -> &'static str {
        PolicyKind::A3.as_str()
    }
    fn reset(&mut self, _ctx: &EpisodeContext) -> Result<(), PolicyError> {
        self.timer = None;
        Ok(())
    }
    fn decide(&mut self, m: &Measurement<'_>, _ctx: &StepContext) -> Decision {
        let mp = m.sinr_db[m.serving];
        let entering = best_other(m.sinr_db, m.serving)
            .filter(|&k| m.sinr_db[k] - self.hysteresis_db > mp + self.offset_db);
        let Some(target) = entering else {
            self.timer = None;
            return Decision::Stay;
        };
        let since = match self.timer {
            // A report older than the timer's start (a node's clock went back) restarts it.
            Some((cell, since)) if cell == target && since <= m.step => since,
            _ => {
                self.timer = Some((target, m.step));
                m.step
            }
        };
        if m.step - since >= self.ttt_steps {
            self.timer = None;
            Decision::HandoverTo(target)
        } else {
            Decision::Stay
        }
    }
    fn memory(&self) -> Option<Memory> {
        Some(Memory { timer: self.timer })
    }
    fn recall(&mut self, memory: &Memory) {
        self.timer = memory.timer;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::policy::testutil::{context, drive, params};
    use crate::series::Series;

    fn trace(rows: Vec<[f64; 3]>) -> Series {
        Series::from_rows(3, rows.into_iter().map(|r| r.to_vec()))
    }

    #[test]
    fn an_a3_that_recalls_anothers_memory_mid_timer_fires_when_that_one_would() {
        use crate::policy::testutil::step;
        // Cell 1 beats the serving cell from step 10: with TTT 20 the handover is at step 30.
        // Half-way through the timer a fresh A3 takes over: with the first one's memory it
        // fires at step 30 too; without it, its timer starts again (step 40).
        let better = [0.0, 5.0, -9.0];
        let decide = |a3: &mut A3, t: usize| {
            let m = Measurement {
                step: t,
                serving: 0,
                sinr_db: &better,
            };
            a3.decide(&m, &step(t))
        };
        let mut first = A3::new(0.0, 3.0, 20);
        for t in 10..20 {
            assert_eq!(decide(&mut first, t), Decision::Stay);
        }
        let memory = first.memory().expect("A3 has a memory");
        assert_eq!(memory.timer, Some((1, 10)));
        let mut recalled = A3::new(0.0, 3.0, 20);
        recalled.recall(&memory);
        let mut fresh = A3::new(0.0, 3.0, 20);
        let fires = |a3: &mut A3| (20..60).find(|&t| decide(a3, t) != Decision::Stay);
        assert_eq!(fires(&mut recalled), Some(30));
        assert_eq!(fires(&mut fresh), Some(40));
    }

    #[test]
    fn a3_never_switches_before_ttt() {
        // Cell 1 is 5 dB better from step 10 on; TTT 20 steps -> handover decided at step 30.
        let rows = (0..60)
            .map(|t| {
                if t < 10 {
                    [0.0, -1.0, -9.0]
                } else {
                    [0.0, 5.0, -9.0]
                }
            })
            .collect();
        let s = trace(rows);
        let mut a3 = A3::new(0.0, 3.0, 20);
        a3.reset(&context(&s, params())).unwrap();
        let (hos, _) = drive(&mut a3, &s, 0);
        assert_eq!(hos, vec![30]);
    }

    #[test]
    fn a3_timer_restarts_when_the_target_changes() {
        // From 10 cell 1 leads; at 20 cell 2 takes over as best neighbour: the timer restarts,
        // so the handover (to 2) is decided at 40, not at 30.
        let rows = (0..60)
            .map(|t| match t {
                0..10 => [0.0, -1.0, -9.0],
                10..20 => [0.0, 5.0, 4.0],
                _ => [0.0, 5.0, 6.0],
            })
            .collect();
        let s = trace(rows);
        let mut a3 = A3::new(0.0, 3.0, 20);
        a3.reset(&context(&s, params())).unwrap();
        let (hos, seq) = drive(&mut a3, &s, 0);
        assert_eq!(hos, vec![40]);
        assert_eq!(seq[41], 2);
    }

    #[test]
    fn a3_timer_stops_when_the_condition_lapses() {
        // Condition true 10..25, false at 25, true again from 26: fires at 46.
        let rows = (0..80)
            .map(|t| {
                if (10..25).contains(&t) || t >= 26 {
                    [0.0, 5.0, -9.0]
                } else {
                    [0.0, 1.0, -9.0]
                }
            })
            .collect();
        let s = trace(rows);
        let mut a3 = A3::new(0.0, 3.0, 20);
        a3.reset(&context(&s, params())).unwrap();
        assert_eq!(drive(&mut a3, &s, 0).0, vec![46]);
    }

    #[test]
    fn a3_with_zero_ttt_is_greedy_with_the_same_margin() {
        let rows: Vec<[f64; 3]> = (0..200)
            .map(|t| {
                let x = t as f64 * 0.37;
                [x.sin() * 6.0, (x * 1.3).cos() * 6.0, (x * 0.7).sin() * 5.0]
            })
            .collect();
        let s = trace(rows);
        let mut a3 = A3::new(0.0, 3.0, 0);
        let mut g = crate::policy::greedy::Greedy::new(3.0);
        assert_eq!(drive(&mut a3, &s, 0), drive(&mut g, &s, 0));
    }

    #[test]
    fn a_report_from_before_the_timer_started_restarts_it_instead_of_underflowing() {
        let mut a3 = A3::new(0.0, 3.0, 2);
        let sinr = [0.0, 10.0, -5.0];
        let at = |step| Measurement {
            step,
            serving: 0,
            sinr_db: &sinr,
        };
        let ctx = crate::policy::testutil::step(0);
        assert_eq!(a3.decide(&at(10), &ctx), Decision::Stay);
        assert_eq!(
            a3.decide(&at(3), &ctx),
            Decision::Stay,
            "timer restarted at 3"
        );
        assert_eq!(a3.decide(&at(4), &ctx), Decision::Stay);
        assert_eq!(a3.decide(&at(5), &ctx), Decision::HandoverTo(1));
    }
}
