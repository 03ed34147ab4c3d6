/*
 * Tests of the state estimator (src/rt/estimator.c) on the typical
 * section (b 0.5 m, omega_alpha 50 rad/s: U = U* 25 m/s):
 * - linear: its gains against the plain Riccati recursion on the
 *   transition and output matrices taken from the simulator and the
 *   sensors by unit states (a second method: no doubling, no row algebra);
 *   and, on a truth driven by the process noise the filter assumes and
 *   measured with the noise it assumes, the empirical variance of its
 *   errors against the variances it reports;
 * - with pitch freeplay in a limit cycle, fed only the accelerometer: the
 *   joint deflection, which it does not measure, tracked from a zero
 *   start, with NaN and out-of-range samples skipped on the way;
 * - bad arguments.
 */
#include "aef_test.h"

#include <math.h>
#include <string.h>

#include "aefin/rt/estimator.h"
#include "aefin/rt/sensors.h"
#include "aefin/rt/sim.h"
#include "aefin/aero/typical_section.h"
#include "est_track.h"
#include "section_case.h"

#define NX AEF_MAX_STATES
#define RHO 1.225
#define H 0.005

static aef_section_t sec;
static aef_sim_t truth, fsim;
static aef_est_t est;
static aef_est_ws_t ws;

static unsigned long seed = 2027ul;

/* C (rows: the outputs in mask) and Phi from the runtime by unit states:
 * the outputs of e_j, and one step from e_j (linear model, no input). */
static unsigned unit_matrices(unsigned mask, double *c, double *phi)
{
    const unsigned nx = aef_sim_active(&fsim)->ssm.nx;
    double x[NX], y[AEF_MAX_SENSORS];
    unsigned i, j, nm = 0;
    for (j = 0; j < nx; ++j) {
        memset(x, 0, sizeof x);
        x[j] = 1.0;
        assert_int_equal(aef_sensors_eval(&aef_sim_active(&fsim)->ssm, x, NULL, y), AEF_OK);
        for (i = 0, nm = 0; i < sec.model.n_y; ++i) {
            if ((mask >> i) & 1u) {
                c[nm++ * nx + j] = y[i];
            }
        }
        assert_int_equal(aef_sim_set_state(&fsim, x, 0.0), AEF_OK);
        assert_int_equal(aef_sim_step(&fsim, NULL), AEF_OK);
        for (i = 0; i < nx; ++i) {
            phi[i * nx + j] = aef_sim_state(&fsim)[i];
        }
    }
    return nm;
}

/* The filter's gain by the plain recursion P <- Phi P Phi^T - Phi P C^T
 * (C P C^T + R)^-1 C P Phi^T + Q from P = Q, to a relative change of 1e-13
 * (nm <= 2), P made symmetric after each step (the plain form loses its
 * symmetry to rounding and, with two outputs, then diverges). */
