#!/usr/bin/env bash
# Installs the Debian 12 packages SplatSPH needs, and only those that are missing.
# Idempotent and quiet when everything is present; runs `apt-get update` only when it must install.
set -euo pipefail

packages=(
  build-essential cmake git
  paraview-dev python3-paraview libdouble-conversion-dev mpi-default-dev
  libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  xvfb xauth qttools5-dev qtxmlpatterns5-dev-tools
  python3-matplotlib python3-scipy  # metrics --plot, compare, splat_zoom.py; the VOF reference's scripts
  ffmpeg  # splatsph render's movie (MP4)
  clang libomp-dev libclang-rt-14-dev  # .ci/run's libFuzzer build of the case parser (tests/fuzz)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

if [ "$(id -u)" != 0 ]; then
  if command -v sudo >/dev/null; then SUDO=sudo; else
    echo "setup: missing packages (${missing[*]}); run as root or install them: apt-get install ${missing[*]}" >&2
    exit 1
  fi
else
  SUDO=
fi

echo "setup: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
