/*
 * The cases of the steps image (image_steps.c), shared with the host
 * program that settles them (settle.c): the bundled fin's two emitted model
 * tables, each flown in its limit cycle (the actuator's at two steps).
 *
 *   X(name, table, U m/s, rho kg/m^3, h s, settling time s)
 *
 * root:     the root spring with its freeplay (aefin tables --freeplay, the
 *           [run] half-gap of data/fin/fin.ini: aefin run's tables/root/)
 * actuator: the actuator's drive train with its transmission freeplay
 *           (aefin tables --actuator), at h = 1e-4 s (a 10 kHz loop)
 * actuator_2k: the same at h = 5e-4 s, a 2 kHz loop (its own settled
 *           start): does its worst step fit one tick of a 168 MHz M4F?
 *
 * settle.c starts each from 2 half-gaps in its joint and flies it for its
 * settling time on the host; the image starts from that state and measures
 * STEPS_MEASURED consecutive steps. The settling times are what
 * aef_lco_extract needs to call those steps a limit cycle (settle.c checks
 * it): the root table's amplitude still creeps by 1e-5 a cycle at 3 s.
 */
#ifndef AEFIN_TESTS_STEPS_CASES_H
#define AEFIN_TESTS_STEPS_CASES_H

#define STEPS_CASES(X)                                        \
    X(root, aef_table_fin_root, 274.874, 1.206, 1e-4, 4.0)    \
    X(actuator, aef_table_fin, 380.0, 1.206, 1e-4, 2.0)       \
    X(actuator_2k, aef_table_fin, 380.0, 1.206, 5e-4, 2.0)

/* measured steps per case (1 s at h = 1e-4 s: about 80 cycles of either
 * limit cycle, 5 s at 5e-4 s; settle.c prints their frequencies) */
#define STEPS_MEASURED 10000u
/* the trajectory compared with the host: the joint every this many steps */
#define STEPS_PRINT_EVERY 100u
/* the joint starts here (half-gaps) before settling */
#define STEPS_START_HALF_GAPS 2.0

#endif
