/*
 * The tiler: chunks of binned primitives, and the worker threads that draw
 * them tile by tile (see pipeline/tiler.h).
 *
 * Hand-over. The caller fills one chunk while the workers draw the other.
 * submit() waits until every worker has finished the previous chunk, then
 * publishes the new one under the lock and wakes them; each worker takes
 * tiles from a shared counter until none is left, and the last one to
 * finish signals the caller. The lock orders everything a chunk holds
 * (written by the caller before submit, read by the workers after they
 * wake), and every pixel is written by the one worker that took its tile.
 */
#include "pipeline/tiler.h"

#include "image/pages.h"
#include "pipeline/tile_fill.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define WORKER_STACK (512 * 1024)

/* The first chunk of a frame holds FIRST_CHUNK primitives, and each next
 * one twice as many up to RAST_TILER_CHUNK. With full chunks only, the
 * workers waited for the whole first chunk of every frame, and a mesh of a
 * few chunks was set up and drawn nearly one after the other; a short
 * first chunk starts them early, and the doubling keeps the hand-overs few
 * (each costs a wake-up, and with more threads than cores the workers then
 * compete with the calling thread). Where chunks end never changes a
 * pixel: a tile's primitives are drawn in the order they were pushed,
 * chunk after chunk. */
#define FIRST_CHUNK 2048

/* The depth floors of one tile (block.h keeps them tile by tile). */
_Static_assert(RAST_TILE_SIZE == RAST_FLOOR_TILE, "the floors are laid out by the tiler's tiles");
#define FLOORS_PER_TILE ((RAST_TILE_SIZE / RAST_BLOCK_SIZE) * (RAST_TILE_SIZE / RAST_BLOCK_SIZE))

typedef struct bin {
    uint32_t *idx;
    uint32_t count, cap;
} bin;

/* The calling thread writes a chunk's counts for every primitive it bins,
 * while the workers read the other chunk's pointers for every primitive
 * they draw: each chunk has a cache line of its own, or every count
 * written would take the line from the workers (false sharing; geometry's
 * frame was about a quarter slower with the two chunks in one line). */
#define CACHE_LINE 64

typedef struct chunk {
    _Alignas(CACHE_LINE) rast_prim *prims; /* RAST_TILER_CHUNK of them */
    uint32_t count;
    bin *bins;         /* one per tile */
    uint32_t *touched; /* the tiles whose bin is not empty */
    uint32_t touched_count;
} chunk;

/* Counters of one worker, a cache line each so that they share none. */
typedef struct worker_slot {
    _Alignas(CACHE_LINE) rast_tiler *tiler;
    pthread_t thread;
    uint64_t tested, written;
    bool streamed; /* cleared a tile with streaming stores since the last fence */
} worker_slot;

struct rast_tiler {
    int threads, started;
    worker_slot *workers;
    pthread_mutex_t lock;
    pthread_cond_t wake, done;
    /* Hand-overs so far: written under the lock, also read without it by
     * workers that wait a moment before they sleep (wait_for_work). */
    atomic_ulong generation;
    atomic_int busy; /* workers still drawing the current one (changed under the lock) */
    bool quit;
    /* The work handed over: a chunk to draw, or tasks when fn is set. */
    rast_task_fn fn;
    void *fn_ctx;
    chunk *current;
    bool all_tiles;
    uint32_t task_count;
    atomic_uint next_task;
    /* The frame's chunks (each on its own cache lines), and what only the
     * calling thread reads while it fills one. */
    chunk chunks[2];
    _Alignas(CACHE_LINE) int filling;
    uint32_t limit; /* the size of the chunk being filled (FIRST_CHUNK, doubling) */
    size_t tile_cap;
    /* What the workers read, set when a frame begins. */
    _Alignas(CACHE_LINE) uint8_t *cleared; /* per tile: drawn (and so cleared) this frame */
    rast_framebuffer *fb;
    int tiles_x, tiles_y;
    uint8_t clear_row[4 * RAST_TILE_SIZE]; /* one tile's row of the background */
    uint32_t depth_clear;
    /* The depth floor of every 8 x 8 block (block.h), tile by tile, set to
     * depth_clear with its tile's pixels. */
    uint32_t *floor;
    double zr;
    rast_block_kernel kernel;
    struct rast_probes *probes;
};

