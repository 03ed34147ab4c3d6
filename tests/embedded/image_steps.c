/*
 * Instructions per integrator step on Cortex-M, measured as firmware
 * would (DESIGN.md, "Measuring the runtime on Cortex-M"): the bundled fin's
 * two emitted model tables (steps_cases.h), each started from the state
 * settle.c reached in its limit cycle on the host, flown STEPS_MEASURED
 * consecutive steps with every aef_sim_step timed.
 *
 * The clock is timer 1 of the MPS2's CMSDK APB dual timer (0x40002000,
 * TIMCLK 25 MHz), a 32-bit down-counter run periodic with the largest load
 * (a 2^32-tick period: an interval is start - end modulo 2^32, exact for
 * anything shorter than 171 s of virtual time). Under qemu -icount shift=S
 * an instruction takes 2^S ns of virtual time, so an interval of T ticks is
 * T x 40 / 2^S instructions (2.5 per tick at S = 4). The image checks this
 * first on a subs/bne loop of known length and refuses to report when it
 * does not hold (qemu run without -icount shift=STEPS_ICOUNT_SHIFT).
 *
 * Output: the joint deflection and root pitch every STEPS_PRINT_EVERY steps
 * and the step counters (compared with the host build by compare.c), and
 * '#' lines with the figures: init (aef_sim_init) instructions, steps
 * measured and with a joint switch, median, 99th percentile and maximum
 * over all steps, median without a switch, maximum with one, max/median,
 * and one "# summary" line per case for run.sh. The host build prints the
 * same compared lines and no figures. No heap: the per-step counts are
 * static arrays, sorted in place.
 */
#include <stdint.h>
#include <stdio.h>

#include "aefin/rt/sim.h"
#include "fin/root/model.h"   /* aefin tables --freeplay (aef_table_fin_root) */
#include "fin/settled.h"      /* settle.c: steps_x0_NAME, STEPS_T0_NAME, ... */
#include "fin/tables/model.h" /* aefin tables --actuator (aef_table_fin) */
#include "steps_cases.h"

#define STEPS_ICOUNT_SHIFT 4 /* run.sh runs qemu with -icount shift=4 */
#define STEPS_STR_(x) #x
#define STEPS_STR(x) STEPS_STR_(x)
#define STEPS_SHIFT_STR STEPS_STR(STEPS_ICOUNT_SHIFT)

typedef struct steps_case {
    const char *name;
    const aef_model_t *model;
    double U, rho, h;
    const double *x0;
    unsigned nx0;
    double t0, amp, freq;
} steps_case_t;

