/* aefin offline: piecewise-smooth ODEs with CVODE (aefin/sim/ode.h). */
#include "aefin/sim/ode.h"

#include <stdint.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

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
    const aef_ode_t *sys = user;
    return sys->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), sys->user) == 0 ? 0
                                                                                         : -1;
}

static int roots(realtype t, N_Vector y, realtype *g, void *user)
{
    const aef_ode_t *sys = user;
    return sys->roots(t, N_VGetArrayPointer(y), g, sys->user) == 0 ? 0 : -1;
}

aef_status_t aef_ode_run(const aef_ode_t *sys, const double *x0, double t_end,
                         const aef_cvode_opts_t *o, aef_cvode_out_fn out, void *ctx,
                         aef_cvode_stats_t *stats)
{
    SUNContext sun = NULL;
    N_Vector y = NULL;
    SUNMatrix A = NULL;
    SUNLinearSolver LS = NULL;
    void *mem = NULL;
    aef_status_t st = AEF_ERR_NOCONV;
    realtype t = 0.0;
    long k, nout;
    unsigned i;
    if (sys == NULL || x0 == NULL || o == NULL || sys->rhs == NULL ||
        (sys->nroots > 0 && sys->roots == NULL)) {
        return AEF_ERR_NULL;
    }
    if (sys->nx == 0 || !(o->rtol > 0.0) || !(o->atol > 0.0) || !(o->dt_out > 0.0) ||
        !(t_end > 0.0) || o->max_steps < 1) {
        return AEF_ERR_RANGE;
    }
    if (SUNContext_Create(NULL, &sun) != 0) {
        return AEF_ERR_NOMEM;
    }
    y = N_VNew_Serial((sunindextype)sys->nx, sun);
    A = SUNDenseMatrix((sunindextype)sys->nx, (sunindextype)sys->nx, sun);
    mem = CVodeCreate(o->bdf ? CV_BDF : CV_ADAMS, sun);
    if (y == NULL || A == NULL || mem == NULL) {
        st = AEF_ERR_NOMEM;
        goto out;
    }
    for (i = 0; i < sys->nx; ++i) {
        NV_Ith_S(y, i) = x0[i];
    }
    LS = SUNLinSol_Dense(y, A, sun);
    if (LS == NULL || CVodeInit(mem, rhs, 0.0, y) != CV_SUCCESS ||
        CVodeSStolerances(mem, o->rtol, o->atol) != CV_SUCCESS ||
        CVodeSetUserData(mem, (void *)(uintptr_t)sys) != CV_SUCCESS ||
        CVodeSetLinearSolver(mem, LS, A) != CV_SUCCESS ||
        CVodeSetMaxNumSteps(mem, o->max_steps) != CV_SUCCESS ||
        (sys->nroots > 0 && CVodeRootInit(mem, (int)sys->nroots, roots) != CV_SUCCESS)) {
        goto out;
    }
    nout = (long)(t_end / o->dt_out + 0.5);
    for (k = 1; k <= nout; ++k) {
        realtype tout = (realtype)k * o->dt_out;
        for (;;) {
            int flag = CVode(mem, tout, y, &t, CV_NORMAL);
            if (flag == CV_ROOT_RETURN) {
                /* a switch: restart the multistep history here */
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
    return st;
}
