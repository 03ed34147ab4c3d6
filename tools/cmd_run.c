/*
 * `aefin run`: the whole analysis of a fin case, stage after stage, each
 * stage's files in its own folder of DIR, then DIR/report.md.
 *
 *   aefin run CASE.ini [-o DIR] [--from STAGE | --only STAGE] [--force]
 *
 * Stages (the commands they run; README.md gives their files):
 *   modes     aefin modes (direct and fictitious-mass, Table 2)
 *   aero      aefin aero (GAFs of the FM basis)
 *   actuator  aefin actuator (the case's sweep tests; skipped without an
 *             [actuator])
 *   flutter   aefin flutter (v-g, p-k, iterative v-g with the identified
 *             dynamic stiffness, root-stiffness sweep)
 *   lco       aefin lco (branches with K_theta and with the dynamic stiffness)
 *   rfa       aefin rfa
 *   tables    aefin tables: root/ (root spring with freeplay) and
 *             actuator/ (the drive train with its freeplay)
 *   sweep     aefin sweep: root/ (runtime, against the K_theta branch) and
 *             check/ (runtime and CVODE on the actuator model)
 *   sim       aefin sim: a time response of the root-spring model at a
 *             speed where the sweep found a limit cycle
 *   report    DIR/report.md and the summary on standard output
 * A stage runs into DIR/STAGE.partial, which replaces DIR/STAGE when it
 * succeeds and is removed when it fails; a stage whose inputs (the case
 * sections it reads, its arguments, the upstream files: run_stage.h) are
 * those recorded in DIR/STAGE/.inputs is kept, not rerun (--force reruns).
 * Each stage's standard output is kept in DIR/STAGE/log.txt. The report is
 * written on every run.
 * Exit: 0; 1 when a stage fails (the message names it; the finished
 * stages' folders stay); 2 on a usage error.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "aefin/io/afile.h"
#include "aefin/io/case_actuator.h"
#include "aefin/io/case_fin.h"
#include "aefin/io/case_flutter.h"
#include "aefin/io/case_run.h"
#include "aefin/io/ini_lines.h"
#include "aefin/io/csv.h"
#include "aefin/rt/version.h"
#include "cli.h"
#include "commands.h"
#include "run_summary.h"
#include "run_stage.h"

static const char cmd[] = "run";

#define MAX_ARGS 48
#define MAX_FILES 12

/* An argument vector in one buffer. */
typedef struct argv_buf {
    int argc;
    char *argv[MAX_ARGS + 1];
    char buf[4096];
    size_t used;
    int overflow;
} argv_t;

