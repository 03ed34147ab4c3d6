/*
 * aefin offline: the [rfa] section of a case file, for `aefin rfa`.
 * Every key is optional.
 *
 *   [rfa]  method (minstate or roger; default minstate: the form whose
 *          lag count does not grow with the modes), max_lags (the sweep of
 *          lag counts 1..max_lags both methods are fitted over for the
 *          error table; default AEF_MAX_LAGS of the runtime, 6), lags (the
 *          count of the fit kept; default 0: the smallest whose normalized
 *          maximum error, aefin/rfa/rfa.h, is within target and whose lag
 *          states fit the runtime), target (default 0.01), optimize (0 or 1: optimize the
 *          roots, default 1), exact_k (a reduced frequency > 0 to match
 *          exactly, minimum-state; default 0: none), a2 (free, zero, or
 *          apparent: held at the apparent mass of the table's top,
 *          aef_rfa_apparent_mass; default free),
 *          weight_k (0 or 1: weight each reduced frequency by its largest
 *          term, minimum-state; default 0)
 * Errors "FILE:LINE: [rfa] key: reason" in err.
 */
#ifndef AEFIN_CASE_RFA_H
#define AEFIN_CASE_RFA_H

#include <stddef.h>

#include "aefin/rfa/rfa.h"

typedef struct aef_case_rfa {
    aef_rfa_kind_t kind;
    unsigned max_lags, lags;
    double target, exact_k;
    int optimize, weight_k;
    int a2;                   /* 0 free, 1 zero, 2 the apparent mass */
} aef_case_rfa_t;

/* AEF_OK (defaults for what the file does not give), AEF_ERR_IO,
 * AEF_ERR_PARSE (message in err), AEF_ERR_NULL. */
aef_status_t aef_case_rfa_load(const char *path, aef_case_rfa_t *c, char *err, size_t err_len);

#endif /* AEFIN_CASE_RFA_H */
