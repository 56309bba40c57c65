/*
 * scene/shown.h - a word from a file as a message quotes it.
 *
 * A message quotes at most SCENE_SHOWN_BYTES bytes of a word, so that a
 * long one cannot crowd out the rest, and never quotes anything invisible
 * as it is, so that a word which looks right but is not can be told from
 * the right one:
 *
 * - a byte that is not part of valid UTF-8, and an ASCII control
 *   character, is written \xHH (two upper-case hex digits): a UTF-16 file
 *   read as UTF-8 shows as \xFF\xFE...;
 * - a character that prints as nothing or as a blank (a C1 control, a
 *   space other than ' ', a zero-width or direction mark, a soft hyphen,
 *   the byte-order mark, a variation selector, a tag character) is written
 *   <U+XXXX> with its code point: a byte-order mark stuck to a word shows
 *   as '<U+FEFF>v';
 * - everything else, letters of any script included, is quoted as written.
 *
 * Not part of the public API.
 */
#ifndef RAST_SCENE_SHOWN_H
#define RAST_SCENE_SHOWN_H

#include <stddef.h>

#define SCENE_SHOWN_BYTES 40
/* Room for the quote: at most 4 characters for each byte, and the NUL. */
#define SCENE_SHOWN_SIZE (4 * SCENE_SHOWN_BYTES + 1)
/* A path is quoted whole, up to a length that still fits a message. */
#define SCENE_SHOWN_PATH_BYTES 200
#define SCENE_SHOWN_PATH_SIZE  (4 * SCENE_SHOWN_PATH_BYTES + 1)

/* The first SCENE_SHOWN_BYTES bytes of s[0..n) (a character cut by that
 * limit left out), written into buf (SCENE_SHOWN_SIZE bytes) as above;
 * returns buf. */
const char *scene_shown(const char *s, size_t n, char *buf);
/* The same for a path: its first SCENE_SHOWN_PATH_BYTES bytes into buf
 * (SCENE_SHOWN_PATH_SIZE bytes). */
const char *scene_shown_path(const char *path, char *buf);

#endif
