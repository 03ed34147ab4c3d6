/*
 * Build-time generator of the test tables: the typical section with pitch
 * freeplay (Lee, Price & Wong case, half-gap 0.01 rad) written as C source
 * and as a blob by the offline table writers. test_model compiles the C
 * source and compares it with the blob; the embedded test image flies it.
 *
 *   gen_tables OUTDIR
 * writes OUTDIR/section_fp.c, OUTDIR/section_fp.h, OUTDIR/section_fp.blob.
 */
#include <stdio.h>
#include <string.h>

#include "aefin/table.h"
#include "aefin/typical_section.h"

int main(int argc, char **argv)
{
    static aef_section_t sec;
    aef_section_params_t p;
    char c_path[512], h_path[512], b_path[512];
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
    snprintf(c_path, sizeof c_path, "%s/section_fp.c", argv[1]);
    snprintf(h_path, sizeof h_path, "%s/section_fp.h", argv[1]);
    snprintf(b_path, sizeof b_path, "%s/section_fp.blob", argv[1]);
    st = aef_table_write_c(&sec.model, "aef_table_section_fp", c_path, h_path);
    if (st == AEF_OK) {
        st = aef_table_write_blob(&sec.model, b_path);
    }
    if (st != AEF_OK) {
        fprintf(stderr, "gen_tables: %s\n", aef_status_str(st));
        return 1;
    }
    return 0;
}
