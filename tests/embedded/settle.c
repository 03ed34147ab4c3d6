/*
 * Build-time generator of the steps image's starting states (host): each
 * case of steps_cases.h is flown by the host runtime from rest with its
 * joint at STEPS_START_HALF_GAPS half-gaps (aef_model_start) for its
 * settling time; the state reached is the image's start. The window the
 * image then measures (STEPS_MEASURED steps from that state) is flown here
 * too and must classify as a limit cycle (aef_lco_extract, no transient
 * rejected), with contact in it (steps with a joint switch): otherwise the
 * generator fails and says what the motion was.
 *
 *   settle OUT.h
 * writes OUT.h (through OUT.h.tmp): per case `steps_x0_NAME[nx]` (exact
 * hexadecimal doubles) and the macros STEPS_T0_NAME (s), STEPS_AMP_NAME
 * (joint amplitude, half-gaps) and STEPS_FREQ_NAME (Hz) of that window.
 */
#include <stdio.h>
#include <string.h>

#include "aefin/sim/bifurcation.h"
#include "aefin/sim/lco_extract.h"
#include "aefin/rt/sim.h"
#include "fin/root/model.h"   /* aefin tables --freeplay (aef_table_fin_root) */
#include "fin/tables/model.h" /* aefin tables --actuator (aef_table_fin) */
#include "steps_cases.h"

static aef_sim_t sim;
static double sig[STEPS_MEASURED];

static int settle(FILE *out, const char *name, const aef_model_t *m, double U, double rho,
                  double h, double t_settle)
{
    const unsigned long n_settle = (unsigned long)(t_settle / h + 0.5);
    double x0[AEF_MAX_STATES], xs[AEF_MAX_STATES];
    unsigned long k, slow0;
    unsigned i;
    aef_extract_opts_t o;
    aef_extract_t ex;
    aef_status_t st = aef_model_start(m, 0, STEPS_START_HALF_GAPS, x0);
    if (st == AEF_OK) {
        st = aef_sim_init(&sim, m, U, rho, h);
    }
    if (st == AEF_OK) {
        st = aef_sim_set_state(&sim, x0, 0.0);
    }
    for (k = 0; k < n_settle && st == AEF_OK; ++k) {
        st = aef_sim_step(&sim, NULL);
    }
    if (st != AEF_OK) {
        fprintf(stderr, "settle: %s: %s after %lu steps\n", name, aef_status_str(st), k);
        return 1;
    }
    memcpy(xs, aef_sim_state(&sim), aef_sim_active(&sim)->ssm.nx * sizeof xs[0]);
    slow0 = sim.slow_steps;
    for (k = 0; k < STEPS_MEASURED && st == AEF_OK; ++k) {
        st = aef_sim_step(&sim, NULL);
        sig[k] = aef_model_signal(m, aef_sim_state(&sim));
    }
    aef_extract_opts_default(&o);
    o.transient = 0.0;
    if (st == AEF_OK) {
        st = aef_lco_extract(sig, STEPS_MEASURED, h, &o, &ex, NULL, 0, NULL);
    }
    if (st != AEF_OK || ex.motion != AEF_MOTION_LCO || sim.slow_steps == slow0) {
        fprintf(stderr,
                "settle: %s: the %u steps after %g s are not a limit cycle with contact "
                "(%s, motion %s, amplitude %g half-gaps, %lu steps with a switch)\n",
                name, STEPS_MEASURED, t_settle, aef_status_str(st),
                st == AEF_OK ? aef_motion_name(ex.motion) : "-", st == AEF_OK ? ex.amplitude : 0.0,
                sim.slow_steps - slow0);
        return 1;
    }
    fprintf(out,
            "\n/* %s: nx %u, U %.17g m/s, rho %.17g kg/m^3, h %.17g s; %lu steps from %g "
            "half-gaps;\n * then %u steps: a limit cycle of period %u, %.6g half-gaps, %.6g Hz, "
            "%lu steps with a switch */\n",
            name, aef_sim_active(&sim)->ssm.nx, U, rho, h, n_settle, STEPS_START_HALF_GAPS, STEPS_MEASURED,
            ex.period_count, ex.amplitude, ex.frequency, sim.slow_steps - slow0);
    fprintf(out, "#define STEPS_T0_%s %a\n#define STEPS_AMP_%s %a\n#define STEPS_FREQ_%s %a\n",
            name, (double)n_settle * h, name, ex.amplitude, name, ex.frequency);
    fprintf(out, "static const double steps_x0_%s[%u] = {", name, aef_sim_active(&sim)->ssm.nx);
    for (i = 0; i < aef_sim_active(&sim)->ssm.nx; ++i) {
        fprintf(out, "%s%a%s", i % 4 == 0 ? "\n    " : " ", xs[i], i + 1 < aef_sim_active(&sim)->ssm.nx ? "," : "");
    }
    fprintf(out, "\n};\n");
    printf("settle: %s: nx %u, %lu steps to a limit cycle of %.4g half-gaps at %.4g Hz "
           "(%lu of the next %u steps with a switch)\n",
           name, aef_sim_active(&sim)->ssm.nx, n_settle, ex.amplitude, ex.frequency, sim.slow_steps - slow0,
           STEPS_MEASURED);
    return 0;
}

int main(int argc, char **argv)
{
    char tmp[1024];
    FILE *out;
    int bad = 0;
    if (argc != 2) {
        fprintf(stderr, "usage: settle OUT.h\n");
        return 2;
    }
    snprintf(tmp, sizeof tmp, "%s.tmp", argv[1]);
    out = fopen(tmp, "w");
    if (out == NULL) {
        fprintf(stderr, "settle: cannot write %s\n", tmp);
        return 1;
    }
    fprintf(out, "/* Starting states of the steps image (tests/embedded/image_steps.c): the "
                 "cases of\n * steps_cases.h settled into their limit cycles on the host by "
                 "tests/embedded/settle.c.\n * Generated; do not edit. */\n"
                 "#ifndef AEFIN_STEPS_SETTLED_H\n#define AEFIN_STEPS_SETTLED_H\n");
#define SETTLE(name, table, U, rho, h, ts) bad |= settle(out, #name, &table, U, rho, h, ts);
    STEPS_CASES(SETTLE)
#undef SETTLE
    fprintf(out, "\n#endif\n");
    if (fclose(out) != 0 || bad) {
        remove(tmp);
        return 1;
    }
    if (rename(tmp, argv[1]) != 0) {
        fprintf(stderr, "settle: cannot rename %s to %s\n", tmp, argv[1]);
        remove(tmp);
        return 1;
    }
    return 0;
}
