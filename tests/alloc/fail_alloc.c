/*
 * fail_alloc - make the Nth memory request of a program fail, for tests.
 *
 * Linked into a test build of a program (never into rast itself), this file
 * defines malloc, calloc, realloc, reallocarray, aligned_alloc,
 * posix_memalign, memalign, valloc, pvalloc, strdup, strndup, mmap and
 * pthread_create. Each counts the call and hands it on to the definition it
 * hides (the C library's, or the sanitizer's, found with dlsym(RTLD_NEXT)),
 * except the one call chosen to fail, which returns what that function
 * returns when memory runs out: NULL, ENOMEM, MAP_FAILED or EAGAIN. Because
 * an executable's definitions come first in the dynamic linker's search,
 * the calls that libpng, zlib and the C library make (fopen's buffer,
 * realpath's result, a thread's TLS) are counted too. free is not touched.
 *
 * Environment:
 *     RAST_FAIL_ALLOC=N      the Nth call from the start of the program fails,
 *                            and only that one (N from 1); "N+" makes every
 *                            call from the Nth on fail; unset or 0: none fails
 *     RAST_ALLOC_LOG=PATH    at exit, write to PATH how many calls were made
 *                            ("calls K"), of each kind ("malloc K" ...), and
 *                            which one failed, with the module and offset of
 *                            its caller ("failed N KIND MODULE+0xOFFSET")
 *
 * Counting starts when this file's constructor runs, after the C library
 * and the sanitizers are set up, and ends when its destructor writes the
 * log. Threads are counted together, so in a program whose threads
 * allocate the Nth call is not the same call from run to run; every call
 * still fails in some run.
 */
#define _GNU_SOURCE /* RTLD_NEXT, dladdr, memalign, valloc, pvalloc */

#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <malloc.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

enum kind {
    K_MALLOC,
    K_CALLOC,
    K_REALLOC,
    K_REALLOCARRAY,
    K_ALIGNED_ALLOC,
    K_POSIX_MEMALIGN,
    K_MEMALIGN,
    K_VALLOC,
    K_PVALLOC,
    K_STRDUP,
    K_STRNDUP,
    K_MMAP,
    K_PTHREAD_CREATE,
    K_COUNT
};

static const char *const kind_names[K_COUNT] = {
    "malloc", "calloc",  "realloc", "reallocarray", "aligned_alloc", "posix_memalign", "memalign",
    "valloc", "pvalloc", "strdup",  "strndup",      "mmap",          "pthread_create"};

static atomic_bool armed;
static atomic_ulong calls;
static atomic_ulong per_kind[K_COUNT];
static unsigned long fail_at; /* 0: none */
static bool fail_after;       /* every call from fail_at on */
static atomic_int failed_kind = -1;
static atomic_ulong failed_call;
static void *_Atomic failed_caller;

/* While dlsym runs it may ask for memory itself; such calls get NULL, which
 * it survives, instead of recursing. */
static _Thread_local bool resolving;

/* Set on the main thread when counting starts and on each new thread when
 * its start routine begins: what a thread's set-up asks for before that
 * (the sanitizers' bookkeeping, the C library's) is no part of the program
 * under test, and some of it cannot fail gracefully. */
static _Thread_local bool counted;

static void *next_definition(const char *name)
{
    resolving = true;
    void *f = dlsym(RTLD_NEXT, name);
    resolving = false;
    if (f == NULL) {
        static const char msg[] = "fail_alloc: no definition to hand calls on to\n";
        (void)!write(2, msg, sizeof msg - 1);
        abort();
    }
    return f;
}

/* The definition this file hides, looked up once (a race looks it up twice
 * and stores the same pointer). dlsym returns an object pointer, which ISO C
 * does not convert to a function pointer: POSIX guarantees the bytes are one. */
