#!/usr/bin/env bash
# The image without a Docker engine: buildah on a debootstrap base, then the image's root
# filesystem mounted read-only and the xApp run in it as uid 10001, probed, driven by the
# emulator for a short closed loop, and stopped with SIGTERM.
#
#   sudo scripts/image-check.sh                (root: debootstrap, mounts, chroot; Debian host)
#   sudo BUILD_STAGE=1 scripts/image-check.sh  (also the build stage: ~15 min on 2 cores)
#
# What it checks and what it does not:
# - Builds the Dockerfile's runtime stage as written (user, files, USER 10001, entrypoint) on a
#   debian:bookworm-slim made here with debootstrap. By default the binary comes from this
#   checkout's `cargo build --release`, stripped (what the Dockerfile's profile settings give).
# - With BUILD_STAGE=1, the whole Dockerfile, unchanged, build stage included: no registry here
#   serves `rust:1.95-slim-bookworm`, so a stand-in of that name is made first from the same
#   debootstrap base, Debian's gcc and libc6-dev and this machine's Rust 1.95 toolchain under
#   /usr/local (what the official image holds: rustup's toolchain, gcc, libc6-dev). The
#   build stage then runs `cargo build --release --locked` in it, fetching crates from
#   crates.io, as it would anywhere.
# - Runs it in a chroot, not a container runtime: in the sandbox this was written in, crun
#   refuses to start any container (setrlimit RLIMIT_NOFILE / RLIMIT_NPROC: EPERM). The
#   chroot is what the claim needs: the image's files, read-only, a non-root uid.
set -euo pipefail
cd "$(dirname "$0")/.."
[ "$(id -u)" = 0 ] || { echo "run as root (debootstrap, mounts and chroot need it)" >&2; exit 2; }
for t in buildah debootstrap; do
  command -v "$t" >/dev/null || apt-get install -y -q buildah debootstrap
