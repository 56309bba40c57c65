/* The known word closest to a misspelt one (scene/suggest.h). */
#include "scene/suggest.h"

#include <string.h>

/* Words longer than this are never compared (no statement word is). */
#define SUGGEST_MAX 32

static char lower(char c)
{
    return (c >= 'A' && c <= 'Z') ? (char)(c - 'A' + 'a') : c;
}

static size_t min3(size_t a, size_t b, size_t c)
{
    size_t m = a < b ? a : b;
    return m < c ? m : c;
}

/* Edits between a[0..n) and b[0..m), ignoring case: insertions, deletions,
 * changes, and swaps of two neighbours (each edit made once). Three rows
 * of the usual table are enough. */
static size_t edits_between(const char *a, size_t n, const char *b, size_t m)
{
    size_t rows[3][SUGGEST_MAX + 1];
    size_t *two = rows[0], *one = rows[1], *cur = rows[2];
    for (size_t j = 0; j <= m; j++) {
        one[j] = j;
    }
    for (size_t i = 1; i <= n; i++) {
        cur[0] = i;
        for (size_t j = 1; j <= m; j++) {
            size_t change = (lower(a[i - 1]) == lower(b[j - 1])) ? 0 : 1;
            cur[j] = min3(one[j] + 1, cur[j - 1] + 1, one[j - 1] + change);
            if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
                lower(a[i - 2]) == lower(b[j - 1]) && two[j - 2] + 1 < cur[j]) {
                cur[j] = two[j - 2] + 1;
            }
        }
        size_t *spare = two;
        two = one;
        one = cur;
        cur = spare;
    }
    return one[m];
}

void scene_suggest_init(scene_suggestion *s, const scene_token *t)
{
    s->text = t->text;
    s->len = t->len;
    s->word = NULL;
    s->edits = 0;
}

void scene_suggest_consider(scene_suggestion *s, const char *candidate)
{
    size_t m = strlen(candidate);
    if (s->len == 0 || s->len > SUGGEST_MAX || m > SUGGEST_MAX ||
        (m == s->len && memcmp(candidate, s->text, m) == 0)) {
        return;
    }
    size_t edits = edits_between(s->text, s->len, candidate, m);
    size_t allowed = (m <= 2) ? 0 : (m <= 4) ? 1 : 2;
    if (edits <= allowed && (s->word == NULL || edits < s->edits)) {
        s->word = candidate;
        s->edits = edits;
    }
}
