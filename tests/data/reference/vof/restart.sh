#!/bin/sh
# Continue a finished Gerris run from one of its snapshots to a later end time, in the same run folder
# (the text dumps go on where they stopped):
#   ./restart.sh caseA_L9 5us 13.33334   -> run_caseA_L9/ from snap-5us.gfs to t = 13.33334 d/U0 (10 us)
# The snapshot keeps the fields bit for bit; only its end time is changed. The log goes to
# run_<name>/log-from-<snap>, the wall time to run_<name>/walltime-from-<snap>.txt.
set -e
HERE=$(cd "$(dirname "$0")" && pwd)
N=$1; SNAP=$2; TEND=$3
cd "$HERE/run_$N"
[ -f snap-$SNAP.gfs ] || { echo "no run_$N/snap-$SNAP.gfs" >&2; exit 1; }
sed "s/^\(  GfsTime { i = [0-9]* t = [0-9.e+-]* end = \)[0-9.e+-]* }/\1$TEND }/" snap-$SNAP.gfs > restart-$SNAP.gfs
grep -a -q "end = $TEND }" restart-$SNAP.gfs || { echo "could not set the end time in snap-$SNAP.gfs" >&2; exit 1; }
t0=$(date +%s)
nice -n 5 gerris2D restart-$SNAP.gfs > log-from-$SNAP 2>&1
t1=$(date +%s)
echo "$N from $SNAP wall_s $((t1-t0)) ($(gerris2D -V 2>&1 | head -1))" | tee walltime-from-$SNAP.txt
