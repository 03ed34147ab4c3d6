/*
 * Tests of the sensor outputs (src/rt/sensors.c, and the tables' sensor
 * rows): on the typical section with pitch freeplay, the accelerometer's
 * reading against an independent LAPACK assembly of the state derivative
 * (tests/common/ref_linear.c) in both joint regions and with inputs, and
 * against the central difference of the integrator's velocities; the
 * angles against the state; a model without sensors writes nothing.
 */
#include "aef_test.h"

#include <math.h>
#include <string.h>

#include "aefin/rt/sensors.h"
#include "aefin/rt/sim.h"
#include "aefin/aero/typical_section.h"
#include "ref_linear.h"
#include "section_case.h"

#define NX AEF_MAX_STATES

static aef_section_t sec;
static aef_ssm_t ssm;
static double A[NX * NX], G[NX * AEF_MAX_FORCING];

/* h'' from the reference: row n of A x + G v, v = [u; f0] with the
 * joint's constant force f0 (-k delta in contact above, +k delta below,
 * 0 in the gap: the force law k (eps -+ delta) less its linear part). */
static double ref_plunge_acc(const double *x, const double *u, double U, double rho)
{
    const aef_model_t *m = &sec.model;
    const unsigned n = 2, nx = 2 * n + m->nl, nv = m->nu + m->nj;
    const double eps = x[1], d = m->joint_delta[0], k = m->joint_k[0];
    const unsigned contact = fabs(eps) > d ? 1u : 0u;
    double v[3], acc = 0.0;
    unsigned i;
    assert_int_equal(aef_ref_state_matrix(m, U, rho, contact, A, G), 0);
    v[0] = u[0];
    v[1] = u[1];
    v[2] = eps > d ? -k * d : eps < -d ? k * d : 0.0;
    for (i = 0; i < nx; ++i) {
        acc += A[(size_t)n * nx + i] * x[i];
    }
    for (i = 0; i < nv; ++i) {
        acc += G[(size_t)n * nv + i] * v[i];
    }
    return acc;
}

static void test_section_outputs(void **state)
{
    const double U = 100.0, rho = 1.225;
    const double u[2] = {30.0, -200.0};
    double x[NX], y[AEF_MAX_SENSORS];
    unsigned c, i;
    (void)state;
    aef_test_section(&sec, 0.01);
    assert_int_equal(sec.model.n_y, 3);
    assert_int_equal(aef_ssm_build(&ssm, &sec.model, U, rho), AEF_OK);
    for (c = 0; c < 3; ++c) { /* in the gap, in contact above, below */
        static const double alpha[3] = {0.004, 0.03, -0.025};
        for (i = 0; i < ssm.nx; ++i) {
            x[i] = 0.01 * sin(1.0 + 2.3 * i + c);
        }
        x[1] = alpha[c];
        for (i = 0; i < 2; ++i) {
            const double *ui = i == 0 ? NULL : u;
            const double zero[2] = {0.0, 0.0};
            const double want = ref_plunge_acc(x, ui != NULL ? ui : zero, U, rho);
            assert_int_equal(aef_sensors_eval(&ssm, x, ui, y), AEF_OK);
            /* 1e-10: two LU solves of the same 2 x 2 Mbar (the runtime's
             * and dgesv), a few roundings of terms up to 1e3 times the
             * result */
            aef_assert_close(y[0], want, 1e-10, 1e-12);
            assert_true(y[1] == x[1] && y[2] == x[1]); /* the rows pick alpha */
        }
    }
}

/* A second method: while the integrator runs, the accelerometer's reading
 * at a step is the central difference of the plunge velocity over the
 * steps either side, whose error is h^2 v'''/6, about (omega h)^2 / 6 of
 * the reading (h 1e-5 s, frequencies below 200 rad/s: under 1e-6; the
 * joint stays in contact throughout). */
static aef_sim_t sim;
static void test_reading_while_simulating(void **state)
{
    const double U = 100.0, rho = 1.225, h = 1e-5;
    double x[NX], v0, fd, y[AEF_MAX_SENSORS];
    const aef_ssm_t *ss;
    unsigned i;
    (void)state;
    aef_test_section(&sec, 0.01);
    assert_int_equal(aef_sim_init(&sim, &sec.model, U, rho, h), AEF_OK);
    for (i = 0; i < 4 + sec.model.nl; ++i) {
        x[i] = 0.01 * cos(0.7 + 1.9 * i);
    }
    x[1] = 0.05; /* alpha: in contact, far from the gap's edge */
    assert_int_equal(aef_sim_set_state(&sim, x, 0.0), AEF_OK);
    v0 = aef_sim_state(&sim)[2];
    assert_int_equal(aef_sim_step(&sim, NULL), AEF_OK);
    ss = &aef_sim_active(&sim)->ssm;
    assert_int_equal(aef_sensors_eval(ss, aef_sim_state(&sim), NULL, y), AEF_OK);
    assert_int_equal(aef_sim_step(&sim, NULL), AEF_OK);
    fd = (aef_sim_state(&sim)[2] - v0) / (2.0 * h);
    print_message("h'' %.9g m/s^2, central difference %.9g (%.1e)\n", y[0], fd,
                  fd / y[0] - 1.0);
    aef_assert_close(fd, y[0], 1e-6, 0.0);
}

static void test_no_sensors_and_errors(void **state)
{
    aef_section_t lin;
    double x[NX] = {0.0}, y[1] = {7.0};
    (void)state;
    aef_test_section(&sec, 0.01);
    assert_int_equal(aef_ssm_build(&ssm, &sec.model, 100.0, 1.0), AEF_OK);
    assert_int_equal(aef_sensors_eval(NULL, x, NULL, y), AEF_ERR_NULL);
    assert_int_equal(aef_sensors_eval(&ssm, NULL, NULL, y), AEF_ERR_NULL);
    assert_int_equal(aef_sensors_eval(&ssm, x, NULL, NULL), AEF_ERR_NULL);
    /* sealed without sensors: nothing to write, y may be NULL */
    {
        aef_section_params_t p;
        aef_section_params_default(&p);
        p.freeplay = -1.0;
        assert_int_equal(aef_section_build(&p, &lin), AEF_OK);
    }
    lin.model.n_y = 0;
    lin.model.sensor_row = lin.model.sensor_kind = NULL;
    assert_int_equal(aef_model_seal(&lin.model), AEF_OK);
    assert_int_equal(aef_ssm_build(&ssm, &lin.model, 100.0, 1.0), AEF_OK);
    assert_int_equal(aef_sensors_eval(&ssm, x, NULL, NULL), AEF_OK);
    assert_int_equal(aef_sensors_eval(&ssm, x, NULL, y), AEF_OK);
    assert_true(y[0] == 7.0);
    /* a kind that is none of aef_sensor_kind_t's is refused by the check */
    aef_test_section(&sec, 0.01);
    sec.sensor_kind[1] = 3.0;
    assert_int_equal(aef_model_seal(&sec.model), AEF_ERR_RANGE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_section_outputs),
        cmocka_unit_test(test_reading_while_simulating),
        cmocka_unit_test(test_no_sensors_and_errors),
    };
    return cmocka_run_group_tests_name("sensors", tests, NULL, NULL);
}
