/*
 * aefin offline: CSV result files.
 *
 * Format (every CSV aefin writes):
 *   # aefin <version>: <title>            free-text comment lines start '#'
 *   # units: <unit 1>,<unit 2>,...        one unit per column ("-" = none)
 *   <name 1>,<name 2>,...                 the header row
 *   <v1>,<v2>,...                         data rows, doubles as %.17g
 *                                         (or fewer digits: aef_csv_set_digits)
 * Doubles round-trip exactly at 17 digits; no timestamps, so equal inputs give
 * byte-identical files. Written through aef_afile_t: the file appears only
 * when aef_csv_close() succeeds.
 *
 * Memory: the aef_csv_t is the caller's; it owns its open file until
 * close or abort.
 */
#ifndef AEFIN_CSV_H
#define AEFIN_CSV_H

#include <stddef.h>

#include "aefin/io/afile.h"

typedef struct aef_csv {
    aef_afile_t file;
    size_t ncol;
    const int *digits; /* NULL: 17 for every column */
} aef_csv_t;

/*
 * aef_csv_open: start a CSV at path with ncol >= 1 columns; names[] and
 * units[] hold ncol strings each (no commas or newlines: AEF_ERR_RANGE).
 * title may be NULL. Other errors as aef_afile_open.
 */
aef_status_t aef_csv_open(aef_csv_t *csv, const char *path, const char *title,
                          size_t ncol, const char *const names[],
                          const char *const units[]);

/*
 * aef_csv_set_digits: write column i with digits[i] significant digits
 * (1..17; %.*g) from the next row on, for records whose last digits are
 * noise (a rig's samples). digits: ncol entries, the caller's, alive until
 * close or abort; NULL restores 17. AEF_ERR_RANGE for a count outside
 * 1..17 (nothing changed), AEF_ERR_NULL.
 */
aef_status_t aef_csv_set_digits(aef_csv_t *csv, const int *digits);

/* aef_csv_comment: one more '#' line (before or between rows). */
aef_status_t aef_csv_comment(aef_csv_t *csv, const char *text);

/* aef_csv_row: one row of ncol values (NaN and Inf are written as nan/inf). */
aef_status_t aef_csv_row(aef_csv_t *csv, const double *values);

/* aef_csv_close: finish and move the file into place (AEF_ERR_IO). */
aef_status_t aef_csv_close(aef_csv_t *csv);

/* aef_csv_abort: discard the file. */
void aef_csv_abort(aef_csv_t *csv);

/* aef_csv_write_table: a whole CSV at path, nrow rows of ncol values
 * (v row-major), as aef_csv_open, aef_csv_row and aef_csv_close; on an
 * error nothing is left at path. */
aef_status_t aef_csv_write_table(const char *path, const char *title, size_t ncol,
                                 const char *const names[], const char *const units[],
                                 size_t nrow, const double *v);

/*
 * Reading: a table of numbers in this form (comment lines anywhere,
 * skipped; the first other line names the columns; every further line
 * holds one number per column). Memory: the table owns names and v until
 * aef_csv_table_free.
 */
typedef struct aef_csv_table {
    size_t ncol, nrow;
    char **names; /* ncol */
    double *v;    /* nrow x ncol, row-major */
} aef_csv_table_t;

/* AEF_ERR_IO (cannot read), AEF_ERR_PARSE ("FILE:LINE: reason" in err:
 * no header, a row of the wrong length, a field that is not a number),
 * AEF_ERR_NOMEM. */
aef_status_t aef_csv_read(const char *path, aef_csv_table_t *t, char *err, size_t err_len);

/* The index of the column called name, or -1. */
long aef_csv_column(const aef_csv_table_t *t, const char *name);

void aef_csv_table_free(aef_csv_table_t *t);

#endif /* AEFIN_CSV_H */
