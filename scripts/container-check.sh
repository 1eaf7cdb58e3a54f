#!/usr/bin/env bash
# The project's image under a real container runtime (Docker), run as deploy/ runs the pod:
# a 1 GiB memory limit without swap, a read-only root filesystem, uid 10001, no capabilities,
# no new privileges, the state directory on a volume. Then the worst A1 input the limits
# allow, and a kill -9 and restart on the state it left:
#
#   scripts/container-check.sh             (needs docker; debootstrap when no base image)
#
# 1. The image (scripts/check-image.sh): the Dockerfile's runtime stage as written, on a
#    debian:bookworm-slim made here with debootstrap, with this checkout's release binary
#    (stripped) in place of the build stage's (scripts/image-check.sh builds that stage too).
# 2. `serve --policy map-planner --state-dir /state` (the policy with the most state per
#    session) in the container; flight plans posted, 1,000 per request, until the memory
#    budget answers 507, and 20 requests more. Then: was the container OOM-killed, its peak
#    memory (the cgroup's), readiness, the plans counted.
# 3. kill -9 and start again on that state: ready, the same plans, not OOM-killed.
# 4. The same posting with 2 h plans (the longest allowed: the most memory per plan).
# 5. The worst E2T input (tests/memory.rs's flood, its test binary) under the same limits.
# Prints one line per measurement; exits non-zero when a check fails.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v docker >/dev/null || { echo "no docker here: nothing checked" >&2; exit 2; }
docker info >/dev/null 2>&1 || { echo "the Docker engine does not answer: nothing checked" >&2; exit 2; }
work=$(mktemp -d)
name=uav-handover-check
port=18091
cleanup() {
  docker rm -f "$name" >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT

scripts/check-image.sh
base=debian:bookworm-slim

# HTTP GET: `code URL` prints the status, `body URL` the body (python3: no curl needed).
code() {
  python3 -c 'import sys, urllib.request, urllib.error
try: print(urllib.request.urlopen(sys.argv[1], timeout=5).status)
except urllib.error.HTTPError as e: print(e.code)
except Exception: print(0)' "$1"
}
body() {
  python3 -c 'import sys, urllib.request; sys.stdout.write(urllib.request.urlopen(sys.argv[1], timeout=10).read().decode())' "$1"
}

mkdir -p "$work/state"
chown 10001:10001 "$work/state"
run() {
  docker run -d --name "$name" --memory 1g --memory-swap 1g --read-only --user 10001:10001 \
    --cap-drop ALL --security-opt no-new-privileges -v "$work/state:/state" \
    -p "127.0.0.1:$port:8080" uav-handover:check serve --config /etc/uav-handover/xapp.toml \
    --policy map-planner --state-dir /state >/dev/null
  for _ in $(seq 300); do
    [ "$(code "http://127.0.0.1:$port/ric/v1/health/ready")" = 200 ] && return 0
    if [ "$(docker inspect -f '{{.State.Running}}' "$name")" != true ]; then
      docker logs "$name" 2>&1 | tail -5 >&2
      echo "FAIL: the container stopped before it was ready" >&2
      return 1
    fi
    sleep 0.1
  done
  echo "FAIL: not ready within 30 s" >&2
  return 1
}
# The container's cgroup: its peak memory (cgroup v1 or v2).
peak() {
  local id
  id=$(docker inspect -f '{{.Id}}' "$name")
  for f in "/sys/fs/cgroup/memory/docker/$id/memory.max_usage_in_bytes" \
    "/sys/fs/cgroup/system.slice/docker-$id.scope/memory.peak" \
    "/sys/fs/cgroup/docker/$id/memory.peak"; do
    [ -r "$f" ] && { cat "$f"; return; }
  done
  echo "unknown"
}
metric() {
  body "http://127.0.0.1:$port/metrics" | awk -v m="$1" '$1 == m {print $2}'
}
check_alive() {
  local oom running
  oom=$(docker inspect -f '{{.State.OOMKilled}}' "$name")
  running=$(docker inspect -f '{{.State.Running}}' "$name")
  echo "$1: running $running, OOM-killed $oom, peak $(peak) bytes," \
    "ready $(code "http://127.0.0.1:$port/ric/v1/health/ready")," \
    "plans $(metric uav_handover_flight_plans), session memory $(metric uav_handover_session_memory_bytes) B"
  [ "$oom" = false ] && [ "$running" = true ] || { docker logs "$name" 2>&1 | tail -5 >&2; exit 1; }
}

# Posts plans of `seconds` each, `per` per request, until 507 and `extra` requests more.
post_until_full() {
  python3 - "$port" "$1" "$2" "$3" "$4" <<'EOF'
import json, sys, urllib.request, urllib.error
port, seconds, extra, first, per = (int(a) for a in sys.argv[1:6])
end = 1797195600 + seconds
t = lambda s: __import__("time").strftime("%Y-%m-%dT%H:%M:%SZ", __import__("time").gmtime(s))
codes, ue, after = {}, first, 0
while after <= extra:
    plans = []
    for _ in range(per):
        plans.append({"ue_id": str(ue), "waypoints": [
            {"x": 100, "y": 100, "z": 40, "time": t(1797195600)},
            {"x": 900, "y": 100, "z": 40, "time": t(end)}]})
        ue += 1
    req = urllib.request.Request(f"http://127.0.0.1:{port}/a1-ei/v1/ei-jobs/check/results",
        data=json.dumps(plans).encode(), headers={"Content-Type": "application/json"}, method="POST")
    try:
        code = urllib.request.urlopen(req, timeout=60).status
    except urllib.error.HTTPError as e:
        code = e.code
    codes[code] = codes.get(code, 0) + 1
    if code == 507:
        after += 1
    elif code != 204:
        sys.exit(f"unexpected {code}")
print(" ".join(f"{k}: {v}" for k, v in sorted(codes.items())), f"(requests of {per} plans of {seconds} s)")
EOF
}

echo "== the worst A1 input, short plans: map-planner sessions until the budget answers 507"
run
echo "started: peak $(peak) bytes"
post_until_full 20 20 1 1000
check_alive "after the sessions"
before=$(metric uav_handover_flight_plans)
echo "== kill -9 and start again on that state"
docker kill -s KILL "$name" >/dev/null
docker rm "$name" >/dev/null
start=$(date +%s%N)
run
echo "ready again after $(( ($(date +%s%N) - start) / 1000000 )) ms"
sleep 3
check_alive "after the restart"
after=$(metric uav_handover_flight_plans)
[ "$before" = "$after" ] || { echo "FAIL: $before plans before, $after after" >&2; exit 1; }
echo "state dir: $(du -sh "$work/state" | cut -f1)"
echo "== the same with 2 h plans (the longest allowed, 5.3 MB each held), on a fresh state"
docker rm -f "$name" >/dev/null
rm -rf "${work:?}/state"/*
run
post_until_full 7200 20 1000000 5
check_alive "after the 2 h plans"
echo "== the worst E2T input under the same limits: tests/memory.rs's flood (40 nodes at once, each"
echo "   the densest indication at max_e2_message_bytes) run in a container of the base image"
mem_test=$(ls -t "${CARGO_TARGET_DIR:-target}"/release/deps/memory-* 2>/dev/null | grep -v '\.d$' | head -1 || true)
if [ -n "$mem_test" ]; then
  docker run --rm --memory 1g --memory-swap 1g --read-only --tmpfs /tmp --user 10001:10001 \
    --cap-drop ALL --security-opt no-new-privileges -v "$(realpath "$mem_test"):/memory:ro" -w /tmp \
    "$base" /memory --nocapture --test-threads 1 the_worst_allowed_e2t_input 2>&1 |
    grep -E "nodes,|test result" || { echo "FAIL: the E2T flood under 1 GiB" >&2; exit 1; }
  echo "== the worst RMR input (ric = \"oran-sc\") under the same limits: slow peers, floods, connections past the cap"
  docker run --rm --memory 1g --memory-swap 1g --read-only --tmpfs /tmp --user 10001:10001 \
    --cap-drop ALL --security-opt no-new-privileges -v "$(realpath "$mem_test"):/memory:ro" -w /tmp \
    "$base" /memory --nocapture --test-threads 1 the_worst_allowed_rmr_input 2>&1 |
    grep -E "RMR: [0-9]+ floods|test result: ok" || { echo "FAIL: the RMR flood under 1 GiB" >&2; exit 1; }
else
  echo "no tests/memory.rs binary (cargo test --release --no-run builds it): skipped"
fi
echo "== all container checks passed"
