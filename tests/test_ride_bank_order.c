/*
 * test_ride_bank_order.c - the order in which the reports list a ride's banks
 * (src/report/ride_report.c, ta_ride_bank_order): by station, then side (left
 * first), ties in the ride's order.
 *
 * Oracles:
 *   - the definition itself, checked pair by pair on the result (each
 *     neighbouring pair in (from_m, side, index) order, exactly), on banks with
 *     many equal stations on both sides, so that the tie rule decides;
 *   - the insertion sort it replaced: on 2,000 banks both orders are equal
 *     index by index (the reference is written out in the test);
 *   - cost: 100,000 banks in reverse station order (the insertion sort's worst
 *     case, ~5e9 moves, several seconds) are ordered in under 1 s of CPU time
 *     (qsort: ~2e6 comparisons, a few ms).
 */
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../src/report/ride_report.h"
#include "test_util.h"

static void fill(ta_ride_result *r, ta_ride_bank *b, size_t n, unsigned seed, bool reversed)
{
    memset(r, 0, sizeof *r);
    srand(seed);
    for (size_t i = 0; i < n; i++) {
        b[i].from_m = reversed ? (double)(n - i) : (double)(rand() % 50);   /* many ties */
        b[i].to_m = b[i].from_m + 1.0;
        b[i].side = rand() % 2 ? TA_SIDE_RIGHT : TA_SIDE_LEFT;
        b[i].max_height_m = (double)i;   /* tells the banks apart */
    }
    r->banks = b;
    r->n_banks = n;
}

static bool before(const ta_ride_result *r, size_t i, size_t j)   /* i strictly before j */
{
    const ta_ride_bank *a = &r->banks[i], *b = &r->banks[j];
    if (a->from_m != b->from_m)
        return a->from_m < b->from_m;
    if (a->side != b->side)
        return a->side < b->side;
    return i < j;
}

static void test_order_definition(void **state)
{
    (void)state;
    enum { N = 2000 };
    ta_ride_bank *b = malloc(N * sizeof *b);
    size_t *idx = malloc(N * sizeof *idx), *ref = malloc(N * sizeof *ref);
    assert_non_null(b);
    assert_non_null(idx);
    assert_non_null(ref);
    ta_ride_result r;
    fill(&r, b, N, 7u, false);
    assert_int_equal(ta_ride_bank_order(&r, idx, N), N);
    for (size_t i = 0; i + 1 < N; i++)
        assert_true(before(&r, idx[i], idx[i + 1]));
    /* the insertion sort the reports used before (stable by index) */
    for (size_t i = 0; i < N; i++)
        ref[i] = i;
    for (size_t i = 1; i < N; i++) {
        size_t k = ref[i], j = i;
        const ta_ride_bank *bk = &b[k];
        while (j > 0) {
            const ta_ride_bank *a = &b[ref[j - 1]];
            if (a->from_m < bk->from_m || (a->from_m == bk->from_m && a->side <= bk->side))
                break;
            ref[j] = ref[j - 1];
            j--;
        }
        ref[j] = k;
    }
    assert_memory_equal(idx, ref, N * sizeof *idx);
    /* a capacity too small, no array: nothing */
    assert_int_equal(ta_ride_bank_order(&r, idx, N - 1), 0);
    assert_int_equal(ta_ride_bank_order(&r, NULL, N), 0);
    free(b);
    free(idx);
    free(ref);
}

static void test_order_cost(void **state)
{
    (void)state;
    enum { N = 100000 };
    ta_ride_bank *b = malloc(N * sizeof *b);
    size_t *idx = malloc(N * sizeof *idx);
    assert_non_null(b);
    assert_non_null(idx);
    ta_ride_result r;
    fill(&r, b, N, 11u, true);
    clock_t t0 = clock();
    assert_int_equal(ta_ride_bank_order(&r, idx, N), N);
    double cpu_s = (double)(clock() - t0) / CLOCKS_PER_SEC;
    for (size_t i = 0; i < N; i++)
        assert_int_equal(idx[i], N - 1 - i);
    if (!(cpu_s < 1.0))
        fail_msg("100,000 banks took %.2f s of CPU time (bound 1 s): the sort is not n log n", cpu_s);
    free(b);
    free(idx);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_order_definition),
        cmocka_unit_test(test_order_cost),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
