/* aefin runtime: the limit-cycle and flutter-margin watch (lco_watch.h). */
#include "aefin/rt/lco_watch.h"

#include <math.h>
#include <string.h>

#define G0 AEF_R(9.80665)

void aef_watch_params_default(aef_watch_params_t *p)
{
    if (p == NULL) {
        return;
    }
    memset(p, 0, sizeof *p);
    p->quiet = AEF_R(1.0);
    p->band = AEF_R(0.1);
    p->lco_tol = AEF_R(0.03);
    p->n_cycles = 6u;
    p->t_quiet = AEF_R(1.0);
    p->stuck_samples = 200u;
    p->band_ratio = AEF_R(0.25);
    p->f_max = AEF_R(0.0);
}

static int params_ok(const aef_watch_params_t *p)
{
    const aef_real_t v[12] = {p->quiet,        p->band,        p->lco_tol,   p->t_quiet,
                              p->amp_limit,    p->amp_hyst,    p->acc_limit, p->acc_hyst,
                              p->margin_limit, p->margin_hyst, p->band_ratio, p->f_max};
    unsigned i;
    for (i = 0; i < 12; ++i) {
        if (!isfinite(v[i]) || v[i] < AEF_R(0.0)) {
            return 0;
        }
    }
    return p->band > AEF_R(0.0) && p->band_ratio < AEF_R(1.0) && p->lco_tol > AEF_R(0.0) &&
           p->t_quiet > AEF_R(0.0) &&
           p->n_cycles >= 3u && p->n_cycles <= AEF_WATCH_CYCLES && p->stuck_samples >= 2u;
}

aef_status_t aef_watch_init_cfg(unsigned long signature, size_t size, aef_watch_t *w,
                                const aef_model_t *m, unsigned joint,
                                const aef_watch_params_t *p)
{
    const aef_status_t st = aef_config_check(signature, size, sizeof(aef_watch_t));
    aef_watch_params_t d;
    if (st != AEF_OK) {
        return st;
    }
    if (w == NULL || m == NULL) {
        return AEF_ERR_NULL;
    }
    if (p == NULL) {
        aef_watch_params_default(&d);
        p = &d;
    }
    if (joint >= m->nj || !(m->joint_delta[joint] > AEF_R(0.0)) || !params_ok(p)) {
        return AEF_ERR_RANGE;
    }
    memset(w, 0, sizeof *w);
    w->p = *p;
    w->model = m;
    w->joint = joint;
    w->delta = m->joint_delta[joint];
    w->ny = m->n_y;
    w->uf = w->margin = w->predicted = w->pred_freq = w->ratio = (aef_real_t)NAN;
    return AEF_OK;
}

/* The branch's stable amplitude at sigma nearest `near` (< 0: the
 * smallest), and its frequency ratio; 0 when none. */
static int predict(const aef_model_t *m, aef_real_t sigma, aef_real_t near, aef_real_t *amp,
                   aef_real_t *fr)
{
    unsigned i;
    int found = 0;
    for (i = 0; i + 1 < m->n_lco; ++i) {
        const aef_real_t s0 = m->lco_speed[i], s1 = m->lco_speed[i + 1];
        aef_real_t f, a;
        if (!(s1 > s0) || sigma < s0 || sigma > s1) { /* stable: U rises with A */
            continue;
        }
        f = (sigma - s0) / (s1 - s0);
        a = m->lco_amp[i] + f * (m->lco_amp[i + 1] - m->lco_amp[i]);
        if (!found || (near < AEF_R(0.0) ? a < *amp : AEF_FABS(a - near) < AEF_FABS(*amp - near))) {
            *amp = a;
            *fr = m->lco_freq[i] + f * (m->lco_freq[i + 1] - m->lco_freq[i]);
            found = 1;
        }
    }
    return found;
}

