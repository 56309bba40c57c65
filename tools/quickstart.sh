#!/usr/bin/env bash
# rast quick start: install what is missing, build, then run or test.
#
#   tools/quickstart.sh run    build in Release and render the default scene to
#                              build/release/default.png
#   tools/quickstart.sh test   build, then run the suite through ctest: all of
#                              it in the sanitizer build, the threaded
#                              rendering tests under ThreadSanitizer, all of
#                              it in Release, then the Debian package of the
#                              Release build (cpack -G DEB, its contents,
#                              lintian: the label `package`)
#   tools/quickstart.sh fuzz [SECONDS]
#                              build the libFuzzer targets with clang and run
#                              each for SECONDS (default 60) with a fixed
#                              seed; fails on any finding (docs/fuzzing.md)
#
# On a fresh Debian 12 machine, run as root, it installs the packages it needs
# with apt-get; run as another user, it prints the one apt-get command needed
# and stops. It is safe to run again: every step only does what is missing.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
mode=${1:-run}
jobs=$(nproc 2>/dev/null || echo 2)

# What building and running needs.
packages=(gcc make cmake pkg-config python3 libpng-dev libosmesa6-dev libcmocka-dev)
# clang and its runtime libraries (libFuzzer, the sanitizers) for the fuzz
# targets, which the test mode's CI run goes on to.
if [ "$mode" = test ] || [ "$mode" = fuzz ]; then
    packages+=(clang libclang-rt-dev)
fi
# Only the tests need these: real-world OBJ files (tests/obj, test_obj_render);
# groff for the manual pages (tests/man); dpkg-shlibdeps (dpkg-dev) and
# lintian for the Debian package (tests/package).
if [ "$mode" = test ]; then
    packages+=(assimp-testmodels glmark2-data groff-base dpkg-dev lintian)
fi

missing_packages() {
    local missing=()
    for p in "${packages[@]}"; do
        if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
            missing+=("$p")
        fi
    done
    echo "${missing[@]:-}"
}

install_missing() {
    local missing
    missing=$(missing_packages)
    [ -z "$missing" ] && return 0
    if [ "$(id -u)" -ne 0 ]; then
        echo "rast needs these packages: $missing" >&2
        echo "install them with:" >&2
        echo "  sudo apt-get update && sudo apt-get install -y $missing" >&2
        exit 1
    fi
    echo "installing: $missing" >&2
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    # shellcheck disable=SC2086
    apt-get install -y -qq --no-install-recommends $missing >/dev/null
}

build() { # preset
    cmake --preset "$1" >/dev/null
    cmake --build --preset "$1" -j "$jobs"
}

install_missing
case "$mode" in
run)
    build release
    ./build/release/bin/rast --version
    ./build/release/bin/rast render -o build/release/default.png
    ;;
test)
    build sanitize
    ctest --preset sanitize -j "$jobs" --no-label-summary
    # ThreadSanitizer on everything that renders with worker threads.
    build tsan
    ctest --preset tsan -j "$jobs" --no-label-summary -L "threads|render|unit"
    build release
    ctest --preset release -j "$jobs" --no-label-summary -LE package
    # The .deb of what passed (tests/package): made and checked last.
    ctest --preset release --no-label-summary -L package
    ;;
fuzz)
    build fuzz
    tests/fuzz/run.sh "${2:-60}"
    ;;
*)
    echo "usage: tools/quickstart.sh run|test|fuzz [SECONDS]" >&2
    exit 2
    ;;
esac
