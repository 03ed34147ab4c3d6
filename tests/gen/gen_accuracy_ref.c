/*
 * Build-time generator of the float test's reference (host, double
 * runtime): every case of accuracy.h flown by libaefin_rt.a from the start
 * aef_model_start gives (the joint at ACC_START_HALF_GAPS half-gaps, at
 * rest), measured by accuracy.c, the measurement the float test runs on
 * the float runtime:
 *  - NAME: on the double table;
 *  - NAME/rounded: on the same table with every number rounded to float
 *    (as `--real float` rounds it), still in double: the share of the
 *    float build's departure that its table's rounding makes alone;
 *  - NAME/start: on the double table from the start rounded to float (the
 *    float run's start): how much the dynamics themselves amplify a
 *    perturbation of that size;
 * both compared with NAME (acc_compare).
 * A window of NAME that is no limit cycle with contact (amplitude above
 * one half-gap, at least 10 crossings) fails the generator.
 *
 *   gen_accuracy_ref OUT
 * writes OUT whole or not at all (aefin/io/afile.h).
 */
#include <stdio.h>
#include <stdlib.h>

#include "accuracy.h"
#include "aefin/io/afile.h"
#include "aefin/sim/bifurcation.h"

static aef_sim_t sim;
static acc_result_t r, rr, rs;

/* *out: model m with every number rounded to float, its arrays in *store
 * (malloc, the caller's to free), sealed. */
static aef_status_t round_model(const aef_model_t *m, aef_model_t *out, double **store)
{
    /* the arrays of aef_model_t in aef_blob_section_t order */
    const aef_real_t **field[AEF_BLOB_NSECTIONS];
    size_t total = 0, k = 0, i;
    unsigned s;
    *out = *m;
    field[AEF_SEC_M] = &out->M;
    field[AEF_SEC_C] = &out->C;
    field[AEF_SEC_K] = &out->K;
    field[AEF_SEC_B] = &out->B;
    field[AEF_SEC_ROOT_ROW] = &out->root_row;
    field[AEF_SEC_JOINT_C] = &out->joint_c;
    field[AEF_SEC_JOINT_K] = &out->joint_k;
    field[AEF_SEC_JOINT_K_GAP] = &out->joint_k_gap;
    field[AEF_SEC_JOINT_DELTA] = &out->joint_delta;
    field[AEF_SEC_JOINT_OFFSET] = &out->joint_offset;
    field[AEF_SEC_JOINT_PRELOAD] = &out->joint_preload;
    field[AEF_SEC_A0] = &out->A0;
    field[AEF_SEC_A1] = &out->A1;
    field[AEF_SEC_A2] = &out->A2;
    field[AEF_SEC_D] = &out->D;
    field[AEF_SEC_E] = &out->E;
    field[AEF_SEC_R] = &out->R;
    field[AEF_SEC_LCO_AMP] = &out->lco_amp;
    field[AEF_SEC_LCO_SPEED] = &out->lco_speed;
    field[AEF_SEC_LCO_FREQ] = &out->lco_freq;
    field[AEF_SEC_SENSOR_ROW] = &out->sensor_row;
    field[AEF_SEC_SENSOR_KIND] = &out->sensor_kind;
    for (s = 0; s < AEF_BLOB_NSECTIONS; ++s) {
        total += aef_model_section_count(m, (aef_blob_section_t)s);
    }
    *store = malloc((total > 0 ? total : 1) * sizeof **store);
    if (*store == NULL) {
        return AEF_ERR_NOMEM;
    }
    for (s = 0; s < AEF_BLOB_NSECTIONS; ++s) {
        const size_t n = aef_model_section_count(m, (aef_blob_section_t)s);
        const double *a = aef_model_section(m, (aef_blob_section_t)s);
        for (i = 0; i < n; ++i) {
            (*store)[k + i] = (double)(float)a[i];
        }
        *field[s] = n > 0 ? *store + k : NULL;
        k += n;
    }
    out->b_ref = (double)(float)m->b_ref;
    out->mach = (double)(float)m->mach;
    out->k_min = (double)(float)m->k_min;
    out->k_max = (double)(float)m->k_max;
    return aef_model_seal(out);
}

/* case c: NAME, NAME/rounded and NAME/start into out; 0 on success */
static int reference(FILE *out, const acc_case_t *c)
{
    const aef_model_t *m = c->model;
    aef_model_t rounded;
    acc_case_t cr = *c;
    double *store = NULL;
    char key[80], key2[80];
    unsigned i;
    aef_status_t st;
    r.nx = 2u * (m->nm + m->na) + m->nl;
    st = aef_model_start(m, 0, ACC_START_HALF_GAPS, r.x0);
    if (st == AEF_OK) {
        st = acc_run(&sim, c, &r);
    }
    if (st != AEF_OK || !(r.amp > 1.0) || r.ncross < 10u) {
        fprintf(stderr, "gen_accuracy_ref: %s: %s, amplitude %g half-gaps, %lu crossings: "
                        "no limit cycle with contact\n",
                c->name, aef_status_str(st), r.amp, r.ncross);
        return 1;
    }
    rr = r;
    st = round_model(m, &rounded, &store);
    cr.model = &rounded;
    if (st == AEF_OK) {
        st = acc_run(&sim, &cr, &rr);
    }
    free(store);
    if (st == AEF_OK) {
        acc_compare(&r, &rr);
        rs = r;
        for (i = 0; i < r.nx; ++i) {
            rs.x0[i] = (double)(float)r.x0[i];
        }
        st = acc_run(&sim, c, &rs);
    }
    if (st != AEF_OK) {
        fprintf(stderr, "gen_accuracy_ref: %s, rounded to float: %s\n", c->name,
                aef_status_str(st));
        return 1;
    }
    acc_compare(&r, &rs);
    snprintf(key, sizeof key, "%s/rounded", c->name);
    snprintf(key2, sizeof key2, "%s/start", c->name);
    printf("gen_accuracy_ref: %s: nx %u, a limit cycle of %.6g half-gaps at %.6g Hz (%lu "
           "steps, %lu with a switch); the table rounded to float: %+.2e, %+.2e; the start: "
           "%+.2e, %+.2e\n",
           c->name, r.nx, r.amp, r.freq, r.steps, r.slow_steps, rr.amp / r.amp - 1.0,
           rr.freq / r.freq - 1.0, rs.amp / r.amp - 1.0, rs.freq / r.freq - 1.0);
    return acc_write(out, c->name, &r) != 0 || acc_write(out, key, &rr) != 0 ||
           acc_write(out, key2, &rs) != 0;
}

int main(int argc, char **argv)
{
    aef_afile_t out;
    unsigned i;
    int bad = 0;
    if (argc != 2) {
        fprintf(stderr, "usage: gen_accuracy_ref OUT\n");
        return 2;
    }
    if (aef_afile_open(&out, argv[1]) != AEF_OK) {
        fprintf(stderr, "gen_accuracy_ref: cannot write %s\n", argv[1]);
        return 1;
    }
    for (i = 0; i < acc_ncases && !bad; ++i) {
        bad = reference(out.fp, &acc_cases[i]);
    }
    if (bad) {
        aef_afile_abort(&out);
        return 1;
    }
    if (aef_afile_commit(&out) != AEF_OK) {
        fprintf(stderr, "gen_accuracy_ref: cannot write %s\n", argv[1]);
        return 1;
    }
    return 0;
}
