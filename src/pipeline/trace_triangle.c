/*
 * The triangle trace (trace_triangle.h): clipping plane by plane, the fan,
 * setup and the pixels, in the notes' notation.
 *
 * The polygon after each plane is worked out again here with the
 * clipper's own one-plane pass (rast_clip_polygon_plane), in the same plane
 * order as the pipeline's rast_clip_polygon, so every vertex printed is the
 * one the pipeline drew; window coordinates come from the same divide and
 * T (rast_viewport_stage).
 */
#include "pipeline/trace_triangle.h"

#include "notation/notation.h"

#include <inttypes.h>

/* A name for each vertex of the polygon being clipped: "v7" for mesh
 * vertex 7, "p1", "p2", ... for the vertices clipping made. */
typedef struct vertex_names {
    char name[RAST_CLIP_MAX_VERTICES][16];
} vertex_names;

/* n numbers in brackets, four decimals, as the rest of the trace. */
static void print_numbers(FILE *out, const double *v, size_t n)
{
    notation_tuple(out, v, n, 4);
}

static void print_planes(FILE *out, unsigned planes)
{
    const char *sep = "";
    for (int p = 0; p < RAST_PLANE_COUNT; p++) {
        if (planes & (1u << p)) {
            fprintf(out, "%s%s", sep, rast_clip_plane_name((rast_clip_plane)p));
            sep = ", ";
        }
    }
}

void rast_trace_triangle_begin(rast_triangle_trace *tt, size_t index, const uint32_t idx[3],
                               const unsigned code[3])
{
    for (int i = 0; i < 3; i++) {
        tt->idx[i] = idx[i];
    }
    fprintf(tt->out, "triangle %zu: vertices %" PRIu32 ", %" PRIu32 ", %" PRIu32 "\n", index,
            idx[0], idx[1], idx[2]);
    fprintf(tt->out, "  clip codes\n");
    for (int i = 0; i < 3; i++) {
        fprintf(tt->out, "    v%-6" PRIu32 " ", idx[i]);
        unsigned planes = code[i] & RAST_CLIP_PLANES_MASK;
        if (code[i] == 0) {
            fprintf(tt->out, "inside all six planes");
        } else if (planes == 0) {
            fprintf(tt->out, "cannot be divided by w (not finite, or w <= 0)");
        } else {
            fprintf(tt->out, "fails ");
            print_planes(tt->out, planes);
        }
        fputc('\n', tt->out);
    }
}

void rast_trace_triangle_unclipped(rast_triangle_trace *tt, unsigned any, unsigned all)
{
    FILE *out = tt->out;
    if (any == 0) {
        fprintf(out, "  inside the volume: set up as it is, no clipping\n");
    } else if ((all & RAST_CLIP_PLANES_MASK) != 0) {
        fprintf(out, "  rejected: all three vertices fail ");
        print_planes(out, all & RAST_CLIP_PLANES_MASK);
        fprintf(out, ", so no part of it is inside\n");
    } else {
        fprintf(out, "  not drawn: a vertex cannot be divided by w\n");
    }
}

/* One vertex of a polygon: its clip coordinates, and where w > 0 its cube
 * and window coordinates. */
static void print_vertex_place(rast_triangle_trace *tt, const rast_clip_vertex *v)
{
    FILE *out = tt->out;
    double clip[4] = {v->clip.x, v->clip.y, v->clip.z, v->clip.w};
    fprintf(out, "          clip ");
    print_numbers(out, clip, 4);
    rast_vec3 cube;
    rast_window_vertex win;
    if (rast_perspective_divide(v->clip, &cube) != RAST_OK ||
        rast_viewport_stage(v, tt->t, &win) != RAST_OK) {
        fprintf(out, ", w <= 0: no cube coordinates\n");
        return;
    }
    double c[3] = {cube.x, cube.y, cube.z}, w[3] = {win.x, win.y, win.z};
    fprintf(out, " cube ");
    print_numbers(out, c, 3);
    fprintf(out, " window ");
    print_numbers(out, w, 3);
    fputc('\n', out);
}

