/*
 * ta_assert.h - internal invariants, checked in the sanitizer and coverage
 * builds (make sanitize, make coverage, make tsan define TA_ASSERTS) and
 * compiled out otherwise.  An invariant is the code's own promise (an index
 * inside its array, an interval that holds its point), never a check of
 * input: input errors are statuses with messages.  A failed one prints the
 * condition and where, and aborts, so that the sanitizer shows the stack.
 */
#ifndef TA_ASSERT_H
#define TA_ASSERT_H

#ifdef TA_ASSERTS
_Noreturn void ta_assert_fail(const char *cond, const char *file, int line, const char *func);
#define TA_ASSERT(cond) ((cond) ? (void)0 : ta_assert_fail(#cond, __FILE__, __LINE__, __func__))
#else
#define TA_ASSERT(cond) ((void)0)
#endif

/* 1 when TA_ASSERT checks (the library was built with TA_ASSERTS), else 0. */
int ta_asserts_enabled(void);

#endif
