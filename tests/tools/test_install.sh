#!/usr/bin/env bash
# cmake --install gives a tree that runs and builds plugins out of tree:
# install the build, build plugins/rolling_friction's source against the
# installed oobleck with find_package(oobleck), load it into the installed
# binary, and pack the tree as a Debian package with cpack.
set -euo pipefail
src=$1 build=$2
scratch=$build/test-scratch/install
rm -rf "$scratch" && mkdir -p "$scratch"
prefix=$scratch/prefix
cmake --install "$build" --prefix "$prefix" >"$scratch/install.log"
test -x "$prefix/bin/oobleck"
test -f "$prefix/lib/cmake/oobleck/oobleckConfig.cmake"
test -f "$prefix/include/oobleck/framework/core/PluginApi.hpp"

# The researcher's repository: the plugin's own files, nothing of oobleck's.
mine=$scratch/my_repository
mkdir -p "$mine/plugins/rolling_friction" "$mine/plugins/cundall_strack"
cp "$src/plugins/rolling_friction/RollingFriction.cpp" "$mine/plugins/rolling_friction/"
cp "$src/plugins/cundall_strack/CundallStrackSpring.hpp" "$mine/plugins/cundall_strack/"
cmake -S "$src/tests/plugin/out_of_tree" -B "$scratch/plugin" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DPLUGIN_ROOT="$mine" \
  >"$scratch/plugin.log" 2>&1 || { cat "$scratch/plugin.log"; exit 1; }
cmake --build "$scratch/plugin" >>"$scratch/plugin.log" 2>&1 || { cat "$scratch/plugin.log"; exit 1; }
plugin=$scratch/plugin/my_rolling_friction.so
test -f "$plugin"

cat >"$scratch/pair.yaml" <<YAML
units: {tau: 1.0}
domain: {cells: [48, 24, 24]}
run: {steps: 2}
plugins: [$plugin]
modules:
  shape_clumps:
    placement: list
    bodies: [{position: [20, 12, 12], radius: 4, prescribed: true},
             {position: [27.002, 12, 12], radius: 3, prescribed: true, angular_velocity: [0, 0, 1.0e-4]}]
  repulsion: {c0: 1.0e-3, thickness: 0.004}
  coulomb: {}
  rolling_friction: {mu: 0.3, stiffness: 2.0, rolling_mu: 0.1, rolling_stiffness: 1.0}
YAML
out=$("$prefix/bin/oobleck" run "$scratch/pair.yaml" --out "$scratch/run" 2>&1) || { echo "$out"; exit 1; }
grep -q "my_rolling_friction.so" <<<"$out" || { echo "the plugin was not loaded:"; echo "$out"; exit 1; }
grep -q "rolling_friction" <<<"$out"
test -f "$scratch/run/summary.json"

(cd "$scratch" && cpack -G DEB --config "$build/CPackConfig.cmake" >"$scratch/cpack.log" 2>&1) ||
  { cat "$scratch/cpack.log"; exit 1; }
deb=$(ls "$scratch"/oobleck_*.deb)
dpkg-deb -c "$deb" >"$scratch/deb-contents.txt"
grep -q "./usr/bin/oobleck$" "$scratch/deb-contents.txt"
grep -q "./usr/lib/cmake/oobleck/oobleckConfig.cmake$" "$scratch/deb-contents.txt"
echo "installed, built a plugin out of tree, ran it; packed $(basename "$deb")"
