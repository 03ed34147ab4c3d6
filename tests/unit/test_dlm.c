/*
 * Tests of the doublet-lattice method (src/aero/dlm.c): continuity with the
 * steady vortex lattice as k -> 0, and the two-dimensional limit against
 * Theodorsen's exact result, C(k) computed here from Bessel functions.
 */
#include "aef_test.h"

#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/aero/dlm.h"
#include "aefin/aero/strip.h"
#include "aefin/aero/dlm_kernel.h"

static const double pi = 3.14159265358979323846;
#define CI ((double complex)I)


static void test_continuity_k_to_zero(void **state)
{
    /* pitch of a tapered wing: the oscillatory solution at k = 1e-7 equals
     * the steady one to 1e-6 */
    aef_aero_panel_t p = {{0.0, 0.0, 0.0}, 1.0, {0.3, 1.5, 0.0}, 0.5, 6, 10, NULL, NULL};
    aef_aero_mesh_t m;
    aef_dlm_opts_t o;
    double complex *w, *c0, *c1;
    double worst = 0.0, big = 0.0;
    unsigned i;
    (void)state;
    assert_int_equal(aef_aero_mesh_build(&p, 1, &m), AEF_OK);
    w = malloc(m.nbox * sizeof *w);
    c0 = malloc(m.nbox * sizeof *c0);
    c1 = malloc(m.nbox * sizeof *c1);
    for (i = 0; i < m.nbox; ++i) {
        w[i] = -1.0;
    }
    aef_dlm_opts_default(&o, AEF_DLM_PARABOLIC);
    o.mach = 0.5;
    o.b_ref = 0.5;
    o.symmetry = 1;
    assert_int_equal(aef_dlm_solve(&m, &o, 0.0, w, c0), AEF_OK);
    assert_int_equal(aef_dlm_solve(&m, &o, 1e-7, w, c1), AEF_OK);
    for (i = 0; i < m.nbox; ++i) {
        worst = fmax(worst, cabs(c1[i] - c0[i]));
        big = fmax(big, cabs(c0[i]));
    }
    print_message("k = 1e-7 vs 0: max |dCp difference| %.2e of %.2e\n", worst, big);
    assert_true(worst <= 1e-6 * big);
    free(w);
    free(c0);
    free(c1);
    aef_aero_mesh_free(&m);
}

/* Section lift at the strip next to the symmetry plane of a half
 * rectangular wing (chord 1, b = 0.5, 12 chordwise boxes, boxes 0.25 wide:
 * with 8 the pitch lift at k = 1 is 2.2 % low, with 12 1.25 %)
 * in plunge (h/b = 1, down) and pitch (1 rad nose up about midchord). */
static void section_lift(double ar, double k, double complex *cl_plunge,
                         double complex *cl_pitch)
{
    const double b = 0.5;
    const unsigned nc = 12, ns = (unsigned)(2.0 * ar);
    aef_aero_panel_t p = {{-0.5, 0.0, 0.0}, 1.0, {-0.5, 0.5 * ar, 0.0}, 1.0, 12, 0, NULL, NULL};
    aef_aero_mesh_t m;
    aef_dlm_opts_t o;
    double complex *D, *rhs;
    lapack_int *piv;
    unsigned i, n;
    p.nspan = ns;
    assert_int_equal(aef_aero_mesh_build(&p, 1, &m), AEF_OK);
    n = m.nbox;
    D = malloc((size_t)n * n * sizeof *D);
    rhs = malloc(2 * (size_t)n * sizeof *rhs);
    piv = malloc(n * sizeof *piv);
    assert_non_null(D);
    assert_non_null(rhs);
    assert_non_null(piv);
    aef_dlm_opts_default(&o, AEF_DLM_PARABOLIC);
    o.b_ref = b;
    o.symmetry = 1;
    assert_int_equal(aef_dlm_matrix(&m, &o, k, D), AEF_OK);
    for (i = 0; i < n; ++i) {
        const double x = m.ctrl[3 * i];
        rhs[2 * i] = CI * (k / b) * (-b);              /* plunge: z = -b */
        rhs[2 * i + 1] = -1.0 + CI * (k / b) * (-x);    /* pitch: z = -x */
    }
    assert_int_equal(LAPACKE_zgesv(LAPACK_ROW_MAJOR, (lapack_int)n, 2,
                                   (lapack_complex_double *)D, (lapack_int)n, piv,
                                   (lapack_complex_double *)rhs, 2),
                     0);
    *cl_plunge = *cl_pitch = 0.0;
    for (i = 0; i < nc; ++i) { /* the strip at the symmetry plane */
        *cl_plunge += rhs[2 * i] * m.chord[i];
        *cl_pitch += rhs[2 * i + 1] * m.chord[i];
    }
    free(D);
    free(rhs);
    free(piv);
    aef_aero_mesh_free(&m);
}

