/*
 * make bench: the k-method sweep, 200 reduced frequencies for 20 modes
 * (a synthetic structure with a random but physical GAF table; modes
 * tracked). Target: under 0.2 s.
 */
#define _POSIX_C_SOURCE 200809L
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "aefin/gaf_interp.h"
#include "aefin/vg.h"

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double urand(unsigned long *s)
{
    *s = *s * 6364136223846793005ul + 1442695040888963407ul;
    return (double)(*s >> 11) / 9007199254740992.0;
}

int main(void)
{
    enum { N = 20, NT = 30, NK = 200 };
    static double M[N * N], kt[NT], ks[NK];
    static double complex K[N * N], Q[NT * N * N];
    aef_gaf_interp_t gi;
    aef_vg_problem_t p;
    static aef_vg_point_t out[N * NK];
    unsigned long seed = 7;
    unsigned i, j, t;
    double t0, t1;
    /* diagonal mass, stiffness rising 1..N^2 (frequencies 1..N), a GAF
     * table with a symmetric stiffness-like real part growing with k^2
     * and an imaginary part linear in k (damping), plus random coupling */
    for (i = 0; i < N; ++i) {
        M[i * N + i] = 1.0;
        K[i * N + i] = (double)((i + 1) * (i + 1));
    }
    for (t = 0; t < NT; ++t) {
        kt[t] = 0.01 + 2.0 * t / (NT - 1);
        for (i = 0; i < N; ++i) {
            for (j = 0; j < N; ++j) {
                const double c = (i == j ? 1.0 : 0.1 * (urand(&seed) - 0.5));
                Q[(t * N + i) * N + j] = c * (0.5 - 0.3 * kt[t] * kt[t]) +
                                         (double complex)I * c * (-0.8 * kt[t]);
            }
        }
    }
    if (aef_gaf_interp_init(&gi, NT, N, kt, Q) != AEF_OK) {
        return 1;
    }
    for (j = 0; j < NK; ++j) {
        ks[j] = 0.02 + 1.9 * j / (NK - 1);
    }
    p.n = N;
    p.M = M;
    p.K = K;
    p.Q = &gi;
    p.b_ref = 1.0;
    p.rho = 1.0;
    t0 = now_s();
    if (aef_vg_sweep(&p, NK, ks, out) != AEF_OK) {
        return 1;
    }
    t1 = now_s();
    printf("k-method: %d reduced frequencies, %d modes (tracked): %.3f s (target < 0.2 s)\n", NK,
           N, t1 - t0);
    aef_gaf_interp_free(&gi);
    return 0;
}
