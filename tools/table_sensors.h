/*
 * `aefin tables`: the case's [sensors] (aefin/io/case_sensors.h) as the
 * model table's sensor outputs (aefin/rfa/fin_table.h), with each
 * accelerometer's row the FM basis's normal displacement at its point,
 * splined from the nodes of the panel it sits on as the aerodynamics are
 * (aef_point_modes_ips), and sensors.csv, the list the table's outputs
 * follow.
 */
#ifndef AEF_TOOLS_TABLE_SENSORS_H
#define AEF_TOOLS_TABLE_SENSORS_H

#include "aefin/io/case_sensors.h"
#include "aefin/rfa/fin_table.h"
#include "aefin/io/modes_file.h"

typedef struct aef_table_sensors {
    aef_case_sensors_t cs;
    unsigned n_y;
    aef_fin_sensor_t y[AEF_MAX_SENSORS];
    const char *name[AEF_MAX_SENSORS];
    double w[AEF_CASE_MAX_ACCEL * AEF_MAX_MODES]; /* accelerometer rows */
} aef_table_sensors_t;

/*
 * aef_table_sensors_load: the case's sensors for a table over the modes
 * mf, held by the actuator (actuator 1) or the root spring; s the
 * caller's. A motor angle is left out, with a note, from a table without
 * the drive train. 0, or 1 with a message on stderr (under command cmd):
 * the case's error, more sensors than AEF_MAX_SENSORS, an accelerometer off
 * the fin or in a case without a [planform].
 */
int aef_table_sensors_load(const char *cmd, const char *case_path, const aef_modes_file_t *mf,
                           int actuator, aef_table_sensors_t *s);

/* sensors.csv in dir: index, name, kind, unit, x, y (m; empty but for
 * accelerometers), axis. 0, or 1 with a message. */
int aef_table_sensors_write(const char *cmd, const char *dir, const aef_table_sensors_t *s);

#endif /* AEF_TOOLS_TABLE_SENSORS_H */
