/*
 * make bench: assembling and extracting 10 modes of cantilever plate models
 * of about 1,000, 3,000 and 10,000 free DOFs (MITC4, 5 free DOFs per node),
 * times side by side and the growth exponent between sizes. Target: 10
 * modes of the 3,000-DOF model in under 2 s on this project's machines.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>

#include "aefin/fem/fem.h"
#include "bench_clock.h"

int main(void)
{
    static const unsigned sides[] = {13, 24, 44};
    const aef_fem_material_t mat = aef_fem_isotropic(70e9, 0.3, 2700.0);
    double prev_dof = 0.0, prev_t = 0.0;
    size_t s;
    printf("FE modes: cantilever square plate, MITC4, 10 modes\n");
    printf("  %8s %10s %10s %10s %12s %8s\n", "free DOF", "assemble s", "modes s",
           "total s", "growth exp.", "f1 (Hz)");
    for (s = 0; s < sizeof sides / sizeof sides[0]; ++s) {
        const unsigned n = sides[s], nn = n + 1;
        aef_fem_t f;
        aef_fem_modes_t md;
        double t0, t1, t2, dof = 5.0 * nn * n;
        unsigned i, j;
        t0 = aef_bench_now();
        if (aef_fem_create(&f, nn * nn) != AEF_OK) {
            printf("  out of memory at %u x %u\n", n, n);
            return 1;
        }
        for (j = 0; j < nn; ++j) {
            for (i = 0; i < nn; ++i) {
                aef_fem_node(&f, j * nn + i, (double)i / n, (double)j / n, 0.0);
            }
        }
        for (j = 0; j < n; ++j) {
            for (i = 0; i < n; ++i) {
                const unsigned q[4] = {j * nn + i, j * nn + i + 1, (j + 1) * nn + i + 1,
                                       (j + 1) * nn + i};
                aef_fem_add_quad4(&f, q, 0.01, &mat);
            }
        }
        for (j = 0; j < nn; ++j) {
            aef_fem_fix(&f, j * nn, 63);
        }
        t1 = aef_bench_now();
        if (aef_fem_modes(&f, 10, &md) != AEF_OK) {
            printf("  modes failed at %u x %u\n", n, n);
            return 1;
        }
        t2 = aef_bench_now();
        printf("  %8.0f %10.3f %10.3f %10.3f %12s %8.2f\n", dof, t1 - t0, t2 - t1, t2 - t0,
               s == 0 ? "-" : "", md.freq[0]);
        if (s > 0) {
            printf("  %8s %10s %10s %10s %12.2f\n", "", "", "", "",
                   log((t2 - t0) / prev_t) / log(dof / prev_dof));
        }
        prev_dof = dof;
        prev_t = t2 - t0;
        aef_fem_modes_free(&md);
        aef_fem_free(&f);
    }
    return 0;
}
