#!/usr/bin/env bash
# Installs the Debian packages the build needs, only those that are missing.
# Idempotent and silent when everything is there. Extra packages (for the
# optional peer comparisons and file-format cross-checks) can be passed as
# arguments: scripts/deps.sh python3-meshio gmsh
set -euo pipefail
need=(cmake g++ make flex bison libeigen3-dev libgtest-dev libbenchmark-dev "$@")
missing=()
for p in "${need[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "deps: installing ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq >/dev/null
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
