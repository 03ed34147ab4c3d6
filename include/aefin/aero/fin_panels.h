/*
 * aefin offline: the aerodynamic panels of the fin (aefin/fem/fin_model.h):
 * the lower fin (root to fold line) and the folding fin (fold line to
 * tip), in the plane z = 0, nchord boxes along the chord and nspan_lower,
 * nspan_upper across each span (the reference paper's 10 x 8 mesh is
 * nchord 10 with 3 + 5).
 */
#ifndef AEFIN_FIN_PANELS_H
#define AEFIN_FIN_PANELS_H

#include "aefin/aero/aero_mesh.h"
#include "aefin/fem/fin_model.h"

void aef_fin_panels(const aef_fin_params_t *fin, unsigned nchord, unsigned nspan_lower,
                    unsigned nspan_upper, aef_aero_panel_t panels[2]);

#endif /* AEFIN_FIN_PANELS_H */
