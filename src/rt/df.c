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

static const aef_real_t aef_pi = AEF_R(3.14159265358979323846);

/* z - sin z, accurate for small z (series up to z^21; next term < 1e-19 z^3
 * for |z| < 1). */
static aef_real_t z_minus_sin(aef_real_t z)
{
    if (AEF_FABS(z) < AEF_R(1.0)) {
        aef_real_t z2 = z * z;
        aef_real_t term = z * z2 / AEF_R(6.0); /* z^3 / 3! */
        aef_real_t sum = AEF_R(0.0);
        int n;
        for (n = 1; n <= 9; ++n) {
            sum += term;
            term *= -z2 / (aef_real_t)((2 * n + 2) * (2 * n + 3));
        }
        return sum;
    }
    return z - AEF_SIN(z);
}

/* sin t - t cos t, accurate for small t:
 * sum_{n>=1} (-1)^(n+1) 2n t^(2n+1) / (2n+1)!. */
static aef_real_t sin_minus_tcos(aef_real_t t)
{
    if (AEF_FABS(t) < AEF_R(1.0)) {
        aef_real_t t2 = t * t;
        aef_real_t power = t * t2 / AEF_R(6.0); /* t^3 / 3! */
        aef_real_t sum = AEF_R(0.0);
        int n;
        for (n = 1; n <= 10; ++n) {
            sum += (aef_real_t)(2 * n) * power;
            power *= -t2 / (aef_real_t)((2 * n + 2) * (2 * n + 3));
        }
        return sum;
    }
    return AEF_SIN(t) - t * AEF_COS(t);
}

/* Contact half-angle t in [0, pi] of threshold c for y = b + A sin th, A > 0.
 * *at_edge is set when |u| = 1 exactly (contact only at one instant). */
static aef_real_t contact_angle(aef_real_t a, aef_real_t b, aef_real_t c, int *at_edge)
{
    aef_real_t one_minus_u = ((a + b) - c) / a;
    aef_real_t one_plus_u = ((a - b) + c) / a;
    *at_edge = (one_minus_u == AEF_R(0.0) || one_plus_u == AEF_R(0.0));
    if (one_minus_u <= AEF_R(0.0)) {
        return AEF_R(0.0);
    }
    if (one_plus_u <= AEF_R(0.0)) {
        return aef_pi;
    }
    if (one_minus_u <= one_plus_u) {
        return AEF_R(2.0) * AEF_ASIN(AEF_SQRT(AEF_R(0.5) * one_minus_u));
    }
    return aef_pi - AEF_R(2.0) * AEF_ASIN(AEF_SQRT(AEF_R(0.5) * one_plus_u));
}

static int is_finite(aef_real_t v)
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
    if (spring->k <= AEF_R(0.0) || spring->k_gap < AEF_R(0.0) || spring->delta < AEF_R(0.0) ||
        spring->preload < AEF_R(0.0)) {
        return AEF_ERR_RANGE;
    }
    return AEF_OK;
}

