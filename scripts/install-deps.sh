#!/usr/bin/env bash
# Installs what gvdx needs to build and test, from Debian 12's packages (run as root).
# Each package and why: docs/dependencies.md.
set -euo pipefail
packages=(build-essential cmake pkg-config python3
          libyaml-cpp-dev libpng-dev libcli11-dev nlohmann-json3-dev libompl-dev
          libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
          libsqlite3-dev sqlite3 librsvg2-dev libgtest-dev libgmock-dev libbenchmark-dev
          chromium fonts-dejavu-core)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
