//! An RMR frame as the endpoint reads it: the transport header's length, then the header
//! and payload; whatever decodes encodes back to a frame that decodes to the same message.
#![no_main]

use libfuzzer_sys::fuzz_target;
use uav_handover::rmr::Message;
use uav_handover::rmr::frame::{TP_HDR_LEN, frame_len};

fuzz_target!(|data: &[u8]| {
    let Some(head) = data.get(..TP_HDR_LEN).and_then(|h| <&[u8; TP_HDR_LEN]>::try_from(h).ok())
    else {
        return;
    };
    if frame_len(head, 1 << 20).is_err() {
        return;
    }
    if let Ok(m) = Message::decode_body(&data[TP_HDR_LEN..]) {
        if let Ok(again) = m.encode() {
            assert_eq!(Message::decode(&again, usize::MAX).ok().as_ref(), Some(&m));
        }
    }
});
