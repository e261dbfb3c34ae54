#!/usr/bin/env bash
# Fails when a library includes a header of a library above it (README "Layout"):
#   core <- actuate <- sim,  core <- eval,  core + actuate <- ros
# Within core, data/ must not include classify/ (number text lives in util/).
# Every quoted "sign_hand/..." include of a library's sources and headers is checked, and must
# name a header that exists in the include root it belongs to.
# Usage: scripts/check_includes.sh [--xml results.xml]   (the XML is JUnit, for catkin)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
xml=""
if [ "${1:-}" = "--xml" ]; then xml="$2"; fi

# The library a header belongs to, from its path under sign_hand/.
library_of() {
  case "$1" in
    actuate/*) echo actuate ;;
    sim/*) echo sim ;;
    eval/*) echo eval ;;
    ros/*) echo ros ;;
    [A-Z]*) echo msgs ;;  # generated message headers (sign_hand/HandFrame.h)
    *) echo core ;;
  esac
}
# What each library may include.
allowed() {
  case "$1" in
    core) echo "core" ;;
    actuate) echo "core actuate" ;;
    sim) echo "core actuate sim" ;;
    eval) echo "core eval" ;;
    ros) echo "core actuate ros msgs" ;;
  esac
}

violations=()
checked=0
for lib in core actuate sim eval ros; do
  while IFS= read -r file; do
    while IFS=: read -r line header; do
      checked=$((checked + 1))
      target=$(library_of "$header")
      if [ "$target" = msgs ]; then root=""; else root="$target/include/sign_hand/$header"; fi
      if [ -n "$root" ] && [ ! -f "$root" ]; then
        violations+=("$file:$line: includes sign_hand/$header, which is not in $target/include/")
      fi
      case " $(allowed "$lib") " in
        *" $target "*) ;;
        *) violations+=("$file:$line: $lib includes sign_hand/$header of $target, a library above it") ;;
      esac
      if [ "$lib" = core ] && [[ "$file" == core/*/data/* ]] && [[ "$header" == classify/* ]]; then
        violations+=("$file:$line: data/ includes sign_hand/$header (classify/ is above data/)")
      fi
    done < <(grep -n '^#include "sign_hand/' "$file" | sed -E 's/^([0-9]+):#include "sign_hand\/([^"]+)".*/\1:\2/')
  done < <(find "$lib/" -name '*.h' -o -name '*.cpp' | sort)
done

# The build runs this from the catkin workspace's symlink farm (.ws/src/sign_hand/core -> ...):
# "$lib/" makes find descend a symlinked folder; finding nothing to check is itself a failure.
if [ "$checked" -eq 0 ]; then violations+=("no sign_hand/ includes found under core actuate sim eval ros (run from $(pwd))"); fi
for v in ${violations[@]+"${violations[@]}"}; do echo "$v" >&2; done
echo "check_includes: $checked includes checked, ${#violations[@]} violations"
if [ -n "$xml" ]; then
  mkdir -p "$(dirname "$xml")"
  {
    echo '<?xml version="1.0" encoding="UTF-8"?>'
    echo "<testsuite name=\"check_includes\" tests=\"1\" failures=\"$([ ${#violations[@]} -eq 0 ] && echo 0 || echo 1)\" errors=\"0\">"
    echo '  <testcase classname="include_layers" name="no_upward_includes">'
    if [ ${#violations[@]} -ne 0 ]; then
      echo "    <failure message=\"${#violations[@]} upward includes\"><![CDATA["
      printf '%s\n' "${violations[@]}"
      echo "]]></failure>"
    fi
    echo '  </testcase>'
    echo '</testsuite>'
  } > "$xml"
fi
[ ${#violations[@]} -eq 0 ]
