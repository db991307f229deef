#!/usr/bin/env bash
# tools/build-dropin.sh — build the drop-in OSMesa library and install it as
# <repo>/target/dropin/libOSMesa.so.8 (run programs with LD_LIBRARY_PATH=<repo>/target/dropin).
# Respects CARGO_TARGET_DIR for the build; the copy always goes to <repo>/target/dropin/.
set -euo pipefail
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$REPO"
cargo build --release -p glimmer-osmesa "$@"
TARGET_DIR=${CARGO_TARGET_DIR:-$REPO/target}
case "$TARGET_DIR" in /*) ;; *) TARGET_DIR=$REPO/$TARGET_DIR ;; esac
mkdir -p "$REPO/target/dropin"
# Copy to a temporary name first so a running program never sees a half-written library.
cp "$TARGET_DIR/release/libOSMesa.so" "$REPO/target/dropin/.libOSMesa.so.8.tmp"
mv -f "$REPO/target/dropin/.libOSMesa.so.8.tmp" "$REPO/target/dropin/libOSMesa.so.8"
echo "installed $REPO/target/dropin/libOSMesa.so.8"
