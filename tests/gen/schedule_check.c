/*
 * Compiled by test_cmd_mach at test time with the runtime's warning flags,
 * together with the C source of a schedule of `aefin tables` (model.c,
 * model.h, symbol aef_table_fin: aef_table_fin_schedule) and the
 * runtime's sources: checks that the C schedule and schedule.blob written
 * beside it (argument) hold the same tables (crc) and give bit-identical
 * state spaces of the model interpolated at the first table's Mach, at the
 * middle of each interval and at the last table's. Exit status 0 when they
 * do.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/rt/schedule.h"
#include "aefin/rt/ssm.h"
#include "model.h"

static aef_schedule_t sa, sb;
static aef_model_mach_t ma, mb;
static aef_ssm_t a, b;
static double da[AEF_MAX_STATES * AEF_MAX_STATES], db[AEF_MAX_STATES * AEF_MAX_STATES];

/* The two schedules' models at mach give the same state space (0). */
static int same_at(double mach)
{
    unsigned c;
    if (aef_schedule_interp(&sa, mach, &ma) != AEF_OK ||
        aef_schedule_interp(&sb, mach, &mb) != AEF_OK ||
        aef_ssm_build(&a, &ma.model, 300.0, 1.2) != AEF_OK ||
        aef_ssm_build(&b, &mb.model, 300.0, 1.2) != AEF_OK) {
        return 1;
    }
    for (c = 0; c < (1u << ma.model.nj); ++c) {
        aef_ssm_dense(&a, c, da);
        aef_ssm_dense(&b, c, db);
        if (memcmp(da, db, (size_t)a.nx * a.nx * sizeof da[0]) != 0) {
            return 1;
        }
    }
    return 0;
}

int main(int argc, char **argv)
{
    static uint64_t buf[1 << 16];
    size_t len;
    unsigned i;
    FILE *fp;
    if (argc != 2 || (fp = fopen(argv[1], "rb")) == NULL) {
        return 2;
    }
    len = fread(buf, 1, sizeof buf, fp);
    fclose(fp);
    if (aef_schedule_init(&sa, aef_table_fin_schedule, aef_table_fin_count) != AEF_OK ||
        aef_schedule_from_blob(&sb, buf, len) != AEF_OK || sa.n != sb.n) {
        return 3;
    }
    for (i = 0; i < sa.n; ++i) {
        if (sa.model[i].crc != sb.model[i].crc) {
            return 4;
        }
    }
    for (i = 0; i + 1 < sa.n; ++i) {
        if (same_at(sa.model[i].mach) ||
            same_at(0.5 * (sa.model[i].mach + sa.model[i + 1].mach))) {
            return 5;
        }
    }
    if (same_at(sa.model[sa.n - 1].mach)) {
        return 5;
    }
    printf("same schedule: %u tables, same state spaces at the tables and between\n", sa.n);
    return 0;
}
