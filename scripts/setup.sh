#!/usr/bin/env bash
# Installs the Debian 12 packages cartpole-smc needs. Idempotent: does nothing
# when all are present. Without root it prints the command to run instead.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libeigen3-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev
  libbullet-dev liburdfdom-dev libceres-dev libboost-dev
  libosmesa6-dev libstb-dev libpng-dev
  ffmpeg gnuplot-nox
  pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest python3-matplotlib
)

# One dpkg-query for all (one per package took ~0.4 s of every paper.sh).
declare -A installed=()
while read -r name status; do
  [ "$status" = "install ok installed" ] && installed[$name]=1
done < <(dpkg-query -W -f='${Package} ${Status}\n' "${packages[@]}" 2>/dev/null || true)
missing=()
for p in "${packages[@]}"; do
  [ -n "${installed[$p]:-}" ] || missing+=("$p")
done

if [ "${#missing[@]}" -eq 0 ]; then
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "cartpole-smc needs these Debian packages; run as root:" >&2
  echo "  apt-get update && apt-get install -y ${missing[*]}" >&2
  exit 1
fi

echo "installing: ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
