#!/bin/sh
# make test-embedded: run the runtime's cross-check image on Cortex-M7
# (qemu mps2-an500) and Cortex-M4F (mps2-an386) through semihosting,
# compare with the host build, and report sizes and worst-case stacks; then
# the steps image (image_steps.c) under -icount: instructions per
# integrator step of the fin's two tables in their limit cycles, its
# trajectory compared with the host build too; a summary table at the end.
#
#   tests/embedded/run.sh [--bench] BUILD_DIR
# --bench (make bench-embedded): the steps image alone, its figures for
# both targets side by side.
set -u
bench=0
if [ "${1:-}" = "--bench" ]; then
    bench=1
    shift
fi
b=${1:-build}
out="$b/tests/embedded"
mkdir -p "$out"
t_begin=$(date +%s)
shift_=4 # -icount shift: an instruction is 2^4 ns of virtual time (image_steps.c)
passed=0
failed=0
count() { # NAME-of-summary-line file
    p=$(sed -n 's/^.*: \([0-9][0-9]*\) passed, \([0-9][0-9]*\) failed.*/\1/p' "$1" | tail -n 1)
    f=$(sed -n 's/^.*: \([0-9][0-9]*\) passed, \([0-9][0-9]*\) failed.*/\2/p' "$1" | tail -n 1)
    passed=$((passed + ${p:-0}))
    failed=$((failed + ${f:-1}))
}
qemu() { # BOARD ELF OUT [qemu options...]
    q_board=$1; q_elf=$2; q_out=$3
    shift 3
    timeout 600 qemu-system-arm -M "$q_board" "$@" -nographic -monitor none -serial none \
        -semihosting-config enable=on,target=native -kernel "$q_elf" > "$q_out" 2>&1
}
# the steps image on target T (board BOARD, tolerance TOL): run, show its
# '#' lines, compare with the host's; its summary lines into $out/steps_T.sum
steps() { # T BOARD TOL
    t=$1; board=$2; tol=$3
    start=$(date +%s)
    qemu "$board" "$b/arm/$t/image_steps.elf" "$out/steps_$t.txt" -icount shift=$shift_
    rc=$?
    end=$(date +%s)
    echo "cortex-$t steps ($board, -icount shift=$shift_): exit $rc after $((end - start)) s"
    grep '^#' "$out/steps_$t.txt" | grep -v '^# summary ' | sed "s/^# /cortex-$t: /"
    sed -n 's/^# summary //p' "$out/steps_$t.txt" > "$out/steps_$t.sum"
    if [ $rc -ne 0 ]; then
        tail -n 5 "$out/steps_$t.txt"
        echo "cortex-$t steps: 0 passed, 1 failed" > "$out/steps_$t.cmp"
    else
        "$out/compare" "$out/steps_host.txt" "$out/steps_$t.txt" "$tol" "cortex-$t steps" \
            > "$out/steps_$t.cmp"
    fi
    cat "$out/steps_$t.cmp"
    count "$out/steps_$t.cmp"
}
# target (make dir) : qemu board : tolerance. Doubles are IEEE on both
# (M7 in hardware, M4F in software) and the runtime's arithmetic is
# contraction-free C99; only libm's last bits may differ from the host's.
specs="m7:mps2-an500:1e-12 m4f:mps2-an386:1e-12"
"$out/steps_host" > "$out/steps_host.txt" || { echo "embedded: host steps image failed"; exit 1; }
if [ $bench -eq 0 ]; then
    "$out/image_host" > "$out/host.txt" || { echo "embedded: host image failed"; exit 1; }
    grep '^#' "$out/host.txt" | sed 's/^# /host: /'
fi
for spec in $specs; do
    t=${spec%%:*}; rest=${spec#*:}; board=${rest%%:*}; tol=${rest#*:}
    if [ $bench -eq 1 ]; then
        steps "$t" "$board" "$tol"
        continue
    fi
    elf="$b/arm/$t/image.elf"
    start=$(date +%s)
    qemu "$board" "$elf" "$out/$t.txt"
    rc=$?
    end=$(date +%s)
    echo "cortex-$t ($board): exit $rc after $((end - start)) s"
    grep '^#' "$out/$t.txt" | sed "s/^# /cortex-$t: /"
    if [ $rc -ne 0 ]; then
        tail -n 5 "$out/$t.txt"
        failed=$((failed + 1))
    else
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
    fi
    steps "$t" "$board" "$tol"
done

# The figures: instructions per aef_sim_step (summary line of image_steps:
# name nx steps switched median p99 max max/median median-free max-switch init)
steps_n=$(sed -n 's/^#define STEPS_MEASURED \([0-9]*\)u.*/\1/p' tests/embedded/steps_cases.h)
echo "instructions per aef_sim_step, $steps_n consecutive steps in each table's limit cycle" \
     "(qemu -icount shift=$shift_, CMSDK dual timer)"
if [ $bench -eq 0 ]; then
    printf '%-11s %-9s %3s %6s %7s %8s %8s %8s %8s %10s %10s %10s\n' target table nx steps \
        switch median p99 max max/med "median(-)" "max(sw)" init
    for spec in $specs; do
        t=${spec%%:*}
        awk -v t="cortex-$t" '{ printf "%-11s %-9s %3d %6d %7d %8d %8d %8d %8.2f %10d %10d %10d\n",
            t, $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11 }' "$out/steps_$t.sum"
    done
    echo "(switch: steps with a joint switch; median(-): median of the steps without one;" \
         "max(sw): maximum of those with one; init: aef_sim_init)"
else
    awk '
        { f = FILENAME ~ /steps_m7[.]sum$/ ? 1 : 2; nx[$1] = $2
          for (i = 3; i <= 11; i++) v[f, $1, i] = $i
          if (!($1 in seen)) { seen[$1] = 1; order[++n] = $1 } }
        END {
            split("steps measured|with a joint switch|median|p99|max|max/median|median without a switch|max with a switch|aef_sim_init", lab, "|")
            printf "%-28s %12s %12s %9s\n", "", "cortex-m7", "cortex-m4f", "m4f/m7"
            for (k = 1; k <= n; k++) {
                c = order[k]
                printf "%s (nx %d)\n", c, nx[c]
                for (i = 3; i <= 11; i++) {
                    a = v[1, c, i]; b = v[2, c, i]
                    if (i == 8) printf "  %-26s %12.2f %12.2f\n", lab[i - 2], a, b
                    else if (i <= 4) printf "  %-26s %12d %12d\n", lab[i - 2], a, b
                    else printf "  %-26s %12d %12d %9.1f\n", lab[i - 2], a, b, (a > 0 ? b / a : 0)
                }
            }
        }' "$out/steps_m7.sum" "$out/steps_m4f.sum"
fi
t_end=$(date +%s)
echo "embedded: $passed passed, $failed failed ($((t_end - t_begin)) s)"
[ "$failed" -eq 0 ]
