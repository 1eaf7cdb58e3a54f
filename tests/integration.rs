//! The integration tests, one module per part of the system, linked into one test binary.
//!
//! One binary instead of one per file: each links the whole crate (tract, tonic, axum, ...),
//! about 40 MB apiece, and a dozen of them filled a CI machine's disk and took minutes of
//! linking on 2 cores. The tests that read the process's resident set size (`tests/memory.rs`,
//! `tests/overload.rs`) stay alone in binaries of their own, so no other test shares their
//! process. Run one module with `cargo test --release --test integration xapp::`.

mod common;

mod demo;
mod deploy;
mod e2sm_fixtures;
mod e2t;
mod evaluate;
mod hardening;
mod learning;
mod map;
mod oransc;
mod replicas;
mod restart;
mod robustness;
mod tls;
mod xapp;

/// `autotests = false` (Cargo.toml) means a new `tests/*.rs` runs only if someone lists it: this
/// fails until every file is a module here or a `[[test]]` of its own.
#[test]
fn every_test_file_is_compiled_into_a_test_binary() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let here = std::fs::read_to_string(root.join("tests/integration.rs")).unwrap();
    let manifest = std::fs::read_to_string(root.join("Cargo.toml")).unwrap();
    let mut missing = Vec::new();
    for entry in std::fs::read_dir(root.join("tests")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "rs") {
            continue;
        }
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        let as_module = here.lines().any(|l| l.trim() == format!("mod {stem};"));
        let as_target = manifest.contains(&format!("path = \"tests/{stem}.rs\""));
        if !as_module && !as_target {
            missing.push(stem);
        }
    }
    assert!(
        missing.is_empty(),
        "tests/{{{}}}.rs: in no test binary (add `mod <name>;` to tests/integration.rs, or a \
         [[test]] to Cargo.toml)",
        missing.join(",")
    );
}
