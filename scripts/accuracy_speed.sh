#!/usr/bin/env bash
# The accuracy-against-speed study of the reference case (issue 13): runs four `splatsph study` matrices,
# draws each run's splat, and writes docs/accuracy-speed.md with its Pareto plots and the numbers the
# quality presets quote (docs/accuracy-speed/).
#
#   bash scripts/accuracy_speed.sh [-j RUNS] [--out DIR] [--report-only]
#
#   2d-ladder cases/ysz-2d-45deg.toml to 10 us on the whole ladder dx = 3, 1.5, 0.75, 0.375 um and the two
#             noise runs: the resolution's cost and error, and the numbers the 2D quality presets quote
#   3d-ladder cases/ysz-3d-45deg.toml to 10 us on the 3D ladder dx = 3, 2, 1.5 um and the two noise runs
#             (at the case's dx): the same for the 3D presets
#   2d-10us   the same to 10 us: the ladder dx = 3, 1.5, 0.75 um and, at 1.5 um,
#             one choice changed at a time (every kernel, h/dx, c0, CFL coefficient, density formulation,
#             viscosity, heat off) and the impact speed x (1 +- 1e-6), the noise floor
#   2d-solid  the same case to complete solidification: the ladder dx = 3, 1.5, 0.75 um, and the 1.5 um
#             run without the quiescent freeze (capped at 300 us) -- what that shortcut costs and changes
#
# Resumable: finished runs are kept, interrupted ones continue from their checkpoints. On the 2-core
# reference machine the 34 runs take about 5.5 CPU-hours (the 2D 0.375 um rung about 32 minutes, the 3D
# 1.5 um rung about 80), about 3.5 hours two at a time (the report lists every run's wall and CPU time).
# Needs the Release build (README, Quick start).
set -euo pipefail
cd "$(dirname "$0")/.."

OUT=out/accuracy-speed
J=2
RUN=1
while [ $# -gt 0 ]; do
  case "$1" in
    -j) J="$2"; shift 2 ;;
    --out) OUT="$2"; shift 2 ;;
    --report-only) RUN=0; shift ;;
    -h|--help) sed -n '2,19p' "$0"; exit 0 ;;
    *) echo "accuracy_speed.sh: unknown argument '$1' (allowed: -j RUNS, --out DIR, --report-only)" >&2; exit 2 ;;
  esac
done

BIN=${SPLATSPH:-build/bin/splatsph}
if [ ! -x "$BIN" ]; then
  echo "accuracy_speed.sh: $BIN is missing: build first (README, Quick start)" >&2
  exit 2
fi
export OMP_WAIT_POLICY=passive
CASE=cases/ysz-2d-45deg.toml

study() {  # NAME ARGS...: a run that fails is in the report as failed
  local name="$1" case="$CASE"
  shift
  [ "${name:0:2}" != 3d ] || case=cases/ysz-3d-45deg.toml
  echo "== $name"
  local mode=(-j "$J" -t 1)
  [ "$RUN" = 1 ] || mode=(--report)
  "$BIN" study "$case" "$@" -o "$OUT/$name" "${mode[@]}" ||
    echo "accuracy_speed.sh: study $name: not every run finished (above)"
}

study 2d-ladder --set time.end=1e-5 --ladder numerics.spacing=3e-6,1.5e-6,0.75e-6,0.375e-6 --no-variations
study 3d-ladder --set time.end=1e-5 --ladder numerics.spacing=3e-6,2e-6,1.5e-6 --no-variations
study 2d-10us --set time.end=1e-5 --ladder numerics.spacing=3e-6,1.5e-6,0.75e-6
study 2d-solid --ladder numerics.spacing=3e-6,1.5e-6,0.75e-6 \
  --vary 'physics.freeze_quiescent=false&time.end=3e-4'

# Each run's splat at 10 us (2d-ladder, 2d-10us; 3d-ladder seen from above) or at its end (2d-solid),
# zoomed on the substrate.
end_us() { /usr/bin/python3 -c "import json,sys; print('%.3f' % (json.load(open(sys.argv[1]))['final_time'] * 1e6 - 1e-3))" "$1/run.json"; }
for study_dir in "$OUT/2d-ladder" "$OUT/3d-ladder" "$OUT/2d-10us" "$OUT/2d-solid"; do
  mkdir -p "$study_dir/images"
  for run in "$study_dir"/*/; do
    pvd=$(ls "$run"*.pvd 2>/dev/null | head -1 || true)
    png="$study_dir/images/$(basename "$run").png"
    [ -n "$pvd" ] && [ -f "$run/run.json" ] && [ ! -f "$png" ] || continue
    t=10
    [ "$(basename "$study_dir")" != 2d-solid ] || t=$(end_us "$run")
    if [ "$(basename "$study_dir")" = 3d-ladder ]; then
      pvpython scripts/plot_freezing_runs.py "$png" "$(basename "$run"):$run:$t" --plan --x=-360,360 --z=-240,240 >/dev/null
    else
      pvpython pvplugin/scripts/splat_zoom.py "$pvd" "$png" --times "$t" --x=-450,900 --z=-5,70 >/dev/null
    fi
  done
done

/usr/bin/python3 scripts/accuracy_speed_report.py docs "$OUT/2d-ladder" "$OUT/3d-ladder" "$OUT/2d-10us" "$OUT/2d-solid"
echo "accuracy_speed.sh: docs/accuracy-speed.md"
