/* aefin offline: the fin's aerodynamic panels (aefin/aero/fin_panels.h). */
#include "aefin/aero/fin_panels.h"

#include <string.h>

/* A streamwise trapezoid in z = 0 from the station y0 to y1. */
static void trapezoid(double le0, double y0, double c0, double le1, double y1, double c1,
                      unsigned nchord, unsigned nspan, aef_aero_panel_t *p)
{
    memset(p, 0, sizeof *p);
    p->p1[0] = le0;
    p->p1[1] = y0;
    p->c1 = c0;
    p->p4[0] = le1;
    p->p4[1] = y1;
    p->c4 = c1;
    p->nchord = nchord;
    p->nspan = nspan;
}

void aef_fin_panels(const aef_fin_params_t *f, unsigned nchord, unsigned nspan_lower,
                    unsigned nspan_upper, aef_aero_panel_t p[2])
{
    trapezoid(f->root_le_x, 0.0, f->root_chord, f->fold_le_x, f->y_fold, f->fold_chord, nchord,
              nspan_lower, &p[0]);
    trapezoid(f->fold_le_x, f->y_fold, f->fold_chord, f->tip_le_x, f->span, f->tip_chord,
              nchord, nspan_upper, &p[1]);
}
