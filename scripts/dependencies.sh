#!/usr/bin/env bash
# The Debian 12 packages Keypose Studio needs to build, test and run; installs the missing ones
# (apt-get; through sudo when not root). Sourced by run.sh and test.sh. Quick when all are there.
KP_PACKAGES=(
  cmake ninja-build g++ pkg-config clang-format
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev libqt6openglwidgets6 qt6-qpa-plugins
  qt6-multimedia-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools qt6-svg-dev
  libqcustomplot-dev libqcustomplot2.1-qt6
  libfftw3-dev libsndfile1-dev libeigen3-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gstreamer1.0-plugins-base gstreamer1.0-plugins-good
  libgl-dev libgl1-mesa-dri xvfb xauth fonts-noto-cjk qt6-translations-l10n
  libexpat1-dev libcairo2-dev libpango1.0-dev fonts-dejavu-core
  poppler-utils python3-pandas desktop-file-utils appstream shared-mime-info libglib2.0-bin
)

kp_install_dependencies() {
  local missing=()
  local status
  for p in "${KP_PACKAGES[@]}"; do
    status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
    [[ "$status" == "install ok installed" ]] || missing+=("$p")
  done
  [[ ${#missing[@]} -eq 0 ]] && return 0
  echo "Installing Debian packages: ${missing[*]}" >&2
  local sudo=()
  [[ $(id -u) -ne 0 ]] && sudo=(sudo)
  "${sudo[@]}" apt-get update -q >&2 || return 1
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends \
    "${missing[@]}" >&2
}

# Configures and builds into the given folder. Extra arguments go to cmake's configure. The
# folder remembers the arguments it was configured with (.kp-build-flags): when they differ (CI=true
# or --sanitize on an existing build/), it is configured afresh with the new ones, so no old
# flag silently stays; with the same ones nothing is reconfigured.
kp_build() {
  local dir=$1
  shift
  local wanted="-G Ninja -DCMAKE_BUILD_TYPE=Release $*"
  local cached=""
  [[ -f "$dir/.kp-build-flags" ]] && cached=$(<"$dir/.kp-build-flags")
  if [[ ! -f "$dir/build.ninja" || "$cached" != "$wanted" ]]; then
    local fresh=()
    [[ -f "$dir/CMakeCache.txt" ]] && fresh=(--fresh)
    [[ -f "$dir/CMakeCache.txt" ]] && echo "kp_build: configuring $dir afresh for: $wanted" >&2
    cmake "${fresh[@]}" -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >&2 || return 1
    printf '%s' "$wanted" >"$dir/.kp-build-flags"
  fi
  cmake --build "$dir" --parallel "$(nproc)" >&2
}
