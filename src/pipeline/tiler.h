/*
 * pipeline/tiler.h - the back end of the pipeline: primitives binned into
 * 64 x 64 tiles and rasterised by a pool of worker threads.
 *
 * The caller (the front end, render.c) pushes set-up primitives in the
 * scene's order. Each goes into a chunk, and into the bin of every tile its
 * box touches. When a chunk is full it is handed to the workers, which take
 * tiles one at a time and draw each tile's bin start to finish, so within a
 * pixel the primitives land in the order they were pushed and no two
 * threads ever touch the same pixel. Meanwhile the caller fills the other
 * of two chunks: setting up and rasterising overlap, as in llvmpipe
 * (lp_setup.c bins into a scene while lp_rast.c draws the previous one).
 * Chunks are drawn one after the other, so order holds across them too.
 *
 * A tile is cleared to the background by the thread that draws it, the
 * first time it does in a frame; the last hand-over of a frame visits every
 * tile, so untouched tiles are cleared too. The tile grid and the block
 * grid are fixed, so the picture does not depend on the number of threads.
 *
 * Memory: two chunks of RAST_TILER_CHUNK primitives and their bins, kept
 * from frame to frame; a frame allocates nothing once they have grown.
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

/* Draw what is queued so far and wait for it; the pixel counts of the
 * frame up to here. The trace uses it to count each traced triangle's
 * pixels from the workers' own counters. */
void rast_tiler_sync(rast_tiler *t, uint64_t *tested, uint64_t *written);

/* Draw what is queued, clear the tiles nothing touched, wait for the
 * workers and add up their pixel counts. Also after a failed push. */
void rast_tiler_finish(rast_tiler *t, uint64_t *tested, uint64_t *written);

#endif
