#!/usr/bin/env bash
# Issue 16's image-quality passes, issue 15's transmission and issue 17's moving camera on the GPU machine
# (docs/PERF.md runs 11 and 12), after bench/ab_gpu_bench.sh pack has filled .gpu/ (bin/ = the build measured,
# baseline/ = the build before it, the Draco/WebP Sponza). Two steps:
#   bench/effects_gpu_bench.sh pack          here: copies the transmission models into .gpu/assets
#   bench/effects_gpu_bench.sh run OUT_DIR   there, after `source .gpu/env.sh`
# run measures, on the Draco Sponza from BenchCamera's pose with 1024 lights: every effect off and on (AO,
# automatic exposure, bloom, and each anti-aliasing mode the binary offers: `--aa none|fxaa|taa`), the
# sway and flythrough camera paths at 4K and 1080p, one --supersample 16 still (the accumulate pass), and a
# grid of TransmissionTest models when .gpu/assets has it; the baseline binary renders every-effect-off and
# the flythrough too, in the same call, for the A/B. Reports into OUT_DIR/effects.tgz; medians printed last.
set -uo pipefail
source "$(dirname "$0")/gpu_bench_common.sh"
case "${1:-}" in
  pack)
    set -e
    assets=${SALAMANDER_ASSETS:-../shared/assets}
    mkdir -p .gpu/assets
    cp "$assets/materials/TransmissionTest/glTF-Binary/TransmissionTest.glb" .gpu/assets/ 2>/dev/null ||
      echo "effects_gpu_bench: no TransmissionTest.glb in $assets/materials (transmission grid left out)"
    exit 0
    ;;
  run) ;;
  *) echo "usage: effects_gpu_bench.sh pack | run OUT_DIR" >&2; exit 2 ;;
esac
out=${2:?usage: effects_gpu_bench.sh run OUT_DIR}
mkdir -p "$out/effects"
record_card "$out/effects"
sponza=(.gpu/assets/sponza_cd.glb --camera "$draco_camera" --lights 1024)
measure() {  # measure SIDE NAME ARGS...
  local side=$1 name=$2; shift 2
  ".gpu/$side/salamander" bench "$@" --stats "$out/effects/$name-$side.json" > "$out/effects/$name-$side.txt" 2>&1
  echo "$name-$side rc=$?"
}
supports_aa() { ".gpu/bin/salamander" --help 2>&1 | grep -- "--aa" | grep -q "$1"; }

# --aa none where nothing else is said: TAA is the CLI's default since issue 16.
for side in baseline bin; do
  measure "$side" sponza-4k-off "${sponza[@]}" --size 3840x2160 --frames 200 --aa none
  measure "$side" sponza-4k-flythrough "${sponza[@]}" --size 3840x2160 --frames 200 --aa none --camera-path flythrough
  measure "$side" sponza-1080p-flythrough "${sponza[@]}" --size 1920x1080 --frames 200 --aa none --camera-path flythrough
done
# The effects the baseline has too, for the A/B of their passes.
measure baseline sponza-4k-all-on-fxaa "${sponza[@]}" --size 3840x2160 --frames 200 --aa fxaa --ao on --exposure auto --bloom 0.04
measure bin sponza-4k-fxaa "${sponza[@]}" --size 3840x2160 --frames 200 --aa fxaa
if supports_aa taa; then
  measure bin sponza-4k-taa "${sponza[@]}" --size 3840x2160 --frames 200 --aa taa
  measure bin sponza-4k-all-on "${sponza[@]}" --size 3840x2160 --frames 200 --aa taa --ao on --exposure auto --bloom 0.04
fi
measure bin sponza-4k-all-on-fxaa "${sponza[@]}" --size 3840x2160 --frames 200 --aa fxaa --ao on --exposure auto --bloom 0.04
if [ -f .gpu/assets/TransmissionTest.glb ]; then
  measure bin transmission-4-4k stress:.gpu/assets/TransmissionTest.glb:4 --size 3840x2160 --frames 200 --aa none
fi
# The accumulate pass: a still, 16 jittered frames.
.gpu/bin/salamander .gpu/assets/sponza_cd.glb --camera "$draco_camera" --lights 1024 --headless --size 3840x2160 \
  --aa none --supersample 16 --stats "$out/effects/supersample16-bin.json" --out "$out/effects/supersample16.png" \
  > "$out/effects/supersample16-bin.txt" 2>&1
echo "supersample16 rc=$?"
tar -C "$out" -czf "$out/effects.tgz" effects && rm -rf "$out/effects"
python3 "$(dirname "$0")/summarize_results.py" "$out/effects.tgz"
