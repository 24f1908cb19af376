#!/usr/bin/env bash
# What `cmake --install` and CPack ship, used as a render node would use it:
# installs the build into a temporary prefix, runs the quickstart job from a
# folder outside the source tree with the installed binary alone (no
# --catalog, no NEFBM_CATALOG: the installed catalog must be the default),
# checks that the prefix still works once moved, then builds the Debian
# package and checks its contents and dependencies.
#
#   tests/install/install_test.sh BUILD_DIR SOURCE_DIR
#
# Exit 0 passed, 1 failed.
set -euo pipefail

build=${1:?usage: install_test.sh BUILD_DIR SOURCE_DIR}
src=${2:?usage: install_test.sh BUILD_DIR SOURCE_DIR}
src=$(cd "$src" && pwd)
fail() { echo "FAIL: $*"; exit 1; }

work=$(mktemp -d /tmp/nefbm_install.XXXXXX)
trap 'rm -rf "$work"' EXIT
unset NEFBM_CATALOG NEFBM_RESULTS
prefix=$work/prefix

cmake --install "$build" --prefix "$prefix" >"$work/install.log" 2>&1 || { cat "$work/install.log"; fail "cmake --install"; }
for f in bin/nefbm share/nefbm/jobs/quickstart.yaml share/nefbm/jobs/README.md share/nefbm/configs/scenes/furnace.yaml \
         share/nefbm/configs/meshes share/doc/nefbm/README.md; do
  [ -e "$prefix/$f" ] || fail "$f not installed"
done
shipped=$(find "$src/configs/materials" -name '*.yaml' | wc -l)
installed=$(find "$prefix/share/nefbm/configs/materials" -name '*.yaml' | wc -l)
[ "$installed" -eq "$shipped" ] || fail "$installed materials installed, $shipped in the source tree"

# From a folder of its own, as a user on a node without the source tree.
mkdir "$work/node"
cd "$work/node"
catalog=$prefix/share/nefbm/configs/materials
"$prefix/bin/nefbm" --help | grep -q -- "--catalog TEXT=$catalog " || fail "the default catalog is not the installed one: $("$prefix/bin/nefbm" --help | grep -- --catalog)"
listed=$("$prefix/bin/nefbm" materials --json | grep -o '"id"' | wc -l)
[ "$listed" -eq "$shipped" ] || fail "nefbm materials lists $listed materials, $shipped installed"
timeout 300 "$prefix/bin/nefbm" run "$prefix/share/nefbm/jobs/quickstart.yaml" --run-id q >"$work/run.log" 2>&1 ||
  { cat "$work/run.log"; fail "the quickstart failed from the prefix"; }
run=$work/node/results/quickstart/q
grep -q '"ok": true' "$run/manifest.json" || fail "the quickstart's manifest is not ok"
grep -q "\"catalog\": \"$catalog\"" "$run/run.json" || fail "the run did not read the installed catalog: $(cat "$run/run.json")"
for f in furnace/image.exr standard-object/image.exr report.html; do [ -s "$run/$f" ] || fail "$f missing"; done
grep -aq "$prefix/share/nefbm/configs/scenes/furnace.yaml" "$run/furnace/image.exr" || fail "the furnace was not the installed scene"

# The prefix may move: the catalog is found relative to the binary.
mv "$prefix" "$work/moved"
"$work/moved/bin/nefbm" --help | grep -q -- "--catalog TEXT=$work/moved/share/nefbm/configs/materials " ||
  fail "a moved prefix does not find its catalog"

# The Debian package: the same files under /usr, and what it needs to run.
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/pkg" >"$work/cpack.log" 2>&1 || { cat "$work/cpack.log"; fail "cpack"; }
deb=$(ls "$work"/pkg/nefbm_*.deb)
contents=$(dpkg-deb -c "$deb")
for f in ./usr/bin/nefbm ./usr/share/nefbm/configs/materials/0221-red-dirt.yaml ./usr/share/nefbm/jobs/quickstart.yaml \
         ./usr/share/doc/nefbm/README.md; do
  grep -q " $f\$" <<<"$contents" || fail "$f not in the package"
done
depends=$(dpkg-deb -f "$deb" Depends)
for d in fonts-dejavu-core libembree3 libtbb libopenexr libyaml-cpp libcairo2; do
  grep -q "$d" <<<"$depends" || fail "the package does not depend on $d: $depends"
done
dpkg-deb -x "$deb" "$work/deb"
"$work/deb/usr/bin/nefbm" --help | grep -q -- "--catalog TEXT=$work/deb/usr/share/nefbm/configs/materials " ||
  fail "the packaged binary does not default to the packaged catalog"
echo "PASS"
