#!/bin/sh
# Generate the inputs and run the Gerris VOF cases, serially and niced (shared machine).
#   ./run.sh                 -> level 8, both cases
#   ./run.sh 9               -> level 9, both cases
#   ./run.sh 9 caseA 6.6667  -> level 9, case A only, to t = 6.6667 d/U0 (5 us)
#   ./run.sh 10 caseAh 6.6667 -> case A at level 10 on its right half (symmetry plane at x = 0)
# Each run goes to run_<case>_L<level>/ (ignored by git); the wall time is written to
# run_<case>_L<level>/walltime.txt and the Gerris log to run_<case>_L<level>/log.
set -e
HERE=$(cd "$(dirname "$0")" && pwd)
LEVEL=${1:-8}
CASES=${2:-"caseA caseB"}
TEND=${3:-13.33334}   # 10 us in units of d/U0 = 0.75 us (a hair beyond, so the 10 us dump fires)
cd "$HERE"
for C in $CASES; do
  N=${C}_L${LEVEL}
  case $C in
    caseA) ./make_gfs.sh $N $LEVEL 8 0 -1 $TEND 4 > $N.gfs ;;                      # normal impact
    caseB) ./make_gfs.sh $N $LEVEL 6 0.70710678 -0.70710678 $TEND 5 > $N.gfs ;;    # 45 deg
    caseAh) ./make_gfs.sh $N $LEVEL 0 0 -1 $TEND 2 half > $N.gfs ;;               # normal, right half
    *) echo "unknown case $C" >&2; exit 1 ;;
  esac
  rm -rf run_$N && mkdir run_$N && cp $N.gfs run_$N/
  ( cd run_$N
    t0=$(date +%s)
    nice -n 5 gerris2D $N.gfs > log 2>&1
    t1=$(date +%s)
    echo "$N wall_s $((t1-t0)) ($(gerris2D -V 2>&1 | head -1))" | tee walltime.txt )
done
