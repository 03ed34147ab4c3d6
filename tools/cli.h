/*
 * Helpers shared by the `aefin` subcommands: progress and error messages,
 * and numeric option parsing with a clear message on bad input.
 */
#ifndef AEFIN_TOOLS_CLI_H
#define AEFIN_TOOLS_CLI_H

#include "aefin/rt/status.h"

/* Set by --quiet: silences aef_cli_progress. */
extern int aef_cli_quiet;

/* The memory a command may plan to use, bytes: AEF_CLI_MAX_MEMORY_GB
 * GiB, or what `aefin --max-memory GB` sets. */
#define AEF_CLI_MAX_MEMORY_GB 4.0
extern double aef_cli_max_memory;

/*
 * aef_cli_budget: 0 when a command's estimate of its memory, bytes, is
 * within aef_cli_max_memory; else 1, with "WHAT: needs about X GiB, above
 * the limit of Y GiB (aefin --max-memory GB raises it)" printed. what
 * names the key that drives it (e.g. "CASE:LINE: [mesh] n_upper 1000:
 * 66000 DOFs, dense K and M"). Estimates are made before allocating.
 */
int aef_cli_budget(const char *cmd, const char *what, double bytes);

/* "aefin <cmd>: ..." on stderr unless quiet. */
void aef_cli_progress(const char *cmd, const char *fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* aef_cli_shown_dir: from now on, messages name the folder `working` as
 * `shown` (out_dir.h: a command writes into DIR.partial, its messages say
 * DIR); NULL stops it. Both strings must outlive the messages. */
void aef_cli_shown_dir(const char *working, const char *shown);

/* "aefin <cmd>: error: ..." on stderr, always. */
void aef_cli_error(const char *cmd, const char *fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/*
 * aef_cli_double: parse text as a finite double in [lo, hi] for option
 * name; on failure prints an error naming the option and returns nonzero.
 */
int aef_cli_double(const char *cmd, const char *name, const char *text,
                   double lo, double hi, double *value);

/* aef_cli_int: as aef_cli_double for an integer in [lo, hi]. */
int aef_cli_int(const char *cmd, const char *name, const char *text, long lo,
                long hi, long *value);

/*
 * aef_cli_list: parse text as a comma-separated list of 1..max finite
 * doubles, each in [lo, hi], into out (*n of them); on failure (an empty
 * list, more than max, a bad number) prints an error naming the option
 * and returns nonzero.
 */
int aef_cli_list(const char *cmd, const char *name, const char *text, double lo,
                 double hi, unsigned max, double *out, unsigned *n);

/*
 * aef_cli_file_error: why a checked file (modes, GAFs, fit) could not be
 * used, naming it: "PATH: cannot read it (run aefin MAKER first)" when it
 * is missing or unreadable; "PATH: FIELD: reason (impossible contents: ...)"
 * for what its numbers mean (status AEF_ERR_RANGE, why from the reader);
 * else "PATH: STATUS (regenerate it with aefin MAKER)". maker: the command
 * that writes such a file ("modes", "aero", "rfa").
 */
void aef_cli_file_error(const char *cmd, const char *path, aef_status_t st, const char *why,
                        const char *maker);

/* aef_cli_largest: the index of the largest of v[0..n-1] (the first of
 * equals), n >= 1: the key a size estimate names. */
unsigned aef_cli_largest(const unsigned *v, unsigned n);

/* aef_cli_now: seconds on a monotonic clock (for the stage and run times
 * the commands print). */
double aef_cli_now(void);

/* aef_cli_integrator: "runtime", "cvode" or "both" into run[0] (runtime)
 * and run[1] (CVODE); 0, or nonzero after an error naming --integrator. */
int aef_cli_integrator(const char *cmd, const char *text, int run[2]);

/* aef_cli_join: "dir/name" in a new heap string (free() it); NULL when
 * out of memory. */
char *aef_cli_join(const char *dir, const char *name);

#endif /* AEFIN_TOOLS_CLI_H */
