/*
 * Tests of `aefin flutter` and `aefin lco` (tools/cmd_flutter.c,
 * cmd_lco.c) run as a user would on the bundled fin: the k-method and p-k
 * agree at the flutter point (the 0.5 %); the iterative v-g with a
 * frequency-independent table (K_theta at every frequency) gives the plain
 * v-g's point exactly, in one iteration; the actuator's drive-train model
 * (--dyn-model) raises it; the root-stiffness sweep passes
 * through it at K/K_theta = 1; the user's CSV matrices give what the modes
 * file gives; the LCO branch with K_theta lies below the linear flutter
 * speed and tends to it at large amplitude (the paper's Fig. 10a); the
 * Goland wing through modes, strip-theory aero and flutter; and the errors
 * a user meets.
 * Argument (test_cmd_flutter.args): the built aefin.
 */
#include "aef_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "aefin/io/csv.h"
#include "csv_cell.h"
#include "aefin/io/modes_file.h"
#include "case_variant.h"

static const char *aefin;
static char dir[64];

static int setup(void **state)
{
    char args[320], out[8192];
    (void)state;
    strcpy(dir, "/tmp/aef_cmd_flutter_XXXXXX");
    if (mkdtemp(dir) == NULL) {
        return 1;
    }
    snprintf(args, sizeof args, "--quiet modes data/fin/fin.ini -o %s/modes", dir);
    if (aef_test_run(aefin, args, out, sizeof out) != 0) {
        return 1;
    }
    snprintf(args, sizeof args,
             "--quiet aero data/fin/fin.ini --modes %s/modes/fm_basis.bin -o %s/aero", dir, dir);
    return aef_test_run(aefin, args, out, sizeof out) != 0;
}

static int teardown(void **state)
{
    char cmd[96];
    (void)state;
    snprintf(cmd, sizeof cmd, "rm -r %s", dir);
    return system(cmd) != 0;
}

/* The modes file's generalized matrices as the user's CSV (row, col, M,
 * K), with a root spring k_root (N m/rad) added into K along the root row. */
static void write_structure(const char *path, const aef_modes_file_t *mf, double k_root)
{
    unsigned a, b;
    FILE *fp = fopen(path, "w");
    assert_non_null(fp);
    fputs("# generalized matrices\nrow,col,M,K\n", fp);
    for (a = 0; a < mf->nm; ++a) {
        for (b = 0; b < mf->nm; ++b) {
            fprintf(fp, "%u,%u,%.17g,%.17g\n", a + 1, b + 1, mf->Mg[a * mf->nm + b],
                    mf->Kg[a * mf->nm + b] + k_root * mf->phi_r[a] * mf->phi_r[b]);
        }
    }
    assert_int_equal(fclose(fp), 0);
}

