/*
 * Tests of the state space (src/rt/ssm.c): against an independent LAPACK
 * assembly of the DESIGN.md equations, against the describing-function
 * module's force law, and the typical section's published flutter point.
 */
#include "aef_test.h"

#include <lapacke.h>
#include <math.h>
#include <string.h>

#include "aefin/rt/df.h"
#include "aefin/rt/ssm.h"
#include "aefin/aero/typical_section.h"
#include "ref_linear.h"
#include "section_case.h"
#include "synth_model.h"

#define NX AEF_MAX_STATES

static aef_ssm_t ssm;
static aef_section_t sec;
static aef_synth_t syn;
static double A[NX * NX], Aref[NX * NX], Gref[NX * AEF_MAX_FORCING];
static double work[NX * NX];

static unsigned long seed = 777UL;
static double uniform(void)
{
    return aef_test_uniform(&seed);
}

static void section(double freeplay)
{
    aef_test_section(&sec, freeplay);
}

static double max_abs(const double *a, size_t n)
{
    double m = 0.0;
    size_t i;
    for (i = 0; i < n; ++i) {
        m = fmax(m, fabs(a[i]));
    }
    return m;
}

/* Dense A and forcing columns match the reference for every config. */
static void check_against_reference(const aef_model_t *m, double U, double rho)
{
    unsigned c, i, k;
    assert_int_equal(aef_ssm_build(&ssm, m, U, rho), AEF_OK);
    for (c = 0; c < (1u << m->nj); ++c) {
        const unsigned nx = ssm.nx, nv = ssm.nv, n = ssm.n;
        double scale;
        assert_int_equal(aef_ref_state_matrix(m, U, rho, c, Aref, Gref), 0);
        aef_ssm_dense(&ssm, c, A);
        scale = max_abs(Aref, (size_t)nx * nx);
        for (i = 0; i < nx * nx; ++i) {
            /* two LU solves of the same well-conditioned system */
            aef_assert_close(A[i], Aref[i], 0.0, 1e-12 * scale);
        }
        for (i = 0; i < n; ++i) {
            for (k = 0; k < nv; ++k) {
                aef_assert_close(ssm.Bv[i * nv + k], Gref[(n + i) * nv + k],
                                 1e-12, 1e-15 * max_abs(Gref, (size_t)nx * nv));
            }
        }
        /* structured apply = dense product */
        {
            double x[NX], dx[NX], ref;
            for (i = 0; i < nx; ++i) {
                x[i] = uniform();
            }
            aef_ssm_apply(&ssm, c, x, NULL, dx);
            for (i = 0; i < nx; ++i) {
                ref = 0.0;
                for (k = 0; k < nx; ++k) {
                    ref += Aref[i * nx + k] * x[k];
                }
                aef_assert_close(dx[i], ref, 0.0, 1e-12 * scale * nx);
            }
        }
    }
}

static void test_matches_reference_assembly(void **state)
{
    double U, rho;
    (void)state;
    section(0.01);
    check_against_reference(&sec.model, 100.0, 1.225);
    assert_int_equal(aef_synth_build(&syn, 1), AEF_OK);
    aef_synth_condition(&U, &rho);
    check_against_reference(&syn.model, U, rho);
    check_against_reference(&syn.model, 3.0 * U, 0.4 * rho);
}

/* The right-hand side reproduces the joint force law of aefin/rt/df.h in
 * every region: f(eps) = k_region eps + f0. */
