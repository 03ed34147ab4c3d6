/*
 * aefin runtime: the limit-cycle and flutter-margin watch, updated every
 * step from a freeplay joint's deflection (the state estimator's,
 * aefin/rt/estimator.h, or a simulator's) and the measured samples.
 *
 * Cycles. The joint's deflection from its gap centre in half-gaps, s =
 * eps / delta, is cut into cycles at its upward crossings of zero (its
 * time interpolated between the two samples). A crossing counts once s
 * has been below -max(band, band_ratio A) since the last one (A the last
 * cycle's amplitude: ripple of higher modes riding on the cycle does not
 * cut it), and no sooner than 1 / f_max s after it (the highest cycle
 * frequency watched: the parameter, or when it is 0 twice the flutter
 * frequency given to aef_watch_set_condition, where the limit cycles of
 * freeplay lie below; none while neither is known). Each complete cycle
 * gives the joint amplitude max |s| over it and the period; each accelerometer
 * output (sensor kind AEF_SENSOR_ACCEL) its amplitude (max - min) / 2 over
 * the same cycle, in g (9.80665 m/s^2).
 *
 * Motion class, judged at each cycle's end from the last n_cycles cycles
 * (growth per cycle: the least-squares slope of ln a_k over them, which
 * random forcing's cycle-to-cycle scatter disturbs less than the end
 * points' ratio):
 *   QUIET     the last amplitude under `quiet` half-gaps (inside the gap:
 *             no contact), or no crossing for t_quiet s;
 *   DECAYING  growth < -lco_tol;
 *   LCO       |growth| <= lco_tol: a limit cycle of that amplitude and
 *             frequency (the judged cycles' mean);
 *   GROWING   growth > lco_tol, and something predicted to stop it;
 *   DIVERGING growth > lco_tol and nothing predicted to stop it: the
 *             speed above the flutter speed, and no stable point of the
 *             table's describing-function branch (below) above the present
 *             amplitude at the present speed. Below the flutter speed a
 *             freeplay joint's motion cannot diverge: at large amplitude
 *             the joint is in contact nearly always, and the system with
 *             the joint in contact is stable there; so it is GROWING
 *             (toward a stable cycle, or forced), as it is while no
 *             flutter speed is known.
 * Until n_cycles cycles have been seen since init (or since the motion
 * was last quiet), the class stays what it was: a class from fewer cycles
 * is no class.
 *
 * Prediction. The table's LCO branch (aefin/rt/model.h: lco_amp,
 * lco_speed = U / U_f, lco_freq = f / f_f, n_lco points in amplitude order,
 * from aefin lco) is read at sigma = U / U_f, U_f and f_f the linear
 * flutter speed and frequency at the present condition (given by the
 * caller: aefin/rt/margin.h's search, a background task). Each segment of
 * the branch that spans sigma gives an amplitude by linear interpolation;
 * it is stable when U rises with the amplitude along it (the
 * describing-function criterion aefin lco uses). The predicted amplitude
 * is the stable one nearest the measured amplitude (the smallest while
 * none is measured), with its frequency; ratio = measured / predicted.
 * The branch's ratio U / U_f was computed at the table's condition: read
 * at another density it is an approximation, as close as the branch's
 * shape is density-independent.
 *
 * Margin: U_f - U (m/s), NaN until a flutter speed is given.
 *
 * Alarms (bits of alarms), each with a threshold and a hysteresis from
 * the parameters (a limit of 0 disables it): AEF_ALARM_LCO when the
 * motion is judged LCO, GROWING or DIVERGING, cleared when it is QUIET or
 * after n_cycles judgements in a row of DECAYING; AEF_ALARM_DIVERGING
 * when DIVERGING, cleared when QUIET or after n_cycles judgements in a
 * row of another class;
 * AEF_ALARM_AMPLITUDE when the joint amplitude of a cycle exceeds
 * amp_limit (cleared under amp_limit - amp_hyst, or when QUIET);
 * AEF_ALARM_ACCEL when an accelerometer's amplitude exceeds acc_limit
 * (cleared under acc_limit - acc_hyst); AEF_ALARM_MARGIN when the margin
 * falls under margin_limit (cleared over margin_limit + margin_hyst);
 * AEF_ALARM_PREDICTED when the motion is heading past amp_limit: the
 * branch's stable cycle at the present speed (the prediction) is larger,
 * or the speed is above U_f with no stable branch point above the present
 * amplitude (cleared when the prediction falls under amp_limit -
 * amp_hyst, or there is none below U_f): the warning that comes before
 * the amplitude, since below U_f the cycle grows with the speed without
 * being divergent; AEF_ALARM_FAULT while a measured output is judged
 * failed (faults): not finite for stuck_samples samples in a row, or the
 * same value for as many (a stuck sensor). A faulted output's samples are not used for its
 * amplitude.
 *
 * Work per update: O(n_y); per cycle end O(n_cycles + n_lco), of libm
 * only the logarithm (make test-embedded, the bundled fin's tables: a
 * median of 300 to 350 instructions on Cortex-M7 in double and 550 to 600
 * on M4F in float, about 2000 at a cycle's end). No allocation, no stdio.
 * Memory: aef_watch_t is the caller's (static storage is fine); it keeps a
 * pointer to the model, which must outlive it.
 */
