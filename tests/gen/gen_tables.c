/*
 * Build-time generator of the test tables: the typical section with pitch
 * freeplay (Lee, Price & Wong case, half-gap 0.01 rad) written as C source
 * and as a blob by the offline table writers, for the double runtime and
 * for the float one (-DAEF_REAL_FLOAT: every number rounded to float).
 * test_model compiles the C source and compares it with the blob; the
 * embedded test image flies it; test_f32_accuracy flies the float one.
 *
 *   gen_tables OUTDIR
 * writes OUTDIR/section_fp.{c,h,blob} (symbol aef_table_section_fp) and
 * OUTDIR/section_fp_f32.{c,h,blob} (symbol aef_table_section_fp_f32).
 */
#include <stdio.h>
#include <string.h>

#include "aefin/io/table.h"
#include "aefin/aero/typical_section.h"

int main(int argc, char **argv)
{
    static aef_section_t sec;
    aef_section_params_t p;
    char c_path[512], h_path[512], b_path[512];
    /* the two real types: element size, file name and symbol suffix */
    static const struct {
        unsigned es;
        const char *suffix;
    } types[] = {{8u, ""}, {4u, "_f32"}};
    char symbol[64];
    aef_status_t st;
    unsigned i;
    if (argc != 2) {
        fprintf(stderr, "usage: gen_tables OUTDIR\n");
        return 2;
    }
    aef_section_params_default(&p);
    p.freeplay = 0.01;
    st = aef_section_build(&p, &sec);
    if (st != AEF_OK) {
        fprintf(stderr, "gen_tables: section: %s\n", aef_status_str(st));
        return 1;
    }
    /* A recognisable provenance pattern (the real tables tool hashes its
     * input files). */
    for (i = 0; i < AEF_INPUT_HASH_LEN; ++i) {
        sec.model.input_hash[i] = (unsigned char)(0xA0u + i);
    }
    st = aef_model_seal(&sec.model);
    if (st != AEF_OK) {
        fprintf(stderr, "gen_tables: seal: %s\n", aef_status_str(st));
        return 1;
    }
    for (i = 0; i < sizeof types / sizeof types[0] && st == AEF_OK; ++i) {
        snprintf(c_path, sizeof c_path, "%s/section_fp%s.c", argv[1], types[i].suffix);
        snprintf(h_path, sizeof h_path, "%s/section_fp%s.h", argv[1], types[i].suffix);
        snprintf(b_path, sizeof b_path, "%s/section_fp%s.blob", argv[1], types[i].suffix);
        snprintf(symbol, sizeof symbol, "aef_table_section_fp%s", types[i].suffix);
        st = aef_table_write_c_as(&sec.model, types[i].es, symbol, c_path, h_path);
        if (st == AEF_OK) {
            st = aef_table_write_blob_as(&sec.model, types[i].es, b_path);
        }
    }
    if (st != AEF_OK) {
        fprintf(stderr, "gen_tables: %s\n", aef_status_str(st));
        return 1;
    }
    return 0;
}
