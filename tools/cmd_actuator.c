/*
 * `aefin actuator`: the actuator's dynamic stiffness from sine-sweep tests
 * and the drive train identified from it.
 *
 *   aefin actuator CASE.ini [-o DIR] [--measured A.csv,B.csv,...]
 *                           [--segment N] [--overlap X]
 *
 * The tests' records come from --measured, else from the case's [sweep]
 * records, else (or with --simulate) they are simulated from its
 * [actuator] (aefin/actuator/sweep.h) and written as test_N.csv (t to 10
 * significant digits, force and angle to 6: two orders below the sensor
 * noise). A rig's records in the same CSV form go the same way. Then (aefin/actuator/h1.h) the
 * dynamic stiffness of each test and of all averaged, and the fit of the
 * [identify] unknowns to the average (aefin/actuator/actuator_fit.h), starting from
 * the case's values.
 *
 * Writes into DIR (default out/actuator):
 *   test_N.csv             t (s), force (N), angle (rad)   [simulated]
 *   dynamic_stiffness.csv  f (Hz), K_abs (N m/rad), phase (deg),
 *                          coherence, K_re, K_im: all tests averaged;
 *                          the table the flutter stage reads
 *   tests_stiffness.csv    f, then |K| and phase of each test
 *   spectra.csv            f, S_TT ((N m)^2/Hz), S_thth (rad^2/Hz),
 *                          |S_Tth|, coherence (averaged)
 *   identified.csv         the unknowns: value (SI), start, relative
 *                          standard error, identifiable (1/0)
 *   model_stiffness.csv    f, |K| and phase of the case's and of the
 *                          identified train (linear, freeplay closed)
 *   spectra.png, stiffness.png  (with gnuplot)
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/actuator/actuator_fit.h"
#include "aefin/io/afile.h"
#include "aefin/io/case_actuator.h"
#include "aefin/io/case_fin.h"
#include "aefin/io/csv.h"
#include "aefin/actuator/h1.h"
#include "aefin/io/plot.h"
#include "aefin/actuator/sweep.h"
#include "cli.h"
#include "commands.h"

static const char cmd[] = "actuator";
static const double two_pi = 6.28318530717958647692;

#define MAXT AEF_CASE_MAX_TESTS
#define NFIT 200 /* log-spaced bins the fit uses */

static void act_usage(FILE *fp)
{
    fprintf(fp, "usage: aefin actuator CASE.ini [-o DIR] [--measured A.csv,B.csv,...]\n"
                "                 [--simulate] [--segment N] [--overlap X]\n"
                "  -o DIR         output directory (default out/actuator; created)\n"
                "  --segment N    Welch segment, samples (even; default about 0.8 of the\n"
                "                 longest record, a power of two)\n"
                "  --overlap X    segment overlap, 0 to 0.95 (default 0.5)\n"
                "  --measured L   records to identify from (columns t, force, angle in s, N,\n"
                "                 rad; the lever arm is the case's) instead of the case's\n"
                "                 [sweep] records or simulated tests; one per case test\n"
                "                 gives each its band, else all take the case's whole band\n"
                "  --simulate     simulate the case's [sweep] tests even when it names\n"
                "                 records (writes test_N.csv; how the bundled ones were made)\n");
}

/* A test record: torque and angle. */
typedef struct rec {
    size_t n;
    double fs, *torque, *angle;
} rec_t;

static void rec_free(rec_t *r)
{
    free(r->torque);
    free(r->angle);
    memset(r, 0, sizeof *r);
}

