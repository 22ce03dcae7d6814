#!/usr/bin/env bash
# Installs the Debian 12 packages hexaglide needs. Idempotent; silent when all are present.
#   bash scripts/setup.sh [fuzz] [package] [examples] [cluster]
# Without arguments: what building, running and testing need. `fuzz` adds clang and libFuzzer
# (scripts/fuzz.sh); `package` adds dpkg-dev, whose dpkg-shlibdeps CPack uses (scripts/package.sh);
# `examples` adds matplotlib, which the Python examples plot with (examples/python); `cluster`
# adds slurm-wlm and munge, the one-node Slurm cluster of tests/slurm/cluster_test.sh.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libeigen3-dev libcli11-dev libmuparser-dev nlohmann-json3-dev libedit-dev
  libosmesa6-dev libpng-dev libfreetype-dev libstb-dev fonts-dejavu-core
  libgtest-dev libbenchmark-dev librapidcheck-dev clang-format-14
  libboost-dev libceres-dev
  pybind11-dev python3-dev python3-numpy python3-pytest
  ffmpeg
)
for extra in "$@"; do
  case "$extra" in
    fuzz) packages+=(clang libclang-rt-14-dev) ;;
    package) packages+=(dpkg-dev) ;;
    examples) packages+=(python3-matplotlib) ;;
    cluster) packages+=(slurm-wlm munge) ;;
    *) echo "setup.sh: unknown group '$extra' (fuzz, package, examples, cluster)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -ne 0 ]; then
  echo "hexaglide: missing packages: ${missing[*]}; run this as root or: sudo apt-get install ${missing[*]}" >&2
  exit 1
fi
echo "hexaglide: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq >/dev/null
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
