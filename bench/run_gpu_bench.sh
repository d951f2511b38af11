#!/usr/bin/env bash
# Runs the benchmark configurations docs/PERF.md records, on the GPU machine, in one go:
#   bench/run_gpu_bench.sh OUT_DIR [SET]
# Expects .gpu/ as bench/pack_gpu_bench.sh prepares it (binary, shaders, libraries, assets) and that
# .gpu/env.sh has been sourced. Every configuration writes OUT_DIR/results/<name>.json (report) and
# <name>.benchmark.json (Google Benchmark format) and its stdout to <name>.txt; results are packed
# into OUT_DIR/results.tgz (the device returns at most 8 files) and a summary table is printed last.
# SET picks a group: main (default), quick, profile, draco, draco-check, visibility, decoded. `draco` uses the Draco/WebP Sponza
# (.gpu/assets/sponza_cd.glb, 4 MB, 512-px textures like Granite's run in ../shared/device/README.md) with
# BenchCamera's pose given explicitly, for when the decoded Sponza does not fit the 64 MiB carry limit; it
# also renders one image in each device profile (src/gpu/device_features.h) and compares them.
set -uo pipefail
source "$(dirname "$0")/gpu_bench_common.sh"
out=${1:?usage: run_gpu_bench.sh OUT_DIR [SET]}
set_name=${2:-main}
bin=.gpu/bin/salamander
sponza=.gpu/assets/Sponza/glTF-Draco-decoded/Sponza-bench.gltf
helmet=.gpu/assets/DamagedHelmet/glTF/DamagedHelmet.gltf
mkdir -p "$out/results"
record_card "$out/results"

run() {  # run NAME ARGS...
  local name=$1; shift
  local start=$(date +%s%N)
  "$bin" bench --aa none "$@" --stats "$out/results/$name.json" > "$out/results/$name.txt" 2>&1
  local rc=$?
  printf '%-44s rc=%d %6d ms\n' "$name" "$rc" $(( ($(date +%s%N) - start) / 1000000 ))
}

sponza_run() {  # sponza_run NAME SIZE LIGHTS PATH [FRAMES]
  run "$1" "$sponza" --camera BenchCamera --size "$2" --lights "$3" --lighting "$4" --frames "${5:-200}" \
    --warmup "${6:-10}"
}

draco_run() {  # draco_run NAME SIZE LIGHTS PATH FRAMES WARMUP [ARGS...]
  local name=$1 size=$2 lights=$3 path=$4 frames=$5 warmup=$6; shift 6
  run "$name" .gpu/assets/sponza_cd.glb --camera "$draco_camera" --size "$size" --lights "$lights" \
    --lighting "$path" --frames "$frames" --warmup "$warmup" "$@"
}

# Explicit gradients and the Vulkan 1.2 profile against the default, timed and as images.
draco_checks() {
  SALAMANDER_HELPER_INVOCATIONS=untrusted draco_run draco-4k-1024-compute-explicit-gradients 3840x2160 1024 compute 100 10
  SALAMANDER_DEVICE_PROFILE=vulkan12-no-bda draco_run draco-4k-1024-compute-vulkan12-no-bda 3840x2160 1024 compute 100 10
  draco_images
}

# One image per device profile and material sampling path (passes/common/material_pipeline.h), for comparison.
draco_images() {
  for variant in core vulkan12-no-bda explicit-gradients; do
    SALAMANDER_DEVICE_PROFILE=$([ $variant = vulkan12-no-bda ] && echo $variant) \
      SALAMANDER_HELPER_INVOCATIONS=$([ $variant = explicit-gradients ] && echo untrusted) \
      "$bin" .gpu/assets/sponza_cd.glb --headless --camera "$draco_camera" --size 960x540 --frames 2 --aa none \
      --out "$out/results/image-$variant.png" > "$out/results/image-$variant.txt" 2>&1
    echo "image $variant rc=$?"
  done
  cmp "$out/results/image-core.png" "$out/results/image-vulkan12-no-bda.png" && echo "profiles: identical images"
}

