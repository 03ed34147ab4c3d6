/*
 * The runtime in firmware: the bundled fin held by its actuator, from the
 * C table `aefin tables` emits (model.c and model.h, which declare
 * `extern const aef_model_t aef_table_fin;`). Build it with the table and
 * the runtime alone:
 *
 *   aefin tables data/fin/fin.ini --actuator -o tab ...   (README.md)
 *   cc -std=c99 -Itab firmware_loop.c tab/model.c \
 *      $(pkg-config --cflags --libs aefin-rt) -o firmware_loop
 *
 * No heap, no stdio in fin_watch: all state is in static storage, and
 * every call's status is checked.
 */
#include "aefin/rt/monitor.h"
#include "aefin/rt/sim.h"
#include "model.h"

static aef_sim_t sim;     /* the integrator's whole state */
static aef_monitor_t mon; /* the joint's amplitude over 50 ms windows */

/*
 * fin_watch: fly `seconds` at airspeed U (m/s) and density rho (kg/m^3)
 * after a command-torque pulse (pulse N m on the motor for 5 ms), one
 * control tick of 0.1 ms per step, and give the load-link joint's
 * amplitude over the last 50 ms window in half-gaps. Returns AEF_OK or
 * the first failing call's status (AEF_DIVERGED: the joint went past 100
 * half-gaps).
 */
aef_status_t fin_watch(double U, double rho, double seconds, double pulse, double *amp);

aef_status_t fin_watch(double U, double rho, double seconds, double pulse, double *amp)
{
    const aef_model_t *m = &aef_table_fin;
    const double h = 1e-4;
    const double delta = m->joint_delta[0];
    const unsigned long n = (unsigned long)(seconds / h + 0.5);
    unsigned long k;
    /* the state space at (U, rho) and its transition matrices; in flight,
     * aef_sim_set_condition redoes this when U or rho change */
    aef_status_t st = aef_sim_init(&sim, m, U, rho, h);
    if (st == AEF_OK) {
        st = aef_sim_set_bounds(&sim, 100.0 * delta, 0.0); /* divergence guard */
    }
    if (st == AEF_OK) {
        st = aef_monitor_init(&mon, 0.05);
    }
    for (k = 0; k < n && st == AEF_OK; ++k) {
        const double u[2] = {k < 50 ? pulse : 0.0, 0.0}; /* command torque, root moment */
        double eps;
        st = aef_sim_step(&sim, u);
        if (st == AEF_OK) {
            st = aef_sim_joint(&sim, 0, &eps); /* the transmission's deflection, rad */
        }
        if (st == AEF_OK) {
            st = aef_monitor_update(&mon, (double)(k + 1) * h, eps / delta);
        }
    }
    if (st == AEF_OK) {
        st = aef_monitor_amplitude(&mon, amp, 0);
    }
    return st;
}

#ifndef AEF_EXAMPLE_NO_MAIN
#include <stdio.h> /* the host's report only */

int main(void)
{
    double amp = 0.0;
    const aef_status_t st = fin_watch(380.0, 1.206, 2.0, 0.05, &amp);
    printf("joint amplitude %.4g half-gaps (%s)\n", amp, aef_status_str(st));
    return st == AEF_OK ? 0 : 1;
}
#endif
