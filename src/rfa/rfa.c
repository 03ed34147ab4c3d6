/* aefin offline: Roger and minimum-state fits (aefin/rfa/rfa.h). */
#include "aefin/rfa/rfa.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/flutter/gaf_interp.h"

/* The default roots: geometric from 0.3 to 3 times the table's largest k
 * (lags at and beyond the k range; on the bundled fin's GAFs this spread
 * fits 4 roots to 0.8 % without root optimization, where 0.1 to 1 times
 * k_max gives 1.6 %). */
#define SPREAD_LO 0.3
#define SPREAD_HI 3.0

void aef_rfa_opts_default(aef_rfa_opts_t *o)
{
    memset(o, 0, sizeof *o);
    o->kind = AEF_RFA_MINSTATE;
    o->nlag = 4;
    o->exact_k0 = 1;
    o->max_iter = 500;
    o->tol = 1e-9;
}

/*
 * A minimum-state model of an nr x nc table (row-major, element (i, c) at
 * i nc + c): Q(p) ~ A0 + A1 p + A2 p^2 + D (p I - R)^{-1} E p. Over several
 * Mach numbers the table is the wide one, nr = n rows and nc = nmach n
 * columns, Mach mu's in columns mu n .. mu n + n - 1; one Mach's is the
 * square one. A0 .. R one block (A0 first, R last) when allocated here.
 */
typedef struct model {
    unsigned nr, nc, nl;
    double *A0, *A1, *A2;      /* nr x nc */
    double *D;                 /* nr x nl */
    double *E;                 /* nl x nc */
    double *R;                 /* nl */
    unsigned iterations;
} model_t;

/* The fitted quantities A0 .. E of a model (one block from A0). */
static size_t model_size(const model_t *r)
{
    return 3 * (size_t)r->nr * r->nc + (size_t)r->nl * (r->nr + r->nc);
}

/* The model at p (complex, p units) into Qp (nr x nc). */
static void model_eval(const model_t *r, double complex p, double complex *Qp)
{
    const unsigned nr = r->nr, nc = r->nc, nl = r->nl;
    unsigned i, j, l;
    for (i = 0; i < nr; ++i) {
        for (j = 0; j < nc; ++j) {
            const size_t ij = (size_t)i * nc + j;
            double complex s = r->A0[ij] + r->A1[ij] * p + r->A2[ij] * p * p;
            for (l = 0; l < nl; ++l) {
                s += r->D[(size_t)i * nl + l] * p / (p - r->R[l]) * r->E[(size_t)l * nc + j];
            }
            Qp[ij] = s;
        }
    }
}

/* The problem: the (wide) table, the weights, the constraints. */
typedef struct fit {
    unsigned nk, nr, nc, nl;   /* frequencies; the table's rows, columns; lags */
    const double *k;
    const double complex *Q;   /* nk x nr x nc */
    double complex *Qf;        /* nr x nc at k_exact, or NULL */
    double kf;
    const double *beta;        /* nl */
    const double *A0;          /* nr x nc when exact at 0, else NULL */
    int a2_zero;
    const double *A2fix;       /* nr x nc held A2, or NULL */
    double *wr, *wc;           /* row (nr) and column (nc) weights */
    double *wk;                /* frequency weights (nk), or NULL: 1 */
} fit_t;

/* The half-step's work arrays (sized for the larger of the two). */
typedef struct work {
    double *G, *B;             /* least-squares matrix, right sides */
    double *Et, *Dt;           /* E^T (nc x nl), D^T (nl x nr) */
    double complex *Qp;        /* nr x nc */
} work_t;

/* The table's element (other index m, free index j) of the half-step: the
 * E-step's other index is the row, its free index the column; the
 * D-step's the reverse. */
static size_t at(const fit_t *f, int tr, unsigned m, unsigned j)
{
    return tr ? (size_t)j * f->nc + m : (size_t)m * f->nc + j;
}

/* Q(k_q) at (other m, free j) of the half-step. */
static double complex qv(const fit_t *f, int tr, unsigned q, unsigned m, unsigned j)
{
    return f->Q[q * (size_t)f->nr * f->nc + at(f, tr, m, j)];
}

/* lambda_l(k) = i k / (i k + beta_l) */
static double complex lag(double k, double beta)
{
    const double complex p = (double complex)I * k;
    return p / (p + beta);
}

/* The unknowns of one free index of a half-step: [A0 (no, when not exact
 * at 0); A1 (no); A2 (no, unless held); X (nl)], no the other index's
 * count (with k_exact: X only, A1 and A2 following). */
typedef struct unknowns {
    unsigned no, nfree;        /* other and free index counts */
    unsigned na0, na1, na2, nu; /* A0, A1, A2 unknowns (0 or no); all */
    unsigned neq;              /* equations: (m, k, re/im) */
} unknowns_t;