static double phase_deg(double complex z)
{
    return carg(z) * 180.0 / pi;
}

static void test_two_dimensional_limit(void **state)
{
    static const double ks[3] = {0.1, 0.5, 1.0};
    unsigned t;
    (void)state;
    for (t = 0; t < 3; ++t) {
        const double k = ks[t];
        const double complex C = aef_theodorsen(k);
        /* Theodorsen, per h/b (down) and per rad about midchord, lift
         * coefficient on the chord: */
        const double complex th_plunge = -pi * k * k + 2.0 * pi * CI * k * C;
        const double complex th_pitch = pi * CI * k + 2.0 * pi * C * (1.0 + 0.5 * CI * k);
        double complex pl[3], pt[3], ep, et;
        static const double ars[3] = {20.0, 40.0, 80.0};
        unsigned a;
        for (a = 0; a < 3; ++a) {
            section_lift(ars[a], k, &pl[a], &pt[a]);
        }
        /* linear extrapolation in 1/AR from 40 and 80 */
        ep = 2.0 * pl[2] - pl[1];
        et = 2.0 * pt[2] - pt[1];
        print_message("k %.1f plunge: AR 20/40/80 |cl| %.4f %.4f %.4f -> %.4f at %.2f deg; "
                      "Theodorsen %.4f at %.2f deg\n",
                      k, cabs(pl[0]), cabs(pl[1]), cabs(pl[2]), cabs(ep), phase_deg(ep),
                      cabs(th_plunge), phase_deg(th_plunge));
        print_message("k %.1f pitch:  AR 20/40/80 |cl| %.4f %.4f %.4f -> %.4f at %.2f deg; "
                      "Theodorsen %.4f at %.2f deg\n",
                      k, cabs(pt[0]), cabs(pt[1]), cabs(pt[2]), cabs(et), phase_deg(et),
                      cabs(th_pitch), phase_deg(th_pitch));
        /* issue: 1.5 % in magnitude, 1 degree in phase */
        aef_assert_close(cabs(ep), cabs(th_plunge), 0.015, 0.0);
        aef_assert_close(phase_deg(ep), phase_deg(th_plunge), 0.0, 1.0);
        aef_assert_close(cabs(et), cabs(th_pitch), 0.015, 0.0);
        aef_assert_close(phase_deg(et), phase_deg(th_pitch), 0.0, 1.0);
    }
}

/*
 * Midspan section coefficients of half rectangular wings (chord 1, b 0.5,
 * symmetry plane at y = 0) at the reduced frequencies k[0..2], quartic
 * scheme with Desmarais' fit, nc chordwise boxes: out[a][q][c] for the
 * aspect ratios ars[a] and c = lift in plunge (h/b = 1, down), lift in
 * pitch (1 rad nose up about midchord), moment in plunge, moment in pitch
 * (nose up, about midchord, on the chord squared). The strip at the
 * symmetry plane is square (width 1/nc); strips grow by 1.3 outboard up
 * to a width of 1, a third of the wavelength 2 pi b / k at k = 1 (the
 * quartic wants under a half).
 */
