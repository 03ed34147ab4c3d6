/* aefin offline: CSV result files (see aefin/io/csv.h). */
#include "aefin/io/csv.h"

#include <stdio.h>
#include <stdlib.h>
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
    csv->digits = NULL;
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

aef_status_t aef_csv_set_digits(aef_csv_t *csv, const int *digits)
{
    size_t i;
    if (csv == NULL) {
        return AEF_ERR_NULL;
    }
    for (i = 0; digits != NULL && i < csv->ncol; ++i) {
        if (digits[i] < 1 || digits[i] > 17) {
            return AEF_ERR_RANGE;
        }
    }
    csv->digits = digits;
    return AEF_OK;
}

aef_status_t aef_csv_row(aef_csv_t *csv, const double *values)
{
    size_t i;
    if (csv == NULL || values == NULL || csv->file.fp == NULL) {
        return AEF_ERR_NULL;
    }
    for (i = 0; i < csv->ncol; ++i) {
        fprintf(csv->file.fp, "%.*g%c", csv->digits != NULL ? csv->digits[i] : 17, values[i],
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

void aef_csv_table_free(aef_csv_table_t *t)
{
    size_t i;
    if (t == NULL) {
        return;
    }
    for (i = 0; t->names != NULL && i < t->ncol; ++i) {
        free(t->names[i]);
    }
    free(t->names);
    free(t->v);
    memset(t, 0, sizeof *t);
}

long aef_csv_column(const aef_csv_table_t *t, const char *name)
{
    size_t i;
    for (i = 0; i < t->ncol; ++i) {
        if (strcmp(t->names[i], name) == 0) {
            return (long)i;
        }
    }
    return -1;
}

/* The header line's names (line without its newline). */
static aef_status_t read_header(char *line, aef_csv_table_t *t)
{
    char *p = line, *comma;
    size_t n = 1, i;
    for (comma = line; *comma != '\0'; ++comma) {
        n += *comma == ',';
    }
    t->names = calloc(n, sizeof *t->names);
    if (t->names == NULL) {
        return AEF_ERR_NOMEM;
    }
    t->ncol = n;
    for (i = 0; i < n; ++i) {
        size_t len;
        comma = strchr(p, ',');
        len = comma != NULL ? (size_t)(comma - p) : strlen(p);
        t->names[i] = malloc(len + 1);
        if (t->names[i] == NULL) {
            return AEF_ERR_NOMEM;
        }
        memcpy(t->names[i], p, len);
        t->names[i][len] = '\0';
        p = comma != NULL ? comma + 1 : p + len;
    }
    return AEF_OK;
}

/* One data line into row (ncol numbers); 0 if malformed. */
static int read_row(const char *line, size_t ncol, double *row)
{
    const char *p = line;
    size_t i;
    for (i = 0; i < ncol; ++i) {
        char *end;
        row[i] = strtod(p, &end);
        if (end == p || (*end != (i + 1 < ncol ? ',' : '\0'))) {
            return 0;
        }
        p = end + 1;
    }
    return 1;
}

aef_status_t aef_csv_read(const char *path, aef_csv_table_t *t, char *err, size_t err_len)
{
    FILE *fp;
    char *line = NULL;
    size_t cap = 0, rows_cap = 0;
    ssize_t len;
    long lineno = 0;
    aef_status_t st = AEF_OK;
    if (path == NULL || t == NULL || err == NULL) {
        return AEF_ERR_NULL;
    }
    memset(t, 0, sizeof *t);
    fp = fopen(path, "r");
    if (fp == NULL) {
        snprintf(err, err_len, "%s: cannot read the file", path);
        return AEF_ERR_IO;
    }
    while (st == AEF_OK && (len = getline(&line, &cap, fp)) >= 0) {
        ++lineno;
        while (len > 0 && (line[len - 1] == '\n' || line[len - 1] == '\r')) {
            line[--len] = '\0';
        }
        if (line[0] == '#' || len == 0) {
            continue;
        }
        if (t->names == NULL) {
            st = read_header(line, t);
            continue;
        }
        if (t->nrow == rows_cap) {
            double *v;
            rows_cap = rows_cap ? 2 * rows_cap : 64;
            v = realloc(t->v, rows_cap * t->ncol * sizeof *v);
            if (v == NULL) {
                st = AEF_ERR_NOMEM;
                break;
            }
            t->v = v;
        }
        if (!read_row(line, t->ncol, t->v + t->nrow * t->ncol)) {
            snprintf(err, err_len, "%s:%ld: want %zu numbers separated by commas", path,
                     lineno, t->ncol);
            st = AEF_ERR_PARSE;
            break;
        }
        ++t->nrow;
    }
    if (st == AEF_OK && ferror(fp)) {
        snprintf(err, err_len, "%s: read error", path);
        st = AEF_ERR_IO;
    }
    if (st == AEF_OK && t->names == NULL) {
        snprintf(err, err_len, "%s: no header line", path);
        st = AEF_ERR_PARSE;
    }
    free(line);
    fclose(fp);
    if (st != AEF_OK) {
        aef_csv_table_free(t);
    }
    return st;
}

aef_status_t aef_csv_write_table(const char *path, const char *title, size_t ncol,
                                 const char *const names[], const char *const units[],
                                 size_t nrow, const double *v)
{
    aef_csv_t csv;
    size_t r;
    aef_status_t st = aef_csv_open(&csv, path, title, ncol, names, units);
    if (st != AEF_OK) {
        return st;
    }
    for (r = 0; r < nrow && st == AEF_OK; ++r) {
        st = aef_csv_row(&csv, v + r * ncol);
    }
    if (st != AEF_OK) {
        aef_csv_abort(&csv);
        return st;
    }
    return aef_csv_close(&csv);
}
