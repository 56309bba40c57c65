/*
 * support/fuzz_text.h - a fuzz input as text: the bytes the fuzzer gives,
 * NUL bytes and all, with a NUL after them, as a file's text is read.
 * Header-only, so the fuzz targets need no support library.
 */
#ifndef RAST_TEST_FUZZ_TEXT_H
#define RAST_TEST_FUZZ_TEXT_H

#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* A copy of data[0 .. size) with a NUL after it, or NULL (out of memory);
 * free it. */
static inline char *fuzz_text(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (text != NULL) {
        memcpy(text, data, size);
        text[size] = '\0';
    }
    return text;
}

#endif
