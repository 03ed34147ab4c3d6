/*
 * aefin offline: the finite-element model of a folding control fin on a
 * pitch shaft (the reference paper's configuration, Fig. 1).
 *
 * Coordinates: x chordwise (downstream), y spanwise (root at y = 0, tip at
 * y = span), z normal to the fin. The lower fin runs from the root to the
 * fold line y = y_fold, the upper (folding) fin from there to the tip; each
 * is a trapezoid with straight leading and trailing edges, meshed with flat
 * shells (aefin/fem/fem_element.h). The two are joined along the fold line by a
 * hinge about the x axis: translations and the other rotations tied, the
 * rotation about x through a spring k_hinge. A pitch shaft (beam) runs
 * along x = x_pitch from y = -shaft_length through the lower fin up to the
 * fold line (a spar; the lower fin is meshed so that a grid line follows
 * it); a bearing at y = 0 holds its translations; at its lower end the
 * actuator is the rotational spring k_theta about y (pitch) to ground, the
 * other DOFs of that node held. Optionally a fictitious inertia fm_inertia
 * sits on the root pitch DOF (the fictitious-mass basis), and a ballast: a
 * point mass at (ballast_x, ballast_y) in the fin's plane, rigidly offset
 * from the plate node nearest to it (aef_fem_add_mass_offset), so that its
 * place does not depend on the mesh.
 *
 * Units: m, kg, N; stiffnesses N m/rad. Memory: the aef_fem_t built is the
 * caller's to aef_fem_free.
 */
#ifndef AEFIN_FIN_MODEL_H
#define AEFIN_FIN_MODEL_H

#include "aefin/fem/fem.h"

typedef struct aef_fin_params {
    double root_le_x, root_chord; /* at y = 0, m */
    double fold_le_x, fold_chord; /* at y = y_fold, m */
    double tip_le_x, tip_chord;   /* at y = span, m */
    double y_fold, span;          /* m, 0 < y_fold < span */
    double t_lower, t_upper;      /* plate thicknesses, m */
    aef_fem_material_t lower, upper;
    unsigned n_front, n_rear;     /* chordwise elements ahead of / behind the
                                     pitch axis */
    unsigned n_lower, n_upper;    /* spanwise elements of each fin */
    double k_hinge;               /* fold hinge, N m/rad, > 0 */
    double x_pitch;               /* pitch axis, inside both chords at y <= y_fold */
    double shaft_length;          /* below the root, m, > 0 */
    unsigned n_shaft;             /* shaft elements below the root */
    aef_fem_beam_section_t shaft;
    double k_theta;               /* root (actuator) spring, N m/rad, >= 0 */
    double fm_inertia;            /* fictitious inertia on the root pitch, kg m^2 */
    double ballast_mass;          /* a point mass on the fin, kg, >= 0 (0: none) */
    double ballast_x, ballast_y;  /* where, m: on the planform, 0 <= y <= span */
} aef_fin_params_t;

/* What the builder made, for the later stages. */
typedef struct aef_fin_info {
    unsigned root_pitch_dof;   /* theta_y of the shaft's lower end */
    unsigned n_plate_nodes;    /* nodes 0..n-1 are the fin surface nodes */
    unsigned n_quads;
} aef_fin_info_t;

/* The number of nodes aef_fin_build makes (the plates' and the shaft's),
 * for a memory budget before it is built; p's counts are not checked. */
double aef_fin_nodes(const aef_fin_params_t *p);

/* 1 if the point (x, y) (m) lies on p's planform, its edges included;
 * else 0. */
int aef_fin_on_planform(const aef_fin_params_t *p, double x, double y);

/* Defaults: the bundled fin of data/fin/ (see its README). */
void aef_fin_params_default(aef_fin_params_t *p);

/*
 * aef_fin_build: the model (nodes, elements, hinge, shaft, springs). Errors:
 * AEF_ERR_RANGE for an invalid geometry (non-positive sizes, pitch axis
 * outside the lower fin, y_fold outside (0, span), a negative ballast or
 * one off the planform), or an element's status.
 */
aef_status_t aef_fin_build(const aef_fin_params_t *p, aef_fem_t *fem,
                           aef_fin_info_t *info);

#endif /* AEFIN_FIN_MODEL_H */
