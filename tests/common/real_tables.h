/*
 * The generated test tables of the runtime's real type (aefin/rt/real.h),
 * for programs built in either type: the typical section with pitch
 * freeplay (tests/gen/gen_tables.c), the bundled fin's root-spring and
 * actuator tables (aefin tables, the Makefile's FIN_ROOT and FIN_TAB) and
 * a schedule over Mach of its root-spring table (FIN_SCHED:
 * AEF_TEST_SCHED and AEF_TEST_SCHED_COUNT, of the build's type).
 * The double tables are aef_table_section_fp, aef_table_fin_root and
 * aef_table_fin; the float ones (-DAEF_REAL_FLOAT, `--real float`) the same
 * names with _f32, in folders of their own. AEF_TEST_TABLE(name) is the
 * table of the build's type: AEF_TEST_TABLE(aef_table_fin) is
 * aef_table_fin_f32 in a float build. Include paths: the Makefile's
 * GEN_DIR. Declarations only: a program links the tables it uses.
 */
#ifndef AEFIN_TESTS_REAL_TABLES_H
#define AEFIN_TESTS_REAL_TABLES_H

#include "aefin/rt/real.h"

#ifdef AEF_REAL_FLOAT
#include "fin/root_f32/model.h"   /* aef_table_fin_root_f32 */
#include "fin/sched_f32/model.h"  /* aef_table_fin_sched_f32_schedule */
#include "fin/tables_f32/model.h" /* aef_table_fin_f32 */
#include "section_fp_f32.h"       /* aef_table_section_fp_f32 */
#define AEF_TEST_TABLE(name) name##_f32
#define AEF_TEST_SCHED aef_table_fin_sched_f32_schedule
#define AEF_TEST_SCHED_COUNT aef_table_fin_sched_f32_count
#else
#include "fin/root/model.h"   /* aef_table_fin_root */
#include "fin/sched/model.h"  /* aef_table_fin_sched_schedule */
#include "fin/tables/model.h" /* aef_table_fin */
#include "section_fp.h"       /* aef_table_section_fp */
#define AEF_TEST_TABLE(name) name
#define AEF_TEST_SCHED aef_table_fin_sched_schedule
#define AEF_TEST_SCHED_COUNT aef_table_fin_sched_count
#endif

#endif
