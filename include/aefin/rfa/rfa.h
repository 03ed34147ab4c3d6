/*
 * aefin offline: rational-function approximation of generalized
 * aerodynamic forces, for the time domain (the runtime's model table,
 * aefin/rt/model.h).
 *
 * With the GAFs Q(ik) tabulated at reduced frequencies k (aefin/aero/gaf.h:
 * k = omega b_ref / U, e^{+i omega t}), p = ik:
 *   Roger:          Q(p) ~ A0 + A1 p + A2 p^2 + sum_j A_{j+2} p / (p + beta_j)
 *   minimum-state:  Q(p) ~ A0 + A1 p + A2 p^2 + D (p I - R)^{-1} E p
 *                   (Karpel 1982; R = diag(-beta), D n x nl, E nl x n)
 * both returned in the minimum-state form the runtime takes (Roger's
 * lags as nl = n x nlag states: R = -beta_j I, D = [I ... I], E the A_{j+2}
 * stacked), the lag roots in the units of p (reduced frequency).
 *
 * Fits: Roger by linear least squares per term (real and imaginary parts
 * over the table); minimum-state by Karpel's alternation (E with D fixed,
 * then D with E fixed, each a linear least-squares problem over all terms
 * with one factorization), optionally with the roots optimized (a
 * coordinate search on log beta within 0.001 to 10 times k_max, each trial
 * a warm-started alternation of at most 40 steps, then a full one).
 * Constraints: exact at k = 0 (A0 = Q(0); the table must hold k = 0),
 * exact at one k_exact > 0 (minimum-state, A1 and A2 then follow from E
 * or D), A2 = 0. Weighting (minimum-state): the equations of term ij at
 * k_q are scaled by w_ij w_q, w_ij = r_i c_j with r_i, c_j the inverse
 * square roots of the largest magnitude in row i and column j of Q, and
 * (with weight_k) w_q the inverse of the largest term at k_q, else 1
 * (separable, so that each half-step keeps one matrix for all terms; small
 * terms are not swamped by large ones, nor, with weight_k, the low
 * frequencies by the high, where the GAFs grow like k^2; exact_k is the
 * other remedy for a table that reaches far beyond the flutter k).
 * Roger's terms are fitted one by one, unweighted.
 *
 * Error measures (over the table): per term, max_k |dQ_ij| / max_k |Q_ij|;
 * overall, the normalized maximum error max_{ij,k} |dQ_ij| / max_{ij,k}
 * |Q_ij| (normalized by the table's largest term) and the same ratio of
 * root-mean-squares; and, stricter where the table reaches high k (the
 * largest terms grow like k^2 there), the frequency-normalized maximum:
 * at each k the largest |dQ_ij| over the largest |Q_ij| at that k, its
 * worst k.
 *
 * Several Mach numbers (aef_rfa_fit_mach): one fit over all their tables
 * with the lag roots R and (minimum-state) the matrix D shared, A0, A1,
 * A2 and E per Mach. With R and D common the approximation is linear in
 * (A0, A1, A2, E), so the runtime's linear interpolation of those
 * matrices in Mach is the interpolation of the approximated GAFs.
 *
 * Memory: aef_rfa_fit and aef_rfa_fit_mach allocate the results' arrays;
 * aef_rfa_free releases them (each result separately).
 */
#ifndef AEFIN_RFA_H
#define AEFIN_RFA_H

#include <complex.h>

#include "aefin/rt/status.h"

typedef enum aef_rfa_kind {
    AEF_RFA_ROGER = 0,
    AEF_RFA_MINSTATE = 1
} aef_rfa_kind_t;

#define AEF_RFA_MAX_LAGS 32
#define AEF_RFA_MAX_MACH 16 /* tables of aef_rfa_fit_mach */

typedef struct aef_rfa_opts {
    aef_rfa_kind_t kind;
    unsigned nlag;          /* Roger lags, or minimum-state roots, 1..AEF_RFA_MAX_LAGS */
    const double *beta;     /* nlag lag roots > 0 (p units), or NULL: spread
                               geometrically from 0.3 k_max to 3 k_max */
    int exact_k0;           /* 1: A0 = Q(0) exactly (default 1) */
    double k_exact;         /* > 0: exact there too (minimum-state); 0: not */
    int a2_zero;            /* 1: A2 = 0 (default 0) */
    const double *a2_fixed; /* n x n: A2 held at this (e.g. the apparent
                               mass, aef_rfa_apparent_mass); NULL: free
                               (or zero with a2_zero) */
    int optimize_roots;     /* minimum-state: 1 optimizes beta (default 0) */
    int weight_k;           /* minimum-state: 1 weights each k by its largest
                               term (default 0) */
    unsigned max_iter;      /* minimum-state alternations (default 500) */
    double tol;             /* their relative change of the residual (default 1e-9) */
} aef_rfa_opts_t;

typedef struct aef_rfa {
    unsigned n, nl;            /* modes; lag states */
    double *A0, *A1, *A2;      /* n x n, row-major */
    double *D;                 /* n x nl */
    double *E;                 /* nl x n */
    double *R;                 /* nl, < 0 (p units) */
    double err_max, err_rms;   /* overall, normalized by the largest term */
    double err_kmax;           /* frequency-normalized maximum */
    double *err_term;          /* n x n, per term */
    unsigned iterations;       /* alternations (minimum-state; 0 for Roger) */
} aef_rfa_t;

/* Defaults: minimum-state, 4 roots spread, exact at 0, A2 free, no root
 * optimization, 500 alternations, tol 1e-9. */
