/*
 * aefin runtime: status codes.
 *
 * Every fallible function of aefin (runtime and offline tools) returns an
 * aef_status_t; results go through out-parameters. 0 is success, every
 * error is negative. The list below is the single source of the codes and
 * of their messages (aef_status_str()).
 *
 * Memory: none; aef_status_str() returns a pointer to a static string.
 */
#ifndef AEFIN_RT_STATUS_H
#define AEFIN_RT_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

/* X(name, value, message). Values are fixed once published: append only. */
#define AEF_STATUS_LIST(X)                                                   \
    X(AEF_OK,            0,  "success")                                      \
    X(AEF_ERR_NULL,     -1,  "null pointer argument")                        \
    X(AEF_ERR_NONFINITE, -2, "argument is NaN or infinite")                  \
    X(AEF_ERR_RANGE,    -3,  "argument out of its valid range")              \
    X(AEF_ERR_SINGULAR, -4,  "singular or unbounded result")                 \
    X(AEF_ERR_NOCONV,   -5,  "iteration did not converge")                   \
    X(AEF_ERR_DIM,      -6,  "dimension exceeds a compile-time maximum")     \
    X(AEF_DIVERGED,     -7,  "response exceeded the divergence bound")       \
    X(AEF_ERR_IO,       -8,  "input/output error")                           \
    X(AEF_ERR_NOMEM,    -9,  "out of memory")                                \
    X(AEF_ERR_PARSE,   -10,  "malformed input")                            \
    X(AEF_ERR_MAGIC,   -11,  "not the expected kind of aefin file or table " \
                             "(bad magic)")                                 \
    X(AEF_ERR_VERSION, -12,  "unsupported format version: regenerate it "   \
                             "with this aefin")                             \
    X(AEF_ERR_BYTEORDER, -13, "written with another byte order")            \
    X(AEF_ERR_TRUNCATED, -14, "length does not match its header (cut short?)") \
    X(AEF_ERR_LAYOUT,  -15,  "section offsets, sizes or padding inconsistent") \
    X(AEF_ERR_CRC,     -16,  "CRC-32 mismatch: the contents are corrupt")   \
    X(AEF_ERR_ALIGN,   -17,  "table not aligned to 8 bytes")                \
    X(AEF_ERR_ASYMMETRIC, -18, "matrix that must be symmetric is not")      \
    X(AEF_ERR_NOT_PD,  -19,  "matrix that must be positive definite is not") \
    X(AEF_ERR_CONFIG,  -20,  "library and application built with different " \
                             "compile-time maxima (aefin/rt/config.h)")      \
    X(AEF_ERR_PROVENANCE, -21, "table made by another tool version or from " \
                               "other inputs")                              \
    X(AEF_ERR_REAL,    -22,  "table made for the runtime of the other real " \
                             "type (float or double): aefin tables --real")

typedef enum aef_status {
#define AEF_STATUS_ENUM_(name, value, msg) name = (value),
    AEF_STATUS_LIST(AEF_STATUS_ENUM_)
#undef AEF_STATUS_ENUM_
} aef_status_t;

/*
 * aef_status_str: a short English message for a status.
 * Returns a static, NUL-terminated string, never NULL; unknown values give
 * "unknown status".
 */
const char *aef_status_str(aef_status_t status);

#ifdef __cplusplus
}
#endif

#endif /* AEFIN_RT_STATUS_H */
