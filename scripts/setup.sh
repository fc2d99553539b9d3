#!/usr/bin/env bash
# Installs what is missing on Debian 12 (only what is missing: a second run
# costs nothing), then configures and builds silimp in Release into build/.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make pkg-config
  libocct-data-exchange-dev libosd-dev libeigen3-dev libopenimageio-dev libcairo2-dev
  libtbb-dev libcli11-dev nlohmann-json3-dev libassimp-dev
  libavcodec-dev libavformat-dev libswscale-dev ffmpeg libwebp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-distributed
  librsvg2-bin poppler-utils)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" = 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake --preset release >/dev/null
cmake --build build -j"$(nproc)"

# `python3 -c "import silimp"` from the build tree: a .pth file in Debian's
# Python's user site names build/python (remove it to undo; docs/python.md).
site="$(/usr/bin/python3 -m site --user-site)"
mkdir -p "$site"
echo "$PWD/build/python" >"$site/silimp-build.pth"
