#!/usr/bin/env bash
# The familiarity study (issue "The xApp learns its city"): cost after K earlier flights of the
# evaluated path, under 3gpp-umi, for the held-out paths 8, 9 and the training paths 0-7, at the
# training world and at worlds never trained on, with position jitter and with fast fading.
# Each case writes docs/results/familiarity/<case>/{report.json,table.md,familiarity.png,...}.
#
#   scripts/familiarity.sh [EPISODES]        (default 500; about an hour on 2 cores)
#   ONLY="heldout-8-9 fading-heldout" scripts/familiarity.sh [EPISODES]   (just those cases)
#
# The map policies' maps are built inside each run from earlier flights (src/sim/mapping.rs):
# the first training flight of each training path 0-7, plus K earlier flights of the evaluated
# path (episodes 4,000,000 + j, disjoint from every evaluated and training flight).
set -euo pipefail
cd "$(dirname "$0")/.."
episodes="${1:-500}"
bin="${UAV_HANDOVER_BIN:-target/release/uav-handover}"
[ -x "$bin" ] || cargo build --release
out=docs/results/familiarity
mkdir -p "$out" /tmp/uav-familiarity

case_run() { # name, then evaluate flags
  local name="$1"; shift
  if [ -n "${ONLY:-}" ] && [[ " $ONLY " != *" $name "* ]]; then return 0; fi
  echo "== $name" >&2
  mkdir -p "$out/$name"
  "$bin" evaluate --preset 3gpp-umi --episodes "${EPISODES_OVERRIDE:-$episodes}" --prior-flights 0,1,2,5 \
    --policies "${POLICIES:-greedy,greedy-tuned,a3,mop,oracle,map-planner,map-ddqn,ddqn}" \
    --sweep-margin 0:12:1 --quiet --out "$out/$name" "$@" > "$out/$name/table.md"
  # Keep the figures that say something here; the per-run distribution plots are in the JSON.
  rm -f "$out/$name"/{episodes.csv,handover_distribution.png,handovers_mean.png,map_serving.png,sinr_time.png}
}

jitter() { # metres -> scenario file
  local f="/tmp/uav-familiarity/jitter-$1.toml"
  printf '[radio]\nposition_jitter_m = %s\n' "$1" > "$f"; echo "$f"
}
fading="/tmp/uav-familiarity/fading.toml"
printf '[radio]\nfast_fading = true\n' > "$fading"

case_run heldout-8-9 --paths 8,9
case_run train-0-7 --paths 0-7
# Worlds never used in training (the shipped models and the tuned margin saw world 1 only).
EPISODES_OVERRIDE=$((episodes / 3 + 1)) case_run world-7-9-heldout --paths 8,9 --world-seed 7 --worlds 3
EPISODES_OVERRIDE=$((episodes / 3 + 1)) case_run world-7-9-train-paths --paths 0-7 --world-seed 7 --worlds 3
case_run jitter-1m-heldout --paths 8,9 --scenario "$(jitter 1.0)"
case_run jitter-1m-train --paths 0-7 --scenario "$(jitter 1.0)"
case_run jitter-3m-heldout --paths 8,9 --scenario "$(jitter 3.0)"
case_run fading-heldout --paths 8,9 --scenario "$fading"
# The world without its metre-scale roughness (docs/simulator.md, "Realism of the world"): a LoS field
# without components under 10 m, shadowing without components under 4 m (Lee's local mean).
smooth="/tmp/uav-familiarity/smooth.toml"
printf '[radio]\nlos_min_wavelength_m = 10.0\nshadow_min_wavelength_m = 4.0\n' > "$smooth"
case_run smooth-heldout --paths 8,9 --scenario "$smooth"
case_run smooth-train --paths 0-7 --scenario "$smooth"
echo "wrote $out" >&2
