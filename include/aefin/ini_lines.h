/* aefin offline: line numbers of INI keys, for messages about keys that
 * are only found wrong after the whole file was read. */
#ifndef AEFIN_INI_LINES_H
#define AEFIN_INI_LINES_H

/* The line (1-based) of `key` in `[section]` of the file, 0 if absent. */
int aef_ini_line_of(const char *path, const char *section, const char *key);

#endif /* AEFIN_INI_LINES_H */
