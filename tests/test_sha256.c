/*
 * test_sha256.c - SHA-256 of the audit trail.
 *
 * Oracles: the FIPS 180-4 / NIST example vectors ("", "abc", the 448-bit
 * message, a million 'a'); one-shot against byte-by-byte and odd-sized
 * updates across every padding boundary (55, 56, 63, 64, 65 bytes ...);
 * sha256sum(1) on the project's own input files.
 */
#include <stdlib.h>
#include <string.h>

#include "../src/io/ta_sha256.h"
#include "test_util.h"

static void expect_hex(const char *what, const void *buf, size_t len, const char *want)
{
    char hex[TA_SHA256_HEX_LEN + 1];
    ta_sha256_hex(buf, len, hex);
    if (strcmp(hex, want) != 0) {
        print_error("SHA-256 of %s [FIPS 180-4 example]: got %s, expected %s\n", what, hex, want);
        fail();
    }
}

static void test_vectors(void **state)
{
    (void)state;
    expect_hex("\"\"", "", 0, "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    expect_hex("\"abc\"", "abc", 3, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    const char *m448 = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
    expect_hex("the 448-bit message", m448, strlen(m448),
               "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    const char *m896 = "abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrs"
                       "mnopqrstnopqrstu";
    expect_hex("the 896-bit message", m896, strlen(m896),
               "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
    size_t n = 1000000;
    char *a = malloc(n);
    assert_non_null(a);
    memset(a, 'a', n);
    expect_hex("a million 'a'", a, n, "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
    free(a);
}

/* Streaming in pieces of every size gives the one-shot digest, for lengths
 * around each padding boundary. */
static void test_streaming(void **state)
{
    (void)state;
    unsigned char msg[200];
    for (size_t i = 0; i < sizeof msg; i++)
        msg[i] = (unsigned char)(i * 37u + 11u);
    const size_t lens[] = {0, 1, 55, 56, 57, 63, 64, 65, 119, 120, 127, 128, 129, 200};
    for (size_t L = 0; L < sizeof lens / sizeof lens[0]; L++) {
        size_t len = lens[L];
        unsigned char one[32], d[32];
        ta_sha256 c;
        ta_sha256_init(&c);
        ta_sha256_update(&c, msg, len);
        ta_sha256_final(&c, one);
        for (size_t piece = 1; piece <= 70; piece += 3) {
            ta_sha256_init(&c);
            for (size_t off = 0; off < len; off += piece)
                ta_sha256_update(&c, msg + off, len - off < piece ? len - off : piece);
            ta_sha256_final(&c, d);
            if (memcmp(one, d, 32) != 0) {
                print_error("length %zu in pieces of %zu differs from one shot\n", len, piece);
                fail();
            }
        }
    }
}

/* ta_sha256_file agrees with sha256sum on the bundled inputs. */
static void test_against_sha256sum(void **state)
{
    (void)state;
    const char *files[] = {"rules/containment.yaml", "tracks/whistler-2010.yaml", "Makefile"};
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        char cmd[256], want[128] = "", hex[TA_SHA256_HEX_LEN + 1], msg[256];
        snprintf(cmd, sizeof cmd, "sha256sum '%s'", files[i]);
        FILE *p = popen(cmd, "r");
        assert_non_null(p);
        if (!fgets(want, sizeof want, p))
            want[0] = '\0';
        assert_int_equal(pclose(p), 0);
        want[TA_SHA256_HEX_LEN] = '\0';
        assert_int_equal(ta_sha256_file(files[i], hex, msg, sizeof msg), TA_OK);
        if (strcmp(hex, want) != 0) {
            print_error("%s [sha256sum]: got %s, expected %s\n", files[i], hex, want);
            fail();
        }
    }
    char hex[TA_SHA256_HEX_LEN + 1], msg[256];
    assert_int_equal(ta_sha256_file("tests/no-such-file", hex, msg, sizeof msg), TA_ERR_IO);
    assert_non_null(strstr(msg, "tests/no-such-file"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_vectors),
        cmocka_unit_test(test_streaming),
        cmocka_unit_test(test_against_sha256sum),
    };
    return cmocka_run_group_tests_name("sha256", tests, NULL, NULL);
}
