/* aefin offline: model table writers, blob and C source (aefin/io/table.h). */
#include "aefin/io/table.h"

#include <ctype.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/io/afile.h"
#include "aefin/rt/config.h"

static void put_u32(unsigned char *p, uint32_t v)
{
    memcpy(p, &v, sizeof v);
}

static void put_f64(unsigned char *p, double v)
{
    memcpy(p, &v, sizeof v);
}

/* The value as the table of element size es holds it. */
static double as_real(double v, unsigned es)
{
    return es == 4 ? (double)(float)v : v;
}

static void put_real(unsigned char *p, double v, unsigned es)
{
    if (es == 4) {
        const float f = (float)v;
        memcpy(p, &f, sizeof f);
    } else {
        memcpy(p, &v, sizeof v);
    }
}

aef_status_t aef_table_blob_as(const aef_model_t *m, unsigned es, void **blob,
                               size_t *len)
{
    aef_status_t st;
    unsigned char *b;
    size_t total = AEF_BLOB_HEADER_SIZE, off, k;
    unsigned s;
    uint32_t crc;
    if (blob == NULL || len == NULL) {
        return AEF_ERR_NULL;
    }
    if (es != 4 && es != 8) {
        return AEF_ERR_RANGE;
    }
    st = aef_model_check(m);
    if (st != AEF_OK) {
        return st;
    }
    for (s = 0; s < AEF_BLOB_NSECTIONS; ++s) {
        total += es * aef_model_section_count(m, (aef_blob_section_t)s);
    }
    b = calloc(1, total); /* malloc alignment suffices for doubles */
    if (b == NULL) {
        return AEF_ERR_NOMEM;
    }
    memcpy(b, AEF_BLOB_MAGIC, 8);
    put_u32(b + 8, AEF_TABLE_FORMAT);
    put_u32(b + 12, AEF_BLOB_BYTE_ORDER);
    put_u32(b + 16, AEF_BLOB_HEADER_SIZE);
    put_u32(b + 20, (uint32_t)total);
    put_u32(b + 28, es == 4 ? AEF_BLOB_FLAG_FLOAT : 0u);
    {
        const uint32_t dims[8] = {m->nm, m->na, m->nl, m->nj, m->nu, m->n_lco, m->n_y, 0u};
        for (s = 0; s < 8; ++s) {
            put_u32(b + AEF_BLOB_OFF_DIMS + 4 * s, dims[s]);
        }
    }
    memcpy(b + AEF_BLOB_OFF_TOOL, m->tool_version, AEF_TOOL_VERSION_LEN);
    memcpy(b + AEF_BLOB_OFF_HASH, m->input_hash, AEF_INPUT_HASH_LEN);
    {
        /* one at a time through an array: GCC 12.2 at -O2 merged the four
         * stores and dropped the rounding of the first two */
        const double sc[4] = {m->b_ref, m->mach, m->k_min, m->k_max};
        for (s = 0; s < 4; ++s) {
            put_f64(b + AEF_BLOB_OFF_SCALARS + 8 * s, as_real(sc[s], es));
        }
    }
    off = AEF_BLOB_HEADER_SIZE;
    for (s = 0; s < AEF_BLOB_NSECTIONS; ++s) {
        size_t count = aef_model_section_count(m, (aef_blob_section_t)s);
        const double *p = aef_model_section(m, (aef_blob_section_t)s);
        put_u32(b + AEF_BLOB_OFF_SECTIONS + 8 * s, count > 0 ? (uint32_t)off : 0u);
        put_u32(b + AEF_BLOB_OFF_SECTIONS + 8 * s + 4, (uint32_t)count);
        for (k = 0; k < count; ++k, off += es) {
            put_real(b + off, p[k], es);
        }
    }
    crc = aef_crc32(0, b, 24);
    crc = aef_crc32(crc, b + 28, total - 28);
    put_u32(b + 24, crc);
    *blob = b;
    *len = total;
    return AEF_OK;
}

aef_status_t aef_table_blob(const aef_model_t *m, void **blob, size_t *len)
{
    return aef_table_blob_as(m, 8, blob, len);
}

/* The crc (aefin/rt/model.h) the table of element size es carries: the
 * model's own for double, that of its float rounding (the CRC-32 of the
 * float blob's bytes [32, 144) and [320, total)) for float. */
