/*
 * Tests of the lifting-surface kernel (src/aero/dlm_kernel.c) against
 * quadrature of its defining integrals:
 *  - the closed forms of the fitted kernel integrals equal the by-parts
 *    formulas with the fit put in the integrals, both computed here by
 *    quadrature (checks the algebra, 1e-9);
 *  - the by-parts identities hold for the exact integrands (1e-9);
 *  - the fits' own errors, printed, and for I1 bounded by
 *    3 k1 int_0^inf |B - fit| du (aefin/aero/dlm_kernel.h; the 3 covers the
 *    reflection for u1 < 0);
 *  - K1 -> K10 and K2 -> K20 as k1 -> 0.
 */
#include "aef_test.h"

#include <complex.h>
#include <math.h>

#include "aefin/aero/dlm_kernel.h"

#define CI ((double complex)I)

static double b_exact(double u)
{
    return 1.0 - u / sqrt(1.0 + u * u);
}

/* int_{u1}^{umax} e^{-iku} f(u) du by composite 8-point Gauss-Legendre,
 * panels no wider than 1/k and a quarter of max(1, |u|). */
typedef double complex (*cfun_t)(double u, double k, aef_dlm_fit_t fit);

static double complex quad(cfun_t f, double u1, double umax, double k, aef_dlm_fit_t fit)
{
    static const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                0.9602898564975363};
    static const double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                0.1012285362903763};
    double complex s = 0.0;
    double a = u1;
    while (a < umax) {
        double h = 0.25 * fmax(1.0, fabs(a));
        double c, r;
        unsigned g;
        if (k > 0.0) {
            h = fmin(h, 1.0 / k);
        }
        if (a + h > umax) {
            h = umax - a;
        }
        c = a + 0.5 * h;
        r = 0.5 * h;
        for (g = 0; g < 4; ++g) {
            s += r * w[g] * (f(c - r * x[g], k, fit) + f(c + r * x[g], k, fit));
        }
        a += h;
    }
    return s;
}

static double complex f_g3(double u, double k, aef_dlm_fit_t fit)
{
    (void)fit;
    return cexp(-CI * k * u) * pow(1.0 + u * u, -1.5);
}
static double complex f_g5(double u, double k, aef_dlm_fit_t fit)
{
    (void)fit;
    return cexp(-CI * k * u) * pow(1.0 + u * u, -2.5);
}
static double complex f_b(double u, double k, aef_dlm_fit_t fit)
{
    (void)fit;
    return cexp(-CI * k * u) * b_exact(u);
}
static double complex f_ub(double u, double k, aef_dlm_fit_t fit)
{
    (void)fit;
    return cexp(-CI * k * u) * u * b_exact(u);
}
static double complex f_bfit(double u, double k, aef_dlm_fit_t fit)
{
    return cexp(-CI * k * u) * aef_dlm_fit_b(fit, u);
}
static double complex f_ubfit(double u, double k, aef_dlm_fit_t fit)
{
    return cexp(-CI * k * u) * u * aef_dlm_fit_b(fit, u);
}
static double complex f_dbfit(double u, double k, aef_dlm_fit_t fit)
{
    (void)k;
    return fabs(b_exact(u) - aef_dlm_fit_b(fit, u));
}

/* the by-parts right-hand sides with integrals I0, J0 given */
static void by_parts(double u1, double k, double complex i0, double complex j0,
                     double complex *i1, double complex *i2)
{
    const double complex ph = cexp(-CI * k * u1);
    const double b = b_exact(u1);
    *i1 = ph * b - CI * k * i0;
    *i2 = (ph * ((2.0 + CI * k * u1) * b - u1 * pow(1.0 + u1 * u1, -1.5)) - CI * k * i0 +
           k * k * j0) /
          3.0;
}

