/*
 * Tests of the steady vortex lattice (src/aero/vlm.c, aero_mesh.c): the
 * lift-curve slope of an aspect-ratio-2 rectangular wing against the
 * lifting-surface value 2.475/rad with mesh convergence, the
 * Prandtl-Glauert transformation, and half models with symmetric and
 * antisymmetric images against the full model.
 */
#include "aef_test.h"

#include <math.h>
#include <stdlib.h>

#include "aefin/aero/vlm.h"

/* C_L per radian of a mesh (U = 1, alpha = 1 in the linear problem). */
static double cl_alpha(const aef_aero_mesh_t *m, double mach, int sym, double sref)
{
    double *rhs = malloc(m->nbox * sizeof *rhs), *g = malloc(m->nbox * sizeof *g), cl = 0.0;
    unsigned i;
    assert_non_null(rhs);
    assert_non_null(g);
    for (i = 0; i < m->nbox; ++i) {
        rhs[i] = -m->normal[3 * i + 2]; /* -U sin(alpha) n_z, alpha -> 1 rad linear */
    }
    assert_int_equal(aef_vlm_solve(m, mach, sym, rhs, g), AEF_OK);
    for (i = 0; i < m->nbox; ++i) {
        cl += 2.0 * g[i] * (m->qb[3 * i + 1] - m->qa[3 * i + 1]);
    }
    free(rhs);
    free(g);
    return (sym == 1 ? 2.0 : 1.0) * cl / sref;
}

static void rect_wing(aef_aero_mesh_t *m, double y0, unsigned nc, unsigned ns)
{
    aef_aero_panel_t p = {{0.0, y0, 0.0}, 1.0, {0.0, 1.0, 0.0}, 1.0, 0, 0, NULL, NULL};
    p.nchord = nc;
    p.nspan = ns;
    assert_int_equal(aef_aero_mesh_build(&p, 1, m), AEF_OK);
}

static void test_ar2_lift_slope(void **state)
{
    /* lifting-surface value for the AR 2 rectangular wing: 2.475/rad
     * (issue). With uniform spanwise boxes the tip makes the VLM converge
     * as 1/n_span, from above: 8 x 128 boxes is +0.6 %, 8 x 256 +0.3 %. */
    static const unsigned nc[4] = {2, 4, 8, 8}, ns[4] = {16, 32, 64, 128};
    double prev = HUGE_VAL;
    unsigned t;
    (void)state;
    for (t = 0; t < 4; ++t) {
        aef_aero_mesh_t m;
        double a;
        rect_wing(&m, -1.0, nc[t], ns[t]);
        a = cl_alpha(&m, 0.0, 0, 2.0);
        print_message("AR 2, %2u x %3u boxes: CL_alpha = %.4f /rad (%+.2f%% of 2.475)\n",
                      nc[t], ns[t], a, 100.0 * (a / 2.475 - 1.0));
        assert_true(a < prev); /* monotone towards the limit */
        assert_true(a > 2.475); /* from above */
        prev = a;
        aef_aero_mesh_free(&m);
    }
    aef_assert_close(prev, 2.475, 0.01, 0.0); /* issue: within 1 % */
}

static void test_prandtl_glauert(void **state)
{
    /* a swept, tapered wing at M 0.7 equals the x/beta-stretched wing at
     * M 0, its C_L divided by beta (with the stretched area: same lift) */
    const double mach = 0.7, beta = sqrt(1.0 - mach * mach);
    aef_aero_panel_t p = {{0.1, 0.0, 0.0}, 0.8, {0.5, 1.2, 0.05}, 0.4, 6, 10, NULL, NULL};
    aef_aero_panel_t q = p;
    aef_aero_mesh_t m, s;
    double a, b;
    (void)state;
    q.p1[0] /= beta;
    q.p4[0] /= beta;
    q.c1 /= beta;
    q.c4 /= beta;
    assert_int_equal(aef_aero_mesh_build(&p, 1, &m), AEF_OK);
    assert_int_equal(aef_aero_mesh_build(&q, 1, &s), AEF_OK);
    a = cl_alpha(&m, mach, 1, 1.0);
    b = cl_alpha(&s, 0.0, 1, 1.0);
    aef_assert_close(a, b, 1e-10, 0.0);
    aef_aero_mesh_free(&m);
    aef_aero_mesh_free(&s);
}

static void test_half_models(void **state)
{
    /* symmetric (angle of attack) and antisymmetric (roll, rhs = -p y)
     * motion: the half model with its image equals the full model */
    aef_aero_mesh_t full, half;
    double *rf, *gf, *rh, *gh;
    unsigned i, j, nc = 4, ns = 8;
    int sym;
    (void)state;
    rect_wing(&full, -1.0, nc, 2 * ns);
    rect_wing(&half, 0.0, nc, ns);
    rf = malloc(full.nbox * sizeof *rf);
    gf = malloc(full.nbox * sizeof *gf);
    rh = malloc(half.nbox * sizeof *rh);
    gh = malloc(half.nbox * sizeof *gh);
    for (sym = -1; sym <= 1; sym += 2) {
        for (i = 0; i < full.nbox; ++i) {
            rf[i] = sym > 0 ? -1.0 : -full.ctrl[3 * i + 1];
        }
        for (i = 0; i < half.nbox; ++i) {
            rh[i] = sym > 0 ? -1.0 : -half.ctrl[3 * i + 1];
        }
        assert_int_equal(aef_vlm_solve(&full, 0.3, 0, rf, gf), AEF_OK);
        assert_int_equal(aef_vlm_solve(&half, 0.3, sym, rh, gh), AEF_OK);
        /* the half's strips are the full wing's outer ns strips */
        for (j = 0; j < ns; ++j) {
            for (i = 0; i < nc; ++i) {
                aef_assert_close(gh[j * nc + i], gf[(ns + j) * nc + i], 1e-9, 1e-14);
            }
        }
    }
    free(rf);
    free(gf);
    free(rh);
    free(gh);
    aef_aero_mesh_free(&full);
    aef_aero_mesh_free(&half);
}

static void test_errors(void **state)
{
    aef_aero_panel_t p = {{0.0, 0.0, 0.0}, 1.0, {0.0, 1.0, 0.0}, 1.0, 2, 2, NULL, NULL};
    aef_aero_mesh_t m;
    double aic[16];
    (void)state;
    p.c1 = 0.0;
    assert_int_equal(aef_aero_mesh_build(&p, 1, &m), AEF_ERR_RANGE);
    p.c1 = 1.0;
    p.nspan = 0;
    assert_int_equal(aef_aero_mesh_build(&p, 1, &m), AEF_ERR_RANGE);
    p.nspan = 2;
    assert_int_equal(aef_aero_mesh_build(&p, 1, &m), AEF_OK);
    assert_int_equal(aef_vlm_aic(&m, 1.0, 0, aic), AEF_ERR_RANGE);
    assert_int_equal(aef_vlm_aic(&m, 0.5, 2, aic), AEF_ERR_RANGE);
    aef_aero_mesh_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ar2_lift_slope),
        cmocka_unit_test(test_prandtl_glauert),
        cmocka_unit_test(test_half_models),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests_name("vlm", tests, NULL, NULL);
}
