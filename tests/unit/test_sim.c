/*
 * Tests of the real-time integrator (src/rt/sim.c): linear trajectories
 * against the exact solution (LAPACK eigen-decomposition, independent of
 * the runtime), the typical section's freeplay LCO against its published
 * reference, switching edge cases, the divergence guard and bad inputs.
 */
#include "aef_test.h"

#include <math.h>
#include <string.h>

#include "aefin/sim/cvode_sim.h"
#include "aefin/rt/sim.h"
#include "aefin/aero/typical_section.h"
#include "ref_linear.h"
#include "section_case.h"
#include "synth_model.h"

#define NX AEF_MAX_STATES

static aef_sim_t sim, sim2;
static aef_section_t sec;
static aef_synth_t syn;
static double Aref[NX * NX], Gref[NX * AEF_MAX_FORCING];

/* The section: b = 0.5 m, omega_alpha = 50 rad/s, so U = U* 25 m/s. */
#define SEC_RHO 1.225
#define SEC_DELTA 0.01
static double sec_speed(double ustar) { return ustar * 0.5 * 50.0; }

static unsigned long seed = 4242UL;
static double uniform(void)
{
    return aef_test_uniform(&seed);
}

static void section(double freeplay)
{
    aef_test_section(&sec, freeplay);
}

/* Exact linear trajectory of model m from x0 with constant u. */
static void check_linear(const aef_model_t *m, double U, double rho, double h,
                         unsigned steps, const double *u)
{
    double x0[NX], ref[NX], g[NX], err = 0.0, scale = 0.0;
    unsigned i, k;
    assert_int_equal(aef_sim_init(&sim, m, U, rho, h), AEF_OK);
    for (i = 0; i < aef_sim_active(&sim)->ssm.nx; ++i) {
        x0[i] = 0.01 * uniform();
    }
    assert_int_equal(aef_sim_set_state(&sim, x0, 0.0), AEF_OK);
    for (k = 0; k < steps; ++k) {
        assert_int_equal(aef_sim_step(&sim, u), AEF_OK);
    }
    assert_int_equal(aef_ref_state_matrix(m, U, rho, 0, Aref, Gref), 0);
    for (i = 0; i < aef_sim_active(&sim)->ssm.nx; ++i) {
        g[i] = 0.0;
        for (k = 0; k < aef_sim_active(&sim)->ssm.nu; ++k) {
            g[i] += Gref[i * aef_sim_active(&sim)->ssm.nv + k] * u[k];
        }
    }
    assert_int_equal(aef_ref_solution(Aref, aef_sim_active(&sim)->ssm.nx, x0, g, h * steps, ref), 0);
    for (i = 0; i < aef_sim_active(&sim)->ssm.nx; ++i) {
        err = fmax(err, fabs(aef_sim_state(&sim)[i] - ref[i]));
        scale = fmax(scale, fabs(ref[i]));
    }
    print_message("linear, nx = %u, %u steps of %g s: max error %.2e of max %.2e "
                  "(relative %.2e)\n",
                  aef_sim_active(&sim)->ssm.nx, steps, h, err, scale, err / scale);
    /* issue target: 1e-8 relative */
    assert_true(err <= 1e-8 * scale);
}

static void test_linear_exact(void **state)
{
    const double u[2] = {0.5, -2.0};
    double U, rho;
    (void)state;
    section(-1.0);
    check_linear(&sec.model, sec_speed(5.0), SEC_RHO, 1e-3, 2000, u);
    assert_int_equal(aef_synth_build(&syn, 0), AEF_OK);
    aef_synth_condition(&U, &rho);
    check_linear(&syn.model, U, rho, 1e-4, 2000, u);
}

/* LCO of the freeplay section: amplitude (max |alpha| / delta) and
 * frequency (omega / omega_alpha) from interpolated peaks after t_skip. */
