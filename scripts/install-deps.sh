#!/usr/bin/env bash
# Installs the Debian 12 packages Salamander builds, tests and runs with. Idempotent: installs only what
# is missing, runs `apt-get update` at most once. As root directly, otherwise through sudo, otherwise it
# prints the list for the user and fails.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config clang libclang-rt-14-dev
  libvulkan-dev vulkan-validationlayers mesa-vulkan-drivers glslc spirv-tools
  libglm-dev libglfw3-dev libtinygltf-dev nlohmann-json3-dev libstb-dev libdraco-dev libwebp-dev
  libmeshoptimizer-dev libspng-dev libturbojpeg0-dev zlib1g-dev
  libimgui-dev libcli11-dev libspdlog-dev libgtest-dev libbenchmark-dev
  librenderdoc-dev renderdoccmd python3-renderdoc xvfb xauth
)
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}"
if [ "$(id -u)" -eq 0 ]; then
  run_as_root=()
elif command -v sudo >/dev/null 2>&1; then
  run_as_root=(sudo)
else
  echo "install-deps: these Debian packages are missing and there is no root or sudo to install them:" >&2
  echo "  apt-get install ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${run_as_root[@]}" apt-get update -qq
"${run_as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
