#!/usr/bin/env bash
# Diagnostic G-buffer shader variants for docs/PERF.md (what of the G-buffer pass's time is texture
# sampling?). Compiles variants of src/passes/gbuffer/gbuffer.frag into .gpu/bin/shaders-<variant>/
# (a copy of .gpu/bin/shaders with only gbuffer.frag.spv replaced), selected at run time through
# SALAMANDER_SHADER_DIR; the source tree is not touched.
#   untex: no material texture read at all (constants), the pass's raster + fill + arithmetic floor
# (Explicit against implicit gradients needs no variant: SALAMANDER_HELPER_INVOCATIONS=untrusted.)
# Run from the checkout's root after bench/pack_gpu_bench.sh.
set -euo pipefail
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for variant in untex; do
  mkdir -p "$work/$variant/lib"
  cp src/passes/gbuffer/gbuffer.frag "$work/$variant/gbuffer.frag"
  cp shaders/lib/material.glsl "$work/$variant/lib/material.glsl"
done
python3 - "$work" <<'PY'
import pathlib, re, sys
work = pathlib.Path(sys.argv[1])
# Every material texture read goes through sampleSlot() in lib/material.glsl.
path = work / "untex" / "lib/material.glsl"
text = re.sub(r"return texture(Grad)?\(image, [^;]*\);", "return vec4(0.5, 0.5, 1.0, 1.0);", path.read_text())
path.write_text(text)
PY
for variant in untex; do
  if grep -h "texture\(Grad\)\?(" "$work/$variant/gbuffer.frag" "$work/$variant/lib/material.glsl" | grep -qv '^ *//'; then
    echo "gbuffer_variants: $variant still samples a material texture" >&2; exit 1
  fi
  glslc --target-env=vulkan1.2 -O -I "$work/$variant" -I shaders -o "$work/$variant/gbuffer.frag.spv" \
    "$work/$variant/gbuffer.frag"
  spirv-val --target-env vulkan1.2 --scalar-block-layout "$work/$variant/gbuffer.frag.spv"
  rm -rf ".gpu/bin/shaders-$variant"
  cp -r .gpu/bin/shaders ".gpu/bin/shaders-$variant"
  cp "$work/$variant/gbuffer.frag.spv" ".gpu/bin/shaders-$variant/"
  echo "gbuffer_variants: .gpu/bin/shaders-$variant"
done
