/*
 * `aefin monitor`: a recording replayed through the runtime's monitoring
 * code as firmware runs it, step by step: the state estimator
 * (aefin/rt/estimator.h) on the measured outputs, the limit-cycle and
 * margin watch (aefin/rt/lco_watch.h) on its joint estimate, the online
 * damping estimator (aefin/rt/damping.h) on the first accelerometer, and
 * the model's flutter speed at the recording's density
 * (aefin/rt/margin.h).
 *
 *   aefin monitor TABLE.blob|CASE.ini RECORDING.csv [-o DIR] [options]
 *
 * The recording (aefin sim --record writes one; tools/recording.h): a CSV
 * with a column t (s, uniform steps) and y1..yN, the table's outputs in its
 * order and units (m/s^2 for an accelerometer, rad or m for a position; a
 * missing sample NaN), optional U (m/s), rho (kg/m^3) columns (else
 * --speed and --density), optional true_eps1 (the joint's true deflection
 * over its half-gap: then the estimate is judged against it). A case file
 * names the table and the settings in a [monitor] part (keys as the
 * options without their dashes, '-' as '_': table = path relative to the
 * case, accel_noise = 0.5, ...; plain numbers in the units below).
 *
 * Options (the estimator's noise model and the watch's alarms):
 *   --accel-noise A   accelerometer noise sd, m/s^2 (default 0.5)
 *   --angle-noise R   position outputs' noise sd, rad or m (default 1e-4)
 *   --qacc Q          process noise density, (modal unit)^2/s^3 (default 1)
 *   --use LIST        the outputs to use, e.g. 1,2,4 (default every measured one)
 *   --speed U, --density RHO  constants for a recording without those columns
 *   --amp-limit A[:H] --acc-limit G[:H] --margin-limit M[:H]  alarms (half-gaps,
 *                     g, m/s) and their hystereses (default off)
 *   --quiet-level Q   joint amplitude of a quiet motion, half-gaps (default 1)
 * Writes in DIR (default out/monitor):
 *   monitor.csv  t, class (0 quiet, 1 decaying, 2 lco, 3 growing, 4
 *                diverging), amplitude (half-gaps), frequency (Hz), growth (per
 *                cycle), predicted (half-gaps), ratio, margin (m/s), alarms
 *                (bits of aefin/rt/lco_watch.h), faults (bits of the outputs),
 *                skipped (bits of the outputs), eps (the joint estimate, half-gaps), eps_sd
 *                (its standard deviation, half-gaps), true_eps (NaN without),
 *                damping and damped_freq (the online estimate of the first
 *                accelerometer's critical mode; NaN until one)
 *   alarms.csv   t, alarm (bit), on (1) or off (0): every change
 *   summary.csv  the figures printed at the end (-1 for a time that did not
 *                come: first_lco_alarm, first_diverging_alarm, true_onset, the
 *                truth's first cycle above quiet, true_past_5, when it first
 *                passed 5 half-gaps; false_alarms, the estimate's alarms that
 *                the truth's own watch does not raise within 0.1 s)
 *   monitor.png  the joint estimate against the truth, the amplitudes, the class
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/io/csv.h"
#include "aefin/io/ini_lines.h"
#include "aefin/io/plot.h"
#include "aefin/io/table.h"
#include "aefin/rt/damping.h"
#include "aefin/rt/eig.h"
#include "aefin/rt/estimator.h"
#include "aefin/rt/lco_watch.h"
#include "aefin/rt/margin.h"
#include "aefin/rt/sim.h"
#include "cli.h"
#include "commands.h"

static const char cmd[] = "monitor";

static void usage(FILE *fp)
{
    fprintf(fp,
            "usage: aefin monitor TABLE.blob|CASE.ini RECORDING.csv [-o DIR] [options]\n"
            "  --accel-noise A   accelerometer noise sd, m/s^2 (default 0.5)\n"
            "  --angle-noise R   position outputs' noise sd, rad or m (default 1e-4)\n"
            "  --qacc Q          process noise density, (modal unit)^2/s^3 (default 1)\n"
            "  --use LIST        outputs to use, from 1, e.g. 1,2,4 (default all measured)\n"
            "  --speed U         m/s, for a recording without a U column\n"
            "  --density RHO     kg/m^3, for one without a rho column (default 1.225)\n"
            "  --amp-limit A[:H] joint amplitude alarm and hysteresis, half-gaps\n"
            "  --acc-limit G[:H] accelerometer amplitude alarm, g\n"
            "  --margin-limit M[:H] flutter margin alarm, m/s\n"
            "  --quiet-level Q   joint amplitude of a quiet motion, half-gaps (default 1)\n"
            "  -o DIR            output directory (default out/monitor)\n");
}

typedef struct settings {
    char table[1024];
    double accel_sd, angle_sd, qacc, U, rho, quiet;
    double lim[3], hyst[3]; /* amplitude, acceleration, margin */
    unsigned use;           /* bits; 0: every measured output */
} settings_t;

