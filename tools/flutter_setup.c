/* What `aefin flutter` and `aefin lco` share (flutter_setup.h). */
#include "flutter_setup.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/io/case_fin.h"
#include "aefin/io/csv.h"
#include "aefin/io/ini_lines.h"
#include "aefin/io/modes_file.h"
#include "cli.h"

void aef_flutter_setup_usage(FILE *fp, const char *default_dir)
{
    fprintf(fp,
            "  --modes FILE      modes file from aefin modes (default out/modes/fm_basis.bin)\n"
            "  --structure F.csv generalized M and K instead (columns row,col,M,K; without\n"
            "                    the root spring), and with a root spring --root-row F.csv\n"
            "                    (columns mode,phi_r: the root rotation's row of the modes)\n"
            "  --gaf FILE        gaf.bin from aefin aero, or its CSV form (k, row, col, re,\n"
            "                    im; default out/aero/gaf.bin)\n"
            "  --dyn FILE        the actuator's dynamic_stiffness.csv (aefin actuator)\n"
            "  --dyn-model       the case's [actuator] drive train instead of a table\n"
            "  -o DIR            output directory (default %s; created)\n"
            "The case's [flutter] and [lco] sections set the flight condition and the\n"
            "sweeps (see the README); the root spring is [flutter] root_stiffness or the\n"
            "fin case's [root] k_theta.\n",
            default_dir);
}

/* M, K, phi_r from the user's CSVs; 0, or 1 with a message. */
static int load_csv_structure(const char *cmd, const char *spath, const char *rpath,
                              aef_flutter_setup_t *s)
{
    aef_csv_table_t t, r;
    char err[512];
    long c[4], cm, cp;
    size_t i;
    unsigned n = 0;
    if (aef_csv_read(spath, &t, err, sizeof err) != AEF_OK) {
        aef_cli_error(cmd, "%s", err);
        return 1;
    }
    memset(&r, 0, sizeof r);
    if (rpath != NULL && aef_csv_read(rpath, &r, err, sizeof err) != AEF_OK) {
        aef_cli_error(cmd, "%s", err);
        aef_csv_table_free(&t);
        return 1;
    }
    c[0] = aef_csv_column(&t, "row");
    c[1] = aef_csv_column(&t, "col");
    c[2] = aef_csv_column(&t, "M");
    c[3] = aef_csv_column(&t, "K");
    cm = rpath != NULL ? aef_csv_column(&r, "mode") : 0;
    cp = rpath != NULL ? aef_csv_column(&r, "phi_r") : 0;
    if (c[0] < 0 || c[1] < 0 || c[2] < 0 || c[3] < 0 || cm < 0 || cp < 0) {
        if (rpath != NULL) {
            aef_cli_error(cmd, "%s must have columns row,col,M,K and %s mode,phi_r", spath, rpath);
        } else {
            aef_cli_error(cmd, "%s must have columns row,col,M,K", spath);
        }
        goto fail;
    }
    if (rpath != NULL) {
        n = (unsigned)r.nrow;
    } else { /* no root row: the modes are those the matrices name */
        for (i = 0; i < t.nrow; ++i) {
            const double a = t.v[i * t.ncol + (size_t)c[0]], b = t.v[i * t.ncol + (size_t)c[1]];
            if (a >= 1.0 && b >= 1.0 && a <= 32.0 && b <= 32.0) {
                n = (unsigned)fmax((double)n, fmax(floor(a), floor(b)));
            }
        }
    }
    if (n == 0 || n > 32) {
        aef_cli_error(cmd, "%s: 1 to 32 modes, found %u", rpath != NULL ? rpath : spath, n);
        goto fail;
    }
    s->M = calloc((size_t)n * n, sizeof *s->M);
    s->phi_r = calloc(n, sizeof *s->phi_r);
    s->Ks = calloc((size_t)n * n, sizeof *s->Ks);
    if (s->M == NULL || s->phi_r == NULL || s->Ks == NULL) {
        aef_cli_error(cmd, "%s", aef_status_str(AEF_ERR_NOMEM));
        goto fail;
    }
    for (i = 0; i < r.nrow; ++i) {
        const double m = r.v[i * r.ncol + (size_t)cm];
        if (m != floor(m) || m < 1 || m > n) {
            aef_cli_error(cmd, "%s: row %zu: mode %g is not 1..%u", rpath, i + 1, m, n);
            goto fail;
        }
        s->phi_r[(unsigned)m - 1] = r.v[i * r.ncol + (size_t)cp];
    }
    for (i = 0; i < t.nrow; ++i) {
        const double *v = t.v + i * t.ncol;
        const double a = v[c[0]], b = v[c[1]];
        if (a != floor(a) || b != floor(b) || a < 1 || b < 1 || a > n || b > n) {
            aef_cli_error(cmd, "%s: row %zu: (%g, %g) is not within the %u modes%s%s", spath,
                          i + 1, a, b, n, rpath != NULL ? " of " : "", rpath != NULL ? rpath : "");
            goto fail;
        }
        s->M[((unsigned)a - 1) * n + (unsigned)b - 1] = v[c[2]];
        s->Ks[((unsigned)a - 1) * n + (unsigned)b - 1] = v[c[3]];
    }
    s->n = n;
    aef_csv_table_free(&t);
    aef_csv_table_free(&r);
    return 0;
fail:
    aef_csv_table_free(&t);
    aef_csv_table_free(&r);
    return 1;
}

