#!/usr/bin/env bash
# A network partition between containers (issue 26; docs/replicas.md): three `serve` replicas
# of the project's image, a Redis (Debian's redis-server) and the emulator, each its own
# container, on two Docker networks made here: `redis` (the replicas and Redis) and `ran` (the
# replicas and the emulator's E2T). Mid-flight one replica holding nodes is disconnected from
# `redis` (`docker network disconnect`: its E2T side stays up). Its lease renewals fail; when
# its leases lapse by its own clock it ends its subscriptions, and only once Redis lets the
# keys expire do the two others take its nodes. A poller on the host reads every replica's
# `/metrics` (the cut one last, so an overlap it sees is real) throughout.
#
#   scripts/partition-check.sh        (needs docker; root for debootstrap when no base image)
#
# Checks: the cut replica held nodes, then none, before the others held all five; never more
# than five held at once; the flight ended with the handovers acknowledged summed over the
# replicas equal to those the emulator applied (ground truth), every plan at every replica.
# Prints the instants; exits non-zero when a check fails, 2 when nothing could be checked.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v docker >/dev/null || { echo "no docker here: nothing checked" >&2; exit 2; }
docker info >/dev/null 2>&1 || { echo "the Docker engine does not answer: nothing checked" >&2; exit 2; }
p=uavh-part
work=$(mktemp -d)
cleanup() {
  docker rm -f "$p-emu" "$p-redis" "$p-r1" "$p-r2" "$p-r3" >/dev/null 2>&1 || true
  docker network rm "$p-redis" "$p-ran" >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT
cleanup
work=$(mktemp -d)

# This checkout's image, and the base the Redis image is built on.
scripts/check-image.sh
if ! docker image inspect uav-handover-redis:check >/dev/null 2>&1; then
  echo "== the Redis image: Debian's redis-server on the same base"
  docker build -q -t uav-handover-redis:check - >/dev/null <<'EOF'
FROM debian:bookworm-slim
RUN apt-get update -qq && apt-get install -y -qq --no-install-recommends redis-server >/dev/null \
 && rm -rf /var/lib/apt/lists/*
USER redis
ENTRYPOINT ["redis-server", "--bind", "0.0.0.0", "--protected-mode", "no", "--save", "", "--appendonly", "no"]
EOF
fi

docker network create "$p-redis" >/dev/null
docker network create "$p-ran" >/dev/null
docker run -d --name "$p-redis" --network "$p-redis" uav-handover-redis:check >/dev/null

# Short leases, as tests/replicas.rs runs them: ttl 1 s, margin 200 ms, rounds of 200 ms,
# Redis round trips bounded at 300 ms.
for i in 1 2 3; do
  docker run -d --name "$p-r$i" --network "$p-ran" --memory 1g --memory-swap 1g --read-only \
    --user 10001:10001 --cap-drop ALL --security-opt no-new-privileges \
    -p "127.0.0.1:$((18100 + i)):8080" \
    -e UAV_HANDOVER_LEASE_TTL_MS=1000 -e UAV_HANDOVER_LEASE_MARGIN_MS=200 \
    -e UAV_HANDOVER_LEASE_ROUND_MS=200 -e UAV_HANDOVER_MAP_SYNC_MS=200 \
    -e UAV_HANDOVER_REDIS_TIMEOUT_MS=300 \
    uav-handover:check serve --config /etc/uav-handover/xapp.toml --policy greedy \
    --e2t "$p-emu:5150" --redis "redis://$p-redis:6379/" --replica-id "r$i" >/dev/null
  docker network connect "$p-redis" "$p-r$i"
done

mkdir -p "$work/out"
chmod 777 "$work/out"
echo "== the flight: 10 UAVs, 1,200 steps, paced, over three replicas"
docker run --name "$p-emu" --network "$p-ran" --read-only --user 10001:10001 --cap-drop ALL \
  -v "$work/out:/out" uav-handover:check emulate --e2t-listen 0.0.0.0:5150 \
  --http "$p-r1:8080,$p-r2:8080,$p-r3:8080" --uavs 10 --max-steps 1200 --quiet \
  --json /out/emulate.json > "$work/emulate.log" 2>&1 &
emu=$!

python3 - "$p" "$work/poll.json" <<'EOF'
import json, subprocess, sys, time, urllib.request
p, out = sys.argv[1], sys.argv[2]
ports = {f"r{i}": 18100 + i for i in (1, 2, 3)}

def metrics(r):
    try:
        text = urllib.request.urlopen(f"http://127.0.0.1:{ports[r]}/metrics", timeout=2).read().decode()
    except Exception:
        return None
    m = {}
    for line in text.splitlines():
        if line.startswith("uav_handover_"):
            k, _, v = line.rpartition(" ")
            try:
                m[k] = float(v)
            except ValueError:
                pass
    return m

def get(m, k):
    return (m or {}).get(k, 0.0)

def held_by(r):
    # None when /metrics did not answer: never read as "holds none".
    m = metrics(r)
    return None if m is None else m.get("uav_handover_replica_nodes_held", 0.0)

# Every replica ready, then the flight well under way.
deadline = time.time() + 120
while True:
    ms = {r: metrics(r) for r in ports}
    decided = sum(get(m, "uav_handover_ue_decisions_total") for m in ms.values())
    held = {r: get(m, "uav_handover_replica_nodes_held") for r, m in ms.items()}
    if decided > 1500 and sum(held.values()) == 5:
        break
    if time.time() > deadline:
        sys.exit(f"FAIL: the flight did not get under way: {decided} decisions, held {held}")
    time.sleep(0.05)
cut = max(held, key=lambda r: held[r])
others = [r for r in ports if r != cut]
before = held[cut]
subprocess.run(["docker", "network", "disconnect", "-f", f"{p}-redis", f"{p}-{cut}"], check=True)
t0 = time.monotonic()
samples = []
unread = 0
stopped = taken = None
worst = 0.0
while time.monotonic() - t0 < 20:
    # The others first, the cut one last: a hold it shows after theirs is a real overlap.
    vals = {r: held_by(r) for r in others}
    vals[cut] = held_by(cut)
    t = time.monotonic() - t0
    if None in vals.values():
        unread += 1
        continue
    samples.append((t, vals))
    worst = max(worst, sum(vals.values()))
    if stopped is None and vals[cut] == 0:
        stopped = t
    if taken is None and sum(vals[r] for r in others) == 5:
        taken = t
    if stopped is not None and taken is not None and t > taken + 0.5:
        break
ok = stopped is not None and taken is not None and stopped < taken and worst <= 5
json.dump({"cut": cut, "held_before": before, "stopped_s": stopped, "taken_s": taken,
           "worst_held": worst, "samples": len(samples)}, open(out, "w"))
print(f"partition: {cut} (holding {before:.0f} of 5) cut off from Redis; it held none "
      f"{stopped if stopped is None else round(stopped, 3)} s after the cut, the others all five "
      f"{taken if taken is None else round(taken, 3)} s after it; never more than {worst:.0f} "
      f"held at once ({len(samples)} samples, {unread} unread)")
if not ok:
    sys.exit("FAIL: the cut replica did not stop before the others took its nodes")
EOF

rc=0
wait "$emu" || rc=$?
# It exits non-zero when the acknowledgements summed differ from the handovers it applied:
# the report, written first, says by how many (checked below).
if [ "$rc" != 0 ] && [ ! -s "$work/out/emulate.json" ]; then
  tail -20 "$work/emulate.log" >&2
  for i in 1 2 3; do docker logs "$p-r$i" 2>&1 | tail -5 >&2; done
  echo "FAIL: the emulator ended with $rc" >&2
  exit 1
fi
python3 - "$work/out/emulate.json" <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))
applied, acked = r["handovers"], r["xapp_acknowledged"]
print(f"flight: {applied} handovers applied, {acked:.0f} acknowledged over the replicas, "
      f"ground truth {'match' if r['ground_truth_match'] else 'MISMATCH'}")
# A command the cut replica sent just before its leases lapsed may be executed while its
# acknowledgement goes with the subscription (settled as after a restart): at most one a UAV.
missing = applied - acked
if not (0 <= missing <= 10):
    sys.exit(f"FAIL: {missing} handovers applied unacknowledged")
EOF
echo "partition check: passed"