static aef_status_t write_test(const char *dir, unsigned i, const aef_sweep_spec_t *s,
                               const aef_sweep_record_t *r)
{
    static const char *const names[3] = {"t", "force", "angle"};
    static const char *const units[3] = {"s", "N", "rad"};
    char file[32], line[256], *path;
    aef_csv_t csv;
    aef_status_t st;
    size_t k;
    snprintf(file, sizeof file, "test_%u.csv", i + 1);
    snprintf(line, sizeof line,
             "test %u: %g-%g Hz %s sweep over %g s, force amplitude %g N at a %g m lever arm, "
             "sensor noise %g N and %g rad rms, seed %lu",
             i + 1, s->f0, s->f1, s->log ? "logarithmic" : "linear", s->duration, s->force,
             s->arm, s->noise_force, s->noise_angle, s->seed);
    path = aef_cli_join(dir, file);
    if (path == NULL) {
        return AEF_ERR_NOMEM;
    }
    static const int digits[3] = {10, 6, 6}; /* a rig's resolution, below the noise */
    st = aef_csv_open(&csv, path, "simulated sine-sweep test: shaker force and load-link angle",
                      3, names, units);
    if (st == AEF_OK) {
        st = aef_csv_comment(&csv, line);
    }
    if (st == AEF_OK) {
        st = aef_csv_set_digits(&csv, digits);
    }
    for (k = 0; k < r->n && st == AEF_OK; ++k) {
        const double row[3] = {(double)k / r->fs, r->force[k], r->angle[k]};
        st = aef_csv_row(&csv, row);
    }
    st = st == AEF_OK ? aef_csv_close(&csv) : (aef_csv_abort(&csv), st);
    free(path);
    return st;
}

/* A measured record: CSV columns t, force, angle; uniform sampling. */
static int read_test(const char *path, double arm, rec_t *r)
{
    aef_csv_table_t t;
    char err[512];
    long ct, cf, ca;
    size_t k;
    if (aef_csv_read(path, &t, err, sizeof err) != AEF_OK) {
        aef_cli_error(cmd, "%s", err);
        return 1;
    }
    ct = aef_csv_column(&t, "t");
    cf = aef_csv_column(&t, "force");
    ca = aef_csv_column(&t, "angle");
    if (ct < 0 || cf < 0 || ca < 0 || t.nrow < 64) {
        aef_cli_error(cmd, "%s: want columns t, force, angle and at least 64 rows", path);
        aef_csv_table_free(&t);
        return 1;
    }
    r->n = t.nrow;
    r->fs = (double)(t.nrow - 1) / (t.v[(t.nrow - 1) * t.ncol + (size_t)ct] - t.v[(size_t)ct]);
    r->torque = malloc(r->n * sizeof *r->torque);
    r->angle = malloc(r->n * sizeof *r->angle);
    if (r->torque == NULL || r->angle == NULL || !(r->fs > 0.0) || !isfinite(r->fs)) {
        aef_cli_error(cmd, "%s: %s", path, r->torque == NULL ? "out of memory" : "bad time column");
        aef_csv_table_free(&t);
        return 1;
    }
    for (k = 0; k < t.nrow; ++k) {
        const double dt = t.v[k * t.ncol + (size_t)ct] - (double)k / r->fs - t.v[(size_t)ct];
        if (fabs(dt) > 1e-3 / r->fs) {
            aef_cli_error(cmd, "%s: row %zu: the samples are not evenly spaced", path, k + 1);
            aef_csv_table_free(&t);
            return 1;
        }
        r->torque[k] = t.v[k * t.ncol + (size_t)cf] * arm;
        r->angle[k] = t.v[k * t.ncol + (size_t)ca];
    }
    aef_csv_table_free(&t);
    return 0;
}

/* Open a CSV in dir; 1 on failure (reported). */
static int open_csv(aef_csv_t *csv, const char *dir, const char *file, const char *title,
                    size_t ncol, const char *const *names, const char *const *units)
{
    char *path = aef_cli_join(dir, file);
    aef_status_t st = path != NULL ? aef_csv_open(csv, path, title, ncol, names, units)
                                   : AEF_ERR_NOMEM;
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s/%s: %s", dir, file, aef_status_str(st));
    }
    free(path);
    return st != AEF_OK;
}