static unknowns_t unknowns(const fit_t *f, int tr)
{
    const int exact = f->Qf != NULL, a2held = f->a2_zero || f->A2fix != NULL;
    unknowns_t u;
    u.no = tr ? f->nc : f->nr;
    u.nfree = tr ? f->nr : f->nc;
    u.na0 = f->A0 == NULL ? u.no : 0;
    u.na1 = exact ? 0 : u.no;
    u.na2 = exact || a2held ? 0 : u.no;
    u.nu = u.na0 + u.na1 + u.na2 + f->nl;
    u.neq = 2 * u.no * f->nk;
    return u;
}

/* The lag column's coefficient at k (with k_exact: less what the exact
 * match at k_f moves into A1 and A2). */
static double complex lag_column(const fit_t *f, double k, unsigned l)
{
    double complex lm = lag(k, f->beta[l]);
    if (f->Qf != NULL) {
        const double complex lf = lag(f->kf, f->beta[l]);
        lm = (creal(lm) - k * k / (f->kf * f->kf) * creal(lf)) +
             (double complex)I * (cimag(lm) - k / f->kf * cimag(lf));
    }
    return lm;
}

/* The right side at (other m, free j), k_q, before weighting: the table
 * less the held terms. */
static double complex rhs(const fit_t *f, int tr, unsigned q, unsigned m, unsigned j)
{
    const double kq = f->k[q];
    const size_t mj = at(f, tr, m, j);
    double complex b = qv(f, tr, q, m, j);
    if (f->A2fix != NULL) { /* Re Q = ... - A2 k^2: held, to the right side */
        b += f->A2fix[mj] * kq * kq;
    }
    if (f->A0 != NULL) {
        const double a0 = f->A0[mj];
        b -= a0;
        if (f->Qf != NULL) {
            const double complex qf = f->Qf[mj];
            b = (creal(b) + kq * kq / (f->kf * f->kf) * (a0 - creal(qf))) +
                (double complex)I * (cimag(b) - kq / f->kf * cimag(qf));
        }
    }
    return b;
}

/* The two equations (re, im) of other index m at k_q: their rows of G and
 * B, weighted by the other index's weight and k_q's. */
static void equations(const fit_t *f, int tr, const double *F, const unknowns_t *u, unsigned m,
                      unsigned q, double *G, double *B)
{
    const unsigned nl = f->nl, neq = u->neq;
    const double *w = tr ? f->wc : f->wr;
    const double kq = f->k[q], wq = w[m] * (f->wk != NULL ? f->wk[q] : 1.0);
    const size_t re = 2 * ((size_t)m * f->nk + q), im = re + 1;
    double *c;
    unsigned l, j;
    for (c = G + re; c < G + (size_t)neq * u->nu; c += neq) { /* zero the two rows */
        c[0] = c[1] = 0.0;
    }
    if (u->na0 > 0) {
        G[(size_t)m * neq + re] = wq;
    }
    if (u->na1 > 0) {
        G[(size_t)(u->na0 + m) * neq + im] = wq * kq;
    }
    if (u->na2 > 0) {
        G[(size_t)(u->na0 + u->na1 + m) * neq + re] = -wq * kq * kq;
    }
    for (l = 0; l < nl; ++l) {
        const double complex lm = lag_column(f, kq, l);
        const size_t col = (size_t)(u->na0 + u->na1 + u->na2 + l) * neq;
        G[col + re] = wq * F[(size_t)m * nl + l] * creal(lm);
        G[col + im] = wq * F[(size_t)m * nl + l] * cimag(lm);
    }
    for (j = 0; j < u->nfree; ++j) {
        const double complex b = rhs(f, tr, q, m, j);
        B[(size_t)j * neq + re] = wq * creal(b);
        B[(size_t)j * neq + im] = wq * cimag(b);
    }
}

/* Free index j's solution x into X (column j) and A0, A1, A2. */
static void unpack(const fit_t *f, int tr, const double *F, const unknowns_t *u, unsigned j,
                   const double *x, double *X, double *A0, double *A1, double *A2)
{
    const unsigned nl = f->nl;
    unsigned l, m;
    for (l = 0; l < nl; ++l) {
        X[(size_t)l * u->nfree + j] = x[u->na0 + u->na1 + u->na2 + l];
    }
    for (m = 0; m < u->no; ++m) {
        const size_t mj = at(f, tr, m, j);
        if (u->na0 > 0) {
            A0[mj] = x[m];
        }
        if (f->Qf != NULL) {
            /* A1, A2 from the exact match at k_f: Q_f = A0 - A2 kf^2
             * + i A1 kf + sum_l F lambda_l(kf) X */
            double complex s = 0.0;
            for (l = 0; l < nl; ++l) {
                s += F[(size_t)m * nl + l] * lag(f->kf, f->beta[l]) * x[l];
            }
            A2[mj] = (f->A0[mj] + creal(s) - creal(f->Qf[mj])) / (f->kf * f->kf);
            A1[mj] = (cimag(f->Qf[mj]) - cimag(s)) / f->kf;
        } else {
            A1[mj] = x[u->na0 + m];
            A2[mj] = u->na2 > 0 ? x[u->na0 + u->na1 + m] : f->A2fix != NULL ? f->A2fix[mj] : 0.0;
        }
    }
}