static void recursion_gain(unsigned nx, unsigned nm, const double *c, const double *phi,
                           const double *r, double qacc, double *gain, unsigned *iters)
{
    static double p[NX * NX], q[NX * NX], t[NX * NX], pn[NX * NX];
    double pc[NX * 2], s[4], si[4], det;
    const unsigned n = nx == 6 ? 2u : 0u; /* the linear section: 2 DOFs, 2 lags */
    unsigned i, j, k, l, it;
    assert_int_equal(n, 2u);
    memset(q, 0, sizeof q);
    for (i = 0; i < n; ++i) {
        q[i * nx + i] = qacc * H * H * H / 3.0;
        q[i * nx + n + i] = q[(n + i) * nx + i] = qacc * H * H / 2.0;
        q[(n + i) * nx + n + i] = qacc * H;
    }
    memcpy(p, q, sizeof p);
    for (it = 0; it < 2000000u; ++it) {
        double change = 0.0, big = 0.0;
        /* the gain's pieces at the prior P: pc = P C^T, S = C P C^T + R */
        for (i = 0; i < nx; ++i) {
            for (k = 0; k < nm; ++k) {
                double v = 0.0;
                for (j = 0; j < nx; ++j) {
                    v += p[i * nx + j] * c[k * nx + j];
                }
                pc[i * nm + k] = v;
            }
        }
        for (k = 0; k < nm; ++k) {
            for (l = 0; l < nm; ++l) {
                double v = k == l ? r[k] : 0.0;
                for (i = 0; i < nx; ++i) {
                    v += c[k * nx + i] * pc[i * nm + l];
                }
                s[k * nm + l] = v;
            }
        }
        if (nm == 1) {
            si[0] = 1.0 / s[0];
        } else {
            det = s[0] * s[3] - s[1] * s[2];
            si[0] = s[3] / det;
            si[1] = -s[1] / det;
            si[2] = -s[2] / det;
            si[3] = s[0] / det;
        }
        for (i = 0; i < nx; ++i) { /* gain = pc S^-1; t = P+ = P - gain pc^T */
            for (k = 0; k < nm; ++k) {
                double v = 0.0;
                for (l = 0; l < nm; ++l) {
                    v += pc[i * nm + l] * si[l * nm + k];
                }
                gain[i * nm + k] = v;
            }
        }
        for (i = 0; i < nx; ++i) {
            for (j = 0; j < nx; ++j) {
                double v = p[i * nx + j];
                for (k = 0; k < nm; ++k) {
                    v -= gain[i * nm + k] * pc[j * nm + k];
                }
                t[i * nx + j] = v;
            }
        }
        for (i = 0; i < nx; ++i) { /* pn = Phi P+ Phi^T + Q */
            for (j = 0; j < nx; ++j) {
                double v = q[i * nx + j];
                for (k = 0; k < nx; ++k) {
                    for (l = 0; l < nx; ++l) {
                        v += phi[i * nx + k] * t[k * nx + l] * phi[j * nx + l];
                    }
                }
                pn[i * nx + j] = v;
            }
        }
        for (i = 0; i < nx * nx; ++i) {
            change = fmax(change, fabs(pn[i] - p[i]));
            big = fmax(big, fabs(pn[i]));
        }
        for (i = 0; i < nx; ++i) { /* symmetric to rounding */
            for (j = 0; j < nx; ++j) {
                p[i * nx + j] = 0.5 * (pn[i * nx + j] + pn[j * nx + i]);
            }
        }
        if (change <= 1e-13 * big) {
            break;
        }
    }
    *iters = it;
    assert_true(it < 2000000u);
}

/* The gains at 0.5 U_f against the recursion's, with the accelerometer
 * alone (noise 0.1 m/s^2) and with the encoder too (1e-3 rad): the same
 * fixed point, so they agree to what the recursion's stopping rule leaves
 * (its contraction near 0.9 a step: 1e-13 / 0.1, times the gain's
 * conditioning; measured 7e-14 and 2e-12 of the largest entry, so 1e-9
 * keeps two orders of magnitude); the doubling takes about ten steps
 * where the recursion takes about three hundred. */
static void test_gains_against_recursion(void **state)
{
    static const unsigned masks[2] = {1u, 3u};
    static double c[2 * NX], phi[NX * NX], gain[NX * 2];
    const double r[3] = {0.01, 1e-6, 1.0}, qacc = 1.0;
    unsigned m, i, nx, nm, iters;
    (void)state;
    aef_test_section(&sec, -1.0);
    assert_int_equal(aef_sim_init(&fsim, &sec.model, 0.5 * 6.2851 * 25.0, RHO, H), AEF_OK);
    nx = aef_sim_active(&fsim)->ssm.nx;
    for (m = 0; m < 2; ++m) {
        double rr[2], err = 0.0, big = 0.0;
        nm = unit_matrices(masks[m], c, phi);
        for (i = 0; i < nm; ++i) {
            rr[i] = r[i];
        }
        recursion_gain(nx, nm, c, phi, rr, qacc, gain, &iters);
        assert_int_equal(aef_est_init(&est, &fsim, masks[m], r, NULL, qacc, &ws), AEF_OK);
        assert_int_equal(est.nm, nm);
        for (i = 0; i < nx * nm; ++i) {
            err = fmax(err, fabs(est.gain[0][i] - gain[i]));
            big = fmax(big, fabs(gain[i]));
        }
        print_message("mask %u: doubling %u steps, recursion %u; gain difference %.2e of %.2e\n",
                      masks[m], est.iters[0], iters, err, big);
        assert_true(err <= 1e-9 * big);
        assert_true(est.iters[0] < 20u && iters > 20u * est.iters[0]);
    }
}