static int close_csv(aef_csv_t *csv, aef_status_t st, const char *dir, const char *file)
{
    st = st == AEF_OK ? aef_csv_close(csv) : (aef_csv_abort(csv), st);
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s/%s: %s", dir, file, aef_status_str(st));
    }
    return st != AEF_OK;
}

static int write_spectra(const char *dir, const aef_h1_t *avg, double flo, double fhi)
{
    static const char *const n[6] = {"f", "K_abs", "phase", "coherence", "K_re", "K_im"};
    static const char *const u[6] = {"Hz", "N*m/rad", "deg", "-", "N*m/rad", "N*m/rad"};
    static const char *const sn[5] = {"f", "S_TT", "S_thth", "S_Tth_abs", "coherence"};
    static const char *const su[5] = {"Hz", "(N*m)^2/Hz", "rad^2/Hz", "N*m*rad/Hz", "-"};
    aef_csv_t a, b;
    aef_status_t st = AEF_OK;
    size_t k;
    if (open_csv(&a, dir, "dynamic_stiffness.csv",
                 "actuator dynamic stiffness at the load links, H1 over all tests", 6, n, u)) {
        return 1;
    }
    if (open_csv(&b, dir, "spectra.csv", "averaged auto- and cross-spectral densities", 5, sn,
                 su)) {
        aef_csv_abort(&a);
        return 1;
    }
    for (k = 1; k < avg->nf && st == AEF_OK; ++k) {
        double f, coh;
        double complex K;
        aef_h1_at(avg, k, &f, &K, &coh);
        if (f >= flo && f <= fhi) {
            const double r1[6] = {f, cabs(K), carg(K) * 360.0 / two_pi, coh, creal(K), cimag(K)};
            const double r2[5] = {f, avg->stt[k], avg->syy[k], cabs(avg->sty[k]), coh};
            st = aef_csv_row(&a, r1);
            if (st == AEF_OK) {
                st = aef_csv_row(&b, r2);
            }
        }
    }
    if (close_csv(&a, st, dir, "dynamic_stiffness.csv")) {
        aef_csv_abort(&b);
        return 1;
    }
    return close_csv(&b, st, dir, "spectra.csv");
}

/* Each test's stiffness within its own band [lo[t], hi[t]] (NaN outside,
 * where it had no excitation); rows over [flo, fhi]. */
static int write_tests(const char *dir, const aef_h1_t *h, unsigned nt, const double *lo,
                       const double *hi, double flo, double fhi)
{
    const char *names[1 + 2 * MAXT], *units[1 + 2 * MAXT];
    char buf[2 * MAXT][24];
    aef_csv_t csv;
    aef_status_t st = AEF_OK;
    unsigned t;
    size_t k;
    names[0] = "f";
    units[0] = "Hz";
    for (t = 0; t < nt; ++t) {
        snprintf(buf[2 * t], sizeof buf[0], "K_abs_%u", t + 1);
        snprintf(buf[2 * t + 1], sizeof buf[0], "phase_%u", t + 1);
        names[1 + 2 * t] = buf[2 * t];
        names[2 + 2 * t] = buf[2 * t + 1];
        units[1 + 2 * t] = "N*m/rad";
        units[2 + 2 * t] = "deg";
    }
    if (open_csv(&csv, dir, "tests_stiffness.csv", "dynamic stiffness of each test, H1",
                 1 + 2 * nt, names, units)) {
        return 1;
    }
    for (k = 1; k < h[0].nf && st == AEF_OK; ++k) {
        double row[1 + 2 * MAXT], f = 0.0, coh;
        double complex K;
        for (t = 0; t < nt; ++t) {
            aef_h1_at(&h[t], k, &f, &K, &coh);
            if (f < lo[t] || f > hi[t]) {
                K = (double complex)(double)NAN;
            }
            row[1 + 2 * t] = cabs(K);
            row[2 + 2 * t] = carg(K) * 360.0 / two_pi;
        }
        row[0] = f;
        if (f >= flo && f <= fhi) {
            st = aef_csv_row(&csv, row);
        }
    }
    return close_csv(&csv, st, dir, "tests_stiffness.csv");
}

