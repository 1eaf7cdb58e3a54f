#!/usr/bin/env bash
# Regenerates the rasn bindings src/e2/sm/kpm_gen.rs and src/e2/sm/rc_gen.rs from
# asn1/e2sm/split/*.asn, and src/e2/e2ap/e2ap_gen.rs from asn1/e2ap/*.asn (E2AP v03.01),
# with tools/e2sm-gen (rasn-compiler 0.16.0), then formats them with
# `rustfmt --edition 2024`. Each file starts with an `// @generated` line; E2SM-COMMON-IEs is
# in kpm_gen.rs only, and rc_gen.rs re-exports it (`pub use super::kpm::e2_sm_common_ies;`).
# scripts/check-generated.sh (CI) runs --check, with the asn1/ sha256s and the generator's tests.
#
#   scripts/regen-e2sm.sh           regenerate the committed files in place
#   scripts/regen-e2sm.sh --check   regenerate into a temporary directory and compare with the
#                                   committed files; exit 1 on any difference (a diff is shown)
#
# tools/e2sm-gen is built with its own target directory, CARGO_TARGET_DIR (default
# /tmp/e2sm-gen-target), so it neither shares nor invalidates the xApp's target/.
#
# --check first compares byte for byte. Where that fails it formats both sides again with the
# local rustfmt: if they are then equal, the generator's output is the same and only rustfmt
# formats differently here (another rustfmt version than the one that formatted the committed
# files); that passes, with a note naming this rustfmt. Any other difference fails.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
CHECK=0
case "${1:-}" in
  "") ;;
  --check) CHECK=1 ;;
  -h|--help) sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  *) echo "regen-e2sm: unknown argument $1 (use --check or nothing)" >&2; exit 2 ;;
esac
FILES=(src/e2/sm/kpm_gen.rs src/e2/sm/rc_gen.rs src/e2/e2ap/e2ap_gen.rs)
# Generates every file under the directory $1 (the repository's layout below it).
generate() {
  mkdir -p "$1/src/e2/sm" "$1/src/e2/e2ap"
  "$GEN" asn1/e2sm/split "$1/src/e2/sm" && "$GEN" --e2ap asn1/e2ap/fixed "$1/src/e2/e2ap"
}
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-/tmp/e2sm-gen-target}"
# Offline when the registry cache already has rasn-compiler (it does after the first build).
cargo build --quiet --release --locked --manifest-path tools/e2sm-gen/Cargo.toml --offline 2>/dev/null ||
  cargo build --quiet --release --locked --manifest-path tools/e2sm-gen/Cargo.toml
GEN="$CARGO_TARGET_DIR/release/e2sm-gen"

if [ "$CHECK" = 0 ]; then
  generate .
  rustfmt --edition 2024 "${FILES[@]}"
  echo "regen-e2sm: regenerated ${FILES[*]} ($(rustfmt --version))"
  exit 0
fi

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
mkdir -p "$TMP/gen" "$TMP/committed/src/e2/sm" "$TMP/committed/src/e2/e2ap"
generate "$TMP/gen" 2>"$TMP/gen.log" || { cat "$TMP/gen.log" >&2; exit 1; }
# rustfmt finds no rustfmt.toml from the temporary directory; name the repository's, if any.
FMT=(rustfmt --edition 2024)
[ -f "$ROOT/rustfmt.toml" ] && FMT+=(--config-path "$ROOT/rustfmt.toml")
[ -f "$ROOT/.rustfmt.toml" ] && FMT+=(--config-path "$ROOT/.rustfmt.toml")
"${FMT[@]}" "${FILES[@]/#/$TMP/gen/}"
status=0
for f in "${FILES[@]}"; do
  committed="$f"
  if cmp -s "$TMP/gen/$f" "$committed"; then
    echo "regen-e2sm: $committed is up to date"
    continue
  fi
  # Not byte-identical: the same after formatting both with this rustfmt?
  cp "$committed" "$TMP/committed/$f"
  cp "$TMP/gen/$f" "$TMP/gen/$f.reformatted"
  "${FMT[@]}" "$TMP/committed/$f" "$TMP/gen/$f.reformatted"
  if cmp -s "$TMP/gen/$f.reformatted" "$TMP/committed/$f"; then
    echo "regen-e2sm: $committed matches the generator's output, formatted differently by this" \
      "rustfmt ($(rustfmt --version)); rerun scripts/regen-e2sm.sh to reformat it"
    continue
  fi
  echo "regen-e2sm: $committed differs from what asn1/ generates (- committed, + generated):" >&2
  diff -u --label "$committed" --label "generated/$f" "$committed" "$TMP/gen/$f" | head -200 >&2 || true
  status=1
done
exit "$status"