static void measure_lco(double ustar, double h, double t_skip, double t_end,
                        double *amp, double *freq)
{
    double x0[6] = {0.0, 0.03, 0.0, 0.0, 0.0, 0.0};
    double a0 = 0.0, a1 = 0.0, peak = 0.0, t_first = 0.0, t_last = 0.0;
    unsigned long k, steps = (unsigned long)(t_end / h + 0.5);
    int npk = 0;
    section(SEC_DELTA);
    assert_int_equal(aef_sim_init(&sim, &sec.model, sec_speed(ustar), SEC_RHO, h),
                     AEF_OK);
    assert_int_equal(aef_sim_set_state(&sim, x0, 0.0), AEF_OK);
    for (k = 0; k < steps; ++k) {
        double a2;
        assert_int_equal(aef_sim_step(&sim, NULL), AEF_OK);
        a2 = aef_sim_state(&sim)[1];
        if (sim.t > t_skip && a1 > a0 && a1 >= a2) {
            /* parabola through the three samples around the maximum */
            double den = a0 - 2.0 * a1 + a2;
            double d = den != 0.0 ? 0.5 * (a0 - a2) / den : 0.0;
            double pk = a1 - 0.25 * (a0 - a2) * d;
            double tp = sim.t - h + d * h;
            peak = fmax(peak, pk);
            if (npk == 0) {
                t_first = tp;
            }
            t_last = tp;
            ++npk;
        }
        a0 = a1;
        a1 = a2;
    }
    assert_true(npk > 10);
    *amp = peak / SEC_DELTA;
    *freq = 2.0 * 3.14159265358979323846 * (npk - 1) / (t_last - t_first) / 50.0;
}

static void test_section_freeplay_lco(void **state)
{
    /* Reference (issue, from an 8th-order integrator with exact events):
     * U* = 5.099, symmetric LCO of pitch amplitude 4.5530 delta at
     * omega/omega_alpha = 0.4432; required within 0.2 %. */
    static const double steps[] = {4e-3, 2e-3, 1e-3, 5e-4};
    double amp[4], freq[4];
    size_t i;
    (void)state;
    for (i = 0; i < 4; ++i) {
        measure_lco(5.099, steps[i], 300.0, 400.0, &amp[i], &freq[i]);
        print_message("h = %.0e s (omega_alpha h = %.3f): A/delta = %.6f "
                      "(%+.2e), omega/omega_alpha = %.6f (%+.2e), "
                      "%lu switches in %lu steps\n",
                      steps[i], 50.0 * steps[i], amp[i], amp[i] / 4.5530 - 1.0,
                      freq[i], freq[i] / 0.4432 - 1.0, sim.switches, sim.steps);
        aef_assert_close(amp[i], 4.5530, 2e-3, 0.0);
        aef_assert_close(freq[i], 0.4432, 2e-3, 0.0);
    }
    /* The integration is exact at every h (no truncation error): what
     * changes with h is only the peak interpolation of the sampled output,
     * O((omega h)^3); so all step sizes agree far inside the tolerance. */
    for (i = 1; i < 4; ++i) {
        aef_assert_close(amp[i], amp[3], 1e-4, 0.0);
        aef_assert_close(freq[i], freq[3], 1e-5, 0.0);
    }
}

/*
 * The same section motion from x0 at U*, with step h in `sim` and h/ratio
 * in `sim2`, over `steps` coarse steps; returns the largest difference at
 * the common times, relative to |x_i| + floor_i.
 */
static double run_pair(double ustar, double h, unsigned ratio, unsigned steps,
                       const double *x0, const double *floor)
{
    double err = 0.0;
    unsigned k, i;
    assert_int_equal(aef_sim_init(&sim, &sec.model, sec_speed(ustar), SEC_RHO, h),
                     AEF_OK);
    assert_int_equal(aef_sim_init(&sim2, &sec.model, sec_speed(ustar), SEC_RHO,
                                  h / ratio),
                     AEF_OK);
    assert_int_equal(aef_sim_set_state(&sim, x0, 0.0), AEF_OK);
    assert_int_equal(aef_sim_set_state(&sim2, x0, 0.0), AEF_OK);
    for (k = 0; k < steps; ++k) {
        assert_int_equal(aef_sim_step(&sim, NULL), AEF_OK);
        for (i = 0; i < ratio; ++i) {
            assert_int_equal(aef_sim_step(&sim2, NULL), AEF_OK);
        }
        for (i = 0; i < 6; ++i) {
            const double a = aef_sim_state(&sim)[i], b = aef_sim_state(&sim2)[i];
            err = fmax(err, fabs(a - b) / (fabs(b) + floor[i]));
        }
    }
    return err;
}

/* Trajectories at two step sizes agree at common times: the method has no
 * truncation error, only rounding (and located switches). */
