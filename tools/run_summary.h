/*
 * The report of `aefin run` (tools/cmd_run.c): DIR/report.md, a summary
 * table of the stages' results with the reference paper's figures, and the
 * same table on standard output. It reads the stages' files only
 * (README.md gives their formats).
 */
#ifndef AEFIN_TOOLS_RUN_SUMMARY_H
#define AEFIN_TOOLS_RUN_SUMMARY_H

#include <stddef.h>

#define AEF_RUN_MAX_STAGES 16

/* What became of a stage in this run. */
enum { AEF_RUN_NOT_RUN = 0, AEF_RUN_DONE, AEF_RUN_KEPT, AEF_RUN_SKIPPED };

typedef struct aef_run_times {
    unsigned n;
    const char *name[AEF_RUN_MAX_STAGES];
    int state[AEF_RUN_MAX_STAGES];
    double seconds[AEF_RUN_MAX_STAGES]; /* this run's, or the last run's; < 0 unknown */
} aef_run_times_t;

/* flutter.csv's points by method (1 k-method, 2 p-k, 3 iterative v-g with
 * the dynamic stiffness, 4 divergence) at index method - 1; NaN when
 * absent. */
typedef struct aef_run_flutter {
    double u[4], f[4], k[4];  /* m/s, Hz, - */
    int branch[4], iterations[4], status[4];
} aef_run_flutter_t;

/* 0, or 1 with "FILE: reason" in err. */
int aef_run_read_flutter(const char *path, aef_run_flutter_t *fl, char *err, size_t err_len);

typedef struct aef_run_summary_in {
    const char *dir, *case_path, *case_name;
    int have_act;             /* the case has an [actuator] */
    double k_theta;           /* the case's root stiffness, N m/rad */
    double freeplay;          /* the root-spring model's half-gap, rad */
    double sim_speed;         /* the time response's speed, m/s */
    const aef_run_times_t *times;
    double total;             /* s, this run so far */
} aef_run_summary_in_t;

/* Writes DIR/report.md and prints the summary; 0, or 1 after a message on
 * stderr naming the file that could not be read or written. */
int aef_run_summary(const aef_run_summary_in_t *in);

#endif /* AEFIN_TOOLS_RUN_SUMMARY_H */
