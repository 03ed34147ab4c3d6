/*
 * `aefin df`: describing-function curves of the freeplay spring and its
 * relatives, as CSV files and (with gnuplot) a PNG.
 *
 *   aefin df [-o DIR] [--amax X] [-n N]
 *
 * Writes DIR/df_single.csv (single-input ratios against A/delta),
 * DIR/df_bias.csv (dual-input ratios for biased motion) and DIR/df.png,
 * and prints a table of K_eq/k at selected amplitudes on stdout.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/io/afile.h"
#include "aefin/io/csv.h"
#include "aefin/io/plot.h"
#include "aefin/rt/df.h"
#include "cli.h"
#include "commands.h"

static const char cmd[] = "df";

/* Springs of the single-input file, per unit k and delta. */
#define BILINEAR_KGAP 0.25 /* k_gap/k of the bilinear curve */
#define PRELOAD_P 0.1      /* preload/(k delta) of the preloaded curve */

static const double bias_list[] = {0.5, 1.5, 2.0}; /* B/delta */
#define NBIAS (sizeof bias_list / sizeof bias_list[0])

static void df_usage(FILE *fp)
{
    fprintf(fp,
            "usage: aefin df [-o DIR] [--amax X] [-n N]\n"
            "  -o DIR     output directory (default out/df; created)\n"
            "  --amax X   largest amplitude ratio A/delta (default 10, 1..1e6)\n"
            "  -n N       points per curve (default 401, 2..100000)\n"
            "writes DIR/df_single.csv, DIR/df_bias.csv and, with gnuplot,\n"
            "DIR/df.png; the CSV format is described in README.md.\n");
}

static aef_status_t write_single(const char *path, double amax, long n)
{
    static const char *const names[] = {
        "a_over_delta", "freeplay",     "freeplay_dA_delta",
        "bilinear",     "preload",      "freeplay_static_b0"};
    static const char *const units[] = {"-", "-", "-", "-", "-", "-"};
    aef_df_spring_t bil = {1.0, BILINEAR_KGAP, 1.0, 0.0, 0.0};
    aef_df_spring_t pre = {1.0, 0.0, 1.0, 0.0, PRELOAD_P};
    aef_df_spring_t fp = {1.0, 0.0, 1.0, 0.0, 0.0};
    aef_csv_t csv;
    aef_status_t st;
    long i;
    st = aef_csv_open(&csv, path,
                      "single-input describing functions, K_eq/k against "
                      "A/delta (delta = 1, k = 1)",
                      6, names, units);
    if (st != AEF_OK) {
        return st;
    }
    aef_csv_comment(&csv, "freeplay: the reference paper's Eq. 12");
    aef_csv_comment(&csv, "freeplay_dA_delta: delta d(K_eq/k)/dA");
    aef_csv_comment(&csv, "bilinear: k_gap/k = 0.25 inside the gap");
    aef_csv_comment(&csv, "preload: freeplay with a contact preload of 0.1 k delta");
    aef_csv_comment(&csv, "freeplay_static_b0: incremental static ratio at zero bias");
    for (i = 0; i < n && st == AEF_OK; ++i) {
        double a = amax * (double)i / (double)(n - 1), row[6];
        aef_df_result_t r;
        row[0] = a;
        st = aef_df_freeplay(a, 1.0, &row[1]);
        if (st == AEF_OK) {
            row[2] = 0.0;
            if (a > 0.0) {
                st = aef_df_freeplay_dA(a, 1.0, &row[2]);
            }
        }
        if (st == AEF_OK) {
            st = aef_df_spring_ratio(&bil, a, &row[3]);
        }
        if (st == AEF_OK) {
            /* At A = delta exactly the preload is touched for an instant:
             * the ratio is 0 (its limit from both sides) but its slope is
             * unbounded, which aef_df_dual reports as AEF_ERR_SINGULAR. */
            if (a != 1.0) {
                st = aef_df_spring_ratio(&pre, a, &row[4]);
            } else {
                row[4] = 0.0;
            }
        }
        if (st == AEF_OK) {
            st = aef_df_dual(&fp, a, 0.0, &r);
            row[5] = r.static_ratio;
        }
        if (st == AEF_OK) {
            st = aef_csv_row(&csv, row);
        }
    }
    if (st != AEF_OK) {
        aef_csv_abort(&csv);
        return st;
    }
    return aef_csv_close(&csv);
}

