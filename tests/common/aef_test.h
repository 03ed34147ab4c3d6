/*
 * Test support shared by aefin's cmocka programs: a relative/absolute
 * closeness check that prints both numbers on failure, and an adaptive
 * quadrature used to compute reference values independently of the code
 * under test.
 */
#ifndef AEF_TEST_H
#define AEF_TEST_H

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

/* Fail the test unless |actual - expected| <= atol + rtol |expected|. */
#define aef_assert_close(actual, expected, rtol, atol)                        \
    aef_test_close((actual), (expected), (rtol), (atol), #actual, __FILE__,   \
                   __LINE__)

void aef_test_close(double actual, double expected, double rtol, double atol,
                    const char *what, const char *file, int line);

/* Integrand for aef_test_quad: f(x, ctx). */
typedef double (*aef_test_fn)(double x, void *ctx);

/*
 * Adaptive Simpson quadrature of fn over [a, b] to absolute tolerance tol
 * (with Richardson extrapolation), subdividing at most to depth 60; handles
 * kinks and jumps by refinement. Returns the integral.
 */
double aef_test_quad(aef_test_fn fn, void *ctx, double a, double b,
                     double tol);

/* Park-Miller minimal standard generator: uniform in (-1, 1), the same
 * sequence on every machine for a given seed (never 0). */
double aef_test_uniform(unsigned long *seed);

/*
 * Run "program args" through the shell, stderr merged into stdout; the
 * output (at most cap - 1 bytes, NUL-terminated) goes to out. Returns the
 * exit status, or -1 if the program did not exit normally.
 */
int aef_test_run(const char *program, const char *args, char *out, size_t cap);

#endif /* AEF_TEST_H */
