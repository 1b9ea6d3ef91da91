#!/usr/bin/env bash
# The main job: install what is missing, build Release, run the default case (the study's 2D YSZ
# droplet at 45 degrees), extract its metrics and their plots, render its images and movie, and print
# where everything is.
# Usage: bash scripts/quickstart.sh [CASE.toml] ; re-running replaces that case's previous output.
set -euo pipefail
cd "$(dirname "$0")/.."
# OpenMP waiting: splatsph itself picks passive waiting after a short spin (GOMP_SPINCOUNT=300) unless
# OMP_WAIT_POLICY or GOMP_SPINCOUNT is set (solver/cli/main.cpp, docs/performance.md).
bash scripts/setup.sh
build=${SPLAT_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$(nproc)"
case_file=${1:-cases/ysz-2d-45deg.toml}
splatsph="$build/bin/splatsph"
"$splatsph" check --brief "$case_file"
out=$("$splatsph" run "$case_file" --force --print-output-dir)
name=$(basename "$(ls "$out"/*.pvd)" .pvd)
pvd="$out/$name.pvd"
"$splatsph" metrics "$pvd" -o "$out/metrics.csv" --json "$out/summary.json" --plot "$out/plots"
render_rc=0
"$splatsph" render "$pvd" -o "$out/images" || render_rc=$?
if [ "$render_rc" -ne 0 ]; then
  echo "quickstart: rendering failed (exit $render_rc, see above); the run and its metrics are complete" >&2
fi
echo
echo "SplatSPH quick start done:"
echo "  frames (open in ParaView): $pvd"
[ -f "$out/metrics.csv" ] && echo "  metrics:                   $out/metrics.csv, $out/summary.json"
[ -d "$out/plots" ] && echo "  plots:                     $out/plots/ (flattening, mass, phases, front, speed, energy)"
[ -d "$out/images" ] && echo "  images:                    $out/images/ (a montage and a movie: $out/images/*.mp4)"
echo "  run record:                $out/run.json, $out/diagnostics.csv"
exit "$render_rc"