static aef_status_t write_bias(const char *path, double amax, long n)
{
    const char *names[1 + 2 * NBIAS], *units[1 + 2 * NBIAS];
    char name_buf[2 * NBIAS][32];
    aef_df_spring_t fp = {1.0, 0.0, 1.0, 0.0, 0.0};
    aef_csv_t csv;
    aef_status_t st;
    size_t j;
    long i;
    names[0] = "a_over_delta";
    units[0] = "-";
    for (j = 0; j < NBIAS; ++j) {
        snprintf(name_buf[2 * j], sizeof name_buf[0], "dynamic_b%g",
                 bias_list[j]);
        snprintf(name_buf[2 * j + 1], sizeof name_buf[0], "static_b%g",
                 bias_list[j]);
        names[1 + 2 * j] = name_buf[2 * j];
        names[2 + 2 * j] = name_buf[2 * j + 1];
        units[1 + 2 * j] = "-";
        units[2 + 2 * j] = "-";
    }
    st = aef_csv_open(&csv, path,
                      "dual-input describing functions of freeplay, motion "
                      "B + A sin(wt), delta = 1, k = 1",
                      1 + 2 * NBIAS, names, units);
    if (st != AEF_OK) {
        return st;
    }
    aef_csv_comment(&csv, "dynamic_bX: first-harmonic K_A/k at B/delta = X");
    aef_csv_comment(&csv, "static_bX: mean-force ratio N_B/k at B/delta = X");
    for (i = 0; i < n && st == AEF_OK; ++i) {
        double a = amax * (double)i / (double)(n - 1), row[1 + 2 * NBIAS];
        row[0] = a;
        for (j = 0; j < NBIAS && st == AEF_OK; ++j) {
            aef_df_result_t r;
            st = aef_df_dual(&fp, a, bias_list[j], &r);
            row[1 + 2 * j] = r.dynamic_ratio;
            row[2 + 2 * j] = r.static_ratio;
        }
        if (st == AEF_OK) {
            st = aef_csv_row(&csv, row);
        }
    }
    if (st != AEF_OK) {
        aef_csv_abort(&csv);
        return st;
    }
    return aef_csv_close(&csv);
}

static aef_status_t write_plot(const char *png, const char *single,
                               const char *bias, double amax)
{
    char script[4096];
    int len = snprintf(
        script, sizeof script,
        "set datafile separator ','\n"
        "set datafile commentschars '#'\n"
        "set multiplot layout 1,2\n"
        "set grid\n"
        "set key bottom right\n"
        "set xrange [0:%g]\n"
        "set yrange [0:1.3]\n"
        "set xlabel 'amplitude ratio A/{/Symbol d}'\n"
        "set ylabel 'equivalent stiffness ratio K_{eq}/k'\n"
        "set title 'single input'\n"
        "plot '%s' using 1:2 with lines lw 2 title 'freeplay (Eq. 12)', \\\n"
        "     '' using 1:4 with lines lw 2 title 'bilinear, k_{gap}/k = 0.25', \\\n"
        "     '' using 1:5 with lines lw 2 title 'freeplay + preload 0.1 k{/Symbol d}', \\\n"
        "     '' using 1:6 with lines dt 2 title 'freeplay, static (B -> 0)'\n"
        "set title 'freeplay with bias B'\n"
        "set yrange [0:1.05]\n"
        "plot '%s' using 1:2 with lines lw 2 lc 1 title 'dynamic, B/{/Symbol d} = 0.5', \\\n"
        "     '' using 1:3 with lines dt 2 lc 1 title 'static, B/{/Symbol d} = 0.5', \\\n"
        "     '' using 1:4 with lines lw 2 lc 2 title 'dynamic, B/{/Symbol d} = 1.5', \\\n"
        "     '' using 1:5 with lines dt 2 lc 2 title 'static, B/{/Symbol d} = 1.5', \\\n"
        "     '' using 1:6 with lines lw 2 lc 3 title 'dynamic, B/{/Symbol d} = 2', \\\n"
        "     '' using 1:7 with lines dt 2 lc 3 title 'static, B/{/Symbol d} = 2'\n"
        "unset multiplot\n",
        amax, single, bias);
    if (len < 0 || (size_t)len >= sizeof script || strchr(single, '\'') ||
        strchr(bias, '\'')) {
        return AEF_ERR_RANGE;
    }
    return aef_plot_png(png, 1400, 560, script);
}