/* Mean of x over batches, and its standard error from the batch means. */
typedef struct batches {
    double sum, bsum, bsq;
    unsigned k, nb, len;
} batches_t;

static void batch_add(batches_t *b, double x)
{
    b->sum += x;
    if (++b->k == b->len) {
        const double m = b->sum / b->len;
        b->bsum += m;
        b->bsq += m * m;
        b->sum = 0.0;
        b->k = 0;
        ++b->nb;
    }
}

static double batch_mean(const batches_t *b, double *se)
{
    const double m = b->bsum / b->nb;
    *se = sqrt((b->bsq / b->nb - m * m) / (b->nb - 1));
    return m;
}

/* A truth driven by the assumed process noise, measured with the assumed
 * noise (accelerometer 0.1 m/s^2; the encoder is not used), at 0.5 U_f:
 * the squared errors of the estimate's pitch and acceleration, averaged
 * over 200 batches of 10 s (each many correlation times of the error, the
 * slowest mode decaying in about 0.4 s), against the variances the filter
 * reports. The bound is 4 standard errors of the batch means (a
 * two-sided chance of about 6e-5 for a correct filter); that the standard
 * error is a few per cent of the variance makes it a sharp one. */
static void test_linear_consistency(void **state)
{
    const double r[3] = {0.01, 1.0, 1.0}, sd[3] = {0.1, 0.0, 0.0}, qacc = 1.0;
    double y[AEF_MAX_SENSORS], x0[NX] = {0.0};
    batches_t ba = {0.0, 0.0, 0.0, 0, 0, 2000}, bp = ba;
    double va, vp, sea, sep, ma, mp, yt[AEF_MAX_SENSORS];
    unsigned k, i;
    (void)state;
    aef_test_section(&sec, -1.0);
    assert_int_equal(aef_sim_init(&truth, &sec.model, 0.5 * 6.2851 * 25.0, RHO, H), AEF_OK);
    assert_int_equal(aef_sim_init(&fsim, &sec.model, 0.5 * 6.2851 * 25.0, RHO, H), AEF_OK);
    assert_int_equal(aef_sim_set_state(&truth, x0, 0.0), AEF_OK);
    assert_int_equal(aef_sim_set_state(&fsim, x0, 0.0), AEF_OK);
    assert_int_equal(aef_est_init(&est, &fsim, 1u, r, NULL, qacc, &ws), AEF_OK);
    for (k = 0; k < 2000u + 400000u; ++k) {
        double ye[AEF_MAX_SENSORS];
        assert_int_equal(aef_sim_step(&truth, NULL), AEF_OK);
        assert_int_equal(est_track_kick(&truth, qacc, H, &seed), AEF_OK);
        assert_int_equal(est_track_measure(&truth, sd, &seed, y), AEF_OK);
        assert_int_equal(aef_est_step(&est, NULL, y), AEF_OK);
        if (k < 2000u) {
            continue; /* the filter's start */
        }
        assert_int_equal(aef_sensors_eval(&aef_sim_active(&truth)->ssm, aef_sim_state(&truth),
                                          NULL, yt),
                         AEF_OK);
        for (i = 0; i < 2; ++i) {
            assert_int_equal(aef_est_output(&est, i, &ye[i], NULL), AEF_OK);
        }
        batch_add(&ba, (ye[0] - yt[0]) * (ye[0] - yt[0]));
        batch_add(&bp, (ye[1] - yt[1]) * (ye[1] - yt[1]));
    }
    assert_int_equal(aef_est_output(&est, 0, NULL, &va), AEF_OK);
    assert_int_equal(aef_est_output(&est, 1, NULL, &vp), AEF_OK);
    ma = batch_mean(&ba, &sea);
    mp = batch_mean(&bp, &sep);
    print_message("acceleration error variance %.4e (se %.1e), filter %.4e\n", ma, sea, va);
    print_message("pitch error variance %.4e (se %.1e), filter %.4e\n", mp, sep, vp);
    assert_true(sea < 0.05 * va && sep < 0.05 * vp);
    aef_assert_close(ma, va, 0.0, 4.0 * sea);
    aef_assert_close(mp, vp, 0.0, 4.0 * sep);
    assert_int_equal(est.steps, 402000ul);
    assert_int_equal(est.skipped, 0ul);
}