static void test_step_size_independence(void **state)
{
    const double x0[6] = {0.0, 0.02, 0.0, 0.0, 0.0, 0.0};
    const double floor[6] = {1e-5, 1e-5, 1e-3, 1e-3, 1e-3, 1e-3};
    double err;
    (void)state;
    section(SEC_DELTA);
    err = run_pair(5.099, 4e-3, 40, 500, x0, floor); /* 2 s, ~7 LCO periods */
    print_message("h = 4e-3 vs 1e-4 s over 2 s: max relative difference %.2e "
                  "(%lu and %lu switches)\n", err, sim.switches, sim2.switches);
    assert_true(sim.switches > 10);
    assert_int_equal(sim.switches, sim2.switches);
    assert_true(err < 1e-9);
}

/* A gap much narrower than one step's motion is crossed inside a step:
 * both switches are located, none is missed. */
static void test_gap_narrower_than_step(void **state)
{
    const double x0[6] = {0.0, 0.02, 0.0, 0.0, 0.0, 0.0};
    const double floor[6] = {1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5};
    double err;
    (void)state;
    section(1e-6); /* 1e-6 rad gap, motion ~0.02 rad */
    err = run_pair(4.0, 5e-3, 100, 200, x0, floor);
    print_message("gap 1e-6 rad, h = 5e-3 s: %lu switches (fine step: %lu), "
                  "max relative difference %.2e\n",
                  sim.switches, sim2.switches, err);
    /* every crossing of the gap is two switches, at both step sizes */
    assert_true(sim.switches >= 4 && sim.switches % 2 == 0);
    assert_int_equal(sim.switches, sim2.switches);
    assert_true(err < 1e-8);
}

/* A joint that only grazes its threshold between two samples is caught. */
static void test_graze_is_located(void **state)
{
    /* Start inside the gap moving up: alpha touches +delta, stays in
     * contact for ~0.06 s (half a pitch period) and is back in the gap at
     * the end of the one 0.1 s step: both ends of the step are in the gap,
     * only the graze test can see the contact in between. */
    const double x0[6] = {0.0, 0.0095, 0.0, 0.05, 0.0, 0.0};
    const double floor[6] = {1e-14, 1e-14, 1e-14, 1e-14, 1e-14, 1e-14};
    double err;
    (void)state;
    section(SEC_DELTA);
    err = run_pair(1.0, 0.1, 100, 1, x0, floor);
    print_message("graze: %lu switches in one 0.1 s step, %lu in 100 fine steps "
                  "(relative difference %.2e)\n", sim.switches, sim2.switches, err);
    assert_int_equal(sim2.switches, 2);
    assert_true(aef_ssm_region(&aef_sim_active(&sim)->ssm, 0, aef_sim_state(&sim)[1]) == 0);
    assert_int_equal(sim.switches, sim2.switches);
    assert_true(err < 1e-9);
}

/* The work of every step of sim so far is under the header's bound. */
static void assert_work_bounded(const aef_sim_t *si)
{
    const unsigned long bound = AEF_SIM_WORK_BOUND(aef_sim_active(si)->ssm.nx, aef_sim_active(si)->ssm.nv, aef_sim_active(si)->ssm.nj,
                                                   aef_sim_active(si)->ngrid, aef_sim_active(si)->nterms);
    const unsigned long normal = (unsigned long)aef_sim_active(si)->ssm.nx * (aef_sim_active(si)->ssm.nx + aef_sim_active(si)->ssm.nv) +
                                 2ul * aef_sim_active(si)->ssm.nj * (aef_sim_active(si)->ssm.nx + aef_sim_active(si)->ssm.nv);
    print_message("work: largest step %lu multiply-adds = %.2f normal steps "
                  "(bound %lu = %.2f)\n", si->ops_max,
                  (double)si->ops_max / (double)normal, bound,
                  (double)bound / (double)normal);
    assert_true(si->ops_max <= bound);
}

/* A step too long for the grid is refused, not run with an unbounded
 * switch step. */
static void test_step_too_long(void **state)
{
    (void)state;
    section(SEC_DELTA);
    /* ||A|| h ~ 290 at h = 1 s: beyond 2.35 AEF_SIM_MAX_GRID */
    assert_int_equal(aef_sim_init(&sim, &sec.model, sec_speed(5.099), SEC_RHO, 1.0),
                     AEF_ERR_RANGE);
    assert_int_equal(aef_sim_step(&sim, NULL), AEF_ERR_RANGE);
    assert_int_equal(aef_sim_init(&sim, &sec.model, sec_speed(5.099), SEC_RHO, 0.05),
                     AEF_OK);
}

