#!/usr/bin/env bash
# Installs every Debian package Thermo-LIO builds, runs and tests with, and the npm packages of the web app
# and of the tests.
# Idempotent: installs only what is missing (apt-get update only then), --no-install-recommends.
# Usage: deploy/install-deps.sh [--runtime-only]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
top="$(cd "$here/.." && pwd)"

runtime_only=0
[[ "${1:-}" == "--runtime-only" ]] && runtime_only=1

# What the programs need at run time on a rig.
runtime_packages=(
  libddsc0debian cyclonedds-tools   # Eclipse Cyclone DDS (and ddsperf, idlc)
  libdraco7                         # Draco point-cloud compression
  libyaml-cpp0.7 libspdlog1.10 libzstd1 liblz4-1 libsystemd0 libssl3
  libaravis-0.8-0 aravis-tools      # GigE Vision camera driver (and the stock arv-fake-gv-camera-0.8)
  libembree3-3 libassimp5           # simulator: ray casting, OBJ/PLY meshes
  libpcl-common1.13 libpcl-filters1.13 libpcl-kdtree1.13 libpcl-search1.13  # PCL (point-cloud algorithms)
  libpcl-io1.13                     # PCL: PCD export
  libpcl-features1.13 libpcl-registration1.13 libpcl-sample-consensus1.13  # PCL: registering sessions (align)
  libpcl-segmentation1.13 libpcl-octree1.13  # PCL: region growing (anomalies, components)
  libopencv-core406 libopencv-imgproc406 libopencv-imgcodecs406  # OpenCV: PNG views of the model, plots
  libopencv-contrib406 fonts-dejavu-core  # OpenCV's FreeType text (DejaVu Sans) in the model's PNG views
)
# Not on a rig: chromium, which `thermolio-analyze report` prints its PDF with. Reports are written where the
# sessions are analysed (an office machine, where the build packages below bring it), and a rig would carry
# a browser for nothing; without it the report's HTML is still written (exit 1, or --no-pdf).
# What building and testing needs in addition.
build_packages=(
  build-essential cmake ninja-build pkg-config git ccache
  clang lld libclang-rt-14-dev      # fuzzing (libFuzzer) and the sanitizer build
  cyclonedds-dev libdraco-dev libyaml-cpp-dev libspdlog-dev libcli11-dev nlohmann-json3-dev
  libzstd-dev liblz4-dev libsystemd-dev libssl-dev libeigen3-dev
  libaravis-dev libusb-1.0-0-dev libembree-dev libassimp-dev libopencv-dev  # (libusb: aravis-0.8.pc names it)
  libpcl-dev                        # PCL; its headers stay in .cpp files (compile time)
  pcl-tools                         # pcl_ply2pcd etc.: independent readers of our PLY/PCD exports in the tests
  libgtest-dev libgmock-dev libbenchmark-dev
  python3                           # small helpers in the test scripts
  chromium                          # the browser tests of the web app (tests/browser, headless); report's PDF
  poppler-utils                     # pdfinfo, pdftoppm: independent readers of the report's PDF in the tests
  iproute2 nftables                 # the viewer benchmark's emulated Wi-Fi link (netns, veth, tbf, random drops)
)

packages=("${runtime_packages[@]}")
(( runtime_only )) || packages+=("${build_packages[@]}")
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  status="$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)"
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

SUDO=""
[[ "$(id -u)" -ne 0 ]] && SUDO="sudo"
if (( ${#missing[@]} )); then
  echo "install-deps: installing ${missing[*]}"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "install-deps: all ${#packages[@]} Debian packages present"
fi

# npm packages, each folder pinned by its lockfile: the web app's (three, draco3d, esbuild: bundled at build
# time, so the rig serves it without internet), and for the tests the reference MCAP reader (@mcap/core) for
# every recording, a LAS parser (the copc package) for every LAS export, playwright-core for the browser tests,
# the stock WebSocket client (ws) of the viewer benchmark, and node-mavlink, the MAVLink peer of the IMU tests.
if (( ! runtime_only )); then
  for name in clients/view/web tests/mcap-reader tests/las-reader tests/browser tests/bench/view tests/mavlink-peer; do
    folder="$top/$name"
    stamp="$folder/node_modules/.thermolio-lock"
    if [[ ! -f "$stamp" ]] || ! cmp -s "$folder/package-lock.json" "$stamp"; then
      echo "install-deps: npm ci in $name"
      npm ci --prefix "$folder" --no-audit --no-fund --loglevel=error
      cp "$folder/package-lock.json" "$stamp"
    else
      echo "install-deps: npm packages of $name present"
    fi
  done
fi
