/*
 * aefin runtime: piecewise-linear springs and their describing functions.
 *
 * Derivation. Every spring of df.h is a sum of three kinds of terms in
 * y = x - offset: a linear term k_gap y, ramps (y - c)+ and steps H(y - c)
 * at the contact thresholds c = +-delta:
 *
 *   f(y) = k_gap y + (k - k_gap) [ (y - delta)+ - (-y - delta)+ ]
 *                  + preload     [ H(y - delta)  - H(-y - delta)  ].
 *
 * For y = b + A sin th (b = bias - offset) a threshold c is exceeded on
 * th in (phi, pi - phi), phi = asin(u), u = (c - b)/A; with the contact
 * half-angle t = acos(u) in [0, pi] (t = 0: never in contact, t = pi:
 * always) the integrals of df.h are, per unit ramp or step:
 *
 *   ramp:  first harmonic / A = (2t - sin 2t) / (2 pi)
 *          mean / A           = (sin t - t cos t) / pi
 *          d(first harm./A)/dA = sin 2t / (pi A)
 *          d(mean)/db         = t / pi
 *   step:  first harmonic / A = 2 sin t / (pi A)
 *          mean               = t / pi
 *          d(first harm./A)/dA = 2 cos 2t / (pi A^2 sin t)
 *          d(mean)/db         = 1 / (pi A sin t)
 *
 * The negative-side terms -(-y - delta)+ and -H(-y - delta) are the same
 * terms for the bias -b, with the same sign in the first harmonic and the
 * opposite sign in the mean. t is computed from 1 - u and 1 + u formed
 * directly from A, b, c (half-angle formulas), and the two differences
 * that cancel for small t, 2t - sin 2t and sin t - t cos t, by their Taylor
 * series, so ratios stay accurate to a few ulps right above contact.
 */
#include "aefin/rt/df.h"

#include <math.h>
#include <stddef.h>

static const double aef_pi = 3.14159265358979323846;

/* z - sin z, accurate for small z (series up to z^21; next term < 1e-19 z^3
 * for |z| < 1). */
static double z_minus_sin(double z)
{
    if (fabs(z) < 1.0) {
        double z2 = z * z;
        double term = z * z2 / 6.0; /* z^3 / 3! */
        double sum = 0.0;
        int n;
        for (n = 1; n <= 9; ++n) {
            sum += term;
            term *= -z2 / (double)((2 * n + 2) * (2 * n + 3));
        }
        return sum;
    }
    return z - sin(z);
}

/* sin t - t cos t, accurate for small t:
 * sum_{n>=1} (-1)^(n+1) 2n t^(2n+1) / (2n+1)!. */
static double sin_minus_tcos(double t)
{
    if (fabs(t) < 1.0) {
        double t2 = t * t;
        double power = t * t2 / 6.0; /* t^3 / 3! */
        double sum = 0.0;
        int n;
        for (n = 1; n <= 10; ++n) {
            sum += (double)(2 * n) * power;
            power *= -t2 / (double)((2 * n + 2) * (2 * n + 3));
        }
        return sum;
    }
    return sin(t) - t * cos(t);
}

/* Contact half-angle t in [0, pi] of threshold c for y = b + A sin th, A > 0.
 * *at_edge is set when |u| = 1 exactly (contact only at one instant). */
static double contact_angle(double a, double b, double c, int *at_edge)
{
    double one_minus_u = ((a + b) - c) / a;
    double one_plus_u = ((a - b) + c) / a;
    *at_edge = (one_minus_u == 0.0 || one_plus_u == 0.0);
    if (one_minus_u <= 0.0) {
        return 0.0;
    }
    if (one_plus_u <= 0.0) {
        return aef_pi;
    }
    if (one_minus_u <= one_plus_u) {
        return 2.0 * asin(sqrt(0.5 * one_minus_u));
    }
    return aef_pi - 2.0 * asin(sqrt(0.5 * one_plus_u));
}

