#!/usr/bin/env bash
# Shared set-up for ./nefbm and tests/run: install the Debian packages the
# build needs (only those missing, quietly), then build incrementally.
# Sourced, not executed; expects NEFBM_ROOT to be the repository root.

nefbm_packages=(
  cmake g++ make pkg-config ccache
  libembree-dev libopenexr-dev libtbb-dev libyaml-cpp-dev
  libcli11-dev nlohmann-json3-dev libpng-dev libxxhash-dev libtinyobjloader-dev
  libcairo2-dev fonts-dejavu-core
  libgtest-dev libgmock-dev libbenchmark-dev
)
# Added by tests/run (not ./nefbm) and tests/fuzz/run.sh: clang and compiler-rt
# for the libFuzzer harnesses; GCC's ASan, UBSan and TSan runtimes come with g++.
nefbm_fuzz_packages=(clang libclang-rt-14-dev)
# Added by tests/run (not ./nefbm): the one-node Slurm tests/slurm/slurm_test.sh brings up,
# the headless browser tests/pipeline/html_browser_test.cpp opens report.html in, and
# dpkg-shlibdeps for the Debian package tests/install/install_test.sh builds.
nefbm_test_packages=(slurm-wlm munge chromium dpkg-dev)

nefbm_ensure_packages() {
  local missing=() p
  for p in "${nefbm_packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "nefbm: installing ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq >&2 &&
    $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null ||
    { echo "nefbm: could not install ${missing[*]}" >&2; return 1; }
}

# nefbm_build DIR [cmake args...]: configure once, then build incrementally;
# output goes to DIR/build.log and is shown only when the build fails.
nefbm_build() {
  local dir=$1; shift
  mkdir -p "$dir"
  local log="$dir/build.log"
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    cmake -S "$NEFBM_ROOT" -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" >"$log" 2>&1 ||
      { cat "$log" >&2; return 1; }
  fi
  cmake --build "$dir" -j "$(nproc)" >"$log" 2>&1 ||
    { tail -n 60 "$log" >&2; echo "nefbm: build failed, full log in $log" >&2; return 1; }
}
