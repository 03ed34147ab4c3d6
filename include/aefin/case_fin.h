/*
 * aefin offline: the fin case file (INI), read into the fin model's
 * parameters (aefin/fin_model.h).
 *
 * Sections and keys (values are numbers with an optional unit, see
 * aefin/units.h; without a unit, SI; '*' = required):
 *   [case]      name (text, default the file name)
 *   [planform]  root_le_x*, root_chord*, fold_le_x*, fold_chord*,
 *               tip_le_x*, tip_chord*, y_fold*, span*          (length)
 *   [lower]     thickness* (length), E* (pressure), nu*, rho* (density)
 *   [upper]     thickness*, E*, nu*, rho*
 *   [hinge]     stiffness* (rotational stiffness, about the fold line)
 *   [shaft]     x* (pitch axis), length*, radius* (length; a solid round
 *               shaft), E*, G* (pressure), rho* (density)
 *   [root]      k_theta* (rotational stiffness), fm_inertia (inertia,
 *               default 1 kg*m^2: the fictitious inertia of the FM basis)
 *   [mesh]      n_front, n_rear, n_lower, n_upper, n_shaft (counts >= 1;
 *               defaults 4, 6, 4, 8, 4)
 *   [modes]     count (modes of the direct model, default 6), fm_count
 *               (modes of the FM basis, default count + 2)
 * Unknown sections or keys, a key given twice, a malformed value, a value
 * out of range, or a missing required key are errors.
 *
 * Errors are reported in *err as "FILE:LINE: [section] key: reason" (or
 * "FILE: [section] key: missing (unit)").
 */
#ifndef AEFIN_CASE_FIN_H
#define AEFIN_CASE_FIN_H

#include <stddef.h>

#include "aefin/fin_model.h"

typedef struct aef_case_fin {
    char name[64];
    aef_fin_params_t fin;
    unsigned n_modes;
    unsigned n_fm_modes;
} aef_case_fin_t;

/* AEF_OK, AEF_ERR_IO (cannot read the file), AEF_ERR_PARSE (message in
 * err), AEF_ERR_NULL. */
aef_status_t aef_case_fin_load(const char *path, aef_case_fin_t *c, char *err,
                               size_t err_len);

#endif /* AEFIN_CASE_FIN_H */
