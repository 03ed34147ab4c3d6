/* aefin offline: the fin's aerodynamic panels (aefin/fin_panels.h). */
#include "aefin/fin_panels.h"

#include <string.h>

void aef_fin_panels(const aef_fin_params_t *f, unsigned nchord, unsigned nspan_lower,
                    unsigned nspan_upper, aef_aero_panel_t p[2])
{
    memset(p, 0, 2 * sizeof *p);
    p[0].p1[0] = f->root_le_x;
    p[0].c1 = f->root_chord;
    p[0].p4[0] = f->fold_le_x;
    p[0].p4[1] = f->y_fold;
    p[0].c4 = f->fold_chord;
    p[0].nchord = nchord;
    p[0].nspan = nspan_lower;
    p[1].p1[0] = f->fold_le_x;
    p[1].p1[1] = f->y_fold;
    p[1].c1 = f->fold_chord;
    p[1].p4[0] = f->tip_le_x;
    p[1].p4[1] = f->span;
    p[1].c4 = f->tip_chord;
    p[1].nchord = nchord;
    p[1].nspan = nspan_upper;
}
