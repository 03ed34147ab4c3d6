/* aefin offline: CVODE reference simulation (aefin/cvode_sim.h). */
#include "aefin/cvode_sim.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "aefin/rt/ssm.h"

void aef_cvode_opts_default(aef_cvode_opts_t *o)
{
    o->rtol = 1e-10;
    o->atol = 1e-12;
    o->bdf = 0;
    o->dt_out = 1e-3;
    o->max_steps = 100000;
}

/* Add CVODE's counters to stats (CVodeReInit zeroes them). */
static void add_counts(void *mem, aef_cvode_stats_t *stats)
{
    long nst = 0, nfe = 0;
    if (stats != NULL) {
        CVodeGetNumSteps(mem, &nst);
        CVodeGetNumRhsEvals(mem, &nfe);
        stats->steps += nst;
        stats->rhs_evals += nfe;
    }
}

static int rhs(realtype t, N_Vector y, N_Vector ydot, void *user)
{
    (void)t;
    aef_ssm_rhs(user, N_VGetArrayPointer(y), NULL, N_VGetArrayPointer(ydot),
                NULL);
    return 0;
}

/* Two switching surfaces per joint: eps - offset - delta, + delta. */
static int roots(realtype t, N_Vector y, realtype *g, void *user)
{
    const aef_ssm_t *s = user;
    const double *x = N_VGetArrayPointer(y);
    unsigned j;
    (void)t;
    for (j = 0; j < s->nj; ++j) {
        double e = aef_ssm_joint_eps(s, j, x) - s->model->joint_offset[j];
        g[2 * j] = e - s->model->joint_delta[j];
        g[2 * j + 1] = e + s->model->joint_delta[j];
    }
    return 0;
}

aef_status_t aef_cvode_sim(const aef_model_t *model, double U, double rho,
                           const double *x0, double t_end,
                           const aef_cvode_opts_t *o, aef_cvode_out_fn out,
                           void *ctx, aef_cvode_stats_t *stats)
{
    aef_ssm_t *s = malloc(sizeof *s);
    SUNContext sun = NULL;
    N_Vector y = NULL;
    SUNMatrix A = NULL;
    SUNLinearSolver LS = NULL;
    void *mem = NULL;
    aef_status_t st = AEF_ERR_NOCONV;
    realtype t = 0.0;
    long k, nout;
    unsigned i;
    if (s == NULL) {
        return AEF_ERR_NOMEM;
    }
    if (model == NULL || x0 == NULL || o == NULL) {
        free(s);
        return AEF_ERR_NULL;
    }
    if (!(o->rtol > 0.0) || !(o->atol > 0.0) || !(o->dt_out > 0.0) ||
        !(t_end > 0.0) || o->max_steps < 1) {
        free(s);
        return AEF_ERR_RANGE;
    }
    st = aef_ssm_build(s, model, U, rho);
    if (st != AEF_OK) {
        free(s);
        return st;
    }
    st = AEF_ERR_NOCONV;
    if (SUNContext_Create(NULL, &sun) != 0) {
        free(s);
        return AEF_ERR_NOMEM;
    }
    y = N_VNew_Serial((sunindextype)s->nx, sun);
    A = SUNDenseMatrix((sunindextype)s->nx, (sunindextype)s->nx, sun);
    mem = CVodeCreate(o->bdf ? CV_BDF : CV_ADAMS, sun);
    if (y == NULL || A == NULL || mem == NULL) {
        st = AEF_ERR_NOMEM;
        goto out;
    }
    for (i = 0; i < s->nx; ++i) {
        NV_Ith_S(y, i) = x0[i];
    }
    LS = SUNLinSol_Dense(y, A, sun);
    if (LS == NULL || CVodeInit(mem, rhs, 0.0, y) != CV_SUCCESS ||
        CVodeSStolerances(mem, o->rtol, o->atol) != CV_SUCCESS ||
        CVodeSetUserData(mem, s) != CV_SUCCESS ||
        CVodeSetLinearSolver(mem, LS, A) != CV_SUCCESS ||
        CVodeSetMaxNumSteps(mem, o->max_steps) != CV_SUCCESS ||
        (s->nj > 0 && CVodeRootInit(mem, 2 * (int)s->nj, roots) != CV_SUCCESS)) {
        goto out;
    }
    nout = (long)(t_end / o->dt_out + 0.5);
    for (k = 1; k <= nout; ++k) {
        realtype tout = (realtype)k * o->dt_out;
        for (;;) {
            int flag = CVode(mem, tout, y, &t, CV_NORMAL);
            if (flag == CV_ROOT_RETURN) {
                /* a joint switches: restart the multistep history here */
                add_counts(mem, stats);
                if (stats != NULL) {
                    ++stats->roots;
                    ++stats->restarts;
                }
                if (CVodeReInit(mem, t, y) != CV_SUCCESS) {
                    goto out;
                }
                continue;
            }
            if (flag < 0) {
                goto out;
            }
            break;
        }
        if (out != NULL && out(t, N_VGetArrayPointer(y), ctx) != 0) {
            break;
        }
    }
    add_counts(mem, stats);
    st = AEF_OK;
out:
    CVodeFree(&mem);
    SUNLinSolFree(LS);
    SUNMatDestroy(A);
    N_VDestroy(y);
    SUNContext_Free(&sun);
    free(s);
    return st;
}
