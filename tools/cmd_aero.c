/*
 * `aefin aero`: unsteady aerodynamics of a fin case and the generalized
 * aerodynamic forces of its modes.
 *
 *   aefin aero CASE.ini [--modes FILE | --box-modes FILE.csv] [-o DIR]
 *                       [--scheme S] [--mem MB] [--mach M1,M2,...]
 *
 * Reads the case's [planform] and [aero] (aefin/io/case_fin.h) and a modes
 * file (aefin/io/modes_file.h, written by aefin modes: fm_basis.bin), splines
 * the modes' normal displacement u_z to the boxes of the lower and the
 * folding fin (aefin/aero/box_modes.h) and computes Q(ik) at the case's reduced
 * frequencies (aefin/aero/gaf.h) by its scheme (aefin/aero/dlm.h). With --box-modes
 * the modes are given at the boxes instead, in the columns hd1, hc1,
 * dhdx1, hd2, ... of a CSV with one row per box (boxes.csv's form; its
 * xd, yd, zd columns, when present, must match the case's boxes).
 *
 * A structure case (aefin/io/case_struct.h) with a [wing] section is a
 * beam-model wing (aefin/io/case_wing.h, aero_wing.h): its modes file
 * (default out/modes/modes.bin) gives the beam's deflection and twist,
 * strip theory or a doublet lattice the GAFs (gaf.bin, gaf.csv only).
 *
 * Writes into DIR (default out/aero): gaf.bin and gaf.csv
 * (aefin/io/gaf_file.h), boxes.csv (the boxes: doublet and control points,
 * normal, area, chord, and the modes at them) and (with gnuplot) gaf.png.
 *
 * --mach replaces the case's [aero] mach: one value, the same files at
 * that Mach; a list of rising Mach numbers (at most AEF_MAX_MACH, the
 * runtime's schedule), the GAFs at each on the same reduced frequencies,
 * gaf_1.bin, gaf_1.csv, gaf_1.png, gaf_2.bin, ... in the list's order
 * and mach.csv (columns index, mach), for `aefin rfa --gaf gaf_1.bin
 * --gaf gaf_2.bin ...` (a fit over all of them) and a table schedule.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/aero/box_modes.h"
#include "aefin/io/case_fin.h"
#include "aefin/io/csv.h"
#include "aefin/aero/fin_panels.h"
#include "aefin/aero/gaf.h"
#include "aefin/io/gaf_file.h"
#include "aefin/io/ini_lines.h"
#include "aefin/io/modes_file.h"
#include "aefin/io/plot.h"
#include "aefin/rt/config.h"
#include "aero_wing.h"
#include "cli.h"
#include "commands.h"

static const char cmd[] = "aero";

static void aero_usage(FILE *fp)
{
    fprintf(fp,
            "usage: aefin aero CASE.ini [--modes FILE | --box-modes FILE.csv] [-o DIR]\n"
            "                  [--scheme S] [--mem MB]\n"
            "  --modes FILE  modes file from aefin modes (default out/modes/fm_basis.bin)\n"
            "  --box-modes F modes at the boxes: CSV with columns hd1,hc1,dhdx1,hd2,...\n"
            "                (m, m, -; boxes.csv of an earlier run has this form)\n"
            "  -o DIR        output directory (default out/aero; created)\n"
            "  --scheme S    dhm, parabolic or quartic (default: the case's [aero] scheme)\n"
            "  --mem MB      memory for the kernel matrices of a batch of reduced\n"
            "                frequencies (default 512)\n"
            "  --mach LIST   Mach number(s) instead of the case's [aero] mach; a rising\n"
            "                list (at most %d) writes gaf_1.bin, gaf_2.bin, ... and mach.csv\n",
            AEF_MAX_MACH);
}

/* Modes at the boxes from a CSV (see the file's comment): *nm and the
 * arrays (nm x nbox each, malloc'ed) on success; 0, or 1 with a message. */
