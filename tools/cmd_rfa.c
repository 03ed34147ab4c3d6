/*
 * `aefin rfa`: rational-function approximation of a GAF table (aefin/rfa/rfa.h)
 * for the time domain.
 *
 *   aefin rfa CASE.ini [--gaf FILE ...] [-o DIR]
 *
 * Fits Roger and minimum-state approximations with 1 to [rfa] max_lags
 * lags (aefin/io/case_rfa.h) and keeps one: [rfa] lags of [rfa] method, or by
 * default the smallest of that method whose normalized maximum error is
 * within [rfa] target and whose lag states fit the runtime
 * (AEF_MAX_LAGS), judged on the normalized maximum error (aefin/rfa/rfa.h;
 * the frequency-normalized one is reported beside it: where it is much
 * larger, the table reaches far beyond the flutter k and [rfa] exact_k or
 * weight_k keep the fit honest there).
 *
 * Writes into DIR (default out/rfa):
 *   rfa_errors.csv  method (1 Roger, 2 minimum-state), lags, states (lag
 *                   states in the runtime's form), err_max, err_rms
 *                   (normalized by the largest term), err_kmax (frequency-
 *                   normalized maximum; aefin/rfa/rfa.h), seconds
 *   rfa_terms.csv   row, col, err (the kept fit's per-term normalized max)
 *   rfa_fit.csv     k, row, col, re, im, fit_re, fit_im (the table and the
 *                   kept fit at its reduced frequencies)
 *   rfa_curve.csv   k, re_1, im_1, re_2, ... (the kept fit's diagonal
 *                   terms on 200 reduced frequencies)
 *   rfa.bin         the kept fit (aefin/io/rfa_file.h), for aefin tables
 *   rfa.png         error against lags; the diagonal terms, table and fit
 *
 * Several --gaf (the tables of `aefin aero --mach M1,M2,...`, one per
 * Mach, on the same reduced frequencies, in order of rising Mach): one
 * fit over all of them (aef_rfa_fit_mach), the lag roots and (minimum-
 * state) D shared, so that the runtime can interpolate its tables in Mach
 * (aefin/rt/schedule.h). The errors in rfa_errors.csv and the choice are
 * then the worst over the Mach numbers; rfa_mach.csv (index, mach,
 * err_max, err_rms, err_kmax) has the kept fit's per Mach, and the files
 * above are written per Mach with the suffix _1, _2, ... (rfa_1.bin, the
 * fit at the first Mach, for `aefin tables --rfa rfa_1.bin --rfa
 * rfa_2.bin ...`).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "aefin/io/afile.h"
#include "aefin/io/case_rfa.h"
#include "aefin/io/csv.h"
#include "aefin/io/gaf_file.h"
#include "aefin/io/plot.h"
#include "aefin/io/rfa_file.h"
#include "aefin/rt/config.h"
#include "cli.h"
#include "commands.h"

static const char cmd[] = "rfa";

static void usage(FILE *fp)
{
    fprintf(fp, "usage: aefin rfa CASE.ini [--gaf FILE ...] [-o DIR]\n"
                "  --gaf FILE  gaf.bin from aefin aero, or its CSV form (default\n"
                "              out/aero/gaf.bin); repeated,\n"
                "              tables at rising Mach fitted together (shared lags)\n"
                "  -o DIR      output directory (default out/rfa; created)\n"
                "The case's [rfa] section sets the method, the lag sweep, the target error\n"
                "and the constraints (see the README).\n");
}

/* The options of one fit (a held A2, the apparent mass, is passed per Mach
 * to aef_rfa_fit_mach). */
static void fit_opts(const aef_case_rfa_t *c, aef_rfa_kind_t kind, unsigned m, aef_rfa_opts_t *o)
{
    aef_rfa_opts_default(o);
    o->kind = kind;
    o->nlag = m;
    o->optimize_roots = kind == AEF_RFA_MINSTATE && c->optimize;
    o->k_exact = kind == AEF_RFA_MINSTATE ? c->exact_k : 0.0;
    o->a2_zero = c->a2 == 1;
    o->weight_k = c->weight_k;
}