# The G-buffer paths (passes/visibility), timed and as images (compared by mean absolute difference).
visibility_checks() {
  draco_run draco-4k-1024-visibility 3840x2160 1024 compute 200 10 --gbuffer visibility
  draco_run draco-4k-1024-raster 3840x2160 1024 compute 200 10 --gbuffer raster
  draco_run draco-4k-1024-visibility-no-shadow-cache 3840x2160 1024 compute 200 10 --gbuffer visibility --shadow-cache off
  draco_run draco-4k-1024-raster-no-shadow-cache 3840x2160 1024 compute 100 10 --gbuffer raster --shadow-cache off
  draco_run draco-1080p-1024-visibility 1920x1080 1024 compute 200 10 --gbuffer visibility
  for path in raster visibility; do
    "$bin" .gpu/assets/sponza_cd.glb --headless --camera "$draco_camera" --size 960x540 --frames 2 --aa none --gbuffer $path \
      --out "$out/results/image-gbuffer-$path.png" > "$out/results/image-gbuffer-$path.txt" 2>&1
    echo "image gbuffer $path rc=$?"
  done
  python3 scripts/png_difference.py "$out/results/image-gbuffer-raster.png" "$out/results/image-gbuffer-visibility.png"
}

# The decoded Sponza (1024-px textures) with the frame's defaults, after a split pack (pack_gpu_bench.sh
# --split); and the texture cache on this driver: a cold and a cached load render the same image.
decoded_checks() {
  python3 - "$sponza" <<'PY' || return 1
import json, os, sys
scene = sys.argv[1]
missing = [i["uri"] for i in json.load(open(scene))["images"]
           if not os.path.exists(os.path.join(os.path.dirname(scene), i["uri"]))]
print(f"decoded Sponza: {len(missing)} images missing" + (f" (first {missing[0]})" if missing else ""))
sys.exit(1 if missing else 0)
PY
  local cache=$(mktemp -d)
  for load in cold cached; do
    SALAMANDER_CACHE_DIR=$cache "$bin" "$sponza" --headless --camera BenchCamera --size 960x540 --frames 2 --aa none \
      --out "$out/results/image-decoded-$load.png" > "$out/results/image-decoded-$load.txt" 2>&1
    echo "image decoded $load rc=$? $(grep -m1 '^load:' "$out/results/image-decoded-$load.txt")"
  done
  cmp "$out/results/image-decoded-cold.png" "$out/results/image-decoded-cached.png" && echo "texture cache: identical images"
  sponza_run sponza-4k-1024-compute 3840x2160 1024 compute 300
  run sponza-4k-1024-compute-no-shadow-cache "$sponza" --camera BenchCamera --size 3840x2160 --lights 1024 \
    --shadow-cache off --frames 200
  run sponza-4k-1024-compute-raster "$sponza" --camera BenchCamera --size 3840x2160 --lights 1024 \
    --gbuffer raster --frames 200
  sponza_run sponza-1080p-1024-compute 1920x1080 1024 compute 300
  sponza_run sponza-4k-1024-fragment 3840x2160 1024 fragment 8 2
  # The Draco/WebP Sponza of runs 3-5 as the baseline on this card, when it came along.
  [ -f .gpu/assets/sponza_cd.glb ] && draco_run draco-4k-1024-compute 3840x2160 1024 compute 300 10
}