static void sections(unsigned nc, const double *ks, const double *ars, unsigned nar,
                     double complex out[][3][4])
{
    const double b = 0.5;
    unsigned a, i, q;
    for (a = 0; a < nar; ++a) {
        const double half = 0.5 * ars[a];
        double div[400], y = 0.0, w = 1.0 / nc;
        unsigned ns = 0;
        aef_aero_panel_t p = {{-0.5, 0.0, 0.0}, 1.0, {-0.5, 0.0, 0.0}, 1.0, 0, 0, NULL, NULL};
        aef_aero_mesh_t m;
        aef_dlm_opts_t o;
        double complex *D[3], *rhs;
        lapack_int *piv;
        div[0] = 0.0;
        while (y < half) {
            if (y + 1.5 * w > half) {
                w = half - y; /* the last strip takes the rest */
            }
            y += w;
            div[++ns] = y / half;
            w = fmin(1.3 * w, 1.0);
            assert_true(ns < 399);
        }
        div[ns] = 1.0;
        p.p4[1] = half;
        p.nchord = nc;
        p.nspan = ns;
        p.span_div = div;
        assert_int_equal(aef_aero_mesh_build(&p, 1, &m), AEF_OK);
        for (q = 0; q < 3; ++q) {
            D[q] = malloc((size_t)m.nbox * m.nbox * sizeof *D[q]);
            assert_non_null(D[q]);
        }
        rhs = malloc(2 * (size_t)m.nbox * sizeof *rhs);
        piv = malloc(m.nbox * sizeof *piv);
        assert_non_null(rhs);
        assert_non_null(piv);
        aef_dlm_opts_default(&o, AEF_DLM_QUARTIC);
        o.b_ref = b;
        o.symmetry = 1;
        assert_int_equal(aef_dlm_matrices(&m, &o, 3, ks, D), AEF_OK);
        for (q = 0; q < 3; ++q) {
            const double k = ks[q];
            for (i = 0; i < m.nbox; ++i) {
                const double x = m.ctrl[3 * i];
                rhs[2 * i] = CI * (k / b) * (-b);           /* plunge: z = -b */
                rhs[2 * i + 1] = -1.0 + CI * (k / b) * (-x); /* pitch: z = -x */
            }
            assert_int_equal(LAPACKE_zgesv(LAPACK_ROW_MAJOR, (lapack_int)m.nbox, 2,
                                           (lapack_complex_double *)D[q], (lapack_int)m.nbox,
                                           piv, (lapack_complex_double *)rhs, 2),
                             0);
            memset(out[a][q], 0, sizeof out[a][q]);
            for (i = 0; i < nc; ++i) { /* the strip at the symmetry plane */
                const double xd = 0.5 * (m.qa[3 * i] + m.qb[3 * i]);
                out[a][q][0] += rhs[2 * i] * m.chord[i];
                out[a][q][1] += rhs[2 * i + 1] * m.chord[i];
                out[a][q][2] -= rhs[2 * i] * m.chord[i] * xd;
                out[a][q][3] -= rhs[2 * i + 1] * m.chord[i] * xd;
            }
        }
        for (q = 0; q < 3; ++q) {
            free(D[q]);
        }
        free(rhs);
        free(piv);
        aef_aero_mesh_free(&m);
    }
}

static void test_two_dimensional_limit_moments(void **state)
{
    /* lift and moment, pitch and plunge, of the section at the symmetry
     * plane for AR 20, 40, 80, extrapolated to 1/AR = 0 by the parabola
     * through the three,
     * on meshes of 6, 12 and 24 chordwise boxes (square boxes at the
     * section). The error falls as 1/nc (the ratio of successive
     * differences is printed and checked to be about 2, the condition for
     * the step), so one Richardson step from 12 and 24 gives the converged
     * value, compared with Theodorsen within the 1.5 % and 1 degree */
    static const double ks[3] = {0.1, 0.5, 1.0}, ars[3] = {20.0, 40.0, 80.0};
    static const unsigned ncs[3] = {6, 12, 24};
    static const char *name[4] = {"lift, plunge", "lift, pitch", "moment, plunge",
                                  "moment, pitch"};
    double complex v[3][3][3][4], e[3][3][4]; /* [nc][ar][k][c], extrapolated [nc][k][c] */
    unsigned n, q, c;
    (void)state;
    for (n = 0; n < 3; ++n) {
        sections(ncs[n], ks, ars, 3, v[n]);
        for (q = 0; q < 3; ++q) {
            for (c = 0; c < 4; ++c) {
                /* quadratic in 1/AR through 20, 40, 80, at 0 */
                e[n][q][c] = (8.0 * v[n][2][q][c] - 6.0 * v[n][1][q][c] + v[n][0][q][c]) / 3.0;
            }
        }
    }
    for (q = 0; q < 3; ++q) {
        const double k = ks[q];
        const double complex C = aef_theodorsen(k);
        const double complex th[4] = {-pi * k * k + 2.0 * pi * CI * k * C,
                                      pi * CI * k + 2.0 * pi * C * (1.0 + 0.5 * CI * k),
                                      0.5 * pi * CI * k * C,
                                      0.5 * pi * (-0.5 * CI * k + k * k / 8.0 +
                                                  C * (1.0 + 0.5 * CI * k))};
        for (c = 0; c < 4; ++c) {
            const double complex r = 2.0 * e[2][q][c] - e[1][q][c];
            const double ratio = cabs(e[1][q][c] - e[0][q][c]) / cabs(e[2][q][c] - e[1][q][c]);
            print_message("k %.1f %-14s: nc 6/12/24 |%.4f| |%.4f| |%.4f| (ratio %.2f) -> %.4f at "
                          "%7.2f deg; Theodorsen %.4f at %7.2f deg\n",
                          k, name[c], cabs(e[0][q][c]), cabs(e[1][q][c]), cabs(e[2][q][c]), ratio,
                          cabs(r), phase_deg(r), cabs(th[c]), phase_deg(th[c]));
            /* first order gives 2 (measured 2.2 to 2.6: a little faster,
             * so the step over-corrects by under 0.5 %) */
            assert_true(ratio > 1.5 && ratio < 3.0);
            aef_assert_close(cabs(r), cabs(th[c]), 0.015, 0.0);
            aef_assert_close(phase_deg(r), phase_deg(th[c]), 0.0, 1.0);
        }
    }
}

