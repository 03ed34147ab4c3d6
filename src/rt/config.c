/* aefin runtime: the library's configuration signature (aefin/rt/config.h). */
#include "aefin/rt/config.h"

aef_status_t aef_config_check(unsigned long caller_signature,
                              size_t caller_size, size_t library_size)
{
    if (caller_signature != AEF_CONFIG_SIGNATURE ||
        caller_size != library_size) {
        return AEF_ERR_CONFIG;
    }
    return AEF_OK;
}
