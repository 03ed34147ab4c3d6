/*
 * Tests of the doublet-lattice method (src/aero/dlm.c): continuity with the
 * steady vortex lattice as k -> 0, and the two-dimensional limit against
 * Theodorsen's exact result, C(k) computed here from Bessel functions.
 */
#define _XOPEN_SOURCE 700 /* j0, j1, y0, y1 */
#include "aef_test.h"

#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>

#include "aefin/dlm.h"

static const double pi = 3.14159265358979323846;
#define CI ((double complex)I)

/* Theodorsen's function C(k) = H1(k) / (H1(k) + i H0(k)), H = J - i Y */
static double complex theodorsen(double k)
{
    const double complex h1 = j1(k) - CI * y1(k), h0 = j0(k) - CI * y0(k);
    return h1 / (h1 + CI * h0);
}

static void test_theodorsen_function(void **state)
{
    (void)state;
    /* the values, 6 digits */
    aef_assert_close(creal(theodorsen(0.1)), 0.831924, 0.0, 5e-7);
    aef_assert_close(cimag(theodorsen(0.1)), -0.172302, 0.0, 5e-7);
    aef_assert_close(creal(theodorsen(0.5)), 0.597936, 0.0, 5e-7);
    aef_assert_close(cimag(theodorsen(1.0)), -0.100273, 0.0, 5e-7);
}

static void test_continuity_k_to_zero(void **state)
{
    /* pitch of a tapered wing: the oscillatory solution at k = 1e-7 equals
     * the steady one to 1e-6 */
    aef_aero_panel_t p = {{0.0, 0.0, 0.0}, 1.0, {0.3, 1.5, 0.0}, 0.5, 6, 10, NULL, NULL};
    aef_aero_mesh_t m;
    aef_dlm_opts_t o;
    double complex *w, *c0, *c1;
    double worst = 0.0, big = 0.0;
    unsigned i;
    (void)state;
    assert_int_equal(aef_aero_mesh_build(&p, 1, &m), AEF_OK);
    w = malloc(m.nbox * sizeof *w);
    c0 = malloc(m.nbox * sizeof *c0);
    c1 = malloc(m.nbox * sizeof *c1);
    for (i = 0; i < m.nbox; ++i) {
        w[i] = -1.0;
    }
    aef_dlm_opts_default(&o, AEF_DLM_PARABOLIC);
    o.mach = 0.5;
    o.b_ref = 0.5;
    o.symmetry = 1;
    assert_int_equal(aef_dlm_solve(&m, &o, 0.0, w, c0), AEF_OK);
    assert_int_equal(aef_dlm_solve(&m, &o, 1e-7, w, c1), AEF_OK);
    for (i = 0; i < m.nbox; ++i) {
        worst = fmax(worst, cabs(c1[i] - c0[i]));
        big = fmax(big, cabs(c0[i]));
    }
    print_message("k = 1e-7 vs 0: max |dCp difference| %.2e of %.2e\n", worst, big);
    assert_true(worst <= 1e-6 * big);
    free(w);
    free(c0);
    free(c1);
    aef_aero_mesh_free(&m);
}

/* Section lift at the strip next to the symmetry plane of a half
 * rectangular wing (chord 1, b = 0.5, 12 chordwise boxes, boxes 0.25 wide:
 * with 8 the pitch lift at k = 1 is 2.2 % low, with 12 1.25 %)
 * in plunge (h/b = 1, down) and pitch (1 rad nose up about midchord). */
