#!/usr/bin/env bash
# Prepares .gpu/ for a benchmark run on the GPU machine (run from the checkout's root, after building):
#   bench/pack_gpu_bench.sh [BUILD_DIR]      (default build-perf)
# .gpu/ then holds: the Vulkan loader packages and shared libraries (../shared/device/pack-gpu), bin/
# with the salamander binary and its shaders/ beside it (gpu/pipelines.cpp looks there first), and
# assets/ with the decoded Sponza (Sponza-bench.gltf, Sponza.bin and the 1024-px textures it references
# from ../glTF/) and DamagedHelmet (glTF + bin, textures downscaled 4x to 512 px by downscale_jpeg.c: the
# 2048-px originals do not fit) for the stress scene. Carry only ".gpu" (64 MiB limit, checked).
set -euo pipefail
build=${1:-build-perf}
assets=${SALAMANDER_ASSETS:-../shared/assets}
../shared/device/pack-gpu "$build/salamander"
mkdir -p .gpu/bin .gpu/assets/Sponza/glTF-Draco-decoded .gpu/assets/Sponza/glTF .gpu/assets/DamagedHelmet/glTF
cp "$build/salamander" .gpu/bin/
strip .gpu/bin/salamander
cp -r "$build/shaders" .gpu/bin/shaders
rm -f .gpu/bin/shaders/*.d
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
tree_bytes=$(git ls-files -co --exclude-standard -z | xargs -0 du -cb 2>/dev/null | tail -1 | cut -f1)
gpu_bytes=$(du -sb .gpu | cut -f1)
total=$(( tree_bytes + gpu_bytes ))
echo "pack_gpu_bench: .gpu $(( gpu_bytes >> 20 )) MiB + working tree $(( tree_bytes >> 20 )) MiB = $(( total >> 20 )) MiB (limit 64)"
[ "$total" -lt $(( 64 << 20 )) ] || { echo "pack_gpu_bench: over the 64 MiB carry limit" >&2; exit 1; }
