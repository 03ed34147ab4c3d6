/* aefin offline: line numbers of INI keys, for messages about keys that
 * are only found wrong after the whole file was read. */
#ifndef AEFIN_INI_LINES_H
#define AEFIN_INI_LINES_H

#include <stddef.h>

#include "aefin/rt/status.h"

/* The line (1-based) of `key` in `[section]` of the file, 0 if absent. */
int aef_ini_line_of(const char *path, const char *section, const char *key);

/*
 * The outcome of inih's ini_parse (rc) as a status and a message in err:
 * rc < 0 "FILE: cannot read the file" (AEF_ERR_IO), rc > 0
 * "FILE:LINE: MSG" (or "malformed line" when msg is empty; AEF_ERR_PARSE),
 * else AEF_OK and err untouched.
 */
aef_status_t aef_ini_outcome(const char *path, int rc, const char *msg, char *err, size_t len);

/* "FILE: [section] key: missing (UNIT)" (no parentheses without a unit). */
void aef_ini_missing(const char *path, const char *section, const char *key, const char *unit,
                     char *err, size_t len);

#endif /* AEFIN_INI_LINES_H */
