#!/bin/sh
# Runs a command and succeeds only when it exits with the given code (ctest's WILL_FAIL
# accepts any failure; a golden test that must fail must fail with exit 3, not 2).
# usage: expect_exit.sh CODE COMMAND [ARGS...]
code=$1
shift
"$@"
rc=$?
if [ "$rc" -ne "$code" ]; then
  echo "expect_exit.sh: expected exit $code, got $rc from: $*" >&2
  exit 1
fi
exit 0
