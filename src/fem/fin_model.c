/* aefin offline: FE model of a folding fin on a pitch shaft (fin_model.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/fem/fin_model.h"

void aef_fin_params_default(aef_fin_params_t *p)
{
    /* The bundled fin (data/fin/README.md): a design of ours whose lowest
     * modes fall near the reference paper's (48.1, 159.0, 304.6, 392.7 Hz
     * and the pitch mode's rise with K_theta of its Table 2). */
    const double pi = 3.14159265358979323846, r = 0.0073;
    memset(p, 0, sizeof *p);
    p->root_le_x = 0.0;
    p->root_chord = 0.20;
    p->fold_le_x = 0.042;
    p->fold_chord = 0.16;
    p->tip_le_x = 0.10;
    p->tip_chord = 0.054;
    p->y_fold = 0.078;
    p->span = 0.223;
    p->t_lower = 0.0054;
    p->t_upper = 0.0020;
    p->lower = aef_fem_isotropic(200e9, 0.29, 7850.0); /* steel */
    p->upper = aef_fem_isotropic(71e9, 0.33, 2810.0);  /* aluminium 7075 */
    p->n_front = 4;
    p->n_rear = 6;
    p->n_lower = 4;
    p->n_upper = 8;
    p->k_hinge = 56.0;
    p->x_pitch = 0.09;
    p->shaft_length = 0.05;
    p->n_shaft = 4;
    p->shaft.E = 200e9;
    p->shaft.G = 77e9;
    p->shaft.rho = 7850.0;
    p->shaft.A = pi * r * r;
    p->shaft.Iy = p->shaft.Iz = pi * r * r * r * r / 4.0;
    p->shaft.J = 2.0 * p->shaft.Iy;
    p->k_theta = 4.9e3;
    p->fm_inertia = 0.0;
    p->ballast_mass = 0.0;
}

/* Leading edge and chord of the lower (y <= y_fold) or upper fin at y. */
static void station(const aef_fin_params_t *p, double y, double *le, double *c)
{
    if (y <= p->y_fold) {
        double t = y / p->y_fold;
        *le = p->root_le_x + t * (p->fold_le_x - p->root_le_x);
        *c = p->root_chord + t * (p->fold_chord - p->root_chord);
    } else {
        double t = (y - p->y_fold) / (p->span - p->y_fold);
        *le = p->fold_le_x + t * (p->tip_le_x - p->fold_le_x);
        *c = p->fold_chord + t * (p->tip_chord - p->fold_chord);
    }
}

/* x of chordwise grid line i (0..n_front+n_rear) at a lower-fin station:
 * uniform ahead of and behind the pitch axis, so line n_front is x_pitch. */
static double lower_x(const aef_fin_params_t *p, double le, double c, unsigned i)
{
    if (i <= p->n_front) {
        return le + (p->x_pitch - le) * i / p->n_front;
    }
    return p->x_pitch + (le + c - p->x_pitch) * (i - p->n_front) / p->n_rear;
}

int aef_fin_on_planform(const aef_fin_params_t *p, double x, double y)
{
    double le, c;
    if (!(y >= 0.0 && y <= p->span)) {
        return 0;
    }
    station(p, y, &le, &c);
    return x >= le && x <= le + c;
}

/* Put the ballast on the node of nodes [n0, n1) nearest to it (the plate
 * it sits on: the upper fin's above the fold line, which moves with the
 * hinge), offset to its place through the node's bending rotations. It
 * moves out of the plane only: its in-plane inertia on one node would add
 * a local in-plane mode whose frequency depends on the mesh, and in-plane
 * motion carries no aerodynamic force. */
static aef_status_t add_ballast(const aef_fin_params_t *p, aef_fem_t *f, unsigned n0,
                                unsigned n1)
{
    unsigned i, best = n0;
    double dbest = HUGE_VAL, r[3];
    for (i = n0; i < n1; ++i) {
        const double dx = p->ballast_x - f->xyz[3 * i], dy = p->ballast_y - f->xyz[3 * i + 1];
        if (dx * dx + dy * dy < dbest) {
            dbest = dx * dx + dy * dy;
            best = i;
        }
    }
    r[0] = p->ballast_x - f->xyz[3 * best];
    r[1] = p->ballast_y - f->xyz[3 * best + 1];
    r[2] = 0.0;
    /* w, theta_x, theta_y */
    return aef_fem_add_mass_offset(f, best, p->ballast_mass, r, 28u);
}

double aef_fin_nodes(const aef_fin_params_t *p)
{
    /* the lower fin's rows, the upper fin's (its fold row apart), the shaft */
    const double nx = p->n_front + p->n_rear + 1.0;
    return nx * (p->n_lower + 1.0) + nx * (p->n_upper + 1.0) + p->n_shaft;
}

