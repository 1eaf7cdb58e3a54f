#!/usr/bin/env python3
"""Our RMR endpoint (`uav-handover rmr listen`) against O-RAN SC's own Python xApp framework
(`ricxappframe.rmr`, which drives the real librmr_si through ctypes).

Run by scripts/check_rmr_interop.sh, which builds librmr, starts our listener at
--ours (answering 12050 with 12040 and health checks with 101) and points this peer's
RMR_SEED_RT at it. Checks, each printed as PASS/FAIL:

1. librmr -> ours: a type-12050 message with a MEID, a subscription id and a binary payload
   reaches us (our listener prints it; the shell script compares), and our answer (type
   12040, the same payload, sent back to librmr's `src`) arrives intact;
2. librmr -> ours: a health check (100) is answered with 101 "OK\\n";
3. ours -> librmr: our `rmr send` to this peer's port is received by librmr, and librmr's
   rmr_rts_msg answer (12041) reaches our `rmr send --wait-for 12041` (the shell script
   runs that part; this peer answers while --serve-seconds lasts).
"""
import argparse
import sys
import time

from ricxappframe.rmr import rmr


def wait_ready(ctx, seconds=10):
    end = time.time() + seconds
    while rmr.rmr_ready(ctx) == 0:
        if time.time() > end:
            sys.exit("FAIL librmr never loaded its route table (RMR_SEED_RT)")
        time.sleep(0.1)


def exchange(ctx, mtype, payload, meid, sub_id, want):
    sbuf = rmr.rmr_alloc_msg(ctx, 4096, payload=payload, gen_transaction_id=True,
                             mtype=mtype, meid=meid, sub_id=sub_id)
    for _ in range(50):
        sbuf = rmr.rmr_send_msg(ctx, sbuf)
        if sbuf.contents.state == 0:
            break
        time.sleep(0.1)
    else:
        return None, f"send of type {mtype} failed: state {sbuf.contents.state}"
    rbuf = rmr.rmr_alloc_msg(ctx, 4096)
    end = time.time() + 5
    while time.time() < end:
        rbuf = rmr.rmr_torcv_msg(ctx, rbuf, 500)
        s = rmr.message_summary(rbuf)
        if s[rmr.RMR_MS_MSG_STATE] == 0 and s[rmr.RMR_MS_MSG_TYPE] == want:
            return s, None
    return None, f"no type-{want} answer to type {mtype} within 5 s"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--port", default="4570", help="this peer's RMR listen port")
    ap.add_argument("--serve-seconds", type=float, default=0,
                    help="after the checks, answer 12040 with 12041 this long")
    a = ap.parse_args()
    ctx = rmr.rmr_init(a.port.encode(), rmr.RMR_MAX_RCV_BYTES, 0x00)
    wait_ready(ctx)
    failures = 0

    payload = bytes(range(256)) * 3  # binary, 768 bytes
    s, err = exchange(ctx, 12050, payload, b"gnb_208_092_000001", 77, 12040)
    if err:
        print("FAIL indication:", err)
        failures += 1
    elif s[rmr.RMR_MS_PAYLOAD] != payload or s[rmr.RMR_MS_MEID] != b"gnb_208_092_000001" \
            or s[rmr.RMR_MS_SUB_ID] != 77:
        print("FAIL indication: answer differs:", s)
        failures += 1
    else:
        print(f"PASS librmr 12050 -> ours -> 12040 back: {len(payload)} B payload, meid and "
              f"sub_id 77 intact, from {s[rmr.RMR_MS_MSG_SOURCE]}")

    s, err = exchange(ctx, 100, b"ping", None, -1, 101)
    if err:
        print("FAIL health check:", err)
        failures += 1
    elif s[rmr.RMR_MS_PAYLOAD] != b"OK\n":
        print("FAIL health check: answer", s[rmr.RMR_MS_PAYLOAD])
        failures += 1
    else:
        print("PASS librmr health check 100 -> ours -> 101 'OK\\n'")

    sys.stdout.flush()
    end = time.time() + a.serve_seconds
    rbuf = rmr.rmr_alloc_msg(ctx, 4096)
    while time.time() < end:
        rbuf = rmr.rmr_torcv_msg(ctx, rbuf, 200)
        s = rmr.message_summary(rbuf)
        if s[rmr.RMR_MS_MSG_STATE] != 0:
            continue
        if s[rmr.RMR_MS_MSG_TYPE] == 12040:
            print(f"PASS ours 12040 -> librmr: {s[rmr.RMR_MS_PAYLOAD]!r} meid "
                  f"{s[rmr.RMR_MS_MEID]!r} from {s[rmr.RMR_MS_MSG_SOURCE]}")
            sys.stdout.flush()
            rbuf = rmr.rmr_rts_msg(ctx, rbuf, payload=b"ack:" + s[rmr.RMR_MS_PAYLOAD],
                                   mtype=12041)
            if rbuf.contents.state != 0:
                print("FAIL librmr rts of 12041: state", rbuf.contents.state)
                failures += 1
    rmr.rmr_close(ctx)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