static int load_box_modes(const char *path, const aef_aero_mesh_t *mesh, double tol,
                          unsigned *nm, double **hd, double **hc, double **dhc)
{
    aef_csv_table_t t;
    char err[512], name[32];
    unsigned j, b;
    long cx;
    if (aef_csv_read(path, &t, err, sizeof err) != AEF_OK) {
        aef_cli_error(cmd, "%s", err);
        return 1;
    }
    for (j = 0;; ++j) {
        snprintf(name, sizeof name, "hd%u", j + 1);
        if (aef_csv_column(&t, name) < 0) {
            break;
        }
    }
    if (j == 0 || t.nrow != mesh->nbox) {
        aef_cli_error(cmd, "%s: want columns hd1, hc1, dhdx1, ... and %u rows (one per box), "
                           "found %s and %zu rows",
                      path, mesh->nbox, j == 0 ? "no hd1" : "the columns", t.nrow);
        aef_csv_table_free(&t);
        return 1;
    }
    *nm = j;
    *hd = malloc((size_t)j * mesh->nbox * sizeof **hd);
    *hc = malloc((size_t)j * mesh->nbox * sizeof **hc);
    *dhc = malloc((size_t)j * mesh->nbox * sizeof **dhc);
    if (*hd == NULL || *hc == NULL || *dhc == NULL) {
        aef_cli_error(cmd, "%s", aef_status_str(AEF_ERR_NOMEM));
        aef_csv_table_free(&t);
        return 1;
    }
    for (j = 0; j < *nm; ++j) {
        long col[3];
        static const char *const fmt[3] = {"hd%u", "hc%u", "dhdx%u"};
        double *dst[3];
        unsigned c;
        dst[0] = *hd;
        dst[1] = *hc;
        dst[2] = *dhc;
        for (c = 0; c < 3; ++c) {
            snprintf(name, sizeof name, fmt[c], j + 1);
            col[c] = aef_csv_column(&t, name);
            if (col[c] < 0) {
                aef_cli_error(cmd, "%s: column %s missing", path, name);
                aef_csv_table_free(&t);
                return 1;
            }
            for (b = 0; b < mesh->nbox; ++b) {
                dst[c][(size_t)j * mesh->nbox + b] = t.v[(size_t)b * t.ncol + (size_t)col[c]];
            }
        }
    }
    cx = aef_csv_column(&t, "xd");
    if (cx >= 0 && aef_csv_column(&t, "yd") == cx + 1 && aef_csv_column(&t, "zd") == cx + 2) {
        for (b = 0; b < mesh->nbox; ++b) {
            unsigned d;
            for (d = 0; d < 3; ++d) {
                const double want = 0.5 * (mesh->qa[3 * b + d] + mesh->qb[3 * b + d]);
                if (fabs(t.v[(size_t)b * t.ncol + (size_t)cx + d] - want) > tol) {
                    aef_cli_error(cmd, "%s: box %u is not at the case's box %u (another mesh?)",
                                  path, b + 1, b + 1);
                    aef_csv_table_free(&t);
                    return 1;
                }
            }
        }
    }
    aef_csv_table_free(&t);
    return 0;
}

/* Modes at the boxes from a modes file: its normal displacement u_z
 * splined per panel; 0, or 1 with a message. */
static int spline_modes(const char *path, const aef_aero_panel_t *panels,
                        const aef_aero_mesh_t *mesh, double tol, unsigned *nm, double **hd,
                        double **hc, double **dhc)
{
    aef_modes_file_t mf;
    double *w;
    unsigned i, j;
    char why[160] = "";
    aef_status_t st = aef_modes_read(path, &mf, why, sizeof why);
    if (st != AEF_OK) {
        aef_cli_file_error(cmd, path, st, why, "modes");
        return 1;
    }
    *nm = mf.nm;
    w = malloc((size_t)mf.nm * mf.nnode * sizeof *w);
    *hd = malloc((size_t)mf.nm * mesh->nbox * sizeof **hd);
    *hc = malloc((size_t)mf.nm * mesh->nbox * sizeof **hc);
    *dhc = malloc((size_t)mf.nm * mesh->nbox * sizeof **dhc);
    if (w == NULL || *hd == NULL || *hc == NULL || *dhc == NULL) {
        st = AEF_ERR_NOMEM;
    } else {
        for (j = 0; j < mf.nm; ++j) { /* u_z: the normal of the fin's plane */
            for (i = 0; i < mf.nnode; ++i) {
                w[(size_t)j * mf.nnode + i] = mf.shape[(size_t)j * 6 * mf.nnode + 6 * (size_t)i + 2];
            }
        }
        st = aef_box_modes_ips(panels, 2, mesh, mf.nnode, mf.xyz, mf.nm, w, tol, *hd, *hc, *dhc);
    }
    if (st != AEF_OK) {
        aef_cli_error(cmd, "spline from %s to the boxes: %s", path, aef_status_str(st));
    }
    free(w);
    aef_modes_file_free(&mf);
    return st != AEF_OK;
}

