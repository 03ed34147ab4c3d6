/* Test helper: the bundled case file with one line changed. */
#ifndef AEF_TEST_CASE_VARIANT_H
#define AEF_TEST_CASE_VARIANT_H

/*
 * Write data/fin/fin.ini to a new temporary file (its name in path, at
 * least 32 bytes) with every line starting `from` replaced by `to` (or
 * dropped when to is NULL); with from NULL, `to` is appended instead.
 * Returns path. The caller unlinks it. Fails the running test on error.
 */
const char *aef_test_case_variant(const char *from, const char *to, char *path);

#endif /* AEF_TEST_CASE_VARIANT_H */
