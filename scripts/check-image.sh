#!/usr/bin/env bash
# Builds `uav-handover:check` for the container checks (scripts/container-check.sh,
# scripts/partition-check.sh): the Dockerfile's runtime stage as written, on a
# debian:bookworm-slim made here with debootstrap (no registry serves one), with this
# checkout's release binary (stripped) in place of the build stage's (scripts/image-check.sh
# builds that stage too). Needs docker, and root for debootstrap when no base image is there.
#
#   scripts/check-image.sh        (prints the image's size)
set -euo pipefail
cd "$(dirname "$0")/.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

base=debian:bookworm-slim
if ! docker image inspect "$base" >/dev/null 2>&1; then
  echo "== base image $base: debootstrap bookworm (minbase), imported"
  command -v debootstrap >/dev/null || apt-get install -y -q debootstrap >/dev/null
  debootstrap --variant=minbase bookworm "$work/rootfs" http://deb.debian.org/debian >/dev/null
  tar -C "$work/rootfs" -c . | docker import - "$base" >/dev/null
  rm -rf "$work/rootfs"
fi

echo "== the image: the Dockerfile's runtime stage with this checkout's binary (stripped)"
bin="${CARGO_TARGET_DIR:-target}/release/uav-handover"
# Up to date with this checkout (a no-op after the tests' build).
cargo build --release --quiet
mkdir -p "$work/ctx"
cp -r config "$work/ctx/"
cp "$bin" "$work/ctx/uav-handover"
strip "$work/ctx/uav-handover"
sed -n '/^FROM debian/,$p' Dockerfile |
  sed 's#COPY --from=build /src/target/release/uav-handover#COPY uav-handover#' > "$work/ctx/Containerfile"
docker build -q -t uav-handover:check -f "$work/ctx/Containerfile" "$work/ctx" >/dev/null
echo "image: $(docker image inspect -f '{{.Size}}' uav-handover:check) bytes"
