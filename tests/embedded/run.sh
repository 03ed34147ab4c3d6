#!/bin/sh
# make test-embedded: run the runtime's cross-check image on Cortex-M7
# (qemu mps2-an500) and Cortex-M4F (mps2-an386) through semihosting,
# compare with the host build, and report sizes and worst-case stacks.
#
#   tests/embedded/run.sh BUILD_DIR
set -u
b=${1:-build}
out="$b/tests/embedded"
mkdir -p "$out"
passed=0
failed=0
count() { # NAME-of-summary-line file
    p=$(sed -n 's/^.*: \([0-9][0-9]*\) passed, \([0-9][0-9]*\) failed.*/\1/p' "$1" | tail -n 1)
    f=$(sed -n 's/^.*: \([0-9][0-9]*\) passed, \([0-9][0-9]*\) failed.*/\2/p' "$1" | tail -n 1)
    passed=$((passed + ${p:-0}))
    failed=$((failed + ${f:-1}))
}
"$out/image_host" > "$out/host.txt" || { echo "embedded: host image failed"; exit 1; }
grep '^#' "$out/host.txt" | sed 's/^# /host: /'
# target (make dir) : qemu board : tolerance. Doubles are IEEE on both
# (M7 in hardware, M4F in software) and the runtime's arithmetic is
# contraction-free C99; only libm's last bits may differ from the host's.
for spec in m7:mps2-an500:1e-12 m4f:mps2-an386:1e-12; do
    t=${spec%%:*}; rest=${spec#*:}; board=${rest%%:*}; tol=${rest#*:}
    elf="$b/arm/$t/image.elf"
    start=$(date +%s)
    timeout 600 qemu-system-arm -M "$board" -nographic -monitor none -serial none \
        -semihosting-config enable=on,target=native -kernel "$elf" > "$out/$t.txt" 2>&1
    rc=$?
    end=$(date +%s)
    echo "cortex-$t ($board): exit $rc after $((end - start)) s"
    grep '^#' "$out/$t.txt" | sed "s/^# /cortex-$t: /"
    if [ $rc -ne 0 ]; then
        tail -n 5 "$out/$t.txt"
        failed=$((failed + 1))
        continue
    fi
    "$out/compare" "$out/host.txt" "$out/$t.txt" "$tol" "cortex-$t" > "$out/$t.cmp"
    cat "$out/$t.cmp"
    count "$out/$t.cmp"
    arm-none-eabi-size "$elf" | tail -n 1 | awk -v t="$t" \
        '{ printf "cortex-%s image: text %d B, data %d B, bss %d B\n", t, $1, $2, $3 }'
    # measured stack (paint and scan, libm included) must stay under 2 KiB
    awk -v t="$t" '/^# stack / { n++; if ($(NF-4) + 0 > 2048) { bad++; print "cortex-" t ": over 2048 B: " $0 } }
        END { printf "cortex-%s measured stack: %d passed, %d failed\n", t, n - bad, bad + (n == 0) }' \
        "$out/$t.txt" > "$out/$t.mstack"
    cat "$out/$t.mstack"
    count "$out/$t.mstack"
    "$out/stack_usage" 2048 $(find "$b/arm/$t/obj" -name '*.ci' | sort) > "$out/$t.stack"
    sed "s/^/cortex-$t stack: /" "$out/$t.stack"
    count "$out/$t.stack"
done
echo "embedded: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
