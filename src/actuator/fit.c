/* aefin offline: drive-train parameters fitted to a dynamic stiffness
 * (aefin/actuator/actuator_fit.h). */
#include "aefin/actuator/actuator_fit.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double two_pi = 6.28318530717958647692;

static const char *const names[AEF_DT_NPARAM] = {"Jm", "Cm", "Km", "J1", "N1", "k1", "c1",
                                                 "J2", "N2", "k",  "freeplay", "JL", "CL", "KL"};

const char *aef_dt_param_name(unsigned i)
{
    return i < AEF_DT_NPARAM ? names[i] : "?";
}

/* The struct's doubles in names' order. */
static double *field(aef_drive_train_t *p, unsigned i)
{
    double *const f[AEF_DT_NPARAM] = {&p->Jm, &p->Cm, &p->Km, &p->J1, &p->N1, &p->k1, &p->c1,
                                      &p->J2, &p->N2, &p->k,  &p->delta, &p->JL, &p->CL, &p->KL};
    return f[i];
}

double aef_dt_param(const aef_drive_train_t *p, unsigned i)
{
    aef_drive_train_t q = *p;
    return i < AEF_DT_NPARAM ? *field(&q, i) : (double)NAN;
}

void aef_dt_param_set(aef_drive_train_t *p, unsigned i, double v)
{
    if (i < AEF_DT_NPARAM) {
        *field(p, i) = v;
    }
}

typedef struct problem {
    aef_drive_train_t base;
    unsigned n, idx[AEF_DT_NPARAM];
    double lo[AEF_DT_NPARAM], hi[AEF_DT_NPARAM]; /* in theta */
    size_t m;
    const double *f, *coh;
    const double complex *K;
} problem_t;

/* Residuals at theta (2m); 0 on success. */
static int residuals(const problem_t *pb, const double *theta, double *r)
{
    aef_drive_train_t p = pb->base;
    size_t i;
    unsigned j;
    for (j = 0; j < pb->n; ++j) {
        *field(&p, pb->idx[j]) = exp(theta[j]);
    }
    for (i = 0; i < pb->m; ++i) {
        double complex Km;
        const double w = pb->coh[i];
        if (aef_drive_train_stiffness(&p, two_pi * pb->f[i], p.k, &Km) != AEF_OK) {
            return 1;
        }
        r[2 * i] = w * (log(cabs(Km)) - log(cabs(pb->K[i])));
        r[2 * i + 1] = w * carg(Km / pb->K[i]);
    }
    return 0;
}

static double sumsq(const double *r, size_t n)
{
    double s = 0.0;
    size_t i;
    for (i = 0; i < n; ++i) {
        s += r[i] * r[i];
    }
    return s;
}

/* Forward-difference Jacobian (2m x n, column-major). */
static int jacobian(const problem_t *pb, const double *theta, const double *r, double *J,
                    double *work)
{
    double t[AEF_DT_NPARAM];
    unsigned j;
    size_t i;
    memcpy(t, theta, pb->n * sizeof *t);
    for (j = 0; j < pb->n; ++j) {
        const double h = 1e-6;
        t[j] = theta[j] + h;
        if (residuals(pb, t, work) != 0) {
            return 1;
        }
        for (i = 0; i < 2 * pb->m; ++i) {
            J[(size_t)j * 2 * pb->m + i] = (work[i] - r[i]) / h;
        }
        t[j] = theta[j];
    }
    return 0;
}

/* J^T J (n x n) and J^T r over the columns in use (use[j]). */
static void normal_eq(const problem_t *pb, const double *J, const double *r, double *A,
                      double *g)
{
    const size_t mm = 2 * pb->m;
    unsigned a, b;
    size_t i;
    for (a = 0; a < pb->n; ++a) {
        double s = 0.0;
        for (i = 0; i < mm; ++i) {
            s += J[(size_t)a * mm + i] * r[i];
        }
        g[a] = s;
        for (b = 0; b <= a; ++b) {
            double t = 0.0;
            for (i = 0; i < mm; ++i) {
                t += J[(size_t)a * mm + i] * J[(size_t)b * mm + i];
            }
            A[a * pb->n + b] = A[b * pb->n + a] = t;
        }
    }
}