static int is_finite(double v)
{
    return isfinite(v) ? 1 : 0;
}

aef_status_t aef_df_spring_check(const aef_df_spring_t *spring)
{
    if (spring == NULL) {
        return AEF_ERR_NULL;
    }
    if (!is_finite(spring->k) || !is_finite(spring->k_gap) ||
        !is_finite(spring->delta) || !is_finite(spring->offset) ||
        !is_finite(spring->preload)) {
        return AEF_ERR_NONFINITE;
    }
    if (spring->k <= 0.0 || spring->k_gap < 0.0 || spring->delta < 0.0 ||
        spring->preload < 0.0) {
        return AEF_ERR_RANGE;
    }
    return AEF_OK;
}

aef_status_t aef_df_force(const aef_df_spring_t *spring, double x,
                          double *force)
{
    aef_status_t st = aef_df_spring_check(spring);
    double y;
    if (st != AEF_OK) {
        return st;
    }
    if (force == NULL) {
        return AEF_ERR_NULL;
    }
    if (!is_finite(x)) {
        return AEF_ERR_NONFINITE;
    }
    y = x - spring->offset;
    if (y > spring->delta || (spring->delta > 0.0 && y == spring->delta)) {
        *force = spring->k_gap * spring->delta +
                 spring->k * (y - spring->delta) + spring->preload;
    } else if (y < -spring->delta ||
               (spring->delta > 0.0 && y == -spring->delta)) {
        *force = -spring->k_gap * spring->delta +
                 spring->k * (y + spring->delta) - spring->preload;
    } else {
        /* |y| < delta, or y = 0 with delta = 0 (the preload step's centre) */
        *force = spring->k_gap * y;
    }
    return AEF_OK;
}

/* One side's contribution: ramp and step at threshold delta for bias b. */
typedef struct side_terms {
    double ramp_h;     /* ramp first harmonic / A */
    double ramp_mean;  /* ramp mean (displacement unit) */
    double ramp_dh_da; /* d(ramp_h)/dA */
    double ramp_dm_db; /* d(ramp_mean)/db */
    double step_h;     /* step first harmonic / A */
    double step_mean;  /* step mean */
    double step_dh_da; /* d(step_h)/dA */
    double step_dm_db; /* d(step_mean)/db */
    int at_edge;       /* threshold exactly at b + A */
} side_terms_t;

static void side_eval(double a, double b, double delta, side_terms_t *s)
{
    double t = contact_angle(a, b, delta, &s->at_edge);
    s->step_dh_da = 0.0;
    s->step_dm_db = 0.0;
    s->ramp_dh_da = 0.0;
    if (t == 0.0) { /* never in contact */
        s->ramp_h = 0.0;
        s->ramp_mean = 0.0;
        s->ramp_dm_db = 0.0;
        s->step_h = 0.0;
        s->step_mean = 0.0;
    } else if (t == aef_pi) { /* always in contact: linear */
        s->ramp_h = 1.0;
        s->ramp_mean = b - delta;
        s->ramp_dm_db = 1.0;
        s->step_h = 0.0;
        s->step_mean = 1.0;
    } else {
        double st = sin(t);
        s->ramp_h = z_minus_sin(2.0 * t) / (2.0 * aef_pi);
        s->ramp_mean = a * sin_minus_tcos(t) / aef_pi;
        s->ramp_dh_da = sin(2.0 * t) / (aef_pi * a);
        s->ramp_dm_db = t / aef_pi;
        s->step_h = 2.0 * st / (aef_pi * a);
        s->step_mean = t / aef_pi;
        /* unbounded (AEF_ERR_SINGULAR upstream) when just touched */
        s->step_dh_da = 2.0 * cos(2.0 * t) / (aef_pi * a * a * st);
        s->step_dm_db = 1.0 / (aef_pi * a * st);
    }
}

