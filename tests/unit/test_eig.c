/* Tests of the runtime eigenvalue solver (src/rt/eig.c) against LAPACK's
 * dgeev and against matrices with known spectra. */
#include "aef_test.h"

#include <lapacke.h>
#include <math.h>
#include <string.h>

#include "aefin/rt/eig.h"

#define NMAX 40

static unsigned long seed = 12345UL;
static double uniform(void)
{
    return aef_test_uniform(&seed);
}

/* Every eigenvalue of ours is matched to a distinct LAPACK one within tol. */
static void compare_with_lapack(const double *a, unsigned n, double tol)
{
    double w[NMAX * NMAX], wr[NMAX], wi[NMAX], lr[NMAX], li[NMAX], norm = 0.0;
    int used[NMAX] = {0};
    unsigned i, j;
    memcpy(w, a, n * n * sizeof w[0]);
    assert_int_equal(aef_eig_real(w, n, wr, wi), AEF_OK);
    memcpy(w, a, n * n * sizeof w[0]);
    assert_int_equal(LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', (lapack_int)n,
                                   w, (lapack_int)n, lr, li, NULL, 1, NULL, 1),
                     0);
    for (i = 0; i < n * n; ++i) {
        norm = fmax(norm, fabs(a[i]));
    }
    for (i = 0; i < n; ++i) {
        double best = HUGE_VAL;
        unsigned bj = 0;
        for (j = 0; j < n; ++j) {
            double d = hypot(wr[i] - lr[j], wi[i] - li[j]);
            if (!used[j] && d < best) {
                best = d;
                bj = j;
            }
        }
        used[bj] = 1;
        aef_assert_close(best, 0.0, 0.0, tol * n * norm);
        /* pairs: positive imaginary part first */
        if (wi[i] > 0.0) {
            assert_true(i + 1 < n);
            assert_true(wi[i + 1] == -wi[i] && wr[i + 1] == wr[i]);
        }
    }
}

static void test_random_matrices(void **state)
{
    static const unsigned sizes[] = {1, 2, 3, 5, 8, 13, 21, 38, 40};
    double a[NMAX * NMAX];
    size_t t;
    (void)state;
    for (t = 0; t < sizeof sizes / sizeof sizes[0]; ++t) {
        unsigned n = sizes[t], i;
        for (i = 0; i < n * n; ++i) {
            a[i] = uniform();
        }
        /* non-normal matrices with well separated eigenvalues: both
         * solvers are backward stable, agreement ~ n eps ||A|| */
        compare_with_lapack(a, n, 1e-12);
    }
}

static void test_badly_scaled(void **state)
{
    /* entries over 12 decades: balancing matters */
    double a[NMAX * NMAX];
    unsigned n = 12, i, j;
    (void)state;
    for (i = 0; i < n; ++i) {
        for (j = 0; j < n; ++j) {
            a[i * n + j] = uniform() * pow(10.0, (double)i - (double)j);
        }
    }
    compare_with_lapack(a, n, 1e-12);
}

static void test_known_spectra(void **state)
{
    double rot[4] = {0.0, 2.0, -2.0, 0.0}, wr[4], wi[4];
    double tri[9] = {2.0, 0.0, 0.0, 1.0, 3.0, 0.0, 4.0, 5.0, 6.0};
    (void)state;
    assert_int_equal(aef_eig_real(rot, 2, wr, wi), AEF_OK);
    aef_assert_close(wr[0], 0.0, 0.0, 1e-15);
    aef_assert_close(wi[0], 2.0, 1e-15, 0.0);
    aef_assert_close(wi[1], -2.0, 1e-15, 0.0);
    assert_int_equal(aef_eig_real(tri, 3, wr, wi), AEF_OK);
    /* lower triangular: the diagonal */
    {
        double s = wr[0] + wr[1] + wr[2], p = wr[0] * wr[1] * wr[2];
        aef_assert_close(s, 11.0, 1e-14, 0.0);
        aef_assert_close(p, 36.0, 1e-14, 0.0);
        assert_true(wi[0] == 0.0 && wi[1] == 0.0 && wi[2] == 0.0);
    }
}

static void test_errors(void **state)
{
    double a[4] = {1.0, (double)NAN, 0.0, 1.0}, wr[2], wi[2];
    (void)state;
    assert_int_equal(aef_eig_real(a, 2, wr, wi), AEF_ERR_NONFINITE);
    assert_int_equal(aef_eig_real(a, 0, wr, wi), AEF_ERR_RANGE);
    assert_int_equal(aef_eig_real(NULL, 2, wr, wi), AEF_ERR_NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_random_matrices),
        cmocka_unit_test(test_badly_scaled),
        cmocka_unit_test(test_known_spectra),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests_name("eig", tests, NULL, NULL);
}
