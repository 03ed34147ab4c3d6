/*
 * aefin offline: the binary modes file, the structural stage's output that
 * the aerodynamic and flutter stages read (the CSV files carry the same
 * numbers for people).
 *
 * Layout (native byte order, checked; doubles exact):
 *   char[8] "AEFMODES", u32 version (1), u32 byte-order mark 0x01020304,
 *   u32 nnode, u32 nm, u32 root_dof (DOF index of the root pitch, or
 *   0xFFFFFFFF for none), u32 reserved (0),
 *   f64 fm_inertia (kg m^2; 0 when the modes are not an FM basis),
 *   f64 xyz[nnode][3] (m), f64 freq[nm] (Hz, with the fictitious inertia
 *   for an FM basis), f64 Mg[nm][nm], f64 Kg[nm][nm] (Phi^T M Phi and
 *   Phi^T K Phi without fictitious mass or root spring), f64 phi_r[nm]
 *   (rad per unit modal coordinate), f64 shape[nm][6 nnode] (per node
 *   u_x, u_y, u_z in m and theta_x, theta_y, theta_z in rad, per unit
 *   modal coordinate), then u32 CRC-32 of everything before it.
 *
 * Memory: aef_modes_file_t owns its arrays after aef_modes_read;
 * aef_modes_file_free releases them.
 */
#ifndef AEFIN_MODES_FILE_H
#define AEFIN_MODES_FILE_H

#include <stddef.h>
#include <stdint.h>

#include "aefin/rt/status.h"

#define AEF_MODES_NO_ROOT 0xFFFFFFFFu

typedef struct aef_modes_file {
    unsigned nnode, nm, root_dof;
    double fm_inertia;
    double *xyz, *freq, *Mg, *Kg, *phi_r, *shape;
} aef_modes_file_t;

/* Write (atomically) the arrays of m, which the caller owns. AEF_ERR_IO,
 * AEF_ERR_NULL, AEF_ERR_RANGE (nm or nnode 0, or above 2^20),
 * AEF_ERR_NONFINITE (a number not finite: nothing written). */
aef_status_t aef_modes_write(const char *path, const aef_modes_file_t *m);

/*
 * Read and check a modes file: magic (AEF_ERR_MAGIC), version
 * (AEF_ERR_VERSION), byte order (AEF_ERR_BYTEORDER), size against the
 * dimensions (AEF_ERR_TRUNCATED), CRC (AEF_ERR_CRC), finiteness
 * (AEF_ERR_NONFINITE), then what the numbers mean (AEF_ERR_RANGE, with
 * "FIELD: reason" in why): reserved 0, fm_inertia >= 0, root_dof a DOF of
 * the nodes (or AEF_MODES_NO_ROOT), every frequency >= 0 (a rigid mode's
 * roundoff, f^2 within 1e-8 of the largest, aside) and generalized mass
 * > 0; AEF_ERR_IO, AEF_ERR_NOMEM. why: why_len bytes, or NULL.
 */
aef_status_t aef_modes_read(const char *path, aef_modes_file_t *m, char *why, size_t why_len);

void aef_modes_file_free(aef_modes_file_t *m);

#endif /* AEFIN_MODES_FILE_H */