/* "A" or "A:H" into lim, hyst (both >= 0). */
static int limit_pair(const char *opt, const char *text, double *lim, double *hyst)
{
    char *end;
    *lim = strtod(text, &end);
    *hyst = 0.0;
    if (*end == ':') {
        *hyst = strtod(end + 1, &end);
    }
    if (*end != '\0' || !(*lim >= 0.0) || !(*hyst >= 0.0) || !isfinite(*lim) ||
        !isfinite(*hyst)) {
        aef_cli_error(cmd, "%s: want LIMIT or LIMIT:HYSTERESIS, both >= 0", opt);
        return 2;
    }
    return 0;
}

/* "1,2,4" into bits 0, 1, 3. */
static int use_list(const char *text, unsigned *bits)
{
    const char *p = text;
    *bits = 0u;
    while (*p != '\0') {
        char *end;
        const long i = strtol(p, &end, 10);
        if (end == p || i < 1 || i > AEF_MAX_SENSORS || (*end != ',' && *end != '\0')) {
            aef_cli_error(cmd, "--use: want output numbers from 1 to %d, comma-separated",
                          AEF_MAX_SENSORS);
            return 2;
        }
        *bits |= 1u << (i - 1);
        p = *end == ',' ? end + 1 : end;
    }
    return 0;
}

/* One option (name without dashes, '_' for '-') from the command line or
 * the case: 0, or 2 with a message. */
static int setting(settings_t *s, const char *name, const char *value)
{
    static const char *const num[6] = {"accel_noise", "angle_noise", "qacc", "speed", "density",
                                       "quiet_level"};
    static const char *const lims[3] = {"amp_limit", "acc_limit", "margin_limit"};
    double *dst[6];
    unsigned i;
    dst[0] = &s->accel_sd;
    dst[1] = &s->angle_sd;
    dst[2] = &s->qacc;
    dst[3] = &s->U;
    dst[4] = &s->rho;
    dst[5] = &s->quiet;
    for (i = 0; i < 6; ++i) {
        if (strcmp(name, num[i]) == 0) {
            return aef_cli_double(cmd, name, value, i == 2 ? 1e-30 : 0.0, 1e12, dst[i]);
        }
    }
    for (i = 0; i < 3; ++i) {
        if (strcmp(name, lims[i]) == 0) {
            return limit_pair(name, value, &s->lim[i], &s->hyst[i]);
        }
    }
    if (strcmp(name, "use") == 0) {
        return use_list(value, &s->use);
    }
    aef_cli_error(cmd, "unknown setting '%s'", name);
    return 2;
}

typedef struct case_ctx {
    settings_t *s;
    const char *dir; /* the case's folder */
    int bad;
} case_ctx_t;

static int case_key(void *user, const char *section, const char *name, const char *value)
{
    case_ctx_t *c = user;
    if (strcmp(section, "monitor") != 0) {
        return 1;
    }
    if (strcmp(name, "table") == 0) {
        snprintf(c->s->table, sizeof c->s->table, "%s%s%s", value[0] == '/' ? "" : c->dir,
                 value[0] == '/' || c->dir[0] == '\0' ? "" : "/", value);
        return 1;
    }
    if (setting(c->s, name, value) != 0) {
        c->bad = 1;
        return 0;
    }
    return 1;
}