/*
 * One half-step over all "free" indices at once (the E-step's the
 * columns, the D-step's the rows): with the lag factor F (other count x
 * nl; D in the E-step, E^T in the D-step) and the unknowns above, one
 * least-squares matrix for all free indices. Writes X (nl x free count,
 * column j), and A0, A1, A2 (nr x nc).
 */
static aef_status_t half_step(const fit_t *f, int tr, const double *F, double *X, double *A0,
                              double *A1, double *A2, double *G, double *B)
{
    const unknowns_t u = unknowns(f, tr);
    unsigned m, q, j;
    lapack_int rank, *jpvt, info;
    for (m = 0; m < u.no; ++m) {
        for (q = 0; q < f->nk; ++q) {
            equations(f, tr, F, &u, m, q, G, B);
        }
    }
    jpvt = calloc(u.nu, sizeof *jpvt);
    if (jpvt == NULL) {
        return AEF_ERR_NOMEM;
    }
    info = LAPACKE_dgelsy(LAPACK_COL_MAJOR, (lapack_int)u.neq, (lapack_int)u.nu,
                          (lapack_int)u.nfree, G, (lapack_int)u.neq, B, (lapack_int)u.neq, jpvt,
                          1e-13, &rank);
    free(jpvt);
    if (info != 0) {
        return AEF_ERR_SINGULAR;
    }
    for (j = 0; j < u.nfree; ++j) {
        unpack(f, tr, F, &u, j, B + (size_t)j * u.neq, X, A0, A1, A2);
    }
    return AEF_OK;
}

/* The result's arrays as a model of its square table. */
static model_t model_view(const aef_rfa_t *r)
{
    model_t v;
    v.nr = v.nc = r->n;
    v.nl = r->nl;
    v.A0 = r->A0;
    v.A1 = r->A1;
    v.A2 = r->A2;
    v.D = r->D;
    v.E = r->E;
    v.R = r->R;
    v.iterations = r->iterations;
    return v;
}

void aef_rfa_eval(const aef_rfa_t *r, double complex p, double complex *Qp)
{
    const model_t v = model_view(r);
    model_eval(&v, p, Qp);
}

aef_status_t aef_rfa_apparent_mass(unsigned nk, const double *k, unsigned n,
                                   const double complex *Q, double *A2)
{
    const size_t nn = (size_t)n * n;
    size_t ij;
    double d;
    if (k == NULL || Q == NULL || A2 == NULL) {
        return AEF_ERR_NULL;
    }
    if (nk < 2 || !(k[nk - 1] > k[nk - 2])) {
        return AEF_ERR_RANGE;
    }
    d = k[nk - 1] * k[nk - 1] - k[nk - 2] * k[nk - 2];
    for (ij = 0; ij < nn; ++ij) {
        A2[ij] = -(creal(Q[(nk - 1) * nn + ij]) - creal(Q[(nk - 2) * nn + ij])) / d;
    }
    return AEF_OK;
}

void aef_rfa_errors(aef_rfa_t *r, unsigned nk, const double *k, const double complex *Q)
{
    const unsigned n = r->n;
    const size_t nn = (size_t)n * n;
    double complex *Qp = malloc(nn * sizeof *Qp);
    double *qmax = calloc(nn, sizeof *qmax), *emax = calloc(nn, sizeof *emax);
    double gq = 0.0, ge = 0.0, sq = 0.0, se = 0.0, worst = 0.0;
    unsigned q;
    size_t ij;
    if (Qp == NULL || qmax == NULL || emax == NULL) {
        r->err_max = r->err_rms = r->err_kmax = (double)NAN;
        free(Qp);
        free(qmax);
        free(emax);
        return;
    }
    for (q = 0; q < nk; ++q) {
        double qk = 0.0, ek = 0.0;
        aef_rfa_eval(r, (double complex)I * k[q], Qp);
        for (ij = 0; ij < nn; ++ij) {
            const double e = cabs(Qp[ij] - Q[q * nn + ij]), a = cabs(Q[q * nn + ij]);
            emax[ij] = fmax(emax[ij], e);
            qmax[ij] = fmax(qmax[ij], a);
            qk = fmax(qk, a);
            ek = fmax(ek, e);
            se += e * e;
            sq += a * a;
        }
        if (qk > 0.0) {
            worst = fmax(worst, ek / qk);
        }
    }
    for (ij = 0; ij < nn; ++ij) {
        gq = fmax(gq, qmax[ij]);
        ge = fmax(ge, emax[ij]);
        if (r->err_term != NULL) {
            r->err_term[ij] = qmax[ij] > 0.0 ? emax[ij] / qmax[ij] : emax[ij];
        }
    }
    r->err_max = gq > 0.0 ? ge / gq : ge;
    r->err_rms = sq > 0.0 ? sqrt(se / sq) : sqrt(se);
    r->err_kmax = worst;
    free(Qp);
    free(qmax);
    free(emax);
}

