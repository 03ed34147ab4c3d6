/*
 * Tests of `aefin sim` (tools/cmd_sim.c) on the typical section with
 * Jones' aerodynamics and pitch freeplay (half-gap 0.01 rad; b = 0.5 m,
 * omega_alpha = 50 rad/s: U = 25 U/(b omega_alpha) m/s), the table the
 * build writes (tests/gen/gen_tables.c):
 * - CVODE reproduces the published symmetric LCO at U/(b omega_alpha) =
 *   5.099: amplitude 4.5530 half-gaps, omega/omega_alpha = 0.4432, within
 *   0.05 %; the runtime agrees with CVODE within 0.2 % in amplitude and
 *   0.05 % in frequency (the figures);
 * - the classification finds decay below the LCO range (U/(b omega_alpha)
 *   = 1) and divergence above the linear flutter speed (7 > 6.2566).
 * - the bundled fin on its root spring with freeplay (modes and fit from
 *   build/gen/fin, the tables the build makes for the embedded image), and
 *   held by its actuator: over a sweep of the latter's clean cycles the
 *   two integrators within 0.5 % in amplitude and 0.1 % in frequency; on
 *   the former (whose motion is richer: quasi-periodic, period 3 to 6, a
 *   jump to a 116 Hz cycle near 360 m/s) a runtime sweep, oscillating at
 *   every speed below the linear flutter speed, its amplitudes against the
 *   describing-function branch of `aefin lco` (K_theta with freeplay), the
 *   difference printed.
 * Arguments (test_cmd_sim.args): the built aefin and the generated-tables
 * directory (section_fp.blob, fin/).
 */
#include "aef_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "aefin/csv.h"
#include "csv_cell.h"
#include "aefin/lco_extract.h"

#define PI_ 3.14159265358979323846

static const char *aefin, *gen;
static char blob[200];
static char dir[64];

/* summary.csv of a run at U/(b omega_alpha) = s with integrator integ */
static void run_at(double s, const char *integ, const char *sub, char *summary, size_t len)
{
    char args[512], out[8192];
    snprintf(args, sizeof args, "--quiet sim %s --speed %.17g --time 60 --integrator %s -o %s/%s",
             blob, 25.0 * s, integ, dir, sub);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    snprintf(summary, len, "%s/%s/summary.csv", dir, sub);
}

static void test_published_lco(void **state)
{
    char path[160];
    double a_rt, f_rt, a_cv, f_cv;
    (void)state;
    run_at(5.099, "both", "lco", path, sizeof path);
    assert_true(aef_test_csv_cell(path, "motion", 0) == AEF_MOTION_LCO && aef_test_csv_cell(path, "period", 0) == 1.0);
    assert_true(aef_test_csv_cell(path, "motion", 1) == AEF_MOTION_LCO);
    a_rt = aef_test_csv_cell(path, "amplitude", 0);
    f_rt = aef_test_csv_cell(path, "frequency", 0);
    a_cv = aef_test_csv_cell(path, "amplitude", 1);
    f_cv = aef_test_csv_cell(path, "frequency", 1);
    print_message("section LCO at 5.099: CVODE %.5f delta, w/w_a %.5f; runtime %.5f, %.5f "
                  "(published 4.5530, 0.4432)\n",
                  a_cv, f_cv * 6.283185307179586 / 50.0, a_rt, f_rt * 6.283185307179586 / 50.0);
    aef_assert_close(a_cv, 4.5530, 5e-4, 0.0);
    aef_assert_close(f_cv * 6.283185307179586 / 50.0, 0.4432, 5e-4, 0.0);
    aef_assert_close(a_rt, a_cv, 2e-3, 0.0);
    aef_assert_close(f_rt, f_cv, 5e-4, 0.0);
    /* a symmetric cycle */
    assert_true(fabs(aef_test_csv_cell(path, "bias", 1)) < 1e-6);
    snprintf(path, sizeof path, "%s/lco/runtime.csv", dir);
    assert_int_equal(access(path, R_OK), 0);
    snprintf(path, sizeof path, "%s/lco/poincare_cvode.csv", dir);
    aef_assert_close(aef_test_csv_cell(path, "max", 10), a_cv, 1e-3, 0.0); /* the section: y' = 0 at the top */
    {
        /* CVODE's BDF gives the same cycle; so does a start at rest in the
         * gap kicked by a root moment impulse (the cycle attracts) */
        char args[512], out[8192];
        snprintf(args, sizeof args,
                 "--quiet sim %s --speed 127.475 --time 60 --integrator cvode --bdf -o %s/bdf",
                 blob, dir);
        assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
        snprintf(path, sizeof path, "%s/bdf/summary.csv", dir);
        aef_assert_close(aef_test_csv_cell(path, "amplitude", 0), a_cv, 1e-6, 0.0);
        snprintf(args, sizeof args,
                 "--quiet sim %s --speed 127.475 --time 60 --joint 0 --impulse 5 -o %s/kick",
                 blob, dir);
        assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
        snprintf(path, sizeof path, "%s/kick/summary.csv", dir);
        assert_true(aef_test_csv_cell(path, "motion", 0) == AEF_MOTION_LCO);
        aef_assert_close(aef_test_csv_cell(path, "amplitude", 0), a_cv, 2e-3, 0.0);
    }
}