/* The model's critical damping at U, rho (every joint in contact): the
 * least damped oscillatory eigenvalue's zeta and frequency (Hz) in the
 * band [f_lo, f_hi] the damping estimator watches, among the modes the
 * air touches (zeta > 1e-4: an in-plane mode has none, and no flight
 * measurement sees it move toward flutter). */
static void model_damping(const aef_model_t *m, double U, double rho, double f_lo, double f_hi,
                          double *zeta, double *f)
{
    static aef_ssm_t s;
    static double a[AEF_MAX_STATES * AEF_MAX_STATES];
    double wr[AEF_MAX_STATES], wi[AEF_MAX_STATES];
    unsigned i;
    *zeta = *f = (double)NAN;
    if (aef_ssm_build(&s, m, U, rho) != AEF_OK) {
        return;
    }
    aef_ssm_dense(&s, (1u << m->nj) - 1u, a);
    if (aef_eig_real(a, s.nx, wr, wi) != AEF_OK) {
        return;
    }
    for (i = 0; i < s.nx; ++i) {
        const double z = -wr[i] / sqrt(wr[i] * wr[i] + wi[i] * wi[i]);
        const double fi = wi[i] / 6.283185307179586;
        if (wi[i] > 0.0 && fi >= f_lo && fi <= f_hi && z > 1e-4 && !(z >= *zeta)) {
            *zeta = z;
            *f = wi[i] / 6.283185307179586;
        }
    }
}

static aef_status_t plot(const char *dir, int truth)
{
    char script[2048], *png = aef_cli_join(dir, "monitor.png"), *csv = aef_cli_join(dir, "monitor.csv");
    aef_status_t st = AEF_ERR_NOMEM;
    if (png != NULL && csv != NULL) {
        const int len = snprintf(
            script, sizeof script,
            "set datafile separator ','\nset grid\nset multiplot layout 3,1\nset key right top\n"
            "set ylabel 'joint (half-gaps)'\nplot '%s' every ::1 using 1:12 with lines "
            "title 'estimate'%s%s%s\n"
            "set ylabel 'amplitude (half-gaps)'\nset logscale y\nplot '%s' every ::1 using "
            "1:($3 > 0 ? $3 : NaN) with lines title 'measured', '' every ::1 using 1:6 with "
            "lines dt 2 title 'predicted'\nunset logscale y\n"
            "set xlabel 't (s)'\nset ylabel 'class, alarms'\nset yrange [-0.5:5]\n"
            "plot '%s' every ::1 using 1:2 with steps title 'class (0 quiet .. 4 diverging)', "
            "'' every ::1 using 1:(($9 > 0) ? 4.5 : NaN) with points pt 7 ps 0.3 "
            "title 'an alarm on'\nunset multiplot\n",
            csv, truth ? ", '" : "", truth ? csv : "",
            truth ? "' every ::1 using 1:14 with lines dt 2 title 'truth'" : "", csv, csv);
        st = len > 0 && (size_t)len < sizeof script ? aef_plot_png(png, 1200, 900, script)
                                                    : AEF_ERR_RANGE;
    }
    free(png);
    free(csv);
    return st;
}

static const char *const alarm_names[7] = {"lco",    "diverging", "amplitude", "accel",
                                           "margin", "fault",     "predicted"};

