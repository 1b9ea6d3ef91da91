#!/usr/bin/env bash
# Reproduces the seed study (issue 12): runs every sweep the report needs, renders the splats, and
# writes docs/reproduction.md with its figures in docs/images/reproduction/.
#
#   bash scripts/reproduce.sh [-j RUNS] [--out DIR] [--report-only] [--no-3d]
#
# Every number in the report comes from these runs. The sweeps are resumable: run the script again
# after an interruption and finished runs are kept, interrupted ones continue from their checkpoints.
# On the 2-core reference machine the 45 runs take 3.4 CPU-hours, about 2 hours two at a time
# (docs/reproduction.md lists the wall time of every run). Needs the Release build (scripts/setup.sh, then cmake --build build).
#
#   physical-2d          the project's model (cases/ysz-2d-45deg.toml) at the angles of Table 2, dx = 1.5 um
#   physical-2d-dx3      the same at dx = 3 um: the splash verdict at a second resolution (item 5)
#   as-published-2d      the study's model (cases/study/ysz-2d-as-published.toml), fixed 1 ns step
#   as-published-2d-dx3  the same at dx = 3 um
#   speeds-2d            the project's model, normal impact at 20-100 m/s to 20 us, past the largest spread
#                        (Fig. 11; 80 m/s is physical-2d's 0 deg)
#   physical-3d          cases/ysz-3d-45deg.toml at the study's dx = 3 um to 6 us (Fig. 10 in 3D, the aspect ratio so far)
set -euo pipefail
cd "$(dirname "$0")/.."

OUT=out/reproduction
J=2
RUN=1
THREE_D=1
while [ $# -gt 0 ]; do
  case "$1" in
    -j) J="$2"; shift 2 ;;
    --out) OUT="$2"; shift 2 ;;
    --report-only) RUN=0; shift ;;
    --no-3d) THREE_D=0; shift ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "reproduce.sh: unknown argument '$1' (allowed: -j RUNS, --out DIR, --report-only, --no-3d)" >&2; exit 2 ;;
  esac
done

BIN=build/bin/splatsph
if [ ! -x "$BIN" ]; then
  echo "reproduce.sh: $BIN is missing: build first (README, Quick start)" >&2
  exit 2
fi
ANGLES=0,10,15,30,40,45,60,75
export OMP_WAIT_POLICY=passive

sweep() {  # a run that fails or is stopped leaves its frames; the report says how far it got
  local name="$1"
  shift
  echo "== $name"
  "$BIN" sweep "$@" -o "$OUT/$name" -j "$J" -t 1 || echo "reproduce.sh: sweep $name: not every run finished (above)"
}

# A run stopped before its end (Ctrl-C, a wall-time limit) has frames but no metrics: measure what it has.
measure_unfinished() {
  local run pvd
  for run in "$OUT"/*/*/; do
    pvd=$(ls "$run"*.pvd 2>/dev/null | head -1 || true)
    [ -n "$pvd" ] && [ ! -f "$run/metrics_summary.json" ] || continue
    echo "== measuring $(basename "$(dirname "$run")")/$(basename "$run") as far as it ran"
    "$BIN" metrics "$pvd" -o "$run/metrics.csv" --json "$run/metrics_summary.json" >/dev/null || true
  done
}

# The splats in the style of the study's Figs. 2-8: each 2D run at 1 and 10 us and at its end, zoomed on
# the substrate (pvplugin/scripts/splat_zoom.py; the renderer frames the whole 2.4 mm box, where a splat
# is a line), and the 3D run with the renderer.
end_us() { /usr/bin/python3 -c "import json,sys; print('%.3f' % (json.load(open(sys.argv[1]))['final_time'] * 1e6 - 1e-3))" "$1/run.json"; }
zoom() {  # SWEEP: one PNG per run in $OUT/images/SWEEP/
  local name="$1" run
  mkdir -p "$OUT/images/$name"
  for run in "$OUT/$name"/*/; do
    local png="$OUT/images/$name/$(basename "$run").png" pvd
    pvd=$(ls "$run"*.pvd 2>/dev/null | head -1 || true)
    [ -n "$pvd" ] && [ -f "$run/run.json" ] && [ ! -f "$png" ] || continue
    pvpython pvplugin/scripts/splat_zoom.py "$pvd" "$png" --times "1,10,$(end_us "$run")" --x=-450,900 --z=-5,70 \
      >/dev/null
  done
}

if [ "$RUN" = 1 ]; then
  sweep physical-2d cases/ysz-2d-45deg.toml --grid droplet.impact_angle=$ANGLES
  sweep as-published-2d cases/study/ysz-2d-as-published.toml --grid droplet.impact_angle=$ANGLES
  sweep physical-2d-dx3 cases/ysz-2d-45deg.toml --grid droplet.impact_angle=$ANGLES --set numerics.spacing=3e-6
  sweep as-published-2d-dx3 cases/study/ysz-2d-as-published.toml --grid droplet.impact_angle=$ANGLES \
    --set numerics.spacing=3e-6
  sweep speeds-2d cases/ysz-2d-45deg.toml --set droplet.impact_angle=0 --set time.end=2e-5 \
    --grid droplet.speed=20,40,60,100
  if [ "$THREE_D" = 1 ]; then
    echo "== physical-3d"  # one run on both cores
    "$BIN" sweep cases/ysz-3d-45deg.toml --grid droplet.impact_angle=45 --set time.end=6e-6 \
      --set quality=draft -o "$OUT/physical-3d" -j 1 -t 2  # the study's dx = 3 um (the case: 2 um)
  fi
  zoom physical-2d
  zoom as-published-2d
  if [ "$THREE_D" = 1 ] && [ ! -f "$OUT/images/physical-3d/render.json" ]; then  # Fig. 6
    run3="$OUT/physical-3d/impact_angle=45"
    "$BIN" render "$run3"/*.pvd -o "$OUT/images/physical-3d" --every 1000000 --no-movie --size 960x540 \
      --montage-times "1,3,$(end_us "$run3")" >/dev/null
  fi
fi

measure_unfinished
/usr/bin/python3 scripts/reproduction_report.py "$OUT" docs
