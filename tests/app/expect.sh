#!/usr/bin/env bash
# expect.sh RC REGEX [--lines N] -- CMD ARGS...
# Runs CMD; passes when its exit code is RC and its combined stdout+stderr matches the extended REGEX.
# With --lines N, the output must also be at most N lines (user errors are one line).
set -u
want_rc=$1; regex=$2; shift 2
max_lines=""
if [ "${1:-}" = "--lines" ]; then max_lines=$2; shift 2; fi
[ "${1:-}" = "--" ] && shift
out=$("$@" 2>&1); rc=$?
printf '%s\n' "$out"
if [ "$rc" != "$want_rc" ]; then echo "FAIL: exit code $rc, expected $want_rc" >&2; exit 1; fi
if ! printf '%s\n' "$out" | grep -Eq -- "$regex"; then echo "FAIL: output does not match /$regex/" >&2; exit 1; fi
if [ -n "$max_lines" ]; then
  n=$(printf '%s\n' "$out" | grep -c '')
  if [ "$n" -gt "$max_lines" ]; then echo "FAIL: $n lines of output, expected at most $max_lines" >&2; exit 1; fi
fi
exit 0
