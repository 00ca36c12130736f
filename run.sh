#!/usr/bin/env bash
# The entry point of the README's two commands, on a fresh Debian 12 machine (as root, or with sudo):
#   ./run.sh demo    install what is missing, build, render the anaglyph demo into out/ and print per-pass times
#   ./run.sh test    install what is missing, build, run every test (lavapipe, validation on)
#   ./run.sh build   install what is missing and build only
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  cmake ninja-build g++ pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers
  glslang-tools glslang-dev spirv-tools
  libglm-dev libglfw3-dev libopenexr-dev libhidapi-dev libyaml-cpp-dev
  catch2 libstb-dev libcli11-dev nlohmann-json3-dev
  xvfb xauth xdotool x11-utils twm xfonts-base
)

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "run.sh: installing ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {
  install_missing
  [ -f build/release/build.ninja ] || cmake --preset release
  cmake --build --preset release
  # The tools (vrgraph, foveabench) are all in build/release/bin; the README's tour calls them by name.
  echo "run.sh: the tools are in build/release/bin; to call them by name, run:" >&2
  echo "  export PATH=\"$PWD/build/release/bin:\$PATH\"" >&2
}

# Tests and the demo pin lavapipe so results do not depend on other installed drivers (docs/platform.md).
export VK_ICD_FILENAMES="${VK_ICD_FILENAMES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json}"

case "${1:-}" in
  demo)
    build
    ./build/release/bin/vrgraph run configs/graphs/anaglyph.yaml --frames 3 --timings --out-dir out --preview
    ;;
  test)
    build
    ctest --preset release
    ;;
  build)
    build
    ;;
  *)
    echo "usage: ./run.sh demo | test | build" >&2
    exit 2
    ;;
esac
