/* Built with other compile-time maxima than the library (see
 * config_other.h and the Makefile). */
#include "config_other.h"

#include "aefin/rt/monitor.h"
#include "aefin/rt/sim.h"
#include "aefin/rt/ssm.h"

#if AEF_MAX_MODES != 4
#error "config_other.c must be built with -DAEF_MAX_MODES=4 (Makefile)"
#endif

unsigned long aef_other_signature(void)
{
    return AEF_CONFIG_SIGNATURE;
}

size_t aef_other_ssm_size(void)
{
    return sizeof(aef_ssm_t);
}

size_t aef_other_monitor_size(void)
{
    return sizeof(aef_monitor_t);
}

size_t aef_other_model_size(void)
{
    return sizeof(aef_model_t);
}

size_t aef_other_sim_size(void)
{
    return sizeof(aef_sim_t);
}

aef_status_t aef_other_ssm_build(void *ssm, const aef_model_t *model, double U,
                                 double rho)
{
    return aef_ssm_build((aef_ssm_t *)ssm, model, U, rho);
}

aef_status_t aef_other_monitor_init(void *monitor, double window)
{
    return aef_monitor_init((aef_monitor_t *)monitor, window);
}

aef_status_t aef_other_model_from_blob(const void *blob, size_t len, void *model)
{
    return aef_model_from_blob(blob, len, (aef_model_t *)model);
}

aef_status_t aef_other_sim_init(void *sim, const aef_model_t *model, double U,
                                double rho, double h)
{
    return aef_sim_init((aef_sim_t *)sim, model, U, rho, h);
}
