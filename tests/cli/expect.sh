#!/usr/bin/env bash
# expect.sh EXIT_KIND REGEX -- CMD...: runs CMD; EXIT_KIND is "ok" (exit 0),
# "fail" (non-zero exit, and no crash: exit < 128) or "fail=N" (exit N
# exactly); the combined output must match REGEX (grep -E, per line).
set -u
kind=$1; regex=$2; shift 3
out=$("$@" 2>&1); rc=$?
echo "$out"
case $kind in
  ok) [ $rc -eq 0 ] || { echo "expected exit 0, got $rc"; exit 1; } ;;
  fail) { [ $rc -ne 0 ] && [ $rc -lt 128 ]; } || { echo "expected a clean failure, got $rc"; exit 1; } ;;
  fail=*) [ $rc -eq "${kind#fail=}" ] || { echo "expected exit ${kind#fail=}, got $rc"; exit 1; } ;;
  *) echo "expect.sh: unknown exit kind '$kind'"; exit 1 ;;
esac
echo "$out" | grep -Eq -- "$regex" || { echo "output does not match: $regex"; exit 1; }