static aef_status_t crc_as(const aef_model_t *m, unsigned es, uint32_t *crc)
{
    unsigned char *b;
    void *blob;
    size_t len;
    aef_status_t st;
    if (es == 8) {
        *crc = m->crc;
        return AEF_OK;
    }
    st = aef_table_blob_as(m, es, &blob, &len);
    if (st != AEF_OK) {
        return st;
    }
    b = blob;
    *crc = aef_crc32(aef_crc32(0, b + AEF_BLOB_OFF_DIMS, AEF_BLOB_OFF_SECTIONS - AEF_BLOB_OFF_DIMS),
                     b + AEF_BLOB_HEADER_SIZE,
                     len - AEF_BLOB_HEADER_SIZE);
    free(blob);
    return AEF_OK;
}

/* The blobs of n models one after another into path, each but a single
 * one zero-padded to a multiple of 8 bytes (aefin/rt/schedule.h). */
static aef_status_t write_blobs(const aef_model_t *const *models, unsigned n, unsigned es,
                                const char *path)
{
    static const unsigned char zeros[8] = {0};
    aef_afile_t f;
    unsigned i;
    aef_status_t st;
    if (models == NULL || path == NULL) {
        return AEF_ERR_NULL;
    }
    st = aef_afile_open(&f, path);
    if (st != AEF_OK) {
        return st;
    }
    for (i = 0; i < n && st == AEF_OK; ++i) {
        void *blob;
        size_t len, pad;
        st = aef_table_blob_as(models[i], es, &blob, &len);
        if (st != AEF_OK) {
            break;
        }
        pad = n > 1 ? (8 - len % 8) % 8 : 0;
        if (fwrite(blob, 1, len, f.fp) != len || fwrite(zeros, 1, pad, f.fp) != pad) {
            st = AEF_ERR_IO;
        }
        free(blob);
    }
    if (st == AEF_OK) {
        return aef_afile_commit(&f);
    }
    aef_afile_abort(&f);
    return st;
}

aef_status_t aef_table_write_blob_as(const aef_model_t *m, unsigned es,
                                     const char *path)
{
    return write_blobs(&m, 1, es, path);
}

aef_status_t aef_table_write_schedule_blob_as(const aef_model_t *const *models, unsigned n,
                                              unsigned es, const char *path)
{
    return n == 0 || n > AEF_MAX_MACH ? AEF_ERR_RANGE : write_blobs(models, n, es, path);
}

aef_status_t aef_table_write_blob(const aef_model_t *m, const char *path)
{
    return aef_table_write_blob_as(m, 8, path);
}

static const char *const section_name[AEF_BLOB_NSECTIONS] = {
    "M", "C", "K", "B", "root_row", "joint_c", "joint_k", "joint_k_gap",
    "joint_delta", "joint_offset", "joint_preload", "A0", "A1", "A2", "D",
    "E", "R", "lco_amp", "lco_speed", "lco_freq", "sensor_row", "sensor_kind"};

static int is_identifier(const char *s)
{
    size_t i, n = strlen(s);
    if (n == 0 || n > 64 || isdigit((unsigned char)s[0])) {
        return 0;
    }
    for (i = 0; i < n; ++i) {
        if (!isalnum((unsigned char)s[i]) && s[i] != '_') {
            return 0;
        }
    }
    return 1;
}

static void put_hash_comment(FILE *fp, const aef_model_t *m)
{
    unsigned i;
    for (i = 0; i < AEF_INPUT_HASH_LEN; ++i) {
        fprintf(fp, "%02x", m->input_hash[i]);
    }
}

/* The header: the tables' declarations (one model: `sym`; a schedule:
 * sym_1 .. sym_n, the array sym_schedule and the count sym_count). */
static void write_header(FILE *fp, const aef_model_t *const *models, unsigned n,
                         const char *sym)
{
    unsigned i;
    fprintf(fp,
            "/* aefin model table%s %s: generated by aefin %s, table format %d,\n"
            " * inputs hash ",
            n > 1 ? " schedule" : "", sym, models[0]->tool_version, AEF_TABLE_FORMAT);
    put_hash_comment(fp, models[0]);
    fprintf(fp, ". Do not edit. */\n"
                "#ifndef AEF_TABLE_%s_H\n#define AEF_TABLE_%s_H\n\n"
                "#include \"aefin/rt/model.h\"\n\n",
            sym, sym);
    if (n == 1) {
        fprintf(fp, "extern const aef_model_t %s;\n", sym);
    } else {
        fprintf(fp, "/* The tables at rising Mach (aefin/rt/schedule.h): */\n");
        for (i = 0; i < n; ++i) {
            fprintf(fp, "extern const aef_model_t %s_%u; /* Mach %.6g */\n", sym, i + 1,
                    models[i]->mach);
        }
        fprintf(fp,
                "\n/* aef_schedule_init(&s, %s_schedule, %s_count) */\n"
                "enum { %s_count = %u };\n"
                "extern const aef_model_t *const %s_schedule[%u];\n",
                sym, sym, sym, n, sym, n);
    }
    fprintf(fp, "\n#endif\n");
}