aef_status_t aef_df_dual(const aef_df_spring_t *spring, double amplitude,
                         double bias, aef_df_result_t *result)
{
    aef_status_t st = aef_df_spring_check(spring);
    double k, kg, dk, p, b;
    aef_df_result_t r;
    if (st != AEF_OK) {
        return st;
    }
    if (result == NULL) {
        return AEF_ERR_NULL;
    }
    if (!is_finite(amplitude) || !is_finite(bias)) {
        return AEF_ERR_NONFINITE;
    }
    if (amplitude < 0.0) {
        return AEF_ERR_RANGE;
    }
    k = spring->k;
    kg = spring->k_gap;
    dk = k - kg;
    p = spring->preload;
    b = bias - spring->offset;

    if (amplitude == 0.0) {
        double f;
        double tangent = (fabs(b) > spring->delta) ? k : kg;
        st = aef_df_force(spring, bias, &f);
        if (st != AEF_OK) {
            return st;
        }
        if (b == 0.0 && p > 0.0 && spring->delta == 0.0) {
            return AEF_ERR_SINGULAR; /* preload step at the bias itself */
        }
        r.dynamic_ratio = tangent / k;
        r.mean_force = f;
        r.static_ratio = (bias != 0.0) ? f / (k * bias) : tangent / k;
        r.ddynamic_dA = 0.0;
    } else {
        side_terms_t pos, neg;
        double h, mean, dh_da, dm_db;
        side_eval(amplitude, b, spring->delta, &pos);
        side_eval(amplitude, -b, spring->delta, &neg);
        if (p > 0.0 && (pos.at_edge || neg.at_edge)) {
            return AEF_ERR_SINGULAR;
        }
        h = kg + dk * (pos.ramp_h + neg.ramp_h);
        mean = kg * b + dk * (pos.ramp_mean - neg.ramp_mean);
        dh_da = dk * (pos.ramp_dh_da + neg.ramp_dh_da);
        dm_db = kg + dk * (pos.ramp_dm_db + neg.ramp_dm_db);
        if (p > 0.0) { /* step terms only where they exist (no 0 * inf) */
            h += p * (pos.step_h + neg.step_h);
            mean += p * (pos.step_mean - neg.step_mean);
            dh_da += p * (pos.step_dh_da + neg.step_dh_da);
            dm_db += p * (pos.step_dm_db + neg.step_dm_db);
        }
        r.dynamic_ratio = h / k;
        r.mean_force = mean;
        r.static_ratio = (bias != 0.0) ? mean / (k * bias) : dm_db / k;
        r.ddynamic_dA = dh_da / k;
    }
    /* Extreme but legal inputs (a preload at a subnormal amplitude, say)
     * can overflow: report it rather than return an infinity. */
    if (!is_finite(r.dynamic_ratio) || !is_finite(r.static_ratio) ||
        !is_finite(r.mean_force) || !is_finite(r.ddynamic_dA)) {
        return AEF_ERR_RANGE;
    }
    *result = r;
    return AEF_OK;
}

aef_status_t aef_df_spring_ratio(const aef_df_spring_t *spring,
                                 double amplitude, double *ratio)
{
    aef_df_result_t r;
    aef_status_t st;
    if (ratio == NULL) {
        return AEF_ERR_NULL;
    }
    st = aef_df_dual(spring, amplitude, 0.0, &r);
    if (st == AEF_OK) {
        *ratio = r.dynamic_ratio;
    }
    return st;
}

/* Common argument check of the freeplay shortcuts. */
static aef_status_t freeplay_args(double amplitude, double delta,
                                  const double *out)
{
    if (out == NULL) {
        return AEF_ERR_NULL;
    }
    if (!is_finite(amplitude) || !is_finite(delta)) {
        return AEF_ERR_NONFINITE;
    }
    if (amplitude < 0.0 || delta < 0.0) {
        return AEF_ERR_RANGE;
    }
    return AEF_OK;
}