static void test_rhs_uses_force_law(void **state)
{
    static const double offsets[] = {0.0, 0.003};
    static const double preloads[] = {0.0, 40.0};
    double x[NX], dx[NX], ref[NX], v[AEF_MAX_FORCING], u[2] = {0.3, -0.2};
    size_t o, p;
    int trial;
    (void)state;
    section(0.01);
    for (o = 0; o < 2; ++o) {
        for (p = 0; p < 2; ++p) {
            sec.joint_offset[0] = offsets[o];
            sec.joint_preload[0] = preloads[p];
            sec.joint_k_gap[0] = 0.1 * sec.joint_k[0];
            assert_int_equal(aef_model_seal(&sec.model), AEF_OK);
            assert_int_equal(aef_ssm_build(&ssm, &sec.model, 120.0, 1.0), AEF_OK);
            for (trial = 0; trial < 30; ++trial) {
                aef_df_spring_t sp = {sec.joint_k[0], sec.joint_k_gap[0],
                                      sec.joint_delta[0], offsets[o],
                                      preloads[p]};
                double eps, f, k_lin;
                int region, regions[1];
                unsigned c, i, k;
                for (i = 0; i < ssm.nx; ++i) {
                    x[i] = 0.02 * uniform();
                }
                eps = aef_ssm_joint_eps(&ssm, 0, x);
                assert_int_equal(aef_df_force(&sp, eps, &f), AEF_OK);
                region = aef_ssm_region(&ssm, 0, eps);
                c = region != 0 ? 1u : 0u;
                k_lin = region != 0 ? sp.k : sp.k_gap;
                aef_ssm_rhs(&ssm, x, u, dx, regions);
                assert_int_equal(regions[0], region);
                assert_int_equal(aef_ref_state_matrix(&sec.model, 120.0, 1.0, c,
                                                      Aref, Gref), 0);
                v[0] = u[0];
                v[1] = u[1];
                v[2] = f - k_lin * eps; /* the constant part, from df.h */
                for (i = 0; i < ssm.nx; ++i) {
                    ref[i] = 0.0;
                    for (k = 0; k < ssm.nx; ++k) {
                        ref[i] += Aref[i * ssm.nx + k] * x[k];
                    }
                    for (k = 0; k < ssm.nv; ++k) {
                        ref[i] += Gref[i * ssm.nv + k] * v[k];
                    }
                    aef_assert_close(dx[i], ref[i], 1e-10, 1e-9);
                }
            }
        }
    }
}

/* Max real part of the linear section's eigenvalues at U* = U/(b w_a). */
static double growth(double ustar, double *freq)
{
    double wr[NX], wi[NX], best = -HUGE_VAL;
    unsigned i;
    assert_int_equal(aef_ssm_build(&ssm, &sec.model, ustar * 0.5 * 50.0, 1.225),
                     AEF_OK);
    assert_int_equal(aef_ssm_eigenvalues(&ssm, 0, wr, wi, work), AEF_OK);
    for (i = 0; i < ssm.nx; ++i) {
        if (wr[i] > best) {
            best = wr[i];
            *freq = fabs(wi[i]);
        }
    }
    return best;
}