/* One pass of the clipper, printed; returns the polygon's new size. */
static size_t trace_plane(rast_triangle_trace *tt, rast_clip_plane plane, rast_clip_vertex *poly,
                          size_t n, vertex_names *names, int *made)
{
    rast_clip_vertex out[RAST_CLIP_MAX_VERTICES];
    rast_clip_origin origin[RAST_CLIP_MAX_VERTICES];
    size_t m = rast_clip_polygon_plane(plane, poly, n, out, origin);
    vertex_names next;
    fprintf(tt->out, "  after %s: %zu vertices\n", rast_clip_plane_name(plane), m);
    for (size_t k = 0; k < m; k++) {
        const char *from = names->name[origin[k].from];
        if (origin[k].t < 0.0) {
            snprintf(next.name[k], sizeof next.name[k], "%s", from);
            fprintf(tt->out, "    %-5s kept\n", next.name[k]);
        } else {
            const char *to = names->name[(origin[k].from + 1) % n];
            char t[48];
            snprintf(next.name[k], sizeof next.name[k], "p%d", ++*made);
            fprintf(tt->out, "    %-5s new on %s -> %s at t = %s\n", next.name[k], from, to,
                    rast_trace_number(origin[k].t, t, sizeof t));
        }
        print_vertex_place(tt, &out[k]);
    }
    for (size_t k = 0; k < m; k++) {
        poly[k] = out[k];
    }
    *names = next;
    return m;
}

void rast_trace_triangle_clipped(rast_triangle_trace *tt, const rast_clip_vertex in[3],
                                 unsigned planes, size_t n)
{
    FILE *out = tt->out;
    fprintf(out, "  crosses ");
    print_planes(out, planes & RAST_CLIP_PLANES_MASK);
    fprintf(out, ": clipped against %s, in the clipper's order\n",
            (planes & (planes - 1)) ? "each" : "it");
    rast_clip_vertex poly[RAST_CLIP_MAX_VERTICES];
    vertex_names names;
    for (int i = 0; i < 3; i++) {
        poly[i] = in[i];
        snprintf(names.name[i], sizeof names.name[i], "v%" PRIu32, tt->idx[i]);
    }
    int made = 0;
    size_t m = 3;
    for (int p = 0; p < RAST_PLANE_COUNT && m >= 3; p++) {
        if (planes & (1u << p)) {
            m = trace_plane(tt, (rast_clip_plane)p, poly, m, &names, &made);
        }
    }
    if (n < 3) {
        fprintf(out, "  nothing is left inside the volume\n");
        return;
    }
    fprintf(out, "  fan of %zu triangles:", n - 2);
    for (size_t k = 2; k < n; k++) {
        fprintf(out, "%s (%s, %s, %s)", k > 2 ? "," : "", names.name[k - 1], names.name[k],
                names.name[0]);
    }
    fputc('\n', out);
}

static const char *cull_name(rast_cull cull)
{
    return cull == RAST_CULL_BACK    ? "back faces are culled"
           : cull == RAST_CULL_FRONT ? "front faces are culled"
                                     : "no face is culled";
}

/* The signed area, winding and what setup made of them. */
static void print_area(rast_triangle_trace *tt, const int64_t *const snapped[3], rast_cull cull,
                       rast_setup_result r)
{
    FILE *out = tt->out;
    int64_t x[3] = {snapped[0][0], snapped[1][0], snapped[2][0]};
    int64_t y[3] = {snapped[0][1], snapped[1][1], snapped[2][1]};
    int64_t twice = rast_snapped_area(x, y);
    char b[48];
    /* The cross product counts (1/256 pixel)^2 and is twice the area. */
    double area = (double)twice / (2.0 * RAST_SUBPIXEL_ONE * RAST_SUBPIXEL_ONE);
    fprintf(out, "    signed area %s px^2 (snapped): ", rast_trace_number(area, b, sizeof b));
    if (r == RAST_SETUP_EMPTY) {
        fprintf(out, "zero, so nothing is drawn\n");
        return;
    }
    fprintf(out, "%s, the %s face; %s: %s\n", twice > 0 ? "counter-clockwise" : "clockwise",
            twice > 0 ? "front" : "back", cull_name(cull),
            r == RAST_SETUP_CULLED ? "culled" : "kept");
}

