#!/usr/bin/env bash
# Regenerates the README screenshots in docs/images/ from the current build (headless, lavapipe works).
# Usage: scripts/make-screenshots.sh [build-dir]   (needs ../shared/assets for the glTF scenes)
set -euo pipefail
build=${1:-build}
assets=$(cd "$(dirname "$0")/../.." && pwd)/shared/assets
out=docs/images
mkdir -p "$out"
# The headless defaults: TAA over 32 frames (docs/ARCHITECTURE.md, "Temporal anti-aliasing").
run() { "$build/salamander" --headless "$@"; }
run --size 960x540 --out "$out/default_scene.png"
run --size 480x270 --view normal --out "$out/view_normal.png"
run --size 480x270 --view albedo --out "$out/view_albedo.png"
run --size 480x270 --view roughness --out "$out/view_roughness.png"
run --size 480x270 --view shadow-cascades --out "$out/view_shadow_cascades.png"
if [ -d "$assets" ]; then
  run "$assets/DamagedHelmet/glTF-Binary/DamagedHelmet.glb" --env "$assets/hdri/venice_sunset_1k.hdr" --sun off \
    --size 640x640 --camera "eye=0,0.3,3.2;target=0,0,0;fov=45" --out "$out/damaged_helmet.png"
  run "$assets/Sponza/glTF-Draco-decoded/Sponza-bench.gltf" --camera BenchCamera --env "$assets/hdri/empty_warehouse_01_1k.hdr" \
    --sun "20,70,20" --lights 64 --ao on --size 960x540 --out "$out/sponza.png"
fi
