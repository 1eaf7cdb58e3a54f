//! Scenario and xApp TOML, as `--scenario` and `--config` read them.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let _ = uav_handover::scenario::Scenario::from_toml_str(text, "fuzz.toml");
    let _ = uav_handover::xapp::XappConfig::from_toml_str(text);
});
