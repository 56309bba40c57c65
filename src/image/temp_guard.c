/*
 * The guard of named temporary files (image/temp_file.h): a fixed table the
 * signal handler can read without allocating or locking, and the handler,
 * which only removes the recorded names and then lets the signal end the
 * process as it would have.
 *
 * This table is the library's one piece of process-wide state: a signal
 * belongs to the process, so what its handler must see cannot belong to a
 * caller's value. A slot is free, being written, or armed; a slot is
 * claimed by compare-and-swap, so threads may stage files at once, and its
 * name is complete before it is armed.
 */
#include "image/temp_file.h"

#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <string.h>
#include <unistd.h>

enum { GUARD_SLOTS = 16, GUARD_NAME_MAX = 4096 };
enum { SLOT_FREE = 0, SLOT_WRITING = 1, SLOT_ARMED = 2 };

static char guard_names[GUARD_SLOTS][GUARD_NAME_MAX];
static atomic_int guard_state[GUARD_SLOTS];

void temp_guard_signals(sigset_t *set)
{
    sigemptyset(set);
    sigaddset(set, SIGINT);
    sigaddset(set, SIGTERM);
    sigaddset(set, SIGHUP);
    sigaddset(set, SIGPIPE);
}

void temp_guard_hold(sigset_t *old)
{
    sigset_t set;
    temp_guard_signals(&set);
    pthread_sigmask(SIG_BLOCK, &set, old);
}

void temp_guard_release(const sigset_t *old)
{
    pthread_sigmask(SIG_SETMASK, old, NULL);
}

bool temp_guard_add(const char *name)
{
    size_t n = strlen(name);
    if (n >= GUARD_NAME_MAX) {
        return false;
    }
    for (int i = 0; i < GUARD_SLOTS; i++) {
        int expect = SLOT_FREE;
        if (atomic_compare_exchange_strong(&guard_state[i], &expect, SLOT_WRITING)) {
            memcpy(guard_names[i], name, n + 1);
            atomic_store(&guard_state[i], SLOT_ARMED);
            return true;
        }
    }
    return false;
}

void temp_guard_remove(const char *name)
{
    for (int i = 0; i < GUARD_SLOTS; i++) {
        if (atomic_load(&guard_state[i]) == SLOT_ARMED && strcmp(guard_names[i], name) == 0) {
            atomic_store(&guard_state[i], SLOT_FREE);
            return;
        }
    }
}

/* Only async-signal-safe calls: unlink and raise. SA_RESETHAND has already
 * restored the default action, and the signal stays blocked until the
 * handler returns, so the raised signal then ends the process. */
static void remove_and_die(int sig)
{
    for (int i = 0; i < GUARD_SLOTS; i++) {
        if (atomic_load(&guard_state[i]) == SLOT_ARMED) {
            unlink(guard_names[i]);
        }
    }
    raise(sig);
}

void rast_png_remove_temps_on_signals(void)
{
    static const int sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = remove_and_die;
    sa.sa_flags = SA_RESETHAND;
    temp_guard_signals(&sa.sa_mask);
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
        struct sigaction old;
        if (sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler == SIG_DFL &&
            !(old.sa_flags & SA_SIGINFO)) {
            sigaction(sigs[i], &sa, NULL);
        }
    }
}
