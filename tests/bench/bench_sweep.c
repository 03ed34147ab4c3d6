/*
 * make bench: a time-domain bifurcation sweep of the bundled fin held by
 * its actuator (the table `aefin tables --actuator` writes; the Makefile's
 * bench target makes it): 40 airspeeds up and 39 down, 2 s simulated
 * each at 0.1 ms, by the runtime's integrator (target: the 40 up in under
 * 10 s) and by CVODE, the ratio of their times printed.
 */
#include <stdio.h>
#include <stdlib.h>

#include "aefin/sim/bifurcation.h"
#include "aefin/io/table.h"
#include "bench_clock.h"

int main(int argc, char **argv)
{
    enum { NU = 40 };
    static aef_bif_point_t pts[2][2 * NU - 1];
    char path[512];
    double U[NU], x0[AEF_MAX_STATES], t[2];
    aef_model_t m;
    void *blob;
    unsigned i, g, lco[2] = {0, 0};
    if (argc < 2) {
        return 0; /* the fin's table comes from the bench target */
    }
    snprintf(path, sizeof path, "%s/tables/model.blob", argv[1]);
    if (aef_table_read_blob(path, &blob, &m) != AEF_OK || aef_model_start(&m, 0, 2.0, x0)) {
        fprintf(stderr, "bench_sweep: cannot read the table %s\n", path);
        return 1;
    }
    for (i = 0; i < NU; ++i) {
        U[i] = 200.0 + 240.0 * i / (NU - 1);
    }
    for (g = 0; g < 2; ++g) {
        const double t0 = aef_bench_now();
        if (aef_bif_sweep(&m, 1.206, NU, U, x0, (aef_integrator_t)g, 2.0, 1e-4, 0.5, pts[g]) !=
            AEF_OK) {
            return 1;
        }
        t[g] = aef_bench_now() - t0;
        for (i = 0; i < 2 * NU - 1; ++i) {
            lco[g] += pts[g][i].ex.motion == AEF_MOTION_LCO;
        }
    }
    printf("bifurcation sweep, bundled fin with its actuator: %d speeds up and %d down, 2 s each: "
           "runtime %.2f s (%.2f s for the 40 up; target < 10 s), CVODE %.1f s, ratio %.0f; %u "
           "and %u limit cycles\n",
           NU, NU - 1, t[0], t[0] * NU / (2 * NU - 1), t[1], t[1] / t[0], lco[0], lco[1]);
    free(blob);
    return 0;
}