/* Is a stable branch amplitude above a predicted at sigma? */
static int stable_above(const aef_model_t *m, aef_real_t sigma, aef_real_t a)
{
    unsigned i;
    for (i = 0; i + 1 < m->n_lco; ++i) {
        const aef_real_t s0 = m->lco_speed[i], s1 = m->lco_speed[i + 1];
        if (s1 > s0 && sigma >= s0 && sigma <= s1 &&
            m->lco_amp[i] + (sigma - s0) / (s1 - s0) * (m->lco_amp[i + 1] - m->lco_amp[i]) >= a) {
            return 1;
        }
    }
    return 0;
}

/* The prediction and the margin alarm at the present condition and
 * amplitude. */
static void refresh(aef_watch_t *w)
{
    aef_real_t a = AEF_R(0.0), fr = AEF_R(0.0);
    const aef_real_t near = w->motion == AEF_WATCH_QUIET ? AEF_R(-1.0) : w->amplitude;
    w->predicted = w->pred_freq = w->ratio = (aef_real_t)NAN;
    if (isfinite(w->uf) && predict(w->model, w->U / w->uf, near, &a, &fr)) {
        w->predicted = a;
        w->pred_freq = fr * w->ff;
        if (w->motion != AEF_WATCH_QUIET && a > AEF_R(0.0)) {
            w->ratio = w->amplitude / a;
        }
    }
    if (w->p.margin_limit > AEF_R(0.0) && isfinite(w->margin)) {
        if (w->margin < w->p.margin_limit) {
            w->alarms |= AEF_ALARM_MARGIN;
        } else if (w->margin > w->p.margin_limit + w->p.margin_hyst) {
            w->alarms &= ~AEF_ALARM_MARGIN;
        }
    }
    if (w->p.amp_limit > AEF_R(0.0)) { /* where the motion is heading */
        const int past = isfinite(w->margin) && w->margin < AEF_R(0.0) &&
                         !stable_above(w->model, w->U / w->uf, w->amplitude);
        if (past || (isfinite(w->predicted) && w->predicted > w->p.amp_limit)) {
            w->alarms |= AEF_ALARM_PREDICTED;
        } else if (!isfinite(w->predicted) || w->predicted < w->p.amp_limit - w->p.amp_hyst) {
            w->alarms &= ~AEF_ALARM_PREDICTED;
        }
    }
}

aef_status_t aef_watch_set_condition(aef_watch_t *w, aef_real_t U, aef_real_t uf,
                                     aef_real_t ff)
{
    if (w == NULL) {
        return AEF_ERR_NULL;
    }
    if (!(U > AEF_R(0.0)) || !isfinite(U) || (!isnan(uf) && !(uf > AEF_R(0.0))) ||
        (!isnan(uf) && !(ff > AEF_R(0.0))) || isinf(uf)) {
        return AEF_ERR_RANGE;
    }
    w->U = U;
    w->uf = uf;
    w->ff = isnan(uf) ? AEF_R(0.0) : ff;
    w->margin = isnan(uf) ? (aef_real_t)NAN : uf - U;
    refresh(w);
    return AEF_OK;
}

/* The motion is quiet: the judgement restarts. */
static void quiet(aef_watch_t *w)
{
    w->motion = AEF_WATCH_QUIET;
    w->ncyc = 0;
    w->alarms &= ~(AEF_ALARM_LCO | AEF_ALARM_DIVERGING | AEF_ALARM_AMPLITUDE);
}