static int write_fit(const char *dir, const aef_drive_train_t *start,
                     const aef_actuator_fit_t *fit, double flo, double fhi)
{
    static const char *const n[5] = {"f", "K_abs_case", "phase_case", "K_abs_fit", "phase_fit"};
    static const char *const u[5] = {"Hz", "N*m/rad", "deg", "N*m/rad", "deg"};
    static const char *const in[5] = {"param", "value", "start", "rel_std_error", "identifiable"};
    static const char *const iu[5] = {"-", "SI", "SI", "-", "-"};
    aef_csv_t csv;
    aef_status_t st = AEF_OK;
    unsigned j;
    if (open_csv(&csv, dir, "identified.csv",
                 "identified drive-train parameters (param: field number of aefin/actuator/drive_train.h, "
                 "Jm=0 Cm=1 Km=2 J1=3 N1=4 k1=5 c1=6 J2=7 N2=8 k=9 freeplay=10 JL=11 CL=12 KL=13)",
                 5, in, iu)) {
        return 1;
    }
    for (j = 0; j < fit->nfree && st == AEF_OK; ++j) {
        const unsigned i = fit->index[j];
        const double row[5] = {(double)i, aef_dt_param(&fit->p, i), aef_dt_param(start, i),
                               fit->rel_se[j], fit->identifiable[j] ? 1.0 : 0.0};
        st = aef_csv_row(&csv, row);
    }
    if (close_csv(&csv, st, dir, "identified.csv")) {
        return 1;
    }
    if (open_csv(&csv, dir, "model_stiffness.csv",
                 "dynamic stiffness of the case's and of the identified drive train (linear)", 5,
                 n, u)) {
        return 1;
    }
    for (j = 0; j < 400 && st == AEF_OK; ++j) {
        const double f = flo * pow(fhi / flo, j / 399.0);
        double complex a, b;
        st = aef_drive_train_stiffness(start, two_pi * f, start->k, &a);
        if (st == AEF_OK) {
            st = aef_drive_train_stiffness(&fit->p, two_pi * f, fit->p.k, &b);
        }
        if (st == AEF_OK) {
            const double row[5] = {f, cabs(a), carg(a) * 360.0 / two_pi, cabs(b),
                                   carg(b) * 360.0 / two_pi};
            st = aef_csv_row(&csv, row);
        }
    }
    return close_csv(&csv, st, dir, "model_stiffness.csv");
}

/* One panel of stiffness.png: each test's column (magnitude 0, phase 1),
 * the identified and the case's; appended at script + len. */
static size_t stiffness_panel(char *script, size_t size, size_t len, const char *ts,
                              const char *md, unsigned nt, unsigned phase, const char *ylabel)
{
    unsigned t;
    len += (size_t)snprintf(script + len, len < size ? size - len : 0,
                            "set ylabel '%s'\nplot ", ylabel);
    for (t = 0; t < nt; ++t) {
        len += (size_t)snprintf(script + len, len < size ? size - len : 0,
                                "'%s' every ::1 using 1:%u with lines title 'test %u', ", ts,
                                2 + 2 * t + phase, t + 1);
    }
    len += (size_t)snprintf(script + len, len < size ? size - len : 0,
                            "'%s' every ::1 using 1:%u with lines lw 2 title 'identified', "
                            "'%s' every ::1 using 1:%u with lines dt 2 title 'case'\n",
                            md, 4 + phase, md, 2 + phase);
    return len;
}

