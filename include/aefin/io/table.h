/*
 * aefin offline: writing model tables (aefin/rt/model.h) for the runtime,
 * and reading a blob file back,
 * as a binary blob (test computers; read with aef_model_from_blob) and as
 * C source (firmware; compiled in as const data).
 *
 * Both forms are exact (blob: the numbers' bytes; C: hex floating
 * literals) and deterministic: the same model gives byte-identical output.
 * Every writer validates the model first (aef_model_check, crc included: a
 * model built in memory must be sealed, aef_model_seal) and returns its
 * status on failure. Files are written atomically (aefin/io/afile.h).
 */
#ifndef AEFIN_TABLE_H
#define AEFIN_TABLE_H

#include <stddef.h>

#include "aefin/rt/model.h"

/*
 * aef_table_blob: serialize a model into a new heap buffer, 8-byte aligned
 * (from malloc); *blob is the caller's to free(). *len its size in bytes.
 * AEF_ERR_NOMEM, or the model's check status.
 */
aef_status_t aef_table_blob(const aef_model_t *model, void **blob,
                            size_t *len);

/* aef_table_write_blob: aef_table_blob, written to path. */
aef_status_t aef_table_write_blob(const aef_model_t *model, const char *path);

/*
 * The same for the runtime of either real type (aefin/rt/real.h): es = 8,
 * double (the functions above), or es = 4, float: every array element and
 * scalar rounded to the nearest float (the blob's flags say
 * AEF_BLOB_FLAG_FLOAT, its header scalars are those floats as doubles; the
 * C source's arrays are float, its crc that of the rounded contents), for
 * a runtime built with -DAEF_REAL_FLOAT. AEF_ERR_RANGE for another es.
 */
aef_status_t aef_table_blob_as(const aef_model_t *model, unsigned es, void **blob,
                               size_t *len);
aef_status_t aef_table_write_blob_as(const aef_model_t *model, unsigned es,
                                     const char *path);
aef_status_t aef_table_write_c_as(const aef_model_t *model, unsigned es,
                                  const char *symbol, const char *c_path,
                                  const char *h_path);

/*
 * aef_table_write_c: C source defining `const aef_model_t <symbol>` (and
 * its arrays, static) at c_path, and a header declaring it at h_path. The
 * source checks AEF_TABLE_FORMAT and the compile-time maxima with #error
 * and carries the model's crc (aefin/rt/model.h).
 * symbol: a C identifier of at most 64 characters (AEF_ERR_RANGE).
 */
aef_status_t aef_table_write_c(const aef_model_t *model, const char *symbol,
                               const char *c_path, const char *h_path);

/*
 * A schedule over Mach (aefin/rt/schedule.h): n tables (1..AEF_MAX_MACH,
 * AEF_ERR_RANGE otherwise) of rising Mach, each validated as above.
 * aef_table_write_schedule_blob_as writes their blobs one after another,
 * each zero-padded to a multiple of 8 bytes (aef_schedule_from_blob);
 * aef_table_write_c_schedule_as the C source defining `const aef_model_t
 * <symbol>_1` .. `<symbol>_<n>` (a section bitwise equal to the first
 * table's, as the structure, D and R of one fit are, points to the first
 * table's array instead of a copy) and `const aef_model_t *const
 * <symbol>_schedule[n]`, and a header declaring them with the constant
 * <symbol>_count = n, for aef_schedule_init(&s, <symbol>_schedule,
 * <symbol>_count). Whether the tables form a schedule (shared parts, rising
 * Mach) is aef_schedule_init's check, not the writers'.
 */
aef_status_t aef_table_write_schedule_blob_as(const aef_model_t *const *models, unsigned n,
                                              unsigned es, const char *path);
aef_status_t aef_table_write_c_schedule_as(const aef_model_t *const *models, unsigned n,
                                           unsigned es, const char *symbol,
                                           const char *c_path, const char *h_path);

/*
 * aef_table_read_blob: the blob file at path into a new 8-byte aligned
 * heap buffer (*buf, the caller's to free(); NULL on failure) viewed as
 * *model (aef_model_from_blob: the view points into *buf). AEF_ERR_IO
 * (cannot read), AEF_ERR_NOMEM, or aef_model_from_blob's status.
 */
aef_status_t aef_table_read_blob(const char *path, void **buf, aef_model_t *model);

#endif /* AEFIN_TABLE_H */
