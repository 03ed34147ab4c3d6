/*
 * aefin offline: doublet-lattice and doublet-hybrid matrices (aefin/aero/dlm.h).
 *
 * Each box j sends from its doublet line (the quarter-chord line), in the
 * line's frame: midpoint m, spanwise unit e_s and normal n_s (both in the
 * yz-plane: CAERO-like panels are streamwise), half width e (in the
 * yz-plane) and sweep dx/d(eta) = tl. A receiving point r (a control point,
 * normal n_r) has lateral and normal offsets ybar = (r - m).e_s,
 * zbar = (r - m).n_s. Along the line, at eta = e s:
 *   x0 = (r - m)_x - eta tl,  r1^2 = (ybar - eta)^2 + zbar^2,
 *   T1 = n_r . n_s,
 *   T2 = (r_perp . n_r)(r_perp . n_s) = zbar [(ybar - eta)(e_s . n_r) + zbar T1]
 * (r_perp = (ybar - eta) e_s + zbar n_s, the yz-part of the separation).
 * The increment (Albano & Rodden; Rodden, Giesing & Kalman) is
 *   D1 = -(chord / (8 pi)) int [P1 / r1^2 + P2 / r1^4] d(eta),
 *   P1 = (e^{-i omega x0/U} K1 - K10) T1,  P2 = (e^{-i omega x0/U} K2 - K20) T2,
 * the numerators sampled at the scheme's points (aefin/aero/dlm_line.h gives
 * the weights; in s, d(eta) = e ds, r1^2 = e^2 ((y - s)^2 + z^2)). The
 * published kernel is written for the opposite sign of normalwash to this
 * file's (w along n): the increment enters negated, which is what makes
 * the 2-D limit match Theodorsen and the steady kernel match the vortex
 * lattice (test_dlm.c). A receiving point within AEF_DLM_LINE_ZMIN e of
 * the sending plane is taken in it (zbar = 0, T2 = 0).
 */
#include "aefin/aero/dlm.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/aero/dlm_line.h"
#include "aefin/aero/vlm.h"

static const double pi = 3.14159265358979323846;

void aef_dlm_opts_default(aef_dlm_opts_t *o, aef_dlm_scheme_t scheme)
{
    o->mach = 0.0;
    o->b_ref = 1.0;
    o->symmetry = 0;
    o->scheme = scheme;
    o->fit = scheme == AEF_DLM_PARABOLIC ? AEF_DLM_LASCHKA : AEF_DLM_DESMARAIS;
}

static unsigned degree_of(aef_dlm_scheme_t s)
{
    return s == AEF_DLM_QUARTIC ? 4u : s == AEF_DHM ? 0u : 2u;
}

unsigned aef_dlm_samples(aef_dlm_scheme_t scheme)
{
    return degree_of(scheme) + 1;
}

double aef_dlm_kernel_count(const aef_aero_mesh_t *mesh, const aef_dlm_opts_t *o)
{
    const unsigned ns = aef_dlm_samples(o->scheme);
    double per_receiver = 0.0;
    unsigned j;
    for (j = 0; j < mesh->nbox; ++j) {
        per_receiver += ns; /* minus the shared end of every box with an inboard neighbour */
        if (mesh->outboard[j] >= 0 && ns > 1) {
            per_receiver -= 1.0;
        }
    }
    return per_receiver * mesh->nbox * (o->symmetry != 0 ? 2.0 : 1.0);
}

/* A sending line's frame. */
typedef struct line {
    double m[3], es[2], ns[2], e, tl, chord; /* es, ns: y and z components */
} line_t;

static void line_of(const aef_aero_mesh_t *mesh, unsigned j, int image, line_t *l)
{
    const double *a = mesh->qa + 3 * (size_t)j, *b = mesh->qb + 3 * (size_t)j;
    const double *n = mesh->normal + 3 * (size_t)j;
    const double dy = b[1] - a[1], dz = b[2] - a[2], len = sqrt(dy * dy + dz * dz);
    const double f = image ? -1.0 : 1.0; /* the mirror y -> -y */
    l->m[0] = 0.5 * (a[0] + b[0]);
    l->m[1] = f * 0.5 * (a[1] + b[1]);
    l->m[2] = 0.5 * (a[2] + b[2]);
    l->es[0] = f * dy / len;
    l->es[1] = dz / len;
    l->ns[0] = f * n[1];
    l->ns[1] = n[2];
    l->e = 0.5 * len;
    l->tl = (b[0] - a[0]) / len;
    l->chord = mesh->chord[j];
}

