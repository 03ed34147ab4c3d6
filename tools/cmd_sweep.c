/*
 * `aefin sweep`: the bifurcation diagram of a model table in the time
 * domain (aefin/sim/bifurcation.h): airspeed sweeps up and down from several
 * initial amplitudes, by the runtime's integrator, CVODE or both, drawn
 * against the describing-function branches of `aefin lco`.
 *
 *   aefin sweep TABLE.blob --speeds U0,U1,N [--density RHO] [--amplitudes A1,A2,...]
 *               [--time T] [--dt H] [--integrator runtime|cvode|both] [--bdf]
 *               [--lco lco.csv] [-o DIR]
 *
 * Writes into DIR (default out/sweep):
 *   sweep.csv        integrator (1 runtime, 2 CVODE), start (initial
 *                    amplitude, half-gaps), dir (+1 up, -1 down), U (m/s),
 *                    U_ratio (to the table's own linear flutter speed,
 *                    joints in contact), motion (aefin/sim/lco_extract.h code),
 *                    period, amplitude, bias (half-gaps), frequency (Hz)
 *   bifurcation.png  the amplitude of every sustained oscillation (limit
 *                    cycles; quasi-periodic or chaotic motion marked apart)
 *                    against U, up and down, with the lco.csv branches
 * and prints each integrator's time (and their ratio).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "aefin/io/afile.h"
#include "aefin/sim/bifurcation.h"
#include "aefin/io/csv.h"
#include "aefin/flutter/model_flutter.h"
#include "aefin/io/plot.h"
#include "aefin/io/table.h"
#include "cli.h"
#include "commands.h"

static const char cmd[] = "sweep";

#define MAX_AMPS 8

static void usage(FILE *fp)
{
    fprintf(fp,
            "usage: aefin sweep TABLE.blob --speeds U0,U1,N [--density RHO]\n"
            "                   [--amplitudes A1,A2,...] [--time T] [--dt H]\n"
            "                   [--integrator runtime|cvode|both] [--bdf] [--lco lco.csv]\n"
            "                   [-o DIR]\n"
            "  --speeds U0,U1,N  N speeds from U0 to U1 m/s (up, then down)\n"
            "  --density RHO     kg/m^3 (default 1.225)\n"
            "  --amplitudes A    initial joint amplitudes, half-gaps (default 2; at most %d)\n"
            "  --time T          simulated time per speed, s (default 2)\n"
            "  --dt H            step and output interval, s (default 1e-4)\n"
            "  --integrator I    runtime, cvode or both (default runtime)\n"
            "  --bdf             CVODE's BDF (stiff) instead of Adams\n"
            "  --lco FILE        aefin lco's lco.csv, drawn in the plot\n"
            "  -o DIR            output directory (default out/sweep; created)\n",
            MAX_AMPS);
}

static aef_status_t plot(const char *dir, const char *lco)
{
    char script[2048], *csv = aef_cli_join(dir, "sweep.csv"), *png = aef_cli_join(dir, "bifurcation.png");
    aef_status_t st = AEF_ERR_NOMEM;
    if (csv != NULL && png != NULL) {
        const int len = snprintf(
            script, sizeof script,
            "set datafile separator ','\nset grid\nset key top left\nset xlabel 'U (m/s)'\n"
            "set ylabel 'amplitude / half-gap'\n"
            "plot '%s' every ::1 using ($3>0 && $6==1 ? $4 : 1/0):8 with points pt 1 ps 1.5 "
            "title 'LCO, sweep up', '' every ::1 using ($3<0 && $6==1 ? $4 : 1/0):8 with points "
            "pt 6 ps 1.5 title 'LCO, sweep down', '' every ::1 using ($3>0 && ($6==2 || $6==3) ? "
            "$4 : 1/0):8 with points pt 2 title 'not periodic, up', '' every ::1 using ($3<0 && "
            "($6==2 || $6==3) ? $4 : 1/0):8 with points pt 4 title 'not periodic, down'"
            "%s%s%s%s%s\n",
            csv, lco != NULL ? ", '" : "", lco != NULL ? lco : "",
            lco != NULL ? "' every ::1 using ($1==1 && $10==0 ? $4 : 1/0):2 with lines title "
                          "'describing function, K_{theta}', '"
                        : "",
            lco != NULL ? lco : "",
            lco != NULL ? "' every ::1 using ($1==2 && $10==0 ? $4 : 1/0):2 with lines title "
                          "'describing function, dynamic stiffness'"
                        : "");
        st = len > 0 && (size_t)len < sizeof script ? aef_plot_png(png, 1000, 650, script)
                                                    : AEF_ERR_RANGE;
    }
    free(csv);
    free(png);
    return st;
}

int aef_cmd_sweep(int argc, char **argv)
{
    static const char *const names[10] = {"integrator", "start",  "dir",    "U",    "U_ratio",
                                          "motion",     "period", "amplitude", "bias", "frequency"};
    static const char *const units[10] = {"-", "delta", "-", "m/s", "-", "-", "-", "delta",
                                          "delta", "Hz"};
    const char *blob_path = NULL, *dir = "out/sweep", *lco = NULL;
    double rho = 1.225, T = 2.0, dt = 1e-4, u0 = 0.0, u1 = 0.0, amps[MAX_AMPS] = {2.0}, uf = 0.0;
    double wf, secs[2] = {0.0, 0.0};
    unsigned nu = 0, na = 1, i, k, g;
    int a, rc = 1, run[2] = {1, 0}, bdf = 0;
    void *blob = NULL;
    aef_model_t m;
    aef_bif_point_t *pts = NULL;
    double *U = NULL, x0[AEF_MAX_STATES];
    aef_csv_t csv;
    char *path = NULL;
    aef_status_t st;
    for (a = 1; a < argc; ++a) {
        const char *o = argv[a];
        if (strcmp(o, "-h") == 0 || strcmp(o, "--help") == 0) {
            usage(stdout);
            return 0;
        } else if (strcmp(o, "-o") == 0 && a + 1 < argc) {
            dir = argv[++a];
        } else if (strcmp(o, "--integrator") == 0 && a + 1 < argc) {
            if (aef_cli_integrator(cmd, argv[++a], run) != 0) {
                return 2;
            }
        } else if (strcmp(o, "--lco") == 0 && a + 1 < argc) {
            lco = argv[++a];
        } else if (strcmp(o, "--bdf") == 0) {
            bdf = 1;
        } else if (strcmp(o, "--speeds") == 0 && a + 1 < argc) {
            double sp[3];
            unsigned ns;
            if (aef_cli_list(cmd, "--speeds", argv[++a], 0.0, 1e9, 3, sp, &ns) != 0) {
                return 2;
            }
            if (ns != 3 || !(sp[0] > 0.0) || !(sp[1] > sp[0]) || sp[2] != floor(sp[2]) ||
                sp[2] < 2.0 || sp[2] > 10000.0) {
                aef_cli_error(cmd, "--speeds: want U0,U1,N with 0 < U0 < U1 and N a whole "
                                   "number 2..10000");
                return 2;
            }
            u0 = sp[0];
            u1 = sp[1];
            nu = (unsigned)sp[2];
        } else if (strcmp(o, "--amplitudes") == 0 && a + 1 < argc) {
            if (aef_cli_list(cmd, "--amplitudes", argv[++a], 1e-9, 1e6, MAX_AMPS, amps, &na) !=
                0) {
                return 2;
            }
        } else if (a + 1 < argc && (strcmp(o, "--density") == 0 || strcmp(o, "--time") == 0 ||
                                    strcmp(o, "--dt") == 0)) {
            double *dst = strcmp(o, "--density") == 0 ? &rho : strcmp(o, "--time") == 0 ? &T : &dt;
            if (aef_cli_double(cmd, o, argv[++a], dst == &rho ? 0.0 : 1e-9, 1e9, dst) != 0) {
                return 2;
            }
        } else if (o[0] == '-' || blob_path != NULL) {
            aef_cli_error(cmd, "unexpected argument '%s'", o);
            usage(stderr);
            return 2;
        } else {
            blob_path = o;
        }
    }
    if (blob_path == NULL || nu == 0) {
        aef_cli_error(cmd, "%s", blob_path == NULL ? "no table" : "--speeds is required");
        usage(stderr);
        return 2;
    }
    st = aef_table_read_blob(blob_path, &blob, &m);
    if (st != AEF_OK || m.nj == 0) {
        aef_cli_error(cmd, "%s: %s", blob_path,
                      st != AEF_OK ? aef_status_str(st) : "a table without joints has no LCO");
        free(blob);
        return 1;
    }
    if (aef_model_flutter(&m, rho, u1 / 400.0, 3.0 * u1, 600, &uf, &wf) != AEF_OK) {
        uf = (double)NAN;
    }
    U = malloc(nu * sizeof *U);
    pts = malloc((2 * (size_t)nu - 1) * sizeof *pts);
    path = aef_cli_join(dir, "sweep.csv");
    st = U == NULL || pts == NULL || path == NULL ? AEF_ERR_NOMEM : aef_mkdirs(dir);
    if (st == AEF_OK) {
        st = aef_csv_open(&csv, path, "time-domain sweeps: what each run settled into", 10,
                          names, units);
    }
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s: %s", dir, aef_status_str(st));
        goto out;
    }
    for (i = 0; i < nu; ++i) {
        U[i] = u0 + (u1 - u0) * i / (nu - 1);
    }
    aef_cli_progress(cmd, "%s: linear flutter of the table (joints in contact) %.2f m/s; %u speeds "
                          "%g..%g m/s up and down, %u start%s, %g s each",
                     blob_path, uf, nu, u0, u1, na, na == 1 ? "" : "s", T);
    for (g = 0; g < 2 && st == AEF_OK; ++g) {
        double t0;
        if (!run[g]) {
            continue;
        }
        t0 = aef_cli_now();
        for (k = 0; k < na && st == AEF_OK; ++k) {
            st = aef_model_start(&m, 0, amps[k], x0);
            if (st == AEF_OK) {
                st = aef_bif_sweep(&m, rho, nu, U, x0,
                                   g == 0 ? AEF_INTEGRATOR_RUNTIME
                                   : bdf  ? AEF_INTEGRATOR_CVODE_BDF
                                          : AEF_INTEGRATOR_CVODE,
                                   T, dt, 0.5, pts);
            }
            for (i = 0; i < 2 * nu - 1 && st == AEF_OK; ++i) {
                const aef_extract_t *e = &pts[i].ex;
                const double row[10] = {g + 1.0,     amps[k],  pts[i].dir,   pts[i].U,
                                        pts[i].U / uf, e->motion, e->period_count,
                                        e->amplitude, e->bias,  e->frequency};
                st = aef_csv_row(&csv, row);
            }
        }
        secs[g] = aef_cli_now() - t0;
        if (st == AEF_OK) {
            aef_cli_progress(cmd, "%s: %u runs in %.2f s", g == 0 ? "runtime" : "CVODE",
                             na * (2 * nu - 1), secs[g]);
        }
    }
    if (st == AEF_OK) {
        st = aef_csv_close(&csv);
    } else {
        aef_cli_error(cmd, "%s", aef_status_str(st));
        aef_csv_abort(&csv);
        goto out;
    }
    if (run[0] && run[1]) {
        aef_cli_progress(cmd, "CVODE / runtime time: %.1f", secs[1] / secs[0]);
    }
    if (st == AEF_OK && aef_plot_available() && plot(dir, lco) != AEF_OK) {
        aef_cli_error(cmd, "%s: bifurcation.png failed", dir);
        goto out;
    }
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s: %s", dir, aef_status_str(st));
        goto out;
    }
    aef_cli_progress(cmd, "wrote %s/sweep.csv%s", dir, aef_plot_available() ? ", bifurcation.png" : "");
    rc = 0;
out:
    free(U);
    free(pts);
    free(path);
    free(blob);
    return rc;
}
