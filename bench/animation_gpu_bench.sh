#!/usr/bin/env bash
# Animation and bloom on the GPU machine (docs/PERF.md runs 8 and 9), after bench/ab_gpu_bench.sh pack has
# filled .gpu/ and the animated models were copied into .gpu/assets/ (pack step below). Two steps:
#   bench/animation_gpu_bench.sh pack        here: copies CesiumMan.glb and InterpolationTest.glb into .gpu/assets
#   bench/animation_gpu_bench.sh run OUT_DIR there, after `source .gpu/env.sh`
# run measures .gpu/bin's salamander: 1024 skinned CesiumMan (stress grid 32x32, animation playing) at
# 1920x1080 and 3840x2160, InterpolationTest at 1920x1080 (node animation), and the Draco Sponza from
# BenchCamera at 4K with 1024 lights and --bloom 0.04, then with --ao on --exposure auto (and all three), and
# stress:ClearCoatCarPaint.glb:16 at 4K (layered materials); reports into OUT_DIR/animation.tgz, medians printed.
set -uo pipefail
source "$(dirname "$0")/gpu_bench_common.sh"
case "${1:-}" in
  pack)
    set -e
    assets=${SALAMANDER_ASSETS:-../shared/assets}
    mkdir -p .gpu/assets
    cp "$assets/animation/CesiumMan/glTF-Binary/CesiumMan.glb" "$assets/animation/InterpolationTest/glTF-Binary/InterpolationTest.glb" \
      "$assets/materials/ClearCoatCarPaint/glTF-Binary/ClearCoatCarPaint.glb" .gpu/assets/
    exit 0
    ;;
  run) ;;
  *) echo "usage: animation_gpu_bench.sh pack | run OUT_DIR" >&2; exit 2 ;;
esac
out=${2:?usage: animation_gpu_bench.sh run OUT_DIR}
mkdir -p "$out/animation"
record_card "$out/animation"
measure() {  # measure NAME ARGS...
  local name=$1; shift
  .gpu/bin/salamander bench "$@" --stats "$out/animation/$name.json" > "$out/animation/$name.txt" 2>&1
  echo "$name rc=$?"
  grep -E "^animation|^skinning|  skinning |GPU frame|CPU frame|bloom" "$out/animation/$name.txt"
}
measure cesium-1024-1080p stress:.gpu/assets/CesiumMan.glb:32 --size 1920x1080 --frames 200
measure cesium-1024-4k stress:.gpu/assets/CesiumMan.glb:32 --size 3840x2160 --frames 200
measure cesium-1024-1080p-visibility stress:.gpu/assets/CesiumMan.glb:32 --size 1920x1080 --frames 200 --gbuffer visibility
measure interpolation-1080p .gpu/assets/InterpolationTest.glb --size 1920x1080 --frames 200
measure draco-4k-1024-bloom .gpu/assets/sponza_cd.glb --camera "$draco_camera" --size 3840x2160 --lights 1024 --frames 200 --bloom 0.04
# Issue 16's compute passes (docs/PERF.md run 10) and issue 15's layered materials (a grid of clear-coated cars).
measure draco-4k-1024-ao-exposure .gpu/assets/sponza_cd.glb --camera "$draco_camera" --size 3840x2160 --lights 1024 --frames 200 --ao on --exposure auto
measure draco-4k-1024-all-effects .gpu/assets/sponza_cd.glb --camera "$draco_camera" --size 3840x2160 --lights 1024 --frames 200 --ao on --exposure auto --bloom 0.04
measure clearcoat-16-4k stress:.gpu/assets/ClearCoatCarPaint.glb:16 --size 3840x2160 --frames 200
tar -C "$out" -czf "$out/animation.tgz" animation && rm -rf "$out/animation"