#define NEXT(name)                                                                                 \
    static name##_fn *next_##name;                                                                 \
    if (next_##name == NULL) {                                                                     \
        void *found = next_definition(#name);                                                      \
        memcpy(&next_##name, &found, sizeof found);                                                \
    }

typedef void *malloc_fn(size_t);
typedef void *calloc_fn(size_t, size_t);
typedef void *realloc_fn(void *, size_t);
typedef void *reallocarray_fn(void *, size_t, size_t);
typedef void *aligned_alloc_fn(size_t, size_t);
typedef int posix_memalign_fn(void **, size_t, size_t);
typedef void *memalign_fn(size_t, size_t);
typedef void *valloc_fn(size_t);
typedef void *pvalloc_fn(size_t);
typedef char *strdup_fn(const char *);
typedef char *strndup_fn(const char *, size_t);
typedef void *mmap_fn(void *, size_t, int, int, int, off_t);
typedef int pthread_create_fn(pthread_t *, const pthread_attr_t *, void *(*)(void *), void *);

/* True when this call is the one to fail. Counts it. */
static bool should_fail(enum kind k, void *caller)
{
    if (!counted || !atomic_load(&armed)) {
        return false;
    }
    unsigned long n = atomic_fetch_add(&calls, 1) + 1;
    atomic_fetch_add(&per_kind[k], 1);
    bool fail = fail_at != 0 && (n == fail_at || (fail_after && n > fail_at));
    if (fail && n == fail_at) {
        atomic_store(&failed_kind, (int)k);
        atomic_store(&failed_call, n);
        atomic_store(&failed_caller, caller);
    }
    return fail;
}

#define CALLER __builtin_return_address(0)

void *malloc(size_t size)
{
    if (resolving || should_fail(K_MALLOC, CALLER)) {
        errno = ENOMEM;
        return NULL;
    }
    NEXT(malloc)
    return next_malloc(size);
}

void *calloc(size_t count, size_t size)
{
    if (resolving || should_fail(K_CALLOC, CALLER)) {
        errno = ENOMEM;
        return NULL;
    }
    NEXT(calloc)
    return next_calloc(count, size);
}

void *realloc(void *ptr, size_t size)
{
    if (resolving || should_fail(K_REALLOC, CALLER)) {
        errno = ENOMEM;
        return NULL;
    }
    NEXT(realloc)
    return next_realloc(ptr, size);
}

void *reallocarray(void *ptr, size_t count, size_t size)
{
    if (should_fail(K_REALLOCARRAY, CALLER)) {
        errno = ENOMEM;
        return NULL;
    }
    NEXT(reallocarray)
    return next_reallocarray(ptr, count, size);
}

void *aligned_alloc(size_t alignment, size_t size)
{
    if (should_fail(K_ALIGNED_ALLOC, CALLER)) {
        errno = ENOMEM;
        return NULL;
    }
    NEXT(aligned_alloc)
    return next_aligned_alloc(alignment, size);
}

int posix_memalign(void **out, size_t alignment, size_t size)
{
    if (should_fail(K_POSIX_MEMALIGN, CALLER)) {
        return ENOMEM;
    }
    NEXT(posix_memalign)
    return next_posix_memalign(out, alignment, size);
}

void *memalign(size_t alignment, size_t size)
{
    if (should_fail(K_MEMALIGN, CALLER)) {
        errno = ENOMEM;
        return NULL;
    }
    NEXT(memalign)
    return next_memalign(alignment, size);
}

void *valloc(size_t size)
{
    if (should_fail(K_VALLOC, CALLER)) {
        errno = ENOMEM;
        return NULL;
    }
    NEXT(valloc)
    return next_valloc(size);
}

void *pvalloc(size_t size)
{
    if (should_fail(K_PVALLOC, CALLER)) {
        errno = ENOMEM;
        return NULL;
    }
    NEXT(pvalloc)
    return next_pvalloc(size);
}

char *strdup(const char *s)
{
    if (should_fail(K_STRDUP, CALLER)) {
        errno = ENOMEM;
        return NULL;
    }
    NEXT(strdup)
    return next_strdup(s);
}

char *strndup(const char *s, size_t n)
{
    if (should_fail(K_STRNDUP, CALLER)) {
        errno = ENOMEM;
        return NULL;
    }
    NEXT(strndup)
    return next_strndup(s, n);
}

void *mmap(void *addr, size_t length, int prot, int flags, int fd, off_t offset)
{
    if (should_fail(K_MMAP, CALLER)) {
        errno = ENOMEM;
        return MAP_FAILED;
    }
    NEXT(mmap)
    return next_mmap(addr, length, prot, flags, fd, offset);
}

/* A new thread's start routine and its argument, handed to counted_start. */
typedef struct thread_start {
    void *(*start)(void *);
    void *arg;
} thread_start;

static void *counted_start(void *p)
{
    thread_start s = *(thread_start *)p;
    free(p);
    counted = true;
    void *result = s.start(s.arg);
    counted = false;
    return result;
}

int pthread_create(pthread_t *thread, const pthread_attr_t *attr, void *(*start)(void *), void *arg)
{
    if (should_fail(K_PTHREAD_CREATE, CALLER)) {
        return EAGAIN;
    }
    NEXT(malloc)
    NEXT(pthread_create)
    thread_start *s = next_malloc(sizeof *s);
    if (s == NULL) {
        return EAGAIN;
    }
    *s = (thread_start){start, arg};
    int err = next_pthread_create(thread, attr, counted_start, s);
    if (err != 0) {
        free(s);
    }
    return err;
}

__attribute__((constructor)) static void fail_alloc_start(void)
{
    const char *spec = getenv("RAST_FAIL_ALLOC");
    if (spec != NULL) {
        char *end;
        fail_at = strtoul(spec, &end, 10);
        fail_after = *end == '+';
    }
    counted = true;
    atomic_store(&armed, true);
}

/* Where the failed call came from, as MODULE+0xOFFSET: the module's file
 * name without its folder, the offset from its load address. */
static void describe_caller(char *out, size_t size)
{
    void *caller = atomic_load(&failed_caller);
    Dl_info info;
    if (caller == NULL || dladdr(caller, &info) == 0 || info.dli_fname == NULL) {
        snprintf(out, size, "?");
        return;
    }
    const char *base = strrchr(info.dli_fname, '/');
    base = base != NULL ? base + 1 : info.dli_fname;
    snprintf(out, size, "%s+0x%lx", base,
             (unsigned long)((uintptr_t)caller - (uintptr_t)info.dli_fbase));
}

__attribute__((destructor)) static void fail_alloc_report(void)
{
    atomic_store(&armed, false);
    const char *path = getenv("RAST_ALLOC_LOG");
    if (path == NULL) {
        return;
    }
    /* open and dprintf: no stdio stream, so no buffer to allocate. */
    int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) {
        return;
    }
    dprintf(fd, "calls %lu\n", atomic_load(&calls));
    for (int k = 0; k < K_COUNT; k++) {
        dprintf(fd, "%s %lu\n", kind_names[k], atomic_load(&per_kind[k]));
    }
    int kind = atomic_load(&failed_kind);
    if (kind >= 0) {
        char where[512];
        describe_caller(where, sizeof where);
        dprintf(fd, "failed %lu %s %s\n", atomic_load(&failed_call), kind_names[kind], where);
    }
    close(fd);
}