/* A cycle ended at time tc: its amplitudes, then the judgement. */
static void cycle_end(aef_watch_t *w, aef_real_t tc)
{
    const unsigned nc = w->p.n_cycles;
    unsigned i, k;
    w->amp[w->head] = w->peak;
    w->period[w->head] = tc - w->t_cross;
    w->head = (w->head + 1u) % AEF_WATCH_CYCLES;
    w->ncyc += w->ncyc < AEF_WATCH_CYCLES ? 1u : 0u;
    ++w->cycles;
    w->amplitude = w->peak;
    for (i = 0; i < w->ny; ++i) {
        w->acc_g[i] = (int)w->model->sensor_kind[i] == AEF_SENSOR_ACCEL && w->hi[i] >= w->lo[i]
                          ? AEF_R(0.5) * (w->hi[i] - w->lo[i]) / G0
                          : AEF_R(0.0);
    }
    if (w->p.acc_limit > AEF_R(0.0)) {
        aef_real_t big = AEF_R(0.0);
        for (i = 0; i < w->ny; ++i) {
            big = AEF_FMAX(big, w->acc_g[i]);
        }
        if (big > w->p.acc_limit) {
            w->alarms |= AEF_ALARM_ACCEL;
        } else if (big < w->p.acc_limit - w->p.acc_hyst) {
            w->alarms &= ~AEF_ALARM_ACCEL;
        }
    }
    if (w->peak < w->p.quiet) {
        quiet(w);
    } else if (w->ncyc >= nc) {
        /* the least-squares slope of ln a over the newest nc cycles, k = 0
         * the newest: growth = -slope */
        aef_real_t sx = AEF_R(0.0), sxx = AEF_R(0.0), sy = AEF_R(0.0), sxy = AEF_R(0.0),
                   per = AEF_R(0.0);
        for (k = 0; k < nc; ++k) {
            const unsigned a = (w->head + 2u * AEF_WATCH_CYCLES - 1u - k) % AEF_WATCH_CYCLES;
            const aef_real_t x = (aef_real_t)k, y = AEF_LOG(w->amp[a]);
            sx += x;
            sxx += x * x;
            sy += y;
            sxy += x * y;
            per += w->period[a];
        }
        w->growth = -((aef_real_t)nc * sxy - sx * sy) / ((aef_real_t)nc * sxx - sx * sx);
        w->frequency = per > AEF_R(0.0) ? (aef_real_t)nc / per : AEF_R(0.0);
        if (w->growth < -w->p.lco_tol) {
            w->motion = AEF_WATCH_DECAYING;
        } else if (w->growth <= w->p.lco_tol) {
            w->motion = AEF_WATCH_LCO;
        } else if (isfinite(w->margin) && w->margin < AEF_R(0.0) &&
                   !stable_above(w->model, w->U / w->uf, w->peak)) {
            w->motion = AEF_WATCH_DIVERGING;
        } else {
            w->motion = AEF_WATCH_GROWING;
        }
    }
    /* set at once; cleared after n_cycles judgements in a row without
     * (QUIET clears at once: quiet() above) */
    w->calm = w->motion == AEF_WATCH_LCO || w->motion == AEF_WATCH_GROWING ||
                      w->motion == AEF_WATCH_DIVERGING
                  ? 0u
                  : w->calm + 1u;
    w->steady = w->motion == AEF_WATCH_DIVERGING ? 0u : w->steady + 1u;
    if (w->calm == 0u) {
        w->alarms |= AEF_ALARM_LCO;
    } else if (w->calm >= nc) {
        w->alarms &= ~AEF_ALARM_LCO;
    }
    if (w->steady == 0u) {
        w->alarms |= AEF_ALARM_DIVERGING;
    } else if (w->steady >= nc) {
        w->alarms &= ~AEF_ALARM_DIVERGING;
    }
    if (w->p.amp_limit > AEF_R(0.0) && w->motion != AEF_WATCH_QUIET) {
        if (w->peak > w->p.amp_limit) {
            w->alarms |= AEF_ALARM_AMPLITUDE;
        } else if (w->peak < w->p.amp_limit - w->p.amp_hyst) {
            w->alarms &= ~AEF_ALARM_AMPLITUDE;
        }
    }
    refresh(w);
}

