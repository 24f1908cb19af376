#!/usr/bin/env bash
# Shared set-up for ./nefbm and tests/run: install the Debian packages the
# build needs (only those missing, saying so), then build incrementally.
# Sourced, not executed; expects NEFBM_ROOT to be the repository root.

nefbm_packages=(
  cmake g++ make pkg-config ccache
  libembree-dev libopenexr-dev libtbb-dev libyaml-cpp-dev
  libcli11-dev nlohmann-json3-dev libpng-dev libxxhash-dev libtinyobjloader-dev
  libcairo2-dev fonts-dejavu-core libceres-dev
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
  echo "nefbm: installing ${#missing[@]} missing Debian packages with apt-get (${missing[*]});" \
    "once per machine, a few minutes on a fresh one" >&2
  local sudo="" log
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  log=$(mktemp "${TMPDIR:-/tmp}/nefbm-apt.XXXXXX")
  local status=0
  if [ -t 2 ]; then  # apt-get's own lines, a few a package, on a terminal
    { $sudo apt-get update -q && $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"; } 2>&1 |
      tee "$log" >&2
    status=${PIPESTATUS[0]}
  else
    { $sudo apt-get update -qq && $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"; } >"$log" 2>&1 ||
      status=$?
  fi
  if [ "$status" -ne 0 ]; then
    tail -n 20 "$log" >&2
    echo "nefbm: could not install ${missing[*]} (apt-get's output above)" >&2
    rm -f "$log"
    return 1
  fi
  rm -f "$log"
}

# The CPU seconds one C++ file of this project takes to compile in Release
# without ccache, on average (14 files timed on the 2-core reference machine:
# 1 to 9 s, mean about 5); the first build's estimate is that times the file
# count over the cores.
nefbm_seconds_a_file=5

# Reads cmake --build's output and keeps one line on the terminal up to date
# with the step being built ("[ 42%] core/model/fresnel.cpp"); the lines say
# nothing when there is nothing to build.
nefbm_show_progress() {
  local line shown=0 width=${COLUMNS:-80}
  while IFS= read -r line; do
    case $line in
      \[*%\]\ Building*|\[*%\]\ Linking*)
        line=${line/Building CXX object /}
        line=${line/CMakeFiles\/*.dir\//}
        line=${line%.o}
        printf '\r\033[K%s' "${line:0:$((width - 1))}" >&2
        shown=1
        ;;
    esac
  done
  [ $shown -eq 1 ] && printf '\r\033[K' >&2
  return 0
}

# nefbm_build DIR [cmake args...]: configure once, then build incrementally;
# output goes to DIR/build.log. On a terminal the step being built is shown
# as it goes; otherwise nothing is, and a failed build shows the log's tail.
nefbm_build() {
  local dir=$1; shift
  mkdir -p "$dir"
  local log="$dir/build.log"
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    local files cores
    files=$(find "$NEFBM_ROOT/core" "$NEFBM_ROOT/pipeline" "$NEFBM_ROOT/tests" -name '*.cpp' -not -path '*/fuzz/*' 2>/dev/null | wc -l)
    cores=$(nproc)
    echo "nefbm: first build in $dir: configuring, then compiling $files C++ files; roughly" \
      "$(( (files * nefbm_seconds_a_file / cores + 59) / 60 )) minutes on $cores cores (ccache makes" \
      "later builds quick); full log in $log" >&2
    cmake -S "$NEFBM_ROOT" -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" >"$log" 2>&1 ||
      { cat "$log" >&2; return 1; }
  fi
  local status=0
  if [ -t 2 ]; then
    cmake --build "$dir" -j "$(nproc)" 2>&1 | tee "$log" | nefbm_show_progress
    status=${PIPESTATUS[0]}
  else
    cmake --build "$dir" -j "$(nproc)" >"$log" 2>&1 || status=$?
  fi
  [ "$status" -eq 0 ] ||
    { tail -n 60 "$log" >&2; echo "nefbm: build failed, full log in $log" >&2; return 1; }
}