static void test_classes(void **state)
{
    char path[160];
    (void)state;
    run_at(1.0, "runtime", "low", path, sizeof path);
    assert_true(aef_test_csv_cell(path, "motion", 0) == AEF_MOTION_DECAYING);
    run_at(7.0, "runtime", "high", path, sizeof path);
    assert_true(aef_test_csv_cell(path, "motion", 0) == AEF_MOTION_DIVERGING);
    {
        /* a forced response: a 2 Hz, 20 N m root moment at U/(b w_a) = 1
         * from rest in the gap; both integrators follow the forcing's
         * frequency and agree on the amplitude (the runtime holds each
         * step's midpoint input, CVODE follows it continuously: O(h^2)) */
        char in[128], args[512], out[8192];
        FILE *fp;
        unsigned i;
        snprintf(in, sizeof in, "%s/moment.csv", dir);
        fp = fopen(in, "w");
        assert_non_null(fp);
        fputs("t,u1\n", fp);
        for (i = 0; i <= 6000; ++i) {
            fprintf(fp, "%.6f,%.12f\n", 0.005 * i, 20.0 * sin(2.0 * PI_ * 2.0 * 0.005 * i));
        }
        fclose(fp);
        snprintf(args, sizeof args,
                 "--quiet sim %s --speed 25 --time 30 --joint 0 --input %s --integrator both -o "
                 "%s/forced",
                 blob, in, dir);
        assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
        snprintf(path, sizeof path, "%s/forced/summary.csv", dir);
        print_message("forced: runtime %.5f delta at %.5f Hz, CVODE %.5f at %.5f Hz\n",
                      aef_test_csv_cell(path, "amplitude", 0), aef_test_csv_cell(path, "frequency", 0),
                      aef_test_csv_cell(path, "amplitude", 1), aef_test_csv_cell(path, "frequency", 1));
        aef_assert_close(aef_test_csv_cell(path, "frequency", 1), 2.0, 1e-3, 0.0);
        aef_assert_close(aef_test_csv_cell(path, "amplitude", 0), aef_test_csv_cell(path, "amplitude", 1), 5e-3, 0.0);
    }
}

