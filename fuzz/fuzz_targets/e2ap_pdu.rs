//! An E2AP PDU from RMR as the O-RAN SC adapter decodes it: every decoded PDU re-encodes to
//! bytes that decode to the same PDU.
#![no_main]

use libfuzzer_sys::fuzz_target;
use uav_handover::e2::e2ap;

fuzz_target!(|data: &[u8]| {
    if let Ok(p) = e2ap::decode(data) {
        let again = e2ap::encode(&p);
        assert_eq!(e2ap::decode(&again).ok().as_ref(), Some(&p));
    }
});
