#!/usr/bin/env bash
# Checks the generated E2SM bindings and what they are generated from (CI runs it):
#
#   1. the sha256 of every vendored ASN.1 file under asn1/ against the table in
#      asn1/VENDORED.md (a file there that the table does not list fails too);
#   2. the generator's own tests (cargo test --release on tools/e2sm-gen);
#   3. scripts/regen-e2sm.sh --check: src/e2/sm/{kpm,rc}_gen.rs are what the generator makes.
#
# The generator builds in its own target directory, E2SM_GEN_TARGET_DIR (default
# /tmp/e2sm-gen-target), never the xApp's: a CARGO_TARGET_DIR set for the xApp is not used.
# Its tests and regen-e2sm.sh share that directory, so rasn-compiler is built once.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "check-generated: vendored ASN.1 against the sha256s in asn1/VENDORED.md"
# Table rows: | `path` | ... | `sha256` |, path relative to asn1/.
listed=$(sed -n 's/^| `\([^`]*\)` |.*| `\([0-9a-f]\{64\}\)` |[[:space:]]*$/\2  \1/p' asn1/VENDORED.md)
if [ -z "$listed" ]; then
  echo "check-generated: asn1/VENDORED.md lists no sha256 (its table's format changed?)" >&2
  exit 1
fi
(cd asn1 && sha256sum --check --strict --quiet <<<"$listed") || {
  echo "check-generated: a vendored ASN.1 file does not match asn1/VENDORED.md" >&2
  exit 1
}
unlisted=$(cd asn1 && find . -type f ! -name '*.md' -printf '%P\n' | sort |
  comm -23 - <(cut -c67- <<<"$listed" | sort))
if [ -n "$unlisted" ]; then
  echo "check-generated: not in asn1/VENDORED.md's table (add it with its sha256):" $unlisted >&2
  exit 1
fi
echo "check-generated: $(wc -l <<<"$listed") files match"

export CARGO_TARGET_DIR="${E2SM_GEN_TARGET_DIR:-/tmp/e2sm-gen-target}"
echo "check-generated: cargo test tools/e2sm-gen (target $CARGO_TARGET_DIR)"
cargo test --quiet --release --locked --manifest-path tools/e2sm-gen/Cargo.toml

echo "check-generated: scripts/regen-e2sm.sh --check"
scripts/regen-e2sm.sh --check
echo "check-generated: all passed"