static void test_integrals(void **state)
{
    static const double us[5] = {0.0, 0.4, 2.5, 12.0, 60.0};
    static const double ks[4] = {0.05, 0.6, 3.0, 15.0};
    static const char *name[2] = {"Laschka", "Desmarais"};
    const double umax = 1e4; /* tails of I1 below 1/(2 umax^2) = 5e-9 */
    unsigned f, a, b;
    (void)state;
    for (f = 0; f < 2; ++f) {
        const aef_dlm_fit_t fit = (aef_dlm_fit_t)f;
        /* E0 = int_0^inf |B - fit|: the fit decays exponentially, B as
         * 1/(2u^2), so the tail beyond umax adds 1/(2 umax) */
        const double e0 = creal(quad(f_dbfit, 0.0, umax, 0.0, fit)) + 0.5 / umax;
        double worst1 = 0.0, worst2 = 0.0, maxb = 0.0;
        for (a = 0; a <= 400; ++a) {
            maxb = fmax(maxb, fabs(b_exact(0.05 * a) - aef_dlm_fit_b(fit, 0.05 * a)));
        }
        print_message("%s fit: max |B - fit| on [0, 20] %.2e, int |B - fit| %.3e\n", name[f],
                      maxb, e0);
        for (a = 0; a < 5; ++a) {
            for (b = 0; b < 4; ++b) {
                const double u1 = us[a], k = ks[b];
                double complex i1, i2, r1, r2, q1, q2, e1, e2;
                aef_dlm_kernel_integrals(fit, u1, k, &i1, &i2);
                /* the algebra: closed forms = by-parts with fitted B */
                by_parts(u1, k, quad(f_bfit, u1, umax, k, fit), quad(f_ubfit, u1, umax, k, fit),
                         &r1, &r2);
                aef_assert_close(creal(i1), creal(r1), 0.0, 1e-8);
                aef_assert_close(cimag(i1), cimag(r1), 0.0, 1e-8);
                /* J0's integrand decays as 1/u: its truncation at umax
                 * leaves k^2 / (2 k umax) at most, oscillating */
                aef_assert_close(creal(i2), creal(r2), 0.0, 1e-8 + k / umax);
                aef_assert_close(cimag(i2), cimag(r2), 0.0, 1e-8 + k / umax);
                /* the by-parts identities with the exact integrands */
                q1 = quad(f_g3, u1, umax, k, fit);
                q2 = quad(f_g5, u1, umax, k, fit);
                by_parts(u1, k, quad(f_b, u1, umax, k, fit), quad(f_ub, u1, umax, k, fit), &e1,
                         &e2);
                assert_true(cabs(e1 - q1) < 1e-8);
                assert_true(cabs(e2 - q2) < 1e-8 + k / umax);
                /* the fit's error in I1 within its bound */
                assert_true(cabs(i1 - q1) <= 3.0 * k * e0 + 1e-8);
                worst1 = fmax(worst1, cabs(i1 - q1));
                worst2 = fmax(worst2, cabs(i2 - q2));
            }
        }
        /* negative u1 through the reflection: against quadrature */
        for (b = 0; b < 4; ++b) {
            const double k = ks[b];
            double complex i1, i2;
            aef_dlm_kernel_integrals(fit, -1.7, k, &i1, &i2);
            assert_true(cabs(i1 - quad(f_g3, -1.7, umax, k, fit)) <= 3.0 * k * e0 + 1e-8);
            worst2 = fmax(worst2, cabs(i2 - quad(f_g5, -1.7, umax, k, fit)));
        }
        print_message("%s fit: worst |I1 - exact| %.2e, |I2 - exact| %.2e (k1 up to 15)\n",
                      name[f], worst1, worst2);
    }
}

static void test_steady_limit(void **state)
{
    static const double pts[4][2] = {{0.7, 0.3}, {-0.4, 0.9}, {2.0, 0.05}, {0.01, 1.5}};
    static const double machs[3] = {0.0, 0.5, 0.85};
    unsigned p, m, f;
    (void)state;
    for (f = 0; f < 2; ++f) {
        for (m = 0; m < 3; ++m) {
            for (p = 0; p < 4; ++p) {
                aef_dlm_kernel_terms_t t;
                aef_dlm_kernel((aef_dlm_fit_t)f, machs[m], 1e-9, pts[p][0], pts[p][1], 1, &t);
                /* K(k1) - K(0) is O(k1 ln k1) plus O(omega x0 / U) from the
                 * phase: with omega/U = 1e-9 and |x0|, r1 <= 2 both are below
                 * 1e-7 (the ln factor is about 20) */
                assert_true(cabs(t.k1e - t.k10) < 1e-7);
                assert_true(cabs(t.k2e - t.k20) < 1e-7);
            }
        }
    }
}

static void test_planar_path(void **state)
{
    /* without K2 the kernel takes a shorter path for I1 (u1 < 0: downstream
     * points); it must give the K1 of the full path, to rounding */
    static const double pts[4][2] = {{0.7, 0.3}, {3.0, 0.02}, {-0.4, 0.9}, {0.05, 2.0}};
    unsigned p, f;
    (void)state;
    for (f = 0; f < 2; ++f) {
        for (p = 0; p < 4; ++p) {
            aef_dlm_kernel_terms_t a, b;
            aef_dlm_kernel((aef_dlm_fit_t)f, 0.6, 2.5, pts[p][0], pts[p][1], 0, &a);
            aef_dlm_kernel((aef_dlm_fit_t)f, 0.6, 2.5, pts[p][0], pts[p][1], 1, &b);
            assert_true(cabs(a.k1e - b.k1e) <= 1e-14 * cabs(b.k1e) && a.k10 == b.k10);
            assert_true(a.k2e == 0.0 && a.k20 == 0.0);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_integrals),
        cmocka_unit_test(test_steady_limit),
        cmocka_unit_test(test_planar_path),
    };
    return cmocka_run_group_tests_name("dlm_kernel", tests, NULL, NULL);
}
