#!/usr/bin/env bash
# Reproduces the seed study (issue 12): runs every sweep the report needs, renders the splats, and
# writes docs/reproduction.md with its figures in docs/images/reproduction/.
#
#   bash scripts/reproduce.sh [-j RUNS] [--out DIR] [--report-only] [--no-3d]
#
# Every number in the report comes from these runs. The sweeps are resumable: run the script again
# after an interruption and finished runs are kept, interrupted ones continue from their checkpoints.
# On the 2-core reference machine the whole set takes about 2 hours (docs/reproduction.md lists the
# wall time of every run). Needs the Release build (scripts/setup.sh, then cmake --build build).
#
#   physical-2d          the project's model (cases/ysz-2d-45deg.toml) at the angles of Table 2, dx = 1.5 um
#   physical-2d-dx3      the same at dx = 3 um: the splash verdict at a second resolution (item 5)
#   as-published-2d      the study's model (cases/study/ysz-2d-as-published.toml), fixed 1 ns step
#   as-published-2d-dx3  the same at dx = 3 um
#   speeds-2d            the project's model, normal impact at 20-100 m/s to 20 us, past the largest spread
#                        (Fig. 11; 80 m/s is physical-2d's 0 deg)
#   physical-3d          cases/ysz-3d-45deg.toml to 6 us (Fig. 10 in 3D, the aspect ratio so far)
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

sweep() {
  local name="$1"
  shift
  echo "== $name"
  "$BIN" sweep "$@" -o "$OUT/$name" -j "$J" -t 1
}

# The splats in the style of the study's Figs. 2-8: each run at 1 and 10 us and at its end.
render_run() {  # RUN_DIR DEST [render options]
  local run="$1" dest="$2" pvd
  shift 2
  pvd=$(ls "$run"/*.pvd 2>/dev/null | head -1)
  [ -n "$pvd" ] && [ ! -f "$dest/render.json" ] || return 0
  "$BIN" render "$pvd" -o "$dest" --every 1000000 --no-movie "$@" >/dev/null
}
render() {
  local name="$1" run
  for run in "$OUT/$name"/*/; do
    render_run "$run" "$OUT/images/$name/$(basename "$run")" --montage-times 1,10,1e9 --size 1280x360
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
      -o "$OUT/physical-3d" -j 1 -t 2
  fi
  render physical-2d
  render as-published-2d
  # Fig. 5: the temperature at 45 deg; Fig. 6: the 3D splat
  render_run "$OUT/physical-2d/impact_angle=45" "$OUT/images/physical-2d-temperature" --color temperature \
    --montage-times 1,10,1e9 --size 1280x360
  if [ "$THREE_D" = 1 ]; then
    render_run "$OUT/physical-3d/impact_angle=45" "$OUT/images/physical-3d" --montage-times 1,3,1e9 --size 960x540
  fi
fi

/usr/bin/python3 scripts/reproduction_report.py "$OUT" docs
