/*
 * aefin runtime: compile-time maxima.
 *
 * Every runtime object is sized by these constants, so it can be allocated
 * statically by the caller (`static aef_sim_t sim;`). Override any of them
 * on the compiler command line (e.g. -DAEF_MAX_MODES=20); the runtime and
 * everything that includes its headers must be built with the same values:
 * the init functions refuse an object of a build with other values
 * (AEF_ERR_CONFIG, "Configuration signature" below). Init functions check
 * the actual dimensions of a model against them and return AEF_ERR_DIM when
 * a model does not fit.
 */
#ifndef AEFIN_RT_CONFIG_H
#define AEFIN_RT_CONFIG_H

#include <stddef.h>

#include "aefin/rt/real.h"
#include "aefin/rt/status.h"

/* Structural (fin) modes in the modal block, nm. */
#ifndef AEF_MAX_MODES
#define AEF_MAX_MODES 12
#endif

/* Extra mechanical DOFs (actuator drive train), na. */
#ifndef AEF_MAX_EXTRA_DOFS
#define AEF_MAX_EXTRA_DOFS 4
#endif

/* Aerodynamic lag states of the minimum-state or Roger fit, nl. */
#ifndef AEF_MAX_LAGS
#define AEF_MAX_LAGS 6
#endif

/* Piecewise-linear joints (freeplay springs), nj. The integrator keeps one
 * discrete transition matrix per gap/contact combination, 2^nj of them:
 * memory grows as 2^AEF_MAX_JOINTS * AEF_MAX_STATES^2 * 8 bytes. */
#ifndef AEF_MAX_JOINTS
#define AEF_MAX_JOINTS 2
#endif

/* Inputs (generalized forces per unit input: actuator command torque,
 * external root moment, ...), nu. */
#ifndef AEF_MAX_INPUTS
#define AEF_MAX_INPUTS 2
#endif

/* Joint switches (gap <-> contact) located inside one integrator step; a
 * step needing more finishes in the last configuration and is counted. */
#ifndef AEF_MAX_SWITCHES_PER_STEP
#define AEF_MAX_SWITCHES_PER_STEP 4
#endif

/* Sub-intervals of the integrator's step grid (aefin/rt/sim.h): the
 * transitions over i h / N, i = 1..N, are kept for every configuration, so
 * that a switch step costs a few matrix-vector products. Memory grows as
 * AEF_MAX_CONFIGS * AEF_SIM_MAX_GRID * nx_pad * (nx + nv) * 8 bytes. The
 * step h must satisfy ||A|| h <= 2.35 AEF_SIM_MAX_GRID (||A||: the balanced
 * norm, near the fastest eigenvalue's magnitude). */
#ifndef AEF_SIM_MAX_GRID
#define AEF_SIM_MAX_GRID 16
#endif

/* Taylor terms of a joint's motion over one grid sub-interval (the switch
 * location and correction); 24 terms cover ||A|| h / N up to 2.35. */
#ifndef AEF_SIM_MAX_TERMS
#define AEF_SIM_MAX_TERMS 24
#endif

/* Banks of the integrator's per-condition data: 2 lets a new condition be
 * prepared in slices while the loop runs on the old (aef_sim_prepare); 1
 * halves the RAM and makes every condition change blocking. */
#ifndef AEF_SIM_BANKS
#define AEF_SIM_BANKS 2
#endif

/* Points of one LCO monitoring branch table. */
#ifndef AEF_MAX_LCO_POINTS
#define AEF_MAX_LCO_POINTS 64
#endif

/* Sensor outputs of a model table (aefin/rt/model.h, "Sensors"). */
#ifndef AEF_MAX_SENSORS
#define AEF_MAX_SENSORS 8
#endif

/* The online damping estimator (aefin/rt/damping.h): the order of its
 * autoregressive fit and the lags of its correlation. */
#ifndef AEF_MAX_AR_ORDER
#define AEF_MAX_AR_ORDER 10
#endif
#ifndef AEF_MAX_CORR_LAGS
#define AEF_MAX_CORR_LAGS 128
#endif

/* Tables of a schedule over Mach number (aefin/rt/schedule.h). */
#ifndef AEF_MAX_MACH
#define AEF_MAX_MACH 8
#endif

/* Generalized coordinates n = nm + na. */
#define AEF_MAX_DOFS (AEF_MAX_MODES + AEF_MAX_EXTRA_DOFS)

/* First-order states: displacements, velocities, lag states. */
#define AEF_MAX_STATES (2 * AEF_MAX_DOFS + AEF_MAX_LAGS)

/* Gap/contact combinations of the joints. */
#define AEF_MAX_CONFIGS (1 << AEF_MAX_JOINTS)