/* What a receiving point sees of a line, shared by the frequencies. */
typedef struct pair {
    unsigned ns;               /* samples */
    int nonplanar;
    double t1;                 /* T1 (one value along the line) */
    double w1[5], w2[5], t2[5]; /* line weights scaled to eta; T2 at the samples */
    aef_dlm_kernel_geom_t g[5];
} pair_t;

/* The pair's weights and geometry; the kernel geometry from sample
 * `first` on (1 when sample 0 is shared with the inboard neighbour). */
static void pair_of(const aef_dlm_opts_t *o, const double *r, const double *nr, const line_t *l,
                    unsigned first, pair_t *p)
{
    const double d[3] = {r[0] - l->m[0], r[1] - l->m[1], r[2] - l->m[2]};
    const double ybar = d[1] * l->es[0] + d[2] * l->es[1];
    double zbar = d[1] * l->ns[0] + d[2] * l->ns[1];
    const double c = nr[1] * l->es[0] + nr[2] * l->es[1];
    const unsigned deg = degree_of(o->scheme);
    double s[5];
    unsigned m;
    if (fabs(zbar) < AEF_DLM_LINE_ZMIN * l->e) {
        zbar = 0.0;
    }
    p->nonplanar = zbar != 0.0;
    p->t1 = nr[1] * l->ns[0] + nr[2] * l->ns[1];
    p->ns = aef_dlm_line_nodes(deg, s);
    aef_dlm_line_weights(deg, ybar / l->e, fabs(zbar) / l->e, p->w1,
                         p->nonplanar ? p->w2 : NULL);
    for (m = 0; m < p->ns; ++m) {
        const double eta = l->e * s[m], dy = ybar - eta;
        p->w1[m] /= l->e;
        p->w2[m] = p->nonplanar ? p->w2[m] / (l->e * l->e * l->e) : 0.0;
        p->t2[m] = zbar * (dy * c + zbar * p->t1);
        if (m >= first) {
            aef_dlm_kernel_geom(o->fit, o->mach, d[0] - eta * l->tl, sqrt(dy * dy + zbar * zbar),
                                p->nonplanar, &p->g[m]);
        }
    }
}

/*
 * The increment of one pair at omega/U = w (without the sign of an image),
 * with the phases ex[m] = e^{-i omega x0/U} at the samples. When shared is
 * not NULL it holds the terms at sample 0 (the inboard neighbour's last
 * sample, the same point); the last sample's terms are left in *last.
 */
static double complex increment(const pair_t *p, double w, const double complex *ex,
                                const aef_dlm_kernel_terms_t *shared,
                                aef_dlm_kernel_terms_t *last, double chord)
{
    double complex acc = 0.0;
    unsigned m;
    for (m = 0; m < p->ns; ++m) {
        aef_dlm_kernel_terms_t t;
        if (m == 0 && shared != NULL) {
            t = *shared;
        } else {
            aef_dlm_kernel_at(&p->g[m], w, ex[m], &t);
        }
        acc += (t.k1e - t.k10) * p->t1 * p->w1[m];
        if (p->nonplanar) {
            acc += (t.k2e - t.k20) * p->t2[m] * p->w2[m];
        }
        if (m + 1 == p->ns) {
            *last = t;
        }
    }
    return -chord / (8.0 * pi) * acc;
}

static int opts_ok(const aef_dlm_opts_t *o)
{
    return o->mach >= 0.0 && o->mach < 1.0 && o->b_ref > 0.0 && o->symmetry >= -1 &&
           o->symmetry <= 1 &&
           (o->scheme == AEF_DLM_PARABOLIC || o->scheme == AEF_DLM_QUARTIC ||
            o->scheme == AEF_DHM) &&
           (o->fit == AEF_DLM_LASCHKA || o->fit == AEF_DLM_DESMARAIS);
}

/* Frequencies per pass over the box pairs (the per-pair caches are this
 * long). */
#define KCHUNK 16u

