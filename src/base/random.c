/*
 * random.c - deterministic pseudo-random deviates (ta_random.h).
 */
#include <math.h>

#include "ta_random.h"

double ta_unit_normal(unsigned long long *state)
{
    double u[2];
    for (int k = 0; k < 2; k++) {
        unsigned long long x = (*state += 0x9E3779B97F4A7C15ULL);
        x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
        x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
        x ^= x >> 31;
        u[k] = ((double)(x >> 11) + 0.5) / 9007199254740992.0;   /* in (0, 1): log(u) finite */
    }
    return sqrt(-2.0 * log(u[0])) * cos(6.283185307179586 * u[1]);
}
