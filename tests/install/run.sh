#!/bin/sh
# Install test: `make install` into a scratch prefix (and a DESTDIR stage),
# build two tiny consumers using only pkg-config, run them, then
# `make uninstall` and check nothing is left. Prints "install: N passed,
# N failed". Run from the top of the tree (make test does).
set -u
MAKE=${MAKE:-make}
CC=${CC:-cc}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM
passed=0
failed=0
ok() { echo "install: ok: $1"; passed=$((passed + 1)); }
ko() { echo "install: FAILED: $1"; failed=$((failed + 1)); }

prefix="$tmp/prefix"
if $MAKE --no-print-directory -s install PREFIX="$prefix" >"$tmp/log" 2>&1; then
    ok "make install PREFIX=$prefix"
else
    cat "$tmp/log"; ko "make install"
fi
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"

flags=$(pkg-config --cflags --libs aefin 2>&1) && ok "pkg-config aefin: $flags" || ko "pkg-config aefin: $flags"
# shellcheck disable=SC2086
if $CC -std=c99 -Wall -Werror tests/install/consumer.c $flags -o "$tmp/consumer" 2>"$tmp/log" &&
   "$tmp/consumer" "$tmp/out.csv" && grep -q '^2,0.39100' "$tmp/out.csv"; then
    ok "consumer of aefin builds and runs"
else
    cat "$tmp/log"; ko "consumer of aefin"
fi

# the runtime alone, double (aefin-rt) and float (aefin-rt-f32): the same
# consumer, which must report the real type of the package it was built with
for pr in aefin-rt:double aefin-rt-f32:float; do
    pc=${pr%%:*}; real=${pr#*:}
    flags=$(pkg-config --cflags --libs "$pc" 2>&1) && ok "pkg-config $pc: $flags" || ko "pkg-config $pc: $flags"
    # shellcheck disable=SC2086
    if $CC -std=c99 -Wall -Werror tests/install/consumer_rt.c $flags -o "$tmp/consumer_$pc" 2>"$tmp/log" &&
       "$tmp/consumer_$pc" > "$tmp/out_$pc" && grep -q "^consumer_rt: real $real," "$tmp/out_$pc"; then
        ok "consumer of $pc builds and runs: $(cat "$tmp/out_$pc")"
    else
        cat "$tmp/log" "$tmp/out_$pc" 2>/dev/null; ko "consumer of $pc"
    fi
done

if "$prefix/bin/aefin" --version | grep -q '^aefin [0-9]'; then
    ok "installed aefin --version"
else
    ko "installed aefin --version"
fi

$MAKE --no-print-directory -s uninstall PREFIX="$prefix" >"$tmp/log" 2>&1
left=$(find "$prefix" -type f | head -n 5)
if [ -z "$left" ]; then ok "make uninstall removes every file"; else echo "$left"; ko "make uninstall left files"; fi

# DESTDIR staging: files land under DESTDIR/PREFIX, .pc still says PREFIX.
stage="$tmp/stage"
$MAKE --no-print-directory -s install DESTDIR="$stage" PREFIX=/opt/aefin >"$tmp/log" 2>&1
if [ -f "$stage/opt/aefin/lib/libaefin_rt.a" ] && [ -f "$stage/opt/aefin/lib/libaefin_rt_f32.a" ] &&
   [ -f "$stage/opt/aefin/include/aefin/rt/df.h" ] &&
   grep -q '^prefix=/opt/aefin$' "$stage/opt/aefin/lib/pkgconfig/aefin.pc"; then
    ok "DESTDIR staging"
else
    cat "$tmp/log"; ko "DESTDIR staging"
fi

echo "install: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
