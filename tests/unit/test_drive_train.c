/*
 * Tests of the drive-train model (src/actuator/drive_train.c): its
 * matrices against the paper's Eqs. 1-9 row by row, the dynamic stiffness
 * of the full model against the closed form derived by hand for light
 * gears (and its convergence as the gear inertias go to zero), the static
 * stiffness as springs in series, and the parameter checks.
 */
#include "aef_test.h"

#include <complex.h>
#include <math.h>
#include <string.h>

#include "aefin/actuator/drive_train.h"
#include "train_case.h"

static const double pi = 3.14159265358979323846;

/* an actuator with a pole and a zero near 60 and 100 Hz */
static aef_drive_train_t example(void)
{
    aef_drive_train_t p = aef_test_train(5e-4);
    p.Cm = 3.2e-4;
    p.KL = 1.5e3;
    return p;
}

static void test_matrices_are_eqs_1_to_9(void **state)
{
    const aef_drive_train_t p = example();
    double M[9], C[9], K[9], c[3];
    unsigned i, j;
    (void)state;
    assert_int_equal(aef_drive_train_matrices(&p, M, C, K, c), AEF_OK);
    /* Eq. 1 + Eq. 4 (motor row, gear 1 folded in by Eq. 3):
     * (Jm + J1/N1^2) th_m'' + Cm th_m' + Km th_m + (c1 (.)' + k1 (.))/N1 (th_m/N1 - th_n) = T */
    aef_assert_close(M[0], p.Jm + p.J1 / (p.N1 * p.N1), 1e-15, 0.0);
    aef_assert_close(K[0], p.Km + p.k1 / (p.N1 * p.N1), 1e-15, 0.0);
    aef_assert_close(K[1], -p.k1 / p.N1, 1e-15, 0.0);
    aef_assert_close(C[0], p.Cm + p.c1 / (p.N1 * p.N1), 1e-15, 0.0);
    /* Eq. 6 (gear 2): J2 th_n'' + c1 (th_n - th_m/N1)' + k1 (th_n - th_m/N1) = -T_L/N2,
     * T_L = k (th_n/N2 - th_L) (Eqs. 7, 8): the k part is the joint */
    aef_assert_close(M[4], p.J2, 1e-15, 0.0);
    aef_assert_close(K[3], -p.k1 / p.N1, 1e-15, 0.0);
    aef_assert_close(K[4], p.k1, 1e-15, 0.0);
    assert_true(K[5] == 0.0 && C[5] == 0.0);
    /* Eq. 9 (load links): JL th_L'' + CL th_L' + KL th_L = T_L */
    assert_true(M[8] == p.JL && C[8] == p.CL && K[8] == p.KL);
    /* the joint: eps = th_n/N2 - th_L (Eq. 7); c^T k eps gives T_L/N2 on
     * gear 2's row and -T_L on the load's */
    assert_true(c[0] == 0.0 && c[1] == 1.0 / p.N2 && c[2] == -1.0);
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            assert_true(M[3 * i + j] == M[3 * j + i] && K[3 * i + j] == K[3 * j + i] &&
                        C[3 * i + j] == C[3 * j + i]);
        }
    }
}

static void test_light_gears_closed_form(void **state)
{
    /* with J1 = J2 = 0 the full model's dynamic stiffness equals the
     * closed form (two derivations: matrices + Schur complement, and the
     * series-spring algebra of Eqs. 1-9), at every frequency */
    aef_drive_train_t p = example();
    double f;
    (void)state;
    p.J1 = p.J2 = 0.0;
    for (f = 0.0; f <= 500.0; f += 12.5) {
        double complex a, b;
        assert_int_equal(aef_drive_train_stiffness(&p, 2.0 * pi * f, p.k, &a), AEF_OK);
        assert_int_equal(aef_drive_train_stiffness_light(&p, 2.0 * pi * f, p.k, &b), AEF_OK);
        assert_true(cabs(a - b) <= 1e-12 * cabs(b));
    }
}

static void test_gear_inertias_to_zero(void **state)
{
    /* the full model tends to the light one as J1, J2 -> 0, linearly */
    const double fs[3] = {40.0, 110.0, 300.0};
    double err[3];
    unsigned s, q;
    (void)state;
    for (s = 0; s < 3; ++s) {
        aef_drive_train_t p = example();
        const double scale = pow(10.0, -2.0 * s);
        err[s] = 0.0;
        p.J1 *= scale;
        p.J2 *= scale;
        for (q = 0; q < 3; ++q) {
            double complex a, b;
            assert_int_equal(aef_drive_train_stiffness(&p, 2.0 * pi * fs[q], p.k, &a), AEF_OK);
            assert_int_equal(aef_drive_train_stiffness_light(&p, 2.0 * pi * fs[q], p.k, &b),
                             AEF_OK);
            err[s] = fmax(err[s], cabs(a - b) / cabs(b));
        }
    }
    print_message("gear inertias x1, x1e-2, x1e-4: max relative difference %.2e %.2e %.2e\n",
                  err[0], err[1], err[2]);
    /* O(J): a hundredfold per step (within a factor 2 for the O(J^2) rest) */
    assert_true(err[1] < 2e-2 * err[0] && err[2] < 2e-2 * err[1]);
}

static void test_static_stiffness(void **state)
{
    /* at omega = 0: the load links' own KL plus the transmission, the mesh
     * (times N2^2) and the motor (times (N1 N2)^2) in series */
    const aef_drive_train_t p = example();
    const double series = 1.0 / (1.0 / p.k + 1.0 / (p.N2 * p.N2 * p.k1) +
                                 1.0 / (p.N1 * p.N1 * p.N2 * p.N2 * p.Km));
    double complex K;
    (void)state;
    assert_int_equal(aef_drive_train_stiffness(&p, 0.0, p.k, &K), AEF_OK);
    aef_assert_close(creal(K), p.KL + series, 1e-13, 0.0);
    assert_true(cimag(K) == 0.0);
}

static void test_checks(void **state)
{
    aef_drive_train_t p = example();
    double complex K;
    char why[64];
    (void)state;
    assert_int_equal(aef_drive_train_check(&p, why, sizeof why), AEF_OK);
    p.Cm = -1.0;
    assert_int_equal(aef_drive_train_check(&p, why, sizeof why), AEF_ERR_RANGE);
    assert_string_equal(why, "Cm must be >= 0");
    p = example();
    p.N2 = 0.0;
    assert_int_equal(aef_drive_train_check(&p, why, sizeof why), AEF_ERR_RANGE);
    assert_string_equal(why, "N2 must be > 0");
    p = example();
    p.JL = (double)NAN;
    assert_int_equal(aef_drive_train_check(&p, why, sizeof why), AEF_ERR_RANGE);
    p = example();
    assert_int_equal(aef_drive_train_stiffness(&p, -1.0, p.k, &K), AEF_ERR_RANGE);
    assert_int_equal(aef_drive_train_stiffness(&p, 1.0, 0.0, &K), AEF_ERR_RANGE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_matrices_are_eqs_1_to_9),
        cmocka_unit_test(test_light_gears_closed_form),
        cmocka_unit_test(test_gear_inertias_to_zero),
        cmocka_unit_test(test_static_stiffness),
        cmocka_unit_test(test_checks),
    };
    return cmocka_run_group_tests_name("drive_train", tests, NULL, NULL);
}
