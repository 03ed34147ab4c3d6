/* aefin offline: atomic output files (see aefin/io/afile.h). */
#include "aefin/io/afile.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char *dup_str(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d != NULL) {
        memcpy(d, s, n);
    }
    return d;
}

static void release(aef_afile_t *file)
{
    free(file->path);
    free(file->tmp_path);
    file->path = NULL;
    file->tmp_path = NULL;
    file->fp = NULL;
}

aef_status_t aef_afile_open(aef_afile_t *file, const char *path)
{
    static const char suffix[] = ".tmpXXXXXX";
    size_t n;
    int fd;
    if (file == NULL || path == NULL) {
        return AEF_ERR_NULL;
    }
    file->fp = NULL;
    file->path = dup_str(path);
    n = strlen(path);
    file->tmp_path = malloc(n + sizeof suffix);
    if (file->path == NULL || file->tmp_path == NULL) {
        release(file);
        return AEF_ERR_NOMEM;
    }
    memcpy(file->tmp_path, path, n);
    memcpy(file->tmp_path + n, suffix, sizeof suffix);
    fd = mkstemp(file->tmp_path);
    if (fd < 0) {
        int e = errno;
        release(file);
        errno = e;
        return AEF_ERR_IO;
    }
    /* mkstemp makes 0600; results are ordinary files: 0666 less umask */
    {
        mode_t mask = umask(0);
        umask(mask);
        (void)fchmod(fd, (mode_t)(0666 & ~mask));
    }
    file->fp = fdopen(fd, "w");
    if (file->fp == NULL) {
        int e = errno;
        close(fd);
        unlink(file->tmp_path);
        release(file);
        errno = e;
        return AEF_ERR_IO;
    }
    return AEF_OK;
}

aef_status_t aef_afile_commit(aef_afile_t *file)
{
    int failed;
    if (file == NULL || file->fp == NULL) {
        return AEF_ERR_NULL;
    }
    failed = ferror(file->fp) != 0;
    failed |= fflush(file->fp) != 0;
    failed |= fclose(file->fp) != 0;
    file->fp = NULL;
    if (!failed && rename(file->tmp_path, file->path) != 0) {
        failed = 1;
    }
    if (failed) {
        int e = errno;
        unlink(file->tmp_path);
        release(file);
        errno = e;
        return AEF_ERR_IO;
    }
    release(file);
    return AEF_OK;
}

void aef_afile_abort(aef_afile_t *file)
{
    if (file == NULL) {
        return;
    }
    if (file->fp != NULL) {
        fclose(file->fp);
    }
    if (file->tmp_path != NULL) {
        unlink(file->tmp_path);
    }
    release(file);
}

aef_status_t aef_mkdirs(const char *dir)
{
    char *p, *s;
    struct stat st;
    aef_status_t status = AEF_OK;
    if (dir == NULL) {
        return AEF_ERR_NULL;
    }
    if (dir[0] == '\0') {
        return AEF_ERR_RANGE;
    }
    s = dup_str(dir);
    if (s == NULL) {
        return AEF_ERR_NOMEM;
    }
    for (p = s + 1;; ++p) {
        char c = *p;
        if (c == '/' || c == '\0') {
            *p = '\0';
            if (mkdir(s, 0777) != 0 && errno != EEXIST) {
                status = AEF_ERR_IO;
            } else if (stat(s, &st) != 0 || !S_ISDIR(st.st_mode)) {
                errno = ENOTDIR;
                status = AEF_ERR_IO;
            }
            *p = c;
            if (status != AEF_OK || c == '\0') {
                break;
            }
        }
    }
    free(s);
    return status;
}

aef_status_t aef_file_read_regular(const char *path, FILE **fp, size_t *size)
{
    struct stat sb;
    *fp = path != NULL ? fopen(path, "rb") : NULL;
    if (*fp == NULL) {
        return AEF_ERR_IO;
    }
    if (fstat(fileno(*fp), &sb) != 0 || !S_ISREG(sb.st_mode) || sb.st_size < 0) {
        fclose(*fp);
        *fp = NULL;
        return AEF_ERR_IO;
    }
    *size = (size_t)sb.st_size;
    return AEF_OK;
}