void rast_trace_triangle_piece(rast_triangle_trace *tt, size_t piece,
                               const rast_window_vertex *const v[3],
                               const int64_t *const snapped[3], rast_cull cull, rast_setup_result r,
                               const rast_prim *p)
{
    FILE *out = tt->out;
    fprintf(out, "  setup of piece %zu\n", piece);
    for (int i = 0; i < 3; i++) {
        double w[3] = {v[i]->x, v[i]->y, v[i]->z};
        fprintf(out, "    window ");
        print_numbers(out, w, 3);
        if (r == RAST_SETUP_OUT_OF_RANGE) {
            fputc('\n', out);
            continue;
        }
        double px[2] = {(double)snapped[i][0] / RAST_SUBPIXEL_ONE + 0.5,
                        (double)snapped[i][1] / RAST_SUBPIXEL_ONE + 0.5};
        fprintf(out,
                " snapped (%" PRId64 ", %" PRId64 ")/256 from pixel 0's centre = ", snapped[i][0],
                snapped[i][1]);
        print_numbers(out, px, 2);
        fputc('\n', out);
    }
    if (r == RAST_SETUP_OUT_OF_RANGE) {
        fprintf(out, "    a coordinate is beyond %.0f pixels: not drawn\n", RAST_MAX_WINDOW_COORD);
        return;
    }
    print_area(tt, snapped, cull, r);
    if (r != RAST_SETUP_OK) {
        return;
    }
    const rast_setup_prim *s = &p->s;
    if (s->x0 >= s->x1 || s->y0 >= s->y1) {
        fprintf(out, "    box: no pixel centre lies in it, nothing to draw\n");
        return;
    }
    /* The pixels whose centres can be inside, then those in the image. */
    fprintf(out, "    box x %" PRId64 "..%" PRId64 ", y %" PRId64 "..%" PRId64, s->x0, s->x1 - 1,
            s->y0, s->y1 - 1);
    int64_t x0 = s->x0 > 0 ? s->x0 : 0, y0 = s->y0 > 0 ? s->y0 : 0;
    int64_t x1 = s->x1 < tt->width ? s->x1 : tt->width,
            y1 = s->y1 < tt->height ? s->y1 : tt->height;
    if (x0 >= x1 || y0 >= y1) {
        fprintf(out, ": outside the image, nothing to draw\n");
    } else if (x0 != s->x0 || y0 != s->y0 || x1 != s->x1 || y1 != s->y1) {
        fprintf(out, "; in the image x %" PRId64 "..%" PRId64 ", y %" PRId64 "..%" PRId64 "\n", x0,
                x1 - 1, y0, y1 - 1);
    } else {
        fputc('\n', out);
    }
}

void rast_trace_triangle_pixels(rast_triangle_trace *tt, uint64_t tested, uint64_t written,
                                bool depth_test)
{
    uint64_t covered = tested - tt->tested, drawn = written - tt->written;
    if (depth_test) {
        fprintf(tt->out,
                "  pixels %" PRIu64 " covered, %" PRIu64 " passed the depth test, %" PRIu64
                " written\n",
                covered, drawn, drawn);
    } else {
        fprintf(tt->out, "  pixels %" PRIu64 " covered, no depth test, %" PRIu64 " written\n",
                covered, drawn);
    }
    tt->tested = tested;
    tt->written = written;
}

void rast_trace_triangle_stop(rast_triangle_trace *tt)
{
    if (!tt->stopped) {
        fprintf(tt->out,
                "(the triangle trace stops after %zu triangles; --trace-all prints them all)\n",
                tt->limit);
        tt->stopped = true;
    }
}