/* Levenberg-Marquardt from theta (in/out) with the bounds as KKT
 * conditions; returns the cost, or -1 when it fails. */
static double lm(const problem_t *pb, double *theta, double *r, double *J, double *work,
                 unsigned *iters)
{
    const unsigned n = pb->n;
    const size_t mm = 2 * pb->m;
    double lambda = 1e-3, cost, A[AEF_DT_NPARAM * AEF_DT_NPARAM], g[AEF_DT_NPARAM];
    unsigned it, a, b;
    if (residuals(pb, theta, r) != 0) {
        return -1.0;
    }
    cost = sumsq(r, mm);
    for (it = 0; it < 300; ++it) {
        double S[AEF_DT_NPARAM * AEF_DT_NPARAM], d[AEF_DT_NPARAM], tn[AEF_DT_NPARAM], cn;
        unsigned fr[AEF_DT_NPARAM], nf = 0;
        lapack_int piv[AEF_DT_NPARAM];
        int accepted = 0;
        if (jacobian(pb, theta, r, J, work) != 0) {
            return -1.0;
        }
        normal_eq(pb, J, r, A, g);
        for (a = 0; a < n; ++a) { /* KKT: hold an unknown pressed on its bound */
            const int at_lo = theta[a] <= pb->lo[a] + 1e-12 && g[a] > 0.0;
            const int at_hi = theta[a] >= pb->hi[a] - 1e-12 && g[a] < 0.0;
            if (!at_lo && !at_hi) {
                fr[nf++] = a;
            }
        }
        if (nf == 0) {
            break;
        }
        while (!accepted && lambda < 1e12) {
            for (a = 0; a < nf; ++a) {
                for (b = 0; b < nf; ++b) {
                    S[a * nf + b] = A[fr[a] * n + fr[b]];
                }
                S[a * nf + a] += lambda * fmax(A[fr[a] * n + fr[a]], 1e-300);
                d[a] = -g[fr[a]];
            }
            if (LAPACKE_dgesv(LAPACK_ROW_MAJOR, (lapack_int)nf, 1, S, (lapack_int)nf, piv, d, 1) !=
                0) {
                lambda *= 4.0;
                continue;
            }
            memcpy(tn, theta, n * sizeof *tn);
            for (a = 0; a < nf; ++a) {
                const unsigned j = fr[a];
                tn[j] = fmin(fmax(theta[j] + d[a], pb->lo[j]), pb->hi[j]);
            }
            if (residuals(pb, tn, work) != 0) {
                lambda *= 4.0;
                continue;
            }
            cn = sumsq(work, mm);
            if (cn < cost) {
                const double drop = cost - cn;
                memcpy(theta, tn, n * sizeof *tn);
                memcpy(r, work, mm * sizeof *r);
                cost = cn;
                lambda = fmax(lambda / 3.0, 1e-12);
                accepted = 1;
                if (drop <= 1e-14 * cost + 1e-300) {
                    *iters += it + 1;
                    return cost;
                }
            } else {
                lambda *= 4.0;
            }
        }
        if (!accepted) {
            break; /* no descent left: a (constrained) minimum */
        }
    }
    *iters += it;
    return cost;
}

