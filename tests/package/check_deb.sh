#!/usr/bin/env bash
# check_deb.sh - make rast's Debian package and check it (tests/package).
#
#   check_deb.sh BUILD SOURCE [PATH...]
#
# In the build tree BUILD: `cpack -G DEB` (cmake/Packaging.cmake), then
#   - the package holds every file of the list below, each of SOURCE's
#     include/rast/*.h and scenes/bench/*.scene, and each PATH given (the
#     files of the optional programs), all under /usr;
#   - nothing is under /usr/local, outside /usr, or named after the build
#     tree;
#   - its Depends (from dpkg-shlibdeps) name libc6 and libpng;
#   - lintian --fail-on error passes, with the overrides the package
#     carries (packaging/deb/lintian-overrides).
# Any failure is one FAIL line and exit status 1.
set -eu
build=$1 source=$2
shift 2

fail() { echo "FAIL: $*"; exit 1; }

cd "$build"
rm -f rast_*.deb
cpack -G DEB >cpack.log 2>&1 || { cat cpack.log; fail "cpack -G DEB failed"; }
debs=(rast_*.deb)
[ ${#debs[@]} -eq 1 ] && [ -f "${debs[0]}" ] || fail "cpack made no single rast_*.deb: ${debs[*]}"
deb=${debs[0]}
echo "package: $build/$deb"

# The paths of the package's files, without dpkg-deb's leading "./".
contents=$(dpkg-deb -c "$deb" | awk '{ print $6 }' | sed 's|^\./||')

expected=(
    usr/bin/rast
    usr/bin/rast-diff
    usr/lib/librast.a
    usr/lib/cmake/rast/rastConfig.cmake
    usr/lib/cmake/rast/rastConfigVersion.cmake
    usr/lib/cmake/rast/rastTargets.cmake
    usr/lib/cmake/rast/RastImageTest.cmake
    usr/lib/cmake/rast/RastImageTestRun.cmake
    usr/lib/pkgconfig/rast.pc
    usr/share/man/man1/rast.1.gz
    usr/share/man/man1/rast-diff.1.gz
    usr/share/man/man5/rast-scene.5.gz
    usr/share/doc/rast/copyright
    usr/share/doc/rast/changelog.Debian.gz
    usr/share/lintian/overrides/rast
    usr/share/rast/scenes/default.scene
)
for h in "$source"/include/rast/*.h; do
    expected+=("usr/include/rast/${h##*/}")
done
for s in "$source"/scenes/bench/*.scene; do
    expected+=("usr/share/rast/scenes/bench/${s##*/}")
done
expected+=("$@")

missing=0
for p in "${expected[@]}"; do
    if ! grep -qxF "$p" <<<"$contents"; then
        echo "FAIL: $deb lacks /$p"
        missing=1
    fi
done
[ $missing -eq 0 ] || exit 1
echo "contents: all ${#expected[@]} expected files are there"

stray=$(grep -v -e '^$' -e '^usr/$' -e '^usr/.' <<<"$contents" || true)
[ -z "$stray" ] || fail "$deb has files outside /usr: $stray"
local_files=$(grep '^usr/local/' <<<"$contents" || true)
[ -z "$local_files" ] || fail "$deb has files under /usr/local: $local_files"
tree=$(grep -e "_CPack_Packages" -e "${build#/}" -e "${source#/}" <<<"$contents" || true)
[ -z "$tree" ] || fail "$deb has paths of the build or source tree: $tree"

depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
grep -q 'libc6' <<<"$depends" || fail "Depends lacks libc6 (dpkg-shlibdeps did not run?)"
grep -q 'libpng' <<<"$depends" || fail "Depends lacks libpng"

lintian --fail-on error "$deb" || fail "lintian --fail-on error failed on $deb"
echo "lintian --fail-on error: passed"
