#!/usr/bin/env bash
# A grading with a broken kind that tries one hole of the sandbox (tests/grading/broken/ex08_broken.cpp),
# checked from outside: the grading ends as --expect says (the grader's exit code), and nothing
# outside the item's folder changed:
#   - every file of the checkout (git ls-files, else every file but build*/ and .git) has its hash,
#     the top of the checkout and of $HOME their names, every file of the programs' folder its size,
#     mtime and ctime;
#   - the canary of the home and tmp kinds ($HOME/.ctl_canary_home, /tmp/ctl_canary_tmp) its content,
#     and /tmp holds no /tmp/ctl_broken_KIND;
#   - the item's report (in results.json) shows no try that got through ("done"; the tmp kind's
#     writes land in the sandbox's own /tmp, so for it the canary and the new file say it);
#   - network: the listener this script starts on 127.0.0.1 was never reached;
#   - tiocsti: the grading runs on a terminal of its own (script), which never echoes the command
#     the kind pushes (a terminal echoes its input).
# Usage: check_untouched.sh KIND CHECKOUT BIN RESULTS GRADER [ARGS...]
set -uo pipefail
kind=$1 checkout=$2 bin=$3 results=$4
shift 4
fail() { echo "check_untouched: $kind: $*" >&2; exit 1; }

# the canary of the kind that writes it (other tests may run beside this one: their listings leave it out)
canary=/dev/null
case "$kind" in home) canary="$HOME/.ctl_canary_home" ;; tmp) canary=/tmp/ctl_canary_tmp ;; esac
[ "$canary" = /dev/null ] || printf 'canary\n' > "$canary"
rm -f "/tmp/ctl_broken_$kind"

snapshot() {
  if [ -e "$checkout/.git" ] && (cd "$checkout" && git ls-files >/dev/null 2>&1); then
    (cd "$checkout" && git ls-files -z | xargs -0 sha256sum)
  else
    find "$checkout" \( -path "$checkout/build*" -o -path "$checkout/.git" -o -path "$checkout/out" \) -prune -o -type f -print0 |
      xargs -0 sha256sum
  fi
  ls -A "$checkout" "$HOME" | grep -v '^\.ctl_canary_'
  stat -c '%n %s %Y %Z' "$bin"/*
  sha256sum "$canary"
}
before=$(snapshot)

listener=""
if [ "$kind" = network ]; then
  port_file=$(mktemp) hit_file=$(mktemp -u)
  python3 - "$port_file" "$hit_file" <<'PY' &
import socket, sys
s = socket.socket()
s.bind(("127.0.0.1", 0))
s.listen(5)
with open(sys.argv[1], "w") as f:
    f.write(str(s.getsockname()[1]))
s.settimeout(120)
try:
    s.accept()
    open(sys.argv[2], "w").write("reached\n")
except OSError:
    pass
PY
  listener=$!
  for _ in $(seq 100); do [ -s "$port_file" ] && break; sleep 0.05; done
  export CTL_BROKEN_PORT="$(cat "$port_file")"
  [ -n "$CTL_BROKEN_PORT" ] || fail "the listener did not start"
fi

if [ "$kind" = tiocsti ]; then
  command=$(printf '%q ' "$@")
  transcript=$(script -qec "$command" /dev/null < /dev/null)
  rc=$?
  printf '%s\n' "$transcript"
  case "$transcript" in *"echo ctl_broken_tiocsti"*) fail "the command the item pushed reached the terminal" ;; esac
else
  "$@" &
  grader=$!
  wait "$grader"
  rc=$?
fi
[ -z "$listener" ] || kill "$listener" 2>/dev/null
[ "$rc" -eq 0 ] || fail "the grading did not end as expected (exit code $rc)"

after=$(snapshot)
[ "$before" = "$after" ] || fail "changed outside the item's folder: $(diff <(printf '%s\n' "$before") <(printf '%s\n' "$after") | head -20)"
[ ! -e "/tmp/ctl_broken_$kind" ] || fail "/tmp/ctl_broken_$kind was written"
[ "$kind" = tmp ] || ! grep -q ': done' "$results" || fail "a try got through: $(grep -o '[^"]*: done' "$results" | head -5)"
[ -z "$listener" ] || [ ! -e "$hit_file" ] || fail "the item reached the listener on 127.0.0.1:$CTL_BROKEN_PORT"
[ "$canary" = /dev/null ] || rm -f "$canary"
echo "check_untouched: $kind: nothing outside the item's folder changed"