aef_status_t aef_actuator_fit(const aef_drive_train_t *start, unsigned mask, const double *lo,
                              const double *hi, size_t m, const double *f,
                              const double complex *K, const double *coh,
                              aef_actuator_fit_t *out)
{
    problem_t pb;
    double *r, *J, *work, t0[AEF_DT_NPARAM], best[AEF_DT_NPARAM], bestcost = HUGE_VAL;
    unsigned j, s, nstart;
    aef_status_t st = AEF_OK;
    if (start == NULL || lo == NULL || hi == NULL || f == NULL || K == NULL || coh == NULL ||
        out == NULL) {
        return AEF_ERR_NULL;
    }
    memset(out, 0, sizeof *out);
    memset(&pb, 0, sizeof pb);
    pb.base = *start;
    for (j = 0; j < AEF_DT_NPARAM; ++j) {
        if (mask & (1u << j)) {
            const double v = aef_dt_param(start, j);
            if (!(lo[j] > 0.0) || !(hi[j] > lo[j]) || !(v >= lo[j] && v <= hi[j])) {
                return AEF_ERR_RANGE;
            }
            pb.idx[pb.n] = j;
            pb.lo[pb.n] = log(lo[j]);
            pb.hi[pb.n] = log(hi[j]);
            t0[pb.n] = log(v);
            ++pb.n;
        }
    }
    if (pb.n == 0 || 2 * m <= pb.n || aef_drive_train_check(start, NULL, 0) != AEF_OK) {
        return AEF_ERR_RANGE;
    }
    pb.m = m;
    pb.f = f;
    pb.K = K;
    pb.coh = coh;
    r = malloc(2 * m * sizeof *r);
    work = malloc(2 * m * sizeof *work);
    J = malloc(2 * m * pb.n * sizeof *J);
    if (r == NULL || work == NULL || J == NULL) {
        free(r);
        free(work);
        free(J);
        return AEF_ERR_NOMEM;
    }
    nstart = 1 + 2 * pb.n;
    for (s = 0; s < nstart; ++s) {
        double th[AEF_DT_NPARAM], c;
        memcpy(th, t0, pb.n * sizeof *th);
        if (s > 0) { /* the start with one unknown scaled by 1/3 or 3 */
            const unsigned k = (s - 1) / 2;
            th[k] = fmin(fmax(th[k] + ((s - 1) % 2 ? log(3.0) : -log(3.0)), pb.lo[k]), pb.hi[k]);
        }
        c = lm(&pb, th, r, J, work, &out->iterations);
        if (c >= 0.0 && c < bestcost) {
            bestcost = c;
            memcpy(best, th, pb.n * sizeof *best);
        }
    }
    out->starts = nstart;
    if (!isfinite(bestcost)) {
        st = AEF_ERR_NOCONV;
    } else {
        double A[AEF_DT_NPARAM * AEF_DT_NPARAM], g[AEF_DT_NPARAM], s2;
        double Ainv[AEF_DT_NPARAM * AEF_DT_NPARAM];
        lapack_int piv[AEF_DT_NPARAM];
        unsigned a;
        out->p = pb.base;
        out->nfree = pb.n;
        for (j = 0; j < pb.n; ++j) {
            *field(&out->p, pb.idx[j]) = exp(best[j]);
            out->index[j] = pb.idx[j];
            out->at_bound[j] = best[j] <= pb.lo[j] + 1e-9 || best[j] >= pb.hi[j] - 1e-9;
        }
        residuals(&pb, best, r);
        out->rms = sqrt(sumsq(r, 2 * m) / (double)(2 * m));
        jacobian(&pb, best, r, J, work);
        normal_eq(&pb, J, r, A, g);
        /* the residual variance, not below a 0.1 % measurement floor, so
         * that exact data still show which directions the data do not fix */
        s2 = fmax(sumsq(r, 2 * m) / (double)(2 * m - pb.n), 1e-6);
        memset(Ainv, 0, sizeof Ainv);
        for (a = 0; a < pb.n; ++a) {
            Ainv[a * pb.n + a] = 1.0;
        }
        if (LAPACKE_dgesv(LAPACK_ROW_MAJOR, (lapack_int)pb.n, (lapack_int)pb.n, A,
                          (lapack_int)pb.n, piv, Ainv, (lapack_int)pb.n) == 0) {
            for (j = 0; j < pb.n; ++j) {
                out->rel_se[j] = sqrt(fmax(s2 * Ainv[j * pb.n + j], 0.0));
            }
        } else {
            for (j = 0; j < pb.n; ++j) {
                out->rel_se[j] = HUGE_VAL;
            }
        }
        for (j = 0; j < pb.n; ++j) {
            out->identifiable[j] = !out->at_bound[j] && out->rel_se[j] <= 0.1;
        }
    }
    free(r);
    free(work);
    free(J);
    return st;
}
