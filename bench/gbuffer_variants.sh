#!/usr/bin/env bash
# Diagnostic G-buffer shader variants for docs/PERF.md (what of the G-buffer pass's time is texture
# filtering?). Compiles two variants of src/passes/gbuffer/gbuffer.frag into .gpu/bin/shaders-<variant>/
# (a copy of .gpu/bin/shaders with only gbuffer.frag.spv replaced), selected at run time through
# SALAMANDER_SHADER_DIR; the source tree is not touched.
#   iso:   every material texture read through textureLod with the isotropic LOD (no anisotropic filtering)
#   untex: no material texture read at all (constants), the pass's raster + fill + arithmetic floor
# Run from the checkout's root after bench/pack_gpu_bench.sh.
set -euo pipefail
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for variant in iso untex; do
  mkdir -p "$work/$variant/lib"
  cp src/passes/gbuffer/gbuffer.frag "$work/$variant/gbuffer.frag"
  cp shaders/lib/material.glsl "$work/$variant/lib/material.glsl"
done
python3 - "$work" <<'PY'
import pathlib, re, sys
work = pathlib.Path(sys.argv[1])
iso_function = """
vec4 isoTexture(sampler2D s, vec2 uv) {
  vec2 size = vec2(textureSize(s, 0));
  vec2 dx = dFdx(uv) * size;
  vec2 dy = dFdy(uv) * size;
  return textureLod(s, uv, 0.5 * log2(max(max(dot(dx, dx), dot(dy, dy)), 1e-8)));
}
"""
names = "baseColorTexture|normalTexture|metallicRoughnessTexture|occlusionTexture|emissiveTexture"
for name in ("gbuffer.frag", "lib/material.glsl"):
    path = work / "iso" / name
    text = re.sub(r"\btexture\((" + names + ")", r"isoTexture(\1", path.read_text())
    if name.endswith("material.glsl"):
        text = text.replace("// KHR_texture_transform", iso_function + "\n// KHR_texture_transform", 1)
    path.write_text(text)
    path = work / "untex" / name
    text = path.read_text()
    text = text.replace("texture(baseColorTexture, slotUv(material, 0u, uv0, uv1))", "vec4(0.8)")
    text = text.replace("texture(normalTexture, normalUv)", "vec4(0.5, 0.5, 1.0, 1.0)")
    text = re.sub(r"texture\((metallicRoughnessTexture|occlusionTexture|emissiveTexture), slotUv\([^)]*\)\)",
                  "vec4(0.5)", text)
    path.write_text(text)
PY
for variant in iso untex; do
  if grep -q "texture(\(baseColor\|normal\|metallicRoughness\|occlusion\|emissive\)Texture" \
      "$work/$variant/gbuffer.frag" "$work/$variant/lib/material.glsl" && [ "$variant" = untex ]; then
    echo "gbuffer_variants: $variant still samples a material texture" >&2; exit 1
  fi
  glslc --target-env=vulkan1.3 -O -I "$work/$variant" -I shaders -o "$work/$variant/gbuffer.frag.spv" \
    "$work/$variant/gbuffer.frag"
  spirv-val --target-env vulkan1.3 --scalar-block-layout "$work/$variant/gbuffer.frag.spv"
  rm -rf ".gpu/bin/shaders-$variant"
  cp -r .gpu/bin/shaders ".gpu/bin/shaders-$variant"
  cp "$work/$variant/gbuffer.frag.spv" ".gpu/bin/shaders-$variant/"
  echo "gbuffer_variants: .gpu/bin/shaders-$variant"
done