void aef_rfa_free(aef_rfa_t *r)
{
    if (r != NULL) {
        free(r->A0);
        free(r->err_term);
        memset(r, 0, sizeof *r);
    }
}


/* One allocation for the result's arrays. */
static aef_status_t alloc_result(aef_rfa_t *r, unsigned n, unsigned nl)
{
    const size_t nn = (size_t)n * n;
    memset(r, 0, sizeof *r);
    r->n = n;
    r->nl = nl;
    r->A0 = calloc(3 * nn + 2 * (size_t)n * nl + nl, sizeof *r->A0);
    r->err_term = calloc(nn, sizeof *r->err_term);
    if (r->A0 == NULL || r->err_term == NULL) {
        aef_rfa_free(r);
        return AEF_ERR_NOMEM;
    }
    r->A1 = r->A0 + nn;
    r->A2 = r->A1 + nn;
    r->D = r->A2 + nn;
    r->E = r->D + (size_t)n * nl;
    r->R = r->E + (size_t)nl * n;
    return AEF_OK;
}

/* The weighted residual sum of squares of a minimum-state fit. */
static double wrss(const fit_t *f, const model_t *r, double complex *Qp)
{
    const unsigned nr = f->nr, nc = f->nc;
    double s = 0.0;
    unsigned q, i, j;
    for (q = 0; q < f->nk; ++q) {
        model_eval(r, (double complex)I * f->k[q], Qp);
        for (i = 0; i < nr; ++i) {
            for (j = 0; j < nc; ++j) {
                const double e = cabs(Qp[(size_t)i * nc + j] - qv(f, 0, q, i, j)) * f->wr[i] *
                                 f->wc[j] * (f->wk != NULL ? f->wk[q] : 1.0);
                s += e * e;
            }
        }
    }
    return s;
}

/* D^T (nl x nr) into D; then each lag's scale moved from D to E (D's
 * columns of unit largest entry). */
static void normalize_lags(model_t *r, const double *Dt)
{
    const unsigned nr = r->nr, nc = r->nc, nl = r->nl;
    unsigned l, i;
    for (l = 0; l < nl; ++l) {
        double s = 0.0;
        for (i = 0; i < nr; ++i) {
            r->D[(size_t)i * nl + l] = Dt[(size_t)l * nr + i];
            s = fmax(s, fabs(Dt[(size_t)l * nr + i]));
        }
        if (s > 0.0) {
            for (i = 0; i < nr; ++i) {
                r->D[(size_t)i * nl + l] /= s;
            }
            for (i = 0; i < nc; ++i) {
                r->E[(size_t)l * nc + i] *= s;
            }
        }
    }
}

/* Karpel's alternation from r's current D; its residual into *res. */
static aef_status_t alternate(const fit_t *f, unsigned max_iter, double tol, model_t *r,
                              const work_t *w, double *res)
{
    const unsigned nc = f->nc, nl = f->nl;
    double prev = HUGE_VAL;
    unsigned it, c, l;
    aef_status_t st = AEF_OK;
    for (l = 0; l < nl; ++l) {
        r->R[l] = -f->beta[l];
    }
    *res = HUGE_VAL;
    for (it = 0; it < max_iter && st == AEF_OK; ++it) {
        /* E with D fixed */
        st = half_step(f, 0, r->D, r->E, r->A0, r->A1, r->A2, w->G, w->B);
        if (st != AEF_OK) {
            break;
        }
        /* D with E fixed: the transposed problem, E^T as its factor */
        for (l = 0; l < nl; ++l) {
            for (c = 0; c < nc; ++c) {
                w->Et[(size_t)c * nl + l] = r->E[(size_t)l * nc + c];
            }
        }
        st = half_step(f, 1, w->Et, w->Dt, r->A0, r->A1, r->A2, w->G, w->B);
        if (st != AEF_OK) {
            break;
        }
        normalize_lags(r, w->Dt);
        *res = wrss(f, r, w->Qp);
        r->iterations = it + 1;
        if (fabs(prev - *res) <= tol * *res) {
            break;
        }
        prev = *res;
    }
    return st;
}