/* dir/NAME SFX.EXT (sfx "" or "_1", ...) in a new heap string. */
static char *suffixed(const char *dir, const char *name, const char *sfx, const char *ext)
{
    char file[96];
    snprintf(file, sizeof file, "%s%s.%s", name, sfx, ext);
    return aef_cli_join(dir, file);
}

static aef_status_t write_outputs(const char *dir, const char *sfx, const aef_gaf_file_t *g,
                                  const aef_rfa_t *r)
{
    static const char *const tn[3] = {"row", "col", "err"};
    static const char *const tu[3] = {"-", "-", "-"};
    static const char *const fn[7] = {"k", "row", "col", "re", "im", "fit_re", "fit_im"};
    static const char *const fu[7] = {"-", "-", "-", "m^2", "m^2", "m^2", "m^2"};
    const unsigned n = g->nm;
    char *tp = suffixed(dir, "rfa_terms", sfx, "csv"), *fp = suffixed(dir, "rfa_fit", sfx, "csv");
    double complex *Qp = malloc((size_t)n * n * sizeof *Qp);
    aef_csv_t csv;
    unsigned i, j, q;
    aef_status_t st = tp == NULL || fp == NULL || Qp == NULL ? AEF_ERR_NOMEM : AEF_OK;
    if (st == AEF_OK) {
        st = aef_csv_open(&csv, tp, "normalized maximum error per term", 3, tn, tu);
        for (i = 0; i < n && st == AEF_OK; ++i) {
            for (j = 0; j < n && st == AEF_OK; ++j) {
                const double row[3] = {i + 1.0, j + 1.0, r->err_term[(size_t)i * n + j]};
                st = aef_csv_row(&csv, row);
            }
        }
        if (st == AEF_OK) {
            st = aef_csv_close(&csv);
        }
    }
    if (st == AEF_OK) {
        st = aef_csv_open(&csv, fp, "the GAF table and the kept fit", 7, fn, fu);
        for (q = 0; q < g->nk && st == AEF_OK; ++q) {
            aef_rfa_eval(r, (double complex)I * g->k[q], Qp);
            for (i = 0; i < n && st == AEF_OK; ++i) {
                for (j = 0; j < n && st == AEF_OK; ++j) {
                    const double complex a = g->Q[((size_t)q * n + i) * n + j];
                    const double complex b = Qp[(size_t)i * n + j];
                    const double row[7] = {g->k[q], i + 1.0, j + 1.0, creal(a), cimag(a),
                                           creal(b), cimag(b)};
                    st = aef_csv_row(&csv, row);
                }
            }
        }
        if (st == AEF_OK) {
            st = aef_csv_close(&csv);
        }
    }
    if (st == AEF_OK) {
        /* the fit's diagonal terms on a fine grid, for the plot's lines:
         * k, re_1, im_1, re_2, ... */
        enum { NC = 200 };
        char **names = malloc((2 * (size_t)n + 1) * sizeof *names);
        const char **units = malloc((2 * (size_t)n + 1) * sizeof *units);
        double *row = malloc((2 * (size_t)n + 1) * sizeof *row);
        char *cp = suffixed(dir, "rfa_curve", sfx, "csv");
        st = names != NULL && units != NULL && row != NULL && cp != NULL ? AEF_OK : AEF_ERR_NOMEM;
        for (i = 0; i <= 2 * n && st == AEF_OK; ++i) {
            names[i] = malloc(16);
            st = names[i] != NULL ? AEF_OK : AEF_ERR_NOMEM;
            if (st == AEF_OK) {
                snprintf(names[i], 16, i == 0 ? "k" : i % 2 ? "re_%u" : "im_%u", (i + 1) / 2);
                units[i] = i == 0 ? "-" : "m^2";
            }
        }
        if (st == AEF_OK) {
            st = aef_csv_open(&csv, cp, "the kept fit's diagonal terms", 2 * (size_t)n + 1,
                              (const char *const *)names, units);
        }
        for (q = 0; q < NC && st == AEF_OK; ++q) {
            const double kq = g->k[0] + (g->k[g->nk - 1] - g->k[0]) * q / (NC - 1);
            aef_rfa_eval(r, (double complex)I * kq, Qp);
            row[0] = kq;
            for (j = 0; j < n; ++j) {
                row[1 + 2 * j] = creal(Qp[(size_t)j * n + j]);
                row[2 + 2 * j] = cimag(Qp[(size_t)j * n + j]);
            }
            st = aef_csv_row(&csv, row);
        }
        if (st == AEF_OK) {
            st = aef_csv_close(&csv);
        }
        for (i = 0; names != NULL && i <= 2 * n; ++i) {
            free(names[i]);
        }
        free(names);
        free(units);
        free(row);
        free(cp);
    }
    free(tp);
    free(fp);
    free(Qp);
    return st;
}

