/* aefin offline: flutter of a model table's state space (aefin/flutter/model_flutter.h). */
#include "aefin/flutter/model_flutter.h"

#include <stdlib.h>

#include "aefin/rt/margin.h"

aef_status_t aef_model_flutter(const aef_model_t *m, double rho, double u_lo, double u_hi,
                               unsigned n_scan, double *U, double *omega)
{
    aef_margin_ws_t *ws;
    aef_status_t st;
    if (m == NULL || U == NULL || omega == NULL) {
        return AEF_ERR_NULL;
    }
    ws = malloc(sizeof *ws);
    if (ws == NULL) {
        return AEF_ERR_NOMEM;
    }
    st = aef_flutter_speed(m, rho, u_lo, u_hi, n_scan, 1e-10, ws, U, omega);
    free(ws);
    return st;
}