/* calloc for the aligned structures above (calloc promises only 16 bytes). */
static void *zalloc_aligned(size_t count, size_t size)
{
    if (count != 0 && size > SIZE_MAX / count) {
        return NULL;
    }
    size_t bytes = (count * size + CACHE_LINE - 1) / CACHE_LINE * CACHE_LINE;
    void *p = aligned_alloc(CACHE_LINE, bytes);
    if (p != NULL) {
        memset(p, 0, bytes);
    }
    return p;
}

static rast_rect tile_rect(const rast_tiler *t, uint32_t tile)
{
    int tx = (int)(tile % (uint32_t)t->tiles_x), ty = (int)(tile / (uint32_t)t->tiles_x);
    rast_rect r = {tx * RAST_TILE_SIZE, ty * RAST_TILE_SIZE, (tx + 1) * RAST_TILE_SIZE,
                   (ty + 1) * RAST_TILE_SIZE};
    r.x1 = r.x1 < t->fb->width ? r.x1 : t->fb->width;
    r.y1 = r.y1 < t->fb->height ? r.y1 : t->fb->height;
    return r;
}

/* The pixels of the tile at r, and the depth floors of its blocks. */
static void clear_tile(const rast_tiler *t, uint32_t tile, rast_rect r)
{
    rast_framebuffer *fb = t->fb;
    size_t n = (size_t)(r.x1 - r.x0);
    for (int y = r.y0; y < r.y1; y++) {
        size_t at = (size_t)y * (size_t)fb->width + (size_t)r.x0;
        memcpy(fb->rgba + 4 * at, t->clear_row, 4 * n);
        for (size_t x = 0; x < n; x++) {
            fb->depth[at + x] = t->depth_clear;
        }
    }
    uint32_t *floor = t->floor + (size_t)tile * FLOORS_PER_TILE;
    for (int k = 0; k < FLOORS_PER_TILE; k++) {
        floor[k] = t->depth_clear;
    }
}

/* How many primitives of a bin ahead of the one being drawn are fetched
 * into the cache. The calling thread wrote them, most recently on the
 * other core, so the first read of each record would otherwise wait for
 * its lines to come across. */
#define PREFETCH_AHEAD 2

/* Ask for every cache line of p's record. */
static void prefetch_prim(const rast_prim *p)
{
    const char *bytes = (const char *)p;
    for (size_t at = 0; at < sizeof *p; at += CACHE_LINE) {
        __builtin_prefetch(bytes + at);
    }
    __builtin_prefetch(bytes + sizeof *p - 1);
}

/* The background of a tile the frame never draws, written around the
 * cache (tile_fill.h); its floors are not needed. */
static void clear_untouched_tile(const rast_tiler *t, rast_rect r)
{
    rast_framebuffer *fb = t->fb;
    uint32_t background;
    memcpy(&background, t->clear_row, sizeof background);
    size_t n = (size_t)(r.x1 - r.x0);
    for (int y = r.y0; y < r.y1; y++) {
        size_t at = (size_t)y * (size_t)fb->width + (size_t)r.x0;
        rast_fill_streaming(fb->rgba + 4 * at, n, background);
        rast_fill_streaming(fb->depth + at, n, t->depth_clear);
    }
}

/* Draw chunk c's primitives in tile, clearing the tile first if this is
 * its first chunk; last: c is the frame's last chunk. */
