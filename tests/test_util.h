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

#endif
