/*
 * Tests of `aefin rfa` and `aefin tables` (tools/cmd_rfa.c, cmd_tables.c)
 * on the bundled fin and the Goland wing, run as a user would:
 * - the fit error against lags: minimum-state with 4 to 8 lags within 1 %
 *   (normalized maximum), with far fewer states than Roger for it;
 * - the whole chain: the emitted table's own state space (the runtime's
 *   matrices, every joint in contact) flutters within 1 % of the flutter
 *   stage's p-k on the GAF table, on the fin with its root spring, on the
 *   fin held by the actuator's drive train (against the iterative v-g with
 *   the train's dynamic stiffness) and on the Goland wing;
 * - identical inputs give byte-identical tables; the C source compiles
 *   with the runtime's flags and gives the blob's state space bit for bit.
 * Argument (test_cmd_rfa.args): the built aefin.
 */
#include "aef_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "aefin/io/csv.h"
#include "csv_cell.h"
#include "aefin/flutter/model_flutter.h"
#include "aefin/rt/model.h"
#include "aefin/io/table.h"
#include "case_variant.h"

static const char *aefin;
static char dir[64];

/* The blob at path viewed (its buffer the caller's to free) and its
 * state space's flutter point at rho. */
static void blob_flutter(const char *path, double rho, double umax, double *U, double *w,
                         aef_model_t *m, void **buf)
{
    assert_int_equal(aef_table_read_blob(path, buf, m), AEF_OK);
    assert_int_equal(aef_model_flutter(m, rho, umax / 400.0, umax, 400, U, w), AEF_OK);
}

static int run(const char *fmt, const char *a1, const char *a2, const char *a3, const char *a4)
{
    char args[1024], out[16384];
    snprintf(args, sizeof args, fmt, a1, a2, a3, a4);
    return aef_test_run(aefin, args, out, sizeof out);
}

static int setup(void **state)
{
    (void)state;
    strcpy(dir, "/tmp/aef_cmd_rfa_XXXXXX");
    if (mkdtemp(dir) == NULL) {
        return 1;
    }
    return run("--quiet modes data/fin/fin.ini -o %s/modes", dir, "", "", "") != 0 ||
           run("--quiet aero data/fin/fin.ini --modes %s/modes/fm_basis.bin -o %s/aero", dir, dir,
               "", "") != 0 ||
           run("--quiet flutter data/fin/fin.ini --modes %s/modes/fm_basis.bin --gaf "
               "%s/aero/gaf.bin --dyn-model -o %s/flutter",
               dir, dir, dir, "") != 0;
}

static int teardown(void **state)
{
    char cmd[96];
    (void)state;
    snprintf(cmd, sizeof cmd, "rm -r %s", dir);
    return system(cmd) != 0;
}

/* The bundled case's [sensors] in table m (na extra DOFs: the motor's with
 * the drive train): three accelerometers, the encoder, the motor (drive
 * train only) and the joint, in that order; the angles' rows are the
 * table's own root and joint rows, the motor's picks theta_m. */
static void check_sensors(const aef_model_t *m, const char *tab)
{
    const unsigned n = m->nm + m->na, ny = m->na > 0 ? 6u : 5u;
    char path[600];
    unsigned i, k;
    assert_int_equal(m->n_y, ny);
    for (i = 0; i < 3; ++i) {
        double norm = 0.0;
        assert_true(m->sensor_kind[i] == AEF_SENSOR_ACCEL);
        for (k = 0; k < n; ++k) {
            norm += fabs(m->sensor_row[i * n + k]);
        }
        assert_true(norm > 0.0);
        for (k = m->nm; k < n; ++k) {
            assert_true(m->sensor_row[i * n + k] == 0.0); /* no motion of the train */
        }
    }
    assert_true(m->sensor_kind[3] == AEF_SENSOR_POSITION);
    assert_memory_equal(m->sensor_row + 3 * n, m->root_row, n * sizeof(double));
    if (m->na > 0) {
        assert_true(m->sensor_kind[4] == AEF_SENSOR_POSITION &&
                    m->sensor_row[4 * n + m->nm] == 1.0);
    }
    assert_true(m->sensor_kind[ny - 1] == AEF_SENSOR_ESTIMATE);
    assert_memory_equal(m->sensor_row + (ny - 1) * n, m->joint_c, n * sizeof(double));
    snprintf(path, sizeof path, "%s/sensors.csv", tab);
    {
        /* its text: the header, then one line per output, named */
        FILE *fp = fopen(path, "r");
        char line[256];
        unsigned rows = 0;
        assert_non_null(fp);
        while (fgets(line, sizeof line, fp) != NULL) {
            rows += line[0] >= '0' && line[0] <= '9';
        }
        fclose(fp);
        assert_int_equal(rows, ny);
    }
}

