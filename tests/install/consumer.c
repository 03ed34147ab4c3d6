/* A program built against an installed aefin with only
 * `pkg-config --cflags --libs aefin`: uses the offline and runtime APIs. */
#include <stdio.h>
#include <string.h>

#include "aefin/io/csv.h"
#include "aefin/rt/df.h"
#include "aefin/rt/version.h"

int main(int argc, char **argv)
{
    static const char *const names[] = {"a_over_delta", "ratio"};
    static const char *const units[] = {"-", "-"};
    aef_csv_t csv;
    double row[2] = {2.0, 0.0};
    if (argc != 2) {
        fprintf(stderr, "usage: consumer OUT.csv\n");
        return 2;
    }
    if (aef_df_freeplay(2.0, 1.0, &row[1]) != AEF_OK ||
        row[1] < 0.391001 || row[1] > 0.391003) {
        fprintf(stderr, "consumer: wrong describing function\n");
        return 1;
    }
    if (aef_csv_open(&csv, argv[1], "consumer", 2, names, units) != AEF_OK ||
        aef_csv_row(&csv, row) != AEF_OK || aef_csv_close(&csv) != AEF_OK) {
        fprintf(stderr, "consumer: cannot write %s\n", argv[1]);
        return 1;
    }
    printf("consumer: aefin %s, K_eq/k(2) = %.6f\n", AEF_VERSION_STRING, row[1]);
    return 0;
}
