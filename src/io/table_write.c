/* aefin offline: model table writers, blob and C source (aefin/table.h). */
#include "aefin/table.h"

#include <ctype.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/afile.h"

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
    put_u32(b + 32, m->nm);
    put_u32(b + 36, m->na);
    put_u32(b + 40, m->nl);
    put_u32(b + 44, m->nj);
    put_u32(b + 48, m->nu);
    put_u32(b + 52, m->n_lco);
    memcpy(b + 56, m->tool_version, AEF_TOOL_VERSION_LEN);
    memcpy(b + 72, m->input_hash, AEF_INPUT_HASH_LEN);
    {
        /* one at a time through an array: GCC 12.2 at -O2 merged the four
         * stores and dropped the rounding of the first two */
        const double sc[4] = {m->b_ref, m->mach, m->k_min, m->k_max};
        for (s = 0; s < 4; ++s) {
            put_f64(b + 104 + 8 * s, as_real(sc[s], es));
        }
    }
    off = AEF_BLOB_HEADER_SIZE;
    for (s = 0; s < AEF_BLOB_NSECTIONS; ++s) {
        size_t count = aef_model_section_count(m, (aef_blob_section_t)s);
        const double *p = aef_model_section(m, (aef_blob_section_t)s);
        put_u32(b + 136 + 8 * s, count > 0 ? (uint32_t)off : 0u);
        put_u32(b + 136 + 8 * s + 4, (uint32_t)count);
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
 * float blob's bytes [32, 136) and [296, total)) for float. */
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
    *crc = aef_crc32(aef_crc32(0, b + 32, 104), b + AEF_BLOB_HEADER_SIZE,
                     len - AEF_BLOB_HEADER_SIZE);
    free(blob);
    return AEF_OK;
}

aef_status_t aef_table_write_blob_as(const aef_model_t *m, unsigned es,
                                     const char *path)
{
    aef_afile_t f;
    void *blob;
    size_t len;
    aef_status_t st = aef_table_blob_as(m, es, &blob, &len);
    if (st != AEF_OK) {
        return st;
    }
    st = aef_afile_open(&f, path);
    if (st == AEF_OK) {
        if (fwrite(blob, 1, len, f.fp) != len) {
            aef_afile_abort(&f);
            st = AEF_ERR_IO;
        } else {
            st = aef_afile_commit(&f);
        }
    }
    free(blob);
    return st;
}

aef_status_t aef_table_write_blob(const aef_model_t *m, const char *path)
{
    return aef_table_write_blob_as(m, 8, path);
}

static const char *const section_name[AEF_BLOB_NSECTIONS] = {
    "M", "C", "K", "B", "root_row", "joint_c", "joint_k", "joint_k_gap",
    "joint_delta", "joint_offset", "joint_preload", "A0", "A1", "A2", "D",
    "E", "R", "lco_amp", "lco_speed", "lco_freq"};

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

static void write_header(FILE *fp, const aef_model_t *m, const char *sym)
{
    fprintf(fp,
            "/* aefin model table %s: generated by aefin %s, table format %d,\n"
            " * inputs hash ",
            sym, m->tool_version, AEF_TABLE_FORMAT);
    put_hash_comment(fp, m);
    fprintf(fp, ". Do not edit. */\n"
                "#ifndef AEF_TABLE_%s_H\n#define AEF_TABLE_%s_H\n\n"
                "#include \"aefin/rt/model.h\"\n\n"
                "extern const aef_model_t %s;\n\n#endif\n",
            sym, sym, sym);
}

/* A number as the table's type writes it exactly: a hexadecimal double,
 * or a hexadecimal float with its suffix. */
static void put_number(FILE *fp, double v, unsigned es)
{
    fprintf(fp, es == 4 ? "%af" : "%a", as_real(v, es));
}

static void write_source(FILE *fp, const aef_model_t *m, const char *sym,
                         unsigned es, uint32_t crc)
{
    const char *type = es == 4 ? "float" : "double";
    unsigned s, i;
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
            "AEF_MAX_INPUTS < %u || AEF_MAX_LCO_POINTS < %u\n"
            "#error \"%s does not fit the compile-time maxima of aefin/rt/config.h\"\n"
            "#endif\n\n",
            es, sym, type, es == 4 ? " (-DAEF_REAL_FLOAT)" : "", AEF_TABLE_FORMAT,
            sym, AEF_TABLE_FORMAT, m->nm, m->na, m->nl, m->nj, m->nu, m->n_lco, sym);
    for (s = 0; s < AEF_BLOB_NSECTIONS; ++s) {
        size_t count = aef_model_section_count(m, (aef_blob_section_t)s);
        const double *p = aef_model_section(m, (aef_blob_section_t)s);
        size_t k;
        if (count == 0) {
            continue;
        }
        fprintf(fp, "static const %s %s_%s[%lu] = {", type, sym,
                section_name[s], (unsigned long)count);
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
            ".n_lco = %uu,\n    .b_ref = ",
            sym, m->nm, m->na, m->nl, m->nj, m->nu, m->n_lco);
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
            fprintf(fp, "    .%s = %s_%s,\n", section_name[s], sym,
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

aef_status_t aef_table_write_c_as(const aef_model_t *m, unsigned es,
                                  const char *symbol, const char *c_path,
                                  const char *h_path)
{
    aef_afile_t c, h;
    aef_status_t st;
    uint32_t crc;
    if (symbol == NULL || c_path == NULL || h_path == NULL) {
        return AEF_ERR_NULL;
    }
    if (!is_identifier(symbol) || (es != 4 && es != 8)) {
        return AEF_ERR_RANGE;
    }
    st = aef_model_check(m);
    if (st == AEF_OK) {
        st = crc_as(m, es, &crc);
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
    write_source(c.fp, m, symbol, es, crc);
    write_header(h.fp, m, symbol);
    st = aef_afile_commit(&c);
    if (st != AEF_OK) {
        aef_afile_abort(&h);
        return st;
    }
    return aef_afile_commit(&h);
}

aef_status_t aef_table_write_c(const aef_model_t *m, const char *symbol,
                               const char *c_path, const char *h_path)
{
    return aef_table_write_c_as(m, 8, symbol, c_path, h_path);
}
