#!/usr/bin/env bash
# Installs fsci's build and run dependencies from Debian 12's packages. Idempotent: packages
# already present are skipped, so running it twice costs a second.
set -euo pipefail
pkgs=(build-essential cmake ninja-build git
      libeigen3-dev libsuitesparse-dev libopenblas0-pthread libcgal-dev libhdf5-dev
      libyaml-cpp-dev libspdlog-dev libgtest-dev libbenchmark-dev gmsh libgmsh-dev
      python3-matplotlib)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
