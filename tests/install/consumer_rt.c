/* A program built against an installed aefin runtime with only
 * `pkg-config --cflags --libs aefin-rt` (or aefin-rt-f32, the float
 * runtime: the same source in its real type): the runtime alone, no
 * offline library (so no stdio is needed from aefin; this program prints). */
#include <stdio.h>

#include "aefin/rt/config.h"
#include "aefin/rt/df.h"

int main(void)
{
    aef_real_t x = 0;
    if (aef_df_freeplay_inverse(AEF_R(0.5), &x) != AEF_OK || x < AEF_R(2.4753) ||
        x > AEF_R(2.4755)) {
        fprintf(stderr, "consumer_rt: wrong inverse\n");
        return 1;
    }
    printf("consumer_rt: real %s, A/delta(0.5) = %.4f, AEF_MAX_STATES = %d\n", AEF_REAL_NAME,
           (double)x, AEF_MAX_STATES);
    return 0;
}
