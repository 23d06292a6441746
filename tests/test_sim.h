/*
 * test_sim.h - the simulator the physics tests share: one per test program,
 * made before its group runs and freed after it:
 *
 *     return cmocka_run_group_tests_name("paper", tests, sim_setup, sim_teardown);
 *
 * It has the defaults the tool runs with, the level-floor reduction
 * included.  A test program about the integrator itself (its invariants, its
 * engine, its bounds) defines TEST_SIM_INTEGRATOR before including this: its
 * sim then integrates every contact (level_floor_reduction = 0), so that a
 * level-floor case still tests CVODE.
 */
#ifndef TEST_SIM_H
#define TEST_SIM_H

#include "ta_sim.h"
#include "test_util.h"

static ta_sim *sim;

static int sim_setup(void **state)
{
    (void)state;
    char msg[256];
    ta_sim_settings settings;
    ta_sim_settings_defaults(&settings);
#ifdef TEST_SIM_INTEGRATOR
    settings.level_floor_reduction = 0;
#endif
    if (ta_sim_create(&settings, &sim, msg, sizeof msg) != TA_OK)
        print_error("ta_sim_create: %s\n", msg);
    return sim ? 0 : -1;
}

static int sim_teardown(void **state)
{
    (void)state;
    ta_sim_free(sim);
    sim = NULL;
    return 0;
}

#endif
