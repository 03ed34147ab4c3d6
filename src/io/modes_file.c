/* aefin offline: the binary modes file (aefin/modes_file.h). */
#include "aefin/modes_file.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/afile.h"
#include "aefin/rt/model.h"

#define HEADER 40u /* 8 + 6 x 4 + 8 */

static size_t payload_doubles(unsigned nnode, unsigned nm)
{
    return 3 * (size_t)nnode + nm + 2 * (size_t)nm * nm + nm +
           (size_t)nm * 6 * nnode;
}

/* The arrays in file order, with their lengths. */
static unsigned arrays(const aef_modes_file_t *m, double **ptr[6], size_t len[6])
{
    aef_modes_file_t *mm = (aef_modes_file_t *)(uintptr_t)m; /* addresses only */
    ptr[0] = &mm->xyz;
    len[0] = 3 * (size_t)m->nnode;
    ptr[1] = &mm->freq;
    len[1] = m->nm;
    ptr[2] = &mm->Mg;
    len[2] = (size_t)m->nm * m->nm;
    ptr[3] = &mm->Kg;
    len[3] = (size_t)m->nm * m->nm;
    ptr[4] = &mm->phi_r;
    len[4] = m->nm;
    ptr[5] = &mm->shape;
    len[5] = (size_t)m->nm * 6 * m->nnode;
    return 6;
}

aef_status_t aef_modes_write(const char *path, const aef_modes_file_t *m)
{
    unsigned char head[HEADER];
    uint32_t u[6], crc;
    double **ptr[6];
    size_t len[6];
    unsigned i;
    aef_afile_t f;
    aef_status_t st;
    if (path == NULL || m == NULL) {
        return AEF_ERR_NULL;
    }
    if (m->nm == 0 || m->nnode == 0 || m->nm > (1u << 20) || m->nnode > (1u << 20)) {
        return AEF_ERR_RANGE;
    }
    arrays(m, ptr, len);
    for (i = 0; i < 6; ++i) {
        if (*ptr[i] == NULL) {
            return AEF_ERR_NULL;
        }
    }
    memcpy(head, "AEFMODES", 8);
    u[0] = 1u;
    u[1] = 0x01020304u;
    u[2] = m->nnode;
    u[3] = m->nm;
    u[4] = m->root_dof;
    u[5] = 0u;
    memcpy(head + 8, u, sizeof u);
    memcpy(head + 32, &m->fm_inertia, 8);
    st = aef_afile_open(&f, path);
    if (st != AEF_OK) {
        return st;
    }
    crc = aef_crc32(0, head, HEADER);
    fwrite(head, 1, HEADER, f.fp);
    for (i = 0; i < 6; ++i) {
        crc = aef_crc32(crc, *ptr[i], len[i] * sizeof(double));
        fwrite(*ptr[i], sizeof(double), len[i], f.fp);
    }
    fwrite(&crc, sizeof crc, 1, f.fp);
    return aef_afile_commit(&f);
}

void aef_modes_file_free(aef_modes_file_t *m)
{
    if (m != NULL) {
        free(m->xyz);
        free(m->freq);
        free(m->Mg);
        free(m->Kg);
        free(m->phi_r);
        free(m->shape);
        memset(m, 0, sizeof *m);
    }
}

aef_status_t aef_modes_read(const char *path, aef_modes_file_t *m)
{
    FILE *fp;
    unsigned char *buf = NULL;
    long size;
    uint32_t u[6], crc;
    double **ptr[6];
    size_t len[6], off, i, k;
    aef_status_t st = AEF_OK;
    if (path == NULL || m == NULL) {
        return AEF_ERR_NULL;
    }
    memset(m, 0, sizeof *m);
    fp = fopen(path, "rb");
    if (fp == NULL) {
        return AEF_ERR_IO;
    }
    if (fseek(fp, 0, SEEK_END) != 0 || (size = ftell(fp)) < 0 ||
        fseek(fp, 0, SEEK_SET) != 0) {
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
    if (st == AEF_OK && (size < 8 || memcmp(buf, "AEFMODES", 8) != 0)) {
        st = size < 8 ? AEF_ERR_TRUNCATED : AEF_ERR_MAGIC;
    }
    if (st == AEF_OK && (size_t)size < HEADER + 4) {
        st = AEF_ERR_TRUNCATED;
    }
    if (st == AEF_OK) {
        memcpy(u, buf + 8, sizeof u);
        if (u[0] != 1u) {
            st = AEF_ERR_VERSION;
        } else if (u[1] != 0x01020304u) {
            st = AEF_ERR_BYTEORDER;
        } else if (u[2] == 0 || u[3] == 0 || u[2] > (1u << 20) || u[3] > (1u << 20) ||
                   HEADER + 8 * payload_doubles(u[2], u[3]) + 4 != (size_t)size) {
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
        m->nnode = u[2];
        m->nm = u[3];
        m->root_dof = u[4];
        memcpy(&m->fm_inertia, buf + 32, 8);
        arrays(m, ptr, len);
        off = HEADER;
        for (i = 0; i < 6 && st == AEF_OK; ++i) {
            *ptr[i] = malloc(len[i] * sizeof(double));
            if (*ptr[i] == NULL) {
                st = AEF_ERR_NOMEM;
                break;
            }
            memcpy(*ptr[i], buf + off, len[i] * sizeof(double));
            off += len[i] * sizeof(double);
            for (k = 0; k < len[i]; ++k) {
                if (!isfinite((*ptr[i])[k])) {
                    st = AEF_ERR_NONFINITE;
                }
            }
        }
        if (!isfinite(m->fm_inertia)) {
            st = AEF_ERR_NONFINITE;
        }
    }
    free(buf);
    if (st != AEF_OK) {
        aef_modes_file_free(m);
    }
    return st;
}
