/*
 * Tests of the Welch estimates (src/actuator/welch.c) against analytic
 * levels: white noise's flat density 2 sigma^2 / fs and its integral (the
 * variance, Parseval), and a sinusoid's power A^2/2 with the Hann window's
 * peak at A^2 / (2 ENBW df), ENBW = 1.5 bins; the cross-spectrum of a
 * signal with a scaled, delayed copy gives the scale and the delay's phase.
 */
#include "aef_test.h"

#include <complex.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "aefin/actuator/welch.h"

static const double pi = 3.14159265358979323846;

static double normal(uint64_t *s)
{
    /* splitmix64 and Box-Muller (one of the pair) */
    double u[2];
    unsigned i;
    for (i = 0; i < 2; ++i) {
        uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        z ^= z >> 31;
        u[i] = ((double)(z >> 11) + 0.5) / 9007199254740992.0;
    }
    return sqrt(-2.0 * log(u[0])) * cos(2.0 * pi * u[1]);
}

static void test_white_noise(void **state)
{
    const size_t n = 1u << 18, nseg = 1024, nf = nseg / 2 + 1;
    const double fs = 1000.0, sigma = 2.0;
    double *x = malloc(n * sizeof *x), *s = malloc(nf * sizeof *s), mean = 0.0, var = 0.0,
           integral = 0.0;
    uint64_t seed = 7;
    size_t i;
    (void)state;
    assert_non_null(x);
    assert_non_null(s);
    for (i = 0; i < n; ++i) {
        x[i] = sigma * normal(&seed);
        var += x[i] * x[i];
    }
    var /= (double)n;
    assert_int_equal(aef_welch(x, NULL, n, fs, nseg, 0.5, s, NULL, NULL), AEF_OK);
    for (i = 1; i + 1 < nf; ++i) {
        mean += s[i];
    }
    mean /= (double)(nf - 2);
    for (i = 0; i < nf; ++i) {
        integral += s[i] * fs / (double)nseg;
    }
    print_message("white noise: mean density %.5g (2 sigma^2/fs %.5g), integral %.5g "
                  "(variance %.5g)\n",
                  mean, 2.0 * sigma * sigma / fs, integral, var);
    /* 511 segments x 511 bins: the mean's relative spread is about
     * 1/sqrt(511 * 511 / 1.9) = 0.3 %; 1 % is three of those */
    aef_assert_close(mean, 2.0 * sigma * sigma / fs, 0.01, 0.0);
    aef_assert_close(integral, var, 0.01, 0.0);
    free(x);
    free(s);
}

static void test_sinusoid_and_cross(void **state)
{
    const size_t n = 200000, nseg = 1000, nf = nseg / 2 + 1;
    const double fs = 1000.0, A = 3.0, f = 100.0, g = 0.5, d = 3.0 / fs;
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y), *sx = malloc(nf * sizeof *sx),
           *sy = malloc(nf * sizeof *sy), power = 0.0;
    double complex *sxy = malloc(nf * sizeof *sxy);
    const size_t kb = (size_t)(f * nseg / fs); /* the bin at f exactly */
    size_t i;
    (void)state;
    assert_non_null(x);
    assert_non_null(y);
    assert_non_null(sx);
    assert_non_null(sy);
    assert_non_null(sxy);
    for (i = 0; i < n; ++i) {
        const double t = (double)i / fs;
        x[i] = A * sin(2.0 * pi * f * t);
        y[i] = g * A * sin(2.0 * pi * f * (t - d));
    }
    assert_int_equal(aef_welch(x, y, n, fs, nseg, 0.5, sx, sy, sxy), AEF_OK);
    for (i = 0; i < nf; ++i) {
        power += sx[i] * fs / (double)nseg;
    }
    print_message("sinusoid: power %.6g (A^2/2 %.6g), peak density %.6g (%.6g)\n", power,
                  A * A / 2.0, sx[kb], A * A / (2.0 * 1.5 * fs / (double)nseg));
    /* an integer number of cycles per segment: exact to rounding */
    aef_assert_close(power, A * A / 2.0, 1e-9, 0.0);
    aef_assert_close(sx[kb], A * A / (2.0 * 1.5 * fs / (double)nseg), 1e-9, 0.0);
    /* y = g x(t - d): Sxy / Sxx = g e^{-i 2 pi f d} at f */
    aef_assert_close(cabs(sxy[kb] / sx[kb]), g, 1e-9, 0.0);
    aef_assert_close(carg(sxy[kb] / sx[kb]), -2.0 * pi * f * d, 0.0, 1e-9);
    aef_assert_close(sy[kb], g * g * sx[kb], 1e-9, 0.0);
    free(x);
    free(y);
    free(sx);
    free(sy);
    free(sxy);
}

static void test_errors(void **state)
{
    double x[64] = {0}, s[33];
    (void)state;
    assert_int_equal(aef_welch(x, NULL, 64, 100.0, 7, 0.5, s, NULL, NULL), AEF_ERR_RANGE);
    assert_int_equal(aef_welch(x, NULL, 64, 100.0, 128, 0.5, s, NULL, NULL), AEF_ERR_RANGE);
    assert_int_equal(aef_welch(x, NULL, 64, 100.0, 32, 0.99, s, NULL, NULL), AEF_ERR_RANGE);
    assert_int_equal(aef_welch(x, NULL, 64, 100.0, 32, 0.5, s, s, NULL), AEF_ERR_NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_white_noise),
        cmocka_unit_test(test_sinusoid_and_cross),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests_name("welch", tests, NULL, NULL);
}
