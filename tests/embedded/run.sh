#!/bin/sh
# make test-embedded: run the runtime's cross-check image on Cortex-M7
# (qemu mps2-an500) and Cortex-M4F (mps2-an386) through semihosting,
# compare with the host build, and report sizes and worst-case stacks; then
# the steps image (image_steps.c) under -icount: instructions per
# integrator step of the fin's tables in their limit cycles, and of a
# flight-condition change prepared in slices while they fly (its largest
# slice at most 2 x the median step: a test), its trajectory compared with
# the host build too; summary tables at the end. Both CPUs run the double
# runtime and the float one (-DAEF_REAL_FLOAT, targets NAME_f32): the
# float steps images are compared with the float host build
# (steps_host_f32), and get the static stack check; the cross-check image
# is double only.
#
#   tests/embedded/run.sh [--bench] BUILD_DIR
# --bench (make bench-embedded): the steps image alone, its figures for
# every target side by side.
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
# the steps image on target T (board BOARD, tolerance TOL, host output
# HOST): run, show its '#' lines, compare with the host's, count its slice
# test; its summary lines into $out/steps_T.sum and $out/change_T.sum
steps() { # T BOARD TOL HOST
    t=$1; board=$2; tol=$3; host=$4
    start=$(date +%s)
    qemu "$board" "$b/arm/$t/image_steps.elf" "$out/steps_$t.txt" -icount shift=$shift_
    rc=$?
    end=$(date +%s)
    echo "cortex-$t steps ($board, -icount shift=$shift_): exit $rc after $((end - start)) s"
    grep '^#' "$out/steps_$t.txt" | grep -v '^# \(change-\|monitor-\)\{0,1\}summary ' |
        sed "s/^# /cortex-$t: /"
    sed -n 's/^# summary //p' "$out/steps_$t.txt" > "$out/steps_$t.sum"
    sed -n 's/^# change-summary //p' "$out/steps_$t.txt" > "$out/change_$t.sum"
    sed -n 's/^# monitor-summary //p' "$out/steps_$t.txt" > "$out/monitor_$t.sum"
    count "$out/steps_$t.txt" # the change's slice test (none printed: failed)
    if [ $rc -ne 0 ]; then
        tail -n 5 "$out/steps_$t.txt"
        echo "cortex-$t steps: 0 passed, 1 failed" > "$out/steps_$t.cmp"
    else
        "$out/compare" "$out/$host.txt" "$out/steps_$t.txt" "$tol" "cortex-$t steps" \
            > "$out/steps_$t.cmp"
    fi
    cat "$out/steps_$t.cmp"
    count "$out/steps_$t.cmp"
    arm-none-eabi-size "$b/arm/$t/image_steps.elf" | tail -n 1 | awk -v t="$t" \
        '{ printf "cortex-%s steps image: text %d B, data %d B, bss %d B\n", t, $1, $2, $3 }'
}
# the worst-case stack of the runtime's entry points from the call graph
stack() { # T
    "$out/stack_usage" 2048 $(find "$b/arm/$1/obj" -name '*.ci' | sort) > "$out/$1.stack"
    sed "s/^/cortex-$1 stack: /" "$out/$1.stack"
    count "$out/$1.stack"
}
# target (make dir) : qemu board : tolerance : real type : host output.
# Doubles are IEEE on both (M7 in hardware, M4F in software) and the
# runtime's arithmetic is contraction-free C99 (-std=c99: no fused
# multiply-add); only libm's last bits may differ from the host's. Floats
# are IEEE single in hardware on both and on the host (SSE, no excess
# precision), the same contraction-free arithmetic, and what the steps
# image runs calls only libm's sqrtf and ceilf, which IEEE rounds exactly:
# the same tolerance holds them (measured: no difference at all).
specs="m7:mps2-an500:1e-12:double:steps_host m4f:mps2-an386:1e-12:double:steps_host
m7_f32:mps2-an500:1e-12:float:steps_host_f32 m4f_f32:mps2-an386:1e-12:float:steps_host_f32"
"$out/steps_host" > "$out/steps_host.txt" || { echo "embedded: host steps image failed"; exit 1; }
"$out/steps_host_f32" > "$out/steps_host_f32.txt" ||
    { echo "embedded: float host steps image failed"; exit 1; }
