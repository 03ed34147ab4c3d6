/*
 * make bench: the k-method sweep, 200 reduced frequencies for 20 modes
 * (a synthetic structure with a random but physical GAF table; modes
 * tracked), target under 0.2 s; and, given the directory where `aefin
 * modes` and `aefin aero` wrote the bundled fin's modes/fm_basis.bin and
 * aero/gaf.bin (the Makefile's bench target makes them), a full LCO
 * branch of 100 amplitudes, each an iterative v-g, with K_theta and with
 * the bundled actuator's dynamic stiffness (its drive-train model),
 * target under 1 s each.
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "aefin/io/case_actuator.h"
#include "aefin/io/gaf_file.h"
#include "aefin/flutter/gaf_interp.h"
#include "aefin/flutter/lco.h"
#include "aefin/io/modes_file.h"
#include "aefin/flutter/vg.h"
#include "bench_clock.h"

static double urand(unsigned long *s)
{
    *s = *s * 6364136223846793005ul + 1442695040888963407ul;
    return (double)(*s >> 11) / 9007199254740992.0;
}

/* the bundled actuator's dynamic stiffness (closed gap) */
static int actuator_root(double omega, double complex *K, void *user)
{
    const aef_drive_train_t *t = user;
    return aef_drive_train_stiffness(t, omega, t->k, K) != AEF_OK;
}

/* The LCO branches of the bundled fin from the files in dir; 0 or 1. */
static int lco_bench(const char *dir)
{
    enum { NA = 100, NK = 150, NKF = 400 };
    char mp[512], gp[512], err[512];
    aef_modes_file_t mf;
    aef_gaf_file_t g;
    aef_gaf_interp_t gi;
    aef_case_actuator_t ca;
    aef_vg_problem_t p;
    aef_vg_point_t lin;
    aef_vg_iter_opts_t o;
    static aef_lco_point_t out[NA], fine[NA];
    static double complex Ks[32 * 32], K[32 * 32];
    double a[NA], ks[NK], kf[NKF], t0, t1, t2, dmax = 0.0;
    unsigned i, j, br, n, found[2] = {0, 0}, iters[2] = {0, 0};
    snprintf(mp, sizeof mp, "%s/modes/fm_basis.bin", dir);
    snprintf(gp, sizeof gp, "%s/aero/gaf.bin", dir);
    if (aef_modes_read(mp, &mf, NULL, 0) != AEF_OK || aef_gaf_read(gp, &g, NULL, 0) != AEF_OK ||
        aef_case_actuator_load("data/fin/fin.ini", &ca, err, sizeof err) != AEF_OK ||
        mf.nm > 32 || g.nm != mf.nm || aef_gaf_interp_init(&gi, g.nk, g.nm, g.k, g.Q) != AEF_OK) {
        fprintf(stderr, "bench_flutter: cannot load the bundled fin from %s\n", dir);
        return 1;
    }
    n = mf.nm;
    for (i = 0; i < n; ++i) {
        for (j = 0; j < n; ++j) {
            Ks[i * n + j] = mf.Kg[i * n + j];
            K[i * n + j] = mf.Kg[i * n + j] + 4.9e3 * mf.phi_r[i] * mf.phi_r[j];
        }
    }
    for (i = 0; i < NK; ++i) {
        ks[i] = 0.01 * pow(200.0, (double)i / (NK - 1));
    }
    for (i = 0; i < NKF; ++i) {
        kf[i] = 0.01 * pow(200.0, (double)i / (NKF - 1));
    }
    for (i = 0; i < NA; ++i) {
        a[i] = 1.0 + 19.0 * pow(10.0, -3.0 * (1.0 - (double)i / (NA - 1)));
    }
    p.n = n;
    p.M = mf.Mg;
    p.K = K;
    p.Q = &gi;
    p.b_ref = g.b_ref;
    p.rho = 1.206;
    if (aef_vg_flutter(&p, NK, ks, NULL, &br, &lin) != AEF_OK) {
        return 1;
    }
    p.K = Ks;
    o.tol = 0.01;
    o.max_iter = 30;
    o.omega_start = lin.omega;
    t0 = aef_bench_now();
    (void)aef_lco_branch(&p, mf.phi_r, 4.9e3, NULL, NULL, NA, a, NK, ks, &o, out);
    for (i = 0; i < NA; ++i) {
        found[0] += out[i].status == AEF_OK;
        iters[0] += out[i].iterations;
    }
    t1 = aef_bench_now();
    (void)aef_lco_branch(&p, mf.phi_r, 4.9e3, actuator_root, &ca.train, NA, a, NK, ks, &o, out);
    for (i = 0; i < NA; ++i) {
        found[1] += out[i].status == AEF_OK;
        iters[1] += out[i].iterations;
    }
    t2 = aef_bench_now();
    /* the same branch on a finer k grid: the crossings are found by root
     * finding on the interpolated GAFs, so the grid only brackets them */
    (void)aef_lco_branch(&p, mf.phi_r, 4.9e3, actuator_root, &ca.train, NA, a, NKF, kf, &o, fine);
    for (i = 0; i < NA; ++i) {
        if (out[i].status == AEF_OK && fine[i].status == AEF_OK) {
            dmax = fmax(dmax, fabs(out[i].U / fine[i].U - 1.0));
        } else if (out[i].status != fine[i].status) {
            dmax = HUGE_VAL;
        }
    }
    printf("LCO branch, bundled fin (%u modes, %d k): %d amplitudes with K_theta: %.3f s "
           "(%u cycles, %u v-g solves); with the actuator's dynamic stiffness: %.3f s (%u cycles, "
           "%u solves) (target < 1 s each); largest speed change with %d k: %.1e\n",
           n, NK, NA, t1 - t0, found[0], iters[0], t2 - t1, found[1], iters[1], NKF, dmax);
    aef_gaf_interp_free(&gi);
    aef_gaf_file_free(&g);
    aef_modes_file_free(&mf);
    return 0;
}

int main(int argc, char **argv)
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
    t0 = aef_bench_now();
    if (aef_vg_sweep(&p, NK, ks, out) != AEF_OK) {
        return 1;
    }
    t1 = aef_bench_now();
    printf("k-method: %d reduced frequencies, %d modes (tracked): %.3f s (target < 0.2 s)\n", NK,
           N, t1 - t0);
    aef_gaf_interp_free(&gi);
    return argc > 1 ? lco_bench(argv[1]) : 0;
}
