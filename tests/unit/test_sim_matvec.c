/*
 * The step's blocked product (aef_sim_matvec, sim_parts.h) against the
 * plain definition: y_r = sum over the columns of P[r][k] [x; v]_k, each
 * row summed from column 0 up with AEF_MAC, as sim.h promises. The kernel
 * takes its rows by blocks of 8, a last block of at most 4 rows as 4, and
 * in float two or two and a half blocks at once; whatever the path, each
 * row is the same sequence of operations, so the results must be equal to
 * the last bit, not only close. Checked for every row count from 1 to 41
 * (every path and every partial block) and input widths around the
 * kernel's four-column passes, and the returned sum's finiteness with an
 * infinite input.
 *
 * One source for both real types: tests/unit_f32/test_sim_matvec_f32.c
 * includes it in the float build.
 */
#include "aef_test.h"

#include <math.h>
#include <string.h>

#include "aefin/rt/sim_parts.h"

#define MAXR 41
#define MAXC 12

static aef_real_t blocked[AEF_SIM_PAD(MAXR) * MAXC];
static aef_real_t dense[MAXR][MAXC];

/* a deterministic value in (-1, 1) with a full mantissa */
static aef_real_t value(unsigned r, unsigned k, unsigned salt)
{
    const double a = sin(1.0 + 0.7311 * r + 1.9173 * k + 0.37 * salt);
    return (aef_real_t)(a * 0.999);
}

static void fill(unsigned rows, unsigned cols)
{
    unsigned r, k;
    memset(blocked, 0, sizeof blocked);
    for (r = 0; r < rows; ++r) {
        for (k = 0; k < cols; ++k) {
            dense[r][k] = value(r, k, 0);
            blocked[aef_sim_blk(r, k, cols)] = dense[r][k];
        }
    }
}

static void test_matches_definition(void **state)
{
    aef_real_t x[MAXC], y[MAXR + 8];
    unsigned rows, nx, nv, r, k, cases = 0;
    (void)state;
    for (nx = 1; nx + 2 <= MAXC; ++nx) {
        for (nv = 0; nv <= 2; ++nv) {
            const unsigned cols = nx + nv;
            for (k = 0; k < cols; ++k) {
                x[k] = value(k, 3, 1);
            }
            for (rows = 1; rows <= MAXR; ++rows) {
                aef_real_t total;
                fill(rows, cols);
                memset(y, 0, sizeof y);
                total = aef_sim_matvec(blocked, rows, nx, nv, x, x + nx, y);
                for (r = 0; r < rows; ++r) {
                    aef_real_t e = AEF_R(0.0);
                    for (k = 0; k < cols; ++k) {
                        e = AEF_MAC(e, dense[r][k], x[k]);
                    }
                    if (memcmp(&e, &y[r], sizeof e) != 0) {
                        fail_msg("rows %u, nx %u, nv %u: row %u is %.9g, its definition %.9g",
                                 rows, nx, nv, r, (double)y[r], (double)e);
                    }
                }
                for (r = rows; r < MAXR + 8; ++r) {
                    assert_true(y[r] == AEF_R(0.0)); /* nothing past the rows */
                }
                assert_true(isfinite(total));
                ++cases;
            }
        }
    }
    assert_int_equal(cases, (MAXC - 2) * 3 * MAXR);
}

static void test_sum_flags_overflow(void **state)
{
    aef_real_t x[8], y[MAXR];
    unsigned rows, k;
    (void)state;
    for (rows = 1; rows <= MAXR; rows += 3) {
        fill(rows, 8);
        for (k = 0; k < 8; ++k) {
            x[k] = value(k, 1, 2);
        }
        x[5] = (aef_real_t)INFINITY;
        assert_false(isfinite(aef_sim_matvec(blocked, rows, 6, 2, x, x + 6, y)));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_matches_definition),
        cmocka_unit_test(test_sum_flags_overflow),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
