/*
 * temp_dir.h - a fresh folder per test program under the build tree, for
 * tests that write files: made in the group setup, emptied and removed in
 * the group teardown.
 */
#ifndef RAST_TEST_TEMP_DIR_H
#define RAST_TEST_TEMP_DIR_H

#include <stddef.h>

/* Makes BINARY_DIR/tests/NAME-XXXXXX (a unique name) and writes its path
 * to dir (size bytes). Returns 0, or -1 when it cannot. */
int temp_dir_make(char *dir, size_t size, const char *binary_dir, const char *name);
/* Deletes the files in dir and then dir. Returns 0, or -1 when dir cannot
 * be read or removed. When temps is not NULL it is set to how many of the
 * files were left-over temporaries (names starting with '.'). */
int temp_dir_remove(const char *dir, int *temps);

#endif
