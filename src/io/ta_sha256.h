/*
 * ta_sha256.h - SHA-256 (FIPS 180-4), for the audit trail: a report names the
 * exact bytes of every input file it was computed from.  Internal: not
 * installed (TA_SHA256_HEX_LEN, the digest's length, is ta_model.h's).
 */
#ifndef TA_SHA256_H
#define TA_SHA256_H

#include <stddef.h>
#include <stdint.h>

#include "ta_model.h"
#include "ta_status.h"

typedef struct {
    uint32_t h[8];        /* chaining state */
    uint64_t bytes;       /* message length so far */
    unsigned char block[64];
    size_t used;          /* bytes waiting in block */
} ta_sha256;

void ta_sha256_init(ta_sha256 *c);
void ta_sha256_update(ta_sha256 *c, const void *data, size_t len);
void ta_sha256_final(ta_sha256 *c, unsigned char digest[32]);

/* Lowercase hex of the digest of buf[0..len), as sha256sum prints it. */
void ta_sha256_hex(const void *buf, size_t len, char hex[TA_SHA256_HEX_LEN + 1]);

/* Digest of a whole file.  TA_ERR_IO (reason in msg) if it cannot be read. */
ta_status ta_sha256_file(const char *path, char hex[TA_SHA256_HEX_LEN + 1], char *msg, size_t msg_len);

#endif
