/*
 * Tests of the model tables (src/rt/model.c, src/rt/crc32.c) and their
 * writers (src/io/table_write.c): exact round trips C source <-> blob <->
 * model, rejection of every corruption with its own status, the model's
 * crc (sealing, C source against blob, every altered bit of a C table) and
 * the provenance check.
 *
 * Argument (from test_model.args): the blob written at build time next to
 * the C source compiled into this program (tests/gen/gen_tables.c).
 */
#include "aef_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/rt/model.h"
#include "aefin/io/table.h"
#include "aefin/aero/typical_section.h"
#include "section_case.h"
#include "section_fp.h"

static const char *blob_path;

static aef_section_t sec;

static void build_section(double freeplay)
{
    aef_test_section(&sec, freeplay);
}

static void refresh_crc(unsigned char *b, size_t len)
{
    uint32_t crc = aef_crc32(0, b, 24);
    crc = aef_crc32(crc, b + 28, len - 28);
    memcpy(b + 24, &crc, 4);
}

static void put_u32(unsigned char *b, size_t off, uint32_t v)
{
    memcpy(b + off, &v, 4);
}

static void put_f64(unsigned char *b, size_t off, double v)
{
    memcpy(b + off, &v, 8);
}

static uint32_t section_offset(const unsigned char *b, unsigned s)
{
    uint32_t v;
    memcpy(&v, b + AEF_BLOB_OFF_SECTIONS + 8 * s, 4);
    return v;
}

/* Two models hold the same numbers, bit for bit. */
static void assert_same_model(const aef_model_t *a, const aef_model_t *b)
{
    unsigned s;
    assert_int_equal(a->nm, b->nm);
    assert_int_equal(a->na, b->na);
    assert_int_equal(a->nl, b->nl);
    assert_int_equal(a->nj, b->nj);
    assert_int_equal(a->nu, b->nu);
    assert_int_equal(a->n_lco, b->n_lco);
    assert_memory_equal(&a->b_ref, &b->b_ref, sizeof(double));
    assert_memory_equal(&a->mach, &b->mach, sizeof(double));
    assert_memory_equal(&a->k_min, &b->k_min, sizeof(double));
    assert_memory_equal(&a->k_max, &b->k_max, sizeof(double));
    assert_memory_equal(a->tool_version, b->tool_version, AEF_TOOL_VERSION_LEN);
    assert_memory_equal(a->input_hash, b->input_hash, AEF_INPUT_HASH_LEN);
    assert_int_equal(a->crc, b->crc);
    for (s = 0; s < AEF_BLOB_NSECTIONS; ++s) {
        size_t n = aef_model_section_count(a, (aef_blob_section_t)s);
        assert_int_equal(n, aef_model_section_count(b, (aef_blob_section_t)s));
        if (n > 0) {
            assert_memory_equal(aef_model_section(a, (aef_blob_section_t)s),
                                aef_model_section(b, (aef_blob_section_t)s),
                                n * sizeof(double));
        }
    }
}

static void test_crc32_vectors(void **state)
{
    (void)state;
    /* the standard check value of CRC-32/ISO-HDLC */
    assert_int_equal(aef_crc32(0, "123456789", 9), 0xCBF43926u);
    assert_int_equal(aef_crc32(0, "", 0), 0u);
    /* chaining equals one pass */
    assert_int_equal(aef_crc32(aef_crc32(0, "1234", 4), "56789", 5),
                     0xCBF43926u);
}

static void test_blob_round_trip(void **state)
{
    void *blob, *again;
    size_t len, len2;
    aef_model_t view;
    (void)state;
    build_section(0.01);
    assert_int_equal(aef_table_blob(&sec.model, &blob, &len), AEF_OK);
    assert_int_equal(aef_model_from_blob(blob, len, &view), AEF_OK);
    assert_same_model(&view, &sec.model);
    /* the view points into the blob: no copy */
    assert_true((const unsigned char *)view.M >= (const unsigned char *)blob);
    assert_true((const unsigned char *)view.M < (const unsigned char *)blob + len);
    assert_int_equal(aef_table_blob(&view, &again, &len2), AEF_OK);
    assert_int_equal(len, len2);
    assert_memory_equal(blob, again, len);
    free(blob);
    free(again);
}