if [ $bench -eq 0 ]; then
    "$out/image_host" > "$out/host.txt" || { echo "embedded: host image failed"; exit 1; }
    grep '^#' "$out/host.txt" | sed 's/^# /host: /'
fi
for spec in $specs; do
    t=${spec%%:*}; rest=${spec#*:}; board=${rest%%:*}; rest=${rest#*:}
    tol=${rest%%:*}; rest=${rest#*:}; real=${rest%%:*}; host=${rest#*:}
    if [ $bench -eq 1 ] || [ "$real" = float ]; then
        [ $bench -eq 1 ] || stack "$t"
        steps "$t" "$board" "$tol" "$host"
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
        stack "$t"
    fi
    steps "$t" "$board" "$tol" "$host"
done

# The figures: instructions per aef_sim_step (summary line of image_steps:
# name nx steps switched median p99 max max/median median-free max-switch init)
steps_n=$(sed -n 's/^#define STEPS_MEASURED \([0-9]*\)u.*/\1/p' tests/embedded/steps_cases.h)
echo "instructions per aef_sim_step, $steps_n consecutive steps in each table's limit cycle" \
     "(qemu -icount shift=$shift_, CMSDK dual timer)"
# every target's summary file, prefixed by "target real"
sums() { # steps|change|monitor
    for spec in $specs; do
        t=${spec%%:*}; rest=${spec#*:*:*:}; real=${rest%%:*}
        sed "s/^/cortex-${t%_f32} $real /" "$out/$1_$t.sum"
    done
}
# the summary lines of every target side by side, a column per target:
# fields FIRST..LAST (after "target real name"), their labels and printf
# formats ('|'-separated); NX 1: the name's line says its nx (field 4)
side() { # steps|change FIRST LAST LABELS FORMATS NX
    sums "$1" | awk -v first="$2" -v last="$3" -v labels="$4" -v fmts="$5" -v withnx="$6" '
        { tg = $1 " " $2; if (!(tg in ti)) { ti[tg] = ++nt; tn[nt] = tg }
          c = $3; nx[c] = $4; for (i = first; i <= last; i++) v[ti[tg], c, i] = $i
          if (!(c in seen)) { seen[c] = 1; order[++n] = c } }
        END {
            split(labels, lab, "|"); split(fmts, fmt, "|")
            printf "%-32s", ""; for (j = 1; j <= nt; j++) printf " %17s", tn[j]; printf "\n"
            for (k = 1; k <= n; k++) {
                c = order[k]
                if (withnx) printf "%s (nx %d)\n", c, nx[c]; else printf "%s\n", c
                for (i = first; i <= last; i++) {
                    printf "  %-30s", lab[i - first + 1]
                    for (j = 1; j <= nt; j++) printf " %17" fmt[i - first + 1], v[j, c, i]
                    printf "\n"
                }
            }
        }'
}
if [ $bench -eq 0 ]; then
    printf '%-11s %-6s %-11s %3s %6s %6s %7s %7s %7s %7s %9s %8s %8s %7s\n' target real table nx \
        steps switch median p99 max max/med "median(-)" "max(sw)" init "(-)/nx2"
    sums steps | awk '{ printf "%-11s %-6s %-11s %3d %6d %6d %7d %7d %7d %7.2f %9d %8d %8d %7.2f\n",
        $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13, $11 / ($4 * $4) }'
    echo "(switch: steps with a joint switch; median(-): median of the steps without one;" \
         "max(sw): maximum of those with one; init: aef_sim_init; (-)/nx2: median(-) / nx^2)"
    echo "condition change while stepping: U x 1.02 by aef_sim_prepare, then per tick one" \
         "aef_sim_step and one aef_sim_prepare_run (budget aef_sim_step_work), instructions"
    printf '%-11s %-6s %-11s %6s %8s %8s %8s %10s %7s %10s %8s\n' target real table slices \
        median max max/step total ms set_cond prepare
    sums change | awk '{ printf "%-11s %-6s %-11s %6d %8d %8d %8.2f %10d %7.1f %10d %8d\n",
        $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11 }'
    echo "(median, max: per slice; max/step: the largest slice / the median step above, at" \
         "most 2; total: aef_sim_prepare and all slices; ms: at one slice per 0.1 ms tick;" \
         "set_cond: aef_sim_set_condition of the same change at once)"
    echo "monitoring calls after each step (1000 steps at the changed condition), instructions"
    printf '%-11s %-6s %-11s %4s %9s %9s %9s %9s %9s %10s\n' target real table n_y sens-med \
        sens-max upd-med upd-max mode flutter-ev
    sums monitor | awk '{ printf "%-11s %-6s %-11s %4d %9d %9d %9d %9d %9d %10d\n",
        $1, $2, $3, $4, $5, $6, $7, $8, $9, $10 }'
    echo "(sens: aef_sensors_eval of the table's outputs; upd: aef_damping_update, order 8," \
         "64 lags; mode: one aef_damping_mode; flutter-ev: one evaluation of" \
         "aef_flutter_speed's search, a state-space build and eigenvalue solve)"
    echo "state estimator on those steps' samples (every measured output), instructions"
    printf '%-11s %-6s %-11s %9s %9s %9s %11s %7s %10s %9s %9s %9s\n' target real table \
        est-med est-p99 est-max gains-once slices slice-max max/step watch-med watch-max
    sums monitor | awk '{ printf "%-11s %-6s %-11s %9d %9d %9d %11d %7d %10d %9.2f %9d %9d\n",
        $1, $2, $3, $11, $18, $12, $13, $14, $15, $15 / $11, $16, $17 }'
    echo "(est: aef_est_step, a step, the sensors and the correction; gains-once: aef_est_init," \
         "every configuration's Riccati equation at once; slices: aef_est_gains_run of one" \
         "normal step's work per tick after a condition change; max/step: the largest slice" \
         "/ the estimator's median step; watch: aef_watch_update on the estimate)"
    # The 2 kHz loop of a 168 MHz M4F: 84000 cycles a tick. Instructions
    # are taken as the cycle estimate (qemu counts instructions, not
    # cycles: an M4F's FPU and load/store instructions mostly take one or
    # two cycles, flash wait states more; a first estimate, not a bound).
    sums steps | awk '$1 == "cortex-m4f" && $3 == "actuator_2k" {
        printf "2 kHz tick of a 168 MHz cortex-m4f (84000 cycles, instructions taken as cycles): " \
               "actuator_2k (%s): worst step %d, median %d: %.0f %% of the tick at worst, %s\n",
               $2, $9, $7, 100 * $9 / 84000, $9 <= 84000 ? "fits" : "does not fit" }'
else
    side steps 5 13 "steps measured|with a joint switch|median|p99|max|max/median|median without a switch|max with a switch|aef_sim_init" \
        "d|d|d|d|d|.2f|d|d|d" 1
    # change summary: name slices median max max/step total ms set_condition prepare work step-after
    echo "condition change while stepping (U x 1.02: aef_sim_prepare, then one step and one" \
         "aef_sim_prepare_run per 0.1 ms tick), instructions"
    side change 4 13 "slices|median slice|max slice|max slice / median step|total (prepare + slices)|ms at one slice per tick|aef_sim_set_condition at once|aef_sim_prepare|multiply-adds|median step after the swap" \
        "d|d|d|.2f|d|.1f|d|d|d|d" 0
fi
t_end=$(date +%s)
echo "embedded: $passed passed, $failed failed ($((t_end - t_begin)) s)"
[ "$failed" -eq 0 ]