/* Solve D dCp = w for a mesh (helper). */
static void solve(const aef_aero_mesh_t *m, const aef_dlm_opts_t *o, double k,
                  const double complex *w, double complex *dcp)
{
    assert_int_equal(aef_dlm_solve(m, o, k, w, dcp), AEF_OK);
}

/* A box's centre of pressure line midpoint, for matching boxes. */
static void box_mid(const aef_aero_mesh_t *m, unsigned i, double *c)
{
    c[0] = m->ctrl[3 * i];
    c[1] = m->ctrl[3 * i + 1];
    c[2] = m->ctrl[3 * i + 2];
}

/* Normalwash at k = 0.7, b = 0.4 of pitch about x = 0.3 (sym > 0) or of
 * the same times y (antisymmetric, sym < 0). */
static void half_full_motion(const aef_aero_mesh_t *m, int sym, double complex *w)
{
    unsigned i;
    for (i = 0; i < m->nbox; ++i) {
        const double x = m->ctrl[3 * i], y = m->ctrl[3 * i + 1];
        w[i] = (-1.0 + CI * (0.7 / 0.4) * (-(x - 0.3))) * (sym > 0 ? 1.0 : y);
    }
}

static void test_half_equals_full(void **state)
{
    /* a tapered swept wing with dihedral: the full wing (two panels) and
     * its right half with a symmetry plane give the same dCp, symmetric
     * (pitch) and antisymmetric (roll) motion, each scheme */
    const aef_aero_panel_t right = {{0.0, 0.0, 0.0}, 1.0, {0.4, 1.2, 0.25}, 0.5, 4, 5, NULL, NULL};
    aef_aero_panel_t full[2];
    aef_aero_mesh_t mh, mf;
    unsigned sc, sym_i, i, j;
    (void)state;
    full[0] = right;
    full[0].p1[0] = right.p4[0];
    full[0].p1[1] = -right.p4[1];
    full[0].p1[2] = right.p4[2];
    full[0].c1 = right.c4;
    full[0].p4[0] = right.p1[0];
    full[0].p4[1] = right.p1[1];
    full[0].p4[2] = right.p1[2];
    full[0].c4 = right.c1;
    full[1] = right;
    assert_int_equal(aef_aero_mesh_build(&right, 1, &mh), AEF_OK);
    assert_int_equal(aef_aero_mesh_build(full, 2, &mf), AEF_OK);
    for (sc = 0; sc < 3; ++sc) {
        for (sym_i = 0; sym_i < 2; ++sym_i) {
            const int sym = sym_i ? -1 : 1;
            aef_dlm_opts_t o;
            double complex wf[40], wh[20], cf[40], ch[20];
            double worst = 0.0, big = 0.0;
            unsigned matched = 0;
            aef_dlm_opts_default(&o, (aef_dlm_scheme_t)sc);
            o.mach = 0.6;
            o.b_ref = 0.4;
            half_full_motion(&mf, sym, wf);
            half_full_motion(&mh, sym, wh);
            /* the normals of the mirrored boxes are mirrored: n_y flips,
             * and the normalwash of a motion normal to each box with it */
            o.symmetry = 0;
            solve(&mf, &o, 0.7, wf, cf);
            o.symmetry = sym;
            solve(&mh, &o, 0.7, wh, ch);
            for (i = 0; i < mh.nbox; ++i) {
                double a[3], b[3];
                box_mid(&mh, i, a);
                for (j = 0; j < mf.nbox; ++j) {
                    box_mid(&mf, j, b);
                    if (fabs(a[0] - b[0]) + fabs(a[1] - b[1]) + fabs(a[2] - b[2]) < 1e-12) {
                        worst = fmax(worst, cabs(cf[j] - ch[i]));
                        ++matched;
                    }
                }
                big = fmax(big, cabs(ch[i]));
            }
            print_message("scheme %u sym %+d: half vs full max |dCp diff| %.1e of %.2f\n", sc,
                          sym, worst, big);
            /* the same sums in another order: rounding */
            assert_int_equal(matched, mh.nbox);
            assert_true(worst < 1e-11 * big);
        }
    }
    aef_aero_mesh_free(&mh);
    aef_aero_mesh_free(&mf);
}