static void test_c_source_round_trip(void **state)
{
    FILE *fp;
    unsigned char *file;
    void *blob;
    size_t len, flen;
    aef_model_t view;
    (void)state;
    /* the compiled C table is valid and equals the blob written with it */
    assert_int_equal(aef_model_check(&aef_table_section_fp), AEF_OK);
    fp = fopen(blob_path, "rb");
    assert_non_null(fp);
    fseek(fp, 0, SEEK_END);
    flen = (size_t)ftell(fp);
    fseek(fp, 0, SEEK_SET);
    file = malloc(flen);
    assert_non_null(file);
    assert_int_equal(fread(file, 1, flen, fp), flen);
    fclose(fp);
    assert_int_equal(aef_model_from_blob(file, flen, &view), AEF_OK);
    assert_same_model(&view, &aef_table_section_fp);
    /* and serializing the C table gives the file's bytes */
    assert_int_equal(aef_table_blob(&aef_table_section_fp, &blob, &len), AEF_OK);
    assert_int_equal(len, flen);
    assert_memory_equal(blob, file, len);
    /* and it is the section the builder makes */
    build_section(0.01);
    memcpy(sec.model.input_hash, view.input_hash, AEF_INPUT_HASH_LEN);
    assert_int_equal(aef_model_seal(&sec.model), AEF_OK);
    assert_same_model(&view, &sec.model);
    free(blob);
    free(file);
}

/* The status a blob with bit `bit` flipped must give. */
static aef_status_t expected_for_flip(size_t bit)
{
    size_t byte = bit / 8;
    if (byte < 8) return AEF_ERR_MAGIC;
    if (byte < 12) return AEF_ERR_VERSION;
    if (byte < 16) return AEF_ERR_BYTEORDER;
    if (byte < 20) return AEF_ERR_LAYOUT;    /* header size */
    if (byte < 24) return AEF_ERR_TRUNCATED; /* total size != length */
    return AEF_ERR_CRC;                      /* everything else, CRC too */
}

static void test_every_bit_flip(void **state)
{
    unsigned char *blob;
    size_t len, bit;
    aef_model_t view, untouched;
    (void)state;
    build_section(0.01);
    assert_int_equal(aef_table_blob(&sec.model, (void **)&blob, &len), AEF_OK);
    memset(&untouched, 0x5A, sizeof untouched);
    for (bit = 0; bit < 8 * len; ++bit) {
        aef_status_t st;
        view = untouched;
        blob[bit / 8] ^= (unsigned char)(1u << (bit % 8));
        st = aef_model_from_blob(blob, len, &view);
        blob[bit / 8] ^= (unsigned char)(1u << (bit % 8));
        if (st != expected_for_flip(bit)) {
            print_error("bit %lu (byte %lu): %s, expected %s\n",
                        (unsigned long)bit, (unsigned long)(bit / 8),
                        aef_status_str(st),
                        aef_status_str(expected_for_flip(bit)));
            fail();
        }
        assert_memory_equal(&view, &untouched, sizeof view);
    }
    assert_int_equal(aef_model_from_blob(blob, len, &view), AEF_OK);
    free(blob);
}

static void test_every_truncation(void **state)
{
    unsigned char *blob, *longer;
    size_t len, n;
    aef_model_t view;
    (void)state;
    build_section(0.01);
    assert_int_equal(aef_table_blob(&sec.model, (void **)&blob, &len), AEF_OK);
    for (n = 0; n < len; ++n) {
        assert_int_equal(aef_model_from_blob(blob, n, &view), AEF_ERR_TRUNCATED);
    }
    /* trailing bytes are not silently accepted either */
    longer = calloc(1, len + 8);
    assert_non_null(longer);
    memcpy(longer, blob, len);
    assert_int_equal(aef_model_from_blob(longer, len + 8, &view),
                     AEF_ERR_TRUNCATED);
    free(longer);
    free(blob);
}

