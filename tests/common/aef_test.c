/* Test support: closeness check and adaptive quadrature (see aef_test.h). */
#include "aef_test.h"

#include <math.h>
#include <stdio.h>
#include <sys/wait.h>

void aef_test_close(double actual, double expected, double rtol, double atol,
                    const char *what, const char *file, int line)
{
    double err = fabs(actual - expected);
    double lim = atol + rtol * fabs(expected);
    if (!(err <= lim)) { /* also catches NaN */
        print_error("%s:%d: %s = %.17g, expected %.17g (|err| %.3g > %.3g)\n",
                    file, line, what, actual, expected, err, lim);
        _fail(file, line);
    }
}

static double simpson_step(aef_test_fn fn, void *ctx, double a, double fa,
                           double m, double fm, double b, double fb,
                           double whole, double tol, int depth)
{
    double lm = 0.5 * (a + m), rm = 0.5 * (m + b);
    double flm = fn(lm, ctx), frm = fn(rm, ctx);
    double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
    double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
    double delta = left + right - whole;
    if (tol < 1e-15) {
        tol = 1e-15; /* below rounding: do not chase it (keeps cost bounded) */
    }
    if (depth <= 0 || fabs(delta) <= 15.0 * tol) {
        return left + right + delta / 15.0;
    }
    return simpson_step(fn, ctx, a, fa, lm, flm, m, fm, left, 0.5 * tol,
                        depth - 1) +
           simpson_step(fn, ctx, m, fm, rm, frm, b, fb, right, 0.5 * tol,
                        depth - 1);
}

double aef_test_quad(aef_test_fn fn, void *ctx, double a, double b,
                     double tol)
{
    /* Start from 64 panels so that no feature narrower than the initial
     * Simpson stencil is missed. */
    const int panels = 64;
    double sum = 0.0;
    int i;
    for (i = 0; i < panels; ++i) {
        double x0 = a + (b - a) * i / panels;
        double x1 = a + (b - a) * (i + 1) / panels;
        double xm = 0.5 * (x0 + x1);
        double f0 = fn(x0, ctx), fm = fn(xm, ctx), f1 = fn(x1, ctx);
        double whole = (x1 - x0) / 6.0 * (f0 + 4.0 * fm + f1);
        sum += simpson_step(fn, ctx, x0, f0, xm, fm, x1, f1, whole,
                            tol / panels, 60);
    }
    return sum;
}

double aef_test_uniform(unsigned long *seed)
{
    *seed = (*seed * 48271UL) % 2147483647UL;
    return (double)*seed / 2147483647.0 * 2.0 - 1.0;
}

int aef_test_run(const char *program, const char *args, char *out, size_t cap)
{
    char cmd[2048];
    FILE *p;
    size_t n;
    int st;
    snprintf(cmd, sizeof cmd, "%s %s 2>&1", program, args);
    p = popen(cmd, "r");
    if (p == NULL) {
        return -1;
    }
    n = fread(out, 1, cap - 1, p);
    out[n] = '\0';
    st = pclose(p);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