/* M, K, phi_r from a modes file; 0, or 1 with a message. */
static int load_modes(const char *cmd, const char *path, aef_flutter_setup_t *s)
{
    aef_modes_file_t mf;
    unsigned i;
    char why[160] = "";
    const aef_status_t st = aef_modes_read(path, &mf, why, sizeof why);
    if (st != AEF_OK) {
        aef_cli_file_error(cmd, path, st, why, "modes");
        return 1;
    }
    if (mf.nm > 32 || (mf.root_dof == AEF_MODES_NO_ROOT && s->k_theta > 0.0)) {
        aef_cli_error(cmd, "%s: %s", path,
                      mf.nm > 32 ? "more than 32 modes"
                                 : "no root-pitch DOF in the modes for the root stiffness");
        aef_modes_file_free(&mf);
        return 1;
    }
    s->n = mf.nm;
    s->M = mf.Mg;
    s->phi_r = mf.phi_r;
    mf.Mg = NULL;
    mf.phi_r = NULL;
    s->Ks = malloc((size_t)s->n * s->n * sizeof *s->Ks);
    if (s->Ks == NULL) {
        aef_modes_file_free(&mf);
        aef_cli_error(cmd, "%s", aef_status_str(AEF_ERR_NOMEM));
        return 1;
    }
    for (i = 0; i < s->n * s->n; ++i) {
        s->Ks[i] = mf.Kg[i];
    }
    aef_modes_file_free(&mf);
    return 0;
}

/* The drive train's dynamic stiffness with the gap closed. */
static int model_root(double omega, double complex *K, void *user)
{
    const aef_drive_train_t *t = user;
    return aef_drive_train_stiffness(t, omega, t->k, K) != AEF_OK;
}

