#!/usr/bin/env bash
# Installs everything terraclean needs on a fresh Debian 12 machine: the
# system -dev packages and the headless browser the console's tests use (only
# those missing), a virtual environment in .venv,
# and the package itself with its test extras. Safe to run again.
#
#   bash scripts/setup.sh            # then: source .venv/bin/activate
#   bash scripts/setup.sh --core     # only what `terraclean simulate` needs
#
# --core leaves out the test and study extras (PyTorch, Stable-Baselines3,
# Ray, Jupyter's runner, ...) and the headless browser, so that the demo
# does not wait for them; a later plain run adds them to the same build.
#
# Environment: TERRACLEAN_VENV (default .venv), TERRACLEAN_BUILD_DIR (where
# pip keeps the CMake build, default build/release), PYTHON (default python3).
set -euo pipefail
cd "$(dirname "$0")/.."

core_only=0
case "${1:-}" in
  "") ;;
  --core) core_only=1 ;;
  *) echo "usage: bash scripts/setup.sh [--core]; got: $*" >&2; exit 2 ;;
esac

apt_packages=(
  build-essential cmake ninja-build pkg-config python3 python3-venv python3-dev
  libeigen3-dev libbox2d-dev nlohmann-json3-dev libcli11-dev
  libopencv-dev libopencv-contrib-dev
  libgtest-dev libbenchmark-dev
)
((core_only)) || apt_packages+=(chromium chromium-driver)

missing=()
for package in "${apt_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if ((${#missing[@]})); then
  echo "==> installing system packages: ${missing[*]}"
  sudo_cmd=()
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null || { echo "need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
    sudo_cmd=(sudo)
  fi
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

venv=${TERRACLEAN_VENV:-.venv}
python=${PYTHON:-python3}
if [[ ! -x "$venv/bin/python" ]]; then
  echo "==> creating virtual environment $venv"
  "$python" -m venv "$venv"
fi
"$venv/bin/python" -m pip install --quiet --upgrade pip
# The build's own requirements (pyproject.toml's build-system) go into the
# environment, and the build uses them there, rather than in a fresh
# temporary environment per install: pybind11's headers then keep their
# path, so that a second install (test.sh after demo.sh) does not recompile
# the bindings. CMake and Ninja are the system's.
"$venv/bin/python" -m pip install --quiet "scikit-build-core>=0.10" "pybind11>=2.12"

build_dir=${TERRACLEAN_BUILD_DIR:-build/release}
echo "==> building and installing terraclean (C++ core, CLI, Python package) into $venv"
package=".[test]"
((core_only)) && package="."
"$venv/bin/python" -m pip install --quiet --no-build-isolation "$package" \
  -Cbuild-dir="$build_dir" ${TERRACLEAN_CMAKE_DEFINES:-}
echo "==> ready: source $venv/bin/activate"
