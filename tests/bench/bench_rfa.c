/*
 * make bench: a minimum-state fit of 8 lags to 20 modes over 20 reduced
 * frequencies (a synthetic table: a stiffness-like real part growing with
 * k^2, damping linear in k, two lag-like terms and random coupling),
 * target under 2 s: the alternation with the default roots (the root
 * optimization, a search of full fits, is a multiple of it: `aefin rfa`
 * reports its time per fit).
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>

#include "aefin/rfa/rfa.h"
#include "bench_clock.h"

static double urand(unsigned long *s)
{
    *s = *s * 6364136223846793005ul + 1442695040888963407ul;
    return (double)(*s >> 11) / 9007199254740992.0;
}

int main(void)
{
    enum { N = 20, NK = 20 };
    static double k[NK], c[N * N];
    static double complex Q[NK * N * N];
    unsigned long seed = 11;
    aef_rfa_opts_t o;
    aef_rfa_t r;
    unsigned q, i, pass;
    for (i = 0; i < N * N; ++i) {
        c[i] = i % (N + 1) == 0 ? 1.0 : 0.1 * (urand(&seed) - 0.5);
    }
    for (q = 0; q < NK; ++q) {
        const double complex p = (double complex)I * (k[q] = 2.0 * q / (NK - 1));
        for (i = 0; i < N * N; ++i) {
            Q[q * N * N + i] = c[i] * (0.5 + 0.3 * p * p - 0.8 * p - 0.4 * p / (p + 1.2)) +
                               0.05 * c[(i * 7) % (N * N)] * p / (p + 0.4);
        }
    }
    for (pass = 0; pass < 1; ++pass) {
        double t0, t1;
        aef_rfa_opts_default(&o);
        o.nlag = 8;
        o.optimize_roots = (int)pass;
        t0 = aef_bench_now();
        if (aef_rfa_fit(NK, k, N, Q, &o, &r) != AEF_OK) {
            return 1;
        }
        t1 = aef_bench_now();
        printf("minimum-state fit, 8 lags, %d modes, %d reduced frequencies%s: %.3f s (target < "
               "2 s), %u alternations, normalized max error %.1e\n",
               N, NK, pass ? ", roots optimized" : "", t1 - t0, r.iterations, r.err_max);
        aef_rfa_free(&r);
    }
    return 0;
}
