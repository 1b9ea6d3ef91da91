#!/usr/bin/env bash
# The whole test suite: install what is missing, build Release, run every CTest test.
# Usage: bash scripts/test.sh [extra ctest arguments, e.g. -L physics]
set -euo pipefail
cd "$(dirname "$0")/.."
# OpenMP threads wait passively: spinning threads at the ~14 barriers of a step slow a shared or
# oversubscribed machine (parallel tests) several-fold (docs/performance.md).
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
bash scripts/setup.sh
build=${SPLAT_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DSPLAT_WERROR="${SPLAT_WERROR:-OFF}" >/dev/null
cmake --build "$build" -j "$(nproc)"
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" "$@"