static void section_lift(double ar, double k, double complex *cl_plunge,
                         double complex *cl_pitch)
{
    const double b = 0.5;
    const unsigned nc = 12, ns = (unsigned)(2.0 * ar);
    aef_aero_panel_t p = {{-0.5, 0.0, 0.0}, 1.0, {-0.5, 0.5 * ar, 0.0}, 1.0, 12, 0, NULL, NULL};
    aef_aero_mesh_t m;
    aef_dlm_opts_t o;
    double complex *D, *rhs;
    lapack_int *piv;
    unsigned i, n;
    p.nspan = ns;
    assert_int_equal(aef_aero_mesh_build(&p, 1, &m), AEF_OK);
    n = m.nbox;
    D = malloc((size_t)n * n * sizeof *D);
    rhs = malloc(2 * (size_t)n * sizeof *rhs);
    piv = malloc(n * sizeof *piv);
    assert_non_null(D);
    assert_non_null(rhs);
    assert_non_null(piv);
    aef_dlm_opts_default(&o, AEF_DLM_PARABOLIC);
    o.b_ref = b;
    o.symmetry = 1;
    assert_int_equal(aef_dlm_matrix(&m, &o, k, D), AEF_OK);
    for (i = 0; i < n; ++i) {
        const double x = m.ctrl[3 * i];
        rhs[2 * i] = CI * (k / b) * (-b);              /* plunge: z = -b */
        rhs[2 * i + 1] = -1.0 + CI * (k / b) * (-x);    /* pitch: z = -x */
    }
    assert_int_equal(LAPACKE_zgesv(LAPACK_ROW_MAJOR, (lapack_int)n, 2,
                                   (lapack_complex_double *)D, (lapack_int)n, piv,
                                   (lapack_complex_double *)rhs, 2),
                     0);
    *cl_plunge = *cl_pitch = 0.0;
    for (i = 0; i < nc; ++i) { /* the strip at the symmetry plane */
        *cl_plunge += rhs[2 * i] * m.chord[i];
        *cl_pitch += rhs[2 * i + 1] * m.chord[i];
    }
    free(D);
    free(rhs);
    free(piv);
    aef_aero_mesh_free(&m);
}

static double phase_deg(double complex z)
{
    return carg(z) * 180.0 / pi;
}

static void test_two_dimensional_limit(void **state)
{
    static const double ks[3] = {0.1, 0.5, 1.0};
    unsigned t;
    (void)state;
    for (t = 0; t < 3; ++t) {
        const double k = ks[t];
        const double complex C = theodorsen(k);
        /* Theodorsen, per h/b (down) and per rad about midchord, lift
         * coefficient on the chord: */
        const double complex th_plunge = -pi * k * k + 2.0 * pi * CI * k * C;
        const double complex th_pitch = pi * CI * k + 2.0 * pi * C * (1.0 + 0.5 * CI * k);
        double complex pl[3], pt[3], ep, et;
        static const double ars[3] = {20.0, 40.0, 80.0};
        unsigned a;
        for (a = 0; a < 3; ++a) {
            section_lift(ars[a], k, &pl[a], &pt[a]);
        }
        /* linear extrapolation in 1/AR from 40 and 80 */
        ep = 2.0 * pl[2] - pl[1];
        et = 2.0 * pt[2] - pt[1];
        print_message("k %.1f plunge: AR 20/40/80 |cl| %.4f %.4f %.4f -> %.4f at %.2f deg; "
                      "Theodorsen %.4f at %.2f deg\n",
                      k, cabs(pl[0]), cabs(pl[1]), cabs(pl[2]), cabs(ep), phase_deg(ep),
                      cabs(th_plunge), phase_deg(th_plunge));
        print_message("k %.1f pitch:  AR 20/40/80 |cl| %.4f %.4f %.4f -> %.4f at %.2f deg; "
                      "Theodorsen %.4f at %.2f deg\n",
                      k, cabs(pt[0]), cabs(pt[1]), cabs(pt[2]), cabs(et), phase_deg(et),
                      cabs(th_pitch), phase_deg(th_pitch));
        /* issue: 1.5 % in magnitude, 1 degree in phase */
        aef_assert_close(cabs(ep), cabs(th_plunge), 0.015, 0.0);
        aef_assert_close(phase_deg(ep), phase_deg(th_plunge), 0.0, 1.0);
        aef_assert_close(cabs(et), cabs(th_pitch), 0.015, 0.0);
        aef_assert_close(phase_deg(et), phase_deg(th_pitch), 0.0, 1.0);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_theodorsen_function),
        cmocka_unit_test(test_continuity_k_to_zero),
        cmocka_unit_test(test_two_dimensional_limit),
    };
    return cmocka_run_group_tests_name("dlm", tests, NULL, NULL);
}
