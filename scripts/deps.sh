#!/usr/bin/env bash
# Installs the Debian packages the build needs, only those that are missing.
# Idempotent and silent when everything is there.
#   scripts/deps.sh            build dependencies
#   scripts/deps.sh --tools    also the peers the tests load our files with
#                              (meshio, Netgen, Gmsh, TetGen) and DOLFINx,
#                              the solver python/tests/test_dolfinx_poisson.py
#                              solves on our second-order meshes; a failure
#                              to install these only warns: their tests skip.
set -euo pipefail
# pybind11-dev, python3-pybind11, python3-dev: the Python module (python/);
# python3-numpy, python3-pytest: its arrays and its tests. Without them the
# C++ build still succeeds and the Python tests skip.
need=(cmake g++ make ninja-build flex bison libeigen3-dev libgtest-dev libbenchmark-dev
      pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest)
tools=()
if [ "${1:-}" = "--tools" ]; then
  tools=(python3-meshio python3-netgen gmsh python3-gmsh tetgen python3-dolfinx)
fi
missing_of() {
  local p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || echo "$p"
  done
}
missing=($(missing_of "${need[@]}"))
missing_tools=($(missing_of "${tools[@]}"))
[ ${#missing[@]} -eq 0 ] && [ ${#missing_tools[@]} -eq 0 ] && exit 0
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq >/dev/null || echo "deps: apt-get update failed" >&2
if [ ${#missing[@]} -gt 0 ]; then
  echo "deps: installing ${missing[*]}" >&2
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
if [ ${#missing_tools[@]} -gt 0 ]; then
  echo "deps: installing ${missing_tools[*]}" >&2
  # One at a time if all at once fails, so that one missing peer (DOLFINx
  # pulls in ~180 packages) does not keep the others away.
  $SUDO apt-get install -y -qq --no-install-recommends "${missing_tools[@]}" >/dev/null ||
    for p in "${missing_tools[@]}"; do
      $SUDO apt-get install -y -qq --no-install-recommends "$p" >/dev/null ||
        echo "deps: warning: could not install $p; the tests that use it will skip" >&2
    done
fi
