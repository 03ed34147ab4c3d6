/* aefin offline: CSV result files (see aefin/csv.h). */
#include "aefin/csv.h"

#include <string.h>

#include "aefin/rt/version.h"

static int bad_cell(const char *s)
{
    return s == NULL || s[0] == '\0' || strpbrk(s, ",\r\n") != NULL;
}

static void put_list(FILE *fp, size_t n, const char *const cells[])
{
    size_t i;
    for (i = 0; i < n; ++i) {
        fputs(cells[i], fp);
        fputc(i + 1 < n ? ',' : '\n', fp);
    }
}

aef_status_t aef_csv_open(aef_csv_t *csv, const char *path, const char *title,
                          size_t ncol, const char *const names[],
                          const char *const units[])
{
    aef_status_t st;
    size_t i;
    if (csv == NULL || path == NULL || names == NULL || units == NULL) {
        return AEF_ERR_NULL;
    }
    if (ncol == 0 || (title != NULL && strpbrk(title, "\r\n") != NULL)) {
        return AEF_ERR_RANGE;
    }
    for (i = 0; i < ncol; ++i) {
        if (bad_cell(names[i]) || bad_cell(units[i])) {
            return AEF_ERR_RANGE;
        }
    }
    st = aef_afile_open(&csv->file, path);
    if (st != AEF_OK) {
        return st;
    }
    csv->ncol = ncol;
    fprintf(csv->file.fp, "# aefin %s: %s\n# units: ", AEF_VERSION_STRING,
            title != NULL ? title : "");
    put_list(csv->file.fp, ncol, units);
    put_list(csv->file.fp, ncol, names);
    return AEF_OK;
}

aef_status_t aef_csv_comment(aef_csv_t *csv, const char *text)
{
    if (csv == NULL || text == NULL || csv->file.fp == NULL) {
        return AEF_ERR_NULL;
    }
    if (strpbrk(text, "\r\n") != NULL) {
        return AEF_ERR_RANGE;
    }
    fprintf(csv->file.fp, "# %s\n", text);
    return AEF_OK;
}

aef_status_t aef_csv_row(aef_csv_t *csv, const double *values)
{
    size_t i;
    if (csv == NULL || values == NULL || csv->file.fp == NULL) {
        return AEF_ERR_NULL;
    }
    for (i = 0; i < csv->ncol; ++i) {
        fprintf(csv->file.fp, "%.17g%c", values[i],
                i + 1 < csv->ncol ? ',' : '\n');
    }
    return ferror(csv->file.fp) ? AEF_ERR_IO : AEF_OK;
}

aef_status_t aef_csv_close(aef_csv_t *csv)
{
    if (csv == NULL) {
        return AEF_ERR_NULL;
    }
    return aef_afile_commit(&csv->file);
}

void aef_csv_abort(aef_csv_t *csv)
{
    if (csv != NULL) {
        aef_afile_abort(&csv->file);
    }
}