static void draw_tile(rast_tiler *t, chunk *c, uint32_t tile, bool last, worker_slot *w)
{
    rast_rect r = tile_rect(t, tile);
    bin *b = &c->bins[tile];
    if (!t->cleared[tile] && last && b->count == 0) {
        clear_untouched_tile(t, r);
        t->cleared[tile] = 1;
        w->streamed = true;
        return;
    }
    if (!t->cleared[tile]) {
        clear_tile(t, tile, r);
        t->cleared[tile] = 1;
    }
    rast_block_target bt = rast_block_target_of(t->fb, t->zr);
    bt.probes = t->probes;
    bt.floor = t->floor + (size_t)tile * FLOORS_PER_TILE;
    for (uint32_t k = 0; k < b->count && k < PREFETCH_AHEAD; k++) {
        prefetch_prim(&c->prims[b->idx[k]]);
    }
    for (uint32_t k = 0; k < b->count; k++) {
        if (k + PREFETCH_AHEAD < b->count) {
            prefetch_prim(&c->prims[b->idx[k + PREFETCH_AHEAD]]);
        }
        rast_prim_raster(&c->prims[b->idx[k]], r, t->kernel, &bt);
    }
    b->count = 0;
    w->tested += bt.tested;
    w->written += bt.written;
}

/* Before sleeping on the condition variable, a worker watches for the next
 * hand-over for a few microseconds: the caller usually has the next chunk
 * ready by then, and waking a sleeping thread costs far more than that on
 * a virtual machine. */
#define SPIN_CHECKS 500

static void wait_for_work(rast_tiler *t, unsigned long seen)
{
    for (int i = 0; i < SPIN_CHECKS && atomic_load(&t->generation) == seen; i++) {
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();
#endif
    }
}

static void *worker_main(void *arg)
{
    worker_slot *w = arg;
    rast_tiler *t = w->tiler;
    unsigned long seen = 0;
    for (;;) {
        wait_for_work(t, seen);
        pthread_mutex_lock(&t->lock);
        while (!t->quit && atomic_load(&t->generation) == seen) {
            pthread_cond_wait(&t->wake, &t->lock);
        }
        if (t->quit) {
            pthread_mutex_unlock(&t->lock);
            return NULL;
        }
        seen = atomic_load(&t->generation);
        chunk *c = t->current;
        bool all = t->all_tiles;
        uint32_t n = t->task_count;
        rast_task_fn fn = t->fn;
        void *ctx = t->fn_ctx;
        pthread_mutex_unlock(&t->lock);
        for (;;) {
            uint32_t i = atomic_fetch_add(&t->next_task, 1u);
            if (i >= n) {
                break;
            }
            if (fn != NULL) {
                fn(ctx, i);
            } else {
                draw_tile(t, c, all ? i : c->touched[i], all, w);
            }
        }
        if (w->streamed) {
            rast_fill_fence(); /* before the lock hands the tiles back */
            w->streamed = false;
        }
        pthread_mutex_lock(&t->lock);
        if (atomic_fetch_sub(&t->busy, 1) == 1) {
            pthread_cond_signal(&t->done);
        }
        pthread_mutex_unlock(&t->lock);
    }
}

/* Wait for the chunk being drawn; call with the lock held. */
static void wait_idle_locked(rast_tiler *t)
{
    while (atomic_load(&t->busy) > 0) {
        pthread_cond_wait(&t->done, &t->lock);
    }
}

/* The caller's wait, with the same short watch before it sleeps. */
static void lock_when_idle(rast_tiler *t)
{
    for (int i = 0; i < SPIN_CHECKS && atomic_load(&t->busy) > 0; i++) {
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();
#endif
    }
    pthread_mutex_lock(&t->lock);
    wait_idle_locked(t);
}