static aef_status_t plot(const char *dir, const char *sfx, unsigned n, double target)
{
    char script[4096], *ep = aef_cli_join(dir, "rfa_errors.csv");
    char *fp = suffixed(dir, "rfa_fit", sfx, "csv"), *png = suffixed(dir, "rfa", sfx, "png");
    char *cp = suffixed(dir, "rfa_curve", sfx, "csv");
    const unsigned nd = n < 4 ? n : 4;
    size_t len;
    unsigned j;
    aef_status_t st = AEF_ERR_NOMEM;
    if (ep != NULL && fp != NULL && png != NULL && cp != NULL) {
        len = (size_t)snprintf(
            script, sizeof script,
            "set datafile separator ','\nset multiplot layout 1,2\nset grid\nset logscale y\n"
            "set xlabel 'lag states'\nset ylabel 'normalized max error'\nset key top right\n"
            "plot '%s' every ::1 using ($1==1 ? $3 : 1/0):4 with linespoints title 'Roger', "
            "'' every ::1 using ($1==2 ? $3 : 1/0):4 with linespoints title 'minimum-state', "
            "'' every ::1 using ($1==1 ? $3 : 1/0):6 with linespoints dt 3 title 'Roger, per k', "
            "'' every ::1 using ($1==2 ? $3 : 1/0):6 with linespoints dt 3 title "
            "'minimum-state, per k', %g with lines dt 2 title 'target'\n"
            "unset logscale y\nset xlabel 'k'\nset ylabel 'Q_{jj}: table (points), fit (lines)'\n"
            "set key outside right\n"
            "plot ",
            ep, target);
        for (j = 1; j <= nd && len < sizeof script; ++j) {
            len += (size_t)snprintf(script + len, sizeof script - len,
                                    "'%s' every ::1 using ($2==%u && $3==%u ? $1 : 1/0):4 with "
                                    "points lc %u title 'Q%u%u re, im', '' every ::1 using "
                                    "($2==%u && $3==%u ? $1 : 1/0):5 with points lc %u "
                                    "notitle, '%s' every ::1 using 1:%u with lines lc %u "
                                    "notitle, '' every ::1 using 1:%u with lines lc %u "
                                    "notitle%s",
                                    fp, j, j, j, j, j, j, j, j, cp, 2 * j, j, 2 * j + 1, j,
                                    j < nd ? ", " : "\n");
        }
        if (len < sizeof script) {
            len += (size_t)snprintf(script + len, sizeof script - len, "unset multiplot\n");
        }
        st = len < sizeof script ? aef_plot_png(png, 1400, 550, script) : AEF_ERR_RANGE;
    }
    free(ep);
    free(fp);
    free(png);
    free(cp);
    return st;
}

/* The tables of the --gaf files: read, and checked to share the modes,
 * the reduced frequencies and b_ref, at rising Mach. 0, or 1 with a
 * message (the tables read so far freed, *n 0). */