/* Nonplanar configuration: a wing (z = 0) with a vertical fin at its tip
 * and a biplane wing above, with dihedral. */
static void nonplanar_mesh(aef_aero_mesh_t *m)
{
    const aef_aero_panel_t p[3] = {
        {{0.0, 0.0, 0.0}, 1.0, {0.2, 1.0, 0.0}, 0.8, 2, 3, NULL, NULL},
        {{0.25, 1.05, 0.1}, 0.7, {0.45, 1.05, 0.9}, 0.5, 2, 2, NULL, NULL},
        {{0.3, -0.2, 0.35}, 0.8, {0.5, 0.9, 0.75}, 0.6, 2, 3, NULL, NULL}};
    assert_int_equal(aef_aero_mesh_build(p, 3, m), AEF_OK);
}

/* The kernel's integral over box j's doublet line as seen from control
 * point i, by composite Gauss-Legendre, written here from the global
 * definitions T1 = cos(gamma_r - gamma_s),
 * T2 = (z0 cos gamma_r - y0 sin gamma_r)(z0 cos gamma_s - y0 sin gamma_s)
 * with gamma the dihedral (normal (0, -sin gamma, cos gamma)). */
static double complex line_integral(const aef_aero_mesh_t *m, unsigned i, unsigned j,
                                    double mach, double w, int steady)
{
    static const double gx[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                 0.9602898564975363};
    static const double gw[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                 0.1012285362903763};
    const double *a = m->qa + 3 * (size_t)j, *b = m->qb + 3 * (size_t)j, *r = m->ctrl + 3 * (size_t)i;
    const double gr = atan2(-m->normal[3 * i + 1], m->normal[3 * i + 2]);
    const double gs = atan2(-m->normal[3 * j + 1], m->normal[3 * j + 2]);
    const double len = sqrt((b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]));
    const unsigned np = 64;
    double complex acc = 0.0;
    unsigned p, g, side;
    for (p = 0; p < np; ++p) {
        for (g = 0; g < 4; ++g) {
            for (side = 0; side < 2; ++side) {
                const double t = (p + 0.5 + (side ? 0.5 : -0.5) * gx[g]) / np;
                const double x0 = r[0] - (a[0] + t * (b[0] - a[0]));
                const double y0 = r[1] - (a[1] + t * (b[1] - a[1]));
                const double z0 = r[2] - (a[2] + t * (b[2] - a[2]));
                const double r1 = sqrt(y0 * y0 + z0 * z0);
                const double t1 = cos(gr - gs);
                const double t2 = (z0 * cos(gr) - y0 * sin(gr)) * (z0 * cos(gs) - y0 * sin(gs));
                aef_dlm_kernel_terms_t kt;
                double complex f;
                aef_dlm_kernel(AEF_DLM_DESMARAIS, mach, w, x0, r1, 1, &kt);
                f = steady ? kt.k10 * t1 / (r1 * r1) + kt.k20 * t2 / (r1 * r1 * r1 * r1)
                           : (kt.k1e - kt.k10) * t1 / (r1 * r1) +
                                 (kt.k2e - kt.k20) * t2 / (r1 * r1 * r1 * r1);
                acc += f * gw[g] * 0.5 / np * len;
            }
        }
    }
    return -m->chord[j] / (8.0 * pi) * acc;
}

