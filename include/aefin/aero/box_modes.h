/*
 * aefin offline: mode shapes at the aerodynamic boxes, from displacements
 * at structural points, by the infinite-plate spline (aefin/aero/spline.h) per
 * panel (like NASTRAN's SPLINE1 on a CAERO1).
 *
 * For each panel, the structural points lying in it (within tol, m, of its
 * plane and of its trapezoid, in the panel's own coordinates x and the
 * spanwise distance along p1 -> p4) are splined to its boxes: the normal
 * displacement at each box's doublet point (hd) and control point (hc)
 * and its streamwise slope at the control point (dhc), per mode
 * (aefin/aero/gaf.h). Points closer than 1e-9 of the panel's size are one
 * point (their displacements averaged): a hinge line meshed on both
 * sides, say.
 */
#ifndef AEFIN_BOX_MODES_H
#define AEFIN_BOX_MODES_H

#include "aefin/aero/aero_mesh.h"

/*
 * aef_box_modes_ips: panels as given to aef_aero_mesh_build for mesh;
 * nnode points xyz (nnode x 3, m); w (nm x nnode, row-major) the
 * displacement along the panel normal; hd, hc, dhc (nm x nbox, caller's).
 * AEF_ERR_RANGE when a panel holds fewer than 3 points (or all on a line:
 * AEF_ERR_SINGULAR), AEF_ERR_NULL, AEF_ERR_NOMEM.
 */
aef_status_t aef_box_modes_ips(const aef_aero_panel_t *panels, unsigned npanel,
                               const aef_aero_mesh_t *mesh, unsigned nnode, const double *xyz,
                               unsigned nm, const double *w, double tol, double *hd, double *hc,
                               double *dhc);

/*
 * aef_point_modes_ips: the same spline at npt points pt (npt x 3, m), each
 * on a panel (within tol of its plane and trapezoid; the first panel that
 * holds it): out (nm x npt, caller's) the displacement along the panel
 * normal per mode (a sensor's mode shapes). AEF_ERR_RANGE for a point on
 * no panel, or a panel with fewer than 3 structural points;
 * AEF_ERR_SINGULAR, AEF_ERR_NULL, AEF_ERR_NOMEM as above.
 */
aef_status_t aef_point_modes_ips(const aef_aero_panel_t *panels, unsigned npanel,
                                 unsigned nnode, const double *xyz, unsigned nm,
                                 const double *w, double tol, unsigned npt, const double *pt,
                                 double *out);

#endif /* AEFIN_BOX_MODES_H */