static int read_tables(const char *const *paths, unsigned n, aef_gaf_file_t *g)
{
    unsigned i, q;
    for (i = 0; i < n; ++i) {
        char why[160] = "";
        const aef_status_t st = aef_gaf_read(paths[i], &g[i], why, sizeof why);
        int bad = 0;
        if (st != AEF_OK) {
            aef_cli_file_error(cmd, paths[i], st, why, "aero");
            bad = 1;
        } else if (i > 0 && (g[i].nm != g[0].nm || g[i].nk != g[0].nk ||
                             g[i].b_ref != g[0].b_ref)) {
            aef_cli_error(cmd, "%s: not the modes, reduced frequencies or b_ref of %s",
                          paths[i], paths[0]);
            bad = 2;
        } else if (i > 0 && !(g[i].mach > g[i - 1].mach)) {
            aef_cli_error(cmd, "%s: Mach %g after %g; give the tables in order of rising Mach",
                          paths[i], g[i].mach, g[i - 1].mach);
            bad = 2;
        }
        for (q = 0; bad == 0 && i > 0 && q < g[0].nk; ++q) {
            if (g[i].k[q] != g[0].k[q]) {
                aef_cli_error(cmd, "%s: reduced frequency %u is %g, %g in %s", paths[i], q + 1,
                              g[i].k[q], g[0].k[q], paths[0]);
                bad = 2;
            }
        }
        if (bad != 0) {
            unsigned j;
            for (j = 0; j < (bad == 2 ? i + 1 : i); ++j) {
                aef_gaf_file_free(&g[j]);
            }
            return 1;
        }
    }
    return 0;
}

/* The worst of the fits' error measures over the Mach numbers. */
static void worst(const aef_rfa_t *r, unsigned n, double *emax, double *erms, double *ekmax)
{
    unsigned i;
    *emax = *erms = *ekmax = 0.0;
    for (i = 0; i < n; ++i) {
        *emax = fmax(*emax, r[i].err_max);
        *erms = fmax(*erms, r[i].err_rms);
        *ekmax = fmax(*ekmax, r[i].err_kmax);
    }
}

static void free_fits(aef_rfa_t *r, unsigned n)
{
    unsigned i;
    for (i = 0; i < n; ++i) {
        aef_rfa_free(&r[i]);
    }
}

/* The kept fits: rfa.bin (one Mach) or rfa_1.bin, ... with their tables'
 * files and plots, and rfa_mach.csv. */
static aef_status_t write_kept(const char *dir, const aef_gaf_file_t *g, const aef_rfa_t *keep,
                               unsigned n, double target, int plotted)
{
    static const char *const mn[5] = {"index", "mach", "err_max", "err_rms", "err_kmax"};
    static const char *const mu[5] = {"-", "-", "-", "-", "-"};
    aef_status_t st = AEF_OK;
    unsigned i;
    for (i = 0; i < n && st == AEF_OK; ++i) {
        char sfx[16], *path;
        aef_rfa_meta_t meta;
        sfx[0] = '\0';
        if (n > 1) {
            snprintf(sfx, sizeof sfx, "_%u", i + 1);
        }
        meta.mach = g[i].mach;
        meta.b_ref = g[i].b_ref;
        meta.k_min = g[i].k[0];
        meta.k_max = g[i].k[g[i].nk - 1];
        path = suffixed(dir, "rfa", sfx, "bin");
        st = path != NULL ? aef_rfa_write(path, &keep[i], &meta) : AEF_ERR_NOMEM;
        free(path);
        if (st == AEF_OK) {
            st = write_outputs(dir, sfx, &g[i], &keep[i]);
        }
        if (st == AEF_OK && plotted) {
            st = plot(dir, sfx, g[i].nm, target);
        }
    }
    if (st == AEF_OK && n > 1) {
        char *path = aef_cli_join(dir, "rfa_mach.csv");
        aef_csv_t csv;
        st = path != NULL ? aef_csv_open(&csv, path, "the kept fit's errors per Mach", 5, mn, mu)
                          : AEF_ERR_NOMEM;
        for (i = 0; i < n && st == AEF_OK; ++i) {
            const double row[5] = {i + 1.0, g[i].mach, keep[i].err_max, keep[i].err_rms,
                                   keep[i].err_kmax};
            st = aef_csv_row(&csv, row);
        }
        if (st == AEF_OK) {
            st = aef_csv_close(&csv);
        }
        free(path);
    }
    return st;
}

