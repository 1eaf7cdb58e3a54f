//! Bytes from an E2 peer, decoded as the E2 server decodes them and fed to the control loop.
#![no_main]

use std::sync::{Arc, OnceLock};

use libfuzzer_sys::fuzz_target;
use prost::Message;
use uav_handover::e2::pb;
use uav_handover::xapp::Shared;
use uav_handover::xapp::control::NodeWorker;

mod common;

fn shared() -> Arc<Shared> {
    static SHARED: OnceLock<Arc<Shared>> = OnceLock::new();
    SHARED
        .get_or_init(|| common::shared_with_plan("u1"))
        .clone()
}

fuzz_target!(|data: &[u8]| {
    use pb::e2_node_message::Msg;
    let Ok(m) = pb::E2NodeMessage::decode(data) else {
        return;
    };
    let mut w = NodeWorker::new(shared(), 1, "gnb-1", &[0], &[1, 2, 3, 4]).unwrap();
    match m.msg {
        Some(Msg::Indication(i)) => {
            w.on_indication(&i);
        }
        Some(Msg::ControlAcknowledge(a)) => w.on_control_ack(&a),
        Some(Msg::ControlFailure(f)) => w.on_control_failure(&f),
        _ => {}
    }
});
