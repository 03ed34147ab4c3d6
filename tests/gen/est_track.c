/* The estimator's freeplay tracking scenario (est_track.h). */
#include "est_track.h"

#include <math.h>
#include <string.h>

#include "aef_test.h"
#include "aefin/rt/sensors.h"

#define H 0.005

double est_track_gauss(unsigned long *seed)
{
    const double u1 = 0.5 * (1.0 + aef_test_uniform(seed)),
                 u2 = 0.5 * (1.0 + aef_test_uniform(seed));
    return sqrt(-2.0 * log(u1)) * cos(2.0 * 3.14159265358979323846 * u2);
}

aef_status_t est_track_kick(aef_sim_t *s, double qacc, double h, unsigned long *seed)
{
    const aef_ssm_t *ssm = &aef_sim_active(s)->ssm;
    aef_real_t x[AEF_MAX_STATES];
    const double l11 = sqrt(qacc * h * h * h / 3.0), l21 = qacc * h * h / 2.0 / l11,
                 l22 = sqrt(qacc * h - l21 * l21);
    unsigned i;
    memcpy(x, aef_sim_state(s), ssm->nx * sizeof x[0]);
    for (i = 0; i < ssm->n; ++i) {
        const double g1 = est_track_gauss(seed), g2 = est_track_gauss(seed);
        x[i] += (aef_real_t)(l11 * g1);
        x[ssm->n + i] += (aef_real_t)(l21 * g1 + l22 * g2);
    }
    return aef_sim_set_state(s, x, s->t);
}

aef_status_t est_track_measure(const aef_sim_t *s, const double *sd, unsigned long *seed,
                               aef_real_t *y)
{
    const aef_ssm_t *ssm = &aef_sim_active(s)->ssm;
    const aef_status_t st = aef_sensors_eval(ssm, aef_sim_state(s), NULL, y);
    unsigned i;
    for (i = 0; i < ssm->model->n_y; ++i) {
        y[i] += (aef_real_t)(sd[i] * est_track_gauss(seed));
    }
    return st;
}

aef_status_t est_track_run(const aef_model_t *m, aef_sim_t *truth, aef_sim_t *fsim,
                           aef_est_t *est, aef_est_ws_t *ws, est_track_t *out)
{
    const aef_real_t r[3] = {AEF_R(0.01), AEF_R(1.0), AEF_R(1.0)},
                     ymax[3] = {AEF_R(100.0), AEF_R(0.0), AEF_R(0.0)};
    const double sd[3] = {0.1, 0.0, 0.0}, U = 5.099 * 25.0;
    aef_real_t y[AEF_MAX_SENSORS], x0[AEF_MAX_STATES];
    double err2 = 0.0, var = 0.0;
    unsigned long seed = 2027ul;
    unsigned k, n = 0;
    aef_status_t st;
    memset(out, 0, sizeof *out);
    memset(x0, 0, sizeof x0);
    if ((st = aef_sim_init(truth, m, (aef_real_t)U, AEF_R(1.225), (aef_real_t)H)) != AEF_OK ||
        (st = aef_sim_init(fsim, m, (aef_real_t)U, AEF_R(1.225), (aef_real_t)H)) != AEF_OK) {
        return st;
    }
    x0[1] = (aef_real_t)(4.553 * EST_TRACK_DELTA);
    if ((st = aef_sim_set_state(truth, x0, AEF_R(0.0))) != AEF_OK) {
        return st;
    }
    x0[1] = AEF_R(0.0);
    if ((st = aef_sim_set_state(fsim, x0, AEF_R(0.0))) != AEF_OK ||
        (st = aef_est_init(est, fsim, 1u | 4u, r, ymax, (aef_real_t)EST_TRACK_QACC, ws)) !=
            AEF_OK) {
        return st;
    }
    for (k = 0; k < 8000u; ++k) { /* 40 s */
        aef_real_t et, ee, v;
        aef_status_t want = AEF_OK;
        if ((st = aef_sim_step(truth, NULL)) != AEF_OK ||
            (st = est_track_kick(truth, EST_TRACK_QACC, H, &seed)) != AEF_OK ||
            (st = est_track_measure(truth, sd, &seed, y)) != AEF_OK) {
            return st;
        }
        if (k % 97u == 0u) {
            y[0] = (aef_real_t)NAN;
            want = AEF_ERR_NONFINITE;
            ++out->fed_bad;
        } else if (k % 101u == 0u) {
            y[0] = AEF_R(1e3);
            want = AEF_ERR_RANGE;
            ++out->fed_bad;
        }
        st = aef_est_step(est, NULL, y);
        if (st != want || est->skipped_last != (want == AEF_OK ? 0u : 1u)) {
            ++out->bad_status;
        }
        if (k < 7000u) {
            continue;
        }
        if ((st = aef_sim_joint(truth, 0, &et)) != AEF_OK ||
            (st = aef_est_joint(est, 0, &ee, &v)) != AEF_OK) {
            return st;
        }
        err2 += ((double)ee - (double)et) * ((double)ee - (double)et);
        var += (double)v;
        out->amp = fmax(out->amp, fabs((double)et));
        ++n;
    }
    out->rms_err = sqrt(err2 / n);
    out->rms_sd = sqrt(var / n);
    return AEF_OK;
}
