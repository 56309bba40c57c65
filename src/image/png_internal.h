/*
 * image/png_internal.h - what the PNG writer (png_write.c) and reader
 * (png_read.c) share: libpng's error callbacks. Not part of the public API.
 *
 * libpng reports errors by longjmp to the setjmp point of the call that
 * failed. Every function that calls setjmp keeps what it must clean up
 * after the jump in memory owned by its caller (a rast_png_io, or a struct
 * holding one, passed by pointer), never in its own automatic variables
 * changed after setjmp: those would be indeterminate after the jump unless
 * volatile. The png_struct and png_info pointers are set before setjmp and
 * not changed after it, so they stay valid.
 */
#ifndef RAST_IMAGE_PNG_INTERNAL_H
#define RAST_IMAGE_PNG_INTERNAL_H

#include <png.h>

#include <stdio.h>

/* What the libpng callbacks need: the file (to tell an I/O error from bad
 * data) and room for libpng's message. */
typedef struct rast_png_io {
    FILE *fp;
    char message[256];
} rast_png_io;

/* png_create_*_struct's error callback (in png_read.c): keep the message,
 * jump back. The error pointer must be a rast_png_io. */
void rast_png_on_error_(png_structp png, png_const_charp msg);
/* Warnings (a bad ancillary chunk, say) are ignored. */
void rast_png_on_warning_(png_structp png, png_const_charp msg);

#endif
