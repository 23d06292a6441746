/*
 * suggest.c - "did you mean": the one suggester for misspelt option names and
 * file keys.
 */
#include <string.h>

#include "ta_status.h"

#define MAX_NAME 64

/* Optimal string alignment distance (Levenshtein plus adjacent transpositions,
 * so "fillte" is one edit from "fillet"). */
static size_t edit_distance(const char *a, size_t la, const char *b, size_t lb)
{
    size_t d[MAX_NAME + 1][MAX_NAME + 1];
    for (size_t i = 0; i <= la; i++)
        d[i][0] = i;
    for (size_t j = 0; j <= lb; j++)
        d[0][j] = j;
    for (size_t i = 1; i <= la; i++) {
        for (size_t j = 1; j <= lb; j++) {
            size_t cost = a[i - 1] != b[j - 1];
            size_t v = d[i - 1][j] + 1;
            if (d[i][j - 1] + 1 < v)
                v = d[i][j - 1] + 1;
            if (d[i - 1][j - 1] + cost < v)
                v = d[i - 1][j - 1] + cost;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] && d[i - 2][j - 2] + 1 < v)
                v = d[i - 2][j - 2] + 1;
            d[i][j] = v;
        }
    }
    return d[la][lb];
}

const char *ta_suggest(const char *word, const char *const *names, size_t n)
{
    size_t lw = strlen(word);
    if (lw > MAX_NAME)
        return NULL;
    const char *best = NULL;
    size_t best_d = 3;
    for (size_t i = 0; i < n; i++) {
        size_t ln = strlen(names[i]);
        if (ln > MAX_NAME)
            continue;
        size_t d = edit_distance(word, lw, names[i], ln);
        /* within 2 edits, and not a rewrite of most of a short name */
        if (d < best_d && d < ln) {
            best = names[i];
            best_d = d;
        }
    }
    return best;
}
