/*
 * example_track.h - the tests' loader of the example design as drawn for the
 * passive point mass (tests/data/tracks/example-point-mass.yaml: 0.5 m banks;
 * the ride's white-box tests and their measured figures are of it), with its
 * surface, failing the test on an error.
 */
#ifndef EXAMPLE_TRACK_H
#define EXAMPLE_TRACK_H

#include "ta_model.h"
#include "test_util.h"

static inline void load_example_point_mass(ta_track *t)
{
    ta_diag_list d;
    ta_diag_init(&d);
    ta_status st = ta_track_load("tests/data/tracks/example-point-mass.yaml", t, &d);
    if (st != TA_OK)
        ta_diag_print_all(stderr, &d);
    assert_int_equal(st, TA_OK);
    assert_true(t->has_surface);
    ta_diag_free(&d);
}

#endif