/* Apply a patch (then fix the CRC) and expect a status. */
typedef void (*patch_fn)(unsigned char *b, size_t len);

static void expect_patched(patch_fn patch, aef_status_t want)
{
    unsigned char *blob;
    size_t len;
    aef_model_t view;
    assert_int_equal(aef_table_blob(&sec.model, (void **)&blob, &len), AEF_OK);
    patch(blob, len);
    refresh_crc(blob, len);
    assert_int_equal(aef_model_from_blob(blob, len, &view), want);
    free(blob);
}

static void p_nm_big(unsigned char *b, size_t len)
{
    (void)len;
    put_u32(b, AEF_BLOB_OFF_DIMS, AEF_MAX_MODES + 1);
}
static void p_nj_big(unsigned char *b, size_t len)
{
    (void)len;
    put_u32(b, AEF_BLOB_OFF_DIMS + 12, AEF_MAX_JOINTS + 1);
}
static void p_nl_big(unsigned char *b, size_t len)
{
    (void)len;
    put_u32(b, AEF_BLOB_OFF_DIMS + 8, AEF_MAX_LAGS + 1);
}
static void p_lco_one(unsigned char *b, size_t len)
{
    (void)len;
    put_u32(b, AEF_BLOB_OFF_DIMS + 20, 1);
}
static void p_nm_huge(unsigned char *b, size_t len)
{
    (void)len;
    put_u32(b, AEF_BLOB_OFF_DIMS, 0xFFFFFFFFu);
}
/* the float flag on a double runtime's blob: made for the other type;
 * an unknown flag: a layout this runtime does not know */
static void p_flags(unsigned char *b, size_t len)
{
    (void)len;
    put_u32(b, 28, AEF_BLOB_FLAG_FLOAT);
}
static void p_flags_unknown(unsigned char *b, size_t len) { (void)len; put_u32(b, 28, 2); }
static void p_misalign(unsigned char *b, size_t len)
{
    (void)len;
    put_u32(b, AEF_BLOB_OFF_SECTIONS + 8 * AEF_SEC_K, section_offset(b, AEF_SEC_K) + 4);
}
static void p_overlap(unsigned char *b, size_t len)
{
    (void)len;
    put_u32(b, AEF_BLOB_OFF_SECTIONS + 8 * AEF_SEC_K, section_offset(b, AEF_SEC_C));
}
static void p_past_end(unsigned char *b, size_t len)
{
    put_u32(b, AEF_BLOB_OFF_SECTIONS + 8 * AEF_SEC_R, (uint32_t)len);
}
static void p_count(unsigned char *b, size_t len)
{
    (void)len;
    put_u32(b, AEF_BLOB_OFF_SECTIONS + 8 * AEF_SEC_M + 4, 3);
}
static void p_nan(unsigned char *b, size_t len)
{
    (void)len;
    put_f64(b, section_offset(b, AEF_SEC_K), (double)NAN);
}
static void p_asym(unsigned char *b, size_t len)
{
    (void)len;
    put_f64(b, section_offset(b, AEF_SEC_M) + 8, 1.5); /* M[0][1] only */
}
static void p_not_pd(unsigned char *b, size_t len)
{
    (void)len;
    put_f64(b, section_offset(b, AEF_SEC_M), -1.0);
}
static void p_pos_root(unsigned char *b, size_t len)
{
    (void)len;
    put_f64(b, section_offset(b, AEF_SEC_R), 0.1);
}
static void p_zero_k(unsigned char *b, size_t len)
{
    (void)len;
    put_f64(b, section_offset(b, AEF_SEC_JOINT_K), 0.0);
}
static void p_bref(unsigned char *b, size_t len)
{
    (void)len;
    put_f64(b, AEF_BLOB_OFF_SCALARS, 0.0);
}
static void p_mach(unsigned char *b, size_t len)
{
    (void)len;
    put_f64(b, AEF_BLOB_OFF_SCALARS + 8, 1.0);
}
static void p_tool(unsigned char *b, size_t len)
{
    (void)len;
    memset(b + AEF_BLOB_OFF_TOOL, 'x', 16);
}

