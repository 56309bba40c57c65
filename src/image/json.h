/*
 * image/json.h - the pieces of JSON output that the comparison's report
 * (rast-diff --json) and rast-bench's report share. Not part of the public
 * API.
 */
#ifndef RAST_IMAGE_JSON_H
#define RAST_IMAGE_JSON_H

#include <stdio.h>

/* s as a JSON string, quotes included: `"` and `\` escaped with a
 * backslash, control characters as \u00XX, every other byte as it is (so
 * UTF-8 passes through). A NULL s is written as null. */
void rast_json_string(FILE *f, const char *s);

#endif
