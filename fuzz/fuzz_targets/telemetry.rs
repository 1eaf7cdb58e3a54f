//! A telemetry body, as the xApp parses and validates it.
#![no_main]

use libfuzzer_sys::fuzz_target;
use uav_handover::scenario::Scenario;

fuzz_target!(|data: &[u8]| {
    let _ = uav_handover::wire::telemetry::parse_telemetry(data, &Scenario::default_scenario());
});