/* The freeplay scenario (tests/gen/est_track.h): the joint deflection
 * reconstructed from the accelerometer alone, from a zero start, with bad
 * samples skipped. 3 % of the amplitude: the 5 % budget for the
 * amplitude less room for what the monitor adds. Measured 0.2 %, and the
 * filter's own standard deviation 0.3 % (the assumed drift in the gap,
 * est.rho: an over-estimate, estimator.h). */
static void test_freeplay_tracking(void **state)
{
    est_track_t res;
    (void)state;
    aef_test_section(&sec, EST_TRACK_DELTA);
    assert_int_equal(est_track_run(&sec.model, &truth, &fsim, &est, &ws, &res), AEF_OK);
    print_message("joint: amplitude %.3f half-gaps, estimate's rms error %.4f of it (filter's "
                  "own rms %.4f); memory factor %.6f\n",
                  res.amp / EST_TRACK_DELTA, res.rms_err / res.amp, res.rms_sd / res.amp,
                  est.rho);
    assert_int_equal(est.nm, 1u); /* the joint output is never measured */
    assert_int_equal(est.nconf, 2u);
    assert_true(res.amp > 4.0 * EST_TRACK_DELTA && res.amp < 5.0 * EST_TRACK_DELTA);
    assert_true(res.rms_err < 0.03 * res.amp);
    assert_int_equal(res.bad_status, 0u);
    assert_int_equal(est.skipped, res.fed_bad);
}

/* The gains in slices while the loop runs, after a condition change of
 * the simulator's own slices (0.5 to 0.6 U_f, freeplay: two
 * configurations): every slice within its budget (a normal step's work)
 * plus one unit; the previous gains in force until the last slice; then
 * the same gains, to the bit, as at once at the new condition (the same
 * operations in the same order). A change begun again under it is
 * refused. */
static void test_gains_in_slices(void **state)
{
    static aef_est_t once;
    const double r[3] = {0.01, 1e-6, 1.0};
    double y[3] = {0.0, 0.0, 0.0}, old;
    unsigned long budget, worst = 0, slices = 0;
    int done = 0;
    (void)state;
    aef_test_section(&sec, 0.01);
    assert_int_equal(aef_sim_init(&fsim, &sec.model, 0.6 * 6.2851 * 25.0, RHO, H), AEF_OK);
    assert_int_equal(aef_est_init(&once, &fsim, 3u, r, NULL, 1.0, &ws), AEF_OK);
    assert_int_equal(aef_sim_init(&fsim, &sec.model, 0.5 * 6.2851 * 25.0, RHO, H), AEF_OK);
    assert_int_equal(aef_est_init(&est, &fsim, 3u, r, NULL, 1.0, &ws), AEF_OK);
    old = est.gain[1][0];
    assert_true(old != once.gain[1][0]);
    assert_int_equal(aef_sim_prepare(&fsim, 0.6 * 6.2851 * 25.0, RHO, H), AEF_OK);
    while (!done) {
        assert_int_equal(aef_est_step(&est, NULL, y), AEF_OK);
        assert_int_equal(aef_sim_prepare_run(&fsim, aef_sim_step_work(&fsim), &done), AEF_OK);
    }
    assert_int_equal(aef_est_gains_run(&est, &ws, 100, &done), AEF_ERR_RANGE); /* none */
    budget = aef_sim_step_work(&fsim);
    assert_int_equal(aef_est_gains_begin(&est, &ws), AEF_OK);
    for (done = 0; !done; ++slices) {
        const unsigned long w0 = ws.work;
        assert_true(est.gain[1][0] == old); /* the old gains until the end */
        assert_int_equal(aef_est_step(&est, NULL, y), AEF_OK);
        assert_int_equal(aef_est_gains_run(&est, &ws, budget, &done), AEF_OK);
        worst = ws.work - w0 > worst ? ws.work - w0 : worst;
    }
    print_message("gains in %lu slices of budget %lu (a step's work): %lu multiply-adds, "
                  "largest slice %lu (unit max %lu)\n",
                  slices, budget, ws.work, worst, AEF_EST_UNIT_MAX(est.nx, est.nm));
    assert_true(worst <= budget + AEF_EST_UNIT_MAX(est.nx, est.nm));
    assert_memory_equal(est.gain, once.gain, sizeof est.gain);
    assert_memory_equal(est.var_y, once.var_y, sizeof est.var_y);
    assert_memory_equal(est.var_j, once.var_j, sizeof est.var_j);
    /* begun, then the simulator's condition changes under it */
    assert_int_equal(aef_est_gains_begin(&est, &ws), AEF_OK);
    assert_int_equal(aef_est_gains_run(&est, &ws, budget, &done), AEF_OK);
    assert_int_equal(aef_sim_set_condition(&fsim, 0.5 * 6.2851 * 25.0, RHO, H), AEF_OK);
    assert_int_equal(aef_est_gains_run(&est, &ws, budget, &done), AEF_ERR_RANGE);
    assert_int_equal(aef_est_gains_run(NULL, &ws, budget, &done), AEF_ERR_NULL);
    assert_int_equal(aef_est_gains_run(&est, &ws, budget, NULL), AEF_ERR_NULL);
    assert_int_equal(aef_est_gains_begin(NULL, &ws), AEF_ERR_NULL);
}