/* Does control point i see box j's line from off its plane (by at least a
 * fifth of the line's length), so that the integrand is smooth? */
static int off_plane(const aef_aero_mesh_t *m, unsigned i, unsigned j)
{
    const double *a = m->qa + 3 * (size_t)j, *b = m->qb + 3 * (size_t)j, *r = m->ctrl + 3 * (size_t)i;
    const double *n = m->normal + 3 * (size_t)j;
    const double len = sqrt((b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]));
    const double zb = (r[1] - a[1]) * n[1] + (r[2] - a[2]) * n[2];
    return fabs(zb) > 0.2 * len;
}

static void test_nonplanar_steady_kernel(void **state)
{
    /* the steady kernel, planar and nonplanar terms, integrated along a
     * doublet line equals the horseshoe vortex's normalwash by
     * Biot-Savart (the vortex lattice's matrix, D at k = 0), at Mach 0
     * and 0.7: this checks K10, K20, T1, T2 and their signs */
    aef_aero_mesh_t m;
    double complex *D;
    unsigned i, j, mi, count = 0;
    static const double machs[2] = {0.0, 0.7};
    (void)state;
    nonplanar_mesh(&m);
    D = malloc((size_t)m.nbox * m.nbox * sizeof *D);
    assert_non_null(D);
    for (mi = 0; mi < 2; ++mi) {
        aef_dlm_opts_t o;
        double worst = 0.0;
        aef_dlm_opts_default(&o, AEF_DLM_QUARTIC);
        o.mach = machs[mi];
        assert_int_equal(aef_dlm_matrix(&m, &o, 0.0, D), AEF_OK);
        for (i = 0; i < m.nbox; ++i) {
            for (j = 0; j < m.nbox; ++j) {
                if (off_plane(&m, i, j)) {
                    const double complex ref = line_integral(&m, i, j, o.mach, 0.0, 1);
                    worst = fmax(worst, cabs(D[(size_t)i * m.nbox + j] - ref) /
                                            fmax(cabs(ref), 1e-3));
                    count += mi == 0;
                }
            }
        }
        print_message("Mach %.1f: steady kernel vs Biot-Savart on %u off-plane pairs: worst "
                      "relative %.1e\n",
                      o.mach, count, worst);
        /* 64 x 8-point Gauss on a smooth integrand: 1e-10 */
        assert_true(worst < 1e-9);
    }
    assert_true(count > 50);
    free(D);
    aef_aero_mesh_free(&m);
}

static void test_nonplanar_increment(void **state)
{
    /* the oscillatory increment of aef_dlm_matrix (its frames, sweep and
     * images) against the line integral written from the global
     * definitions, for the off-plane pairs of the nonplanar mesh; the
     * schemes differ from the exact line integral by their interpolation
     * error, which falls with the degree (printed) */
    aef_aero_mesh_t m;
    double complex *D, *D0;
    unsigned i, j, sc;
    const double k = 0.8, b = 0.5;
    double err[3];
    (void)state;
    nonplanar_mesh(&m);
    D = malloc((size_t)m.nbox * m.nbox * sizeof *D);
    D0 = malloc((size_t)m.nbox * m.nbox * sizeof *D0);
    assert_non_null(D);
    assert_non_null(D0);
    for (sc = 0; sc < 3; ++sc) {
        aef_dlm_opts_t o;
        double worst = 0.0;
        aef_dlm_opts_default(&o, (aef_dlm_scheme_t)sc);
        o.fit = AEF_DLM_DESMARAIS;
        o.mach = 0.5;
        o.b_ref = b;
        assert_int_equal(aef_dlm_matrix(&m, &o, 0.0, D0), AEF_OK);
        assert_int_equal(aef_dlm_matrix(&m, &o, k, D), AEF_OK);
        for (i = 0; i < m.nbox; ++i) {
            for (j = 0; j < m.nbox; ++j) {
                if (off_plane(&m, i, j)) {
                    const size_t ij = (size_t)i * m.nbox + j;
                    const double complex ref = line_integral(&m, i, j, o.mach, k / b, 0);
                    worst = fmax(worst, cabs(D[ij] - D0[ij] - ref));
                }
            }
        }
        err[sc] = worst;
    }
    print_message("increment vs exact line integral, off-plane pairs: parabolic %.1e, "
                  "quartic %.1e, doublet point %.1e\n",
                  err[0], err[1], err[2]);
    /* interpolation error: the quartic's is O(e^5) against the parabola's
     * O(e^3) and the point's O(e); asserted: the quartic within a
     * thousandth of the increments' size (about 0.05), at least ten times
     * closer than the parabola, which is closer than the point (measured
     * 4.4e-6, 2.8e-4, 3.1e-2) */
    assert_true(err[1] < 5e-5);
    assert_true(err[1] < 0.1 * err[0] && err[0] < err[2]);
    free(D);
    free(D0);
    aef_aero_mesh_free(&m);
}

