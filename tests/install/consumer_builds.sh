#!/usr/bin/env bash
# Installs this build into a temporary prefix, builds tests/install/consumer against it with
# find_package(handforge) and, separately, with pkg-config (handforge-datasets.pc), then runs both
# on a pack made by the installed hf-label. Nothing of the source or build tree is on either
# consumer's include or link path.
set -euo pipefail
build=$1 source=$2
root=$(cd "$source/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
"$prefix/bin/hf-label" synth --camera icvl --frames 2 --seed 1 --out "$work/pack.h5" >/dev/null

cmake -S "$source/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/consumer" >/dev/null
cmake_line=$("$work/consumer/pack_summary" "$work/pack.h5")
echo "find_package consumer: $cmake_line"

PKG_CONFIG_PATH=$(dirname "$(find "$prefix" -name handforge-datasets.pc)")
export PKG_CONFIG_PATH
# shellcheck disable=SC2046
c++ -O1 -o "$work/pack_summary_pc" "$source/consumer/pack_summary.cpp" $(pkg-config --cflags --static --libs handforge-datasets)
pc_line=$("$work/pack_summary_pc" "$work/pack.h5")
echo "pkg-config consumer:   $pc_line"

expected_prefix="frames 2 camera icvl fx 240.99 width 320"
for line in "$cmake_line" "$pc_line"; do
  [[ "$line" == "$expected_prefix"* ]] || { echo "FAIL: expected '$expected_prefix…', got '$line'"; exit 1; }
done
if grep -rq "$root\|$build" "$prefix"/lib*/cmake/handforge/ "$PKG_CONFIG_PATH"; then
  echo "FAIL: the installed package names the source or build tree:"; grep -rl "$root\|$build" "$prefix"/lib*/cmake/handforge/ "$PKG_CONFIG_PATH"; exit 1
fi
echo ok