void aef_rfa_opts_default(aef_rfa_opts_t *o);

/*
 * aef_rfa_fit: fit the table Q (nk x n x n, row-major, at rising k >= 0)
 * into *out. AEF_ERR_NULL, AEF_ERR_RANGE (nk too small for the unknowns,
 * k not rising, exact_k0 without k = 0 in the table, k_exact outside the
 * table or with A2 held, a beta not > 0), AEF_ERR_SINGULAR (LAPACK
 * failed), AEF_ERR_NOMEM; on failure *out is left zeroed (out not NULL).
 * It is aef_rfa_fit_mach with one table.
 */
aef_status_t aef_rfa_fit(unsigned nk, const double *k, unsigned n, const double complex *Q,
                         const aef_rfa_opts_t *o, aef_rfa_t *out);

/*
 * aef_rfa_fit_mach: fit nmach tables at once, Q[mu] Mach mu's (nk x n x n,
 * row-major, all at the same rising k >= 0, reduced frequency), into
 * out[0 .. nmach - 1] (out[mu] Mach mu's fit, a complete aef_rfa_t as
 * aef_rfa_fit gives: n, nl, A0 .. R, the errors, iterations).
 * - Shared: every out[mu].R is bitwise the same (the roots, optimized
 *   over all tables with optimize_roots); minimum-state, every out[mu].D
 *   is bitwise the same too. A0, A1, A2, E are Mach mu's. Roger's D = [I
 *   ... I] and R = -beta are common anyway: Roger over several Mach is
 *   Roger per Mach with the same beta.
 * - Minimum-state method: Karpel's alternation on the wide table of n
 *   rows and nmach n columns, Q'[q][i][mu n + j] = Q[mu][q][i][j]: the
 *   E-step (D fixed) gives [E_0 E_1 ...] and the A's, the D-step (all
 *   E fixed) the one D, each least squares over all Mach at once. The
 *   weights are those of aef_rfa_fit on the wide table (row i: its
 *   largest |Q| over every k and Mach; column mu n + j: Mach mu's column
 *   j; with weight_k, k_q: its largest term over every Mach), so the
 *   objective is one weighted sum over all Mach, which both half-steps
 *   lower. Constraints per Mach: exact_k0 (A0 = Re Q[mu](0)), k_exact
 *   (each table's own spline value at k_exact), a2_zero.
 * - Held A2: a2_fixed is NULL or nmach pointers, a2_fixed[mu] (n x n)
 *   Mach mu's held A2. When a2_fixed is not NULL it replaces o->a2_fixed
 *   (ignored then) and every Mach's A2 is held; when NULL, o->a2_fixed
 *   (NULL: A2 free or, with a2_zero, zero) holds every Mach's.
 * - Errors: out[mu].err_* against Mach mu's own table (aef_rfa_errors);
 *   out[mu].iterations the shared alternation's count (0 for Roger).
 * - nmach = 1 is aef_rfa_fit (which is aef_rfa_fit_mach(1, nk, k, n, &Q,
 *   NULL, o, out)), bit for bit.
 * Memory: the arrays are only read (each table and held A2 the caller's);
 * on success each out[mu] owns its arrays, the caller frees each with
 * aef_rfa_free. On any failure every out[mu] (nmach <= AEF_RFA_MAX_MACH)
 * is left zeroed, with nothing to free (aef_rfa_free on it is harmless);
 * for nmach out of range out is not touched.
 * Status: AEF_ERR_NULL (k, Q, o or out NULL, a Q[mu] NULL, a2_fixed not
 * NULL with an a2_fixed[mu] NULL), AEF_ERR_RANGE (nmach 0 or above
 * AEF_RFA_MAX_MACH, and aef_rfa_fit's: nk too small for the unknowns, k
 * not rising, exact_k0 without k = 0, k_exact outside the table or with
 * A2 held, a beta not > 0), AEF_ERR_SINGULAR (LAPACK failed),
 * AEF_ERR_NOMEM. Cost: the D-step's least squares, 2 nk nc rows by
 * 3 nc + nl unknowns (nc = nmach n), about 2 nk nc (3 nc + nl)^2 flops
 * per alternation, and memory of 2 nk nc (3 nc + nl) doubles.
 */
aef_status_t aef_rfa_fit_mach(unsigned nmach, unsigned nk, const double *k, unsigned n,
                              const double complex *const *Q, const double *const *a2_fixed,
                              const aef_rfa_opts_t *o, aef_rfa_t *out);

/*
 * aef_rfa_apparent_mass: A2 (n x n) from the top of the table, where the
 * noncirculatory (apparent-mass) term owns the k^2 growth of the real
 * part: A2 = -(Re Q(k_L) - Re Q(k_{L-1})) / (k_L^2 - k_{L-1}^2) over the
 * two largest k. AEF_ERR_RANGE (nk < 2 or k not rising).
 */
aef_status_t aef_rfa_apparent_mass(unsigned nk, const double *k, unsigned n,
                                   const double complex *Q, double *A2);

/* The fit at p (complex, p units) into Qp (n x n). */
void aef_rfa_eval(const aef_rfa_t *r, double complex p, double complex *Qp);

/* The error measures of r against a table (fills r->err_*). */
void aef_rfa_errors(aef_rfa_t *r, unsigned nk, const double *k, const double complex *Q);

void aef_rfa_free(aef_rfa_t *r);

#endif /* AEFIN_RFA_H */
