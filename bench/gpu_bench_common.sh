# Sourced by the bench/*_gpu_bench.sh scripts: the pieces they share.

# Sponza-bench.gltf's BenchCamera node as a --camera pose, for the Draco/WebP Sponza (sponza_cd.glb), which
# has no cameras of its own.
draco_camera="eye=-11,2,-0.3;target=-10,2,-0.3;fov=57.29578;near=0.1;far=100"

# copy_build BUILD FOLDER: BUILD's salamander (stripped) into FOLDER with its shaders/ beside it, as
# gpu/pipelines.cpp looks for them there first (the .d dependency files left out).
copy_build() {
  mkdir -p "$2"
  cp "$1/salamander" "$2/" && strip "$2/salamander"
  cp -r "$1/shaders" "$2/shaders" && rm -f "$2"/shaders/*.d
}

# Bytes of the working tree that travel to the GPU machine with every call (tracked files and untracked
# ones git does not ignore); the carry limit of 64 MiB counts them with the carried folders.
working_tree_bytes() {
  git ls-files -co --exclude-standard -z | xargs -0 du -cb 2>/dev/null | tail -1 | cut -f1
}

# record_card FOLDER: the card, driver, clocks, temperature and power at the start of a run.
record_card() {
  nvidia-smi --query-gpu=name,driver_version,clocks.sm,clocks.max.sm,temperature.gpu,power.draw --format=csv \
    > "$1/nvidia-smi.txt" 2>&1 || true
}