/*
 * The roots' coordinate search on log beta: each root up and down by a
 * factor that shrinks from 1.5 to 1.02, within 0.001 to 10 times k_max;
 * each trial a warm-started alternation of at most 40 steps (undone when
 * it does not lower the residual), then a full alternation at the roots
 * found. beta is f's (changed in place); *res the residual, in and out.
 */
static aef_status_t search_roots(const fit_t *f, const aef_rfa_opts_t *o, model_t *r,
                                 double *beta, double kmax, const work_t *w, double *res)
{
    const size_t keep = model_size(r); /* A0..E */
    double *save = malloc(keep * sizeof *save), best = *res, fac = 1.5;
    aef_status_t st = save != NULL ? AEF_OK : AEF_ERR_NOMEM;
    unsigned l, d;
    while (fac > 1.02 && st == AEF_OK) {
        int improved = 0;
        for (l = 0; l < f->nl && st == AEF_OK; ++l) {
            for (d = 0; d < 2 && st == AEF_OK; ++d) {
                const double old = beta[l], trial = d == 0 ? old * fac : old / fac;
                if (!(trial >= 1e-3 * kmax && trial <= 10.0 * kmax)) {
                    continue;
                }
                memcpy(save, r->A0, keep * sizeof *save);
                beta[l] = trial;
                st = alternate(f, 40, o->tol, r, w, res);
                if (st == AEF_OK && *res < best * (1.0 - 1e-6)) {
                    best = *res;
                    improved = 1;
                } else {
                    beta[l] = old;
                    memcpy(r->A0, save, keep * sizeof *save);
                }
            }
        }
        if (!improved) {
            fac = sqrt(fac);
        }
    }
    free(save);
    return st == AEF_OK ? alternate(f, o->max_iter, o->tol, r, w, res) : st;
}

/* Mach mu's held A2 (n x n), or NULL: free (or zero with a2_zero). */
static const double *held_a2(const aef_rfa_opts_t *o, const double *const *a2_fixed, unsigned mu)
{
    return a2_fixed != NULL ? a2_fixed[mu] : o->a2_fixed;
}

/* Roger's fit of one table into out (allocated here): per term, a
 * scalar problem with the factor [1 ... 1]. */
static aef_status_t roger_fit(unsigned nk, const double *k, unsigned n, const double complex *Q,
                              const double *A2fix, const aef_rfa_opts_t *o, const double *beta,
                              aef_rfa_t *out)
{
    const size_t nn = (size_t)n * n, nr = 2 * (size_t)nk;
    const unsigned m = o->nlag, a2free = !o->a2_zero && A2fix == NULL;
    const unsigned nunk = (o->exact_k0 ? 0u : 1u) + 1u + (a2free ? 1u : 0u) + m;
    double complex *qt = malloc(nk * sizeof *qt);
    double ones[AEF_RFA_MAX_LAGS], x[AEF_RFA_MAX_LAGS], a0 = 0.0, a1, a2, w1 = 1.0, a00, a2h;
    double *G = malloc(nr * (nunk + 1) * sizeof *G), *B = malloc(nr * sizeof *B);
    fit_t f;
    unsigned q, i, j, l;
    aef_status_t st =
        qt == NULL || G == NULL || B == NULL ? AEF_ERR_NOMEM : alloc_result(out, n, n * m);
    for (l = 0; l < m; ++l) {
        ones[l] = 1.0;
    }
    memset(&f, 0, sizeof f);
    f.nk = nk;
    f.k = k;
    f.a2_zero = o->a2_zero;
    f.nr = f.nc = 1;
    f.nl = m;
    f.beta = beta;
    f.wr = f.wc = &w1;
    for (i = 0; i < n && st == AEF_OK; ++i) {
        for (j = 0; j < n && st == AEF_OK; ++j) {
            for (q = 0; q < nk; ++q) {
                qt[q] = Q[q * nn + (size_t)i * n + j];
            }
            f.Q = qt;
            if (A2fix != NULL) {
                a2h = A2fix[(size_t)i * n + j];
                f.A2fix = &a2h;
            }
            a00 = creal(qt[0]);
            f.A0 = o->exact_k0 ? &a00 : NULL;
            st = half_step(&f, 0, ones, x, &a0, &a1, &a2, G, B);
            out->A0[(size_t)i * n + j] = o->exact_k0 ? a00 : a0;
            out->A1[(size_t)i * n + j] = a1;
            out->A2[(size_t)i * n + j] = a2;
            for (l = 0; l < m; ++l) {
                out->E[((size_t)l * n + i) * n + j] = x[l];
            }
        }
    }
    for (l = 0; l < m && st == AEF_OK; ++l) {
        for (i = 0; i < n; ++i) {
            out->D[(size_t)i * out->nl + (size_t)l * n + i] = 1.0;
            out->R[(size_t)l * n + i] = -beta[l];
        }
    }
    free(qt);
    free(G);
    free(B);
    if (st == AEF_OK) {
        aef_rfa_errors(out, nk, k, Q);
    }
    return st;
}