static void submit(rast_tiler *t, chunk *c, bool all_tiles)
{
    lock_when_idle(t);
    t->fn = NULL;
    t->current = c;
    t->all_tiles = all_tiles;
    t->task_count = all_tiles ? (uint32_t)(t->tiles_x * t->tiles_y) : c->touched_count;
    atomic_store(&t->next_task, 0u);
    atomic_store(&t->busy, t->threads);
    atomic_fetch_add(&t->generation, 1ul);
    pthread_cond_broadcast(&t->wake);
    pthread_mutex_unlock(&t->lock);
}

static void chunk_free(chunk *c, size_t tiles)
{
    for (size_t i = 0; c->bins != NULL && i < tiles; i++) {
        free(c->bins[i].idx);
    }
    free(c->bins);
    free(c->touched);
    free(c->prims);
    memset(c, 0, sizeof *c);
}

static void stop_workers(rast_tiler *t)
{
    pthread_mutex_lock(&t->lock);
    t->quit = true;
    pthread_cond_broadcast(&t->wake);
    pthread_mutex_unlock(&t->lock);
    for (int i = 0; i < t->started; i++) {
        pthread_join(t->workers[i].thread, NULL);
    }
    t->started = 0;
}

void rast_tiler_destroy(rast_tiler *t)
{
    if (t == NULL) {
        return;
    }
    stop_workers(t);
    pthread_mutex_destroy(&t->lock);
    pthread_cond_destroy(&t->wake);
    pthread_cond_destroy(&t->done);
    for (int i = 0; i < 2; i++) {
        chunk_free(&t->chunks[i], t->tile_cap);
    }
    free(t->cleared);
    free(t->floor);
    free(t->workers);
    free(t);
}

rast_status rast_tiler_create(int threads, rast_tiler **out, rast_error *err)
{
    *out = NULL;
    rast_tiler *t = zalloc_aligned(1, sizeof *t);
    if (t == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "error: out of memory for the renderer");
    }
    t->threads = threads;
    pthread_mutex_init(&t->lock, NULL);
    pthread_cond_init(&t->wake, NULL);
    pthread_cond_init(&t->done, NULL);
    atomic_init(&t->next_task, 0u);
    atomic_init(&t->generation, 0ul);
    atomic_init(&t->busy, 0);
    t->workers = zalloc_aligned((size_t)threads, sizeof *t->workers);
    if (t->workers == NULL) {
        rast_tiler_destroy(t);
        return rast_error_set(err, RAST_ENOMEM, "error: out of memory for the renderer");
    }
    /* A worker needs little stack (a block's job and its vectors); asking
     * for less than the usual 8 MiB keeps many threads cheap in address
     * space, which matters under a memory limit. */
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    pthread_attr_setstacksize(&attr, WORKER_STACK);
    for (int i = 0; i < threads; i++) {
        t->workers[i].tiler = t;
        if (pthread_create(&t->workers[i].thread, &attr, worker_main, &t->workers[i]) != 0) {
            pthread_attr_destroy(&attr);
            rast_tiler_destroy(t);
            return rast_error_set(err, RAST_ENOMEM,
                                  "error: out of memory: cannot start %d rendering threads",
                                  threads);
        }
        t->started++;
    }
    pthread_attr_destroy(&attr);
    *out = t;
    return RAST_OK;
}

/* Room for `tiles` bins in both chunks and their flags. */
static rast_status grow_tiles(rast_tiler *t, size_t tiles, rast_error *err)
{
    if (tiles <= t->tile_cap) {
        return RAST_OK;
    }
    for (int i = 0; i < 2; i++) {
        chunk *c = &t->chunks[i];
        bin *bins = realloc(c->bins, tiles * sizeof *bins);
        if (bins != NULL) {
            memset(bins + t->tile_cap, 0, (tiles - t->tile_cap) * sizeof *bins);
            c->bins = bins;
        }
        uint32_t *touched = realloc(c->touched, tiles * sizeof *touched);
        if (touched != NULL) {
            c->touched = touched;
        }
        if (bins == NULL || touched == NULL) {
            return rast_error_set(err, RAST_ENOMEM, "error: out of memory for the tiles");
        }
    }
    uint8_t *cleared = realloc(t->cleared, tiles);
    if (cleared != NULL) {
        t->cleared = cleared;
    }
    uint32_t *floor = realloc(t->floor, tiles * FLOORS_PER_TILE * sizeof *floor);
    if (floor != NULL) {
        t->floor = floor;
    }
    if (cleared == NULL || floor == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "error: out of memory for the tiles");
    }
    t->tile_cap = tiles;
    return RAST_OK;
}