static void test_section_flutter(void **state)
{
    /* Lee, Price & Wong (1999): U* = 6.2851, omega/omega_alpha = 0.5282
     * for this section with Jones' Wagner approximation; published to 5
     * and 4 significant digits, so half a unit of the last digit. */
    double lo = 5.0, hi = 7.0, f = 0.0;
    int i;
    (void)state;
    section(-1.0);
    assert_true(growth(lo, &f) < 0.0);
    assert_true(growth(hi, &f) > 0.0);
    for (i = 0; i < 60; ++i) {
        double mid = 0.5 * (lo + hi);
        if (growth(mid, &f) > 0.0) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    growth(hi, &f);
    print_message("flutter: U* = %.6f, omega/omega_alpha = %.6f\n", hi, f / 50.0);
    aef_assert_close(hi, 6.2851, 0.0, 5e-5);
    aef_assert_close(f / 50.0, 0.5282, 0.0, 5e-5);
    /* same flutter from the contact configuration of the freeplay section
     * (the joint spring equals the removed K_alpha) */
    section(0.01);
    {
        double wr[NX], wi[NX], m = -HUGE_VAL;
        unsigned k;
        assert_int_equal(aef_ssm_build(&ssm, &sec.model, hi * 25.0, 1.225), AEF_OK);
        assert_int_equal(aef_ssm_eigenvalues(&ssm, 1, wr, wi, work), AEF_OK);
        for (k = 0; k < ssm.nx; ++k) {
            m = fmax(m, wr[k]);
        }
        aef_assert_close(m, 0.0, 0.0, 1e-8);
    }
}

static void test_taylor_is_exact(void **state)
{
    double U, rho, x0[NX], x1[NX], ref[NX], g[NX], acc[AEF_MAX_DOFS];
    double v[AEF_MAX_FORCING] = {2.0, -1.0, 30.0}, wk[2 * NX];
    unsigned i, k, c;
    (void)state;
    assert_int_equal(aef_synth_build(&syn, 1), AEF_OK);
    aef_synth_condition(&U, &rho);
    assert_int_equal(aef_ssm_build(&ssm, &syn.model, U, rho), AEF_OK);
    for (c = 0; c < 2; ++c) {
        const double tau = 3e-3;
        unsigned m = (unsigned)ceil(aef_ssm_norm(&ssm, c, work) * tau / AEF_TAYLOR_THETA);
        for (i = 0; i < ssm.nx; ++i) {
            x0[i] = 0.01 * uniform();
        }
        aef_ssm_forcing(&ssm, v, acc);
        aef_ssm_taylor(&ssm, c, x0, acc, tau, m, x1, NULL, wk);
        assert_int_equal(aef_ref_state_matrix(&syn.model, U, rho, c, Aref, Gref), 0);
        for (i = 0; i < ssm.nx; ++i) {
            g[i] = 0.0;
            for (k = 0; k < ssm.nv; ++k) {
                g[i] += Gref[i * ssm.nv + k] * v[k];
            }
        }
        assert_int_equal(aef_ref_solution(Aref, ssm.nx, x0, g, tau, ref), 0);
        {
            double scale = max_abs(ref, ssm.nx);
            for (i = 0; i < ssm.nx; ++i) {
                /* eigenvector conditioning of the reference limits it */
                aef_assert_close(x1[i], ref[i], 0.0, 1e-9 * scale);
            }
        }
    }
}

static void test_build_errors(void **state)
{
    unsigned i;
    (void)state;
    section(0.01);
    assert_int_equal(aef_ssm_build(&ssm, &sec.model, 0.0, 1.0), AEF_ERR_RANGE);
    assert_int_equal(aef_ssm_build(&ssm, &sec.model, -5.0, 1.0), AEF_ERR_RANGE);
    assert_int_equal(aef_ssm_build(&ssm, &sec.model, 50.0, -1.0), AEF_ERR_RANGE);
    assert_int_equal(aef_ssm_build(&ssm, &sec.model, (double)NAN, 1.0),
                     AEF_ERR_NONFINITE);
    assert_int_equal(aef_ssm_build(&ssm, &sec.model, 50.0, (double)INFINITY),
                     AEF_ERR_NONFINITE);
    assert_int_equal(aef_ssm_build(NULL, &sec.model, 50.0, 1.0), AEF_ERR_NULL);
    assert_int_equal(aef_ssm_build(&ssm, &sec.model, 50.0, 0.0), AEF_OK); /* vacuum */
    /* apparent mass cancelling the structural mass: Mbar = 0 */
    for (i = 0; i < 4; ++i) {
        sec.A2[i] = sec.M[i] / (0.5 * 1.225 * 0.5 * 0.5);
    }
    assert_int_equal(aef_ssm_build(&ssm, &sec.model, 50.0, 1.225), AEF_ERR_CRC);
    assert_int_equal(aef_model_seal(&sec.model), AEF_OK);
    assert_int_equal(aef_ssm_build(&ssm, &sec.model, 50.0, 1.225), AEF_ERR_SINGULAR);
    /* nearly so: pivots spanning more than 1e13 */
    sec.A2[3] *= 1.0 - 1e-15;
    assert_int_equal(aef_model_seal(&sec.model), AEF_OK);
    assert_int_equal(aef_ssm_build(&ssm, &sec.model, 50.0, 1.225), AEF_ERR_SINGULAR);
    {
        double wr[NX], wi[NX];
        section(0.01);
        assert_int_equal(aef_ssm_build(&ssm, &sec.model, 50.0, 1.225), AEF_OK);
        assert_int_equal(aef_ssm_eigenvalues(&ssm, 2, wr, wi, work), AEF_ERR_RANGE);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_matches_reference_assembly),
        cmocka_unit_test(test_rhs_uses_force_law),
        cmocka_unit_test(test_section_flutter),
        cmocka_unit_test(test_taylor_is_exact),
        cmocka_unit_test(test_build_errors),
    };
    return cmocka_run_group_tests_name("ssm", tests, NULL, NULL);
}