/*
 * Chattering: a joint with no gap and a preload (a relay, force K eps +
 * P sign eps) on the pitch, the wind off, started 1e-9 rad off its zero:
 * a half-period of the relay's oscillation lasts ~sqrt(8 I |eps0| / P),
 * 0.1 ms here, so ten crossings fall in each 1 ms step. The work stays
 * under the bound and the overflowing steps are counted. Finishing such a
 * step in its last configuration leaves the relay's force on the wrong
 * side for at most a step: a rate error up to (P / I) h, which swings the
 * pitch out to ~(P / I) h^2 (displacement (P/I) h^2/2 plus (P/I) h^2/2
 * from that rate against the relay), where at most one crossing falls in
 * a step. Bounded: never past 2 (P / I) h^2 afterwards (a factor 2 for the
 * plunge coupling), with no runaway.
 */
static void test_chattering_bounded(void **state)
{
    double x0[6] = {0.0, 1e-9, 0.0, 0.0, 0.0, 0.0}, swing = 0.0;
    unsigned k;
    (void)state;
    section(0.0);
    sec.joint_preload[0] = 50.0; /* N m: the relay */
    assert_int_equal(aef_model_seal(&sec.model), AEF_OK);
    assert_int_equal(aef_sim_init(&sim, &sec.model, sec_speed(1.0), 0.0, 1e-3),
                     AEF_OK);
    assert_int_equal(aef_sim_set_state(&sim, x0, 0.0), AEF_OK);
    for (k = 0; k < 5000; ++k) {
        assert_int_equal(aef_sim_step(&sim, NULL), AEF_OK);
        swing = fmax(swing, fabs(aef_sim_state(&sim)[1]));
    }
    print_message("chattering: %lu switches, %lu overflowing steps of %lu, "
                  "largest |alpha| %.2e rad ((P/I) h^2 = %.2e)\n", sim.switches,
                  sim.switch_overflows, sim.steps, swing, 50.0 / sec.M[3] * 1e-6);
    assert_true(sim.switch_overflows > 0);
    assert_work_bounded(&sim);
    for (k = 0; k < 6; ++k) {
        assert_true(isfinite(aef_sim_state(&sim)[k]));
    }
    assert_true(swing < 2.0 * 50.0 / sec.M[3] * 1e-6);
}

/*
 * Sticking at a gap edge: the pitch (plunge decoupled, no aerodynamics,
 * no damping) starts at rest on the upper threshold with a root moment M
 * pushing it into contact. It swings about delta + M/K and returns to the
 * threshold with zero rate every period: each return is a tangential
 * touch of the edge that rounding decides. The motion follows the exact
 * alpha = delta + (M/K)(1 - cos omega t), and the work stays bounded.
 */
static void test_sticking_at_gap_edge(void **state)
{
    aef_section_params_t p;
    const double moment = 2.0, u[2] = {2.0, 0.0};
    double x0[6] = {0.0, SEC_DELTA, 0.0, 0.0, 0.0, 0.0}, err = 0.0, amp, omega;
    unsigned k;
    (void)state;
    aef_section_params_default(&p);
    p.freeplay = SEC_DELTA;
    p.x_alpha = 0.0;
    p.zeta_h = p.zeta_alpha = 0.0;
    assert_int_equal(aef_section_build(&p, &sec), AEF_OK);
    assert_true(sec.B[2] == 1.0); /* input 0: the moment on the pitch */
    amp = moment / sec.joint_k[0];
    omega = sqrt(sec.joint_k[0] / sec.M[3]);
    assert_int_equal(aef_sim_init(&sim, &sec.model, sec_speed(1.0), 0.0, 1e-3),
                     AEF_OK);
    assert_int_equal(aef_sim_set_state(&sim, x0, 0.0), AEF_OK);
    for (k = 0; k < 20000; ++k) {
        assert_int_equal(aef_sim_step(&sim, u), AEF_OK);
        err = fmax(err, fabs(aef_sim_state(&sim)[1] - SEC_DELTA -
                             amp * (1.0 - cos(omega * sim.t))));
    }
    print_message("sticking: %lu switches in %lu steps (%lu overflowing), "
                  "error %.2e of the swing %.2e\n", sim.switches, sim.steps,
                  sim.switch_overflows, err, 2.0 * amp);
    assert_work_bounded(&sim);
    /* a touch of the edge lasts at most the sqrt of rounding: no force
     * acts on the pitch in the gap, so an excursion there of a rounding's
     * depth changes nothing measurable; 1e-9 of the swing is the
     * trajectory's rounding over 250 periods */
    assert_true(err < 1e-9 * 2.0 * amp);
}

