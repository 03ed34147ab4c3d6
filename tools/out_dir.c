/* A command's output folder, whole or untouched (out_dir.h). */
#include "out_dir.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <dirent.h>
#include <unistd.h>

#include "aefin/io/afile.h"
#include "cli.h"
#include "run_stage.h"

/* Move every entry of from into to (created), merging folders that both
 * have; from is removed. 0, or -1. */
static int move_into(const char *from, const char *to)
{
    DIR *d;
    struct dirent *e;
    int bad = 0;
    if (aef_mkdirs(to) != AEF_OK || (d = opendir(from)) == NULL) {
        return -1;
    }
    while (!bad && (e = readdir(d)) != NULL) {
        char *src, *dst;
        struct stat ss, ds;
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) {
            continue;
        }
        src = aef_cli_join(from, e->d_name);
        dst = aef_cli_join(to, e->d_name);
        if (src == NULL || dst == NULL || lstat(src, &ss) != 0) {
            bad = 1;
        } else if (S_ISDIR(ss.st_mode) && lstat(dst, &ds) == 0 && S_ISDIR(ds.st_mode)) {
            bad = move_into(src, dst) != 0;
        } else if (lstat(dst, &ds) == 0 && S_ISDIR(ds.st_mode) != S_ISDIR(ss.st_mode)) {
            bad = aef_run_rmtree(dst) != AEF_OK || rename(src, dst) != 0;
        } else {
            bad = rename(src, dst) != 0;
        }
        free(src);
        free(dst);
    }
    closedir(d);
    return bad || rmdir(from) != 0 ? -1 : 0;
}

int aef_out_dir_run(const char *cmd, const char *default_dir, int (*run)(int, char **),
                    int argc, char **argv)
{
    const char *dir = default_dir;
    char **args, *partial;
    int a, at = -1, rc;
    size_t n;
    for (a = 1; a < argc; ++a) {
        if (strcmp(argv[a], "--help") == 0 || strcmp(argv[a], "-h") == 0 ||
            (strcmp(argv[a], "-o") == 0 && a + 1 == argc)) {
            return run(argc, argv); /* help, or -o without its folder: the command says */
        }
        if (strcmp(argv[a], "-o") == 0 && a + 1 < argc) {
            at = a + 1;
            dir = argv[at];
        }
    }
    n = strlen(dir);
    while (n > 1 && dir[n - 1] == '/') {
        --n;
    }
    partial = malloc(n + sizeof ".partial");
    args = malloc(((size_t)argc + 3) * sizeof *args);
    if (partial == NULL || args == NULL) {
        free(partial);
        free(args);
        aef_cli_error(cmd, "out of memory");
        return 1;
    }
    memcpy(partial, dir, n);
    memcpy(partial + n, ".partial", sizeof ".partial");
    memcpy(args, argv, (size_t)argc * sizeof *args);
    if (at >= 0) {
        args[at] = partial;
    } else {
        args[argc] = (char *)(size_t)"-o";
        args[argc + 1] = partial;
    }
    args[argc + (at >= 0 ? 0 : 2)] = NULL;
    if (aef_run_rmtree(partial) != AEF_OK) {
        aef_cli_error(cmd, "%s: cannot remove an earlier run's folder", partial);
        rc = 1;
    } else {
        char *shown = malloc(n + 1); /* dir without its trailing slashes */
        if (shown != NULL) {
            memcpy(shown, dir, n);
            shown[n] = '\0';
            aef_cli_shown_dir(partial, shown);
        }
        rc = run(argc + (at >= 0 ? 0 : 2), args);
        aef_cli_shown_dir(NULL, NULL);
        free(shown);
        if (rc == 0 && move_into(partial, dir) != 0) {
            aef_cli_error(cmd, "cannot move %s into %s: the files moved so far are new, the "
                               "others as they were", partial, dir);
            rc = 1;
        }
        if (rc != 0) {
            (void)aef_run_rmtree(partial); /* nothing of a failed run stays */
        }
    }
    free(partial);
    free(args);
    return rc;
}
