#!/usr/bin/env bash
# Host memory growth of the tiled compute lighting path on lavapipe (the known Mesa 22.3 issue described at
# the top of tests/gpu/long_run_test.cpp and in docs/PERF.md: llvmpipe JIT-compiles a new compute-shader
# variant every frame and never returns the memory, about 0.7 MiB a frame). It renders the default scene
# headless with --lighting compute for FEW and for MANY frames and prints the difference of the peak resident
# sizes per extra frame; the fragment path is measured the same way beside it as the control.
#
#   scripts/measure-lavapipe-compute-growth.sh [BINARY] [FEW] [MANY]
#
# When to run it: on a new Mesa (Debian update) or after a change to src/passes/lighting/ that touches the
# compute path, to see whether the issue is gone; if compute then grows like fragment (well under 0.1 MiB a
# frame), lavapipe can default to compute lighting (app/scene_setup.cpp) and the long-run test can alternate
# both paths there too. A measurement, not a test: it is not part of `make test`.
set -euo pipefail
cd "$(dirname "$0")/.."
binary=${1:-build/salamander}
few=${2:-50}
many=${3:-250}
lavapipe=$(ls /usr/share/vulkan/icd.d/lvp_icd.*.json | head -n 1)
output=$(mktemp -d /tmp/salamander-growth.XXXXXX)
trap 'rm -rf "$output"' EXIT

peak_kib() {  # lighting path, frames -> peak resident KiB of one headless run
  VK_DRIVER_FILES="$lavapipe" LP_NUM_THREADS=2 python3 -c '
import resource, subprocess, sys
subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)' \
    "$binary" --headless --size 64x64 --env-size 32 --lighting "$1" --frames "$2" --out "$output/frame.png"
}
echo "binary $binary ($(git rev-parse --short HEAD)), lavapipe $(dpkg-query -W -f='${Version}' mesa-vulkan-drivers 2>/dev/null), $(date -u '+%Y-%m-%d %H:%M UTC')"
for lighting in fragment compute; do
  low=$(peak_kib "$lighting" "$few")
  high=$(peak_kib "$lighting" "$many")
  awk -v path="$lighting" -v low="$low" -v high="$high" -v frames=$((many - few)) 'BEGIN {
    printf "%-8s peak RSS %.1f MiB after %d more frames than %.1f MiB: %.3f MiB a frame\n",
           path, high / 1024, frames, low / 1024, (high - low) / 1024 / frames }'
done