/* Everything a pass shares between its rows. */
typedef struct pass {
    const aef_aero_mesh_t *mesh;
    const aef_dlm_opts_t *o;
    const line_t *lines;   /* nbox x nimg */
    unsigned nimg, ns, nkc;
    const double *w;       /* nkc: omega/U */
    const double complex *er, *es; /* nbox x nkc: e^{-i w x_ctrl}; nbox x ns x nkc:
                                      e^{+i w x_sample} */
    double complex *const *D;      /* nkc matrices */
} pass_t;

/* Row i of the pass's matrices; steady (nbox doubles) is scratch for the
 * vortex lattice's row. Along a chord row of a panel the line of one box
 * starts where its inboard neighbour's ends: with two or more samples the
 * kernel there is computed once for both. */
static void pass_row(const pass_t *ps, unsigned i, double *steady)
{
    const aef_aero_mesh_t *m = ps->mesh;
    const double *r = m->ctrl + 3 * (size_t)i, *nr = m->normal + 3 * (size_t)i;
    const int share = ps->ns > 1;
    aef_dlm_kernel_terms_t prev[KCHUNK];
    double complex ex[5];
    unsigned j, img, q, s;
    int oscillating = 0, jj;
    aef_vlm_aic_row(m, ps->o->mach, ps->o->symmetry, i, steady);
    for (j = 0; j < m->nbox; ++j) {
        const size_t ij = (size_t)i * m->nbox + j;
        for (q = 0; q < ps->nkc; ++q) {
            ps->D[q][ij] = 0.5 * m->chord[j] * steady[j];
        }
    }
    for (q = 0; q < ps->nkc; ++q) {
        oscillating |= ps->w[q] > 0.0;
    }
    for (j = 0; j < m->nbox && oscillating; ++j) {
        if (m->inboard[j] >= 0) { /* chains start at the inboard edge */
            continue;
        }
        for (img = 0; img < ps->nimg; ++img) {
            const double f = img ? (double)ps->o->symmetry : 1.0;
            int have = 0;
            for (jj = (int)j; jj >= 0; jj = m->outboard[jj]) {
                const line_t *l = &ps->lines[(size_t)jj * ps->nimg + img];
                const size_t ij = (size_t)i * m->nbox + (size_t)jj;
                pair_t p;
                pair_of(ps->o, r, nr, l, have ? 1u : 0u, &p);
                for (q = 0; q < ps->nkc; ++q) {
                    if (ps->w[q] > 0.0) {
                        for (s = 0; s < ps->ns; ++s) {
                            ex[s] = ps->er[(size_t)i * ps->nkc + q] *
                                    ps->es[((size_t)jj * ps->ns + s) * ps->nkc + q];
                        }
                        ps->D[q][ij] += f * increment(&p, ps->w[q], ex, have ? &prev[q] : NULL,
                                                      &prev[q], l->chord);
                    }
                }
                have = share;
            }
        }
    }
}

