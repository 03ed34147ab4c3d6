/* A program built against an installed aefin runtime with only
 * `pkg-config --cflags --libs aefin-rt`: the runtime alone, no offline
 * library (so no stdio is needed from aefin; this program prints). */
#include <stdio.h>

#include "aefin/rt/config.h"
#include "aefin/rt/df.h"

int main(void)
{
    double x = 0.0;
    if (aef_df_freeplay_inverse(0.5, &x) != AEF_OK || x < 2.4753 ||
        x > 2.4755) {
        fprintf(stderr, "consumer_rt: wrong inverse\n");
        return 1;
    }
    printf("consumer_rt: A/delta(0.5) = %.4f, AEF_MAX_STATES = %d\n", x,
           AEF_MAX_STATES);
    return 0;
}
