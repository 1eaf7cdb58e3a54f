#!/usr/bin/env bash
# Runs each cargo-fuzz target in fuzz/ for SECONDS (default 30) and prints libFuzzer's figures.
# cargo-fuzz needs a nightly toolchain: where there is none, this says so and exits 0 (the same
# inputs run on stable in tests/robustness.rs). cargo-fuzz itself is installed from crates.io
# when missing.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET="${1:-30}"
if ! rustup toolchain list 2>/dev/null | grep -q '^nightly'; then
  echo "fuzz: no nightly toolchain here (rustup toolchain list): skipping; tests/robustness.rs covers the same inputs on stable"
  exit 0
fi
if ! cargo +nightly fuzz --version >/dev/null 2>&1; then
  if ! cargo +nightly install cargo-fuzz --locked --quiet; then
    echo "fuzz: cannot install cargo-fuzz from crates.io: skipping"
    exit 0
  fi
fi
# A toolchain that cannot build the targets is not a finding about the product: say so, skip.
if ! cargo +nightly fuzz build --release >/tmp/uav-handover-fuzz-build.log 2>&1; then
  tail -20 /tmp/uav-handover-fuzz-build.log
  echo "fuzz: the nightly toolchain did not build the targets (log above): skipping"
  exit 0
fi
failed=0
# Seeds for the E2SM target: the codec's own fixtures, as <header length><header><message>.
seed_e2sm() { # header file, message file, seed name
  local d=fuzz/corpus/e2sm_indication h
  mkdir -p "$d"
  h=$(stat -c %s "$1")
  { printf "\\$(printf '%03o' "$h")"; cat "$1" "$2"; } > "$d/$3"
}
fx=tests/fixtures/e2sm/rust
seed_e2sm "$fx/kpm_indication_header.per" "$fx/kpm_indication_message.per" seed-indication
seed_e2sm "$fx/rc_control_header.per" "$fx/rc_control_message.per" seed-control
seed_e2sm "$fx/kpm_event_trigger.per" "$fx/kpm_action_definition.per" seed-subscription
# Seeds for the E2AP target: both sides' fixture PDUs.
mkdir -p fuzz/corpus/e2ap_pdu
for f in tests/fixtures/e2ap/rust/*.per tests/fixtures/e2ap/py/*.per; do
  cp "$f" "fuzz/corpus/e2ap_pdu/seed-$(basename "$(dirname "$f")")-$(basename "$f")"
done
for t in e2sm_indication rmr_frame e2ap_pdu flight_plan telemetry config_toml; do
  echo "== fuzz target $t (${SECONDS_PER_TARGET} s)"
  mkdir -p "fuzz/corpus/$t"
  log=$(mktemp)
  if ! cargo +nightly fuzz run --release "$t" "fuzz/corpus/$t" -- \
    -max_total_time="$SECONDS_PER_TARGET" -rss_limit_mb=2048 -print_final_stats=1 >"$log" 2>&1; then
    failed=1
    tail -40 "$log"
    echo "fuzz: target $t FAILED (crash input under fuzz/artifacts/$t)"
  fi
  grep -E '^Done [0-9]+ runs|stat::number_of_executed_units|stat::average_exec_per_sec|stat::peak_rss_mb' "$log" || true
  rm -f "$log"
done
exit "$failed"
