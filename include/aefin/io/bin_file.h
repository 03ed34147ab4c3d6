/*
 * aefin offline: the checked binary files the stages pass on (modes,
 * GAFs). Each starts with an 8-character magic, a u32 version and the u32
 * byte-order mark 0x01020304 (native order), and ends with the u32 CRC-32
 * (aefin/rt/model.h) of everything before it. The formats themselves are
 * in aefin/io/modes_file.h and aefin/io/gaf_file.h.
 *
 * Memory: aef_bin_load returns a heap buffer the caller frees.
 */
#ifndef AEFIN_BIN_FILE_H
#define AEFIN_BIN_FILE_H

#include <stddef.h>

#include "aefin/rt/status.h"

/* Write the nparts byte ranges (part[i], len[i]) and their CRC to path,
 * atomically (aefin/io/afile.h). AEF_ERR_IO. */
aef_status_t aef_bin_write(const char *path, const void *const *part, const size_t *len,
                           unsigned nparts);

/*
 * aef_bin_load: the whole file at path in *buf (size *size), its magic,
 * version and byte order checked, and at least min_size bytes (>= 20).
 * AEF_ERR_IO, AEF_ERR_NOMEM, AEF_ERR_TRUNCATED, AEF_ERR_MAGIC,
 * AEF_ERR_VERSION, AEF_ERR_BYTEORDER; on error *buf is NULL.
 */
aef_status_t aef_bin_load(const char *path, const char magic[8], unsigned version,
                          size_t min_size, unsigned char **buf, size_t *size);

/* aef_bin_why: a checked file whose contents make no sense: the reason
 * (printf format) into why (why_len bytes; nothing when why is NULL), and
 * AEF_ERR_RANGE, for the readers' returns. */
aef_status_t aef_bin_why(char *why, size_t why_len, const char *fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* aef_bin_finite: AEF_OK when the n doubles of v are all finite, else
 * AEF_ERR_NONFINITE: the writers refuse what their readers would (a file
 * of NaNs is garbage however well checked). */
aef_status_t aef_bin_finite(const double *v, size_t n);

/* AEF_OK when the trailing CRC matches, else AEF_ERR_CRC (size >= 4). */
aef_status_t aef_bin_crc_check(const unsigned char *buf, size_t size);

#endif /* AEFIN_BIN_FILE_H */
