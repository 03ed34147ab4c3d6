/* The float-against-double cases and their measurement (see accuracy.h),
 * in the runtime's real type: compiled for the double generator and for
 * the float test alike. The statistics are computed in double from the
 * runtime's samples in either build. */
#include "accuracy.h"

#include <math.h>
#include <string.h>

#include "real_tables.h"

#define ACC_CASE(name, table, U, rho, h, ts, tw, stride, pa, pf) \
    {#name, &AEF_TEST_TABLE(table), U, rho, h, ts, tw, stride, pa, pf},
const acc_case_t acc_cases[] = {ACC_CASES(ACC_CASE)};
#undef ACC_CASE
const unsigned acc_ncases = (unsigned)(sizeof acc_cases / sizeof acc_cases[0]);

static double cross_t[ACC_MAX_CROSS];
static unsigned long cross_n;

/* the time of the last run's crossing nearest t; -1 when none */
static double nearest_crossing(double t)
{
    const unsigned long n = cross_n < ACC_MAX_CROSS ? cross_n : ACC_MAX_CROSS;
    double best = -1.0;
    unsigned long i;
    for (i = 0; i < n; ++i) {
        if (best < 0.0 || fabs(cross_t[i] - t) < fabs(best - t)) {
            best = cross_t[i];
        }
    }
    return best;
}

void acc_compare(const acc_result_t *ref, acc_result_t *r)
{
    const double scale = ref->amp * ref->delta;
    unsigned i, j;
    for (i = 0; i < r->ncheck && i < ref->ncheck; ++i) {
        const double tc = nearest_crossing(ref->zc_time[i]);
        double d = 0.0;
        for (j = 0; j < ACC_SAMPLES; ++j) {
            d = fmax(d, fabs(r->s[i][j] - ref->s[i][j]));
        }
        r->dev[i] = d / scale;
        r->drift[i] = tc >= 0.0 && ref->zc_time[i] >= 0.0
                          ? (tc - ref->zc_time[i]) * ref->freq * 360.0
                          : 0.0;
    }
}

/* s = eps - offset of the joint at the sim's state */
static aef_status_t deflection(const aef_sim_t *sim, double offset, double *s)
{
    aef_real_t eps = 0;
    const aef_status_t st = aef_sim_joint(sim, 0, &eps);
    *s = (double)eps - offset;
    return st;
}

/* the parabola's vertex through three samples a0 < a1 >= a2 (equal steps) */
static double peak3(double a0, double a1, double a2)
{
    const double den = a0 - 2.0 * a1 + a2;
    const double d = den != 0.0 ? 0.5 * (a0 - a2) / den : 0.0;
    return a1 - 0.25 * (a0 - a2) * d;
}

/* the checkpoints of case c: their steps kc[], their count */
static unsigned checkpoints(const acc_case_t *c, unsigned long n_total, unsigned long *kc)
{
    static const double t[] = ACC_CHECKPOINTS;
    const unsigned long span = (unsigned long)c->stride * (ACC_SAMPLES - 1u);
    unsigned i, n = 0;
    for (i = 0; i < sizeof t / sizeof t[0] && n < ACC_MAX_CHECK; ++i) {
        const unsigned long k = (unsigned long)(t[i] / c->h + 0.5);
        if (k + span <= n_total) {
            kc[n++] = k;
        }
    }
    return n;
}

/* a step's sample: the checkpoints' samples and crossings, the window's
 * peaks and crossings; s1, s2 the previous two samples */
typedef struct acc_scan {
    unsigned long kc[ACC_MAX_CHECK];
    unsigned long n_settle;
    double s1, s2, peak, t_first, t_last;
    int zc_found[ACC_MAX_CHECK];
} acc_scan_t;

static void sample(const acc_case_t *c, acc_scan_t *w, acc_result_t *r, unsigned long k,
                   double hrun, double s)
{
    unsigned i;
    for (i = 0; i < r->ncheck; ++i) {
        const unsigned long d = k - w->kc[i];
        if (k >= w->kc[i] && d % c->stride == 0u && d / c->stride < ACC_SAMPLES) {
            r->s[i][d / c->stride] = s;
        }
    }
    if (k >= 1u && w->s1 < 0.0 && s >= 0.0) {
        const double tz = ((double)(k - 1u) + -w->s1 / (s - w->s1)) * hrun;
        if (cross_n < ACC_MAX_CROSS) {
            cross_t[cross_n] = tz;
        }
        for (i = 0; i < r->ncheck; ++i) {
            if (!w->zc_found[i] && tz >= r->t_check[i]) {
                w->zc_found[i] = 1;
                r->zc_time[i] = tz;
            }
        }
        ++cross_n;
        if (k > w->n_settle) {
            if (r->ncross == 0u) {
                w->t_first = tz;
            }
            w->t_last = tz;
            ++r->ncross;
        }
    }
    if (k >= w->n_settle + 2u) {
        const double a0 = w->s2 < 0.0 ? -w->s2 : w->s2, a1 = w->s1 < 0.0 ? -w->s1 : w->s1;
        const double a2 = s < 0.0 ? -s : s;
        if (a1 > a0 && a1 >= a2) {
            const double p = peak3(a0, a1, a2);
            w->peak = p > w->peak ? p : w->peak;
            ++r->npeak;
        }
    }
    w->s2 = w->s1;
    w->s1 = s;
}

aef_status_t acc_run(aef_sim_t *sim, const acc_case_t *c, acc_result_t *r)
{
    const aef_model_t *m = c->model;
    const unsigned long n_settle = (unsigned long)(c->t_settle / c->h + 0.5);
    const unsigned long n_total = n_settle + (unsigned long)(c->t_window / c->h + 0.5);
    aef_real_t x0[AEF_MAX_STATES];
    acc_scan_t w;
    double offset, hrun, s = 0.0;
    unsigned long k;
    unsigned i;
    aef_status_t st;
    if (m->nj < 1u || r->nx > AEF_MAX_STATES) {
        return AEF_ERR_RANGE;
    }
    memset(&w, 0, sizeof w);
    w.n_settle = n_settle;
    cross_n = 0;
    offset = (double)m->joint_offset[0];
    r->delta = (double)m->joint_delta[0];
    r->npeak = r->ncross = 0;
    r->ncheck = checkpoints(c, n_total, w.kc);
    for (i = 0; i < r->nx; ++i) {
        x0[i] = (aef_real_t)r->x0[i];
    }
    st = aef_sim_init(sim, m, (aef_real_t)c->U, (aef_real_t)c->rho, (aef_real_t)c->h);
    if (st == AEF_OK && aef_sim_active(sim)->ssm.nx != r->nx) {
        st = AEF_ERR_RANGE;
    }
    if (st == AEF_OK) {
        st = aef_sim_set_state(sim, x0, 0);
    }
    if (st != AEF_OK) {
        return st;
    }
    hrun = (double)aef_sim_active(sim)->h;
    for (i = 0; i < r->ncheck; ++i) {
        r->t_check[i] = (double)w.kc[i] * hrun;
        r->zc_time[i] = -1.0;
        r->dev[i] = r->drift[i] = 0.0;
    }
    for (k = 0; k <= n_total && st == AEF_OK; ++k) {
        if (k > 0u) {
            st = aef_sim_step(sim, NULL);
        }
        if (st == AEF_OK) {
            st = deflection(sim, offset, &s);
        }
        if (st == AEF_OK) {
            sample(c, &w, r, k, hrun, s);
        }
    }
    r->steps = sim->steps;
    r->switches = sim->switches;
    r->slow_steps = sim->slow_steps;
    if (st == AEF_OK && r->ncross < 2u) {
        st = AEF_ERR_RANGE;
    }
    if (st == AEF_OK) {
        r->amp = w.peak / (r->delta > 0.0 ? r->delta : 1.0);
        r->freq = (double)(r->ncross - 1u) / (w.t_last - w.t_first);
    }
    return st;
}

int acc_write(FILE *fp, const char *key, const acc_result_t *r)
{
    unsigned i, j;
    fprintf(fp, "case %s nx %u delta %.17g amp %.17g freq %.17g npeak %lu ncross %lu ncheck %u "
                "steps %lu switches %lu slow %lu\nx0",
            key, r->nx, r->delta, r->amp, r->freq, r->npeak, r->ncross, r->ncheck, r->steps,
            r->switches, r->slow_steps);
    for (i = 0; i < r->nx; ++i) {
        fprintf(fp, " %.17g", r->x0[i]);
    }
    for (i = 0; i < r->ncheck; ++i) {
        fprintf(fp, "\ncheck %.17g %.17g %.17g %.17g", r->t_check[i], r->zc_time[i], r->dev[i],
                r->drift[i]);
        for (j = 0; j < ACC_SAMPLES; ++j) {
            fprintf(fp, " %.17g", r->s[i][j]);
        }
    }
    return fprintf(fp, "\n") < 0 ? -1 : 0;
}

int acc_read(FILE *fp, const char *key, acc_result_t *r)
{
    char word[64], name[64];
    unsigned i, j;
    rewind(fp);
    for (;;) {
        if (fscanf(fp, "%63s", word) != 1) {
            return -1;
        }
        if (strcmp(word, "case") == 0 && fscanf(fp, "%63s", name) == 1 &&
            strcmp(name, key) == 0) {
            break;
        }
    }
    if (fscanf(fp, " nx %u delta %lf amp %lf freq %lf npeak %lu ncross %lu ncheck %u steps %lu "
                   "switches %lu slow %lu x0",
               &r->nx, &r->delta, &r->amp, &r->freq, &r->npeak, &r->ncross, &r->ncheck,
               &r->steps, &r->switches, &r->slow_steps) != 10 ||
        r->nx > AEF_MAX_STATES || r->ncheck > ACC_MAX_CHECK) {
        return -1;
    }
    for (i = 0; i < r->nx; ++i) {
        if (fscanf(fp, "%lf", &r->x0[i]) != 1) {
            return -1;
        }
    }
    for (i = 0; i < r->ncheck; ++i) {
        if (fscanf(fp, " check %lf %lf %lf %lf", &r->t_check[i], &r->zc_time[i], &r->dev[i],
                   &r->drift[i]) != 4) {
            return -1;
        }
        for (j = 0; j < ACC_SAMPLES; ++j) {
            if (fscanf(fp, "%lf", &r->s[i][j]) != 1) {
                return -1;
            }
        }
    }
    return 0;
}