/* The faults and the accelerometers' extremes from one sample set. */
static void samples(aef_watch_t *w, const aef_real_t *y)
{
    unsigned i;
    for (i = 0; i < w->ny; ++i) {
        const int kind = (int)w->model->sensor_kind[i];
        if (kind == AEF_SENSOR_ESTIMATE) {
            continue;
        }
        if (!isfinite(y[i])) {
            w->bad[i] += w->bad[i] < w->p.stuck_samples ? 1u : 0u;
        } else {
            w->bad[i] = 0u;
            w->same[i] = y[i] == w->last_y[i]
                             ? w->same[i] + (w->same[i] < w->p.stuck_samples ? 1u : 0u)
                             : 0u;
            w->last_y[i] = y[i];
        }
        if (w->bad[i] >= w->p.stuck_samples || w->same[i] + 1u >= w->p.stuck_samples) {
            w->faults |= 1u << i;
        } else if (w->bad[i] == 0u && w->same[i] == 0u) {
            w->faults &= ~(1u << i);
        }
        if (kind == AEF_SENSOR_ACCEL && isfinite(y[i]) && !((w->faults >> i) & 1u)) {
            w->lo[i] = AEF_FMIN(w->lo[i], y[i]);
            w->hi[i] = AEF_FMAX(w->hi[i], y[i]);
        }
    }
    if (w->faults != 0u) {
        w->alarms |= AEF_ALARM_FAULT;
    } else {
        w->alarms &= ~AEF_ALARM_FAULT;
    }
}

/* The highest cycle frequency: the parameter's, else twice the flutter
 * frequency given, else none (0). */
static aef_real_t fmax_of(const aef_watch_t *w)
{
    return w->p.f_max > AEF_R(0.0) ? w->p.f_max : AEF_R(2.0) * w->ff;
}

/* A new cycle's accelerometer extremes. */
static void reset_extremes(aef_watch_t *w)
{
    unsigned i;
    for (i = 0; i < w->ny; ++i) {
        w->lo[i] = AEF_REAL_MAX;
        w->hi[i] = -AEF_REAL_MAX;
    }
}

aef_status_t aef_watch_update(aef_watch_t *w, aef_real_t t, aef_real_t eps,
                              const aef_real_t *y)
{
    aef_real_t s;
    if (w == NULL) {
        return AEF_ERR_NULL;
    }
    if (!isfinite(t) || !isfinite(eps)) {
        return AEF_ERR_NONFINITE;
    }
    if (w->started && !(t > w->t_prev)) {
        return AEF_ERR_RANGE;
    }
    s = eps / w->delta;
    if (!w->started) {
        w->started = 1;
        w->t_cross = t;
        reset_extremes(w);
    } else if (s > AEF_R(0.0) && w->s_prev <= AEF_R(0.0) && w->below &&
               (fmax_of(w) <= AEF_R(0.0) || (t - w->t_cross) * fmax_of(w) >= AEF_R(1.0))) {
        const aef_real_t tc = w->t_prev + (t - w->t_prev) * (-w->s_prev) / (s - w->s_prev);
        if (w->crossed) {
            cycle_end(w, tc);
        }
        w->crossed = 1;
        w->below = 0;
        w->peak = AEF_R(0.0);
        w->t_cross = tc;
        reset_extremes(w);
    }
    if (s < -AEF_FMAX(w->p.band, w->p.band_ratio * w->amplitude)) {
        w->below = 1;
    }
    w->peak = AEF_FMAX(w->peak, AEF_FABS(s));
    if (y != NULL) {
        samples(w, y);
    }
    if (w->motion != AEF_WATCH_QUIET && t - w->t_cross > w->p.t_quiet) {
        w->amplitude = w->peak;
        quiet(w);
        refresh(w);
    }
    w->t_prev = t;
    w->s_prev = s;
    return AEF_OK;
}

const char *aef_watch_class_name(aef_watch_class_t m)
{
    switch (m) {
    case AEF_WATCH_QUIET:
        return "quiet";
    case AEF_WATCH_DECAYING:
        return "decaying";
    case AEF_WATCH_LCO:
        return "lco";
    case AEF_WATCH_GROWING:
        return "growing";
    case AEF_WATCH_DIVERGING:
        return "diverging";
    default:
        return "?";
    }
}