void rast_tiler_set_probes(rast_tiler *t, struct rast_probes *probes)
{
    t->probes = probes;
}

rast_status rast_tiler_begin(rast_tiler *t, rast_framebuffer *fb, double zr,
                             const uint8_t background[4], uint32_t depth_clear, rast_block_kernel k,
                             rast_error *err)
{
    t->fb = fb;
    t->zr = zr;
    t->tiles_x = (fb->width + RAST_TILE_SIZE - 1) / RAST_TILE_SIZE;
    t->tiles_y = (fb->height + RAST_TILE_SIZE - 1) / RAST_TILE_SIZE;
    size_t tiles = (size_t)t->tiles_x * (size_t)t->tiles_y;
    rast_status st = grow_tiles(t, tiles, err);
    if (st != RAST_OK) {
        return st;
    }
    memset(t->cleared, 0, tiles);
    for (int x = 0; x < RAST_TILE_SIZE; x++) {
        memcpy(t->clear_row + 4 * x, background, 4);
    }
    t->depth_clear = depth_clear;
    t->kernel = k;
    t->filling = 0;
    t->limit = FIRST_CHUNK;
    for (int i = 0; i < 2; i++) {
        t->chunks[i].count = 0;
        t->chunks[i].touched_count = 0;
    }
    for (int i = 0; i < t->threads; i++) {
        t->workers[i].tested = 0;
        t->workers[i].written = 0;
    }
    return RAST_OK;
}

/* Hand the chunk being filled to the workers and start the other. */
static void flush(rast_tiler *t)
{
    submit(t, &t->chunks[t->filling], false);
    t->limit = t->limit < RAST_TILER_CHUNK / 2 ? 2 * t->limit : RAST_TILER_CHUNK;
    t->filling ^= 1;
    chunk *next = &t->chunks[t->filling];
    next->count = 0;
    next->touched_count = 0;
}

/* Whether p can reach the pixels of tile r: false when the whole tile is
 * outside one edge (a large triangle's box holds many tiles it misses). */
static bool touches(const rast_prim *p, rast_rect r)
{
    for (int i = 0; i < p->s.edge_count; i++) {
        const rast_edge *e = &p->s.edge[i];
        int64_t x = e->a > 0 ? r.x1 - 1 : r.x0, y = e->b > 0 ? r.y1 - 1 : r.y0;
        if (e->c + e->a * x + e->b * y <= 0) {
            return false;
        }
    }
    return true;
}

/* Room for one more index in bin b: its array doubled (kept out of line,
 * since it runs only while the bins grow in the first frames). */
static __attribute__((noinline)) rast_status bin_grow(bin *b, rast_error *err)
{
    uint32_t cap = b->cap < 16 ? 16 : b->cap * 2;
    uint32_t *idx = realloc(b->idx, cap * sizeof *idx);
    if (idx == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "error: out of memory for the tiles");
    }
    b->idx = idx;
    b->cap = cap;
    return RAST_OK;
}

static inline rast_status bin_push(chunk *c, uint32_t tile, uint32_t id, rast_error *err)
{
    bin *b = &c->bins[tile];
    if (b->count == b->cap) {
        rast_status st = bin_grow(b, err);
        if (st != RAST_OK) {
            return st;
        }
    }
    if (b->count == 0) {
        c->touched[c->touched_count++] = tile;
    }
    b->idx[b->count++] = id;
    return RAST_OK;
}