static void progress(void *user, unsigned q, unsigned nk, double k)
{
    (void)user;
    aef_cli_progress(cmd, "k %u/%u = %g done", q + 1, nk, k);
}

static aef_status_t write_boxes(const char *dir, const aef_aero_mesh_t *m, unsigned nm,
                                const double *hd, const double *hc, const double *dhc)
{
    static const char *const base_names[12] = {"box", "xd", "yd", "zd", "xc", "yc",
                                               "zc",  "nx", "ny", "nz", "area", "chord"};
    static const char *const base_units[12] = {"-", "m", "m", "m", "m", "m",
                                               "m", "-", "-", "-", "m^2", "m"};
    const unsigned ncol = 12 + 3 * nm;
    const char **names = malloc(ncol * sizeof *names), **units = malloc(ncol * sizeof *units);
    char(*buf)[24] = malloc(3 * (size_t)nm * sizeof *buf);
    double *row = malloc(ncol * sizeof *row);
    char *path = aef_cli_join(dir, "boxes.csv");
    aef_csv_t csv;
    aef_status_t st = AEF_ERR_NOMEM;
    unsigned i, j;
    if (names != NULL && units != NULL && buf != NULL && row != NULL && path != NULL) {
        for (i = 0; i < 12; ++i) {
            names[i] = base_names[i];
            units[i] = base_units[i];
        }
        for (j = 0; j < nm; ++j) {
            snprintf(buf[3 * j], sizeof buf[0], "hd%u", j + 1);
            snprintf(buf[3 * j + 1], sizeof buf[0], "hc%u", j + 1);
            snprintf(buf[3 * j + 2], sizeof buf[0], "dhdx%u", j + 1);
            names[12 + 3 * j] = buf[3 * j];
            names[13 + 3 * j] = buf[3 * j + 1];
            names[14 + 3 * j] = buf[3 * j + 2];
            units[12 + 3 * j] = units[13 + 3 * j] = "m";
            units[14 + 3 * j] = "-";
        }
        st = aef_csv_open(&csv, path,
                          "aerodynamic boxes: doublet point (d), control point (c), normal; "
                          "modes normal to the box per unit modal coordinate",
                          ncol, names, units);
        for (i = 0; i < m->nbox && st == AEF_OK; ++i) {
            row[0] = i + 1;
            for (j = 0; j < 3; ++j) {
                row[1 + j] = 0.5 * (m->qa[3 * i + j] + m->qb[3 * i + j]);
                row[4 + j] = m->ctrl[3 * i + j];
                row[7 + j] = m->normal[3 * i + j];
            }
            row[10] = m->area[i];
            row[11] = m->chord[i];
            for (j = 0; j < nm; ++j) {
                row[12 + 3 * j] = hd[(size_t)j * m->nbox + i];
                row[13 + 3 * j] = hc[(size_t)j * m->nbox + i];
                row[14 + 3 * j] = dhc[(size_t)j * m->nbox + i];
            }
            st = aef_csv_row(&csv, row);
        }
        st = st == AEF_OK ? aef_csv_close(&csv) : (aef_csv_abort(&csv), st);
    }
    free(names);
    free(units);
    free(buf);
    free(row);
    free(path);
    return st;
}

/* One gnuplot plot command: column col (4 real, 5 imaginary) of the first
 * np diagonal terms of gaf.csv against k; appended at script + len. */
static size_t plot_diagonal(char *script, size_t size, size_t len, const char *csv,
                            unsigned np, unsigned col, const char *ylabel)
{
    unsigned j;
    len += (size_t)snprintf(script + len, len < size ? size - len : 0,
                            "set ylabel '%s'\nplot ", ylabel);
    for (j = 1; j <= np; ++j) {
        len += (size_t)snprintf(script + len, len < size ? size - len : 0,
                                "'%s' every ::1 using ($2==%u && $3==%u ? $1 : 1/0):%u "
                                "with points title 'Q%u%u'%s",
                                csv, j, j, col, j, j, j < np ? ", " : "\n");
    }
    return len;
}

