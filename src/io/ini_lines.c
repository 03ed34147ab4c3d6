/* aefin offline: line numbers of INI keys (aefin/ini_lines.h). */
#include "aefin/ini_lines.h"

#include <stdio.h>
#include <string.h>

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
