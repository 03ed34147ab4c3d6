/* aefin runtime: sensor outputs of a model table (aefin/rt/sensors.h). */
#include "aefin/rt/sensors.h"

aef_status_t aef_sensors_eval(const aef_ssm_t *ssm, const aef_real_t *x, const aef_real_t *u,
                              aef_real_t *y)
{
    aef_real_t dx[AEF_MAX_STATES];
    const aef_model_t *m;
    unsigned i, k, n;
    int have_dx = 0;
    if (ssm == NULL || x == NULL || ssm->model == NULL) {
        return AEF_ERR_NULL;
    }
    m = ssm->model;
    if (m->n_y == 0) {
        return AEF_OK;
    }
    if (y == NULL) {
        return AEF_ERR_NULL;
    }
    n = ssm->n;
    for (i = 0; i < m->n_y; ++i) {
        const aef_real_t *row = m->sensor_row + (size_t)i * n;
        const aef_real_t *q = x; /* q, or q'' (the velocities' derivative) */
        aef_real_t s = AEF_R(0.0);
        if (m->sensor_kind[i] == AEF_R(AEF_SENSOR_ACCEL)) {
            if (!have_dx) {
                aef_ssm_rhs(ssm, x, u, dx, NULL);
                have_dx = 1;
            }
            q = dx + n;
        }
        for (k = 0; k < n; ++k) {
            s += row[k] * q[k];
        }
        y[i] = s;
    }
    return AEF_OK;
}