/* gaf.png: real and imaginary parts of the first diagonal terms vs k. */
static aef_status_t write_plot(const char *dir, const char *stem, unsigned nm)
{
    char script[2048], name[2][64], *csv, *png;
    const unsigned np = nm < 4 ? nm : 4;
    size_t len;
    aef_status_t st = AEF_ERR_NOMEM;
    snprintf(name[0], sizeof name[0], "%s.csv", stem);
    snprintf(name[1], sizeof name[1], "%s.png", stem);
    csv = aef_cli_join(dir, name[0]);
    png = aef_cli_join(dir, name[1]);
    if (csv != NULL && png != NULL) {
        len = (size_t)snprintf(script, sizeof script,
                               "set datafile separator ','\nset key outside right\n"
                               "set multiplot layout 1,2\nset xlabel 'k = omega b / U'\n");
        len = plot_diagonal(script, sizeof script, len, csv, np, 4, "Re Q_jj (m^2)");
        len = plot_diagonal(script, sizeof script, len, csv, np, 5, "Im Q_jj (m^2)");
        len += (size_t)snprintf(script + len, len < sizeof script ? sizeof script - len : 0,
                                "unset multiplot\n");
        st = len < sizeof script ? aef_plot_png(png, 1200, 500, script) : AEF_ERR_RANGE;
    }
    free(csv);
    free(png);
    return st;
}

/* The GAFs at the case's Mach (cs->aero.dlm.mach) into Q, written as
 * STEM.bin, STEM.csv and (plotted) STEM.png into dir: 0, or 1 with a
 * message. */
static int gaf_at(const aef_case_fin_t *cs, const aef_aero_mesh_t *mesh, unsigned nm,
                  const double *hd, const double *hc, const double *dhc, double mem_mb,
                  const char *dir, const char *stem, int plotted, double complex *Q)
{
    aef_status_t st;
    aef_cli_progress(cmd, "%u boxes (%u x (%u + %u)), %u modes, %u reduced frequencies, "
                          "Mach %g, b_ref %g m, %s",
                     mesh->nbox, cs->aero.nchord, cs->aero.nspan_lower, cs->aero.nspan_upper,
                     nm, cs->aero.nk, cs->aero.dlm.mach, cs->aero.dlm.b_ref,
                     cs->aero.dlm.scheme == AEF_DHM           ? "doublet-hybrid"
                     : cs->aero.dlm.scheme == AEF_DLM_QUARTIC ? "doublet-lattice, quartic"
                                                              : "doublet-lattice, parabolic");
    st = aef_gaf_compute(mesh, &cs->aero.dlm, cs->aero.nk, cs->aero.k, nm, hd, hc, dhc,
                         (size_t)(mem_mb * 1048576.0), progress, NULL, Q);
    if (st != AEF_OK) {
        aef_cli_error(cmd, "GAFs at Mach %g: %s", cs->aero.dlm.mach, aef_status_str(st));
        return 1;
    }
    st = aef_aero_write_gaf(dir, stem, cs->aero.nk, cs->aero.k, nm, cs->aero.dlm.mach,
                            cs->aero.dlm.b_ref, Q);
    if (st == AEF_OK && plotted) {
        st = write_plot(dir, stem, nm);
    }
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s: %s: %s", dir, stem, aef_status_str(st));
        return 1;
    }
    return 0;
}

/* mach.csv: the list's index (the files' number) and Mach. */
static aef_status_t write_mach_list(const char *dir, const double *mach, unsigned n)
{
    static const char *const names[2] = {"index", "mach"};
    static const char *const units[2] = {"-", "-"};
    char *path = aef_cli_join(dir, "mach.csv");
    aef_csv_t csv;
    unsigned i;
    aef_status_t st = path != NULL ? aef_csv_open(&csv, path, "the Mach numbers of gaf_INDEX.bin",
                                                  2, names, units)
                                   : AEF_ERR_NOMEM;
    for (i = 0; i < n && st == AEF_OK; ++i) {
        const double row[2] = {i + 1.0, mach[i]};
        st = aef_csv_row(&csv, row);
    }
    if (st == AEF_OK) {
        st = aef_csv_close(&csv);
    }
    free(path);
    return st;
}

