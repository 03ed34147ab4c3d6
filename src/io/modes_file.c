/* aefin offline: the binary modes file (aefin/io/modes_file.h). */
#include "aefin/io/modes_file.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/io/bin_file.h"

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

/* Every number finite: what the reader refuses and the writer does not
 * write. AEF_ERR_NONFINITE. */
static aef_status_t finite_all(const aef_modes_file_t *m)
{
    double **ptr[6];
    size_t len[6];
    unsigned i;
    arrays(m, ptr, len);
    for (i = 0; i < 6; ++i) {
        if (aef_bin_finite(*ptr[i], len[i]) != AEF_OK) {
            return AEF_ERR_NONFINITE;
        }
    }
    return aef_bin_finite(&m->fm_inertia, 1);
}

aef_status_t aef_modes_write(const char *path, const aef_modes_file_t *m)
{
    unsigned char head[HEADER];
    uint32_t u[6];
    double **ptr[6];
    size_t len[6], bytes[7];
    const void *part[7];
    unsigned i;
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
    if (finite_all(m) != AEF_OK) { /* no number the reader refuses is written */
        return AEF_ERR_NONFINITE;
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
    part[0] = head;
    bytes[0] = HEADER;
    for (i = 0; i < 6; ++i) {
        part[i + 1] = *ptr[i];
        bytes[i + 1] = len[i] * sizeof(double);
    }
    return aef_bin_write(path, part, bytes, 7);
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

/* The meaning of a read modes file (modes_file.h, "Contents"). */
static aef_status_t check_meaning(const aef_modes_file_t *m, uint32_t reserved, char *why,
                                  size_t why_len)
{
    double fmax2 = 0.0;
    unsigned i;
    if (reserved != 0) {
        return aef_bin_why(why, why_len, "reserved word: %lu, not 0", (unsigned long)reserved);
    }
    if (!(m->fm_inertia >= 0.0)) {
        return aef_bin_why(why, why_len, "fm_inertia: %g kg m^2, negative", m->fm_inertia);
    }
    if (m->root_dof != AEF_MODES_NO_ROOT && m->root_dof >= 6u * m->nnode) {
        return aef_bin_why(why, why_len, "root_dof: %u, beyond the %u DOFs of its %u nodes",
                           m->root_dof, 6u * m->nnode, m->nnode);
    }
    for (i = 0; i < m->nm; ++i) {
        fmax2 = fmax(fmax2, m->freq[i] * m->freq[i]);
    }
    for (i = 0; i < m->nm; ++i) {
        /* negative beyond a rigid mode's roundoff: 1e-8 of the largest
         * eigenvalue of the file (aef_fem_modes and aef_fm_basis take their
         * floors from their own matrices; older files carry it as -0.005 Hz) */
        if (m->freq[i] < 0.0 && m->freq[i] * m->freq[i] > 1e-8 * fmax2) {
            return aef_bin_why(why, why_len, "freq[%u]: %g Hz, negative", i, m->freq[i]);
        }
        if (!(m->Mg[(size_t)i * m->nm + i] > 0.0)) {
            return aef_bin_why(why, why_len, "Mg[%u][%u]: %g, a generalized mass not > 0", i,
                               i, m->Mg[(size_t)i * m->nm + i]);
        }
    }
    return AEF_OK;
}

aef_status_t aef_modes_read(const char *path, aef_modes_file_t *m, char *why, size_t why_len)
{
    unsigned char *buf;
    size_t size;
    uint32_t u[6];
    double **ptr[6];
    size_t len[6], off, i;
    aef_status_t st;
    if (path == NULL || m == NULL) {
        return AEF_ERR_NULL;
    }
    memset(m, 0, sizeof *m);
    st = aef_bin_load(path, "AEFMODES", 1u, HEADER + 4, &buf, &size);
    if (st != AEF_OK) {
        return st;
    }
    memcpy(u, buf + 8, sizeof u);
    if (u[2] == 0 || u[3] == 0 || u[2] > (1u << 20) || u[3] > (1u << 20) ||
        HEADER + 8 * payload_doubles(u[2], u[3]) + 4 != size) {
        st = AEF_ERR_TRUNCATED;
    }
    if (st == AEF_OK) {
        st = aef_bin_crc_check(buf, size);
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
        }
        if (st == AEF_OK) {
            st = finite_all(m);
        }
        if (st == AEF_OK) {
            st = check_meaning(m, u[5], why, why_len);
        }
    }
    free(buf);
    if (st != AEF_OK) {
        aef_modes_file_free(m);
    }
    return st;
}