#if AEF_MAX_MODES < 1 || AEF_MAX_EXTRA_DOFS < 0 || AEF_MAX_LAGS < 0 || \
    AEF_MAX_JOINTS < 0 || AEF_MAX_JOINTS > 8 || AEF_MAX_INPUTS < 0 ||     \
    AEF_MAX_LCO_POINTS < 2 || AEF_MAX_SWITCHES_PER_STEP < 1 ||            \
    AEF_SIM_MAX_GRID < 1 || AEF_SIM_MAX_TERMS < 8 || AEF_SIM_BANKS < 1 ||  \
    AEF_SIM_BANKS > 2 || AEF_MAX_MACH < 1
#error "aefin: invalid compile-time maxima in aefin/rt/config.h"
#endif

/*
 * Configuration signature: one number from every value above that shapes
 * a runtime object, so that a library and an application built with
 * different values are told apart at init, instead of the library writing
 * past an object the application sized with smaller maxima.
 *
 * AEF_CONFIG_SIGNATURE is 32-bit FNV-1a over whole values: h starts at
 * 2166136261 and, for each value v in the order of the arguments of
 * AEF_CONFIG_SIGNATURE_OF, becomes ((h ^ v) * 16777619) mod 2^32. Each step
 * is one-to-one in h for a given v and in v (< 2^32) for a given h, so two
 * configurations that differ in one value never share a signature; two
 * that differ in several share one with odds of about 2^-32, and the size
 * check below still catches most of those. An unsigned long in [0, 2^32),
 * the same on every target whatever the width of unsigned long.
 */
#define AEF_CONFIG_MIX_(h, v) \
    ((((h) ^ (unsigned long)(v)) * 16777619ul) & 0xFFFFFFFFul)
#define AEF_CONFIG_SIGNATURE_OF(modes, extra, lags, joints, inputs, switches, \
                                lco, grid, terms, banks, real, mach, sensors, \
                                ar, corr)                                     \
    AEF_CONFIG_MIX_(AEF_CONFIG_MIX_(AEF_CONFIG_MIX_(AEF_CONFIG_MIX_(           \
    AEF_CONFIG_MIX_(AEF_CONFIG_MIX_(AEF_CONFIG_MIX_(AEF_CONFIG_MIX_(           \
    AEF_CONFIG_MIX_(AEF_CONFIG_MIX_(AEF_CONFIG_MIX_(AEF_CONFIG_MIX_(           \
    AEF_CONFIG_MIX_(AEF_CONFIG_MIX_(AEF_CONFIG_MIX_(                          \
    2166136261ul, modes), extra), lags), joints), inputs), switches), lco),   \
    grid), terms), banks), real), mach), sensors), ar), corr)
#define AEF_CONFIG_SIGNATURE                                                  \
    AEF_CONFIG_SIGNATURE_OF(AEF_MAX_MODES, AEF_MAX_EXTRA_DOFS, AEF_MAX_LAGS,   \
                            AEF_MAX_JOINTS, AEF_MAX_INPUTS,                   \
                            AEF_MAX_SWITCHES_PER_STEP, AEF_MAX_LCO_POINTS,    \
                            AEF_SIM_MAX_GRID, AEF_SIM_MAX_TERMS,              \
                            AEF_SIM_BANKS, AEF_REAL_ID, AEF_MAX_MACH,         \
                            AEF_MAX_SENSORS, AEF_MAX_AR_ORDER,                \
                            AEF_MAX_CORR_LAGS)

/*
 * Init functions. Every runtime function that initializes an object of the
 * caller's (aef_ssm_build, aef_sim_init, aef_sim_init_schedule,
 * aef_monitor_init, aef_damping_init, aef_model_from_blob, aef_schedule_init,
 * aef_schedule_from_blob) is a macro of that name over the real function,
 * named with the suffix _cfg, which takes two more leading arguments,
 * AEF_CONFIG_ARGS(type): the signature and sizeof(type) as the caller's
 * build sees them, e.g.
 *
 *   #define aef_ssm_build(ssm, model, U, rho) \
 *       aef_ssm_build_cfg(AEF_CONFIG_ARGS(aef_ssm_t), (ssm), (model), (U), (rho))
 *
 * The real function calls aef_config_check first and on a mismatch returns
 * AEF_ERR_CONFIG, having read and written nothing else. Call the macros;
 * the _cfg functions are declared only for them.
 */
#define AEF_CONFIG_ARGS(type) AEF_CONFIG_SIGNATURE, sizeof(type)

#ifdef __cplusplus
extern "C" {
#endif

/*
 * aef_config_check: AEF_OK when caller_signature is the library's
 * AEF_CONFIG_SIGNATURE and caller_size (bytes, the object's type in the
 * caller's build) equals library_size (the same type in the library's
 * build), else AEF_ERR_CONFIG. No side effects, no memory.
 */
aef_status_t aef_config_check(unsigned long caller_signature,
                              size_t caller_size, size_t library_size);

#ifdef __cplusplus
}
#endif

#endif /* AEFIN_RT_CONFIG_H */
