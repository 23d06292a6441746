/*
 * samples.c - ta_sample_list, the growable list a contact's time history is
 * kept in (ta_sim_run's on_sample).
 */
#include <stdlib.h>

#include "ta_sim.h"

int ta_sample_list_keep(const ta_sim_sample *s, void *list)
{
    ta_sample_list *l = list;
    if (l->max && l->count >= l->max) {
        l->full = true;
        return 1;
    }
    if (l->count == l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 256;
        ta_sim_sample *p = realloc(l->items, cap * sizeof *p);
        if (!p) {
            l->oom = true;
            return 1;
        }
        l->items = p;
        l->cap = cap;
    }
    l->items[l->count++] = *s;
    return 0;
}

void ta_sample_list_free(ta_sample_list *l)
{
    free(l->items);
    l->items = NULL;
    l->count = l->cap = 0;
}
