/*
 * aefin offline: output files that appear whole or not at all.
 *
 * Every file a tool writes goes first to a temporary file beside its final
 * path and is renamed into place by aef_afile_commit() (rename(2) is atomic
 * on one file system), so an interrupted or failed run never leaves a
 * half-written result behind.
 *
 * Memory: the aef_afile_t is the caller's (automatic or static storage is
 * fine); it owns the open FILE and two heap copies of the paths until
 * commit or abort releases them.
 */
#ifndef AEFIN_AFILE_H
#define AEFIN_AFILE_H

#include <stdio.h>

#include "aefin/rt/status.h"

typedef struct aef_afile {
    FILE *fp;        /* write here between open and commit/abort */
    char *path;      /* final path (owned) */
    char *tmp_path;  /* temporary path in the same directory (owned) */
} aef_afile_t;

/*
 * aef_afile_open: create a temporary file for path (a regular file path;
 * its directory must exist). AEF_ERR_NULL, AEF_ERR_NOMEM, or AEF_ERR_IO
 * (with errno set) when the temporary file cannot be created.
 */
aef_status_t aef_afile_open(aef_afile_t *file, const char *path);

/*
 * aef_afile_commit: flush, close and rename the temporary file to the final
 * path, replacing any file there. On failure (AEF_ERR_IO) the temporary file
 * is removed and the previous file at path, if any, is untouched. Releases
 * the object in every case.
 */
aef_status_t aef_afile_commit(aef_afile_t *file);

/* aef_afile_abort: close and remove the temporary file; never fails.
 * Safe to call on a zeroed or already-released object. */
void aef_afile_abort(aef_afile_t *file);

/*
 * aef_mkdirs: create a directory and its missing parents (like mkdir -p),
 * mode 0777 less the umask. AEF_ERR_IO when a component exists and is not
 * a directory or cannot be created.
 */
aef_status_t aef_mkdirs(const char *dir);

/*
 * aef_file_read_regular: open path for reading in binary when it is a
 * regular file, into *fp, and its size in bytes into *size. AEF_ERR_IO
 * when it cannot be opened or is not a regular file (a folder, a device:
 * reading them gives a size that means nothing). The caller fcloses *fp.
 */
aef_status_t aef_file_read_regular(const char *path, FILE **fp, size_t *size);

#endif /* AEFIN_AFILE_H */
