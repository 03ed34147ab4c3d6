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
 * No heap, no stdio in fin_watch and fin_monitor: all state is in static
 * storage, and every call's status is checked.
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

/*
 * fin_monitor: the monitoring firmware of the same fin. Here the fin
 * itself is a second integrator (`plant`, the truth a flight would give)
 * read through the table's sensors: the three accelerometers (m/s^2) and
 * the root encoder (rad); the load-link joint and the motor angle are not
 * fed. The estimator reconstructs the joint's deflection from them each
 * tick, and the watch judges the motion from that estimate, against the
 * linear flutter speed the model gives at rho. After `seconds` of flight
 * after the pulse: *motion (aef_watch_class_t), the joint amplitude *amp
 * the watch found (half-gaps, from the estimate), and the plant's own,
 * *amp_true (half-gaps, over the last 50 ms). Returns AEF_OK or the
 * first failing call's status.
 */
#include "aefin/rt/estimator.h"
#include "aefin/rt/lco_watch.h"
#include "aefin/rt/margin.h"
#include "aefin/rt/sensors.h"

static aef_sim_t plant;      /* the fin in flight (a test's stand-in) */
static aef_est_t est;        /* the estimator, propagating with `sim` */
static aef_est_ws_t est_ws;  /* its gains' computation */
static aef_watch_t watch;
static aef_margin_ws_t margin_ws;

aef_status_t fin_monitor(double U, double rho, double seconds, double pulse, int *motion,
                         double *amp, double *amp_true);

aef_status_t fin_monitor(double U, double rho, double seconds, double pulse, int *motion,
                         double *amp, double *amp_true)
{
    const aef_model_t *m = &aef_table_fin;
    const double h = 1e-4, delta = m->joint_delta[0];
    /* noise variances the filter assumes: accelerometers 0.1 m/s^2, the
     * encoder 1e-5 rad (the samples here are exact: a bench check) */
    const double r[6] = {1e-2, 1e-2, 1e-2, 1e-10, 1e-10, 1e-10};
    const unsigned used = 0x0fu; /* outputs 1..4: the accelerometers, the encoder */
    const unsigned long n = (unsigned long)(seconds / h + 0.5);
    double uf = 0.0, wf = 0.0;
    unsigned long k;
    aef_status_t st = aef_sim_init(&plant, m, U, rho, h);
    if (st == AEF_OK) {
        st = aef_sim_init(&sim, m, U, rho, h); /* the estimate starts at rest */
    }
    if (st == AEF_OK) {
        st = aef_est_init(&est, &sim, used, r, 0, 1.0, &est_ws);
    }
    if (st == AEF_OK) {
        st = aef_watch_init(&watch, m, 0, 0); /* the default thresholds, no limit alarms */
    }
    if (st == AEF_OK) { /* in flight: a background task, again when rho changes */
        st = aef_flutter_speed(m, rho, 0.2 * U, 5.0 * U, 40, 1e-6, &margin_ws, &uf, &wf);
    }
    if (st == AEF_OK) {
        st = aef_watch_set_condition(&watch, U, uf, wf / 6.283185307179586);
    }
    if (st == AEF_OK) {
        st = aef_monitor_init(&mon, 0.05);
    }
    for (k = 0; k < n && st == AEF_OK; ++k) {
        const double u[2] = {k < 50 ? pulse : 0.0, 0.0};
        double y[AEF_MAX_SENSORS], eps, eps_true;
        st = aef_sim_step(&plant, u); /* the fin flies a tick ... */
        if (st == AEF_OK) { /* ... and its sensors are sampled */
            st = aef_sensors_eval(&aef_sim_active(&plant)->ssm, aef_sim_state(&plant), u, y);
        }
        if (st == AEF_OK) { /* the firmware's tick: the samples in, the estimate out */
            st = aef_est_step(&est, u, y);
        }
        if (st == AEF_OK) {
            st = aef_est_joint(&est, 0, &eps, 0);
        }
        if (st == AEF_OK) {
            st = aef_watch_update(&watch, (double)(k + 1) * h, eps, y);
        }
        if (st == AEF_OK) {
            st = aef_sim_joint(&plant, 0, &eps_true);
        }
        if (st == AEF_OK) {
            st = aef_monitor_update(&mon, (double)(k + 1) * h, eps_true / delta);
        }
    }
    if (st == AEF_OK) {
        st = aef_monitor_amplitude(&mon, amp_true, 0);
    }
    *motion = (int)watch.motion;
    *amp = watch.amplitude;
    return st;
}

#ifndef AEF_EXAMPLE_NO_MAIN
#include <stdio.h> /* the host's report only */

int main(void)
{
    double amp = 0.0, est_amp = 0.0, true_amp = 0.0;
    int motion = 0;
    aef_status_t st = fin_watch(380.0, 1.206, 2.0, 0.05, &amp);
    printf("joint amplitude %.4g half-gaps (%s)\n", amp, aef_status_str(st));
    if (st == AEF_OK) {
        st = fin_monitor(380.0, 1.206, 2.0, 0.05, &motion, &est_amp, &true_amp);
        printf("monitor: %s, %.4g half-gaps from the sensors (the fin's: %.4g) (%s)\n",
               aef_watch_class_name((aef_watch_class_t)motion), est_amp, true_amp,
               aef_status_str(st));
    }
    return st == AEF_OK ? 0 : 1;
}
#endif
