/*
 * make bench: the integrator's switch steps against its normal steps on
 * the bundled fin's two tables (the bench target makes them): the root
 * spring with a 0.5 mrad freeplay at 274.874 m/s and the actuator's drive
 * train at 380 m/s, both at 1.206 kg/m^3 and h 0.1 ms, inside their limit
 * cycles (2 s to settle from a 2 half-gap start, then 8000 steps). Per
 * step: the multiply-adds the integrator counts (aef_sim_t.ops_last,
 * exact, the same on every target) and the wall-clock time (the mean of
 * the switch steps against the median step: a single step's wall time is
 * at the mercy of the host's interrupts); the ratio of the largest switch
 * step to the median step is the figure the real-time target (12) is
 * about, measured in instructions on Cortex-M by make test-embedded.
 */
#include <stdio.h>
#include <stdlib.h>

#include "aefin/sim/bifurcation.h"
#include "aefin/rt/sim.h"
#include "aefin/io/table.h"
#include "bench_clock.h"

#define STEPS 8000

static aef_sim_t sim;
static unsigned long ops[STEPS];
static double wall[STEPS];
static int slow[STEPS];

static int cmp_ul(const void *a, const void *b)
{
    const unsigned long x = *(const unsigned long *)a, y = *(const unsigned long *)b;
    return x < y ? -1 : x > y;
}

static int cmp_d(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static int run(const char *dir, const char *name, double U)
{
    char path[512];
    double x0[AEF_MAX_STATES], sw_sum = 0.0;
    unsigned long k, nslow = 0, ops_sw = 0;
    aef_model_t m;
    void *blob;
    snprintf(path, sizeof path, "%s/%s/model.blob", dir, name);
    if (aef_table_read_blob(path, &blob, &m) != AEF_OK || aef_model_start(&m, 0, 2.0, x0) ||
        aef_sim_init(&sim, &m, U, 1.206, 1e-4) != AEF_OK ||
        aef_sim_set_state(&sim, x0, 0.0) != AEF_OK) {
        fprintf(stderr, "bench_switch: cannot run the table %s\n", path);
        return 1;
    }
    for (k = 0; k < 20000; ++k) {
        aef_sim_step(&sim, NULL);
    }
    for (k = 0; k < STEPS; ++k) {
        const unsigned long before = sim.slow_steps;
        const double t0 = aef_bench_now();
        aef_sim_step(&sim, NULL);
        wall[k] = aef_bench_now() - t0;
        ops[k] = sim.ops_last;
        slow[k] = sim.slow_steps != before;
        if (slow[k]) {
            ++nslow;
            sw_sum += wall[k];
            ops_sw = ops[k] > ops_sw ? ops[k] : ops_sw;
        }
    }
    qsort(ops, STEPS, sizeof ops[0], cmp_ul);
    qsort(wall, STEPS, sizeof wall[0], cmp_d);
    printf("  %-9s %3u %5u %3u %3u %9lu %9lu %9lu %7.2f %9lu %8.0f %8.0f %7.2f\n", name, aef_sim_active(&sim)->ssm.nx,
           (unsigned)nslow, aef_sim_active(&sim)->ngrid, aef_sim_active(&sim)->nterms, ops[STEPS / 2], ops[STEPS * 99 / 100], ops_sw,
           (double)ops_sw / (double)ops[STEPS / 2],
           AEF_SIM_WORK_BOUND(aef_sim_active(&sim)->ssm.nx, aef_sim_active(&sim)->ssm.nv, aef_sim_active(&sim)->ssm.nj, aef_sim_active(&sim)->ngrid, aef_sim_active(&sim)->nterms),
           1e9 * wall[STEPS / 2], 1e9 * (nslow ? sw_sum / (double)nslow : 0.0),
           nslow ? sw_sum / (double)nslow / wall[STEPS / 2] : 0.0);
    free(blob);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        return 0; /* the fin's tables come from the bench target */
    }
    printf("switch steps, bundled fin, %d steps in the limit cycle (multiply-adds: exact; "
           "ns: wall clock)\n", STEPS);
    printf("  %-9s %3s %5s %3s %3s %9s %9s %9s %7s %9s %8s %8s %7s\n", "table", "nx", "switch",
           "N", "K", "MAC med", "MAC p99", "MAC max", "max/med", "bound", "ns med", "ns sw",
           "sw/med");
    return run(argv[1], "root", 274.874) || run(argv[1], "tables", 380.0);
}
