//! Why a handover command failed: an E2AP cause (O-RAN.WG3.E2AP section 9.2.1, `Cause`) as a
//! group and a value from a closed set, or the xApp's own reasons (a timeout, a restart).
//! [`Cause`]'s `Display` is the `cause` label of `handover_commands_failed_total`
//! (`group/value`); whatever a peer sends maps to a value of the set (`other` when unknown),
//! so a peer cannot create series without bound.

use crate::wire::label::label_values;

label_values! {
    /// The cause group (E2AP section 9.2.1), or the xApp's own.
    pub enum CauseGroup {
        /// CauseRICrequest.
        RicRequest => "ric-request",
        /// CauseRICservice.
        RicService => "ric-service",
        /// CauseE2node.
        E2Node => "e2-node",
        /// CauseTransport.
        Transport => "transport",
        /// CauseProtocol.
        Protocol => "protocol",
        /// CauseMisc.
        Misc => "misc",
        /// The xApp's own: no answer came in time, or the answer died with a restart.
        Xapp => "xapp",
    }
}

label_values! {
    /// A cause value: E2AP section 9.2.1's names with spaces as dashes, the values our E2SM-RC
    /// handover control uses, and the xApp's own.
    pub enum CauseValue {
        // RIC request (CauseRICrequest).
        /// RAN function ID invalid.
        RanFunctionIdInvalid => "ran-function-id-invalid",
        /// Action not supported.
        ActionNotSupported => "action-not-supported",
        /// Excessive actions.
        ExcessiveActions => "excessive-actions",
        /// Duplicate action.
        DuplicateAction => "duplicate-action",
        /// Duplicate event trigger.
        DuplicateEventTrigger => "duplicate-event-trigger",
        /// Function resource limit.
        FunctionResourceLimit => "function-resource-limit",
        /// Request ID unknown.
        RequestIdUnknown => "request-id-unknown",
        /// Inconsistent action/subsequent action sequence.
        InconsistentActionSubsequentActionSequence =>
            "inconsistent-action-subsequent-action-sequence",
        /// Control message invalid.
        ControlMessageInvalid => "control-message-invalid",
        /// RIC call process ID invalid.
        RicCallProcessIdInvalid => "ric-call-process-id-invalid",
        /// Control timer expired.
        ControlTimerExpired => "control-timer-expired",
        /// Control failed to execute.
        ControlFailedToExecute => "control-failed-to-execute",
        /// System not ready.
        SystemNotReady => "system-not-ready",
        /// The UE is unknown to the node (E2SM-RC).
        UnknownUe => "unknown-ue",
        /// The target cell is not one the node declared (E2SM-RC).
        CellNotDeclared => "cell-not-declared",
        /// The target already serves the UE (E2SM-RC).
        TargetIsServing => "target-is-serving",
        // RIC service (CauseRICservice).
        /// RAN function not supported.
        RanFunctionNotSupported => "ran-function-not-supported",
        /// Excessive functions.
        ExcessiveFunctions => "excessive-functions",
        /// RIC resource limit.
        RicResourceLimit => "ric-resource-limit",
        // E2 node (CauseE2node).
        /// E2 node component unknown.
        E2nodeComponentUnknown => "e2node-component-unknown",
        /// Control processing overload.
        ControlProcessingOverload => "control-processing-overload",
        /// A handover of the UE is in progress.
        HandoverInProgress => "handover-in-progress",
        // Transport (CauseTransport).
        /// Transport resource unavailable.
        TransportResourceUnavailable => "transport-resource-unavailable",
        // Protocol (CauseProtocol).
        /// Transfer syntax error.
        TransferSyntaxError => "transfer-syntax-error",
        /// Abstract syntax error (reject).
        AbstractSyntaxErrorReject => "abstract-syntax-error-reject",
        /// Abstract syntax error (ignore and notify).
        AbstractSyntaxErrorIgnoreAndNotify => "abstract-syntax-error-ignore-and-notify",
        /// Message not compatible with receiver state.
        MessageNotCompatibleWithReceiverState => "message-not-compatible-with-receiver-state",
        /// Semantic error.
        SemanticError => "semantic-error",
        /// Abstract syntax error (falsely constructed message).
        AbstractSyntaxErrorFalselyConstructedMessage =>
            "abstract-syntax-error-falsely-constructed-message",
        // Miscellaneous (CauseMisc).
        /// Hardware failure.
        HardwareFailure => "hardware-failure",
        /// O&M intervention.
        OmIntervention => "om-intervention",
        /// Unspecified.
        Unspecified => "unspecified",
        // The xApp's own.
        /// No answer within `control_timeout_ms`.
        Timeout => "timeout",
        /// The answer died with the process that sent the command; the first report after the
        /// restart showed it not executed.
        Restart => "restart",
        /// Any value outside this set (a peer's).
        Other => "other",
    }
}