#ifndef AEFIN_RT_LCO_WATCH_H
#define AEFIN_RT_LCO_WATCH_H

#include "aefin/rt/config.h"
#include "aefin/rt/model.h"
#include "aefin/rt/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* cycles kept for the judgement */
#define AEF_WATCH_CYCLES 16

typedef enum aef_watch_class {
    AEF_WATCH_QUIET = 0,
    AEF_WATCH_DECAYING = 1,
    AEF_WATCH_LCO = 2,
    AEF_WATCH_GROWING = 3,
    AEF_WATCH_DIVERGING = 4
} aef_watch_class_t;

/* alarm bits */
#define AEF_ALARM_LCO 1u
#define AEF_ALARM_DIVERGING 2u
#define AEF_ALARM_AMPLITUDE 4u
#define AEF_ALARM_ACCEL 8u
#define AEF_ALARM_MARGIN 16u
#define AEF_ALARM_FAULT 32u
#define AEF_ALARM_PREDICTED 64u

typedef struct aef_watch_params {
    aef_real_t quiet;        /* half-gaps, >= 0: below it the motion is quiet (1) */
    aef_real_t band;         /* half-gaps, > 0: the crossings' hysteresis (0.1) */
    aef_real_t lco_tol;      /* > 0: |growth| per cycle of a steady cycle (0.03) */
    unsigned n_cycles;       /* 3..AEF_WATCH_CYCLES: cycles judged (6) */
    aef_real_t t_quiet;      /* s, > 0: no crossing this long is quiet (1) */
    unsigned stuck_samples;  /* >= 2: samples of a failed output (200) */
    aef_real_t amp_limit, amp_hyst;       /* half-gaps (0, 0: off) */
    aef_real_t acc_limit, acc_hyst;       /* g (0, 0: off) */
    aef_real_t margin_limit, margin_hyst; /* m/s (0, 0: off) */
    aef_real_t band_ratio;   /* [0, 1): the crossings' hysteresis per amplitude (0.25) */
    aef_real_t f_max;        /* Hz, >= 0: the highest cycle frequency (0: 2 f_f) */
} aef_watch_params_t;