static int plots(const char *dir, unsigned nt)
{
    char script[4096], *ds = aef_cli_join(dir, "dynamic_stiffness.csv");
    char *sp = aef_cli_join(dir, "spectra.csv"), *ts = aef_cli_join(dir, "tests_stiffness.csv");
    char *md = aef_cli_join(dir, "model_stiffness.csv");
    char *p1 = aef_cli_join(dir, "spectra.png"), *p2 = aef_cli_join(dir, "stiffness.png");
    size_t len;
    aef_status_t st = AEF_ERR_NOMEM;
    if (ds != NULL && sp != NULL && ts != NULL && md != NULL && p1 != NULL && p2 != NULL) {
        snprintf(script, sizeof script,
                 "set datafile separator ','\nset multiplot layout 2,1\nset logscale y\n"
                 "set xlabel 'f (Hz)'\nset ylabel 'PSD'\n"
                 "plot '%s' every ::1 using 1:2 with lines title 'torque (N m)^2/Hz', "
                 "'' every ::1 using 1:3 with lines title 'angle rad^2/Hz'\n"
                 "unset logscale y\nset ylabel 'coherence'\nset yrange [0:1.05]\n"
                 "plot '%s' every ::1 using 1:5 with lines title 'coherence'\nunset multiplot\n",
                 sp, sp);
        st = aef_plot_png(p1, 1000, 800, script);
        len = (size_t)snprintf(script, sizeof script,
                               "set datafile separator ','\nset multiplot layout 2,1\n"
                               "set logscale y\nset xlabel 'f (Hz)'\n");
        len = stiffness_panel(script, sizeof script, len, ts, md, nt, 0, "|K| (N m/rad)");
        len += (size_t)snprintf(script + len, len < sizeof script ? sizeof script - len : 0,
                                "unset logscale y\n");
        len = stiffness_panel(script, sizeof script, len, ts, md, nt, 1, "phase (deg)");
        len += (size_t)snprintf(script + len, len < sizeof script ? sizeof script - len : 0,
                                "unset multiplot\n");
        if (st == AEF_OK) {
            st = len < sizeof script ? aef_plot_png(p2, 1000, 800, script) : AEF_ERR_RANGE;
        }
    }
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s: plots: %s", dir, aef_status_str(st));
    }
    free(ds);
    free(sp);
    free(ts);
    free(md);
    free(p1);
    free(p2);
    return st != AEF_OK;
}

