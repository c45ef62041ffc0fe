#!/usr/bin/env bash
# Set-up, build and run in one step, on a fresh Debian machine as well:
#   ./dev.sh example   builds (installing missing Debian packages first) and runs a bundled example headless
#   ./dev.sh test      builds the same way and runs the whole test suite (C++ unit tests and `yade --test`)
#   ./dev.sh build     only installs what is missing and builds
# BUILD_DIR (default: build), JOBS (default: number of cores) and YADE_REAL (the precision of the build:
# double, long double or float128; default double) can be set in the environment.
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")"
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}

PACKAGES=(cmake ninja-build g++ libeigen3-dev libboost-python-dev libboost-iostreams-dev libboost-serialization-dev
	libsqlite3-dev libgtest-dev python3-dev python3-numpy python3-matplotlib python3-ipython python3-mpmath python3-meshio python3-gengeo gmsh libgts-bin chromium)

install_missing() {
	local missing=()
	for p in "${PACKAGES[@]}"; do
		dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
	done
	[ ${#missing[@]} -eq 0 ] && return 0
	echo "Installing missing Debian packages: ${missing[*]}"
	local sudo=""
	[ "$(id -u)" -ne 0 ] && sudo="sudo"
	$sudo apt-get update -q
	DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
}

build() {
	install_missing
	if [ ! -f "$BUILD_DIR/build.ninja" ]; then
		cmake -S . -B "$BUILD_DIR" -G Ninja -DPython3_EXECUTABLE=/usr/bin/python3 ${YADE_REAL:+"-DYADE_REAL=$YADE_REAL"}
	elif [ -n "${YADE_REAL:-}" ]; then
		cmake -S . -B "$BUILD_DIR" "-DYADE_REAL=$YADE_REAL" > /dev/null
	fi
	cmake --build "$BUILD_DIR" -j "$JOBS"
}

case "${1:-}" in
	build) build ;;
	example)
		build
		"$BUILD_DIR/bin/yade" -n -x examples/hello-scene.py
		;;
	test)
		build
		cd "$BUILD_DIR" && ctest --output-on-failure -j "$JOBS"
		;;
	*)
		echo "usage: $0 example|test|build" >&2
		exit 2
		;;
esac
