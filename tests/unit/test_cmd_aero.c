/*
 * Tests of the `aefin aero` command (tools/cmd_aero.c) run as a user
 * would: modes of the bundled fin, then its GAFs; the files, their
 * dimensions, and the errors for bad usage and a missing modes file.
 * Argument (test_cmd_aero.args): the built aefin.
 */
#include "aef_test.h"
#include "case_variant.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "aefin/io/gaf_file.h"
#include "aefin/io/case_actuator.h"
#include "aefin/flutter/gaf_interp.h"
#include "aefin/flutter/vg_iter.h"
#include "aefin/io/modes_file.h"
#include "aefin/flutter/pk.h"
#include "aefin/flutter/vg.h"

static const char *aefin;

/* the bundled actuator's dynamic stiffness (closed gap) as the root */
static int actuator_root(double omega, double complex *K, void *user)
{
    const aef_drive_train_t *p = user;
    return aef_drive_train_stiffness(p, omega, p->k, K) != AEF_OK;
}

static void test_bundled_case(void **state)
{
    char dir[64], args[320], out[16384], path[160];
    static const char *const files[] = {"gaf.bin", "gaf.csv", "boxes.csv"};
    aef_gaf_file_t g;
    unsigned i;
    (void)state;
    strcpy(dir, "/tmp/aef_cmd_aero_XXXXXX");
    assert_non_null(mkdtemp(dir));
    snprintf(args, sizeof args, "modes data/fin/fin.ini -o %s/modes", dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    snprintf(args, sizeof args, "aero data/fin/fin.ini --modes %s/modes/fm_basis.bin -o %s/aero",
             dir, dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    assert_non_null(strstr(out, "80 boxes (10 x (3 + 5)), 8 modes, 11 reduced frequencies"));
    for (i = 0; i < 3; ++i) {
        snprintf(path, sizeof path, "%s/aero/%s", dir, files[i]);
        assert_int_equal(access(path, R_OK), 0);
    }
    snprintf(path, sizeof path, "%s/aero/gaf.bin", dir);
    assert_int_equal(aef_gaf_read(path, &g, NULL, 0), AEF_OK);
    assert_int_equal(g.nk, 11);
    assert_int_equal(g.nm, 8);
    assert_true(g.mach == 0.7 && g.k[0] == 0.0);
    /* steady Q is real; at k = 0.3 the diagonal terms of the modes that
     * move the surface carry damping, Im Q_jj < 0 (e^{+i omega t}) */
    for (i = 0; i < 64; ++i) {
        assert_true(cimag(g.Q[i]) == 0.0);
    }
    for (i = 1; i < 4; ++i) {
        assert_true(cimag(g.Q[(5 * 8 + i) * 8 + i]) < 0.0);
    }
    {
        /* the bundled fin's linear flutter by the k-method and by p-k
         * (FM basis with the root spring K_theta = 4.9 kN m/rad; Mach 0.7,
         * the paper's 1.23e-13 kgf s^2/mm^4 = 1.206 kg/m^3): the issue asks
         * them to agree within 0.5 % */
        aef_modes_file_t mf;
        aef_gaf_interp_t gi;
        aef_vg_problem_t pr;
        aef_vg_point_t fk;
        aef_pk_point_t fp;
        double complex K[64];
        double ks[300], us[150];
        unsigned a2, b2, br, md;
        snprintf(path, sizeof path, "%s/modes/fm_basis.bin", dir);
        assert_int_equal(aef_modes_read(path, &mf, NULL, 0), AEF_OK);
        assert_int_equal(mf.nm, 8);
        for (a2 = 0; a2 < 8; ++a2) {
            for (b2 = 0; b2 < 8; ++b2) {
                K[8 * a2 + b2] = mf.Kg[8 * a2 + b2] + 4.9e3 * mf.phi_r[a2] * mf.phi_r[b2];
            }
        }
        assert_int_equal(aef_gaf_interp_init(&gi, g.nk, 8, g.k, g.Q), AEF_OK);
        pr.n = 8;
        pr.M = mf.Mg;
        pr.K = K;
        pr.Q = &gi;
        pr.b_ref = g.b_ref;
        pr.rho = 1.23e-13 * 9.80665e12;
        for (a2 = 0; a2 < 300; ++a2) {
            ks[a2] = 0.02 * pow(100.0, a2 / 299.0);
        }
        for (a2 = 0; a2 < 150; ++a2) {
            us[a2] = 100.0 + 4.0 * a2;
        }
        assert_int_equal(aef_vg_flutter(&pr, 300, ks, NULL, &br, &fk), AEF_OK);
        assert_int_equal(aef_pk_flutter(&pr, NULL, 150, us, NULL, &md, &fp), AEF_OK);
        print_message("bundled fin: k-method %.2f m/s %.2f Hz, p-k %.2f m/s %.2f Hz\n", fk.U,
                      fk.omega / (2.0 * 3.14159265358979323846), fp.U,
                      fp.omega / (2.0 * 3.14159265358979323846));
        aef_assert_close(fp.U, fk.U, 0.005, 0.0);
        aef_assert_close(fp.omega, fk.omega, 0.005, 0.0);
        {
            /* the iterative v-g with the bundled actuator's dynamic
             * stiffness at the root instead of K_theta (the paper's
             * comparison, its +28 % on its own fin) */
            aef_case_actuator_t ca;
            aef_vg_iter_opts_t o;
            aef_vg_iter_result_t ir;
            double complex Ks[64], kr;
            char e2[512];
            assert_int_equal(aef_case_actuator_load("data/fin/fin.ini", &ca, e2, sizeof e2),
                             AEF_OK);
            for (a2 = 0; a2 < 64; ++a2) {
                Ks[a2] = mf.Kg[a2];
            }
            pr.K = Ks;
            o.tol = 0.01;
            o.max_iter = 30;
            o.omega_start = fk.omega;
            assert_int_equal(aef_vg_iterative(&pr, mf.phi_r, actuator_root, &ca.train, 300, ks, &o,
                                              &ir),
                             AEF_OK);
            assert_int_equal(actuator_root(ir.flutter.omega, &kr, &ca.train), 0);
            print_message("with the actuator's dynamic stiffness: %.2f m/s %.2f Hz (%+.1f %% in "
                          "speed) after %u iterations; |K_root| there %.0f N m/rad at %.1f deg\n",
                          ir.flutter.U, ir.flutter.omega / (2.0 * 3.14159265358979323846),
                          100.0 * (ir.flutter.U / fk.U - 1.0), ir.iterations, cabs(kr),
                          carg(kr) * 180.0 / 3.14159265358979323846);
            /* the actuator is stiffer than K_theta near the flutter frequency
             * (between its zero and pole): flutter comes later */
            assert_true(cabs(kr) > 4.9e3 && ir.flutter.U > fk.U);
        }
        aef_gaf_interp_free(&gi);
        aef_modes_file_free(&mf);
    }
    aef_gaf_file_free(&g);
    /* the modes given at the boxes (boxes.csv of this run) give the same
     * GAFs, bit for bit */
    snprintf(args, sizeof args, "aero data/fin/fin.ini --box-modes %s/aero/boxes.csv -o %s/again",
             dir, dir);
    assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 0);
    {
        char a[160], b[160], cmp[400];
        snprintf(a, sizeof a, "%s/aero/gaf.bin", dir);
        snprintf(b, sizeof b, "%s/again/gaf.bin", dir);
        snprintf(cmp, sizeof cmp, "cmp -s %s %s", a, b);
        assert_int_equal(system(cmp), 0);
    }
    /* the same number of boxes elsewhere (3 + 5 strips made 4 + 4): refused */
    {
        char cpy[400];
        FILE *fp;
        snprintf(cpy, sizeof cpy, "cp data/fin/fin.ini %s/moved.ini", dir);
        assert_int_equal(system(cpy), 0);
        snprintf(cpy, sizeof cpy, "%s/moved.ini", dir);
        fp = fopen(cpy, "a");
        assert_non_null(fp);
        fputs("[aero]\nnspan_lower = 4\nnspan_upper = 4\n", fp);
        fclose(fp);
        snprintf(args, sizeof args, "aero %s/moved.ini --box-modes %s/aero/boxes.csv -o %s/x",
                 dir, dir, dir);
        assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 1);
        assert_non_null(strstr(out, "is not at the case's box"));
        snprintf(args, sizeof args, "aero data/fin/fin.ini --box-modes %s/aero/gaf.csv -o %s/x",
                 dir, dir);
        assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 1);
        assert_non_null(strstr(out, "want columns hd1"));
        snprintf(args, sizeof args,
                 "aero data/fin/fin.ini --modes m.bin --box-modes %s/aero/boxes.csv", dir);
        assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 2);
    }
    snprintf(args, sizeof args, "rm -r %s", dir);
    assert_int_equal(system(args), 0);
}

