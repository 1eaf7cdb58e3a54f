#!/usr/bin/env bash
# What being one of several replicas costs a single replica: the xApp's CPU per UE decision and
# the Redis commands per decision, `serve --state-dir` (redb, one replica) against the same with
# `--redis` (the node lease, heartbeat and plan exchange on), alternated in one run so that a
# noisy machine affects both alike (the order alternating per round). Needs redis-server (apt-get install redis-server) and a
# release build (cargo build --release).
#   scripts/bench-replicas.sh [UAVS] [ROUNDS]
set -euo pipefail
cd "$(dirname "$0")/.."
uavs=${1:-1000}
rounds=${2:-3}
bin=${BIN:-target/release/uav-handover}
[ -x "$bin" ] || { echo "no $bin: cargo build --release first" >&2; exit 1; }
command -v redis-server >/dev/null || { echo "redis-server is not installed (apt-get install redis-server)" >&2; exit 1; }
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }
rport=$(free_port)
redis-server --port "$rport" --bind 127.0.0.1 --save "" --appendonly no --dir "$work" >/dev/null &
until redis-cli -p "$rport" ping >/dev/null 2>&1; do sleep 0.1; done
commands() { redis-cli -p "$rport" info stats | awk -F: '/^total_commands_processed/ {print $2+0}'; }
# Leases are not taken from a Redis up for less than ttl + 1 s.
sleep 5
echo "mode,round,uavs,decisions,decisions_per_s,xapp_cpu_us_per_decision,decode,decide,control_encode,rest,redis_commands,redis_commands_per_decision"
for round in $(seq 1 "$rounds"); do
  # The order alternates too: what runs second on a warm machine is not always the same.
  order="redb redis"; [ $((round % 2)) = 0 ] && order="redis redb"
  for mode in $order; do
    http=127.0.0.1:$(free_port)
    e2t=127.0.0.1:$(free_port)
    state="$work/state-$mode-$round"
    extra=()
    [ "$mode" = redis ] && extra=(--redis "redis://127.0.0.1:$rport/" --replica-id "bench-$round")
    UAV_HANDOVER_MEMORY_LIMIT_BYTES=4294967296 UAV_HANDOVER_MAX_SESSION_MEMORY_BYTES=2147483648 \
      "$bin" serve --policy greedy --grpc-listen 127.0.0.1:0 --http-listen "$http" --e2t "$e2t" \
      --state-dir "$state" "${extra[@]}" >"$work/serve-$mode-$round.log" 2>&1 &
    pid=$!
    until curl -fs "http://$http/ric/v1/health/ready" >/dev/null 2>&1; do sleep 0.1; done
    c0=$(commands)
    "$bin" emulate --e2t-listen "$e2t" --http "$http" --uavs "$uavs" --speed max --quiet \
      --json "$work/$mode-$round.json" >/dev/null
    c1=$(commands)
    kill -TERM "$pid"; wait "$pid" || true
    python3 - "$work/$mode-$round.json" "$mode" "$round" "$uavs" "$((c1 - c0))" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
mode, rnd, uavs, cmds = sys.argv[2], sys.argv[3], sys.argv[4], int(sys.argv[5])
d = r["cpu"]["decisions"]
x = r["cpu"]["xapp"]
stages = ",".join(f"{x.get(k) or 0:.2f}" for k in ("decode", "decide", "control_encode", "rest"))
print(f"{mode},{rnd},{uavs},{d:.0f},{r['ue_decisions_per_s']:.0f},{x['total']:.2f},{stages},{cmds},{cmds / max(d, 1):.5f}")
PY
  done
done
