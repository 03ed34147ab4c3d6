/*
 * The estimator's freeplay tracking scenario, compiled once per real type
 * (tests/unit/test_estimator.c in double, tests/unit_f32/
 * test_estimator_f32.c in float): the typical section with pitch freeplay
 * (half-gap EST_TRACK_DELTA rad) at U* 5.099, where its limit cycle has a
 * pitch amplitude of 4.553 half-gaps (tests/unit/test_sim.c). A truth
 * simulator starts on it and is driven by a small process noise (the
 * filter's own model of it, EST_TRACK_QACC) and measured by the
 * accelerometer (output 0, noise 0.1 m/s^2, range 100 m/s^2); the
 * estimator starts from rest and sees that accelerometer only, so the
 * joint deflection (output 2, the pitch) is a state it reconstructs
 * through the switching dynamics. Every 97th sample is NaN and every 101st
 * out of range (1000 m/s^2): each step's status and skip mask are checked
 * against what was fed. Over the last 5 s of 40 (about 5 cycles) the
 * joint estimate's error is measured against the truth's amplitude.
 */
#ifndef AEFIN_TESTS_EST_TRACK_H
#define AEFIN_TESTS_EST_TRACK_H

#include "aefin/rt/estimator.h"

#define EST_TRACK_DELTA 0.01
#define EST_TRACK_QACC 1e-4

typedef struct est_track {
    double amp;       /* the truth's joint amplitude over the window, rad */
    double rms_err;   /* the joint estimate's rms error there, rad */
    double rms_sd;    /* the filter's own rms standard deviation there, rad */
    unsigned bad_status; /* steps whose status or skip mask was not the expected */
    unsigned long fed_bad; /* NaN and out-of-range samples fed */
} est_track_t;

/* A standard normal deviate (Box-Muller on the tests' uniform, which is
 * in (-1, 1)), from the generator's state *seed. */
double est_track_gauss(unsigned long *seed);

/* Add to s's state a draw of the filter's process noise over a step h
 * (s): per DOF i, (q_i, q'_i) ~ N(0, qacc [[h^3/3, h^2/2], [h^2/2, h]]),
 * from the tests' generator at *seed. aef_sim_set_state's status. */
aef_status_t est_track_kick(aef_sim_t *s, double qacc, double h, unsigned long *seed);

/* The outputs at s's state into y, each with Gaussian noise of standard
 * deviation sd[i] (its units). aef_sensors_eval's status. */
aef_status_t est_track_measure(const aef_sim_t *s, const double *sd, unsigned long *seed,
                               aef_real_t *y);

/* Run the scenario on model m (the section with freeplay, in the build's
 * type) with the caller's simulators, estimator and workspace: AEF_OK and
 * *out, or the first failing runtime status. */
aef_status_t est_track_run(const aef_model_t *m, aef_sim_t *truth, aef_sim_t *fsim,
                           aef_est_t *est, aef_est_ws_t *ws, est_track_t *out);

#endif /* AEFIN_TESTS_EST_TRACK_H */
