/* aefin offline: reading a model-table blob file (aefin/io/table.h). */
#include <stdio.h>
#include <stdlib.h>

#include "aefin/io/afile.h"
#include "aefin/io/table.h"

aef_status_t aef_table_read_blob(const char *path, void **buf, aef_model_t *model)
{
    FILE *fp;
    size_t len;
    aef_status_t st;
    if (path == NULL || buf == NULL || model == NULL) {
        return AEF_ERR_NULL;
    }
    *buf = NULL;
    st = aef_file_read_regular(path, &fp, &len); /* a folder: AEF_ERR_IO */
    if (st != AEF_OK) {
        return st;
    }
    st = AEF_ERR_TRUNCATED;
    if (len > 0) {
        *buf = malloc(len); /* malloc's alignment suits doubles */
        st = *buf == NULL                    ? AEF_ERR_NOMEM
             : fread(*buf, 1, len, fp) != len ? AEF_ERR_IO
                                              : aef_model_from_blob(*buf, len, model);
    }
    fclose(fp);
    if (st != AEF_OK) {
        free(*buf);
        *buf = NULL;
    }
    return st;
}