int aef_cmd_actuator(int argc, char **argv)
{
    const char *case_path = NULL, *dir = "out/actuator", *measured = NULL;
    int simulate = 0;
    long segment = 0;
    double overlap = 0.5;
    aef_case_actuator_t ca;
    aef_case_fin_t cf;
    rec_t recs[MAXT];
    aef_h1_t h[MAXT], avg;
    unsigned nt = 0, t, j;
    double flo = HUGE_VAL, fhi = 0.0, dur = 0.0, band_lo[MAXT], band_hi[MAXT];
    char err[512];
    aef_status_t st;
    int a, rc = 1;
    memset(recs, 0, sizeof recs);
    memset(h, 0, sizeof h);
    memset(&avg, 0, sizeof avg);
    for (a = 1; a < argc; ++a) {
        if (strcmp(argv[a], "-h") == 0 || strcmp(argv[a], "--help") == 0) {
            act_usage(stdout);
            return 0;
        } else if (strcmp(argv[a], "-o") == 0 && a + 1 < argc) {
            dir = argv[++a];
        } else if (strcmp(argv[a], "--measured") == 0 && a + 1 < argc) {
            measured = argv[++a];
        } else if (strcmp(argv[a], "--simulate") == 0) {
            simulate = 1;
        } else if (strcmp(argv[a], "--segment") == 0 && a + 1 < argc) {
            if (aef_cli_int(cmd, "--segment", argv[++a], 8, 1L << 26, &segment) != 0) {
                return 2;
            }
            if (segment % 2 != 0) {
                aef_cli_error(cmd, "--segment: must be even");
                return 2;
            }
        } else if (strcmp(argv[a], "--overlap") == 0 && a + 1 < argc) {
            if (aef_cli_double(cmd, "--overlap", argv[++a], 0.0, 0.95, &overlap) != 0) {
                return 2;
            }
        } else if (argv[a][0] == '-' || case_path != NULL) {
            aef_cli_error(cmd, "unexpected argument '%s'", argv[a]);
            act_usage(stderr);
            return 2;
        } else {
            case_path = argv[a];
        }
    }
    if (case_path == NULL) {
        act_usage(stderr);
        return 2;
    }
    st = aef_case_fin_load(case_path, &cf, err, sizeof err); /* the whole file's check */
    if (st == AEF_OK) {
        st = aef_case_actuator_load(case_path, &ca, err, sizeof err);
    }
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s", err[0] ? err : aef_status_str(st));
        return 1;
    }
    if (aef_mkdirs(dir) != AEF_OK) {
        aef_cli_error(cmd, "%s: cannot create the directory", dir);
        return 1;
    }
    /* 1. the records: --measured, else the case's records, else simulated */
    if (measured != NULL || (ca.nrecords > 0 && !simulate)) {
        char list[1024], *tok, *save = NULL;
        const char *paths[MAXT];
        unsigned np = 0;
        if (measured != NULL) {
            snprintf(list, sizeof list, "%s", measured);
            for (tok = strtok_r(list, ",", &save); tok != NULL;
                 tok = strtok_r(NULL, ",", &save)) {
                if (np == MAXT) {
                    aef_cli_error(cmd, "--measured: more than %d records", MAXT);
                    return 2;
                }
                paths[np++] = tok;
            }
        } else {
            for (np = 0; np < ca.nrecords; ++np) {
                paths[np] = ca.records[np];
            }
        }
        flo = ca.f0[0];
        fhi = ca.f1[0];
        for (t = 1; t < ca.ntests; ++t) {
            flo = fmin(flo, ca.f0[t]);
            fhi = fmax(fhi, ca.f1[t]);
        }
        for (nt = 0; nt < np; ++nt) {
            aef_cli_progress(cmd, "test %u/%u: reading %s", nt + 1, np, paths[nt]);
            if (read_test(paths[nt], ca.arm, &recs[nt])) {
                goto out;
            }
            dur = fmax(dur, (double)recs[nt].n / recs[nt].fs);
            /* one record per test of the case: that test's band; else the whole */
            band_lo[nt] = np == ca.ntests ? ca.f0[nt] : flo;
            band_hi[nt] = np == ca.ntests ? ca.f1[nt] : fhi;
        }
    } else {
        for (nt = 0; nt < ca.ntests; ++nt) {
            const aef_sweep_spec_t s = {ca.f0[nt], ca.f1[nt], ca.duration, ca.log,
                                        ca.force[nt], ca.arm, ca.fs, ca.noise_force,
                                        ca.noise_angle, ca.seed + nt};
            aef_sweep_record_t r;
            size_t k;
            aef_cli_progress(cmd, "test %u/%u: %g-%g Hz at %g N, simulating", nt + 1, ca.ntests,
                             s.f0, s.f1, s.force);
            st = aef_sweep_run(&ca.train, &s, &r);
            if (st == AEF_OK) {
                st = write_test(dir, nt, &s, &r);
            }
            if (st != AEF_OK) {
                aef_cli_error(cmd, "test %u: %s", nt + 1, aef_status_str(st));
                aef_sweep_record_free(&r);
                goto out;
            }
            recs[nt].n = r.n;
            recs[nt].fs = r.fs;
            recs[nt].angle = r.angle;
            recs[nt].torque = r.force; /* times the arm, in place */
            for (k = 0; k < r.n; ++k) {
                recs[nt].torque[k] *= ca.arm;
            }
            flo = fmin(flo, s.f0);
            fhi = fmax(fhi, s.f1);
            band_lo[nt] = s.f0;
            band_hi[nt] = s.f1;
            dur = fmax(dur, s.duration);
        }
    }
    if (nt == 0) {
        aef_cli_error(cmd, "no tests");
        goto out;
    }
    /* 2. H1, each test and all */
    for (t = 0; t < nt; ++t) {
        const size_t nseg = segment > 0 ? (size_t)segment : aef_h1_default_nseg(recs[0].fs, dur);
        if (recs[t].fs != recs[0].fs) {
            aef_cli_error(cmd, "test %u: sampled at %g Hz, test 1 at %g Hz", t + 1, recs[t].fs,
                          recs[0].fs);
            goto out;
        }
        if ((t == 0 && aef_h1_init(&avg, recs[0].fs, nseg, overlap) != AEF_OK) ||
            aef_h1_init(&h[t], recs[0].fs, nseg, overlap) != AEF_OK ||
            aef_h1_add(&h[t], recs[t].torque, recs[t].angle, recs[t].n) != AEF_OK ||
            aef_h1_add(&avg, recs[t].torque, recs[t].angle, recs[t].n) != AEF_OK) {
            aef_cli_error(cmd, "spectra: %s", aef_status_str(AEF_ERR_NOMEM));
            goto out;
        }
    }
    aef_cli_progress(cmd, "H1 of %u tests, segments of %zu samples (%.2f s)", nt, avg.nseg,
                     (double)avg.nseg / avg.fs);
    if (write_spectra(dir, &avg, flo, fhi) || write_tests(dir, h, nt, band_lo, band_hi, flo, fhi)) {
        goto out;
    }
    /* 3. the fit to the average, on log-spaced bins */
    {
        double lo[AEF_DT_NPARAM], hi[AEF_DT_NPARAM], f[NFIT], coh[NFIT];
        double complex K[NFIT];
        aef_actuator_fit_t fit;
        unsigned m = 0, nu = 0;
        for (j = 0; j < NFIT; ++j) {
            const double fj = flo * pow(fhi / flo, j / (NFIT - 1.0));
            const size_t k = (size_t)(fj * (double)avg.nseg / avg.fs + 0.5);
            if (k >= 1 && k < avg.nf) {
                aef_h1_at(&avg, k, &f[m], &K[m], &coh[m]);
                m += isfinite(creal(K[m])) ? 1u : 0u;
            }
        }
        for (j = 0; j < AEF_DT_NPARAM; ++j) {
            const double v = aef_dt_param(&ca.train, j);
            lo[j] = v / ca.bound_factor;
            hi[j] = v * ca.bound_factor;
            if ((ca.fit_mask & (1u << j)) && !(v > 0.0)) {
                aef_cli_error(cmd, "[identify] unknowns: %s is 0 in the case: give it a start",
                              aef_dt_param_name(j));
                goto out;
            }
        }
        for (j = 0; j < AEF_DT_NPARAM; ++j) {
            nu += (ca.fit_mask >> j) & 1u;
        }
        aef_cli_progress(cmd, "fitting %u parameters to %u points", nu, m);
        st = aef_actuator_fit(&ca.train, ca.fit_mask, lo, hi, m, f, K, coh, &fit);
        if (st != AEF_OK) {
            aef_cli_error(cmd, "fit: %s", aef_status_str(st));
            goto out;
        }
        printf("identified (rms residual %.3g, %u starts):\n", fit.rms, fit.starts);
        for (j = 0; j < fit.nfree; ++j) {
            const unsigned i = fit.index[j];
            printf("  %-8s %12.5g  (case %12.5g)  std error %6.2g %%%s\n", aef_dt_param_name(i),
                   aef_dt_param(&fit.p, i), aef_dt_param(&ca.train, i), 100.0 * fit.rel_se[j],
                   fit.identifiable[j] ? "" : "  not identifiable from these data");
        }
        if (write_fit(dir, &ca.train, &fit, flo, fhi)) {
            goto out;
        }
    }
    if (aef_plot_available()) {
        if (plots(dir, nt)) {
            goto out;
        }
    } else {
        aef_cli_progress(cmd, "gnuplot not found, no PNG (tools/install-deps.sh installs it)");
    }
    aef_cli_progress(cmd, "wrote %s", dir);
    rc = 0;
out:
    for (t = 0; t < MAXT; ++t) {
        rec_free(&recs[t]);
        aef_h1_free(&h[t]);
    }
    aef_h1_free(&avg);
    return rc;
}
