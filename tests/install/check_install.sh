#!/usr/bin/env bash
# Installs a build into a temporary prefix as a user would (`cmake --install`), builds the
# consumer project (tests/install/consumer, copied out of the tree) against it with
# find_package(roomslam), runs its two programs, and runs the installed roomslam's demo from a
# folder outside the source and build trees; then makes the Debian package (`cpack -G DEB`),
# checks the run-time dependencies it declares, and runs the program it holds, unpacked.
#   check_install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1"
source="$2"
work="$(mktemp -d "${TMPDIR:-/tmp}/roomslam-install-XXXXXX")"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
for f in bin/roomslam include/roomslam/core/pipeline/run.h share/roomslam/worlds/demo.json \
         share/roomslam/config/default.json share/doc/roomslam/README.md; do
  test -e "$work/prefix/$f" || { echo "check_install: $f is not installed"; exit 1; }
done
if find "$work/prefix/include" -path '*internal*' | grep -q .; then
  echo "check_install: internal headers were installed"; exit 1
fi
cp -r "$source/tests/install/consumer" "$work/consumer"
# The consumer is compiled as the installed libraries were: the same compiler, and in a sanitizer
# build (scripts/test.sh --sanitize) the same sanitizers and Eigen allocator setting.
cache() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
flags=()
case "$(cache ROOMSLAM_SANITIZE)" in
  address) flags=("-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -DEIGEN_MALLOC_ALREADY_ALIGNED=1"
                  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined") ;;
  thread) flags=("-DCMAKE_CXX_FLAGS=-fsanitize=thread" "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread") ;;
esac
cmake -S "$work/consumer" -B "$work/consumer/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_C_COMPILER="$(cache CMAKE_C_COMPILER)" -DCMAKE_CXX_COMPILER="$(cache CMAKE_CXX_COMPILER)" "${flags[@]}" \
  > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/consumer/build" -j "$(nproc)" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
"$work/consumer/build/map_a_floor" "$work/sequence"
"$work/consumer/build/draw_a_floor" "$work/plan.png"
mkdir "$work/elsewhere"
cd "$work/elsewhere"
"$work/prefix/bin/roomslam" demo -o demo-out > demo.log || { cat demo.log; exit 1; }
test -s demo-out/floorplan.png && test -s demo-out/floorplan.svg

cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/package" > "$work/cpack.log" || { cat "$work/cpack.log"; exit 1; }
deb="$(ls "$work"/package/roomslam_*.deb)"
depends="$(dpkg-deb -f "$deb" Depends)"
for package in libvtk9.1 libpcl-common1.13 libopencv-core406 libbz2-1.0 liblz4-1 libglew2.2 libegl-mesa0 libgl1-mesa-dri; do
  case "$depends" in
    *"$package"*) ;;
    *) echo "check_install: the package does not depend on $package: $depends"; exit 1 ;;
  esac
done
dpkg-deb -x "$deb" "$work/root"
"$work/root/usr/bin/roomslam" config > "$work/config.json"
grep -q '"backend"' "$work/config.json"
echo "check_install: installed, consumer built and ran, demo ran from $work/elsewhere, $(basename "$deb") made and its program ran"
