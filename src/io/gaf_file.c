/* aefin offline: GAF files (aefin/gaf_file.h). */
#include "aefin/gaf_file.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/afile.h"
#include "aefin/csv.h"
#include "aefin/rt/model.h"

#define HEADER 40u /* 8 + 4 x 4 + 2 x 8 */

static aef_status_t write_bin(const char *path, const aef_gaf_file_t *g)
{
    unsigned char head[HEADER];
    const uint32_t u[4] = {1u, 0x01020304u, g->nk, g->nm};
    const size_t nq = 2 * (size_t)g->nk * g->nm * g->nm;
    uint32_t crc;
    aef_afile_t f;
    aef_status_t st;
    memcpy(head, "AEFGAF01", 8);
    memcpy(head + 8, u, sizeof u);
    memcpy(head + 24, &g->mach, 8);
    memcpy(head + 32, &g->b_ref, 8);
    st = aef_afile_open(&f, path);
    if (st != AEF_OK) {
        return st;
    }
    crc = aef_crc32(0, head, HEADER);
    crc = aef_crc32(crc, g->k, g->nk * sizeof(double));
    crc = aef_crc32(crc, g->Q, nq * sizeof(double));
    fwrite(head, 1, HEADER, f.fp);
    fwrite(g->k, sizeof(double), g->nk, f.fp);
    fwrite(g->Q, sizeof(double), nq, f.fp);
    fwrite(&crc, sizeof crc, 1, f.fp);
    return aef_afile_commit(&f);
}

static aef_status_t write_csv(const char *path, const aef_gaf_file_t *g)
{
    static const char *const names[5] = {"k", "row", "col", "re", "im"};
    static const char *const units[5] = {"-", "-", "-", "m^2", "m^2"};
    char line[160];
    aef_csv_t csv;
    unsigned q, i, j;
    aef_status_t st = aef_csv_open(&csv, path,
                                   "generalized aerodynamic forces Q(ik): force in mode row "
                                   "per dynamic pressure per unit modal coordinate col",
                                   5, names, units);
    if (st != AEF_OK) {
        return st;
    }
    snprintf(line, sizeof line,
             "mach %.17g, b_ref %.17g m; k = omega b_ref / U, time dependence e^{+i omega t}",
             g->mach, g->b_ref);
    st = aef_csv_comment(&csv, line);
    for (q = 0; q < g->nk && st == AEF_OK; ++q) {
        for (i = 0; i < g->nm && st == AEF_OK; ++i) {
            for (j = 0; j < g->nm && st == AEF_OK; ++j) {
                const double complex v = g->Q[((size_t)q * g->nm + i) * g->nm + j];
                const double row[5] = {g->k[q], i + 1.0, j + 1.0, creal(v), cimag(v)};
                st = aef_csv_row(&csv, row);
            }
        }
    }
    if (st != AEF_OK) {
        aef_csv_abort(&csv);
        return st;
    }
    return aef_csv_close(&csv);
}

aef_status_t aef_gaf_write(const char *bin_path, const char *csv_path, const aef_gaf_file_t *g)
{
    aef_status_t st = AEF_OK;
    if (g == NULL || g->k == NULL || g->Q == NULL) {
        return AEF_ERR_NULL;
    }
    if (g->nk == 0 || g->nm == 0 || g->nk > 65536u || g->nm > 65536u) {
        return AEF_ERR_RANGE;
    }
    if (bin_path != NULL) {
        st = write_bin(bin_path, g);
    }
    if (st == AEF_OK && csv_path != NULL) {
        st = write_csv(csv_path, g);
    }
    return st;
}

void aef_gaf_file_free(aef_gaf_file_t *g)
{
    if (g != NULL) {
        free(g->k);
        free(g->Q);
        memset(g, 0, sizeof *g);
    }
}

aef_status_t aef_gaf_read(const char *path, aef_gaf_file_t *g)
{
    FILE *fp;
    unsigned char *buf;
    long size;
    uint32_t u[4], crc;
    size_t nq, i;
    aef_status_t st = AEF_OK;
    if (path == NULL || g == NULL) {
        return AEF_ERR_NULL;
    }
    memset(g, 0, sizeof *g);
    fp = fopen(path, "rb");
    if (fp == NULL) {
        return AEF_ERR_IO;
    }
    if (fseek(fp, 0, SEEK_END) != 0 || (size = ftell(fp)) < 0 || fseek(fp, 0, SEEK_SET) != 0) {
        fclose(fp);
        return AEF_ERR_IO;
    }
    buf = malloc(size > 0 ? (size_t)size : 1);
    if (buf == NULL) {
        fclose(fp);
        return AEF_ERR_NOMEM;
    }
    if (fread(buf, 1, (size_t)size, fp) != (size_t)size) {
        st = AEF_ERR_IO;
    }
    fclose(fp);
    if (st == AEF_OK && (size < 8 || memcmp(buf, "AEFGAF01", 8) != 0)) {
        st = size < 8 ? AEF_ERR_TRUNCATED : AEF_ERR_MAGIC;
    }
    if (st == AEF_OK && (size_t)size < HEADER + 4) {
        st = AEF_ERR_TRUNCATED;
    }
    if (st == AEF_OK) {
        memcpy(u, buf + 8, sizeof u);
        nq = 2 * (size_t)u[2] * u[3] * u[3];
        if (u[0] != 1u) {
            st = AEF_ERR_VERSION;
        } else if (u[1] != 0x01020304u) {
            st = AEF_ERR_BYTEORDER;
        } else if (u[2] == 0 || u[3] == 0 || u[2] > 65536u || u[3] > 65536u ||
                   HEADER + 8 * (u[2] + nq) + 4 != (size_t)size) {
            st = AEF_ERR_TRUNCATED;
        }
    }
    if (st == AEF_OK) {
        memcpy(&crc, buf + size - 4, 4);
        if (crc != aef_crc32(0, buf, (size_t)size - 4)) {
            st = AEF_ERR_CRC;
        }
    }
    if (st == AEF_OK) {
        g->nk = u[2];
        g->nm = u[3];
        memcpy(&g->mach, buf + 24, 8);
        memcpy(&g->b_ref, buf + 32, 8);
        g->k = malloc(g->nk * sizeof *g->k);
        g->Q = malloc(nq / 2 * sizeof *g->Q);
        if (g->k == NULL || g->Q == NULL) {
            st = AEF_ERR_NOMEM;
        } else {
            memcpy(g->k, buf + HEADER, g->nk * sizeof *g->k);
            memcpy(g->Q, buf + HEADER + 8 * (size_t)g->nk, nq * sizeof(double));
            if (!isfinite(g->mach) || !isfinite(g->b_ref)) {
                st = AEF_ERR_NONFINITE;
            }
            for (i = 0; i < g->nk && st == AEF_OK; ++i) {
                st = isfinite(g->k[i]) ? AEF_OK : AEF_ERR_NONFINITE;
            }
            for (i = 0; i < nq / 2 && st == AEF_OK; ++i) {
                st = isfinite(creal(g->Q[i])) && isfinite(cimag(g->Q[i])) ? AEF_OK
                                                                          : AEF_ERR_NONFINITE;
            }
        }
    }
    free(buf);
    if (st != AEF_OK) {
        aef_gaf_file_free(g);
    }
    return st;
}
