#!/usr/bin/env bash
# cmake --install of this build tree into a temporary prefix; a project outside it
# (consumer/) configured with find_package(gvdx CONFIG), built and run; and the installed gvdx
# command (envs, explore), run from another directory, finding its built-in maps in share/gvdx/maps.
# usage: install_test.sh CMAKE BUILD_DIR CONSUMER_SOURCE CXX_COMPILER BUILD_TYPE LIBDIR [CXX_FLAGS]
# (LIBDIR: CMAKE_INSTALL_LIBDIR, lib or lib/x86_64-linux-gnu)
set -euo pipefail
cmake="$1" build="$(cd "$2" && pwd)" consumer="$(cd "$3" && pwd)" cxx="$4" build_type="$5"
libdir="$6" flags="${7:-}"
T="$(cd "$(mktemp -d)" && pwd -P)"; trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$cmake" --install "$build" --prefix "$T/prefix" >"$T/install.log" || { cat "$T/install.log"; fail "cmake --install"; }
layers=""
for layer in common grid gvd frontier tour explore config sim io viz ompl bench; do
  layers="$layers $libdir/libgvdx_$layer.a"
done
# shellcheck disable=SC2086
for f in bin/gvdx include/gvdx/gvd/gvd.h include/gvdx/explore/registry.h $layers \
         "$libdir/cmake/gvdx/gvdxConfig.cmake" \
         "$libdir/cmake/gvdx/gvdxConfigVersion.cmake" "$libdir/cmake/gvdx/gvdxTargets.cmake" \
         share/gvdx/maps/envs.yaml share/gvdx/maps/env-1.yaml share/gvdx/maps/env-1.pgm \
         share/gvdx/maps/real/LICENSE.md share/gvdx/config/turtlebot3_burger.yaml; do
  [ -e "$T/prefix/$f" ] || fail "cmake --install put no $f"
done
# The export names no path of the build machine's source or build tree.
source_root="$(cd "$consumer/../../.." && pwd)"
if grep -rlF -e "$build" -e "$source_root" "$T/prefix/$libdir/cmake/gvdx"; then fail "the exported package names the build tree"; fi

# The installed command finds the maps beside it, not in the source tree: a moved prefix, another
# working directory, and a mark in the installed copy of envs.yaml that `gvdx envs` must show.
mv "$T/prefix" "$T/moved"
cd "$T"
sed -i 's/description: "Two rooms/description: "installed-copy Two rooms/' "$T/moved/share/gvdx/maps/envs.yaml"
env -u GVDX_MAPS_DIR "$T/moved/bin/gvdx" envs >"$T/envs.txt" || fail "installed gvdx envs"
grep -q "^env-1 .*installed-copy" "$T/envs.txt" ||
  fail "installed gvdx envs did not read share/gvdx/maps: $(head -c 300 "$T/envs.txt")"
env -u GVDX_MAPS_DIR "$T/moved/bin/gvdx" explore --env env-1 --deterministic --out "$T/run" --quiet ||
  fail "installed gvdx explore --env env-1"
grep -qF "\"map\": \"$T/moved/share/gvdx/maps/env-1.yaml\"" "$T/run/result.json" ||
  fail "installed gvdx explore did not run share/gvdx/maps/env-1.yaml: $(grep -o '"map": "[^"]*"' "$T/run/result.json")"

# The consumer, against the installed package only.
"$cmake" -S "$consumer" -B "$T/consumer-build" -DCMAKE_PREFIX_PATH="$T/moved" \
         -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE="$build_type" \
         -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" >"$T/configure.log" 2>&1 ||
  { cat "$T/configure.log"; fail "consumer configure"; }
"$cmake" --build "$T/consumer-build" >"$T/build.log" 2>&1 || { cat "$T/build.log"; fail "consumer build"; }
"$T/consumer-build/gvdx_consumer" || fail "consumer run"
echo "PASS: install, installed gvdx envs and explore, find_package(gvdx), consumer"
