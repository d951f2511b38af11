#!/usr/bin/env bash
# How long the IBL bake takes at its default settings (docs/PERF.md, "IBL bake"): the equirect -> cube pass,
# irradiance, GGX prefilter and BRDF LUT, each timed by the GPU, over ROUNDS runs of `salamander ibl`. The
# maps are written to a temporary folder (or KEEP_DIR) for a person to look at.
#
#   scripts/measure-ibl-bake.sh [BINARY] [ENV.hdr|sky] [ROUNDS]
#
# When to run it: after a change to src/passes/ibl_bake/ or its shaders, or to the default EnvironmentSettings,
# and on a new driver; record the numbers with card, driver, commit and date in docs/PERF.md. It is a
# measurement, not a test: its outcome depends on the machine. `sky` (the default) bakes the built-in
# procedural sky; any .hdr path bakes that panorama. On a machine without a GPU it measures lavapipe.
set -euo pipefail
cd "$(dirname "$0")/.."
binary=${1:-build/salamander}
environment=${2:-sky}
rounds=${3:-3}
output=${KEEP_DIR:-$(mktemp -d /tmp/salamander-ibl.XXXXXX)}
arguments=(ibl --out "$output")
[ "$environment" != sky ] && arguments+=(--env "$environment")
echo "binary $binary ($(git rev-parse --short HEAD)), environment $environment, $(date -u '+%Y-%m-%d %H:%M UTC')"
for round in $(seq 1 "$rounds"); do
  echo "round $round (load average $(cut -d' ' -f1-3 /proc/loadavg)): $("$binary" "${arguments[@]}" 2>&1 | grep -m1 'IBL maps written')"
done
[ -z "${KEEP_DIR:-}" ] && rm -rf "$output"
exit 0
