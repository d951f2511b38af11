#!/usr/bin/env bash
# `make run`: a window when a display is present, otherwise a headless render to out/ with a stats summary.
set -euo pipefail
build_dir=${1:-build}; shift || true
mkdir -p out
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec "$build_dir/salamander" "$@"
fi
echo "run: no display found; rendering headless to out/default.png"
exec "$build_dir/salamander" --headless --frames 4 --out out/default.png --stats out/default-stats.json "$@"
