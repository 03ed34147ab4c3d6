/*
 * Strip theory (aefin/aero/strip.h): Theodorsen's function against tabulated
 * values, the strip sums against the section, the beam stations against an
 * exact cubic, and the Goland wing's flutter against the published strip-
 * theory answer (137.2 m/s, 70.7 rad/s), then with doublet-lattice GAFs at
 * Mach 0 on the same modes, the difference printed.
 */
#include "aef_test.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>

#include "aefin/aero/dlm.h"
#include "aefin/aero/gaf.h"
#include "aefin/flutter/gaf_interp.h"
#include "aefin/flutter/pk.h"
#include "aefin/aero/spline.h"
#include "aefin/aero/strip.h"
#include "aefin/flutter/vg.h"
#include "goland.h"

static void test_theodorsen_function(void **state)
{
    (void)state;
    /* tabulated C(k) (e.g. Bisplinghoff, Ashley & Halfman), 6 digits */
    aef_assert_close(creal(aef_theodorsen(0.1)), 0.831924, 0.0, 5e-7);
    aef_assert_close(cimag(aef_theodorsen(0.1)), -0.172302, 0.0, 5e-7);
    aef_assert_close(creal(aef_theodorsen(0.5)), 0.597936, 0.0, 5e-7);
    aef_assert_close(cimag(aef_theodorsen(1.0)), -0.100273, 0.0, 5e-7);
    /* the quasi-steady limit */
    aef_assert_close(creal(aef_theodorsen(0.0)), 1.0, 0.0, 0.0);
    aef_assert_close(creal(aef_theodorsen(1e-6)), 1.0, 0.0, 2e-5);
}

static void test_strips_sum_sections(void **state)
{
    /* a tapered wing of three strips, rigid plunge (1 m down) and pitch
     * (1 rad) modes: Q is the width-weighted sum of each strip's section
     * forces at its own reduced frequency */
    const double w[3] = {0.5, 0.7, 0.3}, b[3] = {1.0, 0.8, 0.6}, a[3] = {-0.2, -0.3, -0.4};
    const double h[6] = {1, 1, 1, 0, 0, 0}, al[6] = {0, 0, 0, 1, 1, 1};
    const aef_strips_t s = {3, w, b, a};
    const double k = 0.4, bref = 1.0;
    double complex Q[4], ref[4] = {0};
    unsigned t, i;
    (void)state;
    assert_int_equal(aef_strip_gaf(&s, 2, h, al, bref, 1, &k, Q), AEF_OK);
    for (t = 0; t < 3; ++t) {
        double complex A[4];
        const double c = 2.0 * 3.14159265358979323846 * w[t];
        aef_strip_section(k * b[t] / bref, a[t], A);
        ref[0] += c * A[0];
        ref[1] += c * b[t] * A[1];
        ref[2] += c * b[t] * A[2];
        ref[3] += c * b[t] * b[t] * A[3];
    }
    for (i = 0; i < 4; ++i) {
        aef_assert_close(cabs(Q[i] - ref[i]), 0.0, 0.0, 1e-14 * cabs(ref[i]));
    }
    /* quasi-steady pitch lift: -L = 2 pi q b A01, A01(0) = -2: the lift
     * slope 2 pi per unit span and chord 2 b */
    aef_strip_section(0.0, 0.0, Q);
    aef_assert_close(creal(Q[1]), -2.0, 1e-15, 0.0);
    /* quasi-steady moment about the quarter chord (a = -1/2) vanishes */
    aef_strip_section(0.0, -0.5, Q);
    aef_assert_close(cabs(Q[3]), 0.0, 0.0, 1e-15);
    assert_int_equal(aef_strip_gaf(&s, 2, h, al, -1.0, 1, &k, Q), AEF_ERR_RANGE);
}

static void test_beam_stations_cubic(void **state)
{
    /* z = y^3 - y, twist = 2 y: Hermite nodes carry a cubic exactly; the
     * widths sum to the span, and 2-point Gauss integrates z^2 (degree 6)
     * only approximately, but z (degree 3) exactly */
    const double y[4] = {0.0, 0.4, 1.1, 2.0};
    double z[4], dz[4], tw[4], ys[6], w[6], h[6], al[6], sw = 0.0, iz = 0.0;
    unsigned i;
    (void)state;
    for (i = 0; i < 4; ++i) {
        z[i] = y[i] * y[i] * y[i] - y[i];
        dz[i] = 3.0 * y[i] * y[i] - 1.0;
        tw[i] = 2.0 * y[i];
    }
    assert_int_equal(aef_strip_beam_stations(4, y, 1, z, dz, tw, ys, w, h, al), AEF_OK);
    for (i = 0; i < 6; ++i) {
        aef_assert_close(-h[i], ys[i] * ys[i] * ys[i] - ys[i], 1e-13, 1e-14);
        aef_assert_close(al[i], 2.0 * ys[i], 1e-14, 0.0);
        sw += w[i];
        iz += w[i] * -h[i];
    }
    aef_assert_close(sw, 2.0, 1e-15, 0.0);
    aef_assert_close(iz, 4.0 - 2.0, 1e-14, 0.0); /* y^4/4 - y^2/2 at 2 */
}