/* A failed sensor left out: aef_est_exclude skips its samples at once
 * (no status) and the gains without it equal, to the bit, those of an
 * estimator made without it; taking it back restores the first gains. */
static void test_exclude(void **state)
{
    static aef_est_t ref;
    const double r[3] = {0.01, 1e-6, 1.0};
    double y[3] = {0.0, (double)NAN, 0.0};
    (void)state;
    aef_test_section(&sec, 0.01);
    assert_int_equal(aef_sim_init(&fsim, &sec.model, 0.5 * 6.2851 * 25.0, RHO, H), AEF_OK);
    assert_int_equal(aef_est_init(&ref, &fsim, 1u, r, NULL, 1.0, &ws), AEF_OK);
    assert_int_equal(aef_est_init(&est, &fsim, 3u, r, NULL, 1.0, &ws), AEF_OK);
    assert_int_equal(est.nm, 2u);
    assert_int_equal(aef_est_step(&est, NULL, y), AEF_ERR_NONFINITE); /* the encoder's NaN */
    assert_int_equal(aef_est_exclude(&est, &ws, 2u), AEF_OK);
    assert_int_equal(aef_est_step(&est, NULL, y), AEF_OK); /* excluded: not a bad sample */
    assert_int_equal(est.nm, 2u);                           /* until the gains are done */
    assert_int_equal(aef_est_gains(&est, &ws), AEF_OK);
    assert_int_equal(est.nm, 1u);
    assert_memory_equal(est.gain[0], ref.gain[0], est.nx * sizeof est.gain[0][0]);
    assert_memory_equal(est.gain[1], ref.gain[1], est.nx * sizeof est.gain[0][0]);
    assert_int_equal(aef_est_step(&est, NULL, y), AEF_OK);
    assert_int_equal(aef_est_exclude(&est, &ws, 3u), AEF_ERR_RANGE); /* nothing left */
    assert_int_equal(est.exclude, 2u);
    assert_int_equal(aef_est_exclude(&est, &ws, 0u), AEF_OK);
    assert_int_equal(aef_est_gains(&est, &ws), AEF_OK);
    assert_int_equal(est.nm, 2u);
    assert_int_equal(aef_est_exclude(NULL, &ws, 0u), AEF_ERR_NULL);
}

