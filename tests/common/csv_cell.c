/* Test helpers: numbers of CSV result files (csv_cell.h). */
#include "csv_cell.h"

#include <stdarg.h>
#include <setjmp.h>
#include <cmocka.h>

#include "aefin/io/csv.h"

double aef_test_csv_cell(const char *path, const char *name, size_t r)
{
    aef_csv_table_t t;
    char err[256];
    long c;
    double v;
    assert_int_equal(aef_csv_read(path, &t, err, sizeof err), AEF_OK);
    c = aef_csv_column(&t, name);
    assert_true(c >= 0 && r < t.nrow);
    v = t.v[r * t.ncol + (size_t)c];
    aef_csv_table_free(&t);
    return v;
}

size_t aef_test_csv_rows(const char *path)
{
    aef_csv_table_t t;
    char err[256];
    size_t n;
    assert_int_equal(aef_csv_read(path, &t, err, sizeof err), AEF_OK);
    n = t.nrow;
    aef_csv_table_free(&t);
    return n;
}