/* ---- the Goland wing ---- */

enum { NE = 20, NM = 6, NN = NE + 1, NS = 2 * NE, NT = 60, NKS = 300 };

typedef struct goland {
    aef_fem_modes_t md;
    double y[NN], z[NM * NN], dz[NM * NN], tw[NM * NN];
    double M[NM * NM];
    double complex K[NM * NM];
    double kt[NT], ks[NKS];
} goland_t;

static void goland_setup(goland_t *g)
{
    unsigned i;
    aef_test_goland(NE, NM, &g->md, g->y, g->z, g->dz, g->tw);
    for (i = 0; i < NM * NM; ++i) {
        g->M[i] = (i % (NM + 1) == 0) ? 1.0 : 0.0;
        g->K[i] = (i % (NM + 1) == 0) ? g->md.omega[i / NM] * g->md.omega[i / NM] : 0.0;
    }
    for (i = 0; i < NT; ++i) {
        g->kt[i] = 0.01 * pow(1000.0, (double)i / (NT - 1));
    }
    for (i = 0; i < NKS; ++i) {
        g->ks[i] = 0.05 * pow(40.0, (double)i / (NKS - 1));
    }
}

/* Flutter of the Goland modes with table Q (NT x NM x NM) at sea level,
 * by the k-method and by p-k. */
static void goland_flutter(goland_t *g, const double complex *Q, aef_vg_point_t *fk,
                           aef_pk_point_t *fp)
{
    aef_gaf_interp_t gi;
    aef_vg_problem_t p;
    double U[200];
    unsigned br, i;
    assert_int_equal(aef_gaf_interp_init(&gi, NT, NM, g->kt, Q), AEF_OK);
    p.n = NM;
    p.M = g->M;
    p.K = g->K;
    p.Q = &gi;
    p.b_ref = 0.5 * AEF_GOLAND_CHORD;
    p.rho = 1.225;
    assert_int_equal(aef_vg_flutter(&p, NKS, g->ks, NULL, &br, fk), AEF_OK);
    for (i = 0; i < 200; ++i) {
        U[i] = 50.0 + 1.0 * i;
    }
    assert_int_equal(aef_pk_flutter(&p, NULL, 200, U, NULL, &br, fp), AEF_OK);
    aef_gaf_interp_free(&gi);
}

static void test_goland_modes(void **state)
{
    /* without the offset, bending and torsion would uncouple at the exact
     * cantilever frequencies 1.8751^2 sqrt(EI/(m L^4)) and (pi/2)
     * sqrt(GJ/(I L^2)); the inertial coupling of the offset centre of
     * gravity pushes the coupled pair apart (a property of any two coupled
     * modes: the lower one falls, the upper one rises). The flutter test
     * below is what validates the coupling's size. */
    static goland_t g;
    const double L = AEF_GOLAND_SPAN;
    const double wb = 1.87510407 * 1.87510407 * sqrt(9.77e6 / (35.71 * L * L * L * L));
    const double wt = 0.5 * 3.14159265358979323846 * sqrt(0.987e6 / (8.64 * L * L));
    (void)state;
    goland_setup(&g);
    print_message("Goland modes: %.2f %.2f %.2f (%.1f %.1f %.1f) rad/s (uncoupled bending %.2f,"
                  " torsion %.2f)\n",
                  g.md.omega[0], g.md.omega[1], g.md.omega[2], g.md.omega[3], g.md.omega[4], g.md.omega[5], wb, wt);
    assert_true(g.md.omega[0] < wb);
    assert_true(g.md.omega[1] > wt);
    aef_fem_modes_free(&g.md);
}

