/* aefin offline: mode shapes at the boxes by panel splines (aefin/aero/box_modes.h). */
#include "aefin/aero/box_modes.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/aero/spline.h"

/* Panel frame: origin p1, spanwise unit es (yz), normal ns (yz). */
typedef struct frame {
    double o[3], es[2], ns[2], span;
} frame_t;

static void frame_of(const aef_aero_panel_t *p, frame_t *f)
{
    const double dy = p->p4[1] - p->p1[1], dz = p->p4[2] - p->p1[2];
    const double len = sqrt(dy * dy + dz * dz);
    memcpy(f->o, p->p1, sizeof f->o);
    f->es[0] = dy / len;
    f->es[1] = dz / len;
    f->ns[0] = -dz / len; /* x-hat cross e_s, as the mesh's normals */
    f->ns[1] = dy / len;
    f->span = len;
}

/* Local (x, s, n) of a point. */
static void local(const frame_t *f, const double *x, double *l)
{
    const double dy = x[1] - f->o[1], dz = x[2] - f->o[2];
    l[0] = x[0];
    l[1] = dy * f->es[0] + dz * f->es[1];
    l[2] = dy * f->ns[0] + dz * f->ns[1];
}

/* Is local point l inside panel p (frame f) within tol? */
static int inside(const aef_aero_panel_t *p, const frame_t *f, const double *l, double tol)
{
    double t, xle, c;
    if (fabs(l[2]) > tol || l[1] < -tol || l[1] > f->span + tol) {
        return 0;
    }
    t = fmin(fmax(l[1] / f->span, 0.0), 1.0);
    xle = p->p1[0] + t * (p->p4[0] - p->p1[0]);
    c = p->c1 + t * (p->c4 - p->c1);
    return l[0] >= xle - tol && l[0] <= xle + c + tol;
}

/* The structural points of nodes xyz inside panel p (frame f) within tol,
 * in its local (x, s), into pts (2 per point), with the displacements w
 * (nm x nnode) summed per point into wv (nm x nnode) and their counts into
 * cnt (points closer than 1e-9 of the panel's size are one). Returns how
 * many points. */
static unsigned panel_points(const aef_aero_panel_t *p, const frame_t *f, unsigned nnode,
                             const double *xyz, unsigned nm, const double *w, double tol,
                             double *pts, double *wv, double *cnt)
{
    const double size = fmax(fmax(p->c1, p->c4), 1.0);
    unsigned i, j, np = 0, mo;
    for (i = 0; i < nnode; ++i) {
        double l[3];
        local(f, xyz + 3 * (size_t)i, l);
        if (!inside(p, f, l, tol)) {
            continue;
        }
        for (j = 0; j < np; ++j) { /* coincident with one taken? */
            if (fabs(pts[2 * j] - l[0]) + fabs(pts[2 * j + 1] - l[1]) < 1e-9 * size) {
                break;
            }
        }
        if (j == np) {
            pts[2 * np] = l[0];
            pts[2 * np + 1] = l[1];
            cnt[np] = 0.0;
            for (mo = 0; mo < nm; ++mo) {
                wv[(size_t)mo * nnode + np] = 0.0;
            }
            ++np;
        }
        cnt[j] += 1.0;
        for (mo = 0; mo < nm; ++mo) {
            wv[(size_t)mo * nnode + j] += w[(size_t)mo * nnode + i];
        }
    }
    return np;
}

aef_status_t aef_point_modes_ips(const aef_aero_panel_t *panels, unsigned npanel,
                                 unsigned nnode, const double *xyz, unsigned nm,
                                 const double *w, double tol, unsigned npt, const double *pt,
                                 double *out)
{
    double *pts = NULL, *wv = NULL, *cnt = NULL, *G = NULL, *Gx = NULL;
    aef_status_t st = AEF_OK;
    unsigned k;
    if (panels == NULL || xyz == NULL || w == NULL || (npt > 0 && (pt == NULL || out == NULL))) {
        return AEF_ERR_NULL;
    }
    pts = malloc(2 * (size_t)nnode * sizeof *pts);
    wv = malloc((size_t)nm * nnode * sizeof *wv);
    cnt = malloc(nnode * sizeof *cnt);
    G = malloc((nnode + 1) * sizeof *G);
    Gx = malloc((nnode + 1) * sizeof *Gx); /* the slopes, unused here */
    if (pts == NULL || wv == NULL || cnt == NULL || G == NULL || Gx == NULL) {
        st = AEF_ERR_NOMEM;
    }
    for (k = 0; k < npt && st == AEF_OK; ++k) {
        unsigned pi, np, j, mo;
        frame_t f;
        double l[3];
        for (pi = 0; pi < npanel; ++pi) {
            frame_of(&panels[pi], &f);
            local(&f, pt + 3 * (size_t)k, l);
            if (inside(&panels[pi], &f, l, tol)) {
                break;
            }
        }
        if (pi == npanel) {
            st = AEF_ERR_RANGE; /* on no panel */
            break;
        }
        np = panel_points(&panels[pi], &f, nnode, xyz, nm, w, tol, pts, wv, cnt);
        if (np < 3) {
            st = AEF_ERR_RANGE;
            break;
        }
        st = aef_ips_build(np, pts, 1, l, G, Gx);
        for (mo = 0; mo < nm && st == AEF_OK; ++mo) {
            double v = 0.0;
            for (j = 0; j < np; ++j) {
                v += G[j] * wv[(size_t)mo * nnode + j] / cnt[j];
            }
            out[(size_t)mo * npt + k] = v;
        }
    }
    free(pts);
    free(wv);
    free(cnt);
    free(G);
    free(Gx);
    return st;
}