/* Mach mu's n x n block src into the wide n x nc dst (columns mu n ..). */
static void put_block(unsigned n, unsigned nc, unsigned mu, const double complex *src,
                      double complex *dst)
{
    unsigned i, j;
    for (i = 0; i < n; ++i) {
        for (j = 0; j < n; ++j) {
            dst[(size_t)i * nc + (size_t)mu * n + j] = src[(size_t)i * n + j];
        }
    }
}

/* The separable weights from the wide table's rows' and columns' largest
 * terms, and each frequency's largest term into wk (the GAFs grow like
 * k^2: unweighted, the top of the table would own the fit). */
static void weights(const fit_t *f, double *wk)
{
    const size_t rc = (size_t)f->nr * f->nc;
    unsigned q, i, c;
    size_t ic;
    for (i = 0; i < f->nr; ++i) {
        double s = 0.0;
        for (q = 0; q < f->nk; ++q) {
            for (c = 0; c < f->nc; ++c) {
                s = fmax(s, cabs(f->Q[q * rc + (size_t)i * f->nc + c]));
            }
        }
        f->wr[i] = s > 0.0 ? 1.0 / sqrt(s) : 1.0;
    }
    for (c = 0; c < f->nc; ++c) {
        double s = 0.0;
        for (q = 0; q < f->nk; ++q) {
            for (i = 0; i < f->nr; ++i) {
                s = fmax(s, cabs(f->Q[q * rc + (size_t)i * f->nc + c]));
            }
        }
        f->wc[c] = s > 0.0 ? 1.0 / sqrt(s) : 1.0;
    }
    for (q = 0; q < f->nk; ++q) {
        double s = 0.0;
        for (ic = 0; ic < rc; ++ic) {
            s = fmax(s, cabs(f->Q[q * rc + ic]));
        }
        wk[q] = s > 0.0 ? 1.0 / s : 1.0;
    }
}

/* The wide table at k_exact (each Mach's by its own splines in k) into
 * f->Qf; tmp n x n scratch. */
static aef_status_t wide_at(const fit_t *f, unsigned nmach, const double complex *const *Q,
                            double complex *tmp)
{
    const unsigned n = f->nr;
    unsigned mu;
    for (mu = 0; mu < nmach; ++mu) {
        aef_gaf_interp_t gi;
        const aef_status_t st = aef_gaf_interp_init(&gi, f->nk, n, f->k, Q[mu]);
        if (st != AEF_OK) {
            return st;
        }
        (void)aef_gaf_interp_at(&gi, f->kf, tmp);
        aef_gaf_interp_free(&gi);
        put_block(n, f->nc, mu, tmp, f->Qf);
    }
    return AEF_OK;
}

/*
 * The wide problem's table and constraints from the caller's tables: Q'
 * (f->Q, nk x n x nc), the weights, A0' = Re Q'(0) when exact at 0 (also
 * into r->A0), the held A2' (A2w) and Q' at k_exact (f->Qf) when asked.
 */
static aef_status_t setup_wide(fit_t *f, unsigned nmach, const double complex *const *Q,
                               const double *const *a2_fixed, const aef_rfa_opts_t *o,
                               double complex *Qw, double *A0w, double *A2w, double *wk,
                               model_t *r, double complex *tmp)
{
    const unsigned n = f->nr, nc = f->nc;
    const size_t nn = (size_t)n * n, rc = (size_t)n * nc;
    unsigned q, mu, i;
    size_t ic;
    for (q = 0; q < f->nk; ++q) {
        for (mu = 0; mu < nmach; ++mu) {
            put_block(n, nc, mu, Q[mu] + q * nn, Qw + q * rc);
        }
    }
    f->Q = Qw;
    weights(f, wk);
    f->wk = o->weight_k ? wk : NULL;
    if (o->exact_k0) {
        for (ic = 0; ic < rc; ++ic) {
            A0w[ic] = creal(Qw[ic]);
        }
        f->A0 = A0w;
        memcpy(r->A0, A0w, rc * sizeof *A0w);
    }
    if (held_a2(o, a2_fixed, 0) != NULL) {
        for (mu = 0; mu < nmach; ++mu) {
            const double *a2 = held_a2(o, a2_fixed, mu);
            for (i = 0; i < n; ++i) {
                memcpy(A2w + (size_t)i * nc + (size_t)mu * n, a2 + (size_t)i * n,
                       n * sizeof *a2);
            }
        }
        f->A2fix = A2w;
    }
    return o->k_exact != 0.0 ? wide_at(f, nmach, Q, tmp) : AEF_OK;
}