static void test_flutter(void **state)
{
    char args[1024], out[16384], path[160], dyn[160];
    static const char *const files[] = {"vg.csv", "pk.csv", "flutter.csv", "root_sweep.csv",
                                        "flutter_mode.csv"};
    double uk, fk, up, fpk, u3, f3;
    unsigned i;
    FILE *fp;
    (void)state;
    /* a constant dynamic-stiffness table: K_theta (4.9 kN m/rad, no loss) */
    snprintf(dyn, sizeof dyn, "%s/constant.csv", dir);
    fp = fopen(dyn, "w");
    assert_non_null(fp);
    fputs("f,K_re,K_im\n1,4900,0\n10000,4900,0\n", fp);
    fclose(fp);
    snprintf(args, sizeof args,
             "flutter data/fin/fin.ini --modes %s/modes/fm_basis.bin --gaf %s/aero/gaf.bin "
             "--dyn %s -o %s/fl",
             dir, dir, dyn, dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    assert_non_null(strstr(out, "k-method: flutter at"));
    for (i = 0; i < 5; ++i) {
        snprintf(path, sizeof path, "%s/fl/%s", dir, files[i]);
        assert_int_equal(access(path, R_OK), 0);
    }
    snprintf(path, sizeof path, "%s/fl/flutter.csv", dir);
    uk = aef_test_csv_cell(path, "U", 0);
    fk = aef_test_csv_cell(path, "f", 0);
    up = aef_test_csv_cell(path, "U", 1);
    fpk = aef_test_csv_cell(path, "f", 1);
    u3 = aef_test_csv_cell(path, "U", 2);
    f3 = aef_test_csv_cell(path, "f", 2);
    print_message("aefin flutter, bundled fin: k-method %.2f m/s %.2f Hz, p-k %.2f m/s %.2f Hz\n",
                  uk, fk, up, fpk);
    /* the 0.5 % between the methods */
    aef_assert_close(up, uk, 0.005, 0.0);
    aef_assert_close(fpk, fk, 0.005, 0.0);
    /* coalescence of the fold and pitch modes near 134 Hz (the bundled
     * fin's design point, data/fin/README.md) */
    assert_true(fk > 100.0 && fk < 170.0);
    /* the flutter mode's make-up: its in-vacuo modes are the FM basis's
     * modes with the root spring (aefin modes's frequencies, from its own
     * eigensolution), both shares sum to one, and the fold and the pitch
     * modes carry the motion (README: 68 % and 28 % of its kinetic energy) */
    {
        char fq[160], fm[160];
        double sk = 0.0, se = 0.0;
        snprintf(fm, sizeof fm, "%s/fl/flutter_mode.csv", dir);
        snprintf(fq, sizeof fq, "%s/modes/frequencies.csv", dir);
        assert_int_equal(aef_test_csv_rows(fm), 8);
        for (i = 0; i < 8; ++i) {
            sk += aef_test_csv_cell(fm, "share", i);
            se += aef_test_csv_cell(fm, "strain", i);
        }
        aef_assert_close(sk, 1.0, 1e-12, 0.0);
        aef_assert_close(se, 1.0, 1e-12, 0.0);
        for (i = 0; i < 6; ++i) { /* two eigensolvers of the same problem */
            aef_assert_close(aef_test_csv_cell(fm, "f", i),
                             aef_test_csv_cell(fq, "freq_fm", i), 1e-8, 0.0);
        }
        assert_true(aef_test_csv_cell(fm, "share", 0) + aef_test_csv_cell(fm, "share", 1) >
                    0.9);
    }
    /* the GAFs given in their CSV form (the aero stage's gaf.csv, as a user
     * would bring them): the same flutter points to the bit (17 digits) */
    {
        char p2[160];
        snprintf(args, sizeof args,
                 "--quiet flutter data/fin/fin.ini --modes %s/modes/fm_basis.bin --gaf "
                 "%s/aero/gaf.csv --dyn %s -o %s/fl_csv",
                 dir, dir, dyn, dir);
        assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
        snprintf(p2, sizeof p2, "%s/fl_csv/flutter.csv", dir);
        for (i = 0; i < 3; ++i) {
            assert_true(aef_test_csv_cell(p2, "U", i) == aef_test_csv_cell(path, "U", i));
            assert_true(aef_test_csv_cell(p2, "f", i) == aef_test_csv_cell(path, "f", i));
        }
    }
    /* a frequency-independent root: the plain result exactly, one iteration */
    assert_true(u3 == uk && f3 == fk);
    assert_true(aef_test_csv_cell(path, "iterations", 2) == 1.0);
    /* the root sweep: ratio 1 is K_theta's flutter; stiffer, later */
    snprintf(path, sizeof path, "%s/fl/root_sweep.csv", dir);
    assert_int_equal(aef_test_csv_rows(path), 31);
    assert_true(aef_test_csv_cell(path, "ratio", 10) == 1.0);
    aef_assert_close(aef_test_csv_cell(path, "U", 10), uk, 1e-12, 0.0);
    assert_true(aef_test_csv_cell(path, "U", 30) > uk && aef_test_csv_cell(path, "U", 5) < uk);
    /* the bundled actuator's drive-train model at the root (--dyn-model):
     * stiffer than K_theta near the flutter frequency (between its zero
     * and pole, data/fin/README.md): later flutter, converged */
    snprintf(args, sizeof args,
             "flutter data/fin/fin.ini --modes %s/modes/fm_basis.bin --gaf %s/aero/gaf.bin "
             "--dyn-model -o %s/flm",
             dir, dir, dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    assert_non_null(strstr(out, "iterative v-g with the dynamic stiffness:"));
    snprintf(path, sizeof path, "%s/flm/flutter.csv", dir);
    assert_true(aef_test_csv_cell(path, "status", 2) == 0.0 && aef_test_csv_cell(path, "U", 2) > uk);
    print_message("with the actuator model: %.2f m/s %.2f Hz after %g iterations\n",
                  aef_test_csv_cell(path, "U", 2), aef_test_csv_cell(path, "f", 2), aef_test_csv_cell(path, "iterations", 2));
    /* vg.csv: 8 branches x 150 reduced frequencies (the default k_count) */
    snprintf(path, sizeof path, "%s/fl/vg.csv", dir);
    assert_int_equal(aef_test_csv_rows(path), 8 * 150);

    /* the same structure as the user's CSV matrices: the same flutter */
    {
        aef_modes_file_t mf;
        char sp[96], rp[96], path_modes[160];
        unsigned a;
        snprintf(path_modes, sizeof path_modes, "%s/modes/fm_basis.bin", dir);
        assert_int_equal(aef_modes_read(path_modes, &mf, NULL, 0), AEF_OK);
        snprintf(sp, sizeof sp, "%s/structure.csv", dir);
        snprintf(rp, sizeof rp, "%s/root.csv", dir);
        write_structure(sp, &mf, 0.0);
        fp = fopen(rp, "w");
        assert_non_null(fp);
        fputs("mode,phi_r\n", fp);
        for (a = 0; a < mf.nm; ++a) {
            fprintf(fp, "%u,%.17g\n", a + 1, mf.phi_r[a]);
        }
        fclose(fp);
        aef_modes_file_free(&mf);
        snprintf(args, sizeof args,
                 "--quiet flutter data/fin/fin.ini --structure %s --root-row %s --gaf "
                 "%s/aero/gaf.bin -o %s/csv",
                 sp, rp, dir, dir);
        assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
        snprintf(path, sizeof path, "%s/csv/flutter.csv", dir);
        assert_true(aef_test_csv_cell(path, "U", 0) == uk);
        /* the root spring inside the user's stiffness (K + K_theta phi_r
         * phi_r^T) and none in the case ([flutter] root_stiffness = 0): the
         * root's row is not needed, --structure alone gives the same
         * flutter (to the rounding of the sum) */
        {
            char cv[64], sk[96];
            assert_int_equal(aef_modes_read(path_modes, &mf, NULL, 0), AEF_OK);
            snprintf(sk, sizeof sk, "%s/structure_k.csv", dir);
            write_structure(sk, &mf, 4900.0); /* the case's [root] k_theta */
            aef_modes_file_free(&mf);
            aef_test_case_variant("speed_count", "speed_count = 200\nroot_stiffness = 0", cv);
            snprintf(args, sizeof args,
                     "--quiet flutter %s --structure %s --gaf %s/aero/gaf.bin -o %s/free_csv", cv,
                     sk, dir, dir);
            assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
            unlink(cv);
            snprintf(path, sizeof path, "%s/free_csv/flutter.csv", dir);
            print_message("the root spring in the matrices, no --root-row: flutter %.6f m/s "
                          "against %.6f\n",
                          aef_test_csv_cell(path, "U", 0), uk);
            aef_assert_close(aef_test_csv_cell(path, "U", 0), uk, 1e-9, 0.0);
        }
    }
}

static void test_matched(void **state)
{
    char args[512], out[16384], path[160], cv[64];
    double U0, a0, m0;
    (void)state;
    aef_test_case_variant("speed_count", "matched = 1", cv);
    snprintf(args, sizeof args,
             "flutter %s --modes %s/modes/fm_basis.bin --gaf %s/aero/gaf.bin -o %s/m", cv, dir,
             dir, dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    unlink(cv);
    assert_non_null(strstr(out, "matched point"));
    snprintf(path, sizeof path, "%s/m/matched.csv", dir);
    assert_int_equal(aef_test_csv_rows(path), 41);
    /* at sea level: rho 1.225, a 340.29 m/s; the Mach there is U/a */
    U0 = aef_test_csv_cell(path, "U", 0);
    a0 = aef_test_csv_cell(path, "a", 0);
    m0 = aef_test_csv_cell(path, "mach", 0);
    aef_assert_close(aef_test_csv_cell(path, "rho", 0), 1.225, 1e-4, 0.0);
    aef_assert_close(m0, U0 / a0, 1e-14, 0.0);
    /* thinner air: flutter at a higher true speed */
    assert_true(aef_test_csv_cell(path, "U", 40) > U0);
}

static void test_lco(void **state)
{
    char args[512], out[16384], path[160];
    size_t n, i;
    double last;
    (void)state;
    snprintf(args, sizeof args,
             "lco data/fin/fin.ini --modes %s/modes/fm_basis.bin --gaf %s/aero/gaf.bin -o "
             "%s/lco",
             dir, dir, dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    assert_non_null(strstr(out, "K_theta with freeplay: cycles at"));
    snprintf(path, sizeof path, "%s/lco/lco.csv", dir);
    n = aef_test_csv_rows(path);
    assert_int_equal(n, 100);
    /* softer than K_theta at every amplitude (Gamma < 1): below the linear
     * speed; Gamma -> 1 at large A: the linear point (A/delta 20 gives
     * Gamma 0.936, so within a few per cent) */
    for (i = 0; i < n; ++i) {
        if (aef_test_csv_cell(path, "status", i) == 0.0) {
            assert_true(aef_test_csv_cell(path, "U_ratio", i) < 1.0);
        }
    }
    last = aef_test_csv_cell(path, "U_ratio", n - 1);
    print_message("LCO with K_theta: U/U_f %.4f at A/delta %.1f\n", last,
                  aef_test_csv_cell(path, "A_over_delta", n - 1));
    assert_true(last > 0.97);
}

/* The Goland wing through the commands (data/validation/goland.ini):
 * modes, strip-theory GAFs and flutter (the 2 % of 137.2 m/s,
 * 70.7 rad/s); the doublet lattice (method = dlm) flutters later. */
static void test_goland(void **state)
{
    char args[1024], out[16384], path[160], cpy[512];
    double us, ws, ud;
    (void)state;
    snprintf(args, sizeof args, "--quiet modes data/validation/goland.ini -o %s/gl/modes", dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    snprintf(args, sizeof args,
             "aero data/validation/goland.ini --modes %s/gl/modes/modes.bin -o %s/gl/strip", dir,
             dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    assert_non_null(strstr(out, "21 axis nodes, 6 modes, 18 reduced frequencies, strip theory"));
    snprintf(args, sizeof args,
             "--quiet flutter data/validation/goland.ini --modes %s/gl/modes/modes.bin --gaf "
             "%s/gl/strip/gaf.bin -o %s/gl/fs",
             dir, dir, dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    snprintf(path, sizeof path, "%s/gl/fs/flutter.csv", dir);
    us = aef_test_csv_cell(path, "U", 0);
    ws = 6.283185307179586 * aef_test_csv_cell(path, "f", 0);
    aef_assert_close(us, 137.2, 0.02, 0.0);
    aef_assert_close(ws, 70.7, 0.02, 0.0);
    aef_assert_close(aef_test_csv_cell(path, "U", 1), us, 0.005, 0.0); /* p-k */
    snprintf(path, sizeof path, "%s/gl/fs/root_sweep.csv", dir);
    assert_int_not_equal(access(path, R_OK), 0); /* no root spring: no sweep */
    snprintf(cpy, sizeof cpy, "sed 's/^method = strip.*/method = dlm/' data/validation/goland.ini "
                              "> %s/gl/dlm.ini",
             dir);
    assert_int_equal(system(cpy), 0);
    snprintf(args, sizeof args,
             "--quiet aero %s/gl/dlm.ini --modes %s/gl/modes/modes.bin -o %s/gl/dlm", dir, dir,
             dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    snprintf(args, sizeof args,
             "--quiet flutter %s/gl/dlm.ini --modes %s/gl/modes/modes.bin --gaf "
             "%s/gl/dlm/gaf.bin -o %s/gl/fd",
             dir, dir, dir, dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    snprintf(path, sizeof path, "%s/gl/fd/flutter.csv", dir);
    ud = aef_test_csv_cell(path, "U", 0);
    print_message("Goland through the commands: strip %.2f m/s %.2f rad/s; doublet lattice %.2f "
                  "m/s (%+.1f %%)\n",
                  us, ws, ud, 100.0 * (ud / us - 1.0));
    assert_true(ud > us);
}

static void test_errors(void **state)
{
    char out[4096], args[512], cv[64];
    (void)state;
    assert_int_equal(aef_test_run(aefin, "flutter", out, sizeof out), 2);
    assert_int_equal(aef_test_run(aefin, "flutter data/fin/fin.ini --structure s.csv", out,
                                  sizeof out),
                     2);
    assert_non_null(strstr(out, "--root-row"));
    assert_int_equal(aef_test_run(aefin, "flutter data/fin/fin.ini --dyn d.csv --dyn-model", out,
                                  sizeof out),
                     2);
    assert_non_null(strstr(out, "exclude each other"));
    snprintf(args, sizeof args,
             "flutter data/fin/fin.ini --modes %s/modes/fm_basis.bin --gaf /nonexistent/g.bin",
             dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 1);
    assert_non_null(strstr(out, "run aefin aero first"));
    aef_test_case_variant("speed_count", "speed_cont = 3", cv);
    snprintf(args, sizeof args, "lco %s --modes %s/modes/fm_basis.bin", cv, dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 1);
    assert_non_null(strstr(out, "[flutter] speed_cont: unknown key"));
    unlink(cv);
    /* density and altitude both: one or the other */
    aef_test_case_variant("speed_count", "altitude = 3000 m", cv);
    snprintf(args, sizeof args, "flutter %s --modes %s/modes/fm_basis.bin", cv, dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 1);
    assert_non_null(strstr(out, "density is given too"));
    unlink(cv);
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_flutter),
        cmocka_unit_test(test_matched),
        cmocka_unit_test(test_lco),
        cmocka_unit_test(test_goland),
        cmocka_unit_test(test_errors),
    };
    if (argc != 2) {
        fprintf(stderr, "usage: %s PATH-TO-AEFIN\n", argv[0]);
        return 2;
    }
    aefin = argv[1];
    return cmocka_run_group_tests_name("cmd_flutter", tests, setup, teardown);
}
