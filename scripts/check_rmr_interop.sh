#!/usr/bin/env bash
# Our RMR (src/rmr) against the real librmr, both ways: librmr's own rmr_probe health check,
# and O-RAN SC's Python xApp framework (ricxappframe.rmr on librmr_si) sending indications
# and health checks to us and receiving our messages (scripts/check_rmr_interop.py).
#
#   RMR_SRC=/path/to/ric-plt-lib-rmr scripts/check_rmr_interop.sh
#
# Needs cmake, a C compiler and Python 3 with venv. Without RMR_SRC (a checkout of
# o-ran-sc/ric-plt-lib-rmr; tested with 4.9.4) it says so and exits 0: no registry here
# carries librmr. RMR_BUILD (default /tmp/rmr-build) keeps the build; RMR_VENV (default
# /tmp/rmr-venv) the Python environment; BIN the uav-handover binary.
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ -z "${RMR_SRC:-}" ]]; then
  echo "check_rmr_interop: skipped (RMR_SRC is not set: point it at a checkout of o-ran-sc/ric-plt-lib-rmr)"
  exit 0
fi
BUILD=${RMR_BUILD:-/tmp/rmr-build}
VENV=${RMR_VENV:-/tmp/rmr-venv}
BIN=${BIN:-target/release/uav-handover}
[[ -x "$BIN" ]] || cargo build --release
if [[ ! -e "$BUILD/librmr_si.so" ]]; then
  mkdir -p "$BUILD"
  (cd "$BUILD" && cmake "$RMR_SRC" -DDEV_PKG=1 >/dev/null && make -j2 >/dev/null)
fi
if [[ ! -x "$VENV/bin/python" ]]; then
  python3 -m venv "$VENV"
  # six, urllib3, certifi: used by ricxappframe's REST client, not declared by it.
  "$VENV/bin/pip" install -q ricxappframe==3.2.2 six urllib3 certifi
fi
export LD_LIBRARY_PATH="$BUILD${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
PROBE=$(find "$BUILD" -name rmr_probe -type f | head -1)
work=$(mktemp -d)
cleanup() { kill "${OURS:-}" 2>/dev/null || true; kill "${PEER:-}" 2>/dev/null || true; rm -rf "$work"; }
trap cleanup EXIT
OURS_PORT=${OURS_PORT:-45601}
PEER_PORT=${PEER_PORT:-45701}
fail=0

"$BIN" rmr listen --listen "127.0.0.1:$OURS_PORT" --source "127.0.0.1:$OURS_PORT" \
  --answer 12050:12040 > "$work/ours.jsonl" 2> "$work/ours.log" &
OURS=$!
sleep 0.5

# 1. librmr's own probe: health checks to us (rmr_probe exits 0 when every answer came).
if "$PROBE" -h "127.0.0.1:$OURS_PORT" -n 3 -t 5 -r > "$work/probe.log" 2>&1; then
  echo "PASS librmr rmr_probe: 3 health checks answered by ours"
else
  echo "FAIL librmr rmr_probe:"; cat "$work/probe.log"; fail=1
fi

# 2. ricxappframe's RMR -> ours, and 3. ours -> ricxappframe's RMR.
cat > "$work/rt" <<RT
newrt|start|interop
mse|12050|-1|127.0.0.1:$OURS_PORT
mse|100|-1|127.0.0.1:$OURS_PORT
newrt|end|2
RT
RMR_SEED_RT="$work/rt" RMR_RTG_SVC=-1 RMR_SRC_ID=127.0.0.1 \
  "$VENV/bin/python" scripts/check_rmr_interop.py --port "$PEER_PORT" --serve-seconds 8 \
  > "$work/peer.log" 2>&1 &
PEER=$!
sleep 3
if "$BIN" rmr send --to "127.0.0.1:$PEER_PORT" --mtype 12040 --payload "handover-7" \
  --meid gnb_208_092_000002 --wait-for 12041 --timeout-s 5 > "$work/send.jsonl" 2> "$work/send.log" \
  && grep -q '"payload":"ack:handover-7"' "$work/send.jsonl"; then
  echo "PASS ours 12040 -> librmr, its rmr_rts_msg 12041 back to ours: $(cat "$work/send.jsonl")"
else
  echo "FAIL ours -> librmr:"; cat "$work/send.log" "$work/send.jsonl"; fail=1
fi
wait "$PEER" || fail=1
PEER=
cat "$work/peer.log"
grep '"mtype":12050' "$work/ours.jsonl" | grep '"sub_id":77' | grep -q '"meid":"gnb_208_092_000001"' \
  && echo "PASS ours received librmr's 12050: $(grep -c . "$work/ours.jsonl") messages printed" \
  || { echo "FAIL ours did not print librmr's 12050:"; cat "$work/ours.jsonl" "$work/ours.log"; fail=1; }
grep -q "^FAIL" "$work/peer.log" && fail=1
exit $fail
