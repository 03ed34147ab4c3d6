/* aefin offline, FE elements: local-to-global rotation of element matrices. */
#include <stdlib.h>
#include <string.h>

#include "element_common.h"

void aef_fem_rotate(double *k, unsigned nodes, const double r[3][3])
{
    const unsigned n = 6 * nodes;
    unsigned bi, bj, i, j, a, b;
    /* blockwise: K_IJ (3 x 3 blocks) <- R^T K_IJ R */
    for (bi = 0; bi < 2 * nodes; ++bi) {
        for (bj = 0; bj < 2 * nodes; ++bj) {
            double blk[3][3], tmp[3][3];
            for (i = 0; i < 3; ++i) {
                for (j = 0; j < 3; ++j) {
                    blk[i][j] = k[(3 * bi + i) * n + 3 * bj + j];
                }
            }
            for (i = 0; i < 3; ++i) { /* tmp = blk R */
                for (j = 0; j < 3; ++j) {
                    double s = 0.0;
                    for (a = 0; a < 3; ++a) {
                        s += blk[i][a] * r[a][j];
                    }
                    tmp[i][j] = s;
                }
            }
            for (i = 0; i < 3; ++i) { /* R^T tmp */
                for (j = 0; j < 3; ++j) {
                    double s = 0.0;
                    for (b = 0; b < 3; ++b) {
                        s += r[b][i] * tmp[b][j];
                    }
                    k[(3 * bi + i) * n + 3 * bj + j] = s;
                }
            }
        }
    }
}