int aef_cmd_aero(int argc, char **argv)
{
    const char *case_path = NULL, *modes_path = "out/modes/fm_basis.bin", *dir = "out/aero";
    const char *scheme = NULL, *box_modes = NULL;
    double mem_mb = 512.0;
    aef_case_fin_t cs;
    aef_aero_panel_t panels[2];
    aef_aero_mesh_t mesh;
    double *hd = NULL, *hc = NULL, *dhc = NULL;
    double complex *Q = NULL;
    char err[512];
    aef_status_t st;
    double mach[AEF_MAX_MACH];
    unsigned nm = 0, nmach = 0, im;
    int a, rc = 1, plotted, modes_given = 0;
    for (a = 1; a < argc; ++a) {
        if (strcmp(argv[a], "-h") == 0 || strcmp(argv[a], "--help") == 0) {
            aero_usage(stdout);
            return 0;
        } else if (strcmp(argv[a], "-o") == 0 && a + 1 < argc) {
            dir = argv[++a];
        } else if (strcmp(argv[a], "--modes") == 0 && a + 1 < argc) {
            modes_path = argv[++a];
            modes_given = 1;
        } else if (strcmp(argv[a], "--box-modes") == 0 && a + 1 < argc) {
            box_modes = argv[++a];
        } else if (strcmp(argv[a], "--scheme") == 0 && a + 1 < argc) {
            scheme = argv[++a];
        } else if (strcmp(argv[a], "--mem") == 0 && a + 1 < argc) {
            if (aef_cli_double(cmd, "--mem", argv[++a], 1.0, 1e6, &mem_mb) != 0) {
                return 2;
            }
        } else if (strcmp(argv[a], "--mach") == 0 && a + 1 < argc) {
            if (aef_cli_list(cmd, "--mach", argv[++a], 0.0, 0.99, AEF_MAX_MACH, mach,
                             &nmach) != 0) {
                return 2;
            }
            for (im = 1; im < nmach; ++im) {
                if (!(mach[im] > mach[im - 1])) {
                    aef_cli_error(cmd, "--mach: the list must rise (%g after %g)", mach[im],
                                  mach[im - 1]);
                    return 2;
                }
            }
        } else if (argv[a][0] == '-' || case_path != NULL) {
            aef_cli_error(cmd, "unexpected argument '%s'", argv[a]);
            aero_usage(stderr);
            return 2;
        } else {
            case_path = argv[a];
        }
    }
    if (case_path == NULL || (modes_given && box_modes != NULL)) {
        if (case_path != NULL) {
            aef_cli_error(cmd, "--modes and --box-modes exclude each other");
        }
        aero_usage(stderr);
        return 2;
    }
    {
        /* a beam-model wing: a structure case with a [wing] section */
        aef_case_wing_t wg;
        st = aef_case_wing_load(case_path, &wg, err, sizeof err);
        if (st == AEF_OK) {
            if (box_modes != NULL || scheme != NULL || nmach > 0) {
                aef_cli_error(cmd, "--box-modes, --scheme and --mach are for fin cases; a "
                                   "[wing] has method, scheme and mach keys");
                return 2;
            }
            return aef_aero_wing(cmd, &wg, modes_given ? modes_path : "out/modes/modes.bin",
                                 dir);
        }
        if (st != AEF_ERR_RANGE) {
            aef_cli_error(cmd, "%s", st == AEF_ERR_PARSE ? err : aef_status_str(st));
            return 1;
        }
    }
    st = aef_case_fin_load(case_path, &cs, err, sizeof err);
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s", st == AEF_ERR_PARSE ? err : aef_status_str(st));
        return 1;
    }
    if (scheme != NULL) {
        const double m0 = cs.aero.dlm.mach, b = cs.aero.dlm.b_ref;
        const int sym = cs.aero.dlm.symmetry;
        aef_dlm_scheme_t s;
        if (strcmp(scheme, "dhm") == 0) {
            s = AEF_DHM;
        } else if (strcmp(scheme, "parabolic") == 0) {
            s = AEF_DLM_PARABOLIC;
        } else if (strcmp(scheme, "quartic") == 0) {
            s = AEF_DLM_QUARTIC;
        } else {
            aef_cli_error(cmd, "--scheme: '%s' is not dhm, parabolic or quartic", scheme);
            return 2;
        }
        aef_dlm_opts_default(&cs.aero.dlm, s);
        cs.aero.dlm.mach = m0;
        cs.aero.dlm.b_ref = b;
        cs.aero.dlm.symmetry = sym;
    }
    {
        /* the boxes' matrices before anything is made: the complex
         * influence matrix of a reduced frequency and its factors, 2 nb^2,
         * plus the kernel batch's --mem */
        const double nb = (double)cs.aero.nchord * (cs.aero.nspan_lower + cs.aero.nspan_upper);
        static const char *const keys[3] = {"nchord", "nspan_lower", "nspan_upper"};
        const unsigned cnt[3] = {cs.aero.nchord, cs.aero.nspan_lower, cs.aero.nspan_upper};
        char what[320];
        const unsigned b = aef_cli_largest(cnt, 3);
        snprintf(what, sizeof what, "%s:%d: [aero] %s %u: %.0f boxes (complex influence "
                                    "matrices)",
                 case_path, aef_ini_line_of(case_path, "aero", keys[b]), keys[b], cnt[b], nb);
        if (aef_cli_budget(cmd, what, 32.0 * nb * nb + mem_mb * 1048576.0)) {
            return 1;
        }
    }
    aef_fin_panels(&cs.fin, cs.aero.nchord, cs.aero.nspan_lower, cs.aero.nspan_upper, panels);
    st = aef_aero_mesh_build(panels, 2, &mesh);
    if (st != AEF_OK) {
        if (st == AEF_ERR_RANGE) {
            aef_cli_error(cmd, "aerodynamic mesh: %s (a panel without area, or more than %u "
                               "boxes: [aero] nchord, nspan_lower, nspan_upper)",
                          aef_status_str(st), AEF_AERO_MAX_BOXES);
        } else {
            aef_cli_error(cmd, "aerodynamic mesh: %s", aef_status_str(st));
        }
        return 1;
    }
    if (box_modes != NULL ? load_box_modes(box_modes, &mesh, 1e-9 * cs.fin.root_chord, &nm, &hd,
                                           &hc, &dhc)
                          : spline_modes(modes_path, panels, &mesh, 1e-6 * cs.fin.root_chord,
                                         &nm, &hd, &hc, &dhc)) {
        goto out;
    }
    Q = malloc((size_t)cs.aero.nk * nm * nm * sizeof *Q);
    if (Q == NULL) {
        aef_cli_error(cmd, "%s", aef_status_str(AEF_ERR_NOMEM));
        goto out;
    }
    if (nmach == 0) {
        mach[nmach++] = cs.aero.dlm.mach;
    }
    plotted = aef_plot_available();
    if (!plotted) {
        aef_cli_progress(cmd, "gnuplot not found, no plots (tools/install-deps.sh installs it)");
    }
    for (im = 0; im < nmach; ++im) {
        char stem[32];
        snprintf(stem, sizeof stem, nmach > 1 ? "gaf_%u" : "gaf", im + 1);
        cs.aero.dlm.mach = mach[im];
        if (gaf_at(&cs, &mesh, nm, hd, hc, dhc, mem_mb, dir, stem, plotted, Q) != 0) {
            goto out;
        }
    }
    st = write_boxes(dir, &mesh, nm, hd, hc, dhc);
    if (st == AEF_OK && nmach > 1) {
        st = write_mach_list(dir, mach, nmach);
    }
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s: %s", dir, aef_status_str(st));
        goto out;
    }
    aef_cli_progress(cmd, "wrote %s/%s, boxes.csv%s", dir,
                     nmach > 1 ? "gaf_1.bin ... (one per Mach), mach.csv" : "gaf.bin, gaf.csv",
                     plotted ? ", the plots" : "");
    rc = 0;
out:
    free(hd);
    free(hc);
    free(dhc);
    free(Q);
    aef_aero_mesh_free(&mesh);
    return rc;
}