/* rast_tiler_next when the chunk being filled is full or not yet made. */
static __attribute__((noinline)) rast_prim *next_slow(rast_tiler *t)
{
    if (t->chunks[t->filling].count == t->limit) {
        flush(t);
    }
    chunk *c = &t->chunks[t->filling];
    if (c->prims == NULL) {
        /* Made when first needed, so that running out of memory is an error
         * of the object being drawn. Megabytes touched for the first time in
         * the first frame: on huge pages where the system has them
         * (image/pages.h). */
        c->prims = rast_pages_zeroed_(RAST_TILER_CHUNK, sizeof *c->prims);
        if (c->prims == NULL) {
            return NULL;
        }
    }
    return &c->prims[c->count];
}

rast_prim *rast_tiler_next(rast_tiler *t)
{
    const chunk *c = &t->chunks[t->filling];
    if (c->count != t->limit && c->prims != NULL) {
        return &c->prims[c->count]; /* nearly always */
    }
    return next_slow(t);
}

rast_status rast_tiler_commit(rast_tiler *t, rast_error *err)
{
    chunk *c = &t->chunks[t->filling];
    uint32_t id = c->count++;
    const rast_prim *p = &c->prims[id];
    /* The box lies inside the framebuffer (rast_prim_finish): unsigned
     * division by a power of two is a shift. */
    int tx0 = (int)((uint32_t)p->x0 / RAST_TILE_SIZE);
    int tx1 = (int)((uint32_t)(p->x1 - 1) / RAST_TILE_SIZE);
    int ty0 = (int)((uint32_t)p->y0 / RAST_TILE_SIZE);
    int ty1 = (int)((uint32_t)(p->y1 - 1) / RAST_TILE_SIZE);
    if (tx0 == tx1 && ty0 == ty1) {
        return bin_push(c, (uint32_t)(ty0 * t->tiles_x + tx0), id, err); /* most primitives */
    }
    for (int ty = ty0; ty <= ty1; ty++) {
        for (int tx = tx0; tx <= tx1; tx++) {
            uint32_t tile = (uint32_t)(ty * t->tiles_x + tx);
            if (!touches(p, tile_rect(t, tile))) {
                continue;
            }
            rast_status st = bin_push(c, tile, id, err);
            if (st != RAST_OK) {
                return st;
            }
        }
    }
    return RAST_OK;
}

void rast_tiler_parallel(rast_tiler *t, rast_task_fn fn, void *ctx, size_t tasks)
{
    lock_when_idle(t);
    t->fn = fn;
    t->fn_ctx = ctx;
    t->task_count = (uint32_t)tasks;
    atomic_store(&t->next_task, 0u);
    atomic_store(&t->busy, t->threads);
    atomic_fetch_add(&t->generation, 1ul);
    pthread_cond_broadcast(&t->wake);
    pthread_mutex_unlock(&t->lock);
    for (;;) {
        uint32_t i = atomic_fetch_add(&t->next_task, 1u);
        if (i >= tasks) {
            break;
        }
        fn(ctx, i);
    }
    lock_when_idle(t);
    pthread_mutex_unlock(&t->lock);
}

/* Wait for the workers, then add up their pixel counts. */
static void wait_and_count(rast_tiler *t, uint64_t *tested, uint64_t *written)
{
    lock_when_idle(t);
    pthread_mutex_unlock(&t->lock);
    *tested = 0;
    *written = 0;
    for (int i = 0; i < t->threads; i++) {
        *tested += t->workers[i].tested;
        *written += t->workers[i].written;
    }
}

void rast_tiler_sync(rast_tiler *t, uint64_t *tested, uint64_t *written)
{
    flush(t);
    wait_and_count(t, tested, written);
}

void rast_tiler_finish(rast_tiler *t, uint64_t *tested, uint64_t *written)
{
    submit(t, &t->chunks[t->filling], true);
    wait_and_count(t, tested, written);
}
