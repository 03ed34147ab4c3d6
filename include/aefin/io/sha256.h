/*
 * aefin offline: SHA-256 (FIPS 180-4), for the input hash a model table
 * records (aefin/rt/model.h): identical inputs, identical hash.
 *
 * Memory: the context is the caller's; no allocation.
 */
#ifndef AEFIN_SHA256_H
#define AEFIN_SHA256_H

#include <stddef.h>
#include <stdint.h>

#include "aefin/rt/status.h"

typedef struct aef_sha256 {
    uint32_t h[8];
    uint64_t bytes;
    unsigned char buf[64];
    size_t fill;
} aef_sha256_t;

void aef_sha256_init(aef_sha256_t *s);
void aef_sha256_update(aef_sha256_t *s, const void *data, size_t len);
void aef_sha256_final(aef_sha256_t *s, unsigned char out[32]);

/* The bytes of the file at path added to s. AEF_ERR_IO. */
aef_status_t aef_sha256_file(aef_sha256_t *s, const char *path);

#endif /* AEFIN_SHA256_H */