/* A number as the table's type writes it exactly: a hexadecimal double,
 * or a hexadecimal float with its suffix. */
static void put_number(FILE *fp, double v, unsigned es)
{
    fprintf(fp, es == 4 ? "%af" : "%a", as_real(v, es));
}

/* The source's opening: what it is, and the checks of the runtime's
 * real type, table format and maxima against the tables (m: the first;
 * n_lco: the largest LCO branch; n_y: the most sensors). */
static void write_preamble(FILE *fp, const aef_model_t *m, unsigned n_lco, unsigned n_y,
                           const char *sym, unsigned es)
{
    const char *type = es == 4 ? "float" : "double";
    fprintf(fp,
            "/* aefin model table %s: generated by aefin %s, table format %d,\n"
            " * inputs hash ",
            sym, m->tool_version, AEF_TABLE_FORMAT);
    put_hash_comment(fp, m);
    fprintf(fp,
            ".\n * Numbers are hexadecimal literals (exact). Do not edit. */\n"
            "#include \"aefin/rt/model.h\"\n\n"
            "#if AEF_REAL_ID != %uu\n"
            "#error \"%s is a table for the %s runtime%s: regenerate it with "
            "aefin tables --real\"\n"
            "#endif\n"
            "#if AEF_TABLE_FORMAT != %d\n"
            "#error \"%s was generated for aefin table format %d, not the "
            "format of these aefin headers: regenerate it (aefin tables)\"\n"
            "#endif\n"
            "#if AEF_MAX_MODES < %u || AEF_MAX_EXTRA_DOFS < %u || "
            "AEF_MAX_LAGS < %u || \\\n    AEF_MAX_JOINTS < %u || "
            "AEF_MAX_INPUTS < %u || AEF_MAX_LCO_POINTS < %u || \\\n    "
            "AEF_MAX_SENSORS < %u\n"
            "#error \"%s does not fit the compile-time maxima of aefin/rt/config.h\"\n"
            "#endif\n\n",
            es, sym, type, es == 4 ? " (-DAEF_REAL_FLOAT)" : "", AEF_TABLE_FORMAT,
            sym, AEF_TABLE_FORMAT, m->nm, m->na, m->nl, m->nj, m->nu, n_lco, n_y, sym);
}

/* Is section s of m bitwise that of base (so that m can point to base's)? */
static int same_section(const aef_model_t *m, const aef_model_t *base, aef_blob_section_t s)
{
    const size_t count = aef_model_section_count(m, s);
    return base != NULL && count == aef_model_section_count(base, s) &&
           memcmp(aef_model_section(m, s), aef_model_section(base, s),
                  count * sizeof(double)) == 0;
}

/* Model m as `const aef_model_t sym` with its arrays; a section equal to
 * that of base (not NULL: a schedule's first table, written as base_sym)
 * points to base's array instead of a copy. */
static void write_model(FILE *fp, const aef_model_t *m, const char *sym, unsigned es,
                        uint32_t crc, const aef_model_t *base, const char *base_sym)
{
    const char *type = es == 4 ? "float" : "double";
    unsigned s, i;
    for (s = 0; s < AEF_BLOB_NSECTIONS; ++s) {
        size_t count = aef_model_section_count(m, (aef_blob_section_t)s);
        const double *p = aef_model_section(m, (aef_blob_section_t)s);
        size_t k;
        if (count == 0 || same_section(m, base, (aef_blob_section_t)s)) {
            continue;
        }
        fprintf(fp, "static const %s %s_%s[%lu] = {", type, sym, section_name[s],
                (unsigned long)count);
        for (k = 0; k < count; ++k) {
            fputs((k % 4 == 0) ? "\n    " : " ", fp);
            put_number(fp, p[k], es);
            if (k + 1 < count) {
                fputc(',', fp);
            }
        }
        fprintf(fp, "\n};\n");
    }
    fprintf(fp,
            "\nconst aef_model_t %s = {\n"
            "    .nm = %uu, .na = %uu, .nl = %uu, .nj = %uu, .nu = %uu, "
            ".n_lco = %uu, .n_y = %uu,\n    .b_ref = ",
            sym, m->nm, m->na, m->nl, m->nj, m->nu, m->n_lco, m->n_y);
    put_number(fp, m->b_ref, es);
    fputs(", .mach = ", fp);
    put_number(fp, m->mach, es);
    fputs(",\n    .k_min = ", fp);
    put_number(fp, m->k_min, es);
    fputs(", .k_max = ", fp);
    put_number(fp, m->k_max, es);
    fputs(",\n", fp);
    for (s = 0; s < AEF_BLOB_NSECTIONS; ++s) {
        if (aef_model_section_count(m, (aef_blob_section_t)s) > 0) {
            fprintf(fp, "    .%s = %s_%s,\n", section_name[s],
                    same_section(m, base, (aef_blob_section_t)s) ? base_sym : sym,
                    section_name[s]);
        }
    }
    fprintf(fp, "    .tool_version = \"");
    for (i = 0; i < AEF_TOOL_VERSION_LEN && m->tool_version[i] != '\0'; ++i) {
        unsigned char c = (unsigned char)m->tool_version[i];
        if (isalnum(c) || c == '.' || c == '-' || c == '_' || c == '+') {
            fputc(c, fp);
        } else {
            fprintf(fp, "\\%03o", c);
        }
    }
    fprintf(fp, "\",\n    .input_hash = {");
    for (i = 0; i < AEF_INPUT_HASH_LEN; ++i) {
        fprintf(fp, "%s0x%02x%s", (i % 8 == 0) ? "\n        " : " ",
                m->input_hash[i], i + 1 < AEF_INPUT_HASH_LEN ? "," : "");
    }
    fprintf(fp, "\n    },\n    .crc = 0x%08lxu,\n};\n", (unsigned long)crc);
}

