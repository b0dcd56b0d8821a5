#!/bin/sh
# Checks the layers: every #include "core/..." in a core module names a module that module's
# CMake target links (core/CMakeLists.txt), render/ includes no app/ header, and core/ includes
# no Qt or OpenGL header; app/project (the project file, QtCore only) uses core, never render/,
# app/studio, app/cli or a Qt GUI module.
#
#   layering_check.sh SOURCE_DIR
#
# Prints each offending include as FILE:LINE and exits 1; exits 2 when no source is found, so a
# broken check never passes.
set -u
src=${1:?usage: layering_check.sh SOURCE_DIR}
cd "$src" || exit 2

# module: the modules it may include (itself first). Keep in step with core/CMakeLists.txt.
allowed() {
  case "$1" in
    util) echo "util" ;;
    mdp) echo "mdp util" ;;
    solve) echo "solve mdp util" ;;
    learn) echo "learn solve mdp util" ;;
    motion/base) echo "motion/base util" ;;
    motion/io) echo "motion/io motion/base util" ;;
    motion/graph) echo "motion/graph motion/io motion/base util" ;;
    motion/playback) echo "motion/playback motion/base util" ;;
    motion/generator) echo "motion/generator motion/io motion/base util" ;;
    scenario) echo "scenario motion/graph motion/playback motion/io motion/base solve mdp util" ;;
    export) echo "export scenario motion/graph motion/playback motion/io motion/base solve mdp util" ;;
    *) echo "" ;;
  esac
}

module_of() {  # core/motion/io/x.cpp -> motion/io; core/solve/x.h -> solve
  case "$1" in
    core/motion/*) echo "$1" | cut -d/ -f2-3 ;;
    *) echo "$1" | cut -d/ -f2 ;;
  esac
}

files=$(find core render app/project -type f \( -name '*.h' -o -name '*.cpp' \) 2>/dev/null | sort)
[ -n "$files" ] || { echo "layering check: no sources under $src/core"; exit 2; }
bad=0
count=0
for f in $files; do
  count=$((count + 1))
  case "$f" in
    core/*)
      m=$(module_of "$f")
      ok=$(allowed "$m")
      if [ -z "$ok" ]; then
        echo "$f: module '$m' is not in layering_check.sh's table"
        bad=1
        continue
      fi
      grep -n '^#include <\(Q[A-Za-z]*\|GL/\|SDL\)' "$f" | while IFS= read -r line; do
        echo "$f:${line%%:*}: core/ includes Qt, OpenGL or SDL: ${line#*:}"
      done | grep . && bad=1
      grep -n '^#include "' "$f" | while IFS= read -r line; do
        inc=$(echo "$line" | sed 's/^[0-9]*:#include "\([^"]*\)".*/\1/')
        case "$inc" in
          core/*) ;;
          *) echo "$f:${line%%:*}: core/ includes '$inc' from outside core/"; continue ;;
        esac
        im=$(module_of "$inc")
        hit=0
        for a in $ok; do [ "$a" = "$im" ] && hit=1; done
        [ $hit -eq 1 ] || echo "$f:${line%%:*}: module '$m' includes '$inc' of module '$im'"
      done | grep . && bad=1
      ;;
    render/*)
      grep -n '^#include "app/' "$f" | sed "s|^|$f:|" | grep . && bad=1
      ;;
    app/project/*)
      grep -n '^#include "\(render\|app/studio\|app/cli\)/' "$f" | sed "s|^|$f:|" | grep . && bad=1
      grep -n '^#include <\(QtGui\|QtWidgets\|QtOpenGL\|QGui\|QWidget\|QApplication\|QImage\|QPainter\|QColor\|QOpenGL\)' "$f" |
        sed "s|^\([0-9]*\):|$f:\1: app/project is QtCore only: |" | grep . && bad=1
      ;;
  esac
done
if [ $bad -ne 0 ]; then
  echo "layering check: includes that climb a layer (see core/CMakeLists.txt)"
  exit 1
fi
echo "layering check: $count files keep their layers"