static void test_goland_strip_flutter(void **state)
{
    static goland_t g;
    static double complex Q[NT * NM * NM];
    double ys[NS], w[NS], h[NM * NS], al[NM * NS], b[NS], a[NS];
    aef_vg_point_t fk;
    aef_pk_point_t fp;
    unsigned i;
    (void)state;
    goland_setup(&g);
    assert_int_equal(
        aef_strip_beam_stations(NN, g.y, NM, g.z, g.dz, g.tw, ys, w, h, al), AEF_OK);
    for (i = 0; i < NS; ++i) {
        b[i] = 0.5 * AEF_GOLAND_CHORD;
        a[i] = 2.0 * AEF_GOLAND_EA - 1.0;
    }
    {
        const aef_strips_t s = {NS, w, b, a};
        assert_int_equal(aef_strip_gaf(&s, NM, h, al, 0.5 * AEF_GOLAND_CHORD, NT, g.kt, Q), AEF_OK);
    }
    goland_flutter(&g, Q, &fk, &fp);
    print_message("Goland, strip theory: k-method %.2f m/s %.2f rad/s; p-k %.2f m/s %.2f rad/s"
                  " (published 137.2 m/s, 70.7 rad/s)\n",
                  fk.U, fk.omega, fp.U, fp.omega);
    /* the 2 % */
    aef_assert_close(fk.U, 137.2, 0.02, 0.0);
    aef_assert_close(fk.omega, 70.7, 0.02, 0.0);
    aef_assert_close(fp.U, 137.2, 0.02, 0.0);
    aef_assert_close(fp.omega, 70.7, 0.02, 0.0);
    aef_fem_modes_free(&g.md);
}

static void test_goland_dlm_flutter(void **state)
{
    /* the same modes on a doublet lattice, Mach 0, the root a symmetry
     * plane (a wall), the beam spline carrying the beam's deflection and
     * twist to the boxes */
    enum { NC = 8, NSP = 16, NB = NC * NSP };
    static goland_t g;
    static double complex Q[NT * NM * NM];
    static double hd[NM * NB], hc[NM * NB], dhc[NM * NB], pd[2 * NB], pc[2 * NB], tmp[NB];
    const double c = AEF_GOLAND_CHORD, x0 = -AEF_GOLAND_EA * c;
    const double axis[2] = {0.0, 0.0}, t[2] = {0.0, 1.0};
    aef_aero_panel_t pan = {{x0, 0.0, 0.0}, c, {x0, AEF_GOLAND_SPAN, 0.0}, c, NC, NSP, NULL, NULL};
    aef_aero_mesh_t mesh;
    aef_dlm_opts_t o;
    aef_vg_point_t fk;
    aef_pk_point_t fp;
    unsigned i, m;
    (void)state;
    goland_setup(&g);
    assert_int_equal(aef_aero_mesh_build(&pan, 1, &mesh), AEF_OK);
    for (i = 0; i < NB; ++i) {
        pd[2 * i] = 0.5 * (mesh.qa[3 * i] + mesh.qb[3 * i]);
        pd[2 * i + 1] = 0.5 * (mesh.qa[3 * i + 1] + mesh.qb[3 * i + 1]);
        pc[2 * i] = mesh.ctrl[3 * i];
        pc[2 * i + 1] = mesh.ctrl[3 * i + 1];
    }
    for (m = 0; m < NM; ++m) {
        const double *z = g.z + m * NN, *tw = g.tw + m * NN;
        assert_int_equal(aef_beam_spline(axis, t, NN, g.y, z, tw, NB, pd, hd + m * NB, tmp),
                         AEF_OK);
        assert_int_equal(
            aef_beam_spline(axis, t, NN, g.y, z, tw, NB, pc, hc + m * NB, dhc + m * NB), AEF_OK);
    }
    aef_dlm_opts_default(&o, AEF_DLM_QUARTIC);
    o.b_ref = 0.5 * c;
    o.symmetry = 1;
    assert_int_equal(aef_gaf_compute(&mesh, &o, NT, g.kt, NM, hd, hc, dhc, 0, NULL, NULL, Q),
                     AEF_OK);
    goland_flutter(&g, Q, &fk, &fp);
    print_message("Goland, doublet lattice (%ux%u, Mach 0): k-method %.2f m/s %.2f rad/s; p-k"
                  " %.2f m/s %.2f rad/s\n",
                  NC, NSP, fk.U, fk.omega, fp.U, fp.omega);
    print_message("  %+.1f %% speed, %+.1f %% frequency from strip theory's 137.2 m/s, 70.7"
                  " rad/s: finite span unloads the tip, where the torsion mode moves most\n",
                  100.0 * (fk.U / 137.2 - 1.0), 100.0 * (fk.omega / 70.7 - 1.0));
    /* the two flutter methods on the same GAFs agree (0.5 %, the issue's
     * figure for the bundled fin) */
    aef_assert_close(fp.U, fk.U, 5e-3, 0.0);
    /* three-dimensional lift is lower than strip theory's: flutter later */
    assert_true(fk.U > 137.2);
    aef_aero_mesh_free(&mesh);
    aef_fem_modes_free(&g.md);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_theodorsen_function),
        cmocka_unit_test(test_strips_sum_sections),
        cmocka_unit_test(test_beam_stations_cubic),
        cmocka_unit_test(test_goland_modes),
        cmocka_unit_test(test_goland_strip_flutter),
        cmocka_unit_test(test_goland_dlm_flutter),
    };
    return cmocka_run_group_tests_name("strip", tests, NULL, NULL);
}
