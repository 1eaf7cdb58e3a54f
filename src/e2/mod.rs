//! E2: the domain the control loop speaks ([`domain`]: resolved indications, commands,
//! answers; [`cause`]; [`cgi`]: NR CGIs and the scenario's cell table), the E2SM-KPM /
//! E2SM-RC codecs ([`sm`]), the topology ([`topology`]), and the generated E2T and topology
//! APIs of SD-RAN ([`onos`]) a RIC adapter speaks them over.

pub mod cause;
pub mod cgi;
pub mod domain;
pub mod e2ap;
pub mod oransc;

pub use cause::{Cause, CauseGroup, CauseValue};
pub use cgi::{CellTable, Cgi, CgiError, GNB_ID_BITS, NCI_BITS, TEST_PLMN, cell_cgi};
pub use domain::{
    Answer, Command, Indication, InvalidReport, NOT_MEASURED_DB, Outcome, Report, UeId,
};

/// SD-RAN's E2T northbound and topology APIs, generated from the vendored `onos-api` protos
/// (`proto/VENDORED.md`).
#[allow(missing_docs)] // generated code
pub mod onos {
    /// `onos.e2t.e2.v1beta1`: subscriptions (indications) and control through E2T.
    pub mod e2t {
        tonic::include_proto!("onos.e2t.e2.v1beta1");
    }
    /// `onos.topo`: the topology service (E2 nodes, cells, relations).
    pub mod topo {
        tonic::include_proto!("onos.topo");
    }
}

/// The emulator-only pacing side channel (`proto/uav_handover/emulator/v1/pacing.proto`).
#[allow(missing_docs)] // generated code
pub mod pacing {
    tonic::include_proto!("uav_handover.emulator.v1");
}

/// `google.rpc.Status`, the shape of gRPC's `grpc-status-details-bin`.
#[derive(Clone, PartialEq, prost::Message)]
pub struct RpcStatus {
    /// The status code.
    #[prost(int32, tag = "1")]
    pub code: i32,
    /// The message.
    #[prost(string, tag = "2")]
    pub message: String,
    /// Typed details.
    #[prost(message, repeated, tag = "3")]
    pub details: Vec<prost_types::Any>,
}

/// Response header by which the emulator's E2T offers the pacing side channel (its value names
/// the subscription).
pub const PACING_HEADER: &str = "uav-handover-pacing";
/// Request metadata on `Control` naming the paced subscription it belongs to.
pub const SUBSCRIPTION_HEADER: &str = "uav-handover-subscription";
/// Request metadata on `Subscribe` by which an xApp says it will note each control call it
/// settles (`Pacing.Settled`), so that a paced step waits for the answers to be applied: one
/// of several replicas says so (another replica may see the UE next). One xApp does not need
/// it (it sees the UE on the target itself) and saves the round trip per handover.
pub const SETTLES_HEADER: &str = "uav-handover-settles";

pub mod sm;
pub mod topology;

/// RAN function id the emulator gives KPM.
pub const KPM_FUNCTION_ID: u32 = 2;
/// RAN function id the emulator gives RC.
pub const RC_FUNCTION_ID: u32 = 3;
/// E2SM-RC control style 3: connected mode mobility control.
pub const RC_STYLE_MOBILITY: u32 = 3;
/// E2SM-RC style 3 control action 1: handover control.
pub const RC_ACTION_HANDOVER: u32 = 1;
/// The measurements the xApp subscribes to (TS 28.552 names).
pub const KPM_MEASUREMENTS: [&str; 4] = [
    "L3 serving SS-RSRP",
    "L3 serving SS-SINR",
    "L3 neighbor SS-RSRP",
    "L3 neighbor SS-SINR",
];