int aef_cmd_monitor(int argc, char **argv)
{
    static aef_sim_t sim;
    static aef_est_t est;
    static aef_est_ws_t ews;
    static aef_watch_t watch, truth_watch;
    static aef_damping_t dmp;
    static aef_margin_ws_t mws;
    static const char *const mn[16] = {"t",       "class",  "amplitude", "frequency",
                                       "growth",  "predicted", "ratio",  "margin",
                                       "alarms",  "faults", "skipped",   "eps",
                                       "eps_sd",  "true_eps", "damping", "damped_freq"};
    static const char *const mu[16] = {"s", "-", "half-gap", "Hz", "-", "half-gap", "-", "m/s",
                                       "-", "-", "-", "half-gap", "half-gap", "half-gap",
                                       "-", "Hz"};
    static const char *const an[3] = {"t", "alarm", "on"};
    static const char *const au[3] = {"s", "bit", "-"};
    settings_t s;
    const char *src = NULL, *rec_path = NULL, *dir = "out/monitor";
    aef_csv_table_t rec;
    aef_csv_t out, alarms;
    char err[1024];
    void *blob = NULL;
    aef_model_t m;
    long ct, cu, crho, cmach, ctrue, cy[AEF_MAX_SENSORS];
    double r[AEF_MAX_SENSORS], dt, U, rho, uf = (double)NAN, ff = 0.0, zm = (double)NAN,
                                          fm = (double)NAN, zd = (double)NAN, fd = (double)NAN;
    double t_lco = -1.0, t_onset = -1.0, t_div = -1.0, t_true5 = -1.0, err2 = 0.0,
           u_damp = 0.0, pend_t[7];
    unsigned pend = 0u, nfalse = 0u;
    unsigned long k, nbad = 0, nerr = 0;
    unsigned i, mask = 0u, measured = 0u, prev_alarms = 0u, nalarm_events = 0u, excluded = 0u, acc0 = 0u;
    int a, have_acc = 0, rc = 1;
    aef_status_t st;
    memset(&s, 0, sizeof s);
    s.accel_sd = 0.5;
    s.angle_sd = 1e-4;
    s.qacc = 1.0;
    s.rho = 1.225;
    s.quiet = 1.0;
    /* the positionals and -o first, then the case, then the options over it */
    for (a = 1; a < argc; ++a) {
        const char *o = argv[a];
        if (strcmp(o, "-h") == 0 || strcmp(o, "--help") == 0) {
            usage(stdout);
            return 0;
        } else if (strcmp(o, "-o") == 0 && a + 1 < argc) {
            dir = argv[++a];
        } else if (strncmp(o, "--", 2) == 0 && a + 1 < argc) {
            ++a; /* applied below */
        } else if (o[0] == '-' || rec_path != NULL) {
            aef_cli_error(cmd, "unexpected argument '%s'", o);
            usage(stderr);
            return 2;
        } else if (src == NULL) {
            src = o;
        } else {
            rec_path = o;
        }
    }
    if (src == NULL || rec_path == NULL) {
        aef_cli_error(cmd, "want a table (or case) and a recording");
        usage(stderr);
        return 2;
    }
    {
        const size_t n = strlen(src);
        if (n > 4 && strcmp(src + n - 4, ".ini") == 0) {
            char folder[1024], msg[256];
            case_ctx_t c;
            const char *slash = strrchr(src, '/');
            int line;
            snprintf(folder, sizeof folder, "%.*s", slash != NULL ? (int)(slash - src) : 0, src);
            c.s = &s;
            c.dir = folder;
            c.bad = 0;
            line = aef_ini_parse(src, case_key, &c, msg, sizeof msg);
            if (line != 0) {
                if (!c.bad) {
                    aef_ini_outcome(src, line, msg, err, sizeof err);
                    aef_cli_error(cmd, "%s", err);
                } else {
                    aef_cli_error(cmd, "%s:%d: [monitor]: the setting above", src, line);
                }
                return 1;
            }
            if (s.table[0] == '\0') {
                aef_cli_error(cmd, "%s: [monitor] table: missing (the model table's blob, from "
                                   "aefin tables or aefin run)",
                              src);
                return 1;
            }
        } else {
            snprintf(s.table, sizeof s.table, "%s", src);
        }
    }
    for (a = 1; a < argc; ++a) {
        if (strcmp(argv[a], "-o") == 0 && a + 1 < argc) {
            ++a;
        } else if (strncmp(argv[a], "--", 2) == 0 && a + 1 < argc) {
            char name[64];
            size_t j;
            snprintf(name, sizeof name, "%s", argv[a] + 2);
            for (j = 0; name[j] != '\0'; ++j) {
                name[j] = name[j] == '-' ? '_' : name[j];
            }
            if (setting(&s, name, argv[++a]) != 0) {
                usage(stderr);
                return 2;
            }
        }
    }
    st = aef_table_read_blob(s.table, &blob, &m);
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s: %s (a blob of aefin tables?)", s.table, aef_status_str(st));
        return 1;
    }
    if (m.nj == 0 || m.n_y == 0) {
        aef_cli_error(cmd, "%s: the table has %s: nothing to monitor", s.table,
                      m.nj == 0 ? "no freeplay joint" : "no sensor outputs ([sensors] in the case)");
        free(blob);
        return 1;
    }
    if (aef_csv_read(rec_path, &rec, err, sizeof err) != AEF_OK) {
        aef_cli_error(cmd, "%s", err);
        free(blob);
        return 1;
    }
    ct = aef_csv_column(&rec, "t");
    cu = aef_csv_column(&rec, "U");
    crho = aef_csv_column(&rec, "rho");
    cmach = aef_csv_column(&rec, "mach");
    ctrue = aef_csv_column(&rec, "true_eps1");
    for (i = 0; i < m.n_y; ++i) {
        char name[16];
        snprintf(name, sizeof name, "y%u", i + 1);
        cy[i] = aef_csv_column(&rec, name);
        if ((int)m.sensor_kind[i] != AEF_SENSOR_ESTIMATE && cy[i] >= 0) {
            measured |= 1u << i;
        }
        r[i] = (int)m.sensor_kind[i] == AEF_SENSOR_ACCEL ? s.accel_sd * s.accel_sd
                                                          : s.angle_sd * s.angle_sd;
        if ((int)m.sensor_kind[i] == AEF_SENSOR_ACCEL && !have_acc && cy[i] >= 0) {
            have_acc = 1;
            acc0 = i;
        }
    }
    mask = s.use != 0u ? s.use & measured : measured;
    if (ct < 0 || rec.nrow < 2 || (s.use & ~measured) != 0u || mask == 0u ||
        (cu < 0 && !(s.U > 0.0))) {
        aef_cli_error(cmd, "%s: %s", rec_path,
                      ct < 0 || rec.nrow < 2       ? "want a column t and two rows at least"
                      : (s.use & ~measured) != 0u ? "--use names an output not measured there"
                      : mask == 0u ? "no measured output of the table (y1..yN)"
                                   : "no U column: give --speed");
        aef_csv_table_free(&rec);
        free(blob);
        return 2;
    }
    for (k = 0; cmach >= 0 && k < rec.nrow; ++k) {
        const double mk = rec.v[k * rec.ncol + (size_t)cmach];
        if (!(fabs(mk - m.mach) <= 1e-6)) {
            aef_cli_error(cmd, "%s: row %lu: Mach %g, and the table is for Mach %g (a recording "
                               "at other Mach numbers needs a table made at them)",
                          rec_path, k + 1, mk, (double)m.mach);
            aef_csv_table_free(&rec);
            free(blob);
            return 2;
        }
    }
    dt = rec.v[(size_t)rec.ncol + (size_t)ct] - rec.v[ct];
    for (k = 2; k < rec.nrow; ++k) {
        const double d = rec.v[k * rec.ncol + (size_t)ct] - rec.v[(k - 1) * rec.ncol + (size_t)ct];
        if (!(fabs(d - dt) <= 1e-6 * dt)) {
            aef_cli_error(cmd, "%s: row %lu: the samples are not uniform in t (%g s against %g)",
                          rec_path, k + 1, d, dt);
            aef_csv_table_free(&rec);
            free(blob);
            return 2;
        }
    }
    U = cu >= 0 ? rec.v[cu] : s.U;
    rho = crho >= 0 ? rec.v[crho] : s.rho;
    st = aef_sim_init(&sim, &m, U, rho, dt);
    if (st == AEF_OK) {
        st = aef_est_init(&est, &sim, mask, r, NULL, s.qacc, &ews);
    }
    if (st == AEF_OK) {
        aef_watch_params_t wp;
        aef_watch_params_default(&wp);
        wp.quiet = s.quiet;
        wp.amp_limit = s.lim[0];
        wp.amp_hyst = s.hyst[0];
        wp.acc_limit = s.lim[1];
        wp.acc_hyst = s.hyst[1];
        wp.margin_limit = s.lim[2];
        wp.margin_hyst = s.hyst[2];
        st = aef_watch_init(&watch, &m, 0, &wp);
        if (st == AEF_OK) {
            st = aef_watch_init(&truth_watch, &m, 0, &wp);
        }
    }
    if (st == AEF_OK) {
        st = aef_damping_init(&dmp, 8, 64, dt, 1.0, 20.0, fmin(400.0, 0.45 / dt));
    }
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s at %g m/s, %g kg/m^3: %s", s.table, U, rho, aef_status_str(st));
        aef_csv_table_free(&rec);
        free(blob);
        return 1;
    }
    st = aef_mkdirs(dir);
    if (st == AEF_OK) {
        char *p = aef_cli_join(dir, "monitor.csv");
        st = p != NULL ? aef_csv_open(&out, p, "the monitor's time series", 16, mn, mu)
                       : AEF_ERR_NOMEM;
        free(p);
    }
    if (st == AEF_OK) {
        char *p = aef_cli_join(dir, "alarms.csv");
        st = p != NULL ? aef_csv_open(&alarms, p, "alarm changes", 3, an, au) : AEF_ERR_NOMEM;
        free(p);
        if (st != AEF_OK) {
            aef_csv_abort(&out);
        }
    }
    if (st != AEF_OK) {
        aef_cli_error(cmd, "%s: %s", dir, aef_status_str(st));
        aef_csv_table_free(&rec);
        free(blob);
        return 1;
    }
    aef_cli_progress(cmd, "%s: %lu samples of %g s, %u outputs used; gains in %u and %u "
                          "doubling steps",
                     rec_path, (unsigned long)rec.nrow, dt, est.nm, est.iters[0],
                     est.iters[est.nconf - 1]);
    for (k = 0; k < rec.nrow && st == AEF_OK; ++k) {
        const double *row = rec.v + k * rec.ncol;
        const double t = row[ct];
        const double Uk = cu >= 0 ? row[cu] : s.U, rk = crho >= 0 ? row[crho] : s.rho;
        double y[AEF_MAX_SENSORS], eps, var, v[16];
        aef_status_t se;
        if (k == 0 || fabs(rk - rho) > 1e-3 * rho) {
            /* the flutter speed at the density (a background task in firmware) */
            double wf = 0.0;
            if (aef_flutter_speed(&m, rk, 0.2 * Uk, 5.0 * Uk, 40, 1e-6, &mws, &uf, &wf) ==
                AEF_OK) {
                ff = wf / 6.283185307179586;
            } else {
                uf = (double)NAN;
            }
        }
        if (fabs(Uk - U) > 1e-3 * U || fabs(rk - rho) > 1e-3 * rho) {
            U = Uk;
            rho = rk;
            st = aef_sim_set_condition(&sim, U, rho, dt);
            if (st == AEF_OK) {
                st = aef_est_gains(&est, &ews);
            }
        }
        if (k == 0 || fabs(Uk - watch.U) > 1e-6 * Uk) {
            (void)aef_watch_set_condition(&watch, Uk, uf, ff);
            (void)aef_watch_set_condition(&truth_watch, Uk, uf, ff);
        }
        if (k == 0 || fabs(Uk - u_damp) > 1e-3 * Uk) {
            u_damp = Uk;
            model_damping(&m, Uk, rk, dmp.f_lo, dmp.f_hi, &zm, &fm);
        }
        for (i = 0; i < m.n_y; ++i) {
            y[i] = cy[i] >= 0 ? row[cy[i]] : (double)NAN;
        }
        if (st != AEF_OK) {
            break;
        }
        if (k > 0) { /* the first sample is the estimator's start */
            se = aef_est_step(&est, NULL, y);
            if (se == AEF_ERR_NONFINITE || se == AEF_ERR_RANGE) {
                ++nbad;
            } else if (se != AEF_OK) {
                st = se;
                break;
            }
        }
        (void)aef_est_joint(&est, 0, &eps, &var);
        (void)aef_watch_update(&watch, t, eps, y);
        if (watch.faults & mask & ~excluded) { /* leave the failed output out */
            excluded |= watch.faults & mask;
            if (aef_est_exclude(&est, &ews, excluded) == AEF_OK) {
                (void)aef_est_gains(&est, &ews);
                aef_cli_progress(cmd, "t = %.4f s: output(s) %#x judged failed, left out", t,
                                 excluded);
            }
        }
        if (ctrue >= 0 && isfinite(row[ctrue]) && t_true5 < 0.0 && fabs(row[ctrue]) > 5.0) {
            t_true5 = t;
        }
        if (ctrue >= 0 && isfinite(row[ctrue])) {
            const double te = row[ctrue] * m.joint_delta[0];
            const unsigned long c0 = truth_watch.cycles;
            (void)aef_watch_update(&truth_watch, t, te, NULL);
            if (t_onset < 0.0 && truth_watch.cycles > c0 && truth_watch.amplitude > s.quiet) {
                t_onset = t; /* the end of the truth's first cycle above quiet */
            }
            if (k >= rec.nrow / 2) {
                err2 += (eps - te) * (eps - te);
                ++nerr;
            }
        }
        if (have_acc && isfinite(y[acc0]) && !((watch.faults >> acc0) & 1u)) {
            (void)aef_damping_update(&dmp, y[acc0]);
        }
        if (k % 256u == 0u) {
            double z, f;
            if (aef_damping_mode(&dmp, &f, &z) == AEF_OK) {
                zd = z;
                fd = f;
            }
        }
        if ((watch.alarms & AEF_ALARM_LCO) && t_lco < 0.0) {
            t_lco = t;
        }
        if ((watch.alarms & AEF_ALARM_DIVERGING) && t_div < 0.0) {
            t_div = t;
        }
        if (ctrue >= 0) {
            /* an alarm of the estimate's watch is false when the truth's
             * watch (the same on the true joint) neither has it at that
             * moment nor raises it within 0.1 s; the acceleration and fault
             * alarms, of the samples themselves, are not judged */
            const unsigned judged = AEF_ALARM_LCO | AEF_ALARM_DIVERGING | AEF_ALARM_AMPLITUDE |
                                    AEF_ALARM_PREDICTED;
            const unsigned on = watch.alarms & ~prev_alarms & judged;
            for (i = 0; i < 7; ++i) {
                const unsigned bit = 1u << i;
                if ((on & bit) && !(truth_watch.alarms & bit) && !(pend & bit)) {
                    pend |= bit;
                    pend_t[i] = t;
                }
                if ((pend & bit) && (truth_watch.alarms & bit)) {
                    pend &= ~bit;
                } else if ((pend & bit) && t - pend_t[i] > 0.1) {
                    pend &= ~bit;
                    ++nfalse;
                    aef_cli_progress(cmd, "t = %.4f s: the %s alarm is false (the truth's watch "
                                          "does not raise it within 0.1 s)",
                                     pend_t[i], alarm_names[i]);
                }
            }
        }
        if (watch.alarms != prev_alarms) {
            for (i = 0; i < 7 && st == AEF_OK; ++i) {
                const unsigned bit = 1u << i;
                if ((watch.alarms ^ prev_alarms) & bit) {
                    const double ev[3] = {t, (double)bit, (watch.alarms & bit) ? 1.0 : 0.0};
                    st = aef_csv_row(&alarms, ev);
                    ++nalarm_events;
                    aef_cli_progress(cmd, "t = %.4f s: %s alarm %s (%s, %.3g half-gaps)", t,
                                     alarm_names[i], ev[2] > 0.0 ? "on" : "off",
                                     aef_watch_class_name(watch.motion), watch.amplitude);
                }
            }
            prev_alarms = watch.alarms;
        }
        v[0] = t;
        v[1] = (double)watch.motion;
        v[2] = watch.amplitude;
        v[3] = watch.frequency;
        v[4] = watch.growth;
        v[5] = watch.predicted;
        v[6] = watch.ratio;
        v[7] = watch.margin;
        v[8] = (double)watch.alarms;
        v[9] = (double)watch.faults;
        v[10] = (double)est.skipped_last;
        v[11] = eps / m.joint_delta[0];
        v[12] = sqrt(var) / m.joint_delta[0];
        v[13] = ctrue >= 0 ? row[ctrue] : (double)NAN;
        v[14] = zd;
        v[15] = fd;
        if (st == AEF_OK) {
            st = aef_csv_row(&out, v);
        }
    }
    if (st == AEF_OK) {
        st = aef_csv_close(&out);
        if (st == AEF_OK) {
            st = aef_csv_close(&alarms);
        } else {
            aef_csv_abort(&alarms);
        }
    } else {
        aef_csv_abort(&out);
        aef_csv_abort(&alarms);
    }
    if (st == AEF_OK) {
        static const char *const sn[20] = {"samples",      "skipped",        "class",
                                           "amplitude",    "frequency",      "predicted",
                                           "margin",       "first_lco_alarm", "alarm_changes",
                                           "true_amplitude", "eps_rms_error", "damping",
                                           "model_damping", "true_onset",    "latency_cycles",
                                           "excluded", "true_class", "first_diverging_alarm",
                                           "true_past_5", "false_alarms"};
        static const char *const su[20] = {"-", "-", "-", "half-gap", "Hz", "half-gap", "m/s",
                                           "s", "-", "half-gap", "half-gap", "-", "-", "s",
                                           "cycles", "-", "-", "s", "s", "-"};
        double sv[20];
        char *p = aef_cli_join(dir, "summary.csv");
        sv[0] = (double)rec.nrow;
        sv[1] = (double)nbad;
        sv[2] = (double)watch.motion;
        sv[3] = watch.amplitude;
        sv[4] = watch.frequency;
        sv[5] = watch.predicted;
        sv[6] = watch.margin;
        sv[7] = t_lco;
        sv[8] = (double)nalarm_events;
        sv[9] = ctrue >= 0 ? truth_watch.amplitude : (double)NAN;
        sv[10] = nerr > 0 ? sqrt(err2 / (double)nerr) / m.joint_delta[0] : (double)NAN;
        sv[11] = zd;
        sv[12] = zm;
        sv[13] = t_onset;
        sv[14] = t_onset >= 0.0 && t_lco >= 0.0 ? (t_lco - t_onset) * watch.frequency
                                                : (double)NAN;
        sv[15] = (double)excluded;
        sv[16] = ctrue >= 0 ? (double)truth_watch.motion : (double)NAN;
        sv[17] = t_div;
        sv[18] = t_true5;
        sv[19] = ctrue >= 0 ? (double)nfalse : (double)NAN;
        st = p != NULL ? aef_csv_write_table(p, "what the monitor found", 20, sn, su, 1, sv)
                       : AEF_ERR_NOMEM;
        free(p);
        aef_cli_progress(cmd, "end: %s, joint amplitude %.4g half-gaps at %.4g Hz (predicted "
                              "%.4g), margin %.4g m/s (flutter %.5g m/s); %lu samples skipped; "
                              "%u alarm changes",
                         aef_watch_class_name(watch.motion), watch.amplitude, watch.frequency,
                         watch.predicted, watch.margin, uf, nbad, nalarm_events);
        if (ctrue >= 0) {
            aef_cli_progress(cmd, "against the truth: its amplitude %.4g half-gaps (%s), the "
                                  "estimate's %+.2f %%; rms error of the joint estimate %.3g "
                                  "half-gaps over the second half; the limit-cycle alarm %.3g "
                                  "cycles after the truth's first cycle above quiet; %u false "
                                  "alarms",
                             truth_watch.amplitude, aef_watch_class_name(truth_watch.motion),
                             100.0 * (watch.amplitude / truth_watch.amplitude - 1.0), sv[10],
                             sv[14], nfalse);
        }
        aef_cli_progress(cmd, "critical mode: model zeta %.4f at %.4g Hz, data %.4f at %.4g Hz",
                         zm, fm, zd, fd);
    }
    if (st == AEF_OK && aef_plot_available() && plot(dir, ctrue >= 0) != AEF_OK) {
        aef_cli_error(cmd, "%s: monitor.png failed", dir);
        st = AEF_ERR_IO;
    }
    if (st == AEF_OK) {
        aef_cli_progress(cmd, "wrote %s/monitor.csv, alarms.csv, summary.csv%s", dir,
                         aef_plot_available() ? ", monitor.png" : "");
        rc = 0;
    } else {
        aef_cli_error(cmd, "%s", aef_status_str(st));
    }
    aef_csv_table_free(&rec);
    free(blob);
    return rc;
}
