#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Installs every Debian 12 package needed to build, test, run and package ResetLab.
# Idempotent: when all packages are already installed it does nothing and never calls apt-get.
set -euo pipefail

packages=(
  # Toolchain and build system
  build-essential cmake ninja-build pkg-config git
  # Qt 6, plotting, maths, headless OpenGL
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev qt6-svg-dev libqcustomplot-dev
  libeigen3-dev libtbb-dev libnlopt-cxx-dev libdsdp-dev libosmesa6-dev libgl-dev
  # Tests, benchmarks, JSON and command line
  libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev libcli11-dev
  # The Python module, its tests and examples
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib jupyter-nbconvert python3-ipykernel
  # Headless runs and report checks
  xvfb xauth imagemagick poppler-utils
  # Fuzzing and sanitizers
  clang libclang-rt-14-dev
  # Desktop integration checks, icon rendering, packaging
  desktop-file-utils appstream librsvg2-bin fonts-dejavu-core file dpkg-dev groff-base
  # Runtime
  qt6-qpa-plugins libgl1-mesa-dri
)

# One dpkg-query call for all packages; unknown names simply print nothing (stderr dropped).
installed="$(dpkg-query -W -f='${Package} ${db:Status-Status}\n' "${packages[@]}" 2>/dev/null \
  | awk '$2 == "installed" { print $1 }' || true)"

missing=()
for pkg in "${packages[@]}"; do
  grep -qxF -- "${pkg}" <<<"${installed}" || missing+=("${pkg}")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "debian-deps: all ${#packages[@]} packages are already installed"
  exit 0
fi

echo "debian-deps: installing ${#missing[@]} missing package(s): ${missing[*]}"

as_root=()
if [[ ${EUID} -ne 0 ]]; then
  if ! command -v sudo >/dev/null 2>&1; then
    echo "debian-deps: not running as root and sudo is not available" >&2
    exit 1
  fi
  as_root=(sudo)
fi

"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive \
  apt-get install -y --no-install-recommends "${missing[@]}"
