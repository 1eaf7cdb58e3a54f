//! A telemetry body, as the xApp parses and validates it.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;

use uav_handover::scenario::Scenario;

/// The default scenario, parsed once (not on every input).
fn scenario() -> &'static Scenario {
    static S: OnceLock<Scenario> = OnceLock::new();
    S.get_or_init(Scenario::default_scenario)
}

fuzz_target!(|data: &[u8]| {
    let _ = uav_handover::wire::telemetry::parse_telemetry(data, scenario());
});