static void test_near_coplanar(void **state)
{
    /* a wing split into two coplanar halves, one lifted by dz: as dz -> 0
     * the solution tends to the coplanar one (the planar and nonplanar
     * terms' singular parts cancel), at k = 0.5, quartic */
    const aef_aero_panel_t base[2] = {{{0.0, 0.0, 0.0}, 1.0, {0.0, 0.5, 0.0}, 1.0, 4, 3, NULL, NULL},
                                      {{0.0, 0.5, 0.0}, 1.0, {0.0, 1.0, 0.0}, 1.0, 4, 3, NULL, NULL}};
    static const double dzs[3] = {1e-2, 1e-3, 1e-4};
    double complex w[24], c0[24], c1[24];
    double dev[3];
    aef_dlm_opts_t o;
    unsigned t, i;
    (void)state;
    aef_dlm_opts_default(&o, AEF_DLM_QUARTIC);
    o.mach = 0.3;
    o.b_ref = 0.5;
    o.symmetry = 1;
    for (t = 0; t < 4; ++t) {
        aef_aero_panel_t p[2] = {base[0], base[1]};
        aef_aero_mesh_t m;
        double big = 0.0;
        if (t > 0) {
            p[1].p1[2] = p[1].p4[2] = dzs[t - 1];
        }
        assert_int_equal(aef_aero_mesh_build(p, 2, &m), AEF_OK);
        for (i = 0; i < m.nbox; ++i) {
            w[i] = -1.0 + CI * (0.5 / 0.5) * (-m.ctrl[3 * i]);
        }
        solve(&m, &o, 0.5, w, t == 0 ? c0 : c1);
        if (t > 0) {
            dev[t - 1] = 0.0;
            for (i = 0; i < m.nbox; ++i) {
                dev[t - 1] = fmax(dev[t - 1], cabs(c1[i] - c0[i]));
                big = fmax(big, cabs(c0[i]));
            }
            dev[t - 1] /= big;
        }
        aef_aero_mesh_free(&m);
    }
    print_message("offset 1e-2, 1e-3, 1e-4 chord: max relative dCp change %.1e %.1e %.1e\n",
                  dev[0], dev[1], dev[2]);
    /* continuity: the change falls at least linearly with the offset */
    assert_true(dev[1] < 0.3 * dev[0] && dev[2] < 0.3 * dev[1]);
    assert_true(dev[2] < 1e-3);
}

