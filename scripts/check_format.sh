#!/usr/bin/env bash
# Fails when a C/C++ source differs from what clang-format makes of it (.clang-format: Google,
# 100 columns; README "Style"). Fix with: clang-format -i <file>.
# Sources: every *.cpp/*.h/*.hpp/*.c under the package's folders (the catkin workspace sees
# them through its symlink farm; .ws/ and build output are not searched).
# Usage: scripts/check_format.sh [--xml results.xml]   (the XML is JUnit, for catkin)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
xml=""
if [ "${1:-}" = "--xml" ]; then xml="$2"; fi
formatter=$(command -v clang-format || command -v clang-format-14 || true)

bad=()
checked=0
skipped=""
# Formatting differs between clang-format releases; the tree is formatted with Debian 12's 14.
# Another release (Ubuntu 20.04 has 10) skips the check instead of failing on its own opinion.
version=$([ -n "$formatter" ] && "$formatter" --version | sed -nE 's/.*version ([0-9]+).*/\1/p' || true)
if [ -n "$formatter" ] && [ "$version" != 14 ]; then
  skipped="clang-format $version, not 14: not checked"
elif [ -z "$formatter" ]; then
  bad+=("clang-format is not installed (Debian: clang-format)")
else
  while IFS= read -r file; do
    checked=$((checked + 1))
    if ! "$formatter" --dry-run -Werror "$file" > /dev/null 2>&1; then bad+=("$file"); fi
  done < <(find actuate/ classifier_node/ core/ enrol/ eval/ firmware/ hand_motor_node/ leap_motion_node/ \
             recorder_node/ ros/ sim/ test/ tools/ wrist_motor_node/ \
             \( -name '*.cpp' -o -name '*.h' -o -name '*.hpp' -o -name '*.c' \) 2> /dev/null | sort)
  [ "$checked" -eq 0 ] && bad+=("no sources found (run from $(pwd))")
fi
for f in ${bad[@]+"${bad[@]}"}; do echo "not formatted: $f (clang-format -i $f)" >&2; done
echo "check_format: $checked files checked, ${#bad[@]} not formatted${skipped:+ ($skipped)}"
if [ -n "$xml" ]; then
  mkdir -p "$(dirname "$xml")"
  {
    echo '<?xml version="1.0" encoding="UTF-8"?>'
    echo "<testsuite name=\"check_format\" tests=\"1\" failures=\"$([ ${#bad[@]} -eq 0 ] && echo 0 || echo 1)\" errors=\"0\">"
    echo '  <testcase classname="style" name="clang_format_clean">'
    [ -n "$skipped" ] && echo "    <skipped message=\"$skipped\"/>"
    if [ ${#bad[@]} -ne 0 ]; then
      echo "    <failure message=\"${#bad[@]} files not formatted\"><![CDATA["
      printf '%s\n' "${bad[@]}"
      echo "]]></failure>"
    fi
    echo '  </testcase>'
    echo '</testsuite>'
  } > "$xml"
fi
[ ${#bad[@]} -eq 0 ]