#define STEPS_CASE(name, table, U, rho, h, ts)                                             \
    {#name, &table, U, rho, h, steps_x0_##name,                                            \
     (unsigned)(sizeof steps_x0_##name / sizeof steps_x0_##name[0]), STEPS_T0_##name,      \
     STEPS_AMP_##name, STEPS_FREQ_##name},
static const steps_case_t cases[] = {STEPS_CASES(STEPS_CASE)};
#undef STEPS_CASE

static aef_sim_t sim; /* static storage: no heap */

#ifdef __arm__
/* CMSDK APB dual timer, timer 1 (ARM DDI0479C; qemu cmsdk-apb-dualtimer) */
#define DUALTIMER 0x40002000u
#define T1_LOAD (*(volatile uint32_t *)(DUALTIMER + 0x00u))    /* reload value */
#define T1_VALUE (*(volatile uint32_t *)(DUALTIMER + 0x04u))   /* current count, RO */
#define T1_CONTROL (*(volatile uint32_t *)(DUALTIMER + 0x08u))
#define T1_INTCLR (*(volatile uint32_t *)(DUALTIMER + 0x0Cu))  /* WO */
#define CTRL_SIZE_32 0x02u   /* bit 1: 32-bit counter (0: 16-bit) */
#define CTRL_PERIODIC 0x40u  /* bit 6: reload from LOAD at 0 (0: free-running) */
#define CTRL_ENABLE 0x80u    /* bit 7; bit 0 OneShot, bits 3:2 prescale, bit 5 IntEnable: 0 */
#define TIMER_MHZ 25u        /* TIMCLK of the MPS2 boards */

static void timer_start(void)
{
    T1_CONTROL = 0u; /* stop; interrupt disabled, prescale 1, wrapping */
    T1_CONTROL = CTRL_SIZE_32 | CTRL_PERIODIC;
    T1_LOAD = 0xFFFFFFFFu; /* the count reloads from here too */
    T1_INTCLR = 1u;
    T1_CONTROL = CTRL_SIZE_32 | CTRL_PERIODIC | CTRL_ENABLE;
}
static uint32_t timer_now(void)
{
    return T1_VALUE;
}
/* ticks from a to b of the down-counter (modulo its 2^32-tick period) */
static uint32_t ticks_between(uint32_t a, uint32_t b)
{
    return a - b;
}
/* instructions in T ticks: T x (1000 / TIMER_MHZ) ns / 2^shift ns */
static unsigned long instructions(uint32_t t)
{
    return (unsigned long)(((uint64_t)t * (1000u / TIMER_MHZ)) >> STEPS_ICOUNT_SHIFT);
}

/* a subs/bne loop of n iterations (2 n instructions), timed */
static uint32_t loop_ticks(uint32_t n)
{
    uint32_t a, b;
    a = timer_now();
    __asm__ volatile("1:\n\tsubs %0, %0, #1\n\tbne 1b" : "+l"(n) : : "cc", "memory");
    b = timer_now();
    return ticks_between(a, b);
}

/* the reading's own cost: the least of a few empty intervals */
static uint32_t empty_ticks(void)
{
    uint32_t least = 0xFFFFFFFFu, a, b;
    unsigned i;
    for (i = 0; i < 8; ++i) {
        a = timer_now();
        b = timer_now();
        if (ticks_between(a, b) < least) {
            least = ticks_between(a, b);
        }
    }
    return least;
}

/* Check instructions = ticks x 40 / 2^shift on two loops of known length:
 * their difference is 2 (n2 - n1) instructions, whatever the reading costs. */
static int calibrate(void)
{
    const uint32_t n1 = 100000u, n2 = 300000u;
    const uint32_t t1 = loop_ticks(n1), t2 = loop_ticks(n2);
    const unsigned long got = instructions(t2 - t1), want = 2ul * (n2 - n1);
    const unsigned long slack = 3ul; /* one tick is 2.5 instructions */
    const int ok = got + slack >= want && got <= want + slack;
    printf("# calibration: subs/bne loops of %lu and %lu iterations: %lu and %lu ticks of the "
           "%u MHz dual timer; the difference, %lu ticks x %u / 2^%d = %lu instructions "
           "(%lu expected: 2 per iteration): %s\n",
           (unsigned long)n1, (unsigned long)n2, (unsigned long)t1, (unsigned long)t2, TIMER_MHZ,
           (unsigned long)(t2 - t1), 1000u / TIMER_MHZ, STEPS_ICOUNT_SHIFT, got, want,
           ok ? "ok" : "WRONG (is qemu run with -icount shift=" STEPS_SHIFT_STR "?)");
    printf("# calibration: one loop of %lu iterations reads %lu instructions (%lu + the "
           "reading); an empty reading %lu ticks, subtracted from each step\n",
           (unsigned long)n1, instructions(t1), 2ul * n1, (unsigned long)empty_ticks());
    return ok;
}

static uint32_t step_ticks[STEPS_MEASURED];
static unsigned char step_switched[STEPS_MEASURED];
static uint32_t sorted[STEPS_MEASURED];

static void sift(uint32_t *a, unsigned i, unsigned n)
{
    for (;;) {
        unsigned c = 2u * i + 1u;
        uint32_t t;
        if (c >= n) {
            return;
        }
        if (c + 1u < n && a[c + 1u] > a[c]) {
            ++c;
        }
        if (a[i] >= a[c]) {
            return;
        }
        t = a[i];
        a[i] = a[c];
        a[c] = t;
        i = c;
    }
}
/* heapsort, ascending, in place: O(n log n), no recursion, no heap */
static void sort_u32(uint32_t *a, unsigned n)
{
    unsigned i;
    for (i = n / 2u; i-- > 0u;) {
        sift(a, i, n);
    }
    for (i = n; i-- > 1u;) {
        const uint32_t t = a[0];
        a[0] = a[i];
        a[i] = t;
        sift(a, 0u, i);
    }
}
/* nearest-rank percentile p (1..100) of sorted a[n], n > 0 */
static uint32_t percentile(const uint32_t *a, unsigned n, unsigned p)
{
    const unsigned r = (p * n + 99u) / 100u;
    return a[r > 0u ? r - 1u : 0u];
}

static void report(const steps_case_t *c, unsigned nx, uint32_t init)
{
    unsigned k, n = 0u, nsw = 0u;
    uint32_t med, p99, max, med_free = 0u, max_sw = 0u;
    for (k = 0; k < STEPS_MEASURED; ++k) {
        sorted[k] = step_ticks[k];
        if (step_switched[k]) {
            ++nsw;
            if (step_ticks[k] > max_sw) {
                max_sw = step_ticks[k];
            }
        }
    }
    sort_u32(sorted, STEPS_MEASURED);
    med = percentile(sorted, STEPS_MEASURED, 50u);
    p99 = percentile(sorted, STEPS_MEASURED, 99u);
    max = sorted[STEPS_MEASURED - 1u];
    for (k = 0; k < STEPS_MEASURED; ++k) {
        if (!step_switched[k]) {
            sorted[n++] = step_ticks[k];
        }
    }
    if (n > 0u) {
        sort_u32(sorted, n);
        med_free = percentile(sorted, n, 50u);
    }
    printf("# steps %s: aef_sim_init %lu instructions\n", c->name, instructions(init));
    printf("# steps %s: %u steps measured, %u with a joint switch\n", c->name,
           STEPS_MEASURED, nsw);
    printf("# steps %s: instructions per step: median %lu, p99 %lu, max %lu (max/median "
           "%.2f)\n",
           c->name, instructions(med), instructions(p99), instructions(max),
           (double)instructions(max) / (double)instructions(med));
    printf("# steps %s: median without a switch %lu, max with a switch %lu\n", c->name,
           instructions(med_free), instructions(max_sw));
    /* run.sh: name nx steps switched median p99 max max/median median-free max-switch init */
    printf("# summary %s %u %u %u %lu %lu %lu %.2f %lu %lu %lu\n", c->name, nx, STEPS_MEASURED,
           nsw, instructions(med), instructions(p99), instructions(max),
           (double)instructions(max) / (double)instructions(med), instructions(med_free),
           instructions(max_sw), instructions(init));
}
#else
/* the host build: the same flight, no clock */
static void timer_start(void) {}
static uint32_t timer_now(void) { return 0u; }
static uint32_t ticks_between(uint32_t a, uint32_t b) { return a - b; }
static uint32_t empty_ticks(void) { return 0u; }
static int calibrate(void) { return 1; }
static uint32_t step_ticks[STEPS_MEASURED];
static unsigned char step_switched[STEPS_MEASURED];
static void report(const steps_case_t *c, unsigned nx, uint32_t init)
{
    (void)init;
    printf("# steps %s: nx %u, host build (no instruction counts)\n", c->name, nx);
}
#endif

static aef_status_t fly(const steps_case_t *c, uint32_t empty)
{
    uint32_t a, b, init;
    unsigned k;
    unsigned long slow0, sw0;
    aef_status_t st;
    a = timer_now();
    st = aef_sim_init(&sim, c->model, c->U, c->rho, c->h);
    b = timer_now();
    init = ticks_between(a, b);
    if (st == AEF_OK && aef_sim_active(&sim)->ssm.nx != c->nx0) {
        printf("error %s: %u states settled, the table has %u\n", c->name, c->nx0,
               aef_sim_active(&sim)->ssm.nx);
        st = AEF_ERR_RANGE;
    }
    if (st == AEF_OK) {
        st = aef_sim_set_state(&sim, c->x0, c->t0);
    }
    printf("# steps %s: nx %u at %g m/s, %g kg/m^3, h %g s, from the host's state after %g s "
           "(a limit cycle of %.4g half-gaps at %.4g Hz)\n",
           c->name, aef_sim_active(&sim)->ssm.nx, c->U, c->rho, c->h, c->t0, c->amp, c->freq);
    slow0 = sim.slow_steps;
    sw0 = sim.switches;
    for (k = 0; k < STEPS_MEASURED && st == AEF_OK; ++k) {
        const unsigned long before = sim.slow_steps;
        uint32_t t;
        a = timer_now();
        st = aef_sim_step(&sim, NULL);
        b = timer_now();
        t = ticks_between(a, b);
        step_ticks[k] = t > empty ? t - empty : 0u;
        step_switched[k] = (unsigned char)(sim.slow_steps != before);
        if ((k + 1u) % STEPS_PRINT_EVERY == 0u && st == AEF_OK) {
            double eps = 0.0, theta = 0.0;
            st = aef_sim_joint(&sim, 0, &eps);
            if (st == AEF_OK) {
                st = aef_sim_root_pitch(&sim, &theta);
            }
            printf("x%s %u %.17g %.17g\n", c->name, k + 1u, eps, theta);
        }
    }
    printf("n%s %lu %lu %lu\n", c->name, sim.slow_steps - slow0, sim.switches - sw0,
           sim.switch_overflows);
    if (st != AEF_OK) {
        printf("error %s: %s after %u steps\n", c->name, aef_status_str(st), k);
        return st;
    }
    report(c, aef_sim_active(&sim)->ssm.nx, init);
    return AEF_OK;
}

int main(void)
{
    aef_status_t st = AEF_OK;
    uint32_t empty;
    unsigned i;
    timer_start();
    if (!calibrate()) {
        printf("status 1\n");
        return 1;
    }
    empty = empty_ticks();
    for (i = 0; i < sizeof cases / sizeof cases[0] && st == AEF_OK; ++i) {
        st = fly(&cases[i], empty);
    }
    printf("status %d\n", (int)st);
    return st == AEF_OK ? 0 : 1;
}