static void p_ny_big(unsigned char *b, size_t len)
{
    (void)len;
    put_u32(b, AEF_BLOB_OFF_DIMS + 24, AEF_MAX_SENSORS + 1);
}
static void p_reserved(unsigned char *b, size_t len)
{
    (void)len;
    put_u32(b, AEF_BLOB_OFF_DIMS + 28, 1);
}
/* a blob of the format before (2): refused by its version, whatever follows */
static void p_format2(unsigned char *b, size_t len) { (void)len; put_u32(b, 8, 2); }

static void test_patched_blobs(void **state)
{
    (void)state;
    build_section(0.01);
    expect_patched(p_nm_big, AEF_ERR_DIM);
    expect_patched(p_nj_big, AEF_ERR_DIM);
    expect_patched(p_nl_big, AEF_ERR_DIM);
    expect_patched(p_lco_one, AEF_ERR_DIM);
    expect_patched(p_nm_huge, AEF_ERR_DIM);
    expect_patched(p_ny_big, AEF_ERR_DIM);
    expect_patched(p_reserved, AEF_ERR_LAYOUT);
    expect_patched(p_format2, AEF_ERR_VERSION);
    expect_patched(p_flags, AEF_ERR_REAL);
    expect_patched(p_flags_unknown, AEF_ERR_LAYOUT);
    expect_patched(p_misalign, AEF_ERR_LAYOUT);
    expect_patched(p_overlap, AEF_ERR_LAYOUT);
    expect_patched(p_past_end, AEF_ERR_LAYOUT);
    expect_patched(p_count, AEF_ERR_LAYOUT);
    expect_patched(p_nan, AEF_ERR_NONFINITE);
    expect_patched(p_asym, AEF_ERR_ASYMMETRIC);
    expect_patched(p_not_pd, AEF_ERR_NOT_PD);
    expect_patched(p_pos_root, AEF_ERR_RANGE);
    expect_patched(p_zero_k, AEF_ERR_RANGE);
    expect_patched(p_bref, AEF_ERR_RANGE);
    expect_patched(p_mach, AEF_ERR_RANGE);
    expect_patched(p_tool, AEF_ERR_RANGE);
}

static void test_alignment_and_args(void **state)
{
    unsigned char *blob, *shifted;
    size_t len;
    aef_model_t view;
    (void)state;
    build_section(-1.0);
    assert_int_equal(aef_table_blob(&sec.model, (void **)&blob, &len), AEF_OK);
    shifted = malloc(len + 8);
    assert_non_null(shifted);
    memcpy(shifted + 4, blob, len);
    assert_int_equal(aef_model_from_blob(shifted + 4, len, &view), AEF_ERR_ALIGN);
    memcpy(shifted + 8, blob, len);
    assert_int_equal(aef_model_from_blob(shifted + 8, len, &view), AEF_OK);
    assert_int_equal(view.nj, 0);
    assert_null(view.joint_c); /* empty sections are NULL */
    assert_int_equal(aef_model_from_blob(NULL, len, &view), AEF_ERR_NULL);
    assert_int_equal(aef_model_from_blob(blob, len, NULL), AEF_ERR_NULL);
    assert_int_equal(aef_model_check(NULL), AEF_ERR_NULL);
    free(shifted);
    free(blob);
}