# A split pack (pack_gpu_bench.sh --split): the second call brought the rest; put it beside the others.
if [ -d .gpu-overflow ]; then
  [ -f .gpu-overflow/sponza_cd.glb ] && mv .gpu-overflow/sponza_cd.glb .gpu/assets/
  mv .gpu-overflow/* .gpu/assets/Sponza/glTF/ 2>/dev/null
  rmdir .gpu-overflow
fi

case "$set_name" in
  decoded)
    decoded_checks
    ;;
  visibility)
    visibility_checks
    ;;
  draco)
    draco_run draco-4k-1024-compute 3840x2160 1024 compute 200 10
    draco_run draco-4k-1024-fragment 3840x2160 1024 fragment 8 2
    draco_run draco-4k-1-compute 3840x2160 1 compute 200 10
    draco_run draco-1080p-1024-compute 1920x1080 1024 compute 200 10
    [ -d .gpu/bin/shaders-untex ] && SALAMANDER_SHADER_DIR=.gpu/bin/shaders-untex \
      draco_run draco-4k-1024-compute-gbuffer-untex 3840x2160 1024 compute 100 10
    draco_checks
    ;;
  draco-check)  # the fast-path checks only: default, explicit gradients, the 1.2 profile, and the images
    draco_run draco-4k-1024-compute 3840x2160 1024 compute 200 10
    draco_checks
    ;;
  quick)
    sponza_run sponza-4k-1024-compute 3840x2160 1024 compute 100
    sponza_run sponza-4k-1024-fragment 3840x2160 1024 fragment 8 2
    ;;
  main)
    for size in 3840x2160 1920x1080; do
      tag=$([ "$size" = 3840x2160 ] && echo 4k || echo 1080p)
      for lights in 1 64 1024 4096; do
        sponza_run "sponza-$tag-$lights-compute" "$size" "$lights" compute
      done
      sponza_run "sponza-$tag-64-fragment" "$size" 64 fragment 30 3
      sponza_run "sponza-$tag-1024-fragment" "$size" 1024 fragment 8 2
    done
    # What the sun's shadows cost: half-resolution cascades, and none.
    run sponza-4k-1024-compute-shadow1024 "$sponza" --camera BenchCamera --size 3840x2160 --lights 1024 \
      --shadow-resolution 1024 --frames 100
    run sponza-4k-1024-compute-noshadows "$sponza" --camera BenchCamera --size 3840x2160 --lights 1024 \
      --no-shadows --frames 100
    run default-4k-1024-compute --size 3840x2160 --lights 1024 --lighting compute --frames 200
    run default-4k-1024-fragment --size 3840x2160 --lights 1024 --lighting fragment --frames 8 --warmup 2
    for grid in 4 16 32; do
      run "stress-helmet-$grid-1080p-64-compute" "stress:$helmet:$grid" --size 1920x1080 --lights 64 --frames 100
    done
    ;;
  profile)
    # The headline pair, plus G-buffer diagnostics: the same binary with the untextured gbuffer.frag
    # (bench/gbuffer_variants.sh, .gpu/bin/shaders-untex: no material texture reads at all) and with
    # explicit gradients (SALAMANDER_HELPER_INVOCATIONS=untrusted). Run 2's `iso` variant is retired.
    sponza_run sponza-4k-1024-compute 3840x2160 1024 compute 200
    sponza_run sponza-4k-1024-fragment 3840x2160 1024 fragment 8 2
    sponza_run sponza-1080p-1024-compute 1920x1080 1024 compute 200
    sponza_run sponza-1080p-1024-fragment 1920x1080 1024 fragment 8 2
    [ -d .gpu/bin/shaders-untex ] && SALAMANDER_SHADER_DIR=.gpu/bin/shaders-untex \
      sponza_run sponza-4k-1024-compute-gbuffer-untex 3840x2160 1024 compute 100
    SALAMANDER_HELPER_INVOCATIONS=untrusted sponza_run sponza-4k-1024-compute-explicit-gradients 3840x2160 1024 compute 100
    run sponza-4k-1024-compute-shadow1024 "$sponza" --camera BenchCamera --size 3840x2160 --lights 1024 \
      --shadow-resolution 1024 --frames 100
    ;;
esac

tar -C "$out" -czf "$out/results.tgz" results && rm -rf "$out/results"
# Summary: median GPU ms of the whole frame and of each pass per configuration.
python3 "$(dirname "$0")/summarize_results.py" "$out/results.tgz"
