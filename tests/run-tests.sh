#!/bin/sh
# Run test programs and sum their results.
#
#   tests/run-tests.sh PROGRAM...
#
# Each PROGRAM is a cmocka test program or a script. A program with a file
# PROGRAM.args beside it gets that file's lines as arguments (one argument
# per whitespace-separated word). Counts come from cmocka's summary lines
# ("[  PASSED  ] N test(s).", "[  FAILED  ] N test(s)") or from a plain
# "N passed, N failed" line; a program that exits non-zero without a summary
# counts as one failure. Ends with "tests: N passed, N failed" and exits
# non-zero when anything failed.
set -u
passed=0
failed=0
log=$(mktemp)
trap 'rm -f "$log"' EXIT INT TERM
for prog in "$@"; do
    name=$(basename "$prog")
    args=""
    if [ -f "$prog.args" ]; then
        args=$(cat "$prog.args")
    fi
    echo "== $name"
    # shellcheck disable=SC2086
    "$prog" $args >"$log" 2>&1
    rc=$?
    cat "$log"
    p=$(sed -n 's/^\[  PASSED  \] \([0-9][0-9]*\) test(s)\..*/\1/p' "$log" | awk '{s+=$1} END {print s+0}')
    f=$(sed -n 's/^\[  FAILED  \] \([0-9][0-9]*\) test(s).*/\1/p' "$log" | awk '{s+=$1} END {print s+0}')
    if [ "$p" -eq 0 ] && [ "$f" -eq 0 ]; then
        p=$(sed -n 's/^[a-z-]*:* *\([0-9][0-9]*\) passed, \([0-9][0-9]*\) failed.*/\1/p' "$log" | tail -n 1)
        f=$(sed -n 's/^[a-z-]*:* *\([0-9][0-9]*\) passed, \([0-9][0-9]*\) failed.*/\2/p' "$log" | tail -n 1)
        p=${p:-0}
        f=${f:-0}
    fi
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
        echo "$name: exited with status $rc and reported no failed test: counted as one failure"
        f=1
    fi
    if [ "$p" -eq 0 ] && [ "$f" -eq 0 ]; then
        echo "$name: ran no test: counted as one failure"
        f=1
    fi
    passed=$((passed + p))
    failed=$((failed + f))
done
echo "tests: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
