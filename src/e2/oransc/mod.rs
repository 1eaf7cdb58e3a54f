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