aef_status_t aef_dlm_matrices(const aef_aero_mesh_t *mesh, const aef_dlm_opts_t *o,
                              unsigned nk, const double *k, double complex *const *D)
{
    double w[KCHUNK], sv[5];
    double complex *er = NULL, *es = NULL;
    line_t *lines = NULL;
    unsigned q, q0, nimg, ns;
    long i;
    pass_t ps;
    aef_status_t st = AEF_ERR_NOMEM;
    if (mesh == NULL || o == NULL || (nk > 0 && (k == NULL || D == NULL))) {
        return AEF_ERR_NULL;
    }
    if (!opts_ok(o)) {
        return AEF_ERR_RANGE;
    }
    for (q = 0; q < nk; ++q) {
        if (D[q] == NULL) {
            return AEF_ERR_NULL;
        }
        if (!(k[q] >= 0.0) || !isfinite(k[q])) {
            return AEF_ERR_RANGE;
        }
    }
    nimg = o->symmetry != 0 ? 2u : 1u;
    ns = aef_dlm_line_nodes(degree_of(o->scheme), sv);
    lines = malloc((size_t)mesh->nbox * nimg * sizeof *lines);
    er = malloc((size_t)mesh->nbox * KCHUNK * sizeof *er);
    es = malloc((size_t)mesh->nbox * ns * KCHUNK * sizeof *es);
    if (lines == NULL || er == NULL || es == NULL) {
        goto out;
    }
    for (i = 0; i < (long)mesh->nbox; ++i) {
        unsigned img;
        for (img = 0; img < nimg; ++img) {
            line_of(mesh, (unsigned)i, (int)img, &lines[(size_t)i * nimg + img]);
        }
    }
    ps.mesh = mesh;
    ps.o = o;
    ps.lines = lines;
    ps.nimg = nimg;
    ps.ns = ns;
    ps.w = w;
    ps.er = er;
    ps.es = es;
    for (q0 = 0; q0 < nk; q0 += KCHUNK) {
        unsigned j, s;
        ps.nkc = nk - q0 < KCHUNK ? nk - q0 : KCHUNK;
        ps.D = D + q0;
        for (q = 0; q < ps.nkc; ++q) {
            w[q] = k[q0 + q] / o->b_ref;
        }
        /* the phase e^{-i w (x_ctrl - x_sample)} as a product of two */
        for (j = 0; j < mesh->nbox; ++j) {
            const line_t *l = &lines[(size_t)j * nimg];
            for (q = 0; q < ps.nkc; ++q) {
                const double xc = mesh->ctrl[3 * (size_t)j];
                er[(size_t)j * ps.nkc + q] = cos(w[q] * xc) - (double complex)I * sin(w[q] * xc);
                for (s = 0; s < ns; ++s) {
                    const double xs = l->m[0] + l->e * sv[s] * l->tl;
                    es[((size_t)j * ns + s) * ps.nkc + q] =
                        cos(w[q] * xs) + (double complex)I * sin(w[q] * xs);
                }
            }
        }
        st = AEF_OK;
#ifdef _OPENMP
#pragma omp parallel
#endif
        {
            /* every thread takes part in the loop, with or without its
             * scratch row (a thread without one does no rows and the call
             * fails) */
            double *steady = malloc(mesh->nbox * sizeof *steady);
            if (steady == NULL) {
#ifdef _OPENMP
#pragma omp atomic write
#endif
                st = AEF_ERR_NOMEM;
            }
#ifdef _OPENMP
#pragma omp for schedule(dynamic, 4)
#endif
            for (i = 0; i < (long)mesh->nbox; ++i) {
                if (steady != NULL) {
                    pass_row(&ps, (unsigned)i, steady);
                }
            }
            free(steady);
        }
        if (st != AEF_OK) {
            goto out;
        }
    }
    st = AEF_OK;
out:
    free(lines);
    free(er);
    free(es);
    return st;
}

aef_status_t aef_dlm_matrix(const aef_aero_mesh_t *mesh, const aef_dlm_opts_t *o, double k,
                            double complex *D)
{
    double complex *const d[1] = {D};
    return aef_dlm_matrices(mesh, o, 1, &k, d);
}

aef_status_t aef_dlm_lu_solve(unsigned n, double complex *D, unsigned nrhs, double complex *B)
{
    lapack_int *piv = malloc((n > 0 ? n : 1) * sizeof *piv), info;
    if (piv == NULL) {
        return AEF_ERR_NOMEM;
    }
    info = LAPACKE_zgetrf(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n,
                          (lapack_complex_double *)D, (lapack_int)n, piv);
    if (info == 0) {
        info = LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'T', (lapack_int)n, (lapack_int)nrhs,
                              (const lapack_complex_double *)D, (lapack_int)n, piv,
                              (lapack_complex_double *)B, (lapack_int)n);
    }
    free(piv);
    return info == 0 ? AEF_OK : AEF_ERR_SINGULAR;
}

aef_status_t aef_dlm_solve(const aef_aero_mesh_t *m, const aef_dlm_opts_t *o, double k,
                           const double complex *w, double complex *dcp)
{
    double complex *D;
    aef_status_t st;
    if (m == NULL || o == NULL || w == NULL || dcp == NULL) {
        return AEF_ERR_NULL;
    }
    D = malloc((size_t)m->nbox * m->nbox * sizeof *D);
    if (D == NULL) {
        return AEF_ERR_NOMEM;
    }
    st = aef_dlm_matrix(m, o, k, D);
    if (st == AEF_OK) {
        memcpy(dcp, w, m->nbox * sizeof *dcp);
        st = aef_dlm_lu_solve(m->nbox, D, 1, dcp);
    }
    free(D);
    return st;
}
