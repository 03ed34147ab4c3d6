/*
 * make bench: the doublet-lattice matrices for about 200, 800 and 2,000
 * boxes (a rectangular wing, Mach 0.7, k = 0.5): the time for the kernel
 * part (D at one k, parabolic, quartic, doublet point) and for its LU
 * factorization, kernel evaluations per second, and ten reduced
 * frequencies in one shared-geometry pass, single-threaded and with all
 * OpenMP threads (OpenBLAS threads for the LU when the LAPACK is
 * OpenBLAS). Targets: D and its factorization for 2,000 boxes in under
 * 1 s (parabolic); quartic no more than twice parabolic.
 * Memory: 16 n^2 bytes per frequency held plus 8 n^2 for the steady part.
 */
#define _POSIX_C_SOURCE 200809L
#include <complex.h>
#include <dlfcn.h>
#include <lapacke.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "aefin/aero/dlm.h"
#include "bench_clock.h"

static void set_threads(int n)
{
#ifdef _OPENMP
    omp_set_num_threads(n);
#else
    (void)n;
#endif
}

/* OpenBLAS's thread count, when the LAPACK in use is OpenBLAS (found at
 * run time: the build does not depend on it). 0 if it is not. */
static int blas_threads(int n)
{
    void (*set)(int);
    void *sym = dlsym(RTLD_DEFAULT, "openblas_set_num_threads");
    if (sym == NULL) {
        return 0;
    }
    memcpy(&set, &sym, sizeof set); /* object to function pointer, POSIX */
    set(n);
    return 1;
}

static int max_threads(void)
{
#ifdef _OPENMP
    return omp_get_num_procs();
#else
    return 1;
#endif
}

int main(void)
{
    static const unsigned nc[3] = {10, 20, 25}, ns[3] = {20, 40, 80};
    static const char *name[3] = {"parabolic", "quartic", "point (DHM)"};
    const int nt = max_threads();
    unsigned c, s, q;
    const int have_blas_threads = blas_threads(1);
    printf("doublet lattice, rectangular wing AR 4, Mach 0.7, k = 0.5; 1 and %d threads (OpenMP"
           " for D; OpenBLAS for LAPACK's zgetrf%s)\n",
           nt, have_blas_threads ? "" : ": not OpenBLAS, LU threads as the library's");
    printf("  %6s %-12s %9s %9s %11s %8s %8s %10s %10s\n", "boxes", "scheme", "D 1t s", "D all s",
           "kernel/s 1t", "LU 1t s", "LU all s", "D+LU 1t s", "D+LU all s");
    for (c = 0; c < 3; ++c) {
        aef_aero_panel_t p = {{0.0, 0.0, 0.0}, 1.0, {0.0, 4.0, 0.0}, 1.0, nc[c], ns[c], NULL, NULL};
        aef_aero_mesh_t m;
        double complex *D[10];
        lapack_int *piv;
        double tpar = 0.0;
        if (aef_aero_mesh_build(&p, 1, &m) != AEF_OK) {
            return 1;
        }
        piv = malloc(m.nbox * sizeof *piv);
        for (q = 0; q < 10; ++q) {
            D[q] = malloc((size_t)m.nbox * m.nbox * sizeof *D[q]);
            if (D[q] == NULL || piv == NULL) {
                printf("  out of memory at %u boxes\n", m.nbox);
                return 1;
            }
        }
        for (s = 0; s < 3; ++s) {
            aef_dlm_opts_t o;
            double t0, t1, t2, t3, t4;
            const double k = 0.5;
            aef_dlm_opts_default(&o, (aef_dlm_scheme_t)s);
            o.mach = 0.7;
            o.b_ref = 0.5;
            set_threads(1);
            t0 = aef_bench_now();
            aef_dlm_matrix(&m, &o, k, D[0]);
            t1 = aef_bench_now();
            set_threads(nt);
            aef_dlm_matrix(&m, &o, k, D[1]);
            t2 = aef_bench_now();
            /* the factorization as aef_dlm_lu_solve makes it (row-major D
             * factored as the column-major D^T, no copies) */
            blas_threads(1);
            LAPACKE_zgetrf(LAPACK_COL_MAJOR, (lapack_int)m.nbox, (lapack_int)m.nbox,
                           (lapack_complex_double *)D[0], (lapack_int)m.nbox, piv);
            t3 = aef_bench_now();
            blas_threads(nt);
            LAPACKE_zgetrf(LAPACK_COL_MAJOR, (lapack_int)m.nbox, (lapack_int)m.nbox,
                           (lapack_complex_double *)D[1], (lapack_int)m.nbox, piv);
            t4 = aef_bench_now();
            blas_threads(1);
            if (s == 0) {
                tpar = t1 - t0;
            }
            printf("  %6u %-12s %9.3f %9.3f %11.3g %8.3f %8.3f %10.3f %10.3f\n", m.nbox, name[s],
                   t1 - t0, t2 - t1, aef_dlm_kernel_count(&m, &o) / (t1 - t0), t3 - t2, t4 - t3,
                   t1 - t0 + t3 - t2, t2 - t1 + t4 - t3);
            if (s == 1) {
                printf("  %6s quartic / parabolic kernel time: %.2f (target <= 2)\n", "",
                       (t1 - t0) / tpar);
            }
        }
        {
            /* ten reduced frequencies: one pass sharing the geometry vs ten */
            double ks[10], t0, t1, t2;
            aef_dlm_opts_t o;
            for (q = 0; q < 10; ++q) {
                ks[q] = 0.1 * (q + 1);
            }
            aef_dlm_opts_default(&o, AEF_DLM_PARABOLIC);
            o.mach = 0.7;
            o.b_ref = 0.5;
            set_threads(1);
            t0 = aef_bench_now();
            aef_dlm_matrices(&m, &o, 10, ks, D);
            t1 = aef_bench_now();
            for (q = 0; q < 10; ++q) {
                aef_dlm_matrix(&m, &o, ks[q], D[q]);
            }
            t2 = aef_bench_now();
            printf("  %6u 10 k, parabolic, 1 thread: shared pass %.3f s, one by one %.3f s "
                   "(%.2f); memory %.0f MB per k\n",
                   m.nbox, t1 - t0, t2 - t1, (t2 - t1) / (t1 - t0),
                   16.0 * m.nbox * m.nbox / 1048576.0);
        }
        for (q = 0; q < 10; ++q) {
            free(D[q]);
        }
        free(piv);
        aef_aero_mesh_free(&m);
    }
    return 0;
}
