#!/usr/bin/env bash
# Sets up geoik on a fresh Debian machine with Python 3.10+: the system packages it builds
# with (only those missing), a virtual environment in .venv, geoik with its test extras (which
# include the peer solvers it is compared with and matplotlib), and the C++ microbenchmark in
# build/bench, where `geoik evaluate` finds it.
set -euo pipefail
cd "$(dirname "$0")/.."

missing=()
[ -f /usr/include/eigen3/Eigen/Core ] || missing+=(libeigen3-dev)
[ -f /usr/include/benchmark/benchmark.h ] || missing+=(libbenchmark-dev)
command -v g++ >/dev/null || missing+=(g++)
command -v cmake >/dev/null || missing+=(cmake)
python3 -c 'import ensurepip' 2>/dev/null || missing+=(python3-venv)
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" = 0 ] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
fi

# The Python module is built for every instruction set and picks one at import, as
# `pip install .` builds it anywhere. `scripts/setup.sh evaluate` also builds it for this CPU
# (-march=native), the yardstick `geoik evaluate` times the portable builds against (the
# tests do without: one build fewer). The microbenchmark is built for this CPU.
# GEOIK_NATIVE=OFF leaves both out.
GEOIK_NATIVE="${GEOIK_NATIVE:-ON}"
if [ "${1:-}" = evaluate ] && [ "$GEOIK_NATIVE" = ON ] && [ "$(uname -m)" = x86_64 ]; then
  export GEOIK_PYTHON_ISAS="${GEOIK_PYTHON_ISAS:-base;avx2;avx512;native}"
elif [ -n "${1:-}" ] && [ "$1" != evaluate ]; then
  echo "usage: scripts/setup.sh [evaluate]" >&2
  exit 2
fi
export CMAKE_BUILD_PARALLEL_LEVEL="${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}"

# The benchmark builds beside pip (measured here the same day: the set-up 461 s so, 535 s with
# the benchmark after pip).
cmake -S . -B build/bench -DCMAKE_BUILD_TYPE=Release -DGEOIK_BUILD_BENCH=ON \
  -DGEOIK_INSTALL=OFF -DGEOIK_NATIVE="$GEOIK_NATIVE" >/dev/null
cmake --build build/bench --target geoik_bench -j 2 >build/bench/build.log 2>&1 &
bench=$!

[ -x .venv/bin/python ] || python3 -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip
# --no-compile: no byte-compiling of every installed module (dask, matplotlib, urchin's
# renderer...), 44 of pip's 77 s here; Python compiles what is imported, once, as it is.
.venv/bin/python -m pip install -q --no-compile ".[test]"

wait "$bench" || { cat build/bench/build.log >&2; exit 1; }
