/*
 * aefin offline: a general structure case file (INI), for a user's own
 * wing or plate or beam, built into an FE model (aefin/fem/fem.h).
 *
 * Sections (NAME: any label; values are numbers with an optional unit, see
 * aefin/io/units.h; a vector is numbers separated by blanks, with one unit at
 * its end; '*' = required):
 *   [case]            name
 *   [material.NAME]   E*, nu*, rho* (isotropic), or E1*, E2*, nu12*, G12*,
 *                     G13*, G23*, rho* (orthotropic, axis 1 along each
 *                     element's first edge)
 *   [plate.NAME]      corners* (4 points, 12 numbers, in order around the
 *                     region), divisions* (n1 along corner 1-2, n2 along
 *                     2-3), thickness*, material*
 *   [beam.NAME]       from*, to* (points), elements* (count), E*, G*, rho*,
 *                     A*, Iy*, Iz*, J* (section), up (vector fixing the
 *                     section's y axis; default 0 0 1, or 0 1 0 for a beam
 *                     along z); optionally mass (per length, kg/m; default
 *                     rho A), inertia (polar, per length about the beam
 *                     axis, kg*m; default rho (Iy + Iz)) and cg (the centre
 *                     of mass from the axis, a global vector in m, its
 *                     part normal to the beam used): a wing's bending-
 *                     torsion beam on its elastic axis
 *   [spring.NAME]     at* (point), dof* (1..6: u_x, u_y, u_z, theta_x,
 *                     theta_y, theta_z), k* (N/m or N*m/rad), to ground
 *   [mass.NAME]       at*, m*, Ixx, Iyy, Izz
 *   [fix.NAME]        at (point) or from and to (a segment: every node on
 *                     it), dofs* (digits of the held DOFs, e.g. 123456)
 *   [modes]           count (default 6)
 * [wing] (aefin/io/case_wing.h), [flutter] and [lco] (aefin/io/case_flutter.h)
 * belong to the later stages.
 * Nodes at the same place (to 1e-6 of the model's size) are one node: this
 * is how regions and beams connect. A point must fall on a node.
 * Errors: "FILE:LINE: [section] key: reason".
 */
#ifndef AEFIN_CASE_STRUCT_H
#define AEFIN_CASE_STRUCT_H

#include <stddef.h>

#include "aefin/fem/fem.h"

typedef struct aef_case_struct {
    char name[64];
    unsigned n_modes;
} aef_case_struct_t;

/* Read path and build *fem (the caller's to aef_fem_free on success).
 * max_bytes: the memory the model may take (its dense K and M and an
 * eigensolver's copies, 32 (6 nodes)^2 bytes, estimated before anything
 * is allocated); 0: no limit. A region whose nodes (before merging) take
 * the count past it is refused at its key (AEF_ERR_PARSE, "[plate.p]
 * divisions: N nodes so far ..."); merging only lowers the count.
 * AEF_ERR_IO, AEF_ERR_PARSE (message in err), AEF_ERR_NOMEM. */
aef_status_t aef_case_struct_load(const char *path, aef_case_struct_t *c,
                                  aef_fem_t *fem, double max_bytes, char *err,
                                  size_t err_len);

#endif /* AEFIN_CASE_STRUCT_H */
