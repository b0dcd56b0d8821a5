#!/usr/bin/env bash
# StyleIRL set-up: installs what is missing (Debian 12 packages), builds, and runs.
#
#   ./setup.sh demo    install, build (release), open the studio on the demo project (with no
#                      display: a screenshot made on Xvfb), then run the command-line demo
#   ./setup.sh test    install, build (release and sanitizer builds), run the whole test suite
#   ./setup.sh deps    only install the missing packages
#   ./setup.sh build   install and build the release preset (executables in build/bin/)
#
# Needs root or sudo only when a package is missing.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  build-essential cmake ninja-build pkg-config clang libclang-rt-14-dev clang-format clang-tidy
  libeigen3-dev libqhull-dev libassimp-dev nlohmann-json3-dev catch2 libsdl2-dev
  qt6-base-dev libqt6opengl6-dev libgl-dev libgl1-mesa-dri xvfb xauth
)

say() { printf '[setup] %s\n' "$*"; }

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    say "all ${#PACKAGES[@]} required Debian packages are installed"
    return
  fi
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null; then
      sudo="sudo"
    else
      say "missing packages: ${missing[*]}"
      say "run this script as root (or install sudo) so it can install them"
      exit 1
    fi
  fi
  say "installing missing packages: ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {  # build PRESET
  say "configuring and building the '$1' preset"
  cmake --preset "$1" >/dev/null
  cmake --build --preset "$1" -j "$(nproc)"
}

case "${1:-}" in
  deps)
    install_missing
    ;;
  build)
    install_missing
    build release
    ;;
  demo)
    install_missing
    build release
    if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
      say "opening the studio on the demo project: build/bin/styleirl-studio"
      ./build/bin/styleirl-studio assets/projects/demo.styleirl
    else
      shot="$PWD/build/demo-screenshot.png"
      say "no display (DISPLAY is not set): running the studio on a virtual display (Xvfb)"
      xvfb-run -a -s "-screen 0 1600x1000x24" ./build/bin/styleirl-studio \
        assets/projects/demo.styleirl --screenshot "$shot" --at 5 >/dev/null
      say "the studio's window, 5 s into the demo's preview (the normal style in map_crates): $shot"
    fi
    say "running: build/bin/styleirl demo"
    ./build/bin/styleirl demo
    ;;
  test)
    install_missing
    build release
    say "running the test suite (release build)"
    ctest --preset release -j "$(nproc)"
    build asan
    say "running core's tests and the fuzzers under AddressSanitizer + UBSan"
    ctest --preset asan -j "$(nproc)"
    ;;
  *)
    sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
    ;;
esac
