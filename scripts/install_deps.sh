#!/usr/bin/env bash
# Installs what a fresh Debian 12 machine lacks to build, test and run poleguard.
# Fast when everything is already there: apt is only called for missing packages.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git ccache
  liblcm-dev liblcm-bin liblcm-java default-jdk-headless libglib2.0-dev
  libeigen3-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-highgui-dev
  libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev libzstd-dev libsodium-dev
  libfreenect-dev freenect
  libgtest-dev libgmock-dev libbenchmark-dev clang libclang-rt-14-dev
  iproute2 util-linux procps parallel
  default-jre libjchart2d-java xvfb x11-apps netpbm gnuplot-nox systemd
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install_deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update
"${sudo_cmd[@]}" apt-get -o DPkg::Lock::Timeout=600 install -y --no-install-recommends "${missing[@]}"
