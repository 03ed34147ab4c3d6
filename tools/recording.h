/*
 * `aefin sim --record`: a recording of what a fin's sensors would give in
 * flight, for `aefin monitor` (tools/cmd_monitor.c) and for firmware
 * tests: process noise into the time response, the table's sensor outputs
 * at each output sample with sensor noise, and the truth to judge an
 * estimator by.
 *
 * Process noise: a random root moment (the table's input u1, N m), white
 * samples of standard deviation moment_sd every 1 / (2 band) s (band in
 * Hz; every dt when band is 0 or above 1 / (2 dt)), interpolated linearly
 * (so its spectrum is flat up to about band and falls off above: a gust
 * or turbulence excites the fin's low modes, not its kilohertz ones),
 * added to the --input series if one is given; both integrators fly it.
 * Sensor noise: Gaussian, standard deviation accel_sd (m/s^2) on each
 * accelerometer and angle_sd (rad or m) on each position output, white
 * (corner 0) or a first-order process of corner frequency `corner` (Hz:
 * n_k = a n_k-1 + sqrt(1 - a^2) w_k, a = exp(-2 pi corner dt), the same
 * standard deviation, its spectrum flat below the corner and falling as
 * 1 / f^2 above); no noise on the outputs to estimate. Deviates: Box-Muller on a 64-bit
 * xorshift generator from seed, so that a seed gives the same recording on
 * every host.
 *
 * The recording (CSV, aefin/io/csv.h):
 *   t (s), U (m/s), rho (kg/m^3), mach (-), y1..yN (the table's outputs in
 *   their order, each in its units: m/s^2 for an accelerometer, rad or m
 *   for a position, the noise added; the outputs to estimate without
 *   noise), true_eps1..true_epsJ (each joint's deflection from its gap
 *   centre over its half-gap, noise-free: the truth)
 * A comment line lists each output's kind.
 */
#ifndef AEF_TOOLS_SIM_RECORD_H
#define AEF_TOOLS_SIM_RECORD_H

#include "aefin/sim/input_series.h"
#include "aefin/rt/model.h"

typedef struct aef_record_opts {
    double moment_sd;      /* N m, >= 0 */
    double band;           /* Hz, >= 0: the moment's bandwidth (0: 1 / (2 dt)) */
    double accel_sd;       /* m/s^2, >= 0 */
    double angle_sd;       /* rad or m, >= 0 */
    double corner;         /* Hz, >= 0: the sensor noise's corner (0: white) */
    unsigned long seed;
} aef_record_opts_t;

/* The 64-bit xorshift* generator and its standard normal deviates. */
typedef struct aef_gauss {
    unsigned long long s;
    double spare;
    int have;
} aef_gauss_t;
void aef_gauss_seed(aef_gauss_t *g, unsigned long seed);
double aef_gauss_next(aef_gauss_t *g);

/*
 * aef_record_noise: the input series `in` (n = 0 for none; replaced) with
 * the process noise added over [0, T] at samples dt apart. AEF_OK or
 * AEF_ERR_NOMEM (in unchanged).
 */
aef_status_t aef_record_noise(aef_input_series_t *in, double T, double dt,
                              const aef_record_opts_t *o);

/*
 * aef_record_write: the recording at path of ns states x (ns x nx,
 * row-major, the state space's of aefin/rt/ssm.h) at t = k dt, of model m
 * flown at U[k] (m/s, ns entries: a ramp's speeds), rho with the inputs in
 * (NULL or n = 0: none; not changed). AEF_OK, AEF_ERR_NOMEM,
 * aef_ssm_build's and the CSV's statuses.
 */
aef_status_t aef_record_write(const char *path, const aef_model_t *m, const double *U, double rho,
                              const double *x, unsigned ns, double dt, aef_input_series_t *in,
                              const aef_record_opts_t *o);

#endif /* AEF_TOOLS_SIM_RECORD_H */
