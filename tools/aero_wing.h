/*
 * `aefin aero` on a beam-model wing (a general structure case with a
 * [wing] section, aefin/io/case_wing.h): the GAFs of its modes by strip
 * theory or a doublet lattice, and the GAF files both paths write.
 */
#ifndef AEFIN_TOOLS_AERO_WING_H
#define AEFIN_TOOLS_AERO_WING_H

#include <complex.h>

#include "aefin/io/case_wing.h"

/* STEM.bin and STEM.csv (aefin/io/gaf_file.h; stem "gaf", or "gaf_1", ...
 * for the Mach numbers of a list) into dir (created). */
aef_status_t aef_aero_write_gaf(const char *dir, const char *stem, unsigned nk,
                                const double *k, unsigned nm, double mach, double b_ref,
                                const double complex *Q);

/*
 * aef_aero_wing: the modes file's nodes on the wing's elastic axis (x =
 * x_axis, z = 0, y_root..y_tip; at least 2), their deflection u_z, slope
 * theta_x and twist theta_y per mode, to GAFs by the case's method;
 * writes gaf.bin and gaf.csv into dir. 0, or 1 with a message.
 */
int aef_aero_wing(const char *cmd, const aef_case_wing_t *w, const char *modes_path,
                  const char *dir);

#endif /* AEFIN_TOOLS_AERO_WING_H */