static void test_divergence_guard(void **state)
{
    double x0[6] = {0.0, 0.01, 0.0, 0.0, 0.0, 0.0}, kept[6], eps;
    unsigned k;
    aef_status_t st = AEF_OK;
    (void)state;
    section(-1.0);
    /* above the flutter speed (U* 6.2851): grows until the bound */
    assert_int_equal(aef_sim_init(&sim, &sec.model, sec_speed(7.0), SEC_RHO, 1e-3),
                     AEF_OK);
    assert_int_equal(aef_sim_set_state(&sim, x0, 0.0), AEF_OK);
    assert_int_equal(aef_sim_set_bounds(&sim, 0.0, 0.5), AEF_OK);
    for (k = 0; k < 200000 && st == AEF_OK; ++k) {
        st = aef_sim_step(&sim, NULL);
    }
    assert_int_equal(st, AEF_DIVERGED);
    memcpy(kept, aef_sim_state(&sim), sizeof kept);
    assert_int_equal(aef_sim_step(&sim, NULL), AEF_DIVERGED);
    assert_memory_equal(kept, aef_sim_state(&sim), sizeof kept); /* kept for inspection */
    assert_int_equal(aef_sim_set_state(&sim, x0, 0.0), AEF_OK);
    assert_int_equal(aef_sim_step(&sim, NULL), AEF_OK);
    /* joint bound */
    section(SEC_DELTA);
    assert_int_equal(aef_sim_init(&sim, &sec.model, sec_speed(5.099), SEC_RHO, 1e-3),
                     AEF_OK);
    assert_int_equal(aef_sim_set_state(&sim, x0, 0.0), AEF_OK);
    assert_int_equal(aef_sim_set_bounds(&sim, 0.02, 0.0), AEF_OK);
    st = AEF_OK;
    for (k = 0; k < 200000 && st == AEF_OK; ++k) {
        st = aef_sim_step(&sim, NULL);
    }
    assert_int_equal(st, AEF_DIVERGED); /* LCO 0.0455 rad > 0.02 */
    assert_int_equal(aef_sim_joint(&sim, 0, &eps), AEF_OK);
    assert_true(fabs(eps) > 0.02);
}

static void test_bad_inputs(void **state)
{
    double x0[6] = {0.0, 0.01, 0.0, 0.0, 0.0, 0.0}, kept[6], u[2] = {0.0, 0.0};
    double bad[6] = {0.0, (double)NAN, 0.0, 0.0, 0.0, 0.0}, theta;
    (void)state;
    section(SEC_DELTA);
    assert_int_equal(aef_sim_init(&sim, &sec.model, sec_speed(5.0), SEC_RHO, 1e-3),
                     AEF_OK);
    assert_int_equal(aef_sim_set_state(&sim, x0, 0.0), AEF_OK);
    memcpy(kept, aef_sim_state(&sim), sizeof kept);
    u[0] = (double)NAN;
    assert_int_equal(aef_sim_step(&sim, u), AEF_ERR_NONFINITE);
    u[0] = (double)INFINITY;
    assert_int_equal(aef_sim_step(&sim, u), AEF_ERR_NONFINITE);
    assert_memory_equal(kept, aef_sim_state(&sim), sizeof kept);
    assert_int_equal(aef_sim_set_state(&sim, bad, 0.0), AEF_ERR_NONFINITE);
    assert_int_equal(aef_sim_set_bounds(&sim, -1.0, 0.0), AEF_ERR_RANGE);
    assert_int_equal(aef_sim_init(&sim, &sec.model, sec_speed(5.0), SEC_RHO, 0.0),
                     AEF_ERR_RANGE);
    assert_int_equal(aef_sim_step(&sim, NULL), AEF_ERR_RANGE); /* not ready */
    assert_int_equal(aef_sim_init(&sim, &sec.model, -1.0, SEC_RHO, 1e-3),
                     AEF_ERR_RANGE);
    assert_int_equal(aef_sim_init(&sim, &sec.model, sec_speed(5.0), SEC_RHO,
                                  (double)NAN),
                     AEF_ERR_NONFINITE);
    assert_int_equal(aef_sim_init(&sim, &sec.model, sec_speed(5.0), SEC_RHO, 1e-3),
                     AEF_OK);
    assert_int_equal(aef_sim_joint(&sim, 1, &theta), AEF_ERR_RANGE);
    assert_int_equal(aef_sim_root_pitch(&sim, NULL), AEF_ERR_NULL);
}

