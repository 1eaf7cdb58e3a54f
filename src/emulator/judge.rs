//! The rules an E2 node applies to a RIC control request (an E2SM-RC handover), as a pure
//! function: the emulator's nodes accept a command only for a UE they serve, to a cell they
//! declared, not to the serving cell, not while a handover is in progress; an injected fault
//! refuses every n-th valid one.

use crate::e2::{Cause, CauseGroup, CauseValue, UeId};

/// What the node knows of the UE a command names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct UeState {
    /// The UE's serving cell.
    pub serving: usize,
    /// The node serving that cell.
    pub serving_node: usize,
    /// Whether a handover of this UE is already accepted and not yet executed.
    pub pending: bool,
    /// Whether the UE's flight ends before the command could take effect.
    pub flight_over: bool,
}

/// A command, as the node that received it sees it.
#[derive(Debug, Clone, Copy)]
pub struct Request<'a> {
    /// The UE the command names (for the cause's detail).
    pub ue_id: UeId,
    /// The UE, if the node knows it.
    pub ue: Option<UeState>,
    /// The node the command came to.
    pub node: usize,
    /// Cells the node declares in the topology (served and neighbours).
    pub declared: &'a [usize],
    /// The target cell, if it names a known cell.
    pub target: Option<usize>,
}

/// Why a command is refused (E2AP causes, 9.2.1; the node's cause travels to the xApp).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Refusal {
    /// No such UE, or not served by this node, or its flight is over.
    UnknownUe,
    /// The target is not a cell this node declared.
    CellNotDeclared,
    /// The target already serves the UE.
    TargetIsServing,
    /// A handover of this UE is in progress.
    HandoverInProgress,
    /// Injected fault: the node is overloaded.
    Overload,
}

impl Refusal {
    /// The E2AP cause the node answers.
    pub fn cause(self) -> Cause {
        let (group, value) = match self {
            Refusal::UnknownUe => (CauseGroup::RicRequest, CauseValue::UnknownUe),
            Refusal::CellNotDeclared => (CauseGroup::RicRequest, CauseValue::CellNotDeclared),
            Refusal::TargetIsServing => (CauseGroup::RicRequest, CauseValue::TargetIsServing),
            Refusal::HandoverInProgress => (CauseGroup::E2Node, CauseValue::HandoverInProgress),
            Refusal::Overload => (CauseGroup::E2Node, CauseValue::ControlProcessingOverload),
        };
        Cause::new(group, value)
    }

    /// `group/value` (the report's key).
    pub fn label(self) -> String {
        self.cause().to_string()
    }
}

/// The node's judge: the rules, and the count of valid commands the overload fault needs.
#[derive(Debug, Clone, Default)]
pub struct Judge {
    /// Refuse every n-th valid command (`None`: never).
    pub reject_every: Option<u32>,
    valid_seen: u64,
}

impl Judge {
    /// A judge refusing every `reject_every`-th valid command.
    pub fn new(reject_every: Option<u32>) -> Self {
        Judge {
            reject_every,
            valid_seen: 0,
        }
    }

    /// The target cell of an accepted command, or why it is refused with a detail for the
    /// cause.
    pub fn judge(&mut self, r: &Request<'_>) -> Result<usize, (Refusal, String)> {
        let ue = match r.ue {
            None => return Err((Refusal::UnknownUe, format!("no UE {}", r.ue_id))),
            Some(u) if u.flight_over || u.serving_node != r.node => {
                return Err((
                    Refusal::UnknownUe,
                    format!("UE {} is not served by this node", r.ue_id),
                ));
            }
            Some(u) => u,
        };
        let target = match r.target {
            None => {
                return Err((
                    Refusal::CellNotDeclared,
                    "target is not a known cell".into(),
                ));
            }
            Some(k) if !r.declared.contains(&k) => {
                return Err((
                    Refusal::CellNotDeclared,
                    format!("cell {k} not declared by this node"),
                ));
            }
            Some(k) if k == ue.serving => {
                return Err((Refusal::TargetIsServing, format!("cell {k} already serves")));
            }
            Some(_) if ue.pending => {
                return Err((
                    Refusal::HandoverInProgress,
                    "a handover is in progress".into(),
                ));
            }
            Some(k) => k,
        };
        self.valid_seen += 1;
        match self.reject_every {
            Some(e) if e > 0 && self.valid_seen % u64::from(e) == 0 => {
                Err((Refusal::Overload, "injected fault".into()))
            }
            _ => Ok(target),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const DECLARED: [usize; 3] = [0, 1, 2];

    fn ue(serving: usize) -> UeState {
        UeState {
            serving,
            serving_node: 0,
            pending: false,
            flight_over: false,
        }
    }

    fn req(ue: Option<UeState>, target: Option<usize>) -> Request<'static> {
        Request {
            ue_id: 1000,
            ue,
            node: 0,
            declared: &DECLARED,
            target,
        }
    }

    fn refusal(j: &mut Judge, r: Request<'_>) -> Option<Refusal> {
        j.judge(&r).err().map(|(r, _)| r)
    }

    #[test]
    fn a_valid_command_is_accepted_with_its_target() {
        assert_eq!(Judge::new(None).judge(&req(Some(ue(0)), Some(2))), Ok(2));
    }

    #[test]
    fn each_rule_refuses_with_its_cause() {
        let j = &mut Judge::new(None);
        assert_eq!(refusal(j, req(None, Some(1))), Some(Refusal::UnknownUe));
        let elsewhere = UeState {
            serving_node: 3,
            ..ue(0)
        };
        assert_eq!(
            refusal(j, req(Some(elsewhere), Some(1))),
            Some(Refusal::UnknownUe)
        );
        let landed = UeState {
            flight_over: true,
            ..ue(0)
        };
        assert_eq!(
            refusal(j, req(Some(landed), Some(1))),
            Some(Refusal::UnknownUe)
        );
        assert_eq!(
            refusal(j, req(Some(ue(0)), None)),
            Some(Refusal::CellNotDeclared)
        );
        assert_eq!(
            refusal(j, req(Some(ue(0)), Some(4))),
            Some(Refusal::CellNotDeclared)
        );
        assert_eq!(
            refusal(j, req(Some(ue(1)), Some(1))),
            Some(Refusal::TargetIsServing)
        );
        let busy = UeState {
            pending: true,
            ..ue(0)
        };
        assert_eq!(
            refusal(j, req(Some(busy), Some(1))),
            Some(Refusal::HandoverInProgress)
        );
    }

    #[test]
    fn the_overload_fault_refuses_every_nth_valid_command_only() {
        let j = &mut Judge::new(Some(3));
        let mut out = Vec::new();
        for i in 0..9 {
            // Invalid commands in between do not count towards the fault.
            assert!(j.judge(&req(None, Some(1))).is_err());
            out.push(j.judge(&req(Some(ue(0)), Some(1 + i % 2))).is_ok());
        }
        assert_eq!(
            out,
            [true, true, false, true, true, false, true, true, false]
        );
    }

    #[test]
    fn labels_are_the_documented_cause_labels() {
        let labels: Vec<String> = [
            Refusal::UnknownUe,
            Refusal::CellNotDeclared,
            Refusal::TargetIsServing,
            Refusal::HandoverInProgress,
            Refusal::Overload,
        ]
        .map(Refusal::label)
        .to_vec();
        assert_eq!(
            labels,
            [
                "ric-request/unknown-ue",
                "ric-request/cell-not-declared",
                "ric-request/target-is-serving",
                "e2-node/handover-in-progress",
                "e2-node/control-processing-overload"
            ]
        );
    }
}
