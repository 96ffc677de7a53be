#!/usr/bin/env bash
# Installs the Debian packages the project needs, once. Quiet and quick when all are present.
# Run as root (CI does); as another user it uses sudo when available.
set -euo pipefail

packages=(
  g++ cmake make ninja-build pkg-config
  libcli11-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libbox2d-dev libboost-dev
  libgraphviz-dev
  chromium  # tests only: the report's browser test loads the page headless
)
optional=(clang libclang-rt-14-dev python3)

missing=()
for p in "${packages[@]}" "${optional[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null; then SUDO=sudo; else
    echo "install-deps: missing packages (${missing[*]}); run this script as root" >&2; exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