/* Changing the condition keeps the state and equals a fresh start there. */
/* `sim` on the freeplay section at U* 4, 300 steps of 1 ms into a motion
 * through the gap: where the condition-change tests start. */
static void section_in_motion(void)
{
    const double x0[6] = {0.001, 0.02, 0.0, 0.1, 0.0, 0.0};
    unsigned k;
    section(SEC_DELTA);
    assert_int_equal(aef_sim_init(&sim, &sec.model, sec_speed(4.0), SEC_RHO, 1e-3),
                     AEF_OK);
    assert_int_equal(aef_sim_set_state(&sim, x0, 0.0), AEF_OK);
    for (k = 0; k < 300; ++k) {
        assert_int_equal(aef_sim_step(&sim, NULL), AEF_OK);
    }
}

static void test_condition_change(void **state)
{
    unsigned k;
    (void)state;
    section_in_motion();
    assert_int_equal(aef_sim_init(&sim2, &sec.model, sec_speed(5.5), 1.0, 2e-3),
                     AEF_OK);
    assert_int_equal(aef_sim_set_state(&sim2, aef_sim_state(&sim), sim.t), AEF_OK);
    assert_int_equal(aef_sim_set_condition(&sim, sec_speed(5.5), 1.0, 2e-3), AEF_OK);
    for (k = 0; k < 300; ++k) {
        assert_int_equal(aef_sim_step(&sim, NULL), AEF_OK);
        assert_int_equal(aef_sim_step(&sim2, NULL), AEF_OK);
    }
    assert_memory_equal(aef_sim_state(&sim), aef_sim_state(&sim2), 6 * sizeof(double));
    aef_assert_close(sim.t, sim2.t, 1e-15, 0.0);
}

/*
 * A condition prepared in slices while the loop runs: every slice with
 * the budget of one normal step costs at most two; the loop keeps
 * stepping on the old condition meanwhile; the bank made in slices is the
 * one aef_sim_set_condition makes at once (bit for bit), and from the
 * swap on the motion is the one of a simulator set to the new condition.
 */
static void test_prepare_in_slices(void **state)
{
    unsigned long step_work, largest = 0, slices = 0, before;
    int done = 0;
    unsigned k;
    (void)state;
    section_in_motion();
    step_work = aef_sim_step_work(&sim);
    assert_int_equal(aef_sim_prepare_run(&sim, step_work, &done), AEF_ERR_RANGE);
    assert_int_equal(aef_sim_prepare(&sim, sec_speed(5.5), 1.0, 2e-3), AEF_OK);
    while (!done) {
        before = sim.prep.work;
        assert_int_equal(aef_sim_prepare_run(&sim, step_work, &done), AEF_OK);
        largest = sim.prep.work - before > largest ? sim.prep.work - before : largest;
        ++slices;
        if (!done) { /* the loop runs on the old condition meanwhile */
            assert_int_equal(aef_sim_step(&sim, NULL), AEF_OK);
            aef_assert_close(aef_sim_active(&sim)->h, 1e-3, 0.0, 0.0);
        }
        assert_true(slices < 100000);
    }
    print_message("prepared in %lu slices of at most %lu multiply-adds (a normal "
                  "step %lu, the unit bound %lu); %lu in all\n", slices, largest,
                  step_work, AEF_SIM_UNIT_MAX(6ul, 3ul), sim.prep.work);
    assert_true(slices == sim.prep.slices);
    /* a slice stops before the unit that would pass the budget: at most
     * the budget, or one unit when a unit alone is more */
    assert_true(largest <= (step_work > AEF_SIM_UNIT_MAX(6ul, 3ul) ? step_work
                                                                 : AEF_SIM_UNIT_MAX(6ul, 3ul)));
    aef_assert_close(aef_sim_active(&sim)->h, 2e-3, 0.0, 0.0);
    /* the same condition at once, from the state at the swap */
    assert_int_equal(aef_sim_init(&sim2, &sec.model, sec_speed(5.5), 1.0, 2e-3),
                     AEF_OK);
    assert_memory_equal(aef_sim_active(&sim)->conf, aef_sim_active(&sim2)->conf,
                        sizeof aef_sim_active(&sim)->conf);
    assert_int_equal(aef_sim_set_state(&sim2, aef_sim_state(&sim), sim.t), AEF_OK);
    for (k = 0; k < 300; ++k) {
        assert_int_equal(aef_sim_step(&sim, NULL), AEF_OK);
        assert_int_equal(aef_sim_step(&sim2, NULL), AEF_OK);
    }
    assert_memory_equal(aef_sim_state(&sim), aef_sim_state(&sim2), 6 * sizeof(double));
    /* a preparation that fails leaves the old condition in force */
    assert_int_equal(aef_sim_prepare(&sim, sec_speed(5.5), 1.0, 1.0), AEF_OK);
    done = 0;
    {
        aef_status_t st = AEF_OK;
        while (st == AEF_OK && !done) {
            st = aef_sim_prepare_run(&sim, step_work, &done);
        }
        assert_int_equal(st, AEF_ERR_RANGE); /* too long a step for the grid */
    }
    aef_assert_close(aef_sim_active(&sim)->h, 2e-3, 0.0, 0.0);
    assert_int_equal(aef_sim_step(&sim, NULL), AEF_OK);
    assert_int_equal(aef_sim_prepare(&sim, -1.0, 1.0, 1e-3), AEF_ERR_RANGE);
    assert_int_equal(aef_sim_prepare(&sim, sec_speed(5.5), (double)NAN, 1e-3),
                     AEF_ERR_NONFINITE);
}

