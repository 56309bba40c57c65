/*
 * scene/suggest.h - "did you mean": the known word closest to a misspelt
 * one. Closeness is the number of single-letter edits (insert, delete,
 * change, or swap two neighbours) between them, ignoring case; a word is
 * suggested only when it is close for its length: none but case for a word
 * of one or two letters (any letter is one edit from 'x'), one edit for
 * three or four letters, two for a longer one. Not part of the public API.
 *
 *     scene_suggestion s;
 *     scene_suggest_init(&s, token);
 *     for (each known word w) scene_suggest_consider(&s, w);
 *     if (s.word != NULL) ... "did you mean '%s'?", s.word ...
 */
#ifndef RAST_SCENE_SUGGEST_H
#define RAST_SCENE_SUGGEST_H

#include "scene/lexer.h"

#include <stddef.h>

typedef struct scene_suggestion {
    const char *text; /* the misspelt word */
    size_t len;
    const char *word; /* the best so far; NULL: none close enough */
    size_t edits;
} scene_suggestion;

void scene_suggest_init(scene_suggestion *s, const scene_token *t);
/* Keep candidate when it is closer than the best so far (the first of
 * equally close ones stays). */
void scene_suggest_consider(scene_suggestion *s, const char *candidate);

#endif
