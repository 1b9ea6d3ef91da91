#!/bin/sh
# `splatsph render` hands its arguments to the launcher and returns its exit code:
#   check_cli_render.sh SPLATSPH RUN.pvd OUTDIR
set -u
splatsph=$1 run=$2 out=$3
rm -rf "$out"
"$splatsph" render "$run" -o "$out/good" --views top --size 200x160 --no-movie || { echo "FAIL render exit $?"; exit 1; }
n=$(ls "$out/good/top-phase" | wc -l)
[ "$n" -ge 2 ] || { echo "FAIL expected one PNG per frame, got $n"; exit 1; }
[ -s "$out/good/render.json" ] || { echo "FAIL no render.json"; exit 1; }
"$splatsph" render "$run" -o "$out/bad" --views nowhere 2>"$out/bad.err"
rc=$?
[ "$rc" -eq 2 ] || { echo "FAIL bad --views: exit $rc, expected 2"; exit 1; }
grep -q "unknown view 'nowhere'" "$out/bad.err" || { echo "FAIL message does not name the view"; cat "$out/bad.err"; exit 1; }
# The movie by default (scripts/setup.sh installs ffmpeg): an MP4 beside the PNGs, which stay.
"$splatsph" render "$run" -o "$out/movie" --views top --size 200x160 || { echo "FAIL render (movie) exit $?"; exit 1; }
if command -v ffmpeg >/dev/null; then
  [ -s "$out/movie/top-phase.mp4" ] || { echo "FAIL no movie $out/movie/top-phase.mp4"; exit 1; }
  head -c 12 "$out/movie/top-phase.mp4" | grep -q ftyp || { echo "FAIL top-phase.mp4 is not an MP4"; exit 1; }
  [ "$(ls "$out/movie/top-phase" | wc -l)" -eq "$n" ] || { echo "FAIL the PNGs are not kept beside the movie"; exit 1; }
  movie="a movie"
else
  movie="no ffmpeg, no movie"
fi
echo "ok   splatsph render: $n frames, $movie, bad view exit 2"