static void test_writers_validate(void **state)
{
    void *blob = NULL;
    size_t len = 0;
    (void)state;
    build_section(0.01);
    sec.K[1] = 7.0; /* asymmetric, and changed after sealing */
    assert_int_equal(aef_table_blob(&sec.model, &blob, &len), AEF_ERR_CRC);
    assert_null(blob);
    assert_int_equal(aef_model_seal(&sec.model), AEF_ERR_ASYMMETRIC);
    assert_int_equal(aef_table_blob(&sec.model, &blob, &len), AEF_ERR_ASYMMETRIC);
    assert_null(blob);
    assert_int_equal(aef_table_write_c(&sec.model, "ok_name", "/tmp/aef_never.c",
                                       "/tmp/aef_never.h"),
                     AEF_ERR_ASYMMETRIC);
    sec.K[1] = 0.0;
    assert_int_equal(aef_model_seal(&sec.model), AEF_OK);
    assert_int_equal(aef_table_write_c(&sec.model, "1bad", "/tmp/aef_never.c",
                                       "/tmp/aef_never.h"),
                     AEF_ERR_RANGE);
}

/* The C table in writable memory (its numbers in a blob, viewed: the view's
 * crc is the C table's, asserted): every bit of its arrays altered after sealing, and
 * every byte of its provenance, a dimension, a scalar and the crc itself,
 * make aef_model_check say AEF_ERR_CRC. */
static void test_c_table_altered(void **state)
{
    const aef_model_t *c = &aef_table_section_fp;
    unsigned char *blob;
    size_t len, bit, byte;
    aef_model_t m;
    (void)state;
    assert_int_equal(aef_table_blob(c, (void **)&blob, &len), AEF_OK);
    assert_int_equal(aef_model_from_blob(blob, len, &m), AEF_OK);
    assert_same_model(&m, c);
    assert_int_equal(aef_model_check(&m), AEF_OK);
    /* the arrays are the blob's bytes [320, len), viewed in place */
    for (bit = 8 * AEF_BLOB_HEADER_SIZE; bit < 8 * len; ++bit) {
        aef_status_t st;
        blob[bit / 8] ^= (unsigned char)(1u << (bit % 8));
        st = aef_model_check(&m);
        blob[bit / 8] ^= (unsigned char)(1u << (bit % 8));
        if (st != AEF_ERR_CRC) {
            print_error("array byte %lu bit %lu: %s\n",
                        (unsigned long)(bit / 8 - AEF_BLOB_HEADER_SIZE),
                        (unsigned long)(bit % 8), aef_status_str(st));
            fail();
        }
    }
    assert_int_equal(aef_model_check(&m), AEF_OK);
    /* the dimensions, scalars, provenance and the crc itself are covered */
    for (byte = 0; byte < AEF_TOOL_VERSION_LEN; ++byte) {
        aef_model_t alt = m;
        alt.tool_version[byte] = (char)(alt.tool_version[byte] ^ 0x20);
        assert_int_equal(aef_model_check(&alt), AEF_ERR_CRC);
    }
    for (byte = 0; byte < AEF_INPUT_HASH_LEN; ++byte) {
        aef_model_t alt = m;
        alt.input_hash[byte] ^= 1u;
        assert_int_equal(aef_model_check(&alt), AEF_ERR_CRC);
    }
    {
        aef_model_t alt = m;
        alt.nu = 1; /* B's first column still read: only the crc tells */
        assert_int_equal(aef_model_check(&alt), AEF_ERR_CRC);
        alt = m;
        alt.k_max = nextafter(m.k_max, 0.0);
        assert_int_equal(aef_model_check(&alt), AEF_ERR_CRC);
        alt = m;
        alt.crc ^= 0x80000000u;
        assert_int_equal(aef_model_check(&alt), AEF_ERR_CRC);
    }
    free(blob);
}

/* The documented definition: the view's crc is the CRC-32 of the blob's
 * bytes [32, 144) and [320, total); the C table's is the same number. */
static void test_crc_definition(void **state)
{
    unsigned char *blob;
    size_t len;
    aef_model_t view;
    uint32_t crc;
    (void)state;
    assert_int_equal(aef_table_blob(&aef_table_section_fp, (void **)&blob, &len),
                     AEF_OK);
    assert_int_equal(aef_model_from_blob(blob, len, &view), AEF_OK);
    assert_int_equal(AEF_BLOB_OFF_DIMS, 32);
    assert_int_equal(AEF_BLOB_OFF_SECTIONS, 144);
    assert_int_equal(AEF_BLOB_HEADER_SIZE, AEF_BLOB_OFF_SECTIONS + 8 * AEF_BLOB_NSECTIONS);
    crc = aef_crc32(0, blob + 32, 144 - 32);
    crc = aef_crc32(crc, blob + AEF_BLOB_HEADER_SIZE, len - AEF_BLOB_HEADER_SIZE);
    assert_int_equal(view.crc, crc);
    assert_int_equal(aef_table_section_fp.crc, crc);
    free(blob);
}