static void test_fin(void **state)
{
    char path[160], cv[64], p2[160], cmd[1024];
    double U, w, upk, fpk, uit, fit_;
    unsigned r, ms_states = 0, roger_states = 0;
    aef_model_t m;
    void *buf;
    (void)state;
    /* lags 1..8 */
    aef_test_case_variant(NULL, "[rfa]\nmax_lags = 8\n", cv);
    assert_int_equal(run("rfa %s --gaf %s/aero/gaf.bin -o %s/rfa8", cv, dir, dir, ""), 0);
    unlink(cv);
    snprintf(path, sizeof path, "%s/rfa8/rfa_errors.csv", dir);
    for (r = 0; r < 16; ++r) {
        const int ms = aef_test_csv_cell(path, "method", r) == 2.0;
        const double lags = aef_test_csv_cell(path, "lags", r), e = aef_test_csv_cell(path, "err_max", r);
        print_message("%-13s %2.0f lags, %2.0f states: normalized max error %.4f\n",
                      ms ? "minimum-state" : "Roger", lags, aef_test_csv_cell(path, "states", r), e);
        if (ms && lags >= 4.0) {
            assert_true(e < 0.01); /* the 1 % for 4 to 8 lags */
        }
        if (e < 0.01 && (ms ? ms_states : roger_states) == 0) {
            *(ms ? &ms_states : &roger_states) = (unsigned)aef_test_csv_cell(path, "states", r);
        }
    }
    print_message("states for 1 %%: minimum-state %u, Roger %u\n", ms_states, roger_states);
    assert_true(ms_states > 0 && roger_states > 3 * ms_states);

    /* the default fit (within 1 %, at most 6 lag states) and its table */
    assert_int_equal(run("--quiet rfa data/fin/fin.ini --gaf %s/aero/gaf.bin -o %s/rfa", dir, dir,
                         "", ""),
                     0);
    assert_int_equal(run("--quiet tables data/fin/fin.ini --modes %s/modes/fm_basis.bin --rfa "
                         "%s/rfa/rfa.bin -o %s/tab",
                         dir, dir, dir, ""),
                     0);
    snprintf(path, sizeof path, "%s/flutter/flutter.csv", dir);
    upk = aef_test_csv_cell(path, "U", 1);
    fpk = aef_test_csv_cell(path, "f", 1);
    uit = aef_test_csv_cell(path, "U", 2);
    fit_ = aef_test_csv_cell(path, "f", 2);
    snprintf(path, sizeof path, "%s/tab/model.blob", dir);
    blob_flutter(path, 1.206, 2000.0, &U, &w, &m, &buf);
    print_message("root spring: table's state space %.2f m/s %.2f Hz, p-k %.2f m/s %.2f Hz "
                  "(%+.2f %%, %+.2f %%)\n",
                  U, w / 6.283185307179586, upk, fpk, 100.0 * (U / upk - 1.0),
                  100.0 * (w / 6.283185307179586 / fpk - 1.0));
    aef_assert_close(U, upk, 0.01, 0.0); /* the 1 % */
    aef_assert_close(w / 6.283185307179586, fpk, 0.01, 0.0);
    assert_true(m.nj == 1 && m.na == 0 && m.nl <= AEF_MAX_LAGS);
    snprintf(path, sizeof path, "%s/tab", dir);
    check_sensors(&m, path);
    {
        unsigned i, nz = 0;
        for (i = 0; i < AEF_INPUT_HASH_LEN; ++i) {
            nz += m.input_hash[i] != 0;
        }
        assert_true(nz > 0);
    }
    free(buf);
    /* held by the drive train: against the iterative v-g with its dynamic
     * stiffness (aefin flutter --dyn-model) */
    assert_int_equal(run("--quiet tables data/fin/fin.ini --modes %s/modes/fm_basis.bin --rfa "
                         "%s/rfa/rfa.bin --actuator -o %s/taba",
                         dir, dir, dir, ""),
                     0);
    snprintf(path, sizeof path, "%s/taba/model.blob", dir);
    blob_flutter(path, 1.206, 2000.0, &U, &w, &m, &buf);
    print_message("drive train: table's state space %.2f m/s %.2f Hz, iterative v-g %.2f m/s "
                  "%.2f Hz (%+.2f %%, %+.2f %%)\n",
                  U, w / 6.283185307179586, uit, fit_, 100.0 * (U / uit - 1.0),
                  100.0 * (w / 6.283185307179586 / fit_ - 1.0));
    aef_assert_close(U, uit, 0.01, 0.0);
    aef_assert_close(w / 6.283185307179586, fit_, 0.01, 0.0);
    assert_true(m.nj == 1 && m.na == 2);
    snprintf(path, sizeof path, "%s/taba", dir);
    check_sensors(&m, path);
    free(buf);
    /* an accelerometer off the fin: its line and key named */
    {
        char var[64], args[1024], out[4096];
        aef_test_case_variant("accel.lower", "accel.lower  = 300 mm, 70 mm", var);
        snprintf(args, sizeof args,
                 "tables %s --modes %s/modes/fm_basis.bin --rfa %s/rfa/rfa.bin -o %s/bad", var,
                 dir, dir, dir);
        assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 1);
        if (strstr(out, "[sensors] accel.lower: (0.3, 0.07) m is off the fin") == NULL) {
            print_error("got: %s\n", out);
            fail();
        }
        unlink(var);
    }
    /* identical inputs, identical tables */
    assert_int_equal(run("--quiet tables data/fin/fin.ini --modes %s/modes/fm_basis.bin --rfa "
                         "%s/rfa/rfa.bin -o %s/tab2",
                         dir, dir, dir, ""),
                     0);
    snprintf(cmd, sizeof cmd, "cmp -s %s/tab/model.blob %s/tab2/model.blob && cmp -s "
                              "%s/tab/model.c %s/tab2/model.c",
             dir, dir, dir, dir);
    assert_int_equal(system(cmd), 0);
    /* the C source with the runtime's flags: the blob's state space */
    snprintf(p2, sizeof p2, "%s/check", dir);
    snprintf(cmd, sizeof cmd,
             "cc -std=c99 -pedantic -Wall -Wextra -Werror -Wconversion -Wdouble-promotion "
             "-Wshadow -Wvla -Wcast-qual -Iinclude -I%s/tab %s/tab/model.c tests/gen/table_check.c "
             "src/rt/*.c -lm -o %s && %s %s/tab/model.blob",
             dir, dir, p2, p2, dir);
    assert_int_equal(system(cmd), 0);
}