static void test_lu_solve(void **state)
{
    /* aef_dlm_lu_solve factors the row-major D as its transpose: check
     * D X = B by the residual, two right-hand sides */
    const aef_aero_panel_t p = {{0.0, 0.0, 0.0}, 1.0, {0.3, 1.0, 0.1}, 0.6, 3, 4, NULL, NULL};
    aef_aero_mesh_t m;
    aef_dlm_opts_t o;
    double complex D[144], F[144], B[24], X[24];
    double worst = 0.0, big = 0.0;
    unsigned i, j, r;
    (void)state;
    assert_int_equal(aef_aero_mesh_build(&p, 1, &m), AEF_OK);
    aef_dlm_opts_default(&o, AEF_DLM_QUARTIC);
    o.mach = 0.5;
    assert_int_equal(aef_dlm_matrix(&m, &o, 0.7, D), AEF_OK);
    memcpy(F, D, sizeof D);
    for (i = 0; i < 24; ++i) {
        B[i] = X[i] = cos(0.3 * i) + CI * sin(0.7 * i);
    }
    assert_int_equal(aef_dlm_lu_solve(12, F, 2, X), AEF_OK);
    for (r = 0; r < 2; ++r) {
        for (i = 0; i < 12; ++i) {
            double complex s = 0.0;
            for (j = 0; j < 12; ++j) {
                s += D[12 * i + j] * X[12 * r + j];
            }
            worst = fmax(worst, cabs(s - B[12 * r + i]));
            big = fmax(big, cabs(B[12 * r + i]));
        }
    }
    /* a backward-stable solve of a well-conditioned 12 x 12 system */
    assert_true(worst < 1e-12 * big);
    memset(F, 0, sizeof F);
    assert_int_equal(aef_dlm_lu_solve(12, F, 2, X), AEF_ERR_SINGULAR);
    aef_aero_mesh_free(&m);
}

static void test_rotation_invariance(void **state)
{
    /* the nonplanar mesh rolled 35 degrees about x: the same solution */
    const aef_aero_panel_t p[3] = {
        {{0.0, 0.0, 0.0}, 1.0, {0.2, 1.0, 0.0}, 0.8, 2, 3, NULL, NULL},
        {{0.25, 1.05, 0.1}, 0.7, {0.45, 1.05, 0.9}, 0.5, 2, 2, NULL, NULL},
        {{0.3, -0.2, 0.35}, 0.8, {0.5, 0.9, 0.75}, 0.6, 2, 3, NULL, NULL}};
    aef_aero_panel_t q[3];
    const double a = 35.0 * pi / 180.0;
    aef_aero_mesh_t m0, m1;
    double complex w[16], c0[16], c1[16];
    aef_dlm_opts_t o;
    double worst = 0.0, big = 0.0;
    unsigned i, sc;
    (void)state;
    for (i = 0; i < 3; ++i) {
        q[i] = p[i];
        q[i].p1[1] = cos(a) * p[i].p1[1] - sin(a) * p[i].p1[2];
        q[i].p1[2] = sin(a) * p[i].p1[1] + cos(a) * p[i].p1[2];
        q[i].p4[1] = cos(a) * p[i].p4[1] - sin(a) * p[i].p4[2];
        q[i].p4[2] = sin(a) * p[i].p4[1] + cos(a) * p[i].p4[2];
    }
    assert_int_equal(aef_aero_mesh_build(p, 3, &m0), AEF_OK);
    assert_int_equal(aef_aero_mesh_build(q, 3, &m1), AEF_OK);
    for (sc = 0; sc < 3; ++sc) {
        aef_dlm_opts_default(&o, (aef_dlm_scheme_t)sc);
        o.mach = 0.7;
        o.b_ref = 0.5;
        for (i = 0; i < m0.nbox; ++i) {
            w[i] = -1.0 + CI * 1.6 * (0.2 - m0.ctrl[3 * i]);
        }
        solve(&m0, &o, 0.8, w, c0);
        solve(&m1, &o, 0.8, w, c1);
        for (i = 0; i < m0.nbox; ++i) {
            worst = fmax(worst, cabs(c1[i] - c0[i]));
            big = fmax(big, cabs(c0[i]));
        }
    }
    print_message("rolled 35 deg: max |dCp change| %.1e of %.2f\n", worst, big);
    assert_true(worst < 1e-10 * big);
    aef_aero_mesh_free(&m0);
    aef_aero_mesh_free(&m1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_continuity_k_to_zero),
        cmocka_unit_test(test_two_dimensional_limit),
        cmocka_unit_test(test_two_dimensional_limit_moments),
        cmocka_unit_test(test_half_equals_full),
        cmocka_unit_test(test_nonplanar_steady_kernel),
        cmocka_unit_test(test_nonplanar_increment),
        cmocka_unit_test(test_near_coplanar),
        cmocka_unit_test(test_rotation_invariance),
        cmocka_unit_test(test_lu_solve),
    };
    return cmocka_run_group_tests_name("dlm", tests, NULL, NULL);
}
