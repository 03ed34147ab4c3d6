/* tests/unit/test_sim_matvec.c in the float build (-DAEF_REAL_FLOAT): the
 * float kernels (two blocks at once, 20 rows at once) against the plain
 * definition, bit for bit. */
#include "../unit/test_sim_matvec.c"