static void arg(argv_t *a, const char *fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void arg(argv_t *a, const char *fmt, ...)
{
    va_list ap;
    int n;
    if (a->argc >= MAX_ARGS || a->used >= sizeof a->buf) {
        a->overflow = 1;
        return;
    }
    va_start(ap, fmt);
    n = vsnprintf(a->buf + a->used, sizeof a->buf - a->used, fmt, ap);
    va_end(ap);
    if (n < 0 || (size_t)n >= sizeof a->buf - a->used) {
        a->overflow = 1;
        return;
    }
    a->argv[a->argc++] = a->buf + a->used;
    a->argv[a->argc] = NULL;
    a->used += (size_t)n + 1;
}

/* One stage's plan: up to two command invocations, its inputs. */
typedef struct plan {
    unsigned n;
    int (*fn[2])(int, char **);
    argv_t a[2];
    unsigned mask;
    unsigned nfiles;
    char files[MAX_FILES][600];
    const char *skip; /* why the stage does not apply, or NULL */
} plan_t;

typedef struct run {
    const char *case_path, *dir;
    aef_case_fin_t cf;
    aef_case_flutter_t cfl;
    aef_case_actuator_t ca;
    aef_case_run_t rc;
    int have_act;
    char err[640];
} run_t;

static void add_file(plan_t *p, const run_t *r, const char *stage, const char *file)
{
    if (p->nfiles < MAX_FILES) {
        snprintf(p->files[p->nfiles++], sizeof p->files[0], "%s/%s/%s", r->dir, stage, file);
    }
}

static argv_t *invoke(plan_t *p, int (*fn)(int, char **), const char *name)
{
    argv_t *a = &p->a[p->n];
    p->fn[p->n++] = fn;
    memset(a, 0, sizeof *a);
    arg(a, "%s", name);
    return a;
}

/* The linear flutter speed (method 1) and the one with the dynamic
 * stiffness (method 3, or NaN) from DIR/flutter/flutter.csv. */
static int flutter_speeds(run_t *r, double *uf, double *ud)
{
    char p[600];
    aef_run_flutter_t fl;
    snprintf(p, sizeof p, "%s/flutter/flutter.csv", r->dir);
    if (aef_run_read_flutter(p, &fl, r->err, sizeof r->err) != 0) {
        return 1;
    }
    *uf = fl.u[0];
    *ud = fl.u[2];
    return 0;
}

static int plan_modes(run_t *r, const char *out, plan_t *p)
{
    argv_t *a = invoke(p, aef_cmd_modes, "modes");
    char list[AEF_RUN_MAX_KT * 24] = "";
    size_t len = 0;
    unsigned i;
    arg(a, "%s", r->case_path);
    arg(a, "-o");
    arg(a, "%s", out);
    for (i = 0; i < r->rc.nkt && len < sizeof list; ++i) {
        len += (size_t)snprintf(list + len, sizeof list - len, "%s%.17g", i ? "," : "",
                                r->rc.k_theta[i]);
    }
    if (r->rc.nkt > 0) {
        arg(a, "--k-theta");
        arg(a, "%s", list);
    }
    p->mask = AEF_RUN_SEC_STRUCT;
    return 0;
}

static int plan_aero(run_t *r, const char *out, plan_t *p)
{
    argv_t *a = invoke(p, aef_cmd_aero, "aero");
    arg(a, "%s", r->case_path);
    arg(a, "--modes");
    arg(a, "%s/modes/fm_basis.bin", r->dir);
    arg(a, "-o");
    arg(a, "%s", out);
    p->mask = AEF_RUN_SEC_STRUCT | AEF_RUN_SEC_AERO;
    add_file(p, r, "modes", "fm_basis.bin");
    return 0;
}

static int plan_actuator(run_t *r, const char *out, plan_t *p)
{
    argv_t *a;
    unsigned i;
    if (!r->have_act) {
        p->skip = "the case has no [actuator]";
        return 0;
    }
    a = invoke(p, aef_cmd_actuator, "actuator");
    arg(a, "%s", r->case_path);
    arg(a, "-o");
    arg(a, "%s", out);
    p->mask = AEF_RUN_SEC_STRUCT | AEF_RUN_SEC_ACT;
    for (i = 0; i < r->ca.nrecords && p->nfiles < MAX_FILES; ++i) {
        snprintf(p->files[p->nfiles++], sizeof p->files[0], "%s", r->ca.records[i]);
    }
    return 0;
}

/* flutter and lco: the same inputs but [lco] */
static int plan_fl(run_t *r, const char *out, plan_t *p, int (*fn)(int, char **),
                   const char *name, unsigned mask)
{
    argv_t *a = invoke(p, fn, name);
    arg(a, "%s", r->case_path);
    arg(a, "--modes");
    arg(a, "%s/modes/fm_basis.bin", r->dir);
    arg(a, "--gaf");
    arg(a, "%s/aero/gaf.bin", r->dir);
    if (r->have_act) {
        arg(a, "--dyn");
        arg(a, "%s/actuator/dynamic_stiffness.csv", r->dir);
        add_file(p, r, "actuator", "dynamic_stiffness.csv");
    }
    arg(a, "-o");
    arg(a, "%s", out);
    p->mask = AEF_RUN_SEC_STRUCT | AEF_RUN_SEC_AERO | AEF_RUN_SEC_FLUTTER | mask;
    add_file(p, r, "modes", "fm_basis.bin");
    add_file(p, r, "aero", "gaf.bin");
    return 0;
}

static int plan_flutter(run_t *r, const char *out, plan_t *p)
{
    return plan_fl(r, out, p, aef_cmd_flutter, "flutter", 0);
}

static int plan_lco(run_t *r, const char *out, plan_t *p)
{
    return plan_fl(r, out, p, aef_cmd_lco, "lco", AEF_RUN_SEC_LCO);
}

static int plan_rfa(run_t *r, const char *out, plan_t *p)
{
    argv_t *a = invoke(p, aef_cmd_rfa, "rfa");
    arg(a, "%s", r->case_path);
    arg(a, "--gaf");
    arg(a, "%s/aero/gaf.bin", r->dir);
    arg(a, "-o");
    arg(a, "%s", out);
    p->mask = AEF_RUN_SEC_STRUCT | AEF_RUN_SEC_AERO | AEF_RUN_SEC_RFA;
    add_file(p, r, "aero", "gaf.bin");
    return 0;
}

/* the half-gap of the root-spring model */
static double root_freeplay(const run_t *r)
{
    if (r->rc.freeplay > 0.0) {
        return r->rc.freeplay;
    }
    return r->have_act && r->ca.train.delta > 0.0 ? r->ca.train.delta : 1e-3;
}

static int plan_tables(run_t *r, const char *out, plan_t *p)
{
    unsigned m;
    for (m = 0; m < (r->have_act ? 2u : 1u); ++m) {
        argv_t *a = invoke(p, aef_cmd_tables, "tables");
        arg(a, "%s", r->case_path);
        arg(a, "--modes");
        arg(a, "%s/modes/fm_basis.bin", r->dir);
        arg(a, "--rfa");
        arg(a, "%s/rfa/rfa.bin", r->dir);
        if (m == 0) {
            arg(a, "--freeplay");
            arg(a, "%.17g", root_freeplay(r));
        } else {
            arg(a, "--actuator");
        }
        arg(a, "--lco");
        arg(a, "%s/lco/lco.csv", r->dir);
        arg(a, "--lco-set");
        arg(a, "%u", m + 1);
        arg(a, "--symbol");
        arg(a, m == 0 ? "aef_table_fin_root" : "aef_table_fin_actuator");
        arg(a, "-o");
        arg(a, "%s/%s", out, m == 0 ? "root" : "actuator");
    }
    p->mask = AEF_RUN_SEC_STRUCT | AEF_RUN_SEC_AERO | AEF_RUN_SEC_RFA | AEF_RUN_SEC_ACT |
              AEF_RUN_SEC_FLUTTER;
    add_file(p, r, "modes", "fm_basis.bin");
    add_file(p, r, "rfa", "rfa.bin");
    add_file(p, r, "lco", "lco.csv");
    return 0;
}

/* the time response's speed: [run] sim_speed, else the speed nearest
 * 0.8 U_f at which the root-spring sweep found limit cycles up and down,
 * else 0.8 U_f */
static double sim_speed(const run_t *r, double uf)
{
    char p[600], err[512];
    aef_csv_table_t t;
    double best = 0.8 * uf;
    if (r->rc.sim_speed > 0.0) {
        return r->rc.sim_speed;
    }
    snprintf(p, sizeof p, "%s/sweep/root/sweep.csv", r->dir);
    if (aef_csv_read(p, &t, err, sizeof err) == AEF_OK) {
        const long ci = aef_csv_column(&t, "integrator"), cm = aef_csv_column(&t, "motion");
        const long cu = aef_csv_column(&t, "U");
        size_t k, q;
        double d = HUGE_VAL;
        for (k = 0; ci >= 0 && cm >= 0 && cu >= 0 && k < t.nrow; ++k) {
            const double *v = t.v + k * t.ncol;
            int all = 1; /* every run at this speed (up and down) a limit cycle */
            for (q = 0; q < t.nrow; ++q) {
                const double *w = t.v + q * t.ncol;
                all &= !(w[ci] == 1.0 && w[cu] == v[cu] && w[cm] != 1.0);
            }
            if (v[ci] == 1.0 && v[cm] == 1.0 && all && fabs(v[cu] - 0.8 * uf) < d) {
                d = fabs(v[cu] - 0.8 * uf);
                best = v[cu];
            }
        }
        aef_csv_table_free(&t);
    }
    return best;
}

static int plan_sim(run_t *r, const char *out, plan_t *p)
{
    double uf, ud;
    argv_t *a;
    if (flutter_speeds(r, &uf, &ud) != 0) {
        return 1;
    }
    a = invoke(p, aef_cmd_sim, "sim");
    arg(a, "%s/tables/root/model.blob", r->dir);
    arg(a, "--speed");
    arg(a, "%.6g", sim_speed(r, uf));
    arg(a, "--density");
    arg(a, "%.17g", r->cfl.rho);
    arg(a, "--time");
    arg(a, "%.17g", r->rc.sim_time);
    arg(a, "--dt");
    arg(a, "%.17g", r->rc.dt);
    arg(a, "-o");
    arg(a, "%s", out);
    add_file(p, r, "tables", "root/model.blob");
    add_file(p, r, "sweep", "root/sweep.csv");
    return 0;
}

/* One sweep of model tables/MODEL into out/SUB: u0..u1 in n speeds over
 * time t each; the options common to both. */
static argv_t *sweep_of(run_t *r, plan_t *p, const char *out, const char *model,
                        const char *sub, double u0, double u1, unsigned n, double t)
{
    argv_t *a = invoke(p, aef_cmd_sweep, "sweep");
    char blob[64];
    snprintf(blob, sizeof blob, "%s/model.blob", model);
    arg(a, "%s/tables/%s", r->dir, blob);
    arg(a, "--speeds");
    arg(a, "%.6g,%.6g,%u", u0, u1, n);
    arg(a, "--density");
    arg(a, "%.17g", r->cfl.rho);
    arg(a, "--time");
    arg(a, "%.17g", t);
    arg(a, "--dt");
    arg(a, "%.17g", r->rc.dt);
    arg(a, "--lco");
    arg(a, "%s/lco/lco.csv", r->dir);
    arg(a, "-o");
    arg(a, "%s/%s", out, sub);
    add_file(p, r, "tables", blob);
    return a;
}

static int plan_sweep(run_t *r, const char *out, plan_t *p)
{
    double uf, ud;
    char amps[AEF_RUN_MAX_AMP * 24] = "";
    size_t len = 0;
    unsigned i;
    argv_t *a;
    if (flutter_speeds(r, &uf, &ud) != 0) {
        return 1;
    }
    for (i = 0; i < r->rc.namp && len < sizeof amps; ++i) {
        len += (size_t)snprintf(amps + len, sizeof amps - len, "%s%.17g", i ? "," : "",
                                r->rc.amplitudes[i]);
    }
    a = sweep_of(r, p, out, "root", "root", r->rc.sweep_from > 0.0 ? r->rc.sweep_from : 0.5 * uf,
                 r->rc.sweep_to > 0.0 ? r->rc.sweep_to : 0.98 * uf, r->rc.sweep_count,
                 r->rc.sweep_time);
    arg(a, "--amplitudes");
    arg(a, "%s", amps);
    add_file(p, r, "lco", "lco.csv");
    if (r->have_act && isfinite(ud)) {
        a = sweep_of(r, p, out, "actuator", "check",
                     r->rc.check_from > 0.0 ? r->rc.check_from : 0.85 * ud,
                     r->rc.check_to > 0.0 ? r->rc.check_to : 0.99 * ud, r->rc.check_count,
                     r->rc.check_time);
        arg(a, "--integrator");
        arg(a, "both");
    }
    return 0;
}

typedef struct stage {
    const char *name, *what;
    int (*plan)(run_t *, const char *, plan_t *);
} stage_t;

static const stage_t stages[] = {
    {"modes", "FE modes, direct and fictitious-mass basis", plan_modes},
    {"aero", "unsteady aerodynamics and GAFs", plan_aero},
    {"actuator", "dynamic stiffness from the sweep tests, identification", plan_actuator},
    {"flutter", "v-g, p-k, iterative v-g, root-stiffness sweep", plan_flutter},
    {"lco", "limit-cycle branches from describing functions", plan_lco},
    {"rfa", "rational-function approximation", plan_rfa},
    {"tables", "the runtime's model tables", plan_tables},
    {"sweep", "time-domain sweeps: runtime, and runtime against CVODE", plan_sweep},
    {"sim", "a time response (runtime) at a limit cycle of the sweep", plan_sim},
};
#define NSTAGE (sizeof stages / sizeof stages[0])

static int stage_index(const char *name)
{
    unsigned i;
    for (i = 0; i < NSTAGE; ++i) {
        if (strcmp(stages[i].name, name) == 0) {
            return (int)i;
        }
    }
    return strcmp(name, "report") == 0 ? (int)NSTAGE : -1;
}

static void run_usage(FILE *fp)
{
    unsigned i;
    fprintf(fp, "usage: aefin run CASE.ini [-o DIR] [--from STAGE | --only STAGE] [--force]\n"
                "  -o DIR         output directory (default out/run; created), a folder per\n"
                "                 stage and report.md\n"
                "  --from STAGE   start at STAGE (the earlier stages' files must be there)\n"
                "  --only STAGE   run STAGE alone\n"
                "  --force        rerun stages whose inputs did not change\n"
                "stages, in order:\n");
    for (i = 0; i < NSTAGE; ++i) {
        fprintf(fp, "  %-9s %s\n", stages[i].name, stages[i].what);
    }
    fprintf(fp, "  %-9s %s\n", "report", "report.md, and the summary on standard output");
}

/* The inputs of a plan: its case sections, arguments, files. */
static int plan_inputs(run_t *r, const plan_t *p, aef_run_inputs_t *in)
{
    aef_status_t st = aef_run_inputs_text(in, "aefin", AEF_VERSION_STRING);
    unsigned i;
    int k;
    if (st == AEF_OK && p->mask != 0) {
        st = aef_run_inputs_case(in, r->case_path, p->mask);
    }
    for (i = 0; i < p->n && st == AEF_OK; ++i) {
        for (k = 0; k < p->a[i].argc && st == AEF_OK; ++k) {
            st = aef_run_inputs_text(in, "arg", p->a[i].argv[k]);
        }
    }
    for (i = 0; i < p->nfiles && st == AEF_OK; ++i) {
        st = aef_run_inputs_file(in, p->files[i], r->err, sizeof r->err);
        if (st != AEF_OK) {
            return 1;
        }
    }
    if (st != AEF_OK) {
        snprintf(r->err, sizeof r->err, "%s", aef_status_str(st));
        return 1;
    }
    return 0;
}

/* Stage i: planned, skipped when unchanged, else run into its partial
 * folder and committed. 0 done or kept; else the exit status. */
static int run_stage(run_t *r, unsigned i, int force, aef_run_times_t *times)
{
    const stage_t *s = &stages[i];
    char out[600], partial[620], log[640], hex[65];
    plan_t *p = calloc(1, sizeof *p);
    aef_run_inputs_t in;
    double t0 = aef_cli_now();
    unsigned j;
    int rc = 0;
    if (p == NULL) {
        aef_cli_error(cmd, "out of memory");
        return 1;
    }
    snprintf(out, sizeof out, "%s/%s", r->dir, s->name);
    snprintf(partial, sizeof partial, "%s.partial", out);
    aef_run_inputs_init(&in);
    r->err[0] = '\0';
    if (s->plan(r, partial, p) != 0 || p->a[0].overflow || p->a[1].overflow ||
        (p->skip == NULL && plan_inputs(r, p, &in) != 0)) {
        aef_cli_error(cmd, "stage %s: %s", s->name, r->err[0] ? r->err : "arguments too long");
        rc = 1;
        goto done;
    }
    if (p->skip != NULL) {
        aef_cli_progress(cmd, "[%u/%u] %s: skipped (%s)", i + 1, (unsigned)NSTAGE + 1, s->name,
                         p->skip);
        times->state[i] = AEF_RUN_SKIPPED;
        goto done;
    }
    aef_run_inputs_hex(&in, hex);
    {
        /* what a killed run left: its partial folder, or the folder a
         * commit had put aside (run_stage.h) */
        char *old = aef_run_aside(out);
        if (old != NULL) {
            (void)aef_run_rmtree(old);
            free(old);
        }
        (void)aef_run_rmtree(partial);
    }
    if (!force && aef_run_unchanged(out, hex)) {
        times->state[i] = AEF_RUN_KEPT;
        times->seconds[i] = aef_run_seconds(out);
        aef_cli_progress(cmd, "[%u/%u] %s: inputs unchanged, kept (%s)", i + 1,
                         (unsigned)NSTAGE + 1, s->name, out);
        goto done;
    }
    aef_cli_progress(cmd, "[%u/%u] %s: %s", i + 1, (unsigned)NSTAGE + 1, s->name, s->what);
    if (aef_mkdirs(partial) != AEF_OK) { /* removed above */
        aef_cli_error(cmd, "stage %s: cannot create %s", s->name, partial);
        rc = 1;
        goto done;
    }
    snprintf(log, sizeof log, "%s/log.txt", partial);
    for (j = 0; j < p->n && rc == 0; ++j) {
        const int saved = aef_run_capture_begin(log, j > 0);
        rc = p->fn[j](p->a[j].argc, p->a[j].argv);
        aef_run_capture_end(saved);
    }
    if (rc != 0) {
        aef_cli_error(cmd,
                      "stage %s failed (exit %d, the message above says why); its partial "
                      "files are removed, the finished stages' folders in %s are kept",
                      s->name, rc, r->dir);
        (void)aef_run_rmtree(partial);
        (void)aef_run_rmtree(out); /* an earlier run's, no longer the case's */
        rc = 1;
        goto done;
    }
    times->seconds[i] = aef_cli_now() - t0;
    times->state[i] = AEF_RUN_DONE;
    if (aef_run_commit(partial, out, hex, in.list, times->seconds[i]) != AEF_OK) {
        aef_cli_error(cmd, "stage %s: cannot move %s to %s", s->name, partial, out);
        rc = 1;
        goto done;
    }
    aef_cli_progress(cmd, "[%u/%u] %s: done in %.2f s", i + 1, (unsigned)NSTAGE + 1, s->name,
                     times->seconds[i]);
done:
    aef_run_inputs_free(&in);
    free(p);
    return rc;
}

int aef_cmd_run(int argc, char **argv)
{
    run_t *r;
    const char *from = NULL, *only = NULL;
    int a, force = 0, first = 0, last = (int)NSTAGE, rc = 0, i;
    aef_run_times_t times;
    aef_status_t st;
    double t0 = aef_cli_now();
    r = calloc(1, sizeof *r);
    if (r == NULL) {
        aef_cli_error(cmd, "out of memory");
        return 1;
    }
    r->dir = "out/run";
    for (a = 1; a < argc; ++a) {
        if (strcmp(argv[a], "-h") == 0 || strcmp(argv[a], "--help") == 0) {
            run_usage(stdout);
            free(r);
            return 0;
        } else if (strcmp(argv[a], "-o") == 0 && a + 1 < argc) {
            r->dir = argv[++a];
        } else if (strcmp(argv[a], "--from") == 0 && a + 1 < argc) {
            from = argv[++a];
        } else if (strcmp(argv[a], "--only") == 0 && a + 1 < argc) {
            only = argv[++a];
        } else if (strcmp(argv[a], "--force") == 0) {
            force = 1;
        } else if (argv[a][0] == '-' || r->case_path != NULL) {
            aef_cli_error(cmd, "unexpected argument '%s'", argv[a]);
            run_usage(stderr);
            free(r);
            return 2;
        } else {
            r->case_path = argv[a];
        }
    }
    if (r->case_path == NULL || (from != NULL && only != NULL)) {
        if (from != NULL && only != NULL) {
            aef_cli_error(cmd, "--from and --only exclude each other");
        }
        run_usage(stderr);
        free(r);
        return 2;
    }
    if ((from != NULL && stage_index(from) < 0) || (only != NULL && stage_index(only) < 0)) {
        aef_cli_error(cmd, "no stage '%s' (aefin run --help lists them)", from ? from : only);
        free(r);
        return 2;
    }
    first = from ? stage_index(from) : only ? stage_index(only) : 0;
    last = only ? stage_index(only) : (int)NSTAGE;
    /* the whole case checked before anything runs; a fin case only */
    if (access(r->case_path, R_OK) == 0 && aef_ini_line_of(r->case_path, "planform", "span") == 0) {
        aef_cli_error(cmd,
                      "%s: not a fin case (no [planform] span): aefin run takes fin cases; run "
                      "the stages' commands one by one for others (README.md)",
                      r->case_path);
        free(r);
        return 1;
    }
    st = aef_case_fin_load(r->case_path, &r->cf, r->err, sizeof r->err);
    if (st == AEF_OK) {
        st = aef_case_flutter_load(r->case_path, &r->cfl, r->err, sizeof r->err);
    }
    if (st == AEF_OK) {
        st = aef_case_run_load(r->case_path, &r->rc, r->err, sizeof r->err);
    }
    if (st == AEF_OK) {
        st = aef_case_actuator_load(r->case_path, &r->ca, r->err, sizeof r->err);
        r->have_act = st == AEF_OK;
        st = st == AEF_ERR_RANGE ? AEF_OK : st; /* no [actuator]: that stage is skipped */
    }
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s", r->err[0] ? r->err : aef_status_str(st));
        free(r);
        return 1;
    }
    if (aef_mkdirs(r->dir) != AEF_OK) {
        aef_cli_error(cmd, "%s: cannot create the directory", r->dir);
        free(r);
        return 1;
    }
    memset(&times, 0, sizeof times);
    for (i = 0; i < (int)NSTAGE; ++i) { /* a stage not run now: its last run's time */
        char sd[600];
        snprintf(sd, sizeof sd, "%s/%s", r->dir, stages[i].name);
        times.name[i] = stages[i].name;
        times.state[i] = AEF_RUN_NOT_RUN;
        times.seconds[i] = aef_run_seconds(sd);
    }
    times.n = (unsigned)NSTAGE;
    for (i = first; i <= last && i < (int)NSTAGE && rc == 0; ++i) {
        rc = run_stage(r, (unsigned)i, force, &times);
    }
    if (rc == 0 && last == (int)NSTAGE) {
        aef_run_summary_in_t rin;
        memset(&rin, 0, sizeof rin);
        rin.dir = r->dir;
        rin.case_path = r->case_path;
        rin.case_name = r->cf.name;
        rin.have_act = r->have_act;
        rin.k_theta = r->cf.fin.k_theta;
        rin.freeplay = root_freeplay(r);
        {
            double uf = (double)NAN, ud;
            if (flutter_speeds(r, &uf, &ud) == 0) {
                rin.sim_speed = sim_speed(r, uf);
            }
        }
        rin.times = &times;
        rin.total = aef_cli_now() - t0;
        aef_cli_progress(cmd, "[%u/%u] report: %s/report.md", (unsigned)NSTAGE + 1,
                         (unsigned)NSTAGE + 1, r->dir);
        rc = aef_run_summary(&rin) != 0;
        if (rc != 0) {
            aef_cli_error(cmd, "stage report failed: %s", "see the message above");
        }
    }
    if (rc == 0) {
        aef_cli_progress(cmd, "finished in %.1f s: %s", aef_cli_now() - t0, r->dir);
    }
    free(r);
    return rc;
}
