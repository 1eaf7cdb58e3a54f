//! Compiles `proto/` with protox (pure Rust: no system `protoc`) and tonic-prost-build.
//!
//! - `uav_handover/emulator/v1/pacing.proto`: the emulator-only pacing side channel.
//! - `onos/e2t/e2/v1beta1/*.proto`, `onos/topo/*.proto`: SD-RAN's E2T northbound and topology
//!   APIs, vendored from ONF `onos-api` (see `proto/VENDORED.md`).

const PROTOS: [&str; 6] = [
    "proto/uav_handover/emulator/v1/pacing.proto",
    "proto/onos/e2t/e2/v1beta1/e2.proto",
    "proto/onos/e2t/e2/v1beta1/subscription.proto",
    "proto/onos/e2t/e2/v1beta1/control.proto",
    "proto/onos/topo/topo.proto",
    "proto/onos/topo/ran.proto",
];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    println!("cargo:rerun-if-changed=proto");
    let fds = protox::compile(PROTOS, ["proto"])?;
    tonic_prost_build::configure()
        .build_client(true)
        .build_server(true)
        .compile_fds(fds)?;
    Ok(())
}