aef_status_t aef_fin_build(const aef_fin_params_t *p, aef_fem_t *f,
                           aef_fin_info_t *info)
{
    const unsigned nc = p->n_front + p->n_rear, nx = nc + 1;
    const unsigned n_low = nx * (p->n_lower + 1);  /* lower fin nodes */
    const unsigned n_up = nx * (p->n_upper + 1);   /* upper fin, fold row apart */
    unsigned nplate, nnode, i, j, base_up, shaft0;
    double frac[64];
    aef_status_t st;
    if (p == NULL || f == NULL || info == NULL) {
        return AEF_ERR_NULL;
    }
    if (!(p->root_chord > 0.0) || !(p->fold_chord > 0.0) || !(p->tip_chord > 0.0) ||
        !(p->y_fold > 0.0) || !(p->span > p->y_fold) || p->n_front < 1 ||
        p->n_rear < 1 || nc > 63 || p->n_lower < 1 || p->n_upper < 1 ||
        p->n_shaft < 1 || !(p->shaft_length > 0.0) || !(p->k_hinge > 0.0) ||
        !(p->k_theta >= 0.0) || !(p->fm_inertia >= 0.0) ||
        !(p->x_pitch > p->root_le_x && p->x_pitch < p->root_le_x + p->root_chord) ||
        !(p->x_pitch > p->fold_le_x && p->x_pitch < p->fold_le_x + p->fold_chord) ||
        !(p->ballast_mass >= 0.0) ||
        (p->ballast_mass > 0.0 && !aef_fin_on_planform(p, p->ballast_x, p->ballast_y))) {
        return AEF_ERR_RANGE;
    }
    nplate = n_low + n_up;
    nnode = nplate + p->n_shaft; /* shaft nodes below the root */
    st = aef_fem_create(f, nnode);
    if (st != AEF_OK) {
        return st;
    }
    /* lower fin: rows j = 0..n_lower, node j * nx + i */
    for (j = 0; j <= p->n_lower; ++j) {
        double y = p->y_fold * j / p->n_lower, le, c;
        station(p, y, &le, &c);
        for (i = 0; i < nx; ++i) {
            aef_fem_node(f, j * nx + i, lower_x(p, le, c, i), y, 0.0);
        }
    }
    /* upper fin: the chord fractions of the fold row, carried to the tip;
     * its row 0 duplicates the lower fold row (the hinge joins them) */
    for (i = 0; i < nx; ++i) {
        frac[i] = (f->xyz[3 * (p->n_lower * nx + i)] - p->fold_le_x) / p->fold_chord;
    }
    base_up = n_low;
    for (j = 0; j <= p->n_upper; ++j) {
        double y = p->y_fold + (p->span - p->y_fold) * j / p->n_upper, le, c;
        if (j == 0) {
            le = p->fold_le_x;
            c = p->fold_chord;
        } else {
            station(p, y, &le, &c);
        }
        for (i = 0; i < nx; ++i) {
            aef_fem_node(f, base_up + j * nx + i, le + frac[i] * c, y, 0.0);
        }
    }
    /* shaft below the root: node k at y = -L (n_shaft - k)/n_shaft ... the
     * last one joins the lower fin's root node on the pitch axis */
    shaft0 = nplate;
    for (i = 0; i < p->n_shaft; ++i) {
        aef_fem_node(f, shaft0 + i, p->x_pitch,
                     -p->shaft_length * (double)(p->n_shaft - i) / p->n_shaft, 0.0);
    }
    /* shells */
    for (j = 0; j < p->n_lower && st == AEF_OK; ++j) {
        for (i = 0; i < nc && st == AEF_OK; ++i) {
            const unsigned q[4] = {j * nx + i, j * nx + i + 1, (j + 1) * nx + i + 1,
                                   (j + 1) * nx + i};
            st = aef_fem_add_quad4(f, q, p->t_lower, &p->lower);
        }
    }
    for (j = 0; j < p->n_upper && st == AEF_OK; ++j) {
        for (i = 0; i < nc && st == AEF_OK; ++i) {
            const unsigned b = base_up;
            const unsigned q[4] = {b + j * nx + i, b + j * nx + i + 1,
                                   b + (j + 1) * nx + i + 1, b + (j + 1) * nx + i};
            st = aef_fem_add_quad4(f, q, p->t_upper, &p->upper);
        }
    }
    /* shaft: below the root, then as a spar along the pitch axis */
    {
        const double up[3] = {0.0, 0.0, 1.0};
        unsigned prev = shaft0;
        for (i = 1; i < p->n_shaft && st == AEF_OK; ++i) {
            st = aef_fem_add_beam2(f, prev, shaft0 + i, up, &p->shaft);
            prev = shaft0 + i;
        }
        for (j = 0; j <= p->n_lower && st == AEF_OK; ++j) {
            const unsigned node = j * nx + p->n_front;
            st = aef_fem_add_beam2(f, prev, node, up, &p->shaft);
            prev = node;
        }
    }
    if (st != AEF_OK) {
        aef_fem_free(f);
        return st;
    }
    /* hinge along the fold line (axis x): tie u, v, w, theta_y, theta_z of
     * the upper row to the lower; spring on theta_x */
    for (i = 0; i < nx; ++i) {
        const unsigned lo = p->n_lower * nx + i, hi = base_up + i;
        unsigned d;
        for (d = 0; d < 6; ++d) {
            if (d != 3) {
                aef_fem_tie(f, 6 * hi + d, 6 * lo + d);
            }
        }
        aef_fem_add_spring(f, 6 * hi + 3, 6 * (long)lo + 3, p->k_hinge / nx);
    }
    /* bearing at the root: the shaft turns in it about y, nothing else */
    aef_fem_fix(f, p->n_front, 47u); /* u, v, w, theta_x, theta_z */
    /* actuator end: only the pitch rotation (theta_y) free, on k_theta */
    aef_fem_fix(f, shaft0, 63u & ~(1u << 4));
    info->root_pitch_dof = 6 * shaft0 + 4;
    if (p->k_theta > 0.0) {
        aef_fem_add_spring(f, info->root_pitch_dof, -1, p->k_theta);
    }
    if (p->fm_inertia > 0.0) {
        f->M[(size_t)info->root_pitch_dof * f->ndof + info->root_pitch_dof] +=
            p->fm_inertia;
    }
    if (p->ballast_mass > 0.0) {
        st = p->ballast_y > p->y_fold ? add_ballast(p, f, base_up, nplate)
                                      : add_ballast(p, f, 0, n_low);
        if (st != AEF_OK) {
            aef_fem_free(f);
            return st;
        }
    }
    info->n_plate_nodes = nplate;
    info->n_quads = nc * (p->n_lower + p->n_upper);
    return AEF_OK;
}