static void test_errors(void **state)
{
    char out[4096];
    (void)state;
    assert_int_equal(aef_test_run(aefin, "aero", out, sizeof out), 2);
    assert_int_equal(aef_test_run(aefin, "aero data/fin/fin.ini --scheme vortex", out,
                                  sizeof out),
                     2);
    assert_non_null(strstr(out, "--scheme: 'vortex'"));
    assert_int_equal(aef_test_run(aefin, "aero data/fin/fin.ini --modes /nonexistent/m.bin",
                                  out, sizeof out),
                     1);
    assert_non_null(strstr(out, "run aefin modes first"));
    /* a mesh past the memory limit is refused before anything is made,
     * naming the key; --max-memory raises the limit */
    {
        char path[64], args[256];
        const aef_test_edit_t e[1] = {{NULL, "[aero]\nnchord = 1000\nnspan_upper = 1000"}};
        strcpy(path, "/tmp/aef_big_aero_XXXXXX");
        {
            const int fd = mkstemp(path);
            assert_true(fd >= 0);
            close(fd);
        }
        aef_test_case_edit(e, 1, path);
        snprintf(args, sizeof args, "aero %s --modes /nonexistent/m.bin -o /tmp/aef_never", path);
        assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 1);
        assert_non_null(strstr(out, "[aero] nchord 1000: 1003000 boxes"));
        assert_non_null(strstr(out, "above the limit of 4 GiB (aefin --max-memory GB raises it)"));
        snprintf(args, sizeof args, "--max-memory 1e5 aero %s --modes /nonexistent/m.bin", path);
        assert_int_equal(aef_test_run(aefin, args, out, sizeof out), 1);
        assert_null(strstr(out, "above the limit")); /* past the check */
        assert_non_null(strstr(out, "more than 1000000 boxes"));
        unlink(path);
    }
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bundled_case),
        cmocka_unit_test(test_errors),
    };
    if (argc != 2) {
        fprintf(stderr, "usage: %s PATH-TO-AEFIN\n", argv[0]);
        return 2;
    }
    aefin = argv[1];
    return cmocka_run_group_tests_name("cmd_aero", tests, NULL, NULL);
}
