/* Test helpers: one number of a CSV result file (aefin/io/csv.h's form), and
 * its row count; each fails the current test when the file, the column or
 * the row is missing. */
#ifndef AEF_TEST_CSV_CELL_H
#define AEF_TEST_CSV_CELL_H

#include <stddef.h>

/* Column `name` of data row r (from 0) of the CSV at path. */
double aef_test_csv_cell(const char *path, const char *name, size_t r);

/* The data rows of the CSV at path. */
size_t aef_test_csv_rows(const char *path);

#endif /* AEF_TEST_CSV_CELL_H */