/* The wide model's Mach mu into out (allocated here), with Mach mu's
 * errors against its own table Q (nk x n x n). */
static aef_status_t split(const model_t *r, unsigned mu, unsigned n, unsigned nk, const double *k,
                          const double complex *Q, aef_rfa_t *out)
{
    const unsigned nl = r->nl, nc = r->nc;
    const aef_status_t st = alloc_result(out, n, nl);
    unsigned i, l;
    if (st != AEF_OK) {
        return st;
    }
    for (i = 0; i < n; ++i) {
        const size_t src = (size_t)i * nc + (size_t)mu * n, dst = (size_t)i * n;
        memcpy(out->A0 + dst, r->A0 + src, n * sizeof *out->A0);
        memcpy(out->A1 + dst, r->A1 + src, n * sizeof *out->A1);
        memcpy(out->A2 + dst, r->A2 + src, n * sizeof *out->A2);
    }
    for (l = 0; l < nl; ++l) {
        memcpy(out->E + (size_t)l * n, r->E + (size_t)l * nc + (size_t)mu * n,
               n * sizeof *out->E);
    }
    memcpy(out->D, r->D, (size_t)n * nl * sizeof *out->D);
    memcpy(out->R, r->R, nl * sizeof *out->R);
    out->iterations = r->iterations;
    aef_rfa_errors(out, nk, k, Q);
    return AEF_OK;
}

/*
 * The minimum-state fit over nmach tables: the ordinary one on the wide
 * table (n rows, nc = nmach n columns), its E-step's free index the
 * columns (E' = [E_0 E_1 ...], A0', A1', A2' n x nc), its D-step's the
 * rows (factor E'^T); then split per Mach into out[0 .. nmach - 1].
 */
static aef_status_t minstate_fit(unsigned nmach, unsigned nk, const double *k, unsigned n,
                                 const double complex *const *Q, const double *const *a2_fixed,
                                 const aef_rfa_opts_t *o, double *beta, aef_rfa_t *out)
{
    const unsigned m = o->nlag, nc = nmach * n;
    const size_t rc = (size_t)n * nc, neq = 2 * (size_t)nk * nc, nu = 3 * (size_t)nc + m;
    double complex *Qw = malloc(nk * rc * sizeof *Qw), *Qf = malloc(rc * sizeof *Qf);
    double complex *Qp = malloc(rc * sizeof *Qp);
    double *d = calloc(neq * nu + neq * n + (size_t)m * (nc + n) + 2 * rc + n + nc + nk +
                           3 * rc + (size_t)m * (n + nc) + m,
                       sizeof *d);
    fit_t f;
    work_t w;
    model_t r;
    double res, *A0w, *A2w, *wk;
    unsigned i, l, mu;
    aef_status_t st = Qw == NULL || Qf == NULL || Qp == NULL || d == NULL ? AEF_ERR_NOMEM : AEF_OK;
    if (st == AEF_OK) {
        memset(&f, 0, sizeof f);
        f.nk = nk;
        f.nr = n;
        f.nc = nc;
        f.nl = m;
        f.k = k;
        f.kf = o->k_exact;
        f.beta = beta;
        f.a2_zero = o->a2_zero;
        f.Qf = o->k_exact != 0.0 ? Qf : NULL;
        w.G = d;
        w.B = w.G + neq * nu;
        w.Et = w.B + neq * n;
        w.Dt = w.Et + (size_t)m * nc;
        w.Qp = Qp;
        A0w = w.Dt + (size_t)m * n;
        A2w = A0w + rc;
        f.wr = A2w + rc;
        f.wc = f.wr + n;
        wk = f.wc + nc;
        r.nr = n;
        r.nc = nc;
        r.nl = m;
        r.iterations = 0;
        r.A0 = wk + nk;
        r.A1 = r.A0 + rc;
        r.A2 = r.A1 + rc;
        r.D = r.A2 + rc;
        r.E = r.D + (size_t)n * m;
        r.R = r.E + (size_t)m * nc;
        st = setup_wide(&f, nmach, Q, a2_fixed, o, Qw, A0w, A2w, wk, &r, Qp);
    }
    if (st == AEF_OK) {
        /* the start: D's columns a cosine basis over the modes */
        for (i = 0; i < n; ++i) {
            for (l = 0; l < m; ++l) {
                r.D[(size_t)i * m + l] = cos(3.14159265358979323846 * (i + 0.5) * l / n);
            }
        }
        st = alternate(&f, o->max_iter, o->tol, &r, &w, &res);
    }
    if (st == AEF_OK && o->optimize_roots) {
        st = search_roots(&f, o, &r, beta, k[nk - 1], &w, &res);
    }
    for (mu = 0; mu < nmach && st == AEF_OK; ++mu) {
        st = split(&r, mu, n, nk, k, Q[mu], &out[mu]);
    }
    free(Qw);
    free(Qf);
    free(Qp);
    free(d);
    return st;
}