static void test_seal(void **state)
{
    aef_model_t m;
    (void)state;
    assert_int_equal(aef_model_seal(NULL), AEF_ERR_NULL);
    build_section(0.01);
    m = sec.model;
    /* a changed number is seen, sealing again accepts it */
    sec.C[0] = 1e-3;
    assert_int_equal(aef_model_check(&sec.model), AEF_ERR_CRC);
    assert_int_equal(aef_model_seal(&sec.model), AEF_OK);
    assert_true(sec.model.crc != m.crc);
    sec.C[0] = 0.0;
    assert_int_equal(aef_model_seal(&sec.model), AEF_OK);
    assert_int_equal(sec.model.crc, m.crc);
    /* a model it cannot read is not sealed */
    m.crc = 0x12345678u;
    m.nm = AEF_MAX_MODES + 1;
    assert_int_equal(aef_model_seal(&m), AEF_ERR_DIM);
    assert_int_equal(m.crc, 0x12345678u);
    m.nm = sec.model.nm;
    m.A1 = NULL;
    assert_int_equal(aef_model_seal(&m), AEF_ERR_NULL);
    assert_int_equal(m.crc, 0x12345678u);
    /* the seal returns the check's verdict, with the crc stored */
    m = sec.model;
    sec.R[0] = 0.5; /* an unstable lag root */
    assert_int_equal(aef_model_seal(&m), AEF_ERR_RANGE);
    assert_int_equal(aef_model_check(&m), AEF_ERR_RANGE);
}

/* A blob of an earlier format (1 or 2) is refused by its version. */
static void p_format1(unsigned char *b, size_t len) { (void)len; put_u32(b, 8, 1); }

static void test_old_format(void **state)
{
    (void)state;
    assert_int_equal(AEF_TABLE_FORMAT, 3);
    build_section(0.01);
    expect_patched(p_format1, AEF_ERR_VERSION);
    expect_patched(p_format2, AEF_ERR_VERSION);
    assert_non_null(strstr(aef_status_str(AEF_ERR_VERSION), "regenerate"));
}

/* A float table (aefin tables --real float) on this double runtime: the
 * blob is refused as made for the other type; its layout holds 4-byte
 * elements, every number the nearest float of the double table's. */
static void test_float_blob_refused(void **state)
{
    void *b8, *b4;
    size_t l8, l4, k;
    float f;
    double d;
    (void)state;
    build_section(0.01);
    assert_int_equal(aef_table_blob_as(&sec.model, 8, &b8, &l8), AEF_OK);
    assert_int_equal(aef_table_blob_as(&sec.model, 4, &b4, &l4), AEF_OK);
    assert_int_equal(aef_table_blob_as(&sec.model, 2, &b4, &l4), AEF_ERR_RANGE);
    assert_int_equal(l8 - AEF_BLOB_HEADER_SIZE, 2 * (l4 - AEF_BLOB_HEADER_SIZE));
    for (k = 0; k < (l4 - AEF_BLOB_HEADER_SIZE) / 4; ++k) {
        memcpy(&f, (unsigned char *)b4 + AEF_BLOB_HEADER_SIZE + 4 * k, 4);
        memcpy(&d, (unsigned char *)b8 + AEF_BLOB_HEADER_SIZE + 8 * k, 8);
        assert_true(f == (float)d);
    }
    {
        aef_model_t view;
        assert_int_equal(aef_model_from_blob(b4, l4, &view), AEF_ERR_REAL);
        assert_int_equal(aef_model_from_blob(b8, l8, &view), AEF_OK);
    }
    assert_non_null(strstr(aef_status_str(AEF_ERR_REAL), "--real"));
    free(b8);
    free(b4);
}

