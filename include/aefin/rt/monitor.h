/*
 * aefin runtime: the amplitude of an oscillating signal (a joint's
 * deflection, a measured link angle), as firmware watching for limit
 * cycles needs it: the extremes of the signal over fixed windows of time,
 * amplitude (max - min) / 2 and bias (max + min) / 2 of the last complete
 * window. O(1) per sample, no allocation, no libm.
 *
 * A window should hold at least one period of the slowest oscillation
 * watched (for a limit cycle at f Hz, window >= 1/f); a sampled sinusoid's
 * extremes fall short of the true ones by at most A (1 - cos(pi f h)) for
 * sample interval h.
 *
 * Memory: aef_monitor_t is the caller's (static storage is fine).
 */
#ifndef AEFIN_RT_MONITOR_H
#define AEFIN_RT_MONITOR_H

#include "aefin/rt/config.h"
#include "aefin/rt/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct aef_monitor {
    aef_real_t window;     /* s */
    aef_real_t t_end;      /* end of the window being filled, s */
    aef_real_t lo, hi;     /* its extremes so far */
    aef_real_t amp, bias;  /* of the last complete window */
    unsigned long windows; /* complete windows so far */
    int started;
} aef_monitor_t;

/* aef_monitor_init: window length in s (> 0, finite: else AEF_ERR_RANGE);
 * AEF_ERR_NULL; AEF_ERR_CONFIG (m's type from a build with other
 * compile-time maxima: nothing written). A macro over aef_monitor_init_cfg
 * (aefin/rt/config.h, "Init functions"). */
#define aef_monitor_init(m, window) \
    aef_monitor_init_cfg(AEF_CONFIG_ARGS(aef_monitor_t), (m), (window))
aef_status_t aef_monitor_init_cfg(unsigned long signature, size_t size,
                                  aef_monitor_t *m, aef_real_t window);

/*
 * aef_monitor_update: one sample x at time t (s; non-decreasing). The
 * first sample starts the first window; a sample at or past a window's end
 * closes it (its extremes become the amplitude and bias) and opens the
 * next with this sample. A gap longer than a window closes the one being
 * filled and starts afresh. AEF_ERR_NONFINITE (nothing changed),
 * AEF_ERR_RANGE for t before the start of the window being filled,
 * AEF_ERR_NULL.
 */
aef_status_t aef_monitor_update(aef_monitor_t *m, aef_real_t t, aef_real_t x);

/*
 * aef_monitor_amplitude: amplitude and bias of the last complete window
 * (either pointer may be NULL). AEF_ERR_RANGE before a window has
 * completed (outputs untouched), AEF_ERR_NULL for m.
 */
aef_status_t aef_monitor_amplitude(const aef_monitor_t *m, aef_real_t *amp, aef_real_t *bias);

#ifdef __cplusplus
}
#endif

#endif /* AEFIN_RT_MONITOR_H */
