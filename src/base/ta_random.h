/*
 * ta_random.h - internal: deterministic pseudo-random deviates, for the
 * measurements the library makes of a survey's noise (a fixed seed, so that
 * every decision drawn from them is reproducible).
 */
#ifndef TA_RANDOM_H
#define TA_RANDOM_H

/* A standard normal deviate, N(0, 1): splitmix64 for the uniforms, Box-Muller
 * for the normal; *state advances. */
double ta_unit_normal(unsigned long long *state);

#endif