/* The inputs' checks (aef_rfa_fit_mach's AEF_ERR_NULL and AEF_ERR_RANGE)
 * and the roots into beta. */
static aef_status_t check_input(unsigned nmach, unsigned nk, const double *k, unsigned n,
                                const double complex *const *Q, const double *const *a2_fixed,
                                const aef_rfa_opts_t *o, double *beta)
{
    unsigned mu, q, l, m, nunk;
    int held;
    double kmax;
    if (k == NULL || Q == NULL || o == NULL) {
        return AEF_ERR_NULL;
    }
    if (nmach == 0 || nmach > AEF_RFA_MAX_MACH) {
        return AEF_ERR_RANGE;
    }
    for (mu = 0; mu < nmach; ++mu) {
        if (Q[mu] == NULL || (a2_fixed != NULL && a2_fixed[mu] == NULL)) {
            return AEF_ERR_NULL;
        }
    }
    held = o->a2_zero || held_a2(o, a2_fixed, 0) != NULL;
    m = o->nlag;
    nunk = (o->exact_k0 ? 0u : 1u) + 1u + (held ? 0u : 1u) + m; /* per term, Roger */
    if (n == 0 || m == 0 || m > AEF_RFA_MAX_LAGS || 2 * nk < nunk + 1 ||
        (o->k_exact != 0.0 && (held || !o->exact_k0 || o->kind != AEF_RFA_MINSTATE))) {
        return AEF_ERR_RANGE;
    }
    for (q = 0; q < nk; ++q) {
        if (!(k[q] >= 0.0) || (q > 0 && !(k[q] > k[q - 1]))) {
            return AEF_ERR_RANGE;
        }
    }
    kmax = k[nk - 1];
    if ((o->exact_k0 && k[0] != 0.0) || !(kmax > 0.0) ||
        (o->k_exact != 0.0 && !(o->k_exact > k[0] && o->k_exact <= kmax))) {
        return AEF_ERR_RANGE;
    }
    for (l = 0; l < m; ++l) {
        beta[l] = o->beta != NULL ? o->beta[l]
                                  : (m == 1 ? SPREAD_LO * kmax
                                            : SPREAD_LO * kmax *
                                                  pow(SPREAD_HI / SPREAD_LO, (double)l / (m - 1)));
        if (!(beta[l] > 0.0) || !isfinite(beta[l])) {
            return AEF_ERR_RANGE;
        }
    }
    return AEF_OK;
}

aef_status_t aef_rfa_fit_mach(unsigned nmach, unsigned nk, const double *k, unsigned n,
                              const double complex *const *Q, const double *const *a2_fixed,
                              const aef_rfa_opts_t *o, aef_rfa_t *out)
{
    double beta[AEF_RFA_MAX_LAGS];
    unsigned mu;
    aef_status_t st;
    if (out == NULL) {
        return AEF_ERR_NULL;
    }
    if (nmach <= AEF_RFA_MAX_MACH) {
        memset(out, 0, nmach * sizeof *out);
    }
    st = check_input(nmach, nk, k, n, Q, a2_fixed, o, beta);
    if (st == AEF_OK && o->kind == AEF_RFA_ROGER) {
        /* D = [I ... I], R = -beta: shared anyway, so Roger per Mach */
        for (mu = 0; mu < nmach && st == AEF_OK; ++mu) {
            st = roger_fit(nk, k, n, Q[mu], held_a2(o, a2_fixed, mu), o, beta, &out[mu]);
        }
    } else if (st == AEF_OK) {
        st = minstate_fit(nmach, nk, k, n, Q, a2_fixed, o, beta, out);
    }
    if (st != AEF_OK && nmach <= AEF_RFA_MAX_MACH) {
        for (mu = 0; mu < nmach; ++mu) {
            aef_rfa_free(&out[mu]);
        }
    }
    return st;
}

aef_status_t aef_rfa_fit(unsigned nk, const double *k, unsigned n, const double complex *Q,
                         const aef_rfa_opts_t *o, aef_rfa_t *out)
{
    const double complex *const tab[1] = {Q};
    return aef_rfa_fit_mach(1, nk, k, n, tab, NULL, o, out);
}