int aef_cmd_rfa(int argc, char **argv)
{
    static const char *const en[7] = {"method",  "lags",     "states", "err_max",
                                      "err_rms", "err_kmax", "seconds"};
    static const char *const eu[7] = {"-", "-", "-", "-", "-", "-", "s"};
    const char *case_path = NULL, *gaf[AEF_MAX_MACH] = {"out/aero/gaf.bin"}, *dir = "out/rfa";
    aef_case_rfa_t c;
    aef_gaf_file_t g[AEF_MAX_MACH];
    aef_rfa_t keep[AEF_MAX_MACH];
    aef_csv_t csv;
    char err[512], *path = NULL;
    double *a2 = NULL;
    const double *a2p[AEF_MAX_MACH];
    const double complex *Qp[AEF_MAX_MACH];
    unsigned kind, m, keep_m = 0, ngaf = 0, i;
    double keep_err = HUGE_VAL, emax, erms, ekmax;
    int a, rc = 1, have_keep = 0, plotted;
    aef_status_t st;
    for (a = 1; a < argc; ++a) {
        if (strcmp(argv[a], "-h") == 0 || strcmp(argv[a], "--help") == 0) {
            usage(stdout);
            return 0;
        } else if (strcmp(argv[a], "-o") == 0 && a + 1 < argc) {
            dir = argv[++a];
        } else if (strcmp(argv[a], "--gaf") == 0 && a + 1 < argc) {
            if (ngaf == AEF_MAX_MACH) {
                aef_cli_error(cmd, "--gaf: more than %d tables (the runtime's AEF_MAX_MACH)",
                              AEF_MAX_MACH);
                return 2;
            }
            gaf[ngaf++] = argv[++a];
        } else if (argv[a][0] == '-' || case_path != NULL) {
            aef_cli_error(cmd, "unexpected argument '%s'", argv[a]);
            usage(stderr);
            return 2;
        } else {
            case_path = argv[a];
        }
    }
    if (case_path == NULL) {
        usage(stderr);
        return 2;
    }
    ngaf = ngaf > 0 ? ngaf : 1;
    st = aef_case_rfa_load(case_path, &c, err, sizeof err);
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s", st == AEF_ERR_PARSE ? err : aef_status_str(st));
        return 1;
    }
    if (read_tables(gaf, ngaf, g) != 0) {
        return 1;
    }
    memset(keep, 0, sizeof keep);
    a2 = malloc((size_t)ngaf * g[0].nm * g[0].nm * sizeof *a2);
    for (i = 0; i < ngaf; ++i) {
        if (a2 == NULL ||
            aef_rfa_apparent_mass(g[i].nk, g[i].k, g[i].nm, g[i].Q,
                                  a2 + (size_t)i * g[0].nm * g[0].nm) != AEF_OK) {
            aef_cli_error(cmd, "%s: the apparent mass needs two reduced frequencies", gaf[i]);
            goto out;
        }
        a2p[i] = a2 + (size_t)i * g[0].nm * g[0].nm;
        Qp[i] = g[i].Q;
    }
    st = aef_mkdirs(dir);
    path = aef_cli_join(dir, "rfa_errors.csv");
    if (st == AEF_OK) {
        st = path != NULL ? aef_csv_open(&csv, path,
                                         ngaf > 1 ? "fit error against lags, the worst Mach's"
                                                  : "fit error against lags",
                                         7, en, eu)
                          : AEF_ERR_NOMEM;
    }
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s: %s", dir, aef_status_str(st));
        goto out;
    }
    if (ngaf > 1) {
        aef_cli_progress(cmd, "%u modes, %u reduced frequencies %g..%g, Mach %g to %g (%u "
                              "tables, lags shared); lags 1..%u%s",
                         g[0].nm, g[0].nk, g[0].k[0], g[0].k[g[0].nk - 1], g[0].mach,
                         g[ngaf - 1].mach, ngaf, c.max_lags,
                         c.optimize ? ", minimum-state roots optimized" : "");
    } else {
        aef_cli_progress(cmd, "%u modes, %u reduced frequencies %g..%g, Mach %g; lags 1..%u%s",
                         g[0].nm, g[0].nk, g[0].k[0], g[0].k[g[0].nk - 1], g[0].mach,
                         c.max_lags, c.optimize ? ", minimum-state roots optimized" : "");
    }
    for (kind = 0; kind < 2 && st == AEF_OK; ++kind) {
        for (m = 1; m <= c.max_lags && st == AEF_OK; ++m) {
            aef_rfa_opts_t o;
            aef_rfa_t r[AEF_MAX_MACH];
            const double t0 = aef_cli_now();
            aef_status_t sf;
            fit_opts(&c, (aef_rfa_kind_t)kind, m, &o);
            sf = aef_rfa_fit_mach(ngaf, g[0].nk, g[0].k, g[0].nm, Qp, c.a2 == 2 ? a2p : NULL, &o,
                                  r);
            if (sf == AEF_ERR_RANGE) {
                aef_cli_progress(cmd, "%s with %u lags: not fitted (%u reduced frequencies are "
                                      "too few for its unknowns)",
                                 kind == 0 ? "Roger" : "minimum-state", m, g[0].nk);
                continue;
            }
            if (sf != AEF_OK) {
                aef_cli_error(cmd, "%s with %u lags: %s", kind == 0 ? "Roger" : "minimum-state",
                              m, aef_status_str(sf));
                st = sf;
                break;
            }
            worst(r, ngaf, &emax, &erms, &ekmax);
            {
                const double row[7] = {kind + 1.0, m,     r[0].nl, emax,
                                       erms,       ekmax, aef_cli_now() - t0};
                st = aef_csv_row(&csv, row);
            }
            aef_cli_progress(cmd, "%-13s %u lags (%3u states): max %.4f, rms %.4f, "
                                  "frequency-normalized max %.4f%s",
                             kind == 0 ? "Roger" : "minimum-state", m, r[0].nl, emax, erms,
                             ekmax, ngaf > 1 ? " (the worst Mach's)" : "");
            /* keep: the asked count, or the smallest within target that
             * fits the runtime (else the best that fits) */
            if ((aef_rfa_kind_t)kind == c.kind &&
                (c.lags > 0 ? m == c.lags
                            : r[0].nl <= AEF_MAX_LAGS && !(keep_err <= c.target) &&
                                  (emax <= c.target || emax < keep_err))) {
                free_fits(keep, ngaf);
                memcpy(keep, r, ngaf * sizeof r[0]);
                keep_m = m;
                keep_err = emax;
                have_keep = 1;
            } else {
                free_fits(r, ngaf);
            }
        }
    }
    if (st == AEF_OK) {
        st = aef_csv_close(&csv);
    } else {
        aef_csv_abort(&csv);
    }
    if (st != AEF_OK || !have_keep) {
        if (st == AEF_OK) {
            aef_cli_error(cmd, "no %s fit to keep (lags %u of at most %u?)",
                          c.kind == AEF_RFA_ROGER ? "Roger" : "minimum-state", c.lags,
                          c.max_lags);
        }
        goto out;
    }
    if (!(keep_err <= c.target)) {
        aef_cli_progress(cmd, "warning: no fit within the target %g that fits the runtime's %d lag "
                              "states; kept the best, %.4f",
                         c.target, AEF_MAX_LAGS, keep_err);
    }
    plotted = aef_plot_available();
    st = write_kept(dir, g, keep, ngaf, c.target, plotted);
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s: %s", dir, aef_status_str(st));
        goto out;
    }
    worst(keep, ngaf, &emax, &erms, &ekmax);
    aef_cli_progress(cmd, "kept: %s, %u lags (%u lag states), normalized max error %.4f, "
                          "frequency-normalized %.4f%s",
                     c.kind == AEF_RFA_ROGER ? "Roger" : "minimum-state", keep_m, keep[0].nl,
                     emax, ekmax, ngaf > 1 ? " (the worst Mach's)" : "");
    if (ngaf > 1) {
        aef_cli_progress(cmd, "wrote %s/rfa_errors.csv, rfa_mach.csv and per Mach rfa_N.bin, "
                              "rfa_terms_N.csv, rfa_fit_N.csv, rfa_curve_N.csv%s (N = 1..%u)",
                         dir, plotted ? ", rfa_N.png" : "", ngaf);
    } else {
        aef_cli_progress(cmd, "wrote %s/rfa_errors.csv, rfa_terms.csv, rfa_fit.csv, "
                              "rfa_curve.csv, rfa.bin%s",
                         dir, plotted ? ", rfa.png" : "");
    }
    rc = 0;
out:
    if (have_keep) {
        free_fits(keep, ngaf);
    }
    free(path);
    free(a2);
    for (i = 0; i < ngaf; ++i) {
        aef_gaf_file_free(&g[i]);
    }
    return rc;
}
