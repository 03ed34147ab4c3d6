/*
 * aefin offline: the [sensors] section of a fin case file, what the fin
 * carries (aefin/rt/model.h, "Sensors"; `aefin tables` puts them in the
 * model table). Every key is optional; without the section, no sensor.
 *   accel.NAME   an accelerometer on the fin: "x, y" (lengths, the point in
 *                the fin's plane, aefin/fem/fin_model.h's coordinates) and
 *                optionally a third item, up (default) or down: it
 *                measures the acceleration along +z or -z, the fin's
 *                normal. NAME: 1 to 23 letters, digits or '_'; at most
 *                AEF_CASE_MAX_ACCEL of them, in the file's order.
 *   encoder      yes or no (default): the root pitch angle (rad)
 *   motor        yes or no: the drive train's motor angle (rad), in the
 *                tables held by the actuator (`tables --actuator`); the
 *                root-spring table leaves it out
 *   joint        yes or no: the freeplay joint's deflection (rad), an
 *                output to estimate, not a measurement
 * The table's outputs come in this order: the accelerometers, then the
 * encoder, the motor and the joint. Errors as in aefin/io/case_fin.h:
 * "FILE:LINE: [sensors] key: reason".
 */
#ifndef AEFIN_CASE_SENSORS_H
#define AEFIN_CASE_SENSORS_H

#include <stddef.h>

#include "aefin/rt/status.h"

#define AEF_CASE_MAX_ACCEL 6
#define AEF_CASE_SENSOR_NAME 24

typedef struct aef_case_sensors {
    unsigned n_accel;
    char accel_name[AEF_CASE_MAX_ACCEL][AEF_CASE_SENSOR_NAME];
    double accel_xy[AEF_CASE_MAX_ACCEL][2]; /* m */
    double accel_sign[AEF_CASE_MAX_ACCEL];  /* +1: along +z, -1: along -z */
    int encoder, motor, joint;              /* 1 when listed */
} aef_case_sensors_t;

/* AEF_OK (also without a [sensors] section: none), AEF_ERR_IO,
 * AEF_ERR_PARSE (message in err), AEF_ERR_NULL. */
aef_status_t aef_case_sensors_load(const char *path, aef_case_sensors_t *s, char *err,
                                   size_t err_len);

#endif /* AEFIN_CASE_SENSORS_H */
