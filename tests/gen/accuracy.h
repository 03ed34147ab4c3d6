/*
 * The float runtime against the double one: the same cases flown by both,
 * measured by the same code (accuracy.c, compiled once per real type).
 * tests/gen/gen_accuracy_ref.c flies them on the double runtime at build
 * time and writes the reference (acc_write): on the double tables, and on
 * the same tables rounded to float (what the float build's table rounding
 * alone does); make test's tests/unit_f32/test_f32_accuracy.c flies them
 * on the float runtime (libaefin_rt_f32.a, the float tables) and compares
 * (acc_read, acc_compare).
 *
 * A case is a generated table of the build's type (real_tables.h) at
 * (U, rho, h), started from rest with its joint at ACC_START_HALF_GAPS
 * half-gaps (the generator's aef_model_start, in double, stored in the
 * reference: the float run starts from it rounded to float), flown
 * t_settle + t_window s. Measured, on the joint's deflection from its gap
 * centre s = eps - offset:
 *  - the limit cycle over the window (t_settle, t_settle + t_window]: its
 *    amplitude max |s| / half-gap (each peak of |s| refined by the parabola
 *    through its three samples) and its frequency (n - 1) / (t_n - t_1)
 *    from the window's n upward zero crossings of s (each interpolated
 *    linearly between its two samples);
 *  - the trajectory at the checkpoints ACC_CHECKPOINTS (s), those leaving
 *    room before the end for ACC_SAMPLES samples `stride` steps apart
 *    (about one cycle: the envelope of a difference, not one instant):
 *    s at those samples, and the time of the first upward zero crossing at
 *    or after the checkpoint. Every crossing's time is kept, so that
 *    acc_compare can find another run's crossing nearest to it: the phase
 *    drift, wrapped to half a cycle either way (once two trajectories
 *    have parted by more than that, only its wrapped value is known).
 * Time is k h_run after k steps, h_run the step the runtime integrates (h
 * rounded to the real type); both builds fly the same number of steps.
 */
#ifndef AEFIN_TESTS_ACCURACY_H
#define AEFIN_TESTS_ACCURACY_H

#include <stdio.h>

#include "aefin/rt/sim.h"

/* X(name, table, U m/s, rho kg/m^3, h s, t_settle s, t_window s, stride
 *   steps, published amplitude half-gaps, published frequency Hz; 0: none)
 * section:  the typical section with pitch freeplay (gen_tables.c) at
 *           U* = 5.099 (b = 0.5 m, omega_alpha = 50 rad/s): published LCO
 *           4.5530 half-gaps at omega / omega_alpha = 0.4432 (test_sim.c)
 * root:     the fin's root spring, half-gap 0.5 mrad, and
 * actuator: its drive train: the steps image's cases (steps_cases.h), each
 *           settled for 4 s (the root table's amplitude still creeps by
 *           1e-5 a cycle at 3 s), then a window of 1 s (about 80 cycles) */
#define ACC_CASES(X)                                                                  \
    X(section, aef_table_section_fp, 127.475, 1.225, 1e-3, 300.0, 100.0, 9u, 4.5530,  \
      0.4432 * 50.0 / 6.283185307179586)                                              \
    X(root, aef_table_fin_root, 274.874, 1.206, 1e-4, 4.0, 1.0, 4u, 0.0, 0.0)        \
    X(actuator, aef_table_fin, 380.0, 1.206, 1e-4, 4.0, 1.0, 4u, 0.0, 0.0)

#define ACC_START_HALF_GAPS 2.0
/* the checkpoints, s (see above) */
#define ACC_CHECKPOINTS {0.01, 0.1, 1.0, 4.0, 10.0, 100.0, 300.0}
#define ACC_MAX_CHECK 7
#define ACC_SAMPLES 32
#define ACC_MAX_CROSS 4096 /* crossings kept: the section's 400 s take about 1400 */

typedef struct acc_case {
    const char *name;
    const aef_model_t *model;
    double U, rho, h;          /* m/s, kg/m^3, s */
    double t_settle, t_window; /* s */
    unsigned stride;           /* steps between a checkpoint's samples */
    double pub_amp, pub_freq;  /* published LCO (half-gaps, Hz); 0: none */
} acc_case_t;

extern const acc_case_t acc_cases[];
extern const unsigned acc_ncases;

typedef struct acc_result {
    unsigned nx;
    double x0[AEF_MAX_STATES]; /* the start (the caller's) */
    double delta;              /* the joint's half-gap (rad or m) */
    double amp, freq;          /* the window's LCO: half-gaps, Hz */
    unsigned long npeak, ncross; /* peaks and upward crossings in the window */
    unsigned ncheck;
    double t_check[ACC_MAX_CHECK];             /* s */
    double s[ACC_MAX_CHECK][ACC_SAMPLES];       /* eps - offset (rad or m) */
    double zc_time[ACC_MAX_CHECK];             /* s, -1: none */
    /* against a reference run (acc_compare): the largest |s - s_ref| over
     * the checkpoint's samples / (the reference's amplitude x half-gap),
     * and the phase drift (degrees of the reference cycle, > 0: later) */
    double dev[ACC_MAX_CHECK], drift[ACC_MAX_CHECK];
    unsigned long steps, switches, slow_steps; /* the sim's counters */
} acc_result_t;

/* Fly case c from r->x0 (r->nx entries, the model's state count) on sim
 * and fill the rest of *r. Statuses of the runtime; AEF_ERR_RANGE for a
 * table without a joint or a start of the wrong size, or a window with
 * fewer than 2 crossings. */
aef_status_t acc_run(aef_sim_t *sim, const acc_case_t *c, acc_result_t *r);

/* r->dev and r->drift against ref, r the result of the last acc_run (its
 * crossings), both of the same case. */
void acc_compare(const acc_result_t *ref, acc_result_t *r);

/* The reference file: acc_write appends a result under a key (a word:
 * the case's name, or the name and a variant), as text with numbers exact
 * to %.17g; acc_read finds the key's in fp (from the start) and fills *r.
 * 0 on success, -1 on a write error or a key missing or malformed. */
int acc_write(FILE *fp, const char *key, const acc_result_t *r);
int acc_read(FILE *fp, const char *key, acc_result_t *r);

#endif