static void test_goland(void **state)
{
    /* strip theory on the beam (data/validation/goland.ini), the fit, the
     * table (no joint) and its state space against p-k */
    char path[160];
    double U, w;
    aef_model_t m;
    void *buf;
    (void)state;
    assert_int_equal(run("--quiet modes data/validation/goland.ini -o %s/gl/modes", dir, "", "", ""),
                     0);
    assert_int_equal(run("--quiet aero data/validation/goland.ini --modes %s/gl/modes/modes.bin -o "
                         "%s/gl/aero",
                         dir, dir, "", ""),
                     0);
    assert_int_equal(run("--quiet flutter data/validation/goland.ini --modes %s/gl/modes/modes.bin "
                         "--gaf %s/gl/aero/gaf.bin -o %s/gl/flutter",
                         dir, dir, dir, ""),
                     0);
    assert_int_equal(run("--quiet rfa data/validation/goland.ini --gaf %s/gl/aero/gaf.bin -o "
                         "%s/gl/rfa",
                         dir, dir, "", ""),
                     0);
    assert_int_equal(run("--quiet tables data/validation/goland.ini --modes %s/gl/modes/modes.bin "
                         "--rfa %s/gl/rfa/rfa.bin -o %s/gl/tab",
                         dir, dir, dir, ""),
                     0);
    snprintf(path, sizeof path, "%s/gl/tab/model.blob", dir);
    blob_flutter(path, 1.225, 250.0, &U, &w, &m, &buf);
    assert_true(m.nj == 0);
    free(buf);
    snprintf(path, sizeof path, "%s/gl/flutter/flutter.csv", dir);
    print_message("Goland: table's state space %.2f m/s %.2f rad/s, p-k %.2f m/s %.2f rad/s\n", U,
                  w, aef_test_csv_cell(path, "U", 1), 6.283185307179586 * aef_test_csv_cell(path, "f", 1));
    aef_assert_close(U, aef_test_csv_cell(path, "U", 1), 0.01, 0.0);
    aef_assert_close(w, 6.283185307179586 * aef_test_csv_cell(path, "f", 1), 0.01, 0.0);
}

static void test_errors(void **state)
{
    char out[4096], args[512];
    (void)state;
    assert_int_equal(aef_test_run(aefin, "rfa", out, sizeof out), 2);
    assert_int_equal(aef_test_run(aefin, "rfa data/fin/fin.ini --gaf /nonexistent/g.bin", out,
                                  sizeof out),
                     1);
    assert_non_null(strstr(out, "run aefin aero first"));
    assert_int_equal(aef_test_run(aefin, "tables data/fin/fin.ini --actuator --freeplay 1 mrad",
                                  out, sizeof out),
                     2);
    snprintf(args, sizeof args, "tables data/fin/fin.ini --modes %s/modes/fm_basis.bin --rfa "
                                "/nonexistent/r.bin", dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 1);
    assert_non_null(strstr(out, "cannot read an input"));
    {
        char cv[64];
        aef_test_case_variant(NULL, "[rfa]\na2 = maybe\n", cv);
        snprintf(args, sizeof args, "rfa %s --gaf %s/aero/gaf.bin", cv, dir);
        assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 1);
        assert_non_null(strstr(out, "[rfa] a2: 'maybe' is not free, zero or apparent"));
        unlink(cv);
        aef_test_case_variant(NULL, "[rfa]\nlags = 2.5\n", cv);
        snprintf(args, sizeof args, "rfa %s --gaf %s/aero/gaf.bin", cv, dir);
        assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 1);
        assert_non_null(strstr(out, "[rfa] lags: must be a whole number"));
        unlink(cv);
    }
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fin),
        cmocka_unit_test(test_goland),
        cmocka_unit_test(test_errors),
    };
    if (argc != 2) {
        fprintf(stderr, "usage: %s PATH-TO-AEFIN\n", argv[0]);
        return 2;
    }
    aefin = argv[1];
    return cmocka_run_group_tests_name("cmd_rfa", tests, setup, teardown);
}