static void test_fin_sweep(void **state)
{
    char args[1024], out[16384], path[256], lp[256];
    aef_csv_table_t t, l;
    char err[256];
    size_t r;
    unsigned osc = 0;
    (void)state;
    /* the fin on its root spring with a 0.5 mrad freeplay: the model the
     * describing-function branch of aefin lco (set 1) linearizes */
    snprintf(args, sizeof args,
             "--quiet tables data/fin/fin.ini --modes %s/fin/modes/fm_basis.bin --rfa "
             "%s/fin/rfa/rfa.bin --freeplay 5e-4 -o %s/tab",
             gen, gen, dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    /* the two integrators over a sweep of the fin held by its actuator
     * (clean cycles from 350 m/s; the 0.5 % in amplitude and 0.1 %
     * in frequency) */
    snprintf(args, sizeof args,
             "--quiet sweep %s/fin/tables/model.blob --speeds 330,410,5 --density 1.206 "
             "--integrator both -o %s/act",
             gen, dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    snprintf(path, sizeof path, "%s/act/sweep.csv", dir);
    assert_int_equal(aef_csv_read(path, &t, err, sizeof err), AEF_OK);
    {
        const size_t half = t.nrow / 2; /* runtime rows, then CVODE's */
        double wa = 0.0, wf = 0.0;
        unsigned n = 0;
        for (r = 0; r < half; ++r) {
            const double *a = t.v + r * t.ncol, *b = t.v + (r + half) * t.ncol;
            assert_true(a[0] == 1.0 && b[0] == 2.0 && a[3] == b[3] && a[5] == b[5]);
            if (a[5] == AEF_MOTION_LCO) {
                wa = fmax(wa, fabs(a[7] / b[7] - 1.0));
                wf = fmax(wf, fabs(a[9] / b[9] - 1.0));
                ++n;
            }
        }
        print_message("fin with its actuator, 330..410 m/s up and down: %u limit cycles, runtime "
                      "against CVODE at most %.1e in amplitude, %.1e in frequency\n",
                      n, wa, wf);
        assert_true(n >= 4 && wa < 5e-3 && wf < 1e-3);
    }
    aef_csv_table_free(&t);
    /* a sweep by the runtime, against the describing function: 12 s a
     * speed, since the first run (200 m/s from a 2 half-gap start) is still
     * settling after 8 s (its cycle amplitudes creep up past the
     * classifier's 0.1 % a cycle) and settles onto 1.25 half-gaps by 12 s */
    snprintf(args, sizeof args,
             "--quiet sweep %s/tab/model.blob --speeds 200,380,10 --density 1.206 --time 12 -o "
             "%s/fin",
             dir, dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    snprintf(args, sizeof args,
             "--quiet lco data/fin/fin.ini --modes %s/fin/modes/fm_basis.bin --gaf "
             "%s/fin/aero/gaf.bin -o %s/lco",
             gen, gen, dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    snprintf(path, sizeof path, "%s/fin/sweep.csv", dir);
    snprintf(lp, sizeof lp, "%s/lco/lco.csv", dir);
    assert_int_equal(aef_csv_read(path, &t, err, sizeof err), AEF_OK);
    assert_int_equal(aef_csv_read(lp, &l, err, sizeof err), AEF_OK);
    for (r = 0; r < t.nrow; ++r) {
        const double *a = t.v + r * t.ncol;
        double udf = (double)NAN;
        size_t q;
        if (a[5] != AEF_MOTION_LCO && a[5] != AEF_MOTION_QUASI_PERIODIC) {
            continue;
        }
        ++osc;
        /* the describing function's speed at this amplitude (set 1, its
         * rising part, interpolated in A/delta) */
        for (q = 1; q < l.nrow && isnan(udf); ++q) {
            const double *p0 = l.v + (q - 1) * l.ncol, *p1 = l.v + q * l.ncol;
            if (p0[0] == 1.0 && p1[0] == 1.0 && p0[9] == 0.0 && p1[9] == 0.0 && p1[3] > p0[3] &&
                p0[1] <= a[7] && p1[1] > a[7]) {
                udf = p0[3] + (p1[3] - p0[3]) * (a[7] - p0[1]) / (p1[1] - p0[1]);
            }
        }
        print_message("U %.0f m/s (%s): %s, %.3f delta, %.1f Hz; the describing function has "
                      "that amplitude at %.0f m/s (%+.0f %%)\n",
                      a[3], a[2] > 0 ? "up" : "down",
                      aef_motion_name((aef_motion_t)(int)a[5]), a[7], a[9], udf,
                      100.0 * (udf / a[3] - 1.0));
    }
    /* below the linear flutter speed (385 m/s) the freeplay sustains
     * oscillations at every swept speed, as the describing function says */
    assert_int_equal(osc, t.nrow);
    aef_csv_table_free(&t);
    aef_csv_table_free(&l);
}

static void test_errors(void **state)
{
    char out[4096], args[512];
    (void)state;
    snprintf(args, sizeof args, "sim %s", blob);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 2);
    assert_non_null(strstr(out, "--speed is required"));
    assert_int_equal(aef_test_run(aefin, "sim data/fin/fin.ini --speed 100", out, sizeof out), 1);
    assert_non_null(strstr(out, "a blob of aefin tables?"));
    snprintf(args, sizeof args, "sim %s --speed 100 --integrator euler", blob);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 2);
}

static int setup(void **state)
{
    (void)state;
    strcpy(dir, "/tmp/aef_cmd_sim_XXXXXX");
    return mkdtemp(dir) == NULL;
}

static int teardown(void **state)
{
    char cmd[96];
    (void)state;
    snprintf(cmd, sizeof cmd, "rm -r %s", dir);
    return system(cmd) != 0;
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_published_lco),
        cmocka_unit_test(test_classes),
        cmocka_unit_test(test_fin_sweep),
        cmocka_unit_test(test_errors),
    };
    if (argc != 3) {
        fprintf(stderr, "usage: %s PATH-TO-AEFIN GEN-DIR\n", argv[0]);
        return 2;
    }
    aefin = argv[1];
    gen = argv[2];
    snprintf(blob, sizeof blob, "%s/section_fp.blob", gen);
    return cmocka_run_group_tests_name("cmd_sim", tests, setup, teardown);
}
