/*
 * example_track.h - the tests' loader of tracks/example-design.yaml with its
 * surface (the ride's white-box tests), failing the test on an error.
 */
#ifndef EXAMPLE_TRACK_H
#define EXAMPLE_TRACK_H

#include "ta_model.h"
#include "test_util.h"

static inline void load_example_design(ta_track *t)
{
    ta_diag_list d;
    ta_diag_init(&d);
    ta_status st = ta_track_load("tracks/example-design.yaml", t, &d);
    if (st != TA_OK)
        ta_diag_print_all(stderr, &d);
    assert_int_equal(st, TA_OK);
    assert_true(t->has_surface);
    ta_diag_free(&d);
}

#endif
