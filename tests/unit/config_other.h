/*
 * The runtime's init functions called from a translation unit built with
 * other compile-time maxima than the library (config_other.c; the Makefile
 * gives it -DAEF_MAX_MODES=4), as an application built apart from the
 * library would call them. Objects are passed as bytes: their types differ
 * between the two builds. For test_config.
 */
#ifndef AEF_CONFIG_OTHER_H
#define AEF_CONFIG_OTHER_H

#include <stddef.h>

#include "aefin/rt/model.h"

/* That build's signature and sizes of the runtime's object types. */
unsigned long aef_other_signature(void);
size_t aef_other_ssm_size(void);
size_t aef_other_monitor_size(void);
size_t aef_other_model_size(void);
size_t aef_other_sim_size(void);

/* The init functions as that build calls them, on an object of its size. */
aef_status_t aef_other_ssm_build(void *ssm, const aef_model_t *model, double U,
                                 double rho);
aef_status_t aef_other_monitor_init(void *monitor, double window);
aef_status_t aef_other_model_from_blob(const void *blob, size_t len, void *model);
aef_status_t aef_other_sim_init(void *sim, const aef_model_t *model, double U,
                                double rho, double h);

#endif /* AEF_CONFIG_OTHER_H */
