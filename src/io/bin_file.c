/* aefin offline: checked binary files (aefin/io/bin_file.h). */
#include "aefin/io/bin_file.h"

#include <math.h>
#include <stdarg.h>

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aefin/io/afile.h"
#include "aefin/rt/model.h"

aef_status_t aef_bin_write(const char *path, const void *const *part, const size_t *len,
                           unsigned nparts)
{
    aef_afile_t f;
    uint32_t crc = 0;
    unsigned i;
    aef_status_t st = aef_afile_open(&f, path);
    if (st != AEF_OK) {
        return st;
    }
    for (i = 0; i < nparts; ++i) {
        crc = aef_crc32(crc, part[i], len[i]);
        fwrite(part[i], 1, len[i], f.fp);
    }
    fwrite(&crc, sizeof crc, 1, f.fp);
    return aef_afile_commit(&f);
}

aef_status_t aef_bin_load(const char *path, const char magic[8], unsigned version,
                          size_t min_size, unsigned char **buf, size_t *size)
{
    FILE *fp;
    size_t n;
    uint32_t u[2];
    aef_status_t st = aef_file_read_regular(path, &fp, &n);
    *buf = NULL;
    *size = 0;
    if (st != AEF_OK) {
        return st;
    }
    *buf = malloc(n > 0 ? n : 1);
    if (*buf == NULL) {
        fclose(fp);
        return AEF_ERR_NOMEM;
    }
    if (fread(*buf, 1, n, fp) != n) {
        st = AEF_ERR_IO;
    }
    fclose(fp);
    if (st == AEF_OK && (n < 8 || memcmp(*buf, magic, 8) != 0)) {
        st = n < 8 ? AEF_ERR_TRUNCATED : AEF_ERR_MAGIC;
    }
    if (st == AEF_OK && (size_t)n < (min_size > 20 ? min_size : 20)) {
        st = AEF_ERR_TRUNCATED;
    }
    if (st == AEF_OK) {
        memcpy(u, *buf + 8, sizeof u);
        st = u[0] != version ? AEF_ERR_VERSION : u[1] != 0x01020304u ? AEF_ERR_BYTEORDER : AEF_OK;
    }
    if (st != AEF_OK) {
        free(*buf);
        *buf = NULL;
        return st;
    }
    *size = (size_t)n;
    return AEF_OK;
}

aef_status_t aef_bin_crc_check(const unsigned char *buf, size_t size)
{
    uint32_t crc;
    memcpy(&crc, buf + size - 4, 4);
    return crc == aef_crc32(0, buf, size - 4) ? AEF_OK : AEF_ERR_CRC;
}

aef_status_t aef_bin_why(char *why, size_t why_len, const char *fmt, ...)
{
    if (why != NULL && why_len > 0) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(why, why_len, fmt, ap);
        va_end(ap);
    }
    return AEF_ERR_RANGE;
}

aef_status_t aef_bin_finite(const double *v, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(v[i])) {
            return AEF_ERR_NONFINITE;
        }
    }
    return AEF_OK;
}
