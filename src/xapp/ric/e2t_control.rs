//! A handover command as an E2T `Control` call (E2SM-RC style 3 action 1 in APER), and the
//! node's answer as the domain's [`Answer`]: an acknowledgement, or the E2AP cause onos-e2t
//! puts in an `onos.e2t.e2.v1beta1.Error` status detail (`ABORTED`), mapped into the closed
//! [`Cause`] set. A call past `control_timeout_ms` gives no answer: the session's own timeout
//! counts it.

use std::time::Duration;

use tokio::sync::mpsc;
use tonic::transport::Channel;

use super::e2t::headers;
use crate::e2::onos::e2t;
use crate::e2::{self, Answer, Cause, CauseGroup, CauseValue, Cgi, Command, Outcome, sm};
use crate::xapp::control::undelivered;

/// A control call, settled: the node's answer, or none (the call was given up at its
/// deadline: the session's own timeout counts it).
#[derive(Debug)]
pub struct Settled {
    /// The emulator's paced subscription the call was made on (see `pacing.proto`).
    pub paced: Option<u64>,
    /// The answer.
    pub answer: Option<Answer>,
    /// Whether the node answered it (acknowledged or failed it), or might still (its deadline
    /// passed): not a call E2T refused unread (a replaced subscription, a bad message, the
    /// transport), which no node counts as answered.
    pub by_node: bool,
}

/// Sends `c` to `node` (its target's NR CGI `target`) and reports the call settled on
/// `answers`; `paced` names the emulator's paced subscription.
pub async fn send(
    mut client: e2t::control_service_client::ControlServiceClient<Channel>,
    node: String,
    target: Cgi,
    c: Command,
    timeout: Duration,
    paced: Option<u64>,
    answers: mpsc::UnboundedSender<Settled>,
) {
    let (answer, by_node) = call(&mut client, node, target, c, timeout, paced).await;
    let _ = answers.send(Settled {
        paced,
        answer,
        by_node,
    });
}

/// The control call of [`send`]: the node's answer (`None` past the deadline), and whether
/// the node answered it ([`Settled::by_node`]).
async fn call(
    client: &mut e2t::control_service_client::ControlServiceClient<Channel>,
    node: String,
    target: Cgi,
    c: Command,
    timeout: Duration,
    paced: Option<u64>,
) -> (Option<Answer>, bool) {
    let encoded = crate::cpu::timed(crate::cpu::Stage::XappControlEncode, || {
        sm::encode_handover(&sm::Handover { ue: c.ue, target })
    });
    let (header, payload) = match encoded {
        Ok(x) => x,
        Err(e) => {
            tracing::warn!(ue = c.ue, "handover not encoded: {e}");
            return (
                Some(undelivered(&c, CauseValue::ControlMessageInvalid)),
                false,
            );
        }
    };
    let mut req = tonic::Request::new(e2t::ControlRequest {
        headers: Some(headers(&node, sm::RC_SM)),
        message: Some(e2t::ControlMessage { header, payload }),
        call_process_id: Vec::new(),
    });
    req.set_timeout(timeout);
    if let Some(s) = paced {
        req.metadata_mut().insert(
            e2::SUBSCRIPTION_HEADER,
            tonic::metadata::MetadataValue::from(s),
        );
    }
    let (outcome, by_node) = match client.control(req).await {
        Ok(_) => (Outcome::Acked, true),
        // The deadline: the session's own timeout counts it (the call is gone: no late ack).
        Err(s)
            if s.code() == tonic::Code::DeadlineExceeded || s.code() == tonic::Code::Cancelled =>
        {
            return (None, true);
        }
        // A RIC CONTROL FAILURE is `ABORTED`; anything else E2T refused on its own.
        Err(s) => (
            Outcome::Failed {
                cause: cause_of(&s),
            },
            s.code() == tonic::Code::Aborted,
        ),
    };
    let answer = Answer {
        ue: c.ue,
        instance: c.instance,
        outcome,
    };
    (Some(answer), by_node)
}

/// An onos RIC cause by its E2AP name (E2AP §9.2.1 CauseRICrequest).
fn e2ap_ric_cause(t: e2t::error::cause::ric::Type) -> CauseValue {
    use e2t::error::cause::ric::Type as T;
    match t {
        T::Unspecified => CauseValue::Unspecified,
        T::RanFunctionIdInvalid => CauseValue::RanFunctionIdInvalid,
        T::ActionNotSupported => CauseValue::ActionNotSupported,
        T::ExcessiveActions => CauseValue::ExcessiveActions,
        T::DuplicateAction => CauseValue::DuplicateAction,
        T::DuplicateEvent => CauseValue::DuplicateEventTrigger,
        T::FunctionResourceLimit => CauseValue::FunctionResourceLimit,
        T::RequestIdUnknown => CauseValue::RequestIdUnknown,
        T::InconsistentActionSubsequentActionSequence => {
            CauseValue::InconsistentActionSubsequentActionSequence
        }
        T::ControlMessageInvalid => CauseValue::ControlMessageInvalid,
        T::CallProcessIdInvalid => CauseValue::RicCallProcessIdInvalid,
        T::ControlTimerExpired => CauseValue::ControlTimerExpired,
        T::ControlFailedToExecute => CauseValue::ControlFailedToExecute,
        T::ControlSystemNotReady => CauseValue::SystemNotReady,
    }
}

/// The cause of a failed control call: from the `onos.e2t.e2.v1beta1.Error` detail when there
/// is one, else `misc/unspecified`.
pub fn cause_of(s: &tonic::Status) -> Cause {
    use prost::Message;
    let cause = e2::RpcStatus::decode(s.details())
        .ok()
        .and_then(|st| {
            st.details
                .into_iter()
                .find(|d| d.type_url.ends_with("onos.e2t.e2.v1beta1.Error"))
        })
        .and_then(|d| e2t::Error::decode(d.value.as_slice()).ok())
        .and_then(|e| e.cause)
        .and_then(|c| c.cause);
    use e2t::error::cause::Cause as K;
    let (group, value) = match cause {
        Some(K::Ric(r)) => (
            CauseGroup::RicRequest,
            e2t::error::cause::ric::Type::try_from(r.r#type)
                .map(e2ap_ric_cause)
                .unwrap_or(CauseValue::Unspecified),
        ),
        Some(K::Misc(m)) => (
            CauseGroup::Misc,
            e2t::error::cause::misc::Type::try_from(m.r#type)
                .map(|t| CauseValue::from_name(t.as_str_name()))
                .unwrap_or(CauseValue::Unspecified),
        ),
        Some(K::Protocol(_)) => (CauseGroup::Protocol, CauseValue::Unspecified),
        Some(K::RicService(_)) => (CauseGroup::RicService, CauseValue::Unspecified),
        Some(K::Transport(_)) => (CauseGroup::Transport, CauseValue::Unspecified),
        Some(K::Unknown(_)) | None => (CauseGroup::Misc, CauseValue::Unspecified),
    };
    Cause::new(group, value)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_status_without_an_onos_error_is_misc_unspecified() {
        let c = cause_of(&tonic::Status::aborted("no details"));
        assert_eq!(c.to_string(), "misc/unspecified");
    }
}