done
work=$(mktemp -d)
ro="$work/ro"
cleanup() {
  pkill -f "http-listen 127.0.0.1:18081" 2>/dev/null || true
  umount "$ro/proc" 2>/dev/null || true
  umount "$ro" 2>/dev/null || true
  buildah umount --all >/dev/null 2>&1 || true
  [ -n "${ctr:-}" ] && buildah rm "$ctr" >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT

echo "== base image: debootstrap bookworm (minbase) as debian:bookworm-slim"
if ! buildah inspect --type image docker.io/library/debian:bookworm-slim >/dev/null 2>&1; then
  debootstrap --variant=minbase bookworm "$work/rootfs" http://deb.debian.org/debian >/dev/null
  base=$(buildah from scratch)
  cp -a "$work/rootfs/." "$(buildah mount "$base")/"
  buildah commit --quiet "$base" docker.io/library/debian:bookworm-slim >/dev/null
  buildah rm "$base" >/dev/null
  rm -rf "$work/rootfs"
fi

if [ "${BUILD_STAGE:-0}" = 1 ]; then
  rust_image=docker.io/library/rust:1.95-slim-bookworm
  if ! buildah inspect --type image "$rust_image" >/dev/null 2>&1; then
    echo "== stand-in $rust_image: the base, gcc, libc6-dev, this machine's Rust $(rustc --version)"
    rustc --version | grep -q '^rustc 1\.95\.' || { echo "needs Rust 1.95 here" >&2; exit 2; }
    rb=$(buildah from --pull=never docker.io/library/debian:bookworm-slim)
    buildah run --isolation chroot "$rb" -- sh -c \
      'apt-get update -q >/dev/null && apt-get install -y -q --no-install-recommends gcc libc6-dev ca-certificates >/dev/null'
    sysroot=$(rustc --print sysroot)
    mnt=$(buildah mount "$rb")
    mkdir -p "$mnt/usr/local/rustup/toolchain" "$mnt/usr/local/cargo/bin"
    cp -a "$sysroot/." "$mnt/usr/local/rustup/toolchain/"
    rm -rf "$mnt/usr/local/rustup/toolchain/share/doc"
    ln -s /usr/local/rustup/toolchain/bin/cargo "$mnt/usr/local/cargo/bin/cargo"
    ln -s /usr/local/rustup/toolchain/bin/rustc "$mnt/usr/local/cargo/bin/rustc"
    buildah config --env CARGO_HOME=/usr/local/cargo \
      --env PATH=/usr/local/cargo/bin:/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin "$rb"
    buildah commit --quiet "$rb" "$rust_image" >/dev/null
    buildah rm "$rb" >/dev/null
  fi
  echo "== the whole Dockerfile (build stage: cargo build --release --locked in $rust_image)"
  start=$(date +%s)
  # This machine's CA bundle for the build's RUN steps only (not baked into either stage):
  # where egress passes through a TLS-inspecting proxy, its CA is in the host's bundle.
  buildah bud --pull=never --isolation chroot --layers=false -t localhost/uav-handover:check \
    --volume /etc/ssl/certs/ca-certificates.crt:/etc/ssl/certs/ca-certificates.crt:ro \
    -f Dockerfile . > "$work/build.log" 2>&1 || { tail -40 "$work/build.log" >&2; exit 1; }
  grep -E "Finished|Compiling uav-handover" "$work/build.log" || true
  echo "built in $(( $(date +%s) - start )) s"
else
  echo "== the Dockerfile's runtime stage, with this checkout's binary (stripped)"
  [ -x target/release/uav-handover ] || cargo build --release
  mkdir -p "$work/ctx"
  cp -r config "$work/ctx/"
  cp target/release/uav-handover "$work/ctx/"
  strip "$work/ctx/uav-handover"
  echo "stripped binary: $(stat -c %s "$work/ctx/uav-handover") bytes"
  sed -n '/^FROM debian/,$p' Dockerfile |
    sed 's#COPY --from=build /src/target/release/uav-handover#COPY uav-handover#' > "$work/ctx/Containerfile"
  buildah bud --quiet --pull=never --isolation chroot -t localhost/uav-handover:check \
    -f "$work/ctx/Containerfile" "$work/ctx" >/dev/null
fi

echo "== its root filesystem read-only, the xApp as uid 10001"
ctr=$(buildah from --pull=never localhost/uav-handover:check)
mkdir -p "$ro"
mount --bind "$(buildah mount "$ctr")" "$ro"
mount -o remount,bind,ro "$ro"
mount -t proc proc "$ro/proc"
echo "image binary: $(stat -c %s "$ro/usr/local/bin/uav-handover") bytes"
chroot --userspec=10001:10001 "$ro" /usr/local/bin/uav-handover serve \
  --config /etc/uav-handover/xapp.toml --http-listen 127.0.0.1:18081 \
  --grpc-listen 127.0.0.1:18082 --e2t 127.0.0.1:18083 > "$work/serve.log" 2>&1 &
for _ in $(seq 100); do
  curl -sf -o /dev/null 127.0.0.1:18081/ric/v1/health/ready && break
  sleep 0.1
done
echo "alive $(curl -s -o /dev/null -w '%{http_code}' 127.0.0.1:18081/ric/v1/health/alive)," \
  "ready $(curl -s -o /dev/null -w '%{http_code}' 127.0.0.1:18081/ric/v1/health/ready)"
echo "runs as uid $(ps -o uid= -p "$(pgrep -f 'http-listen 127.0.0.1:18081' | head -1)")"
if chroot --userspec=10001:10001 "$ro" /bin/sh -c 'touch /x' 2>/dev/null; then
  echo "FAIL: the root filesystem is writable" >&2; exit 1
fi
echo "root filesystem: read-only"
target/release/uav-handover emulate --e2t-listen 127.0.0.1:18083 --http 127.0.0.1:18081 \
  --uavs 2 --max-steps 200 --quiet | grep -E "ground truth"
pid=$(pgrep -f 'http-listen 127.0.0.1:18081' | head -1)
start=$(date +%s%N)
kill -TERM "$pid"
while kill -0 "$pid" 2>/dev/null; do sleep 0.05; done
echo "SIGTERM: exited after $(( ($(date +%s%N) - start) / 1000000 )) ms"
