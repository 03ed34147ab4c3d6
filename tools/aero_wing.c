/* `aefin aero` on a beam-model wing (aero_wing.h). */
#include "aero_wing.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/io/afile.h"
#include "aefin/aero/gaf.h"
#include "aefin/io/gaf_file.h"
#include "aefin/io/modes_file.h"
#include "aefin/aero/spline.h"
#include "aefin/aero/strip.h"
#include "cli.h"

aef_status_t aef_aero_write_gaf(const char *dir, const char *stem, unsigned nk,
                                const double *k, unsigned nm, double mach, double b_ref,
                                const double complex *Q)
{
    aef_status_t st = aef_mkdirs(dir);
    if (st == AEF_OK) {
        aef_gaf_file_t g;
        char name[2][64], *bin, *csv;
        snprintf(name[0], sizeof name[0], "%s.bin", stem);
        snprintf(name[1], sizeof name[1], "%s.csv", stem);
        bin = aef_cli_join(dir, name[0]);
        csv = aef_cli_join(dir, name[1]);
        g.nk = nk;
        g.nm = nm;
        g.mach = mach;
        g.b_ref = b_ref;
        g.k = (double *)(size_t)k; /* read only for writing (aefin/io/gaf_file.h) */
        g.Q = (double complex *)(size_t)Q;
        st = bin != NULL && csv != NULL ? aef_gaf_write(bin, csv, &g) : AEF_ERR_NOMEM;
        free(bin);
        free(csv);
    }
    return st;
}

/* The axis nodes, rising in y: count, and their indices into idx. */
static unsigned axis_nodes(const aef_modes_file_t *mf, const aef_case_wing_t *w, unsigned *idx)
{
    const double tol = 1e-6 * (w->y_tip - w->y_root + w->chord);
    unsigned i, j, n = 0;
    for (i = 0; i < mf->nnode; ++i) {
        const double *p = mf->xyz + 3 * (size_t)i;
        if (fabs(p[0] - w->x_axis) <= tol && fabs(p[2]) <= tol && p[1] >= w->y_root - tol &&
            p[1] <= w->y_tip + tol) {
            idx[n++] = i;
        }
    }
    for (i = 1; i < n; ++i) { /* insertion sort by y */
        const unsigned t = idx[i];
        for (j = i; j > 0 && mf->xyz[3 * (size_t)idx[j - 1] + 1] > mf->xyz[3 * (size_t)t + 1]; --j) {
            idx[j] = idx[j - 1];
        }
        idx[j] = t;
    }
    return n;
}

/* Strip theory at the beam's Gauss points. */
static aef_status_t strip_gaf(const aef_case_wing_t *w, unsigned nn, const double *y,
                              unsigned nm, const double *z, const double *dz, const double *tw,
                              double complex *Q)
{
    const unsigned ns = 2 * (nn - 1);
    double *buf = malloc((size_t)ns * (5 + 2 * nm) * sizeof *buf);
    aef_status_t st = AEF_ERR_NOMEM;
    if (buf != NULL) {
        double *ys = buf, *wd = ys + ns, *b = wd + ns, *a = b + ns, *h = a + ns, *al = h + (size_t)nm * ns;
        unsigned t;
        st = aef_strip_beam_stations(nn, y, nm, z, dz, tw, ys, wd, h, al);
        for (t = 0; t < ns && st == AEF_OK; ++t) {
            const double f = (ys[t] - w->y_root) / (w->y_tip - w->y_root);
            b[t] = 0.5 * (w->chord + (w->tip_chord - w->chord) * f);
            a[t] = 2.0 * w->elastic_axis - 1.0;
        }
        if (st == AEF_OK) {
            const aef_strips_t s = {ns, wd, b, a};
            st = aef_strip_gaf(&s, nm, h, al, w->dlm.b_ref, w->nk, w->k, Q);
        }
        free(buf);
    }
    return st;
}

