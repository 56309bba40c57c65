/*
 * image/temp_file.h - the temporary file a PNG is staged in, and the one
 * step that gives it its target's name (png_write.c stages, temp_file.c
 * creates and commits, temp_guard.c removes named ones on a signal). Not
 * part of the public API.
 *
 * Where the filesystem allows it the file has no name at all until it is
 * committed (open with O_TMPFILE in the target's folder): a process killed
 * while writing, by any signal, leaves nothing behind. The commit links it
 * to a fresh hidden name beside the target (DIR/.NAME.XXXXXX) and renames
 * that over the target at once, with SIGINT, SIGTERM, SIGHUP and SIGPIPE
 * held back between the two steps, so only SIGKILL in that instant can
 * leave the hidden name.
 *
 * Where O_TMPFILE is refused (a filesystem or kernel without it), the file
 * is created under the hidden name from the start and recorded in the
 * guard, whose signal handlers (rast_png_remove_temps_on_signals) remove
 * it. The environment variable RAST_TEST_NAMED_TEMP=1, for tests only,
 * takes this path everywhere.
 */
#ifndef RAST_IMAGE_TEMP_FILE_H
#define RAST_IMAGE_TEMP_FILE_H

#include "rast/image.h"

#include <signal.h>
#include <stdbool.h>

/* The file a write to path replaces (*target, a new string): path itself,
 * or for a symbolic link the file it leads to, so that the link stays (as
 * cp leaves it). Returns 0, or an errno value (ENOENT for a link that
 * leads nowhere, ELOOP, ENOMEM). */
int temp_file_target(const char *path, char **target);
/* Create the temporary file for p->target in the target's folder: p->fd is
 * open for writing, p->temp is its name (NULL while unnamed). Returns 0 or
 * an errno value, with p->fd -1 and p->temp NULL. */
int temp_file_create(rast_png_pending *p);
/* Give the complete file p->target's name, replacing what was there, and
 * close it. Returns 0 or an errno value; either way nothing else is left
 * and p->fd is -1, p->temp NULL (freed). It asks for no memory, so that
 * running out cannot stop a commit of several files halfway. */
int temp_file_commit(rast_png_pending *p);
/* Remove the file without naming it and close it. */
void temp_file_discard(rast_png_pending *p);

/* ---- the guard (temp_guard.c) ---- */

/* The signals a guarded name is removed on: SIGINT, SIGTERM, SIGHUP, SIGPIPE. */
void temp_guard_signals(sigset_t *set);
/* Hold those signals back in this thread (*old: the mask to restore). */
void temp_guard_hold(sigset_t *old);
void temp_guard_release(const sigset_t *old);
/* Record a named temporary file for the handlers; false when the name is
 * too long or every slot is taken. Call with the signals held. */
bool temp_guard_add(const char *name);
/* Forget it (after it was renamed or removed). Call with the signals held. */
void temp_guard_remove(const char *name);

#endif
