#!/usr/bin/env bash
# Installs the Debian packages selfsim needs (Debian 12), only if any is missing.
set -euo pipefail
packages=(
  build-essential cmake ninja-build clang libclang-rt-14-dev
  libeigen3-dev libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libfcl-dev liburdfdom-dev nlohmann-json3-dev catch2 libcli11-dev libtinyxml2-dev
  libassimp-dev python3-jsonschema chromium ccache
)
missing=()
# The viewer's page is built with node and npm (docs/viewer.md): Debian's, unless some are there.
command -v node >/dev/null || missing+=(nodejs)
command -v npm >/dev/null || missing+=(npm)
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