int aef_flutter_setup(const char *cmd, int argc, char **argv, const char *default_dir,
                      aef_flutter_setup_t *s)
{
    const char *modes = "out/modes/fm_basis.bin", *gaf = "out/aero/gaf.bin", *dyn = NULL;
    const char *structure = NULL, *root_row = NULL;
    char err[512];
    aef_status_t st;
    unsigned i, j;
    int a, modes_given = 0, dyn_model = 0;
    memset(s, 0, sizeof *s);
    s->dir = default_dir;
    for (a = 1; a < argc; ++a) {
        if (strcmp(argv[a], "-h") == 0 || strcmp(argv[a], "--help") == 0) {
            return -1;
        } else if (strcmp(argv[a], "-o") == 0 && a + 1 < argc) {
            s->dir = argv[++a];
        } else if (strcmp(argv[a], "--modes") == 0 && a + 1 < argc) {
            modes = argv[++a];
            modes_given = 1;
        } else if (strcmp(argv[a], "--structure") == 0 && a + 1 < argc) {
            structure = argv[++a];
        } else if (strcmp(argv[a], "--root-row") == 0 && a + 1 < argc) {
            root_row = argv[++a];
        } else if (strcmp(argv[a], "--gaf") == 0 && a + 1 < argc) {
            gaf = argv[++a];
        } else if (strcmp(argv[a], "--dyn") == 0 && a + 1 < argc) {
            dyn = argv[++a];
        } else if (strcmp(argv[a], "--dyn-model") == 0) {
            dyn_model = 1;
        } else if (argv[a][0] == '-' || s->case_path != NULL) {
            aef_cli_error(cmd, "unexpected argument '%s'", argv[a]);
            return 2;
        } else {
            s->case_path = argv[a];
        }
    }
    if (s->case_path == NULL) {
        aef_cli_error(cmd, "no case file");
        return 2;
    }
    if ((structure == NULL && root_row != NULL) || (structure != NULL && modes_given)) {
        aef_cli_error(cmd, "--root-row goes with --structure, and --structure not with --modes");
        return 2;
    }
    if (dyn != NULL && dyn_model) {
        aef_cli_error(cmd, "--dyn and --dyn-model exclude each other");
        return 2;
    }
    st = aef_case_flutter_load(s->case_path, &s->fc, err, sizeof err);
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s", st == AEF_ERR_PARSE ? err : aef_status_str(st));
        return 1;
    }
    s->k_theta = s->fc.root_stiffness;
    if (s->k_theta < 0.0) {
        /* a fin case's [root] k_theta; a structure case has none (its own
         * springs are in its modes) */
        aef_case_fin_t cf;
        const int fin = aef_ini_line_of(s->case_path, "planform", "root_chord") > 0;
        st = fin ? aef_case_fin_load(s->case_path, &cf, err, sizeof err) : AEF_OK;
        if (st != AEF_OK) {
            aef_cli_error(cmd, "%s", st == AEF_ERR_PARSE ? err : aef_status_str(st));
            return 1;
        }
        s->k_theta = fin ? cf.fin.k_theta : 0.0;
    }
    if (structure != NULL && root_row == NULL && s->k_theta > 0.0) {
        aef_cli_error(cmd, "%s: a root spring of %g N m/rad needs the root's row of the modes: "
                           "give --root-row F.csv (columns mode,phi_r)",
                      s->case_path, s->k_theta);
        return 2;
    }
    if (structure != NULL ? load_csv_structure(cmd, structure, root_row, s)
                          : load_modes(cmd, modes, s)) {
        return 1;
    }
    {
        char why[160] = "";
        st = aef_gaf_read(gaf, &s->gaf, why, sizeof why);
        if (st != AEF_OK) {
            aef_cli_file_error(cmd, gaf, st, why, "aero");
            return 1;
        }
    }
    if (s->gaf.nm != s->n || s->gaf.nk < 2) {
        aef_cli_error(cmd, "%s: %u modes and %u reduced frequencies; the structure has %u modes",
                      gaf, s->gaf.nm, s->gaf.nk, s->n);
        return 1;
    }
    st = aef_gaf_interp_init(&s->gi, s->gaf.nk, s->n, s->gaf.k, s->gaf.Q);
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s: %s", gaf, aef_status_str(st));
        return 1;
    }
    if (dyn != NULL) {
        st = aef_dyn_table_load(&s->dyn, dyn, err, sizeof err);
        if (st != AEF_OK) {
            aef_cli_error(cmd, "%s", st == AEF_ERR_PARSE ? err : aef_status_str(st));
            return 1;
        }
        s->have_dyn = 1;
        s->dyn_fn = aef_dyn_table_root;
        s->dyn_user = &s->dyn;
        s->dyn_f0 = s->dyn.f[s->dyn.n / 2];
    }
    if (dyn_model) {
        st = aef_case_actuator_load(s->case_path, &s->act, err, sizeof err);
        if (st != AEF_OK) {
            aef_cli_error(cmd, "--dyn-model: %s", st == AEF_ERR_IO ? aef_status_str(st) : err);
            return 1;
        }
        s->have_dyn = 1;
        s->dyn_fn = model_root;
        s->dyn_user = &s->act.train;
        s->dyn_f0 = 100.0;
    }
    s->K = malloc((size_t)s->n * s->n * sizeof *s->K);
    s->nk = s->fc.k_count;
    s->ks = malloc(s->nk * sizeof *s->ks);
    if (s->K == NULL || s->ks == NULL) {
        aef_cli_error(cmd, "%s", aef_status_str(AEF_ERR_NOMEM));
        return 1;
    }
    for (i = 0; i < s->n; ++i) {
        for (j = 0; j < s->n; ++j) {
            const size_t ij = (size_t)i * s->n + j;
            s->Ks[ij] *= 1.0 + (double complex)I * s->fc.g_struct;
            s->K[ij] = s->Ks[ij] + s->k_theta * (1.0 + (double complex)I * s->fc.g_struct) *
                                       s->phi_r[i] * s->phi_r[j];
        }
    }
    {
        /* geometric over the table (a table from k = 0 starts at half its
         * first nonzero k) */
        const double k0 = s->gaf.k[0] > 0.0 ? s->gaf.k[0] : 0.5 * s->gaf.k[1];
        const double k1 = s->gaf.k[s->gaf.nk - 1];
        for (i = 0; i < s->nk; ++i) {
            s->ks[i] = k0 * pow(k1 / k0, (double)i / (s->nk - 1));
        }
    }
    s->p.n = s->n;
    s->p.M = s->M;
    s->p.K = s->K;
    s->p.Q = &s->gi;
    s->p.b_ref = s->gaf.b_ref;
    s->p.rho = s->fc.rho;
    return 0;
}

void aef_flutter_setup_free(aef_flutter_setup_t *s)
{
    free(s->M);
    free(s->phi_r);
    free(s->Ks);
    free(s->K);
    free(s->ks);
    if (s->gi.k != NULL) {
        aef_gaf_interp_free(&s->gi);
    }
    if (s->gaf.k != NULL) {
        aef_gaf_file_free(&s->gaf);
    }
    if (s->dyn.f != NULL) {
        aef_dyn_table_free(&s->dyn);
    }
    memset(s, 0, sizeof *s);
}
