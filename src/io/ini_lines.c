/* aefin offline: line numbers of INI keys (aefin/ini_lines.h). */
#include "aefin/ini_lines.h"

#include <ini.h>
#include <stdio.h>
#include <string.h>

/* The file's bytes: -1 when it cannot be read; else 0, or the number of
 * the first line with a NUL byte or longer than AEF_INI_MAX_LINE, with
 * the reason in msg. */
static int prescan(const char *path, char *msg, size_t msg_len)
{
    FILE *fp = fopen(path, "rb");
    int c, line = 1;
    long col = 0;
    if (fp == NULL) {
        return -1;
    }
    while ((c = getc(fp)) != EOF) {
        if (c == '\n') {
            ++line;
            col = 0;
            continue;
        }
        if (c == '\0') {
            snprintf(msg, msg_len, "a NUL byte at character %ld (not a text file?)", col + 1);
            fclose(fp);
            return line;
        }
        if (++col > AEF_INI_MAX_LINE && c != '\r') {
            snprintf(msg, msg_len, "the line is longer than %d characters", AEF_INI_MAX_LINE);
            fclose(fp);
            return line;
        }
    }
    c = ferror(fp);
    fclose(fp);
    return c ? -1 : 0;
}

typedef struct first_error {
    aef_ini_handler_t handler;
    void *user;
    int failed;
} first_error_t;

/* The reader's handler until it first refuses a line. */
static int until_first_error(void *u, const char *section, const char *name,
                             const char *value)
{
    first_error_t *f = u;
    if (f->failed) {
        return 1;
    }
    if (!f->handler(f->user, section, name, value)) {
        f->failed = 1;
        return 0;
    }
    return 1;
}

int aef_ini_parse(const char *path, aef_ini_handler_t handler, void *user, char *msg,
                  size_t msg_len)
{
    first_error_t f;
    const int rc = prescan(path, msg, msg_len);
    if (rc != 0) {
        return rc;
    }
    f.handler = handler;
    f.user = user;
    f.failed = 0;
    return ini_parse(path, until_first_error, &f);
}

int aef_ini_line_of(const char *path, const char *section, const char *key)
{
    char line[1024], cur[128] = "";
    int n = 0;
    FILE *fp = fopen(path, "r");
    if (fp == NULL) {
        return 0;
    }
    while (fgets(line, sizeof line, fp) != NULL) {
        char *p = line, *e;
        ++n;
        while (*p == ' ' || *p == '\t') {
            ++p;
        }
        if (*p == '[' && (e = strchr(p, ']')) != NULL) {
            size_t len = (size_t)(e - p - 1);
            if (len < sizeof cur) {
                memcpy(cur, p + 1, len);
                cur[len] = '\0';
            }
        } else if (strcmp(cur, section) == 0 && strncmp(p, key, strlen(key)) == 0) {
            const char *q = p + strlen(key);
            while (*q == ' ' || *q == '\t') {
                ++q;
            }
            if (*q == '=' || *q == ':') {
                fclose(fp);
                return n;
            }
        }
    }
    fclose(fp);
    return 0;
}

aef_status_t aef_ini_outcome(const char *path, int rc, const char *msg, char *err, size_t len)
{
    if (rc < 0) {
        snprintf(err, len, "%s: cannot read the file", path);
        return AEF_ERR_IO;
    }
    if (rc > 0) {
        snprintf(err, len, "%s:%d: %s", path, rc, msg[0] != '\0' ? msg : "malformed line");
        return AEF_ERR_PARSE;
    }
    return AEF_OK;
}

void aef_ini_missing(const char *path, const char *section, const char *key, const char *unit,
                     char *err, size_t len)
{
    snprintf(err, len, "%s: [%s] %s: missing%s%s%s", path, section, key, unit[0] ? " (" : "",
             unit, unit[0] ? ")" : "");
}
