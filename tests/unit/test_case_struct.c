/*
 * Tests of the general structure case file (src/io/case_struct.c): the
 * validation cases of data/validation/ against their published answers,
 * and errors naming file, line and key.
 */
#include "aef_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "aefin/io/case_struct.h"
#include "aefin/io/case_wing.h"

static const double pi = 3.14159265358979323846;

static void test_cantilever_beam_case(void **state)
{
    static const double lambda[3] = {1.87510407, 4.69409113, 7.85475744};
    const double E = 70e9, rho = 2700.0, r = 0.01, A = pi * r * r, Im = pi * r * r * r * r / 4;
    aef_case_struct_t c;
    aef_fem_t f;
    aef_fem_modes_t md;
    char err[512];
    unsigned i;
    (void)state;
    assert_int_equal(aef_case_struct_load("data/validation/cantilever_beam.ini", &c, &f, 0.0, err,
                                          sizeof err),
                     AEF_OK);
    assert_int_equal(f.nnode, 21);
    assert_int_equal(c.n_modes, 6);
    assert_int_equal(aef_fem_modes(&f, c.n_modes, &md), AEF_OK);
    for (i = 0; i < 6; ++i) {
        double exact = lambda[i / 2] * lambda[i / 2] * sqrt(E * Im / (rho * A));
        /* the case file's section numbers carry 9 digits */
        aef_assert_close(md.omega[i], exact, 3e-3, 0.0);
    }
    aef_fem_modes_free(&md);
    aef_fem_free(&f);
}

static void test_cantilever_plate_case(void **state)
{
    static const double gorman[5] = {3.471, 8.507, 21.29, 27.20, 30.96};
    const double E = 70e9, nu = 0.3, rho = 2700.0, h = 0.01;
    const double D = E * h * h * h / (12.0 * (1.0 - nu * nu));
    aef_case_struct_t c;
    aef_fem_t f;
    aef_fem_modes_t md;
    char err[512];
    unsigned i;
    (void)state;
    assert_int_equal(aef_case_struct_load("data/validation/cantilever_plate.ini", &c, &f, 0.0, err,
                                          sizeof err),
                     AEF_OK);
    assert_int_equal(f.nnode, 17 * 17);
    assert_int_equal(aef_fem_modes(&f, c.n_modes, &md), AEF_OK);
    for (i = 0; i < 5; ++i) {
        double lam = md.omega[i] * sqrt(rho * h / D);
        print_message("case plate mode %u: lambda %.3f (Gorman %.3f, %+.2f%%)\n", i + 1, lam,
                      gorman[i], 100.0 * (lam / gorman[i] - 1.0));
        aef_assert_close(lam, gorman[i], 0.015, 0.0); /* issue target, 16 x 16 */
    }
    aef_fem_modes_free(&md);
    aef_fem_free(&f);
}

static void expect_error(const char *text, const char *want)
{
    char path[] = "/tmp/aef_struct_XXXXXX", err[512];
    int fd = mkstemp(path);
    FILE *fp;
    aef_case_struct_t c;
    aef_fem_t f;
    assert_true(fd >= 0);
    fp = fdopen(fd, "w");
    fputs(text, fp);
    fclose(fp);
    assert_int_equal(aef_case_struct_load(path, &c, &f, 0.0, err, sizeof err), AEF_ERR_PARSE);
    if (strstr(err, want) == NULL) {
        print_error("got '%s', wanted '%s'\n", err, want);
        fail();
    }
    unlink(path);
}