/* A second integrator: CVODE (Adams, rootfinding on the thresholds,
 * rtol 1e-12) on the same right-hand side agrees with the runtime. */
static int keep_last(double t, const double *x, void *ctx)
{
    (void)t;
    memcpy(ctx, x, 6 * sizeof(double));
    return 0;
}

static void test_agrees_with_cvode(void **state)
{
    double x0[6] = {0.0, 0.03, 0.0, 0.0, 0.0, 0.0}, last[6], scale[6] = {0};
    aef_cvode_opts_t o;
    aef_cvode_stats_t st = {0, 0, 0, 0};
    unsigned k;
    (void)state;
    section(SEC_DELTA);
    assert_int_equal(aef_sim_init(&sim, &sec.model, sec_speed(5.099), SEC_RHO, 1e-3),
                     AEF_OK);
    assert_int_equal(aef_sim_set_state(&sim, x0, 0.0), AEF_OK);
    for (k = 0; k < 5000; ++k) {
        unsigned i;
        assert_int_equal(aef_sim_step(&sim, NULL), AEF_OK);
        for (i = 0; i < 6; ++i) {
            scale[i] = fmax(scale[i], fabs(aef_sim_state(&sim)[i]));
        }
    }
    aef_cvode_opts_default(&o);
    o.rtol = 1e-12;
    o.atol = 1e-14;
    assert_int_equal(aef_cvode_sim(&sec.model, sec_speed(5.099), SEC_RHO, x0, 5.0,
                                   &o, keep_last, last, &st),
                     AEF_OK);
    print_message("CVODE: %ld steps, %ld roots over 5 s (runtime: %lu switches)\n",
                  st.steps, st.roots, sim.switches);
    assert_int_equal((unsigned long)st.roots, sim.switches);
    for (k = 0; k < 6; ++k) {
        /* CVODE's own error at rtol 1e-12 over ~70 switches: ~1e-9 of the
         * signal (bench_sim shows the amplitudes converge to 2.5e-10) */
        aef_assert_close(aef_sim_state(&sim)[k], last[k], 0.0, 1e-8 * scale[k]);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_linear_exact),
        cmocka_unit_test(test_section_freeplay_lco),
        cmocka_unit_test(test_step_size_independence),
        cmocka_unit_test(test_gap_narrower_than_step),
        cmocka_unit_test(test_graze_is_located),
        cmocka_unit_test(test_step_too_long),
        cmocka_unit_test(test_chattering_bounded),
        cmocka_unit_test(test_sticking_at_gap_edge),
        cmocka_unit_test(test_divergence_guard),
        cmocka_unit_test(test_bad_inputs),
        cmocka_unit_test(test_condition_change),
        cmocka_unit_test(test_prepare_in_slices),
        cmocka_unit_test(test_agrees_with_cvode),
    };
    return cmocka_run_group_tests_name("sim", tests, NULL, NULL);
}
