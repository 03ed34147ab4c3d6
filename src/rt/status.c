/* aefin runtime: status messages, generated from AEF_STATUS_LIST. */
#include "aefin/rt/status.h"

const char *aef_status_str(aef_status_t status)
{
    switch (status) {
#define AEF_STATUS_CASE_(name, value, msg) \
    case name:                             \
        return msg;
        AEF_STATUS_LIST(AEF_STATUS_CASE_)
#undef AEF_STATUS_CASE_
    }
    return "unknown status";
}
