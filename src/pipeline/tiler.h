/*
 * pipeline/tiler.h - the back end of the pipeline: primitives binned into
 * 64 x 64 tiles and rasterised by a pool of worker threads.
 *
 * The caller (the front end, render.c) pushes set-up primitives in the
 * scene's order. Each goes into a batch of a chunk, and into the batch's
 * bin of every tile its box touches. When a chunk is full it is handed to
 * the workers, which take tiles one at a time and draw each tile's bins
 * start to finish, batch after batch, so within a pixel the primitives
 * land in the order they were pushed and no two threads ever touch the
 * same pixel. Meanwhile the caller fills the other of two chunks: setting
 * up and rasterising overlap, as in llvmpipe (lp_setup.c bins into a scene
 * while lp_rast.c draws the previous one). Chunks are drawn one after the
 * other, so order holds across them too.
 *
 * A long run of triangles is set up by tasks instead (rast_tiler_setup):
 * each sets up its consecutive part into a batch of its own, on whichever
 * thread takes it, the workers as well as the caller, and a chunk's
 * batches are in task order, so the order is the same.
 *
 * A tile is cleared to the background by the thread that draws it, the
 * first time it does in a frame; the last hand-over of a frame visits every
 * tile, so untouched tiles are cleared too. The tile grid and the block
 * grid are fixed, so the picture does not depend on the number of threads.
 *
 * Memory: two chunks, each of the caller's batch of RAST_TILER_CHUNK
 * primitives and RAST_TILER_ROUND task batches of a task's primitives,
 * and their bins, made as first needed and kept from frame to frame; a
 * frame allocates nothing once they have grown.
 */
#ifndef RAST_PIPELINE_TILER_H
#define RAST_PIPELINE_TILER_H

#include "pipeline/block.h"

#include "rast/image.h"
#include "rast/status.h"

#define RAST_TILE_SIZE   64
#define RAST_TILER_CHUNK 16384

typedef struct rast_tiler rast_tiler;

/* A tiler with `threads` workers (1 .. RAST_MAX_THREADS). */
rast_status rast_tiler_create(int threads, rast_tiler **out, rast_error *err);
void rast_tiler_destroy(rast_tiler *t);

/* Start a frame into fb with depth range zr, cleared to `background` with
 * depth `depth_clear`, drawn with kernel k. */
rast_status rast_tiler_begin(rast_tiler *t, rast_framebuffer *fb, double zr,
                             const uint8_t background[4], uint32_t depth_clear, rast_block_kernel k,
                             rast_error *err);
/* Keep the pixel history of probes in the frame begun next (NULL: none);
 * the probes must outlive rast_tiler_finish. */
struct rast_probes;
void rast_tiler_set_probes(rast_tiler *t, struct rast_probes *probes);

/* Where the next primitive goes (after handing a full chunk to the
 * workers); it is queued only by rast_tiler_commit, so a primitive that
 * turns out to draw nothing is simply not committed. NULL when there is no
 * memory for the chunk. */
rast_prim *rast_tiler_next(rast_tiler *t);
/* Queue the primitive written at rast_tiler_next into the bins it touches. */
rast_status rast_tiler_commit(rast_tiler *t, rast_error *err);
/* Run fn(ctx, k) for k = 0 .. tasks - 1 on the workers and the calling
 * thread, after the workers have finished the chunk they are drawing;
 * return when every task is done. The tasks must touch disjoint data. */
typedef void (*rast_task_fn)(void *ctx, size_t task);
void rast_tiler_parallel(rast_tiler *t, rast_task_fn fn, void *ctx, size_t tasks);

/* Setting up in parallel. A long run of primitives is cut into tasks,
 * numbered in the run's order, each setting up its own consecutive part
 * into a batch of its own; the batches of RAST_TILER_ROUND tasks at a time
 * make a chunk, drawn batch after batch, so within a pixel the primitives
 * still land in the run's order. The workers and the calling thread run a
 * round's tasks while the workers draw the round before.
 *
 * rast_tiler_setup runs fn(ctx, k, batch, err) for k = 0 .. tasks - 1 and
 * returns once the last round is set up (it is then being drawn), or with
 * the error of the first task, in task order, that failed. A task reserves
 * room for its primitives first (rast_batch_reserve), then sets each up at
 * rast_batch_next and queues it with rast_batch_commit. Tasks k and
 * k + RAST_TILER_ROUND never run at the same time, so data kept per slot
 * k % RAST_TILER_ROUND needs no lock. */
#define RAST_TILER_ROUND 8
typedef struct rast_batch rast_batch;
typedef rast_status (*rast_setup_fn)(void *ctx, size_t task, rast_batch *b, rast_error *err);
rast_status rast_tiler_setup(rast_tiler *t, rast_setup_fn fn, void *ctx, size_t tasks,
                             rast_error *err);
/* Room for n primitives in b, which holds none yet. */
rast_status rast_batch_reserve(rast_batch *b, size_t n, rast_error *err);
/* Where b's next primitive goes. */
rast_prim *rast_batch_next(rast_batch *b);
/* Queue the primitive written at rast_batch_next into b's bins. */
rast_status rast_batch_commit(const rast_tiler *t, rast_batch *b, rast_error *err);

/* Draw what is queued so far and wait for it; the pixel counts of the
 * frame up to here. The trace uses it to count each traced triangle's
 * pixels from the workers' own counters. */
void rast_tiler_sync(rast_tiler *t, uint64_t *tested, uint64_t *written);

/* Draw what is queued, clear the tiles nothing touched, wait for the
 * workers and add up their pixel counts. Also after a failed push. */
void rast_tiler_finish(rast_tiler *t, uint64_t *tested, uint64_t *written);

#endif
