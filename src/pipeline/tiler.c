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

/* The calling thread writes a batch's counts for every primitive it bins,
 * while the workers read the other chunk's pointers for every primitive
 * they draw: each batch and chunk has a cache line of its own, or every
 * count written would take the line from the workers (false sharing;
 * geometry's frame was about a quarter slower with the two chunks in one
 * line). */
#define CACHE_LINE 64

/* Primitives in the order they were pushed, and the bin of each tile. */
struct rast_batch {
    _Alignas(CACHE_LINE) rast_prim *prims;
    uint32_t count, cap;
    bin *bins;         /* one per tile */
    uint32_t *touched; /* the tiles whose bin is not empty */
    uint32_t touched_count;
};

/* What one hand-over draws: its batches in order, the calling thread's
 * first (batches[0], RAST_TILER_CHUNK primitives), then those of a round
 * of setup tasks (batches[1 + k] for the task in slot k). */
#define CHUNK_BATCHES (1 + RAST_TILER_ROUND)

typedef struct chunk {
    _Alignas(CACHE_LINE) rast_batch *batches; /* CHUNK_BATCHES of them */
    uint32_t batch_count;                     /* in use: 1, or 1 + a round's tasks */
    uint32_t *tiles;                          /* the tiles some batch touches */
    uint32_t tile_count;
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
    /* The work handed over: a chunk to draw, or tasks when fn is set;
     * and with either, a round of setup tasks when setup_count > 0. */
    rast_task_fn fn;
    void *fn_ctx;
    chunk *current;
    bool all_tiles;
    uint32_t task_count;
    atomic_uint next_task;
    rast_setup_fn setup_fn;
    void *setup_ctx;
    size_t setup_first;   /* the first task's number */
    uint32_t setup_count; /* tasks in the round */
    chunk *setup_chunk;   /* where their batches are */
    atomic_uint next_setup;
    /* What each slot's task of the round returned, read by the calling
     * thread once the round is over. */
    rast_status setup_status[RAST_TILER_ROUND];
    rast_error *setup_err; /* RAST_TILER_ROUND of them */
    /* The frame's chunks (each on its own cache lines), and what only the
     * calling thread reads while it fills one. */
    chunk chunks[2];
    _Alignas(CACHE_LINE) int filling;
    uint32_t limit; /* the size of the batch being filled (FIRST_CHUNK, doubling) */
    size_t tile_cap;
    uint8_t *tile_mark; /* per tile, while a chunk's tiles are gathered */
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

/* Draw batch b's primitives in the tile at r, each record fetched a
 * little ahead of its turn. */
static void draw_bin(rast_tiler *t, rast_batch *b, uint32_t tile, rast_rect r,
                     rast_block_target *bt)
{
    bin *bn = &b->bins[tile];
    for (uint32_t k = 0; k < bn->count && k < PREFETCH_AHEAD; k++) {
        prefetch_prim(&b->prims[bn->idx[k]]);
    }
    for (uint32_t k = 0; k < bn->count; k++) {
        if (k + PREFETCH_AHEAD < bn->count) {
            prefetch_prim(&b->prims[bn->idx[k + PREFETCH_AHEAD]]);
        }
        rast_prim_raster(&b->prims[bn->idx[k]], r, t->kernel, bt);
    }
    bn->count = 0;
}

/* Whether some batch of c has primitives in tile. */
static bool tile_used(const chunk *c, uint32_t tile)
{
    for (uint32_t i = 0; i < c->batch_count; i++) {
        if (c->batches[i].bins[tile].count != 0) {
            return true;
        }
    }
    return false;
}

/* Draw chunk c's primitives in tile, batch after batch, clearing the tile
 * first if this is its first chunk; last: c is the frame's last chunk. */
static void draw_tile(rast_tiler *t, chunk *c, uint32_t tile, bool last, worker_slot *w)
{
    rast_rect r = tile_rect(t, tile);
    if (!t->cleared[tile] && last && !tile_used(c, tile)) {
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
    /* Each batch's bin of the tile is a record of its own, and each points
     * to an array of its own: ask for them all, and for each next batch's
     * array while one is drawn. */
    for (uint32_t i = 0; i < c->batch_count; i++) {
        __builtin_prefetch(&c->batches[i].bins[tile]);
    }
    for (uint32_t i = 0; i < c->batch_count; i++) {
        if (i + 1 < c->batch_count && c->batches[i + 1].bins[tile].count != 0) {
            __builtin_prefetch(c->batches[i + 1].bins[tile].idx);
        }
        draw_bin(t, &c->batches[i], tile, r, &bt);
    }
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

/* Run the round's setup tasks until none is left; called by the workers
 * and by the calling thread. */
static void run_setup_tasks(rast_tiler *t, uint32_t count)
{
    for (;;) {
        uint32_t slot = atomic_fetch_add(&t->next_setup, 1u);
        if (slot >= count) {
            return;
        }
        rast_batch *b = &t->setup_chunk->batches[1 + slot];
        t->setup_status[slot] =
            t->setup_fn(t->setup_ctx, t->setup_first + slot, b, &t->setup_err[slot]);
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
        uint32_t setups = t->setup_count;
        pthread_mutex_unlock(&t->lock);
        /* Tiles first: the calling thread starts on the round's setup
         * tasks at once, and the workers join it once the chunk before is
         * drawn (the draw is the longer part for large primitives). */
        for (;;) {
            uint32_t i = atomic_fetch_add(&t->next_task, 1u);
            if (i >= n) {
                break;
            }
            if (fn != NULL) {
                fn(ctx, i);
            } else {
                draw_tile(t, c, all ? i : c->tiles[i], all, w);
            }
        }
        run_setup_tasks(t, setups);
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

/* The tiles some batch of c touches, each once, into c->tiles. */
static void gather_tiles(rast_tiler *t, chunk *c)
{
    c->tile_count = 0;
    for (uint32_t i = 0; i < c->batch_count; i++) {
        const rast_batch *b = &c->batches[i];
        for (uint32_t k = 0; k < b->touched_count; k++) {
            uint32_t tile = b->touched[k];
            if (!t->tile_mark[tile]) {
                t->tile_mark[tile] = 1;
                c->tiles[c->tile_count++] = tile;
            }
        }
    }
    for (uint32_t k = 0; k < c->tile_count; k++) {
        t->tile_mark[c->tiles[k]] = 0;
    }
}

/* Hand the workers chunk c to draw (NULL: nothing), every tile of the
 * frame when all_tiles, with the round of setup_count tasks set in t;
 * call with the lock held and the workers idle. Unlocks. */
static void publish_locked(rast_tiler *t, chunk *c, bool all_tiles, uint32_t setup_count)
{
    if (c != NULL && !all_tiles) {
        gather_tiles(t, c);
    }
    t->fn = NULL;
    t->current = c;
    t->all_tiles = all_tiles;
    t->task_count = c == NULL   ? 0u
                    : all_tiles ? (uint32_t)(t->tiles_x * t->tiles_y)
                                : c->tile_count;
    t->setup_count = setup_count;
    atomic_store(&t->next_setup, 0u);
    atomic_store(&t->next_task, 0u);
    atomic_store(&t->busy, t->threads);
    atomic_fetch_add(&t->generation, 1ul);
    pthread_cond_broadcast(&t->wake);
    pthread_mutex_unlock(&t->lock);
}

static void submit(rast_tiler *t, chunk *c, bool all_tiles)
{
    lock_when_idle(t);
    publish_locked(t, c, all_tiles, 0);
}

/* Empty chunk c's batches (their bins were emptied as they were drawn). */
static void chunk_reset(chunk *c)
{
    for (uint32_t i = 0; i < c->batch_count; i++) {
        c->batches[i].count = 0;
        c->batches[i].touched_count = 0;
    }
    c->batch_count = 1;
    c->tile_count = 0;
}

static int chunk_index(const rast_tiler *t, const chunk *c)
{
    return c == &t->chunks[0] ? 0 : 1;
}

static chunk *other_chunk(rast_tiler *t, const chunk *c)
{
    return &t->chunks[chunk_index(t, c) ^ 1];
}

static void batch_free(rast_batch *b, size_t tiles)
{
    for (size_t i = 0; b->bins != NULL && i < tiles; i++) {
        free(b->bins[i].idx);
    }
    free(b->bins);
    free(b->touched);
    free(b->prims);
    memset(b, 0, sizeof *b);
}

static void chunk_free(chunk *c, size_t tiles)
{
    for (int i = 0; c->batches != NULL && i < CHUNK_BATCHES; i++) {
        batch_free(&c->batches[i], tiles);
    }
    free(c->batches);
    free(c->tiles);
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
    free(t->tile_mark);
    free(t->setup_err);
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
    atomic_init(&t->next_setup, 0u);
    t->workers = zalloc_aligned((size_t)threads, sizeof *t->workers);
    t->setup_err = calloc(RAST_TILER_ROUND, sizeof *t->setup_err);
    bool made = t->workers != NULL && t->setup_err != NULL;
    for (int i = 0; made && i < 2; i++) {
        t->chunks[i].batches = zalloc_aligned(CHUNK_BATCHES, sizeof(rast_batch));
        t->chunks[i].batch_count = 1;
        made = t->chunks[i].batches != NULL;
    }
    if (!made) {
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

/* Room for `tiles` bins in batch b, which had room for old_tiles. */
static bool batch_grow_tiles(rast_batch *b, size_t old_tiles, size_t tiles)
{
    bin *bins = realloc(b->bins, tiles * sizeof *bins);
    if (bins != NULL) {
        memset(bins + old_tiles, 0, (tiles - old_tiles) * sizeof *bins);
        b->bins = bins;
    }
    uint32_t *touched = realloc(b->touched, tiles * sizeof *touched);
    if (touched != NULL) {
        b->touched = touched;
    }
    return bins != NULL && touched != NULL;
}

/* Room for `tiles` tiles in every batch made so far (the calling thread's
 * always), in both chunks, and in the per-tile arrays. */
static rast_status grow_tiles(rast_tiler *t, size_t tiles, rast_error *err)
{
    if (tiles <= t->tile_cap) {
        return RAST_OK;
    }
    bool ok = true;
    for (int i = 0; i < 2; i++) {
        chunk *c = &t->chunks[i];
        for (int k = 0; ok && k < CHUNK_BATCHES; k++) {
            if (k == 0 || c->batches[k].bins != NULL) {
                ok = batch_grow_tiles(&c->batches[k], t->tile_cap, tiles);
            }
        }
        uint32_t *list = ok ? realloc(c->tiles, tiles * sizeof *list) : NULL;
        if (list != NULL) {
            c->tiles = list;
        }
        ok = list != NULL;
    }
    uint8_t *mark = ok ? realloc(t->tile_mark, tiles) : NULL;
    if (mark != NULL) {
        memset(mark + t->tile_cap, 0, tiles - t->tile_cap);
        t->tile_mark = mark;
    }
    uint8_t *cleared = mark != NULL ? realloc(t->cleared, tiles) : NULL;
    if (cleared != NULL) {
        t->cleared = cleared;
    }
    uint32_t *floor =
        cleared != NULL ? realloc(t->floor, tiles * FLOORS_PER_TILE * sizeof *floor) : NULL;
    if (floor != NULL) {
        t->floor = floor;
    }
    if (floor == NULL) {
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
        chunk_reset(&t->chunks[i]);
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
    chunk_reset(&t->chunks[t->filling]);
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

static inline rast_status bin_push(rast_batch *b, uint32_t tile, uint32_t id, rast_error *err)
{
    bin *bn = &b->bins[tile];
    if (bn->count == bn->cap) {
        rast_status st = bin_grow(bn, err);
        if (st != RAST_OK) {
            return st;
        }
    }
    if (bn->count == 0) {
        b->touched[b->touched_count++] = tile;
    }
    bn->idx[bn->count++] = id;
    return RAST_OK;
}

/* rast_tiler_next when the calling thread's batch is full or not yet
 * made. */
static __attribute__((noinline)) rast_prim *next_slow(rast_tiler *t)
{
    if (t->chunks[t->filling].batches[0].count == t->limit) {
        flush(t);
    }
    rast_batch *b = &t->chunks[t->filling].batches[0];
    if (b->prims == NULL) {
        /* Made when first needed, so that running out of memory is an error
         * of the object being drawn. Megabytes touched for the first time in
         * the first frame: on huge pages where the system has them
         * (image/pages.h). */
        b->prims = rast_pages_zeroed_(RAST_TILER_CHUNK, sizeof *b->prims);
        if (b->prims == NULL) {
            return NULL;
        }
        b->cap = RAST_TILER_CHUNK;
    }
    return &b->prims[b->count];
}

rast_prim *rast_tiler_next(rast_tiler *t)
{
    const rast_batch *b = &t->chunks[t->filling].batches[0];
    if (b->count != t->limit && b->prims != NULL) {
        return &b->prims[b->count]; /* nearly always */
    }
    return next_slow(t);
}

rast_status rast_batch_commit(const rast_tiler *t, rast_batch *b, rast_error *err)
{
    uint32_t id = b->count++;
    const rast_prim *p = &b->prims[id];
    /* The box lies inside the framebuffer (rast_prim_finish): unsigned
     * division by a power of two is a shift. */
    int tx0 = (int)((uint32_t)p->x0 / RAST_TILE_SIZE);
    int tx1 = (int)((uint32_t)(p->x1 - 1) / RAST_TILE_SIZE);
    int ty0 = (int)((uint32_t)p->y0 / RAST_TILE_SIZE);
    int ty1 = (int)((uint32_t)(p->y1 - 1) / RAST_TILE_SIZE);
    if (tx0 == tx1 && ty0 == ty1) {
        return bin_push(b, (uint32_t)(ty0 * t->tiles_x + tx0), id, err); /* most primitives */
    }
    for (int ty = ty0; ty <= ty1; ty++) {
        for (int tx = tx0; tx <= tx1; tx++) {
            uint32_t tile = (uint32_t)(ty * t->tiles_x + tx);
            if (!touches(p, tile_rect(t, tile))) {
                continue;
            }
            rast_status st = bin_push(b, tile, id, err);
            if (st != RAST_OK) {
                return st;
            }
        }
    }
    return RAST_OK;
}

rast_status rast_tiler_commit(rast_tiler *t, rast_error *err)
{
    return rast_batch_commit(t, &t->chunks[t->filling].batches[0], err);
}

rast_status rast_batch_reserve(rast_batch *b, size_t n, rast_error *err)
{
    if (n <= b->cap) {
        return RAST_OK;
    }
    /* Tasks differ by a few primitives (where a triangle's pieces end):
     * rounded up, the first of them sizes the batch for the others. */
    size_t cap = (n + 255) / 256 * 256;
    free(b->prims);
    b->cap = 0;
    b->prims = cap <= UINT32_MAX ? rast_pages_zeroed_(cap, sizeof *b->prims) : NULL;
    if (b->prims == NULL) {
        return rast_error_set(err, RAST_ENOMEM, "error: out of memory for the primitives");
    }
    b->cap = (uint32_t)cap;
    return RAST_OK;
}

rast_prim *rast_batch_next(rast_batch *b)
{
    return &b->prims[b->count];
}

/* Make the batches of a round of `count` tasks in chunk c ready: emptied,
 * with room for the frame's tiles. */
static rast_status round_batches(rast_tiler *t, chunk *c, uint32_t count, rast_error *err)
{
    chunk_reset(c);
    for (uint32_t k = 1; k <= count; k++) {
        rast_batch *b = &c->batches[k];
        if (b->bins == NULL && !batch_grow_tiles(b, 0, t->tile_cap)) {
            return rast_error_set(err, RAST_ENOMEM, "error: out of memory for the tiles");
        }
    }
    c->batch_count = 1 + count;
    return RAST_OK;
}

/* One round: tasks first .. first + count - 1 set up into chunk `into`
 * by the workers and the calling thread, while the workers also draw
 * chunk `draw` (NULL: none). Returns once the round is done: the first
 * failed task's error, in task order. */
static rast_status run_round(rast_tiler *t, chunk *draw, chunk *into, rast_setup_fn fn, void *ctx,
                             size_t first, uint32_t count, rast_error *err)
{
    lock_when_idle(t);
    rast_status st = round_batches(t, into, count, err);
    if (st != RAST_OK) {
        pthread_mutex_unlock(&t->lock);
        return st;
    }
    t->setup_fn = fn;
    t->setup_ctx = ctx;
    t->setup_first = first;
    t->setup_chunk = into;
    publish_locked(t, draw, false, count);
    run_setup_tasks(t, count);
    lock_when_idle(t);
    t->setup_count = 0;
    pthread_mutex_unlock(&t->lock);
    for (uint32_t k = 0; k < count; k++) {
        if (t->setup_status[k] != RAST_OK) {
            if (err != NULL) {
                *err = t->setup_err[k];
            }
            return t->setup_status[k];
        }
    }
    return RAST_OK;
}

#define FIRST_ROUND 2

static uint32_t next_round(uint32_t round)
{
    return round < RAST_TILER_ROUND / 2 ? 2 * round : RAST_TILER_ROUND;
}

rast_status rast_tiler_setup(rast_tiler *t, rast_setup_fn fn, void *ctx, size_t tasks,
                             rast_error *err)
{
    chunk *into = &t->chunks[t->filling], *draw = NULL;
    if (into->batches[0].count > 0) {
        draw = into; /* what the calling thread queued goes first */
        into = other_chunk(t, into);
    }
    /* The first round has nothing to draw beside it: it is short, and each
     * next one twice as long, as the calling thread's chunks are. */
    uint32_t round = FIRST_ROUND;
    for (size_t first = 0; first < tasks; first += round, round = next_round(round)) {
        size_t left = tasks - first;
        uint32_t count = left < round ? (uint32_t)left : round;
        rast_status st = run_round(t, draw, into, fn, ctx, first, count, err);
        if (st != RAST_OK) {
            t->filling = chunk_index(t, into); /* rast_tiler_finish draws it */
            return st;
        }
        draw = into;
        into = other_chunk(t, into);
    }
    /* The last round is drawn while the calling thread fills the other
     * chunk, which the last round's workers have finished drawing. */
    if (draw != NULL) {
        submit(t, draw, false);
        t->filling = chunk_index(t, into);
        chunk_reset(into);
    }
    return RAST_OK;
}

void rast_tiler_parallel(rast_tiler *t, rast_task_fn fn, void *ctx, size_t tasks)
{
    lock_when_idle(t);
    t->setup_count = 0;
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