static void test_bad_arguments(void **state)
{
    const double r[3] = {0.01, 1.0, 1.0}, bad_r[3] = {0.0, 1.0, 1.0},
                 neg[3] = {-1.0, 0.0, 0.0}, nan_r[3] = {(double)NAN, 1.0, 1.0};
    double y[3] = {0.0, 0.0, 0.0}, e, v;
    (void)state;
    aef_test_section(&sec, 0.01);
    assert_int_equal(aef_sim_init(&fsim, &sec.model, 5.099 * 25.0, RHO, H), AEF_OK);
    assert_int_equal(aef_est_init(NULL, &fsim, 1u, r, NULL, 1.0, &ws), AEF_ERR_NULL);
    assert_int_equal(aef_est_init(&est, NULL, 1u, r, NULL, 1.0, &ws), AEF_ERR_NULL);
    assert_int_equal(aef_est_init(&est, &fsim, 1u, NULL, NULL, 1.0, &ws), AEF_ERR_NULL);
    assert_int_equal(aef_est_init(&est, &fsim, 1u, r, NULL, 1.0, NULL), AEF_ERR_NULL);
    assert_int_equal(aef_est_init(&est, &fsim, 0u, r, NULL, 1.0, &ws), AEF_ERR_RANGE);
    assert_int_equal(aef_est_init(&est, &fsim, 4u, r, NULL, 1.0, &ws),
                     AEF_ERR_RANGE); /* the joint alone: nothing measured */
    assert_int_equal(aef_est_init(&est, &fsim, 8u, r, NULL, 1.0, &ws),
                     AEF_ERR_RANGE); /* no output 3 */
    assert_int_equal(aef_est_init(&est, &fsim, 1u, bad_r, NULL, 1.0, &ws), AEF_ERR_RANGE);
    assert_int_equal(aef_est_init(&est, &fsim, 1u, nan_r, NULL, 1.0, &ws), AEF_ERR_NONFINITE);
    assert_int_equal(aef_est_init(&est, &fsim, 1u, r, neg, 1.0, &ws), AEF_ERR_RANGE);
    assert_int_equal(aef_est_init(&est, &fsim, 1u, r, NULL, 0.0, &ws), AEF_ERR_RANGE);
    assert_int_equal(aef_est_init(&est, &fsim, 1u, r, NULL, (double)NAN, &ws),
                     AEF_ERR_NONFINITE);
    assert_int_equal(aef_est_init(&est, &fsim, 3u, r, NULL, 1.0, &ws), AEF_OK);
    assert_int_equal(aef_est_step(NULL, NULL, y), AEF_ERR_NULL);
    assert_int_equal(aef_est_step(&est, NULL, NULL), AEF_ERR_NULL);
    assert_int_equal(aef_est_step(&est, NULL, y), AEF_OK);
    assert_int_equal(aef_est_joint(&est, 1, &e, &v), AEF_ERR_RANGE);
    assert_int_equal(aef_est_joint(NULL, 0, &e, &v), AEF_ERR_NULL);
    assert_int_equal(aef_est_output(&est, 3, &e, &v), AEF_ERR_RANGE);
    assert_int_equal(aef_est_output(NULL, 0, &e, &v), AEF_ERR_NULL);
    assert_int_equal(aef_est_joint(&est, 0, NULL, NULL), AEF_OK);
    /* gains lost (a failed recomputation): the step refuses until they are
     * formed again */
    assert_int_equal(aef_est_gains(NULL, &ws), AEF_ERR_NULL);
    assert_int_equal(aef_est_gains(&est, NULL), AEF_ERR_NULL);
    est.ready = 0;
    assert_int_equal(aef_est_step(&est, NULL, y), AEF_ERR_RANGE);
    assert_int_equal(aef_est_gains(&est, &ws), AEF_OK);
    assert_int_equal(aef_est_step(&est, NULL, y), AEF_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_gains_against_recursion),
        cmocka_unit_test(test_linear_consistency),
        cmocka_unit_test(test_freeplay_tracking),
        cmocka_unit_test(test_gains_in_slices),
        cmocka_unit_test(test_exclude),
        cmocka_unit_test(test_bad_arguments),
    };
    return cmocka_run_group_tests_name("estimator", tests, NULL, NULL);
}