impl CauseValue {
    /// The value a peer names `name` (E2AP names, spaces or underscores as dashes, any case);
    /// `Other` when it is not one of the set, `Unspecified` when empty.
    pub fn from_name(name: &str) -> Self {
        if name.is_empty() {
            return CauseValue::Unspecified;
        }
        let norm: String = name
            .chars()
            .map(|c| match c {
                ' ' | '_' => '-',
                c => c.to_ascii_lowercase(),
            })
            .collect();
        CauseValue::from_label(&norm).unwrap_or(CauseValue::Other)
    }
}

/// A failed command's cause: `group/value` as a metric label.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Cause {
    /// The group.
    pub group: CauseGroup,
    /// The value.
    pub value: CauseValue,
}

impl Cause {
    /// A cause of `group` with `value`.
    pub const fn new(group: CauseGroup, value: CauseValue) -> Self {
        Cause { group, value }
    }

    /// No answer came within the control timeout (`xapp/timeout`).
    pub const TIMEOUT: Cause = Cause::new(CauseGroup::Xapp, CauseValue::Timeout);
    /// Lost with a restart, and not executed (`xapp/restart`).
    pub const RESTART: Cause = Cause::new(CauseGroup::Xapp, CauseValue::Restart);
}

impl std::fmt::Display for Cause {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.group, self.value)
    }
}

impl prometheus_client::encoding::EncodeLabelValue for Cause {
    fn encode(
        &self,
        encoder: &mut prometheus_client::encoding::LabelValueEncoder,
    ) -> Result<(), std::fmt::Error> {
        use std::fmt::Write;
        write!(encoder, "{self}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cause_labels_name_group_and_value() {
        let c = Cause::new(CauseGroup::RicRequest, CauseValue::UnknownUe);
        assert_eq!(c.to_string(), "ric-request/unknown-ue");
        assert_eq!(Cause::TIMEOUT.to_string(), "xapp/timeout");
        assert_eq!(
            Cause::new(CauseGroup::E2Node, CauseValue::ControlProcessingOverload).to_string(),
            "e2-node/control-processing-overload"
        );
    }

    #[test]
    fn peer_cause_names_map_into_the_closed_set() {
        let mut seen = std::collections::HashSet::new();
        for i in 0..3000 {
            seen.insert(CauseValue::from_name(&format!("made-up-{i}\nforged")));
        }
        assert_eq!(seen.len(), 1);
        assert!(seen.contains(&CauseValue::Other));
        assert_eq!(
            CauseValue::from_name("CONTROL_PROCESSING_OVERLOAD"),
            CauseValue::ControlProcessingOverload
        );
        assert_eq!(
            CauseValue::from_name("Control failed to execute"),
            CauseValue::ControlFailedToExecute
        );
        assert_eq!(CauseValue::from_name(""), CauseValue::Unspecified);
    }

    #[test]
    fn every_value_has_a_distinct_label() {
        let labels: std::collections::HashSet<_> =
            CauseValue::ALL.iter().map(|v| v.as_str()).collect();
        assert_eq!(labels.len(), CauseValue::ALL.len());
    }
}
