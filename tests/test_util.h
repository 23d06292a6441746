/*
 * test_util.h - shared helpers for the cmocka tests.
 *
 * Every physics assertion goes through expect_near(), which names the quantity,
 * the oracle and the tolerance, so a failure reads like a line of a test report:
 *   "h_z [paper, Results, gamma 8 deg]: got 1.0712, expected 1.04 +- 0.01"
 */
#ifndef TEST_UTIL_H
#define TEST_UTIL_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#define DEG (M_PI / 180.0)

static inline void expect_near_at(const char *quantity, const char *oracle, double got,
                                  double expected, double tol, const char *file, int line)
{
    if (!(fabs(got - expected) <= tol)) {
        print_error("%s [%s]: got %.9g, expected %.9g +- %.3g\n", quantity, oracle, got, expected, tol);
        _fail(file, line);
    }
}
#define expect_near(q, oracle, got, expected, tol) \
    expect_near_at((q), (oracle), (got), (expected), (tol), __FILE__, __LINE__)

/* relative tolerance: |got - expected| <= tol * |expected| */
#define expect_rel(q, oracle, got, expected, tol) \
    expect_near_at((q), (oracle), (got), (expected), (tol) * fabs(expected), __FILE__, __LINE__)

/* The big matrices run in full under `make check-full` (TA_CHECK_FULL=1); `make
 * check` runs a fixed sample of them: case i is kept when a hash of i (a fixed
 * seed: the same cases on every run and machine) falls in 1 of every `every`,
 * and case 0 always, so a quick check never runs nothing. */
static inline int ta_check_full(void)
{
    const char *f = getenv("TA_CHECK_FULL");
    return f && strcmp(f, "1") == 0;
}
static inline int ta_check_keep(unsigned long long i, unsigned every)
{
    if (ta_check_full() || i == 0 || every <= 1)
        return 1;
    unsigned long long z = (i + 0x2545F4914F6CDD1DULL) * 0x9E3779B97F4A7C15ULL; /* splitmix64 */
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return (z ^ (z >> 31)) % every == 0;
}

#endif