aef_status_t aef_df_force(const aef_df_spring_t *spring, aef_real_t x,
                          aef_real_t *force)
{
    aef_status_t st = aef_df_spring_check(spring);
    aef_real_t y;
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
    if (y > spring->delta || (spring->delta > AEF_R(0.0) && y == spring->delta)) {
        *force = spring->k_gap * spring->delta +
                 spring->k * (y - spring->delta) + spring->preload;
    } else if (y < -spring->delta ||
               (spring->delta > AEF_R(0.0) && y == -spring->delta)) {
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
    aef_real_t ramp_h;     /* ramp first harmonic / A */
    aef_real_t ramp_mean;  /* ramp mean (displacement unit) */
    aef_real_t ramp_dh_da; /* d(ramp_h)/dA */
    aef_real_t ramp_dm_db; /* d(ramp_mean)/db */
    aef_real_t step_h;     /* step first harmonic / A */
    aef_real_t step_mean;  /* step mean */
    aef_real_t step_dh_da; /* d(step_h)/dA */
    aef_real_t step_dm_db; /* d(step_mean)/db */
    int at_edge;       /* threshold exactly at b + A */
} side_terms_t;

static void side_eval(aef_real_t a, aef_real_t b, aef_real_t delta, side_terms_t *s)
{
    aef_real_t t = contact_angle(a, b, delta, &s->at_edge);
    s->step_dh_da = AEF_R(0.0);
    s->step_dm_db = AEF_R(0.0);
    s->ramp_dh_da = AEF_R(0.0);
    if (t == AEF_R(0.0)) { /* never in contact */
        s->ramp_h = AEF_R(0.0);
        s->ramp_mean = AEF_R(0.0);
        s->ramp_dm_db = AEF_R(0.0);
        s->step_h = AEF_R(0.0);
        s->step_mean = AEF_R(0.0);
    } else if (t == aef_pi) { /* always in contact: linear */
        s->ramp_h = AEF_R(1.0);
        s->ramp_mean = b - delta;
        s->ramp_dm_db = AEF_R(1.0);
        s->step_h = AEF_R(0.0);
        s->step_mean = AEF_R(1.0);
    } else {
        aef_real_t st = AEF_SIN(t);
        s->ramp_h = z_minus_sin(AEF_R(2.0) * t) / (AEF_R(2.0) * aef_pi);
        s->ramp_mean = a * sin_minus_tcos(t) / aef_pi;
        s->ramp_dh_da = AEF_SIN(AEF_R(2.0) * t) / (aef_pi * a);
        s->ramp_dm_db = t / aef_pi;
        s->step_h = AEF_R(2.0) * st / (aef_pi * a);
        s->step_mean = t / aef_pi;
        /* unbounded (AEF_ERR_SINGULAR upstream) when just touched */
        s->step_dh_da = AEF_R(2.0) * AEF_COS(AEF_R(2.0) * t) / (aef_pi * a * a * st);
        s->step_dm_db = AEF_R(1.0) / (aef_pi * a * st);
    }
}

aef_status_t aef_df_dual(const aef_df_spring_t *spring, aef_real_t amplitude,
                         aef_real_t bias, aef_df_result_t *result)
{
    aef_status_t st = aef_df_spring_check(spring);
    aef_real_t k, kg, dk, p, b;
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
    if (amplitude < AEF_R(0.0)) {
        return AEF_ERR_RANGE;
    }
    k = spring->k;
    kg = spring->k_gap;
    dk = k - kg;
    p = spring->preload;
    b = bias - spring->offset;

    if (amplitude == AEF_R(0.0)) {
        aef_real_t f;
        aef_real_t tangent = (AEF_FABS(b) > spring->delta) ? k : kg;
        st = aef_df_force(spring, bias, &f);
        if (st != AEF_OK) {
            return st;
        }
        if (b == AEF_R(0.0) && p > AEF_R(0.0) && spring->delta == AEF_R(0.0)) {
            return AEF_ERR_SINGULAR; /* preload step at the bias itself */
        }
        r.dynamic_ratio = tangent / k;
        r.mean_force = f;
        r.static_ratio = (bias != AEF_R(0.0)) ? f / (k * bias) : tangent / k;
        r.ddynamic_dA = AEF_R(0.0);
    } else {
        side_terms_t pos, neg;
        aef_real_t h, mean, dh_da, dm_db;
        side_eval(amplitude, b, spring->delta, &pos);
        side_eval(amplitude, -b, spring->delta, &neg);
        if (p > AEF_R(0.0) && (pos.at_edge || neg.at_edge)) {
            return AEF_ERR_SINGULAR;
        }
        h = kg + dk * (pos.ramp_h + neg.ramp_h);
        mean = kg * b + dk * (pos.ramp_mean - neg.ramp_mean);
        dh_da = dk * (pos.ramp_dh_da + neg.ramp_dh_da);
        dm_db = kg + dk * (pos.ramp_dm_db + neg.ramp_dm_db);
        if (p > AEF_R(0.0)) { /* step terms only where they exist (no 0 * inf) */
            h += p * (pos.step_h + neg.step_h);
            mean += p * (pos.step_mean - neg.step_mean);
            dh_da += p * (pos.step_dh_da + neg.step_dh_da);
            dm_db += p * (pos.step_dm_db + neg.step_dm_db);
        }
        r.dynamic_ratio = h / k;
        r.mean_force = mean;
        r.static_ratio = (bias != AEF_R(0.0)) ? mean / (k * bias) : dm_db / k;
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
                                 aef_real_t amplitude, aef_real_t *ratio)
{
    aef_df_result_t r;
    aef_status_t st;
    if (ratio == NULL) {
        return AEF_ERR_NULL;
    }
    st = aef_df_dual(spring, amplitude, AEF_R(0.0), &r);
    if (st == AEF_OK) {
        *ratio = r.dynamic_ratio;
    }
    return st;
}

/* Common argument check of the freeplay shortcuts. */
static aef_status_t freeplay_args(aef_real_t amplitude, aef_real_t delta,
                                  const aef_real_t *out)
{
    if (out == NULL) {
        return AEF_ERR_NULL;
    }
    if (!is_finite(amplitude) || !is_finite(delta)) {
        return AEF_ERR_NONFINITE;
    }
    if (amplitude < AEF_R(0.0) || delta < AEF_R(0.0)) {
        return AEF_ERR_RANGE;
    }
    return AEF_OK;
}

aef_status_t aef_df_freeplay(aef_real_t amplitude, aef_real_t delta, aef_real_t *ratio)
{
    aef_status_t st = freeplay_args(amplitude, delta, ratio);
    int edge;
    if (st != AEF_OK) {
        return st;
    }
    if (delta == AEF_R(0.0)) {
        *ratio = AEF_R(1.0);
    } else if (amplitude <= delta) {
        *ratio = AEF_R(0.0);
    } else {
        aef_real_t t = contact_angle(amplitude, AEF_R(0.0), delta, &edge);
        *ratio = z_minus_sin(AEF_R(2.0) * t) / aef_pi;
    }
    return AEF_OK;
}

aef_status_t aef_df_freeplay_dA(aef_real_t amplitude, aef_real_t delta,
                                aef_real_t *dratio_dA)
{
    aef_status_t st = freeplay_args(amplitude, delta, dratio_dA);
    int edge;
    if (st != AEF_OK) {
        return st;
    }
    if (amplitude == AEF_R(0.0)) {
        return AEF_ERR_RANGE;
    }
    if (delta == AEF_R(0.0) || amplitude <= delta) {
        *dratio_dA = AEF_R(0.0);
    } else {
        aef_real_t t = contact_angle(amplitude, AEF_R(0.0), delta, &edge);
        *dratio_dA = AEF_R(2.0) * AEF_SIN(AEF_R(2.0) * t) / (aef_pi * amplitude);
    }
    return AEF_OK;
}

aef_status_t aef_df_freeplay_inverse(aef_real_t ratio, aef_real_t *a_over_delta)
{
    /* Solve g(t) = 2t - sin 2t = pi ratio for the contact angle t in
     * (0, pi/2); g is increasing (g' = 4 sin^2 t), g(0) = 0, g(pi/2) = pi.
     * Then A/delta = 1/cos t. */
    aef_real_t target, lo = AEF_R(0.0), hi = AEF_R(0.5) * aef_pi, t;
    int it;
    if (a_over_delta == NULL) {
        return AEF_ERR_NULL;
    }
    if (!is_finite(ratio)) {
        return AEF_ERR_NONFINITE;
    }
    if (ratio <= AEF_R(0.0) || ratio >= AEF_R(1.0)) {
        return AEF_ERR_RANGE;
    }
    target = aef_pi * ratio;
    /* Start from the small-t expansion g ~ (4/3) t^3, clamped into range. */
    t = AEF_CBRT(AEF_R(0.75) * target);
    if (t >= hi) {
        t = AEF_R(0.5) * (lo + hi);
    }
    for (it = 0; it < 200; ++it) {
        aef_real_t g = z_minus_sin(AEF_R(2.0) * t) - target;
        aef_real_t s = AEF_SIN(t);
        aef_real_t dg = AEF_R(4.0) * s * s;
        aef_real_t next;
        if (g == AEF_R(0.0)) {
            break;
        }
        if (g > AEF_R(0.0)) {
            hi = t;
        } else {
            lo = t;
        }
        next = t - g / dg;
        if (!(next > lo && next < hi)) {
            next = AEF_R(0.5) * (lo + hi); /* Newton left the bracket: bisect */
        }
        if (AEF_FABS(next - t) <= AEF_R(8.0) * AEF_REAL_EPS * t ||
            hi - lo <= AEF_R(8.0) * AEF_REAL_EPS * hi) {
            t = next;
            break;
        }
        t = next;
    }
    if (it == 200) {
        return AEF_ERR_NOCONV;
    }
    *a_over_delta = AEF_R(1.0) / AEF_COS(t);
    return AEF_OK;
}

aef_status_t aef_df_spring_inverse(const aef_df_spring_t *spring,
                                   aef_real_t ratio, aef_real_t *amplitude)
{
    aef_status_t st = aef_df_spring_check(spring);
    aef_real_t kg_ratio, gamma, a_over_delta;
    if (st != AEF_OK) {
        return st;
    }
    if (amplitude == NULL) {
        return AEF_ERR_NULL;
    }
    if (!is_finite(ratio)) {
        return AEF_ERR_NONFINITE;
    }
    if (spring->offset != AEF_R(0.0) || spring->preload != AEF_R(0.0) ||
        spring->delta <= AEF_R(0.0) || spring->k_gap == spring->k) {
        return AEF_ERR_RANGE;
    }
    kg_ratio = spring->k_gap / spring->k;
    gamma = (ratio - kg_ratio) / (AEF_R(1.0) - kg_ratio);
    st = aef_df_freeplay_inverse(gamma, &a_over_delta);
    if (st != AEF_OK) {
        return st;
    }
    *amplitude = a_over_delta * spring->delta;
    return AEF_OK;
}
