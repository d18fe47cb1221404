#!/usr/bin/env bash
# The one list of Debian packages sceam needs. Used by the README, .ci/run and the Dockerfile.
#   scripts/install-deps.sh            build + test toolchain and -dev packages
#   scripts/install-deps.sh --runtime  only the shared libraries sceamd and sceam-sim load
# Idempotent: packages already installed are skipped by apt.
set -euo pipefail

mode=build
case "${1:-}" in
  "" | --build) mode=build ;;
  --runtime) mode=runtime ;;
  *) echo "usage: $0 [--build|--runtime]" >&2; exit 2 ;;
esac

runtime_packages=(
  ca-certificates
  curl
  libgomp1
  libpng16-16
  libsqlite3-0
  libspdlog1.10
  libfmt9
  libcpp-httplib0.11
  libpolyclipping22
  libgmp10
  libmpfr6
  libpcl-common1.13
  libpcl-registration1.13
  libpcl-kdtree1.13
  libpcl-octree1.13
  libpcl-search1.13
  libflann1.9
  # Offscreen rendering of meshes and maps (no display needed).
  libosmesa6
)

build_packages=(
  build-essential
  cmake
  ninja-build
  pkg-config
  git
  clang-format
  # clang and its libFuzzer runtime build the fuzz targets (scripts/fuzz.sh).
  clang
  libclang-rt-14-dev
  libeigen3-dev
  libcgal-dev
  libboost-dev
  libgmp-dev
  libmpfr-dev
  libnanoflann-dev
  libpolyclipping-dev
  libpcl-dev
  nlohmann-json3-dev
  libcli11-dev
  libcpp-httplib-dev
  libspdlog-dev
  libsqlite3-dev
  libpng-dev
  libosmesa6-dev
  libgtest-dev
  libgmock-dev
  libbenchmark-dev
  # The room-hit scorer in ../shared/tools and the API tests' helpers are Python.
  python3
  python3-numpy
  python3-scipy
  python3-pil
  python3-jsonschema
  python3-yaml
  # The browser test drives headless Chromium (playwright-core comes from npm).
  chromium
  chromium-driver
)

if [[ $mode == runtime ]]; then
  packages=("${runtime_packages[@]}")
else
  packages=("${runtime_packages[@]}" "${build_packages[@]}")
fi

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

export DEBIAN_FRONTEND=noninteractive
sudo_prefix=()
[[ $(id -u) -eq 0 ]] || sudo_prefix=(sudo)
"${sudo_prefix[@]}" apt-get update -q
"${sudo_prefix[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