static void test_provenance(void **state)
{
    const aef_model_t *m = &aef_table_section_fp;
    unsigned char hash[AEF_INPUT_HASH_LEN];
    char version[AEF_TOOL_VERSION_LEN + 1];
    aef_model_t odd;
    unsigned i;
    (void)state;
    memcpy(hash, m->input_hash, sizeof hash);
    strcpy(version, m->tool_version);
    assert_true(strlen(version) > 1 && strlen(version) < AEF_TOOL_VERSION_LEN - 1);
    assert_int_equal(aef_model_provenance(m, version, hash), AEF_OK);
    assert_int_equal(aef_model_provenance(m, NULL, hash), AEF_OK);
    assert_int_equal(aef_model_provenance(m, version, NULL), AEF_OK);
    assert_int_equal(aef_model_provenance(m, NULL, NULL), AEF_OK);
    assert_int_equal(aef_model_provenance(NULL, version, hash), AEF_ERR_NULL);
    /* every hash byte counts */
    for (i = 0; i < AEF_INPUT_HASH_LEN; ++i) {
        hash[i] ^= 0x01;
        assert_int_equal(aef_model_provenance(m, NULL, hash), AEF_ERR_PROVENANCE);
        assert_int_equal(aef_model_provenance(m, version, hash), AEF_ERR_PROVENANCE);
        hash[i] ^= 0x01;
    }
    /* versions: another, a prefix, a longer one, and the empty one */
    version[0] ^= 0x01;
    assert_int_equal(aef_model_provenance(m, version, NULL), AEF_ERR_PROVENANCE);
    version[0] ^= 0x01;
    version[strlen(version) - 1] = '\0';
    assert_int_equal(aef_model_provenance(m, version, NULL), AEF_ERR_PROVENANCE);
    strcpy(version, m->tool_version);
    strcat(version, "1");
    assert_int_equal(aef_model_provenance(m, version, NULL), AEF_ERR_PROVENANCE);
    assert_int_equal(aef_model_provenance(m, "", NULL), AEF_ERR_PROVENANCE);
    /* a table whose version fills its field without a NUL never matches a
     * string, even one starting with those 16 characters */
    odd = *m;
    memset(odd.tool_version, 'x', AEF_TOOL_VERSION_LEN);
    memset(version, 'x', AEF_TOOL_VERSION_LEN);
    version[AEF_TOOL_VERSION_LEN] = '\0';
    assert_int_equal(aef_model_provenance(&odd, version, NULL), AEF_ERR_PROVENANCE);
    /* the longest version that fits (15 characters) matches itself */
    memset(odd.tool_version, 0, AEF_TOOL_VERSION_LEN);
    memset(odd.tool_version, 'y', AEF_TOOL_VERSION_LEN - 1);
    memset(version, 0, sizeof version);
    memset(version, 'y', AEF_TOOL_VERSION_LEN - 1);
    assert_int_equal(aef_model_provenance(&odd, version, NULL), AEF_OK);
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_crc32_vectors),
        cmocka_unit_test(test_blob_round_trip),
        cmocka_unit_test(test_c_source_round_trip),
        cmocka_unit_test(test_every_bit_flip),
        cmocka_unit_test(test_every_truncation),
        cmocka_unit_test(test_patched_blobs),
        cmocka_unit_test(test_alignment_and_args),
        cmocka_unit_test(test_writers_validate),
        cmocka_unit_test(test_c_table_altered),
        cmocka_unit_test(test_crc_definition),
        cmocka_unit_test(test_seal),
        cmocka_unit_test(test_old_format),
        cmocka_unit_test(test_provenance),
        cmocka_unit_test(test_float_blob_refused),
    };
    if (argc != 2) {
        fprintf(stderr, "usage: %s SECTION_FP.blob\n", argv[0]);
        return 2;
    }
    blob_path = argv[1];
    return cmocka_run_group_tests_name("model", tests, NULL, NULL);
}