/* A doublet lattice over the planform, the beam spline to its boxes. */
static aef_status_t dlm_gaf(const aef_case_wing_t *w, unsigned nn, const double *y, unsigned nm,
                            const double *z, const double *tw, double complex *Q)
{
    const aef_aero_panel_t pan = {{w->x_axis - w->elastic_axis * w->chord, w->y_root, 0.0},
                                  w->chord,
                                  {w->x_axis - w->elastic_axis * w->tip_chord, w->y_tip, 0.0},
                                  w->tip_chord,
                                  w->nchord,
                                  w->nspan,
                                  NULL,
                                  NULL};
    const double a[2] = {w->x_axis, 0.0}, t[2] = {0.0, 1.0};
    aef_aero_mesh_t mesh;
    double *buf;
    unsigned nb, i, m;
    aef_status_t st = aef_aero_mesh_build(&pan, 1, &mesh);
    if (st != AEF_OK) {
        return st;
    }
    nb = mesh.nbox;
    buf = malloc((size_t)nb * (5 + 3 * nm) * sizeof *buf);
    if (buf == NULL) {
        aef_aero_mesh_free(&mesh);
        return AEF_ERR_NOMEM;
    }
    {
        double *pd = buf, *pc = pd + 2 * (size_t)nb, *tmp = pc + 2 * (size_t)nb;
        double *hd = tmp + nb, *hc = hd + (size_t)nm * nb, *dhc = hc + (size_t)nm * nb;
        for (i = 0; i < nb; ++i) {
            pd[2 * i] = 0.5 * (mesh.qa[3 * i] + mesh.qb[3 * i]);
            pd[2 * i + 1] = 0.5 * (mesh.qa[3 * i + 1] + mesh.qb[3 * i + 1]);
            pc[2 * i] = mesh.ctrl[3 * i];
            pc[2 * i + 1] = mesh.ctrl[3 * i + 1];
        }
        for (m = 0; m < nm && st == AEF_OK; ++m) {
            st = aef_beam_spline(a, t, nn, y, z + (size_t)m * nn, tw + (size_t)m * nn, nb, pd,
                                 hd + (size_t)m * nb, tmp);
            if (st == AEF_OK) {
                st = aef_beam_spline(a, t, nn, y, z + (size_t)m * nn, tw + (size_t)m * nn, nb, pc,
                                     hc + (size_t)m * nb, dhc + (size_t)m * nb);
            }
        }
        if (st == AEF_OK) {
            st = aef_gaf_compute(&mesh, &w->dlm, w->nk, w->k, nm, hd, hc, dhc, 0, NULL, NULL, Q);
        }
    }
    free(buf);
    aef_aero_mesh_free(&mesh);
    return st;
}

int aef_aero_wing(const char *cmd, const aef_case_wing_t *w, const char *modes_path,
                  const char *dir)
{
    aef_modes_file_t mf;
    unsigned *idx = NULL, nn, nm, i, m;
    double *y = NULL, *z = NULL, *dz = NULL, *tw = NULL;
    double complex *Q = NULL;
    char why[160] = "";
    aef_status_t st = aef_modes_read(modes_path, &mf, why, sizeof why);
    int rc = 1;
    if (st != AEF_OK) {
        aef_cli_file_error(cmd, modes_path, st, why, "modes");
        return 1;
    }
    nm = mf.nm;
    idx = malloc(mf.nnode * sizeof *idx);
    if (idx == NULL) {
        aef_cli_error(cmd, "%s", aef_status_str(AEF_ERR_NOMEM));
        goto out;
    }
    nn = axis_nodes(&mf, w, idx);
    if (nn < 2) {
        aef_cli_error(cmd, "%s: %u nodes on the elastic axis (x = %g m, z = 0, y %g..%g m): want "
                           "a beam there",
                      modes_path, nn, w->x_axis, w->y_root, w->y_tip);
        goto out;
    }
    y = malloc(nn * sizeof *y);
    z = malloc((size_t)nm * nn * sizeof *z);
    dz = malloc((size_t)nm * nn * sizeof *dz);
    tw = malloc((size_t)nm * nn * sizeof *tw);
    Q = malloc((size_t)w->nk * nm * nm * sizeof *Q);
    if (y == NULL || z == NULL || dz == NULL || tw == NULL || Q == NULL) {
        aef_cli_error(cmd, "%s", aef_status_str(AEF_ERR_NOMEM));
        goto out;
    }
    for (i = 0; i < nn; ++i) {
        y[i] = mf.xyz[3 * (size_t)idx[i] + 1];
        for (m = 0; m < nm; ++m) {
            const double *phi = mf.shape + (size_t)m * 6 * mf.nnode + 6 * (size_t)idx[i];
            z[(size_t)m * nn + i] = phi[2];
            dz[(size_t)m * nn + i] = phi[3];  /* theta_x = dz/dy */
            tw[(size_t)m * nn + i] = phi[4];  /* theta_y: nose up, x downstream */
        }
    }
    aef_cli_progress(cmd, "beam wing: %u axis nodes, %u modes, %u reduced frequencies, %s, b_ref %g m",
                     nn, nm, w->nk, w->strip ? "strip theory (Theodorsen)" : "doublet lattice",
                     w->dlm.b_ref);
    st = w->strip ? strip_gaf(w, nn, y, nm, z, dz, tw, Q) : dlm_gaf(w, nn, y, nm, z, tw, Q);
    if (st != AEF_OK) {
        aef_cli_error(cmd, "GAFs: %s", aef_status_str(st));
        goto out;
    }
    st = aef_aero_write_gaf(dir, "gaf", w->nk, w->k, nm, w->dlm.mach, w->dlm.b_ref, Q);
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s: %s", dir, aef_status_str(st));
        goto out;
    }
    aef_cli_progress(cmd, "wrote %s/gaf.bin, gaf.csv", dir);
    rc = 0;
out:
    free(idx);
    free(y);
    free(z);
    free(dz);
    free(tw);
    free(Q);
    aef_modes_file_free(&mf);
    return rc;
}
