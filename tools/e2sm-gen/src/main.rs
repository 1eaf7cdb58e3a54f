//! Generates the xApp's rasn bindings for E2SM-KPM v03.00 and E2SM-RC v01.03
//! (`src/e2/sm/kpm_gen.rs`, `src/e2/sm/rc_gen.rs`) from the split modules in
//! `asn1/e2sm/split/` (`asn1/VENDORED.md`) with rasn-compiler 0.16.
//!
//! Run it through `scripts/regen-e2sm.sh`, which also rustfmt-s the output (`--edition 2024`)
//! and, with `--check`, compares it with the committed files.
//!
//! Usage: `e2sm-gen ASN_DIR OUT_DIR`
//!
//! Choices, each needed for the bindings to compile or to encode:
//! - KPM and RC are compiled in two runs, each with its own copy of E2SM-COMMON-IEs: both
//!   define a type named `LogicalOR` (differently), and rasn-compiler 0.16 drops it when both
//!   modules are compiled together.
//! - The derives leave out `Eq` and `Hash`: REAL fields are floating point.
//! - rasn 0.30's APER codec has no REAL, so every `f64` rasn-compiler emits for a REAL
//!   becomes `crate::e2::sm::real::AperReal` (`src/e2/sm/real.rs`), which encodes a PER REAL
//!   as its contents octets behind a length determinant (X.691 §15).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use rasn_compiler::prelude::*;

/// The split module shared by both service models.
const COMMON: &str = "e2sm_common_ies.asn";

/// What is generated: the output file and the service model's module file.
const TARGETS: [(&str, &str); 2] = [
    ("kpm_gen.rs", "e2sm_kpm_v03.00.asn"),
    ("rc_gen.rs", "e2sm_rc_v01.03.asn"),
];

/// The Rust type REAL maps to in the xApp (rasn-compiler emits `f64`).
const REAL_TYPE: &str = "crate::e2::sm::real::AperReal";

/// The derives every generated type gets.
const DERIVES: &str = "#[derive(AsnType, Debug, Clone, Decode, Encode, PartialEq)]";

/// Replaces every `f64` token (not part of a longer identifier) in `code` with [`REAL_TYPE`];
/// returns the new code and how many were replaced.
fn replace_real(code: &str) -> (String, usize) {
    let ident = |c: char| c.is_ascii_alphanumeric() || c == '_';
    let mut out = String::with_capacity(code.len());
    let mut n = 0;
    let mut rest = code;
    while let Some(at) = rest.find("f64") {
        let before = rest[..at].chars().next_back();
        let after = rest[at + 3..].chars().next();
        out.push_str(&rest[..at]);
        if before.is_some_and(ident) || after.is_some_and(ident) {
            out.push_str("f64");
        } else {
            out.push_str(REAL_TYPE);
            n += 1;
        }
        rest = &rest[at + 3..];
    }
    out.push_str(rest);
    (out, n)
}

/// Compiles `sources` into one bindings file at `out`, REAL mapped to [`REAL_TYPE`].
fn generate(sources: &[PathBuf], out: &Path) -> Result<(), String> {
    let config = RasnConfig {
        type_annotations: vec![DERIVES.into()],
        generate_from_impls: true,
        ..Default::default()
    };
    let result = Compiler::<RasnBackend, _>::new_with_config(config)
        .add_asn_sources_by_path(sources.iter())
        .compile_to_string()
        .map_err(|e| format!("{}: {e}", out.display()))?;
    for w in &result.warnings {
        eprintln!("  warning: {w}");
    }
    let (code, n) = replace_real(&result.generated);
    std::fs::write(out, code).map_err(|e| format!("{}: {e}", out.display()))?;
    eprintln!(
        "generated {} ({} warnings, {n} f64 -> {REAL_TYPE})",
        out.display(),
        result.warnings.len()
    );
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [asn_dir, out_dir] = args.as_slice() else {
        eprintln!("usage: e2sm-gen ASN_DIR OUT_DIR");
        return ExitCode::from(2);
    };
    let (asn_dir, out_dir) = (Path::new(asn_dir), Path::new(out_dir));
    for (file, module) in TARGETS {
        let sources = [asn_dir.join(COMMON), asn_dir.join(module)];
        if let Err(e) = generate(&sources, &out_dir.join(file)) {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    }
    ExitCode::SUCCESS
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_whole_f64_tokens_become_the_real_type() {
        let (s, n) = replace_real("real(f64), x: Vec<f64>, f64x, xf64, f64_y, f64");
        assert_eq!(n, 3);
        assert_eq!(
            s,
            format!("real({REAL_TYPE}), x: Vec<{REAL_TYPE}>, f64x, xf64, f64_y, {REAL_TYPE}")
        );
    }
}
