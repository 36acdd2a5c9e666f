#!/usr/bin/env bash
# ./workbench list names every program the build makes, in the lecture's order: the course map's
# programs in its order, each chapter N followed at once by its exercise exNN (the lecture sets
# 演習N at the end of chapter N), and each exNN_solution on its exercise's line.
# Usage: check_list.sh WORKBENCH COURSE_MAP PROGRAM...   (PROGRAM: every program target built)
set -euo pipefail
workbench="$1" course_map="$2"
shift 2
listing="$("$workbench" list)"
fail() { echo "check_list: $*" >&2; echo "--- ./workbench list:" >&2; echo "$listing" >&2; exit 1; }

# The first column, in order, and what the lecture's order says it must be.
got="$(awk '{print $1}' <<< "$listing" | tr '\n' ' ')"
want=""
while IFS=$'\t' read -r name _; do
  want+="$name "
  ex="ex${name:2:2}"
  if [[ "$name" =~ ^ch[0-9][0-9]_ ]] && [[ " $* " == *" $ex "* ]]; then want+="$ex "; fi
done < "$course_map"
[ "$got" = "$want" ] || fail "order: got '$got', want '$want'"

# Every program of the build is on the list (a solution on its exercise's line).
for program in "$@"; do
  case "$program" in
    ex[0-9][0-9]_solution)
      grep -qE "^  ${program%_solution} .*${program}: the reference" <<< "$listing" || fail "$program is not listed" ;;
    *)
      grep -qE "^ *${program} " <<< "$listing" || fail "$program is not listed" ;;
  esac
done
echo "check_list: $# programs listed in the lecture's order"
