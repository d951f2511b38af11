#!/usr/bin/env bash
# A change against the build before it, on the GPU machine, in one call (docs/PERF.md: "rerun the baseline
# in the same call"). Two steps:
#   bench/ab_gpu_bench.sh pack BUILD BASELINE_BUILD   here, from the checkout's root, after building both
#   bench/ab_gpu_bench.sh run OUT_DIR [ROUNDS]        there, after `source .gpu/env.sh` (carry [".gpu"])
# pack fills .gpu/ (../shared/device/pack-gpu) with bin/ (BUILD's salamander, shaders/ beside it),
# baseline/ (the same from BASELINE_BUILD) and the Draco/WebP Sponza (4 MB), well under the 64 MiB limit.
# run alternates the two binaries ROUNDS times (default 2) over the default scene at 4K and 1080p and the
# Draco Sponza from BenchCamera's pose at 4K, 1024 lights, the defaults of the card; renders one image of
# each scene with each binary and prints their mean difference (scripts/png_difference.py); packs the
# reports into OUT_DIR/results.tgz and prints each configuration's frame and per-pass medians last.
set -uo pipefail
source "$(dirname "$0")/gpu_bench_common.sh"
case "${1:-}" in
  pack)
    build=${2:?usage: ab_gpu_bench.sh pack BUILD BASELINE_BUILD}
    baseline=${3:?usage: ab_gpu_bench.sh pack BUILD BASELINE_BUILD}
    set -e
    ../shared/device/pack-gpu "$build/salamander" "$baseline/salamander"
    copy_build "$build" .gpu/bin
    copy_build "$baseline" .gpu/baseline
    mkdir -p .gpu/assets && cp "${SALAMANDER_ASSETS:-../shared/assets}/Sponza/glTF-Draco/sponza_cd.glb" .gpu/assets/
    total=$(( $(working_tree_bytes) + $(du -sb .gpu | cut -f1) ))
    echo "ab_gpu_bench: .gpu + working tree = $(( total >> 20 )) MiB (limit 64)"
    [ "$total" -lt $(( 64 << 20 )) ] || { echo "ab_gpu_bench: over the 64 MiB carry limit" >&2; exit 1; }
    exit 0
    ;;
  run) ;;
  *) echo "usage: ab_gpu_bench.sh pack BUILD BASELINE_BUILD | run OUT_DIR [ROUNDS]" >&2; exit 2 ;;
esac

out=${2:?usage: ab_gpu_bench.sh run OUT_DIR [ROUNDS]}
rounds=${3:-2}
sponza=.gpu/assets/sponza_cd.glb
mkdir -p "$out/results"
record_card "$out/results"

measure() {  # measure SIDE NAME ARGS...
  local side=$1 name=$2; shift 2
  ".gpu/$side/salamander" bench --aa none "$@" --stats "$out/results/$name-$side.json" > "$out/results/$name-$side.txt" 2>&1
  echo "$name $side rc=$?"
}

for round in $(seq "$rounds"); do
  for side in baseline bin; do
    measure "$side" "default-4k-1024-r$round" --size 3840x2160 --lights 1024 --frames 200
    measure "$side" "default-1080p-1024-r$round" --size 1920x1080 --lights 1024 --frames 200
    measure "$side" "draco-4k-1024-r$round" "$sponza" --camera "$draco_camera" --size 3840x2160 --lights 1024 --frames 200
  done
done
for side in baseline bin; do
  ".gpu/$side/salamander" --headless --size 960x540 --frames 2 --aa none --out "$out/results/image-default-$side.png" \
    > "$out/results/image-default-$side.txt" 2>&1
  ".gpu/$side/salamander" "$sponza" --headless --camera "$draco_camera" --size 960x540 --frames 2 --aa none \
    --out "$out/results/image-draco-$side.png" > "$out/results/image-draco-$side.txt" 2>&1
done
for scene in default draco; do
  echo "image $scene, baseline against change: $(python3 scripts/png_difference.py \
    "$out/results/image-$scene-baseline.png" "$out/results/image-$scene-bin.png" 2>&1)"
done

tar -C "$out" -czf "$out/results.tgz" results && rm -rf "$out/results"
python3 "$(dirname "$0")/summarize_results.py" "$out/results.tgz"
