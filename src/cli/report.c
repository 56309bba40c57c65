/* `rast render --stats`: what each stage did and how long it took. */
#include "cli.h"

#include <inttypes.h>

void report_stats(FILE *out, const rast_render_stats *s)
{
    double per_s = s->ms_total > 0.0 ? (double)s->triangles_in / (s->ms_total / 1000.0) : 0.0;
    fprintf(out,
            "triangles: %" PRIu64 " in, %" PRIu64 " culled, %" PRIu64 " clipped, %" PRIu64
            " drawn (%" PRIu64 " outside the volume, %" PRIu64 " with no area)\n",
            s->triangles_in, s->triangles_culled, s->triangles_clipped, s->triangles_drawn,
            s->triangles_outside, s->triangles_empty);
    fprintf(out, "lines:     %" PRIu64 " in, %" PRIu64 " drawn\n", s->lines_in, s->lines_drawn);
    fprintf(out, "points:    %" PRIu64 " in, %" PRIu64 " drawn\n", s->points_in, s->points_drawn);
    fprintf(out, "pixels:    %" PRIu64 " tested, %" PRIu64 " written\n", s->pixels_tested,
            s->pixels_written);
    fprintf(out, "time:      vertex %.3f ms, clip %.3f ms, raster %.3f ms, total %.3f ms\n",
            s->ms_vertex, s->ms_clip, s->ms_raster, s->ms_total);
    fprintf(out, "rate:      %.0f triangles per second\n", per_s);
    fprintf(out, "threads:   %d workers, %s kernel\n", s->threads,
            s->simd != NULL ? s->simd : "no");
}
