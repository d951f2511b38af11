#!/usr/bin/env bash
# Prepares .gpu/ for a benchmark run on the GPU machine (run from the checkout's root, after building):
#   bench/pack_gpu_bench.sh [BUILD_DIR]      (default build-perf)
# .gpu/ then holds: the Vulkan loader packages and shared libraries (../shared/device/pack-gpu), bin/
# with the salamander binary and its shaders/ beside it (gpu/pipelines.cpp looks there first), and
# assets/ with the decoded Sponza (Sponza-bench.gltf, Sponza.bin and the 1024-px textures it references
# from ../glTF/) and DamagedHelmet (glTF + bin, textures downscaled 4x to 512 px by downscale_jpeg.c: the
# 2048-px originals do not fit) for the stress scene. Carry only ".gpu" (64 MiB limit, checked).
#
# With --split (the decoded Sponza with all its textures is ~71 MiB with the tree, over the limit), the
# images that do not fit move to .gpu-overflow/ (ignored too) and the run takes two calls on one warm
# machine (an ignored folder a call brought stays there for the next call, until the machine is released):
#   run(command="true", carry=[".gpu"]); then, at once,
#   run(command="source .gpu/env.sh && bash bench/run_gpu_bench.sh $OUT decoded", carry=[".gpu-overflow"])
# run_gpu_bench.sh moves .gpu-overflow/ back beside the other images and stops if any image is missing.
set -euo pipefail
source "$(dirname "$0")/gpu_bench_common.sh"
split=0
if [ "${1:-}" = --split ]; then split=1; shift; fi
build=${1:-build-perf}
assets=${SALAMANDER_ASSETS:-../shared/assets}
../shared/device/pack-gpu "$build/salamander"
copy_build "$build" .gpu/bin
mkdir -p .gpu/assets/Sponza/glTF-Draco-decoded .gpu/assets/Sponza/glTF .gpu/assets/DamagedHelmet/glTF
cp "$assets/Sponza/glTF-Draco-decoded/Sponza-bench.gltf" "$assets/Sponza/glTF-Draco-decoded/Sponza.bin" \
  .gpu/assets/Sponza/glTF-Draco-decoded/
# Only the images the bench file names (all of them are 1024 px).
python3 - "$assets/Sponza/glTF-Draco-decoded/Sponza-bench.gltf" <<'PY' | while read -r image; do
import json, sys
for image in json.load(open(sys.argv[1]))["images"]:
    print(image["uri"].split("/")[-1])
PY
  cp "$assets/Sponza/glTF/$image" .gpu/assets/Sponza/glTF/
done
tool=$(mktemp -d)
cc -O2 -I/usr/include/stb "$(dirname "$0")/downscale_jpeg.c" -o "$tool/downscale_jpeg" -lm
cp "$assets/DamagedHelmet/glTF/DamagedHelmet.gltf" "$assets/DamagedHelmet/glTF/DamagedHelmet.bin" .gpu/assets/DamagedHelmet/glTF/
for texture in "$assets"/DamagedHelmet/glTF/*.jpg; do
  "$tool/downscale_jpeg" "$texture" ".gpu/assets/DamagedHelmet/glTF/$(basename "$texture")" 4
done
rm -rf "$tool"
tree_bytes=$(working_tree_bytes)
gpu_bytes=$(du -sb .gpu | cut -f1)
total=$(( tree_bytes + gpu_bytes ))
if [ "$split" = 1 ]; then
  rm -rf .gpu-overflow && mkdir -p .gpu-overflow
  grep -qx '/.gpu-overflow/' .git/info/exclude || echo '/.gpu-overflow/' >> .git/info/exclude
  # Largest images first out of .gpu until .gpu fits with 2 MiB to spare.
  for image in $(ls -S .gpu/assets/Sponza/glTF/); do
    [ "$total" -lt $(( 62 << 20 )) ] && break
    bytes=$(stat -c %s ".gpu/assets/Sponza/glTF/$image")
    mv ".gpu/assets/Sponza/glTF/$image" .gpu-overflow/
    total=$(( total - bytes ))
  done
  # The Draco/WebP Sponza too, as the baseline of runs 3-5 on whichever card comes (4 MB).
  cp "$assets/Sponza/glTF-Draco/sponza_cd.glb" .gpu-overflow/
  gpu_bytes=$(du -sb .gpu | cut -f1)
  overflow=$(du -sb .gpu-overflow | cut -f1)
  echo "pack_gpu_bench: .gpu-overflow $(( overflow >> 20 )) MiB ($(ls .gpu-overflow | wc -l) images) + working tree for the second call"
  [ $(( tree_bytes + overflow )) -lt $(( 64 << 20 )) ] || { echo "pack_gpu_bench: the overflow does not fit either" >&2; exit 1; }
fi
echo "pack_gpu_bench: .gpu $(( gpu_bytes >> 20 )) MiB + working tree $(( tree_bytes >> 20 )) MiB = $(( total >> 20 )) MiB (limit 64)"
[ "$total" -lt $(( 64 << 20 )) ] || { echo "pack_gpu_bench: over the 64 MiB carry limit" >&2; exit 1; }