static void test_errors(void **state)
{
    static const char beam[] =
        "[beam.b]\nfrom = 0 0 0\nto = 1 0 0 m\nelements = 4\nE = 70 GPa\nG = 27 GPa\n"
        "rho = 2700\nA = 1e-4\nIy = 1e-9\nIz = 1e-9\nJ = 2e-9\n";
    char text[1024];
    (void)state;
    snprintf(text, sizeof text, "%s[fix.f]\nat = 0.5 0.3 0\ndofs = 123\n", beam);
    expect_error(text, ":13: [fix.f] at: no node there");
    snprintf(text, sizeof text, "%s[fix.f]\nat = 0 0 0\ndofs = 127\n", beam);
    expect_error(text, ":14: [fix.f] dofs: digits 1..6 only");
    snprintf(text, sizeof text, "%slength = 3\n", beam);
    expect_error(text, ":12: [beam.b] length: unknown key");
    expect_error("[beam.b]\nfrom = 0 0\nto = 1 0 0\n", ":2: [beam.b] from: expected 3 numbers, got 2");
    expect_error("[beam.b]\nfrom = 0 0 0 inch\n", ":2: [beam.b] from: unknown unit 'inch'");
    expect_error("[wings]\nspan = 1\n", ":2: [wings] span: unknown section");
    expect_error("[modes]\ncount = 3\n", "no plate or beam");
    /* a model past the memory limit: refused before it is allocated */
    {
        char path[] = "/tmp/aef_struct_big_XXXXXX", err[512];
        aef_case_struct_t c;
        aef_fem_t f;
        FILE *fp;
        const int fd = mkstemp(path);
        assert_true(fd >= 0);
        fp = fdopen(fd, "w");
        fputs("[material.al]\nE = 71 GPa\nnu = 0.33\nrho = 2810\n[plate.p]\n"
              "corners = 0 0 0 1 0 0 1 1 0 0 1 0\ndivisions = 1000 1000\nthickness = 1 mm\n"
              "material = al\n", fp);
        fclose(fp);
        /* refused at the plate's divisions, before its nodes are merged */
        assert_int_equal(aef_case_struct_load(path, &c, &f, 1073741824.0, err, sizeof err),
                         AEF_ERR_PARSE);
        assert_non_null(strstr(err, ":7: [plate.p] divisions: 1002001 nodes so far (6012006 "
                                    "DOFs, dense K and M): needs about"));
        assert_non_null(strstr(err, "above the limit of 1 GiB"));
        unlink(path);
    }
    /* a count is a whole number: not cut (2.5 as 2), not wrapped (-5) */
    snprintf(text, sizeof text, "%s[modes]\ncount = 2.5\n", beam);
    expect_error(text, ":13: [modes] count: must be a whole number 1..1000");
    snprintf(text, sizeof text, "%s[modes]\ncount = -5\n", beam);
    expect_error(text, ":13: [modes] count: must be > 0");
    expect_error("[plate.p]\ncorners = 0 0 0 1 0 0 1 1 0 0 1 0\ndivisions = 2 2\n"
                 "thickness = 1 mm\n", "[plate.p] material: missing");
}

/* A [wing] section's error (aefin/io/case_wing.h) from text. */
static void expect_wing_error(const char *text, const char *want)
{
    char path[] = "/tmp/aef_wing_XXXXXX", err[512];
    int fd = mkstemp(path);
    FILE *fp;
    aef_case_wing_t w;
    assert_true(fd >= 0);
    fp = fdopen(fd, "w");
    fputs(text, fp);
    fclose(fp);
    assert_int_not_equal(aef_case_wing_load(path, &w, err, sizeof err), AEF_OK);
    if (strstr(err, want) == NULL) {
        print_error("got '%s', wanted '%s'\n", err, want);
        fail();
    }
    unlink(path);
}

static void test_wing_section(void **state)
{
    /* the Goland case: its structure loads with the [wing], [flutter]
     * sections left to their readers, and the [wing] reads back in SI
     * with the defaults */
    aef_case_struct_t c;
    aef_case_wing_t w;
    aef_fem_t f;
    char err[512];
    (void)state;
    assert_int_equal(aef_case_struct_load("data/validation/goland.ini", &c, &f, 0.0, err, sizeof err),
                     AEF_OK);
    aef_fem_free(&f);
    assert_int_equal(aef_case_wing_load("data/validation/goland.ini", &w, err, sizeof err),
                     AEF_OK);
    assert_true(w.y_root == 0.0 && w.y_tip == 6.096 && w.chord == 1.8288 &&
                w.tip_chord == 1.8288 && w.elastic_axis == 0.33 && w.strip == 1);
    assert_true(w.dlm.b_ref == 0.5 * 1.8288 && w.dlm.symmetry == 1 && w.dlm.mach == 0.0);
    assert_true(w.nk == 18 && w.k[17] == 10.0 && w.nchord == 8 && w.nspan == 16);
    assert_int_equal(aef_case_wing_load("data/validation/cantilever_beam.ini", &w, err,
                                        sizeof err),
                     AEF_ERR_RANGE);
    assert_non_null(strstr(err, "no [wing] section"));
    expect_wing_error("[wing]\nchord = 1\nelastic_axis = 0.4\n", "[wing] y_tip: missing (m)");
    expect_wing_error("[wing]\ny_tip = 2\nchord = 1\nelastic_axis = 1.4\n",
                      ":4: [wing] elastic_axis: must be a fraction");
    expect_wing_error("[wing]\ny_tip = 2\nchord = 1\nelastic_axis = 0.4\nmach = 0.5\n",
                      ":5: [wing] mach: strip theory is incompressible");
    expect_wing_error("[wing]\nmethod = panel\n", "[wing] method: 'panel' is not dlm or strip");
    expect_wing_error("[wing]\nk = 0, 0.2, 0.1\n", "[wing] k: want rising");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_cantilever_beam_case),
        cmocka_unit_test(test_cantilever_plate_case),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_wing_section),
    };
    return cmocka_run_group_tests_name("case_struct", tests, NULL, NULL);
}
