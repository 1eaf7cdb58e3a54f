//! What O-RAN SC's Near-RT RIC (releases J/K) says to an xApp outside RMR, as Rust types the
//! xApp's client and the emulator's servers share (`docs/oran-sc/e2-interfaces.md`):
//!
//! - [`submgr`]: the subscription manager's REST API (`/ric/v1/subscriptions`, xapp-frame's
//!   `xapp_rest_api.yaml` 0.0.4) and the notification it POSTs back.
//! - [`e2mgr`]: the E2 manager's node list and node records (`/v1/nodeb/...`).
//!
//! The E2AP PDUs that travel over RMR are the next part of issue 24 (not here yet).

pub mod e2mgr;
pub mod submgr;

/// The RAN function id under which the emulator's E2 nodes declare E2SM-KPM (what the xApp
/// looks up by [`KPM_OID`] in the E2 manager's node record).
pub const KPM_RAN_FUNCTION_ID: u16 = 2;
/// The RAN function id of E2SM-RC.
pub const RC_RAN_FUNCTION_ID: u16 = 3;
/// E2SM-KPM's RAN function OID (O-RAN.WG3.E2SM-KPM v03.00 §7.2).
pub const KPM_OID: &str = "1.3.6.1.4.1.53148.1.2.2.2";
/// E2SM-RC's RAN function OID (O-RAN.WG3.E2SM-RC v01.03 §7.2).
pub const RC_OID: &str = "1.3.6.1.4.1.53148.1.1.2.3";
/// The `ricRequestorID` O-RAN SC's subscription manager puts in every E2 subscription (and so
/// in every indication): ric-plt-submgr's constant.
pub const SUBMGR_REQUESTOR_ID: u16 = 123;
/// RMR message type of the emulator-only pacing note (the application range, 30000+; no
/// O-RAN SC component sends or routes it): the xApp has handled an indication and sent every
/// control it caused. Payload: [`PacingNote`] as JSON. A real RIC never offers pacing.
pub const PACING_MTYPE: i32 = 39_100;

/// The pacing note's payload.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct PacingNote {
    /// The node (RMR MEID).
    pub meid: String,
    /// Its subscription's E2 event instance id.
    pub instance: u16,
}

/// The emulator's name for node `i` as e2term names a gNB (`gnb_<MCC>_<MNC>_<gNB id>`): the
/// E2 manager's `inventoryName`, the subscription's `Meid`, RMR's MEID.
pub fn inventory_name(i: usize) -> String {
    format!("gnb_001_001_{:08x}", 1 + i)
}
