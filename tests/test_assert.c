/*
 * test_assert.c - the internal invariants (src/base/ta_assert.h) are checked
 * in the sanitizer and coverage builds and compiled out otherwise.
 *
 * Oracle: the build itself.  Under ASan (make sanitize) or with TA_ASSERTS
 * defined, ta_asserts_enabled() is 1, and a failing TA_ASSERT aborts (SIGABRT)
 * after printing its condition; in the plain build it is 0 and TA_ASSERT(0) is
 * nothing.
 */
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include "../src/base/ta_assert.h"
#include "test_util.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SANITIZED 1
#else
#define SANITIZED 0
#endif

static void test_enabled_as_built(void **state)
{
    (void)state;
#ifdef TA_ASSERTS
    assert_int_equal(ta_asserts_enabled(), 1);
#else
    assert_int_equal(ta_asserts_enabled(), 0);
#endif
    if (SANITIZED)
        assert_int_equal(ta_asserts_enabled(), 1); /* make sanitize, make tsan */
}

static void test_failure_aborts(void **state)
{
    (void)state;
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        /* the child: stderr away, then an invariant that does not hold */
        freopen("/dev/null", "w", stderr);
        volatile int i = 3, n = 2;
        TA_ASSERT(i < n);
        (void)i;
        (void)n;
        _exit(0);
    }
    int status;
    assert_int_equal(waitpid(pid, &status, 0), pid);
#ifdef TA_ASSERTS
    assert_true(WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT);
#else
    assert_true(WIFEXITED(status) && WEXITSTATUS(status) == 0);
#endif
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_enabled_as_built),
        cmocka_unit_test(test_failure_aborts),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
