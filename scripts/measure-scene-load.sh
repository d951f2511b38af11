#!/usr/bin/env bash
# Cold first load against cached second loads of one scene (docs/PERF.md, "Scene load"):
#
#   scripts/measure-scene-load.sh [BINARY] [SCENE.gltf] [RUNS]
#
# Run 1 starts with new, empty texture and geometry caches (SALAMANDER_CACHE_DIR, filled by that run);
# runs 2..RUNS read them. Before every run the page cache of the scene's folder, of its sibling glTF folder (Sponza-bench
# refers to ../glTF/ for its images) and of the caches is evicted (scripts/evict-page-cache.py), so
# every run reads from disk. Prints each run's load line (parse, decode, process, upload as the app prints
# them) and the sum of the four, which is what PERF.md calls the scene total. The IBL bake (not part of the
# scene) runs with a small cube (--env-size 32) to keep runs short; it comes after the upload and does not
# change the scene's numbers. Defaults: build-mips/salamander, Sponza-bench, 3 runs.
set -euo pipefail
cd "$(dirname "$0")/.."
binary=${1:-build-mips/salamander}
scene=${2:-../shared/assets/Sponza/glTF-Draco-decoded/Sponza-bench.gltf}
runs=${3:-3}
scene_folder=$(dirname "$scene")
cache=$(mktemp -d /tmp/salamander-load-cache.XXXXXX)
trap 'rm -rf "$cache"' EXIT

echo "binary $binary ($(git rev-parse --short HEAD)$(git diff --quiet HEAD -- src || echo ' + uncommitted changes')), $(date -u '+%Y-%m-%d %H:%M UTC')"
for run in $(seq 1 "$runs"); do
  python3 scripts/evict-page-cache.py "$scene_folder" "$scene_folder/../glTF" "$cache" > /dev/null
  load=$(cut -d' ' -f1-3 /proc/loadavg)
  line=$(SALAMANDER_CACHE_DIR="$cache" "$binary" --headless --frames 1 --size 320x180 --env-size 32 \
           --out "$cache/out.png" "$scene" 2>&1 | grep -m1 '^load:')
  total=$(echo "$line" | sed -E 's/.*parse ([0-9]+) ms, decode ([0-9]+) ms, process ([0-9]+) ms, upload ([0-9]+) ms.*/\1 \2 \3 \4/' |
            awk '{print $1 + $2 + $3 + $4}')
  echo "run $run (load average $load, texture cache $(du -sm "$cache/textures" 2>/dev/null | cut -f1) MiB, geometry cache $(du -sm "$cache/geometry" 2>/dev/null | cut -f1) MiB after): $line"
  echo "run $run scene total (parse + decode + process + upload): $total ms"
done
