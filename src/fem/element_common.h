/* aefin offline, FE elements: shared private helpers (not installed). */
#ifndef AEFIN_FEM_ELEMENT_COMMON_H
#define AEFIN_FEM_ELEMENT_COMMON_H

/*
 * k_global = T^T k_local T for an element of `nodes` nodes with 6 DOFs
 * each, T = diag(R, R, ..., R) and R (3 x 3, rows = local axes in global
 * coordinates). In place on the (6 nodes)^2 row-major matrix.
 */
void aef_fem_rotate(double *k, unsigned nodes, const double r[3][3]);

#endif /* AEFIN_FEM_ELEMENT_COMMON_H */
