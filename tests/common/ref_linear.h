/*
 * Independent references for the runtime's linear algebra, built on LAPACK
 * (which the runtime does not use): the dense state matrix of a model at a
 * flight condition assembled from the DESIGN.md equations with dgesv, and
 * the exact solution of x' = A x + g by eigen-decomposition (dgeev, zgesv).
 */
#ifndef AEF_REF_LINEAR_H
#define AEF_REF_LINEAR_H

#include "aefin/rt/model.h"

/*
 * aef_ref_state_matrix: A (nx x nx) of the configuration `contacts`
 * (bit j: joint j in contact) and G (nx x nv), the state derivative per
 * unit forcing v = [u; f0]. Returns 0 on success.
 */
int aef_ref_state_matrix(const aef_model_t *m, double U, double rho,
                         unsigned contacts, double *A, double *G);

/*
 * aef_ref_solution: x(t) of x' = A x + g, x(0) = x0 (g may be NULL), by
 * A = V diag(lambda) V^-1. A must be diagonalizable and, when g is given,
 * nonsingular. Returns 0 on success.
 */
int aef_ref_solution(const double *A, unsigned n, const double *x0,
                     const double *g, double t, double *xt);

#endif /* AEF_REF_LINEAR_H */
