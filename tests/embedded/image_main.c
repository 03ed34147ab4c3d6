/*
 * The runtime's cross-check program: built for the host and for Cortex-M
 * (run under qemu), it prints describing-function values and a 2000-step
 * freeplay trajectory of the typical section (the C-source model table
 * compiled in as const data, as firmware holds it). compare.c checks the
 * two outputs agree. Lines starting with '#' are information, not compared.
 */
#include <stdint.h>
#include <stdio.h>

#include "aefin/rt/df.h"
#include "aefin/rt/sim.h"
#include "aefin/rt/ssm.h"
#include "section_fp.h"
#include "model.h" /* aefin tables of the bundled fin with its actuator */

static aef_sim_t sim; /* static storage: no heap */

#ifdef __arm__
/*
 * Measured stack use, libm and compiler helpers included: paint the
 * PAINT_BYTES below the caller's stack pointer (leaving the top SKIP bytes,
 * where this probe's own frame lives), run the entry point, and find the
 * deepest word that changed. Complements the static call-graph bound of
 * stack_usage.c, which cannot see into newlib.
 */
#define PAINT_BYTES 8192u
#define SKIP 128u
#define PAINT 0xA5A5A5A5u
static uintptr_t probe_sp;
static void probe_begin(void)
{
    uintptr_t sp;
    volatile uint32_t *p;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    probe_sp = sp;
    for (p = (volatile uint32_t *)(sp - PAINT_BYTES); p < (volatile uint32_t *)(sp - SKIP); ++p) {
        *p = PAINT;
    }
}
static void probe_end(const char *what)
{
    volatile uint32_t *p = (volatile uint32_t *)(probe_sp - PAINT_BYTES);
    while (p < (volatile uint32_t *)(probe_sp - SKIP) && *p == PAINT) {
        ++p;
    }
    printf("# stack %s %u B measured (with libm; probe frame included)\n", what,
           (unsigned)(probe_sp - (uintptr_t)p));
}
#else
static void probe_begin(void) {}
static void probe_end(const char *what) { (void)what; }
#endif
static double eig_work[AEF_MAX_STATES * AEF_MAX_STATES];

