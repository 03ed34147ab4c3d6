/* aefin runtime: windowed amplitude of a signal (aefin/rt/monitor.h). */
#include "aefin/rt/monitor.h"

/* x - x is 0 for finite x, NaN for NaN and infinities: no libm needed */
static int finite(aef_real_t x)
{
    return x - x == AEF_R(0.0);
}

aef_status_t aef_monitor_init_cfg(unsigned long signature, size_t size,
                                  aef_monitor_t *m, aef_real_t window)
{
    const aef_status_t st =
        aef_config_check(signature, size, sizeof(aef_monitor_t));
    if (st != AEF_OK) {
        return st;
    }
    if (m == 0) {
        return AEF_ERR_NULL;
    }
    if (!finite(window) || !(window > AEF_R(0.0))) {
        return AEF_ERR_RANGE;
    }
    m->window = window;
    m->t_end = AEF_R(0.0);
    m->lo = m->hi = AEF_R(0.0);
    m->amp = m->bias = AEF_R(0.0);
    m->windows = 0;
    m->started = 0;
    return AEF_OK;
}

aef_status_t aef_monitor_update(aef_monitor_t *m, aef_real_t t, aef_real_t x)
{
    if (m == 0) {
        return AEF_ERR_NULL;
    }
    if (!finite(t) || !finite(x)) {
        return AEF_ERR_NONFINITE;
    }
    if (!m->started) {
        m->started = 1;
        m->t_end = t + m->window;
        m->lo = m->hi = x;
        return AEF_OK;
    }
    if (t < m->t_end - m->window) {
        return AEF_ERR_RANGE; /* before the current window began */
    }
    if (t >= m->t_end) {
        m->amp = AEF_R(0.5) * (m->hi - m->lo);
        m->bias = AEF_R(0.5) * (m->hi + m->lo);
        ++m->windows;
        m->t_end += m->window;
        if (t >= m->t_end) { /* a gap: start afresh at t */
            m->t_end = t + m->window;
        }
        m->lo = m->hi = x;
        return AEF_OK;
    }
    if (x < m->lo) {
        m->lo = x;
    }
    if (x > m->hi) {
        m->hi = x;
    }
    return AEF_OK;
}

aef_status_t aef_monitor_amplitude(const aef_monitor_t *m, aef_real_t *amp, aef_real_t *bias)
{
    if (m == 0) {
        return AEF_ERR_NULL;
    }
    if (m->windows == 0) {
        return AEF_ERR_RANGE;
    }
    if (amp != 0) {
        *amp = m->amp;
    }
    if (bias != 0) {
        *bias = m->bias;
    }
    return AEF_OK;
}
