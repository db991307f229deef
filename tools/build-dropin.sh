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
# Debian's libGLU.so.1 depends on GLVND's libOpenGL.so.0, which defines every gl* function as a
# dispatch stub: a program linked with -lGLU would silently bind a GL function glimmer does not
# implement to a stub that does nothing. With this name pointing at glimmer too, such a function is
# an undefined symbol instead, and the loader names it ("undefined symbol: glFogf").
ln -sfn libOSMesa.so.8 "$REPO/target/dropin/libOpenGL.so.0"
echo "installed $REPO/target/dropin/libOSMesa.so.8 (and libOpenGL.so.0 -> libOSMesa.so.8)"
