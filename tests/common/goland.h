/* The Goland wing (Goland, J. Appl. Mech. 12, 1945; the properties as in
 * the issue and Patil, Hodges & Cesnik, J. Aircraft 38(1), 2001) as a
 * cantilever beam model with the FE stage's beam: semispan 6.096 m along
 * +y, chord 1.8288 m along +x (downstream), elastic axis at 33 % chord on
 * x = 0, centre of gravity at 43 % chord, 35.71 kg/m, I_alpha 8.64 kg m
 * about the elastic axis, EI 9.77e6 N m^2, GJ 0.987e6 N m^2. Only the
 * bending-torsion DOFs (u_z, theta_x, theta_y) are free.
 *
 * aef_test_goland: the lowest nm modes on ne elements into *md (mass
 * normalized), with per mode and node (nm x (ne + 1)) the deflection z,
 * its slope dz/dy and the twist (nose up) in z, dz, tw (caller's), and the
 * node stations in y (ne + 1). Fails the current test on an error. */
#ifndef AEF_GOLAND_H
#define AEF_GOLAND_H

#include "aefin/fem/fem.h"

#define AEF_GOLAND_SPAN 6.096
#define AEF_GOLAND_CHORD 1.8288
#define AEF_GOLAND_EA 0.33   /* fraction of chord */
#define AEF_GOLAND_CG 0.43

void aef_test_goland(unsigned ne, unsigned nm, aef_fem_modes_t *md, double *y, double *z,
                     double *dz, double *tw);

#endif /* AEF_GOLAND_H */
