/*
 * make bench: the real-time integrator, side by side.
 *
 *   bench_sim                 wall-clock table and the CVODE comparison
 *   bench_sim --steps MODEL N run N steps only (for callgrind), MODEL =
 *                             section | synth
 *
 * Models: the typical section with pitch freeplay in its LCO (U* 5.099,
 * nx 6, h 1 ms) and the synthetic 12-mode, 4-DOF, 6-lag fin with one
 * load-link freeplay joint (nx 38, h 0.1 ms) at rest-near motion inside
 * the gap (no switch: the steady-state cost). CVODE integrates the same
 * right-hand side (aef_ssm_rhs) with rootfinding on the thresholds, at the
 * tolerance that gives the runtime's LCO amplitude to 1e-6.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/sim/cvode_sim.h"
#include "aefin/rt/sim.h"
#include "aefin/aero/typical_section.h"
#include "bench_clock.h"
#include "synth_model.h"

static aef_sim_t sim;
static aef_section_t sec;
static aef_synth_t syn;

static void setup_section(double h)
{
    aef_section_params_t p;
    double x0[6] = {0.0, 0.03, 0.0, 0.0, 0.0, 0.0};
    aef_section_params_default(&p);
    p.freeplay = 0.01;
    aef_section_build(&p, &sec);
    aef_sim_init(&sim, &sec.model, 5.099 * 25.0, 1.225, h);
    aef_sim_set_state(&sim, x0, 0.0);
}

static void setup_synth(void)
{
    double U, rho, x0[AEF_MAX_STATES] = {0.0};
    aef_synth_build(&syn, 1);
    aef_synth_condition(&U, &rho);
    aef_sim_init(&sim, &syn.model, U, rho, 1e-4);
    x0[0] = 1e-4; /* pitch mode: the load link stays inside its gap */
    aef_sim_set_state(&sim, x0, 0.0);
}

/* LCO peak of alpha over [t0, t_end] from samples (parabolic). */
typedef struct peak {
    double a0, a1, best, t0, dt;
} peak_t;

static void peak_add(peak_t *p, double t, double a2)
{
    if (t > p->t0 && p->a1 > p->a0 && p->a1 >= a2) {
        double den = p->a0 - 2.0 * p->a1 + a2;
        double d = den != 0.0 ? 0.5 * (p->a0 - a2) / den : 0.0;
        double pk = p->a1 - 0.25 * (p->a0 - a2) * d;
        p->best = pk > p->best ? pk : p->best;
    }
    p->a0 = p->a1;
    p->a1 = a2;
}

static int cvode_out(double t, const double *x, void *ctx)
{
    peak_add(ctx, t, x[1]);
    return 0;
}

int main(int argc, char **argv)
{
    const double t_end = 60.0, t_meas = 40.0;
    double t0, ns_sec, ns_syn, rt_amp, wall_rt, tol;
    long k, n;
    int rep;
    peak_t pk;
    if (argc == 4 && strcmp(argv[1], "--steps") == 0) {
        n = atol(argv[3]);
        if (strcmp(argv[2], "section") == 0) {
            setup_section(1e-3);
        } else {
            setup_synth();
        }
        for (k = 0; k < n; ++k) {
            aef_sim_step(&sim, NULL);
        }
        printf("%lu steps, %lu with a switch, nx %u\n", sim.steps, sim.slow_steps,
               aef_sim_active(&sim)->ssm.nx);
        return 0;
    }

    /* runtime: section LCO (best of 5 runs: the run is short) */
    wall_rt = HUGE_VAL;
    for (rep = 0; rep < 5; ++rep) {
        double w;
        setup_section(1e-3);
        memset(&pk, 0, sizeof pk);
        pk.t0 = t_meas;
        n = (long)(t_end / 1e-3 + 0.5);
        t0 = aef_bench_now();
        for (k = 0; k < n; ++k) {
            aef_sim_step(&sim, NULL);
            peak_add(&pk, sim.t, aef_sim_state(&sim)[1]);
        }
        w = aef_bench_now() - t0;
        wall_rt = w < wall_rt ? w : wall_rt;
    }
    rt_amp = pk.best / 0.01;
    ns_sec = 1e9 * wall_rt / (double)n;
    printf("real-time integrator (wall clock; ratios in the last column)\n");
    printf("  %-40s %6s %10s %12s %10s\n", "model", "nx", "ns/step", "sim s/wall s",
           "switch %");
    printf("  %-40s %6u %10.1f %12.0f %10.2f\n", "section, freeplay LCO, h 1 ms",
           aef_sim_active(&sim)->ssm.nx, ns_sec, 1e-3 / (ns_sec * 1e-9),
           100.0 * (double)sim.slow_steps / (double)sim.steps);
    setup_synth();
    n = 200000;
    t0 = aef_bench_now();
    for (k = 0; k < n; ++k) {
        aef_sim_step(&sim, NULL);
    }
    ns_syn = 1e9 * (aef_bench_now() - t0) / (double)n;
    printf("  %-40s %6u %10.1f %12.0f %10.2f\n", "synthetic 12+4 DOF, 6 lags, h 0.1 ms",
           aef_sim_active(&sim)->ssm.nx, ns_syn, 1e-4 / (ns_syn * 1e-9),
           100.0 * (double)sim.slow_steps / (double)sim.steps);
    printf("  synthetic / nx^2 = %.2f ns per nx^2\n",
           ns_syn / (double)(aef_sim_active(&sim)->ssm.nx * aef_sim_active(&sim)->ssm.nx));

    /* CVODE on the same LCO: tighten until its amplitude matches ours */
    printf("CVODE (Adams, rootfinding on the gap, restart at each switch), same "
           "LCO over %.0f s\n", t_end);
    printf("  (|dA|/A: CVODE's amplitude against the runtime's, which has no\n"
           "  truncation error; equal accuracy is where |dA|/A reaches the\n"
           "  runtime's own error, ~1e-9 from its step-size independence)\n");
    printf("  %-10s %12s %12s %10s %10s %12s\n", "rtol", "A/delta", "|dA|/A",
           "steps", "wall s", "CVODE/rt");
    for (tol = 1e-6; tol >= 0.9e-12; tol *= 0.1) {
        aef_cvode_opts_t o;
        aef_cvode_stats_t st = {0, 0, 0, 0};
        double x0[6] = {0.0, 0.03, 0.0, 0.0, 0.0, 0.0}, wall, err;
        aef_cvode_opts_default(&o);
        o.rtol = tol;
        o.atol = tol * 1e-2;
        memset(&pk, 0, sizeof pk);
        pk.t0 = t_meas;
        t0 = aef_bench_now();
        if (aef_cvode_sim(&sec.model, 5.099 * 25.0, 1.225, x0, t_end, &o,
                          cvode_out, &pk, &st) != AEF_OK) {
            printf("  %-10.0e CVODE failed\n", tol);
            continue;
        }
        wall = aef_bench_now() - t0;
        err = fabs(pk.best / 0.01 - rt_amp) / rt_amp;
        printf("  %-10.0e %12.9f %12.2e %10ld %10.3f %12.1f\n", tol, pk.best / 0.01,
               err, st.steps, wall, wall / wall_rt);
    }
    printf("  runtime: A/delta %.9f in %.4f s wall (h 1 ms)\n", rt_amp, wall_rt);
    return 0;
}