static void print_table(void)
{
    static const double a_list[] = {1.0, 1.2, 1.5, 2.0, 3.0, 5.0, 10.0, 100.0};
    static const double r_list[] = {0.1, 0.2, 0.5, 0.8, 0.9};
    size_t i;
    printf("freeplay describing function (Eq. 12)\n");
    printf("  %10s  %12s\n", "A/delta", "K_eq/k");
    for (i = 0; i < sizeof a_list / sizeof a_list[0]; ++i) {
        double r = 0.0;
        aef_df_freeplay(a_list[i], 1.0, &r);
        printf("  %10.4g  %12.6f\n", a_list[i], r);
    }
    printf("inverse: amplitude for a wanted stiffness ratio\n");
    printf("  %10s  %12s\n", "K_eq/k", "A/delta");
    for (i = 0; i < sizeof r_list / sizeof r_list[0]; ++i) {
        double x = 0.0;
        aef_df_freeplay_inverse(r_list[i], &x);
        printf("  %10.4g  %12.4f\n", r_list[i], x);
    }
}

int aef_cmd_df(int argc, char **argv)
{
    const char *dir = "out/df";
    double amax = 10.0;
    long n = 401;
    char *single = NULL, *bias = NULL, *png = NULL;
    aef_status_t st;
    int i, rc = 1;
    for (i = 1; i < argc; ++i) {
        const char *opt = argv[i];
        const char *val = (i + 1 < argc) ? argv[i + 1] : NULL;
        if (strcmp(opt, "--help") == 0 || strcmp(opt, "-h") == 0) {
            df_usage(stdout);
            return 0;
        } else if (strcmp(opt, "--quiet") == 0 || strcmp(opt, "-q") == 0) {
            aef_cli_quiet = 1;
        } else if (strcmp(opt, "-o") == 0) {
            if (val == NULL) {
                aef_cli_error(cmd, "-o: missing directory");
                return 2;
            }
            dir = val;
            ++i;
        } else if (strcmp(opt, "--amax") == 0) {
            if (aef_cli_double(cmd, opt, val, 1.0, 1e6, &amax)) {
                return 2;
            }
            ++i;
        } else if (strcmp(opt, "-n") == 0) {
            if (aef_cli_int(cmd, opt, val, 2, 100000, &n)) {
                return 2;
            }
            ++i;
        } else {
            aef_cli_error(cmd, "unknown option '%s'", opt);
            df_usage(stderr);
            return 2;
        }
    }
    if (aef_mkdirs(dir) != AEF_OK) {
        aef_cli_error(cmd, "%s: cannot create directory", dir);
        return 1;
    }
    single = aef_cli_join(dir, "df_single.csv");
    bias = aef_cli_join(dir, "df_bias.csv");
    png = aef_cli_join(dir, "df.png");
    if (single == NULL || bias == NULL || png == NULL) {
        aef_cli_error(cmd, "out of memory");
        goto done;
    }
    aef_cli_progress(cmd, "step 1/3: %s (%ld points)", single, n);
    st = write_single(single, amax, n);
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s: %s", single, aef_status_str(st));
        goto done;
    }
    aef_cli_progress(cmd, "step 2/3: %s", bias);
    st = write_bias(bias, amax, n);
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s: %s", bias, aef_status_str(st));
        goto done;
    }
    if (aef_plot_available()) {
        aef_cli_progress(cmd, "step 3/3: %s", png);
        st = write_plot(png, single, bias, amax);
        if (st != AEF_OK) {
            aef_cli_error(cmd, "%s: gnuplot failed: %s", png,
                          aef_status_str(st));
            goto done;
        }
    } else {
        aef_cli_progress(cmd, "step 3/3: gnuplot not found, no PNG "
                              "(tools/install-deps.sh installs it)");
    }
    print_table();
    rc = 0;
done:
    free(single);
    free(bias);
    free(png);
    return rc;
}