aef_status_t aef_box_modes_ips(const aef_aero_panel_t *panels, unsigned npanel,
                               const aef_aero_mesh_t *mesh, unsigned nnode, const double *xyz,
                               unsigned nm, const double *w, double tol, double *hd, double *hc,
                               double *dhc)
{
    unsigned pi, first = 0;
    double *pts = NULL, *wv = NULL, *cnt = NULL, *tgt = NULL, *G = NULL, *Gx = NULL;
    aef_status_t st = AEF_OK;
    if (panels == NULL || mesh == NULL || xyz == NULL || w == NULL || hd == NULL ||
        hc == NULL || dhc == NULL) {
        return AEF_ERR_NULL;
    }
    pts = malloc(2 * (size_t)nnode * sizeof *pts);
    wv = malloc((size_t)nm * nnode * sizeof *wv);
    cnt = malloc(nnode * sizeof *cnt);
    if (pts == NULL || wv == NULL || cnt == NULL) {
        st = AEF_ERR_NOMEM;
    }
    for (pi = 0; pi < npanel && st == AEF_OK; ++pi) {
        const aef_aero_panel_t *p = &panels[pi];
        const unsigned nb = p->nchord * p->nspan;
        frame_t f;
        unsigned j, np, mo, b;
        frame_of(p, &f);
        np = panel_points(p, &f, nnode, xyz, nm, w, tol, pts, wv, cnt);
        if (np < 3) {
            st = AEF_ERR_RANGE;
            break;
        }
        tgt = malloc(2 * 2 * (size_t)nb * sizeof *tgt);
        G = malloc(2 * (size_t)nb * np * sizeof *G);
        Gx = malloc(2 * (size_t)nb * np * sizeof *Gx);
        if (tgt == NULL || G == NULL || Gx == NULL) {
            st = AEF_ERR_NOMEM;
            break;
        }
        for (b = 0; b < nb; ++b) { /* doublet points, then control points */
            const unsigned gb = first + b;
            double dp[3], l[3];
            unsigned d;
            for (d = 0; d < 3; ++d) {
                dp[d] = 0.5 * (mesh->qa[3 * (size_t)gb + d] + mesh->qb[3 * (size_t)gb + d]);
            }
            local(&f, dp, l);
            tgt[2 * b] = l[0];
            tgt[2 * b + 1] = l[1];
            local(&f, mesh->ctrl + 3 * (size_t)gb, l);
            tgt[2 * (nb + b)] = l[0];
            tgt[2 * (nb + b) + 1] = l[1];
        }
        st = aef_ips_build(np, pts, 2 * nb, tgt, G, Gx);
        for (mo = 0; mo < nm && st == AEF_OK; ++mo) {
            for (b = 0; b < 2 * nb; ++b) {
                double v = 0.0, vx = 0.0;
                for (j = 0; j < np; ++j) {
                    const double wj = wv[(size_t)mo * nnode + j] / cnt[j];
                    v += G[(size_t)b * np + j] * wj;
                    vx += Gx[(size_t)b * np + j] * wj;
                }
                if (b < nb) {
                    hd[(size_t)mo * mesh->nbox + first + b] = v;
                } else {
                    hc[(size_t)mo * mesh->nbox + first + b - nb] = v;
                    dhc[(size_t)mo * mesh->nbox + first + b - nb] = vx;
                }
            }
        }
        free(tgt);
        free(G);
        free(Gx);
        tgt = G = Gx = NULL;
        first += nb;
    }
    free(pts);
    free(wv);
    free(cnt);
    free(tgt);
    free(G);
    free(Gx);
    return st;
}