int main(void)
{
    static const double a_list[] = {1.0, 1.2, 1.4142135623730951, 1.5, 2.0,
                                    3.0, 5.0, 10.0, 100.0};
    static const double r_list[] = {0.1, 0.2, 0.5, 0.8, 0.9};
    static const double ab[4][2] = {{1.0, 0.5}, {2.0, 0.5}, {2.0, 1.5}, {3.0, 2.0}};
    const aef_df_spring_t fp = {1.0, 0.0, 1.0, 0.0, 0.0};
    double x0[6] = {0.0, 0.03, 0.0, 0.0, 0.0, 0.0};
    unsigned i, k;
    aef_status_t st;

    printf("# sizeof aef_model_t %u aef_ssm_t %u aef_sim_t %u (AEF_MAX_MODES %d, "
           "AEF_MAX_EXTRA_DOFS %d, AEF_MAX_LAGS %d, AEF_MAX_JOINTS %d)\n",
           (unsigned)sizeof(aef_model_t), (unsigned)sizeof(aef_ssm_t),
           (unsigned)sizeof(aef_sim_t), AEF_MAX_MODES, AEF_MAX_EXTRA_DOFS,
           AEF_MAX_LAGS, AEF_MAX_JOINTS);
    probe_begin();
    aef_model_check(&aef_table_section_fp);
    probe_end("aef_model_check");
    {
        double r = 0.0, x = 0.0;
        aef_df_result_t dr;
        probe_begin();
        aef_df_freeplay(1.3, 1.0, &r);
        aef_df_freeplay_inverse(0.37, &x);
        aef_df_dual(&fp, 2.0, 0.5, &dr);
        probe_end("aef_df_freeplay+inverse+dual");
    }
    for (i = 0; i < sizeof a_list / sizeof a_list[0]; ++i) {
        double r = -1.0, d = -1.0;
        aef_df_freeplay(a_list[i], 1.0, &r);
        aef_df_freeplay_dA(a_list[i], 1.0, &d);
        printf("df %.17g %.17g %.17g\n", a_list[i], r, d);
    }
    for (i = 0; i < sizeof r_list / sizeof r_list[0]; ++i) {
        double x = -1.0;
        aef_df_freeplay_inverse(r_list[i], &x);
        printf("inverse %.17g %.17g\n", r_list[i], x);
    }
    for (i = 0; i < 4; ++i) {
        aef_df_result_t r = {0.0, 0.0, 0.0, 0.0};
        aef_df_dual(&fp, ab[i][0], ab[i][1], &r);
        printf("dual %.17g %.17g %.17g %.17g %.17g\n", ab[i][0], ab[i][1],
               r.dynamic_ratio, r.static_ratio, r.ddynamic_dA);
    }
    /* U* = 5.099 (U = 127.475 m/s), rho 1.225, h = 1 ms: the LCO case */
    probe_begin();
    st = aef_sim_init(&sim, &aef_table_section_fp, 5.099 * 25.0, 1.225, 1e-3);
    probe_end("aef_sim_init");
    if (st == AEF_OK) {
        st = aef_sim_set_state(&sim, x0, 0.0);
    }
    if (st != AEF_OK) {
        printf("error %s\n", aef_status_str(st));
        return 1;
    }
    for (k = 1; k <= 2000 && st == AEF_OK; ++k) {
        const unsigned long slow_before = sim.slow_steps;
        probe_begin();
        st = aef_sim_step(&sim, NULL);
        if (k == 1) {
            probe_end("aef_sim_step");
        } else if (slow_before == 0 && sim.slow_steps == 1) {
            probe_end("aef_sim_step_with_switch");
        }
        {
            const aef_real_t *x = aef_sim_state(&sim);
            printf("x %u %.17g %.17g %.17g %.17g %.17g %.17g\n", k, x[0], x[1], x[2], x[3],
                   x[4], x[5]);
        }
    }
    printf("switches %lu\n", sim.switches);
    {
        double wr[AEF_MAX_STATES], wi[AEF_MAX_STATES];
        probe_begin();
        aef_ssm_eigenvalues(&aef_sim_active(&sim)->ssm, 1, wr, wi, eig_work);
        probe_end("aef_ssm_eigenvalues");
    }
    {
        /* the bundled fin's table (aefin tables --actuator): its state
         * space at 400 m/s and 1.206 kg/m^3, gap and contact, ten entries
         * a line, and its contact eigenvalues */
        static aef_ssm_t fin;
        static double a[AEF_MAX_STATES * AEF_MAX_STATES];
        double wr[AEF_MAX_STATES], wi[AEF_MAX_STATES];
        unsigned c, r, j;
        aef_status_t sf = aef_ssm_build(&fin, &aef_table_fin, 400.0, 1.206);
        printf("# fin table: %u modes, %u extra DOFs, %u lag states, %u states\n",
               aef_table_fin.nm, aef_table_fin.na, aef_table_fin.nl, fin.nx);
        for (c = 0; c < 2 && sf == AEF_OK; ++c) {
            aef_ssm_dense(&fin, c, a);
            for (r = 0; r < fin.nx; ++r) {
                for (j = 0; j < fin.nx; j += 10) {
                    unsigned l;
                    printf("finA %u %u %u", c, r, j);
                    for (l = j; l < j + 10 && l < fin.nx; ++l) {
                        printf(" %.17g", a[r * fin.nx + l]);
                    }
                    printf("\n");
                }
            }
        }
        if (sf == AEF_OK) {
            sf = aef_ssm_eigenvalues(&fin, 1, wr, wi, eig_work);
        }
        for (r = 0; sf == AEF_OK && r < fin.nx; ++r) {
            printf("fineig %u %.17g %.17g\n", r, wr[r], wi[r]);
        }
        printf("fin status %d\n", (int)sf);
        if (sf != AEF_OK) {
            st = sf;
        }
    }
    printf("status %d\n", (int)st);
    return st == AEF_OK ? 0 : 1;
}
