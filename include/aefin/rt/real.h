/*
 * aefin runtime: the one real type of the runtime, chosen at build time.
 *
 * By default aef_real_t is double. Built with -DAEF_REAL_FLOAT (the
 * Makefile's libaefin_rt_f32.a, and the float images for Cortex-M4F), the
 * whole runtime computes in float: describing functions, model tables (C
 * source and blob: `aefin tables --real float`), state space, integrator,
 * monitor. An application and the runtime it links must agree: the
 * configuration signature (config.h) carries the choice, and a table of
 * the other type is refused (AEF_ERR_VERSION at compile time for C source,
 * AEF_ERR_REAL at load time for a blob).
 *
 * AEF_MAC(s, a, b) is s + a b in the step's products: in float the fused
 * fmaf (one rounding; Cortex-M4F and M7 have it as one instruction, and
 * as a correctly rounded function it gives the same bits on every host),
 * in double the plain sum of a rounded product (what the double build has
 * always computed; M7's vmla.f64 rounds the same way).
 *
 * AEF_R(x) writes a literal in the real type (so float code carries no
 * silent double arithmetic: -Wdouble-promotion stays clean); the AEF_*
 * math names map to the libm function of the type. AEF_REAL_EPS is the
 * type's unit roundoff (2^-53 or 2^-24), from which the runtime's
 * tolerances are derived.
 */
#ifndef AEFIN_RT_REAL_H
#define AEFIN_RT_REAL_H

#ifdef AEF_REAL_FLOAT
typedef float aef_real_t;
#define AEF_R(x) ((float)(x))
#define AEF_REAL_EPS 5.9604644775390625e-08f /* 2^-24 */
#define AEF_REAL_MAX 3.40282347e+38f
#define AEF_REAL_ID 4u /* bytes of the type: blob flag and signature */
#define AEF_REAL_NAME "float"
#define AEF_MAC(s, a, b) fmaf((a), (b), (s))
#define AEF_SQRT sqrtf
#define AEF_FABS fabsf
#define AEF_CEIL ceilf
#define AEF_SIN sinf
#define AEF_COS cosf
#define AEF_ASIN asinf
#define AEF_ACOS acosf
#define AEF_ATAN2 atan2f
#define AEF_CBRT cbrtf
#define AEF_POW powf
#define AEF_FMAX fmaxf
#define AEF_FMIN fminf
#define AEF_FLOOR floorf
#define AEF_EXP expf
#define AEF_LOG logf
#else
typedef double aef_real_t;
#define AEF_R(x) (x)
#define AEF_REAL_EPS 1.1102230246251565e-16 /* 2^-53 */
#define AEF_REAL_MAX 1.7976931348623157e+308
#define AEF_REAL_ID 8u
#define AEF_REAL_NAME "double"
#define AEF_MAC(s, a, b) ((s) + (a) * (b))
#define AEF_SQRT sqrt
#define AEF_FABS fabs
#define AEF_CEIL ceil
#define AEF_SIN sin
#define AEF_COS cos
#define AEF_ASIN asin
#define AEF_ACOS acos
#define AEF_ATAN2 atan2
#define AEF_CBRT cbrt
#define AEF_POW pow
#define AEF_FMAX fmax
#define AEF_FMIN fmin
#define AEF_FLOOR floor
#define AEF_EXP exp
#define AEF_LOG log
#endif

#endif /* AEFIN_RT_REAL_H */
