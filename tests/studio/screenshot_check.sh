#!/bin/sh
# The studio's --screenshot as a user runs it: XVFB_RUN STUDIO OUT.png. Prints "written" when
# the binary exited 0 and wrote a PNG that is not empty.
set -u
xvfb_run=$1 studio=$2 out=$3
rm -f "$out"
"$xvfb_run" -a -s "-screen 0 1600x1000x24" "$studio" --screenshot "$out" --at 1.5
status=$?
[ "$status" -eq 0 ] || { echo "exit status $status"; exit 1; }
head -c 8 "$out" | od -An -c | grep -q "P   N   G" || { echo "$out is not a PNG"; exit 1; }
echo written