aef_status_t aef_df_freeplay(double amplitude, double delta, double *ratio)
{
    aef_status_t st = freeplay_args(amplitude, delta, ratio);
    int edge;
    if (st != AEF_OK) {
        return st;
    }
    if (delta == 0.0) {
        *ratio = 1.0;
    } else if (amplitude <= delta) {
        *ratio = 0.0;
    } else {
        double t = contact_angle(amplitude, 0.0, delta, &edge);
        *ratio = z_minus_sin(2.0 * t) / aef_pi;
    }
    return AEF_OK;
}

aef_status_t aef_df_freeplay_dA(double amplitude, double delta,
                                double *dratio_dA)
{
    aef_status_t st = freeplay_args(amplitude, delta, dratio_dA);
    int edge;
    if (st != AEF_OK) {
        return st;
    }
    if (amplitude == 0.0) {
        return AEF_ERR_RANGE;
    }
    if (delta == 0.0 || amplitude <= delta) {
        *dratio_dA = 0.0;
    } else {
        double t = contact_angle(amplitude, 0.0, delta, &edge);
        *dratio_dA = 2.0 * sin(2.0 * t) / (aef_pi * amplitude);
    }
    return AEF_OK;
}

aef_status_t aef_df_freeplay_inverse(double ratio, double *a_over_delta)
{
    /* Solve g(t) = 2t - sin 2t = pi ratio for the contact angle t in
     * (0, pi/2); g is increasing (g' = 4 sin^2 t), g(0) = 0, g(pi/2) = pi.
     * Then A/delta = 1/cos t. */
    double target, lo = 0.0, hi = 0.5 * aef_pi, t;
    int it;
    if (a_over_delta == NULL) {
        return AEF_ERR_NULL;
    }
    if (!is_finite(ratio)) {
        return AEF_ERR_NONFINITE;
    }
    if (ratio <= 0.0 || ratio >= 1.0) {
        return AEF_ERR_RANGE;
    }
    target = aef_pi * ratio;
    /* Start from the small-t expansion g ~ (4/3) t^3, clamped into range. */
    t = cbrt(0.75 * target);
    if (t >= hi) {
        t = 0.5 * (lo + hi);
    }
    for (it = 0; it < 200; ++it) {
        double g = z_minus_sin(2.0 * t) - target;
        double s = sin(t);
        double dg = 4.0 * s * s;
        double next;
        if (g == 0.0) {
            break;
        }
        if (g > 0.0) {
            hi = t;
        } else {
            lo = t;
        }
        next = t - g / dg;
        if (!(next > lo && next < hi)) {
            next = 0.5 * (lo + hi); /* Newton left the bracket: bisect */
        }
        if (fabs(next - t) <= 4.0 * 2.220446049250313e-16 * t ||
            hi - lo <= 4.0 * 2.220446049250313e-16 * hi) {
            t = next;
            break;
        }
        t = next;
    }
    if (it == 200) {
        return AEF_ERR_NOCONV;
    }
    *a_over_delta = 1.0 / cos(t);
    return AEF_OK;
}

aef_status_t aef_df_spring_inverse(const aef_df_spring_t *spring,
                                   double ratio, double *amplitude)
{
    aef_status_t st = aef_df_spring_check(spring);
    double kg_ratio, gamma, a_over_delta;
    if (st != AEF_OK) {
        return st;
    }
    if (amplitude == NULL) {
        return AEF_ERR_NULL;
    }
    if (!is_finite(ratio)) {
        return AEF_ERR_NONFINITE;
    }
    if (spring->offset != 0.0 || spring->preload != 0.0 ||
        spring->delta <= 0.0 || spring->k_gap == spring->k) {
        return AEF_ERR_RANGE;
    }
    kg_ratio = spring->k_gap / spring->k;
    gamma = (ratio - kg_ratio) / (1.0 - kg_ratio);
    st = aef_df_freeplay_inverse(gamma, &a_over_delta);
    if (st != AEF_OK) {
        return st;
    }
    *amplitude = a_over_delta * spring->delta;
    return AEF_OK;
}
