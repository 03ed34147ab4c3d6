/*
 * aefin runtime: the parts of the real-time integrator (aefin/rt/sim.h)
 * that its three sources share: the step grid's precomputation
 * (src/rt/sim_grid.c), the switch step (src/rt/sim_switch.c) and the
 * kernels of the step (src/rt/sim.c). Applications use sim.h; these are
 * for the integrator and its tests. None of them checks its arguments:
 * callers are the validated paths of sim.h.
 */
#ifndef AEFIN_RT_SIM_PARTS_H
#define AEFIN_RT_SIM_PARTS_H

#include "aefin/rt/sim.h"

#ifdef __cplusplus
extern "C" {
#endif

/* aef_sim_inv[q - 1] = 1 / q, q = 1..AEF_SIM_INV_LEN (the Taylor series'
 * coefficients). */
#define AEF_SIM_INV_LEN 64
#if AEF_SIM_MAX_TERMS + 1 > AEF_SIM_INV_LEN
#error "aefin: AEF_SIM_MAX_TERMS too large for the table of reciprocals"
#endif
extern const aef_real_t aef_sim_inv[AEF_SIM_INV_LEN];

/*
 * aef_sim_grid_begin: start a preparation of (U, rho, mach, h) into bank
 * `bank` of sim (its model checked): statuses of aef_ssm_begin and of
 * aef_schedule_locate (a simulator of one table: AEF_ERR_RANGE for another
 * Mach than the table's), AEF_ERR_RANGE for h <= 0, AEF_ERR_NONFINITE. aef_sim_grid_run: units of it until budget
 * multiply-adds are spent (the last may pass it by AEF_SIM_UNIT_MAX); *done
 * = 1 when the bank is complete. AEF_ERR_RANGE when none is in progress,
 * or the status it failed with (AEF_ERR_SINGULAR, AEF_ERR_RANGE for a step
 * too long for the grid). Work as in sim.h.
 */
aef_status_t aef_sim_grid_begin(aef_sim_t *sim, unsigned bank, aef_real_t U,
                                aef_real_t rho, aef_real_t mach, aef_real_t h);
aef_status_t aef_sim_grid_run(aef_sim_t *sim, unsigned long budget, int *done);

/* The state (AEF_SIM_X) and the buffer the step writes the next one to
 * (AEF_SIM_XNEXT) before it flips sim->xi. */
#define AEF_SIM_X(sim) ((sim)->xs[(sim)->xi])
#define AEF_SIM_XNEXT(sim) ((sim)->xs[1u - (sim)->xi])
/* The joints' displacements and rates at AEF_SIM_X, flipped with it. */
#define AEF_SIM_JEPS(sim) ((sim)->jeps[(sim)->xi])
#define AEF_SIM_JRATE(sim) ((sim)->jrate[(sim)->xi])

/*
 * aef_sim_switch_step: the step from AEF_SIM_X(sim) in configuration
 * sim->region with inputs u (nu entries or NULL), where the prediction
 * found a switch: the end state goes to AEF_SIM_XNEXT(sim), the regions to
 * sim->region, sim->v is left with the forcing of u and the last regions.
 * Adds its multiply-adds to sim->ops_last.
 */
void aef_sim_switch_step(aef_sim_t *sim, const aef_real_t *u);

/*
 * aef_sim_matvec: y = P [x; v] for a matrix P of `rows` rows and nx + nv
 * columns in the blocked layout of sim.h (a transition: rows = nx; a row
 * set). Returns the sum of y's entries, which is not finite when some
 * entry is not (or they overflow).
 */
aef_real_t aef_sim_matvec(const aef_real_t *p, unsigned rows, unsigned nx, unsigned nv,
                      const aef_real_t *x, const aef_real_t *v, aef_real_t *y);

/* aef_sim_blk: index of element (r, k) in the blocked layout of a matrix
 * with `cols` columns. */
static inline size_t aef_sim_blk(unsigned r, unsigned k, unsigned cols)
{
    return (size_t)(r / AEF_SIM_BLOCK) * cols * AEF_SIM_BLOCK +
           (size_t)k * AEF_SIM_BLOCK + r % AEF_SIM_BLOCK;
}

/* aef_sim_forcing: v = [u (nu, NULL for zero); f0_j(regions[j]) (nj)]
 * from the table sim->f0 (made at init: the constants depend on the model
 * alone). */
void aef_sim_forcing(const aef_sim_t *sim, const aef_real_t *u, const int *regions,
                     aef_real_t *v);

/*
 * aef_sim_grazes: does the cubic Hermite interpolant of a joint's
 * displacement y (relative to the gap centre: values y0, y1, rates d0, d1
 * over a time len) leave region r (|y| <= delta for r = 0, y >= delta for
 * r > 0, y <= -delta for r < 0) at an interior extremum?
 */
int aef_sim_grazes(aef_real_t y0, aef_real_t d0, aef_real_t y1, aef_real_t d1, aef_real_t len,
                   aef_real_t delta, int r);

#ifdef __cplusplus
}
#endif

#endif /* AEFIN_RT_SIM_PARTS_H */
