/*
 * test_sim.h - the simulator the physics tests share: one per test program,
 * made before its group runs and freed after it:
 *
 *     return cmocka_run_group_tests_name("paper", tests, sim_setup, sim_teardown);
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
    sim = ta_sim_create(NULL, msg, sizeof msg);
    if (!sim)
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