/* The C source and header of n models (1: a table named symbol; more: a
 * schedule, symbol_1 .. symbol_n and symbol_schedule). */
static aef_status_t write_c(const aef_model_t *const *models, unsigned n, unsigned es,
                            const char *symbol, const char *c_path, const char *h_path)
{
    aef_afile_t c, h;
    aef_status_t st = AEF_OK;
    uint32_t crc[AEF_MAX_MACH];
    unsigned i, n_lco = 0, n_y = 0;
    char sym[AEF_MAX_MACH][80];
    if (models == NULL || symbol == NULL || c_path == NULL || h_path == NULL) {
        return AEF_ERR_NULL;
    }
    if (!is_identifier(symbol) || (es != 4 && es != 8) || n == 0 || n > AEF_MAX_MACH) {
        return AEF_ERR_RANGE;
    }
    for (i = 0; i < n && st == AEF_OK; ++i) {
        st = models[i] == NULL ? AEF_ERR_NULL : aef_model_check(models[i]);
        if (st == AEF_OK) {
            st = crc_as(models[i], es, &crc[i]);
            n_lco = models[i]->n_lco > n_lco ? models[i]->n_lco : n_lco;
            n_y = models[i]->n_y > n_y ? models[i]->n_y : n_y;
            snprintf(sym[i], sizeof sym[i], n > 1 ? "%s_%u" : "%s", symbol, i + 1);
        }
    }
    if (st != AEF_OK) {
        return st;
    }
    st = aef_afile_open(&c, c_path);
    if (st != AEF_OK) {
        return st;
    }
    st = aef_afile_open(&h, h_path);
    if (st != AEF_OK) {
        aef_afile_abort(&c);
        return st;
    }
    write_preamble(c.fp, models[0], n_lco, n_y, symbol, es);
    for (i = 0; i < n; ++i) {
        write_model(c.fp, models[i], sym[i], es, crc[i], i > 0 ? models[0] : NULL,
                    n > 1 ? sym[0] : NULL);
    }
    if (n > 1) {
        fprintf(c.fp, "\nconst aef_model_t *const %s_schedule[%u] = {", symbol, n);
        for (i = 0; i < n; ++i) {
            fprintf(c.fp, "%s&%s", i > 0 ? ", " : "", sym[i]);
        }
        fprintf(c.fp, "};\n");
    }
    write_header(h.fp, models, n, symbol);
    st = aef_afile_commit(&c);
    if (st != AEF_OK) {
        aef_afile_abort(&h);
        return st;
    }
    return aef_afile_commit(&h);
}

aef_status_t aef_table_write_c_as(const aef_model_t *m, unsigned es,
                                  const char *symbol, const char *c_path,
                                  const char *h_path)
{
    return write_c(&m, 1, es, symbol, c_path, h_path);
}

aef_status_t aef_table_write_c_schedule_as(const aef_model_t *const *models, unsigned n,
                                           unsigned es, const char *symbol,
                                           const char *c_path, const char *h_path)
{
    return write_c(models, n, es, symbol, c_path, h_path);
}

aef_status_t aef_table_write_c(const aef_model_t *m, const char *symbol,
                               const char *c_path, const char *h_path)
{
    return aef_table_write_c_as(m, 8, symbol, c_path, h_path);
}