typedef struct aef_watch {
    aef_watch_params_t p;
    const aef_model_t *model;
    unsigned joint;                  /* the joint watched */
    aef_real_t delta;                /* its half-gap (m or rad) */
    unsigned ny;                     /* the table's outputs */
    /* the cycle being measured */
    int started, below, crossed;
    aef_real_t t_prev, s_prev, t_cross, peak;
    aef_real_t lo[AEF_MAX_SENSORS], hi[AEF_MAX_SENSORS];
    /* complete cycles, newest at [(head + AEF_WATCH_CYCLES - 1) % AEF_WATCH_CYCLES] */
    aef_real_t amp[AEF_WATCH_CYCLES], period[AEF_WATCH_CYCLES];
    unsigned head, ncyc;
    unsigned calm, steady;           /* judgements in a row without LCO, without DIVERGING */
    unsigned long cycles;            /* complete cycles since init */
    /* sensor faults */
    aef_real_t last_y[AEF_MAX_SENSORS];
    unsigned same[AEF_MAX_SENSORS], bad[AEF_MAX_SENSORS];
    /* results */
    aef_watch_class_t motion;
    aef_real_t amplitude;            /* the last cycle's joint amplitude, half-gaps */
    aef_real_t frequency;            /* Hz, over the judged cycles (0: none yet) */
    aef_real_t growth;               /* per cycle, over the judged cycles */
    aef_real_t acc_g[AEF_MAX_SENSORS]; /* the last cycle's amplitudes, g (0: not an accelerometer) */
    aef_real_t U, uf, ff;            /* the condition given (m/s, m/s, Hz; uf NaN: none) */
    aef_real_t margin;               /* uf - U, m/s (NaN: none) */
    aef_real_t predicted, pred_freq; /* the branch's stable amplitude (half-gaps) and Hz; NaN: none */
    aef_real_t ratio;                /* amplitude / predicted (NaN: none) */
    unsigned alarms, faults;         /* AEF_ALARM_* bits; failed outputs, bit i for output i */
} aef_watch_t;

/* aef_watch_params_default: the defaults above (alarms off). */
void aef_watch_params_default(aef_watch_params_t *p);

/*
 * aef_watch_init: a watch of joint `joint` of model m (sealed, joint <
 * m->nj, its half-gap > 0) with parameters p (copied; NULL: the
 * defaults). AEF_ERR_NULL, AEF_ERR_RANGE (a joint out of range or without
 * a gap, a parameter out of its range), AEF_ERR_NONFINITE, AEF_ERR_CONFIG
 * (w's type from a build with other compile-time maxima). A macro over
 * aef_watch_init_cfg (aefin/rt/config.h, "Init functions").
 */
#define aef_watch_init(w, m, joint, p) \
    aef_watch_init_cfg(AEF_CONFIG_ARGS(aef_watch_t), (w), (m), (joint), (p))
aef_status_t aef_watch_init_cfg(unsigned long signature, size_t size, aef_watch_t *w,
                                const aef_model_t *m, unsigned joint,
                                const aef_watch_params_t *p);

/*
 * aef_watch_set_condition: the present speed U (m/s, > 0) and the linear
 * flutter speed uf (m/s, > 0; NaN: unknown) and frequency ff (Hz, > 0
 * when uf is given) at the present density and Mach: the margin, the
 * prediction and the margin alarm follow. Call it when any of them
 * changes. AEF_ERR_NULL, AEF_ERR_RANGE.
 */
aef_status_t aef_watch_set_condition(aef_watch_t *w, aef_real_t U, aef_real_t uf,
                                     aef_real_t ff);

/*
 * aef_watch_update: one step's values at time t (s, increasing): the
 * joint's deflection eps (m or rad, from its gap centre: aef_est_joint,
 * aef_sim_joint) and the table's outputs y (n_y entries, the measured
 * samples; NULL: none; NaN for a missing one). AEF_ERR_NULL,
 * AEF_ERR_NONFINITE (t or eps; nothing changed), AEF_ERR_RANGE (t not
 * after the last).
 */
aef_status_t aef_watch_update(aef_watch_t *w, aef_real_t t, aef_real_t eps,
                              const aef_real_t *y);

/* The name of a motion class ("quiet", "decaying", "lco", "growing",
 * "diverging"; "?" for another value). */
const char *aef_watch_class_name(aef_watch_class_t m);

#ifdef __cplusplus
}
#endif

#endif /* AEFIN_RT_LCO_WATCH_H */
