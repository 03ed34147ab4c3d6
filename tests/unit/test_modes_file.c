/* Tests of the binary modes file (src/io/modes_file.c): exact round trip,
 * and every kind of damage rejected with its status. */
#include "aef_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "aefin/rt/model.h"
#include "aefin/io/modes_file.h"

static double xyz[6] = {0, 0, 0, 1, 0.5, -0.25};
static double freq[2] = {12.5, 47.0};
static double mg[4] = {1.0, -0.1, -0.1, 0.9};
static double kg[4] = {6000.0, 0.0, 0.0, 87000.0};
static double phi[2] = {0.3, -0.01};
static double shape[24];

static void sample(aef_modes_file_t *m)
{
    unsigned i;
    for (i = 0; i < 24; ++i) {
        shape[i] = sin(1.0 + i) / 3.0;
    }
    m->nnode = 2;
    m->nm = 2;
    m->root_dof = 10;
    m->fm_inertia = 1.5;
    m->xyz = xyz;
    m->freq = freq;
    m->Mg = mg;
    m->Kg = kg;
    m->phi_r = phi;
    m->shape = shape;
}

static long file_size(const char *p)
{
    FILE *fp = fopen(p, "rb");
    long n;
    assert_non_null(fp);
    fseek(fp, 0, SEEK_END);
    n = ftell(fp);
    fclose(fp);
    return n;
}

static void patch(const char *p, long off, unsigned char x)
{
    FILE *fp = fopen(p, "r+b");
    int c;
    assert_non_null(fp);
    fseek(fp, off, SEEK_SET);
    c = fgetc(fp);
    fseek(fp, off, SEEK_SET);
    fputc((c ^ x) & 0xFF, fp);
    fclose(fp);
}

static void test_round_trip_and_damage(void **state)
{
    char p[] = "/tmp/aef_modes_XXXXXX";
    aef_modes_file_t m, r;
    int fd = mkstemp(p);
    long n;
    (void)state;
    assert_true(fd >= 0);
    close(fd);
    sample(&m);
    assert_int_equal(aef_modes_write(p, &m), AEF_OK);
    assert_int_equal(aef_modes_read(p, &r, NULL, 0), AEF_OK);
    assert_int_equal(r.nnode, 2);
    assert_int_equal(r.nm, 2);
    assert_int_equal(r.root_dof, 10);
    assert_memory_equal(r.xyz, xyz, sizeof xyz);
    assert_memory_equal(r.freq, freq, sizeof freq);
    assert_memory_equal(r.Mg, mg, sizeof mg);
    assert_memory_equal(r.Kg, kg, sizeof kg);
    assert_memory_equal(r.phi_r, phi, sizeof phi);
    assert_memory_equal(r.shape, shape, sizeof shape);
    aef_modes_file_free(&r);
    n = file_size(p);
    patch(p, 100, 0x10); /* a data bit */
    assert_int_equal(aef_modes_read(p, &r, NULL, 0), AEF_ERR_CRC);
    patch(p, 100, 0x10);
    patch(p, 0, 0x01);
    assert_int_equal(aef_modes_read(p, &r, NULL, 0), AEF_ERR_MAGIC);
    patch(p, 0, 0x01);
    patch(p, 8, 0x02);
    assert_int_equal(aef_modes_read(p, &r, NULL, 0), AEF_ERR_VERSION);
    patch(p, 8, 0x02);
    patch(p, 16, 0x01); /* nnode */
    assert_int_equal(aef_modes_read(p, &r, NULL, 0), AEF_ERR_TRUNCATED);
    patch(p, 16, 0x01);
    assert_int_equal(truncate(p, n - 1), 0);
    assert_int_equal(aef_modes_read(p, &r, NULL, 0), AEF_ERR_TRUNCATED);
    assert_null(r.shape);
    unlink(p);
    assert_int_equal(aef_modes_read("/nonexistent/x.bin", &r, NULL, 0), AEF_ERR_IO);
    /* valid CRCs over impossible contents: refused, the field named */
    {
        char why[160];
        double f0 = freq[0], m00 = mg[0];
        sample(&m);
        m.fm_inertia = -1.0;
        assert_int_equal(aef_modes_write(p, &m), AEF_OK);
        assert_int_equal(aef_modes_read(p, &r, why, sizeof why), AEF_ERR_RANGE);
        assert_non_null(strstr(why, "fm_inertia: -1 kg m^2, negative"));
        sample(&m);
        m.root_dof = 12;
        assert_int_equal(aef_modes_write(p, &m), AEF_OK);
        assert_int_equal(aef_modes_read(p, &r, why, sizeof why), AEF_ERR_RANGE);
        assert_non_null(strstr(why, "root_dof: 12, beyond the 12 DOFs of its 2 nodes"));
        sample(&m);
        freq[0] = -3.0;
        assert_int_equal(aef_modes_write(p, &m), AEF_OK);
        freq[0] = f0;
        assert_int_equal(aef_modes_read(p, &r, why, sizeof why), AEF_ERR_RANGE);
        assert_non_null(strstr(why, "freq[0]: -3 Hz, negative"));
        freq[0] = -1e-4; /* a rigid mode's roundoff (f^2 1e-8 / 2209 of the largest): kept */
        assert_int_equal(aef_modes_write(p, &m), AEF_OK);
        freq[0] = f0;
        assert_int_equal(aef_modes_read(p, &r, why, sizeof why), AEF_OK);
        aef_modes_file_free(&r);
        mg[0] = 0.0;
        assert_int_equal(aef_modes_write(p, &m), AEF_OK);
        mg[0] = m00;
        assert_int_equal(aef_modes_read(p, &r, why, sizeof why), AEF_ERR_RANGE);
        assert_non_null(strstr(why, "Mg[0][0]: 0, a generalized mass not > 0"));
        /* the reserved word, with the CRC made to match again */
        assert_int_equal(aef_modes_write(p, &m), AEF_OK);
        patch(p, 28, 0x01);
        {
            FILE *fp = fopen(p, "r+b");
            const long size = file_size(p);
            unsigned char *b = malloc((size_t)size);
            uint32_t crc;
            assert_non_null(fp);
            assert_non_null(b);
            assert_int_equal(fread(b, 1, (size_t)size, fp), (size_t)size);
            crc = aef_crc32(0, b, (size_t)size - 4);
            fseek(fp, size - 4, SEEK_SET);
            fwrite(&crc, sizeof crc, 1, fp);
            fclose(fp);
            free(b);
        }
        assert_int_equal(aef_modes_read(p, &r, why, sizeof why), AEF_ERR_RANGE);
        assert_non_null(strstr(why, "reserved word: 1, not 0"));
        unlink(p);
    }
    m.nm = 0;
    assert_int_equal(aef_modes_write(p, &m), AEF_ERR_RANGE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_round_trip_and_damage),
    };
    return cmocka_run_group_tests_name("modes_file", tests, NULL, NULL);
}
