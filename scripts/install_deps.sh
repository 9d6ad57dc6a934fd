#!/usr/bin/env bash
# Installs the Debian 12 packages wcmps needs, only those that are missing (idempotent,
# non-interactive). Run as root (or with sudo available).
set -euo pipefail
packages=(build-essential cmake git libeigen3-dev libfmt-dev libspdlog-dev nlohmann-json3-dev doctest-dev libomp-dev python3-matplotlib)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all packages present"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq || echo "install_deps: apt-get update failed; trying the cached package lists" >&2
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
