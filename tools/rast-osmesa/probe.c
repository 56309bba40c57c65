/*
 * rast-osmesa-probe - what llvmpipe really does, measured with tiny raw-GL
 * scenes in OSMesa.
 *
 *     rast-osmesa-probe [SECTION...]
 *
 * SECTION is one of: info order fill snap color depth points lines persp
 * viewport window hash, or all (the default). Each section renders a few tiny
 * scenes whose geometry sits exactly on the edges of a rule (edges through
 * pixel centres, vertices on 1/512-pixel ties, colours and depths on
 * rounding ties) and prints what the framebuffer holds. docs/llvmpipe-facts.md
 * records the results; rast's own rasteriser is built to match them.
 *
 * Every scene is given directly in window coordinates: the modelview and
 * projection matrices are the identity, so a window point (x, y, z) becomes
 * the clip point (2x/W - 1, 2y/H - 1, 2z - 1, 1). All the values used are
 * dyadic fractions with few bits, so the float arithmetic of the viewport
 * transform gives them back exactly. The perspective sections give clip
 * coordinates with w != 1 directly.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- context ---------------------------------------------------------- */

typedef struct probe_ctx {
    OSMesaContext ctx;
    int w, h;
    uint8_t *rgba; /* bottom row first (OSMesa's default, OSMESA_Y_UP) */
} probe_ctx;

static bool ctx_open(probe_ctx *pc, int w, int h)
{
    pc->w = w;
    pc->h = h;
    pc->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    pc->rgba = calloc((size_t)w * (size_t)h, 4);
    if (pc->ctx == NULL || pc->rgba == NULL ||
        !OSMesaMakeCurrent(pc->ctx, pc->rgba, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "rast-osmesa-probe: cannot create a %dx%d OSMesa context\n", w, h);
        return false;
    }
    return true;
}

static void ctx_close(probe_ctx *pc)
{
    if (pc->ctx != NULL) {
        OSMesaDestroyContext(pc->ctx);
    }
    free(pc->rgba);
    pc->ctx = NULL;
    pc->rgba = NULL;
}

/* Identity matrices, the whole buffer as viewport, nothing enabled. */
static void ctx_reset(const probe_ctx *pc)
{
    glViewport(0, 0, pc->w, pc->h);
    glDepthRange(0.0, 1.0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    static const GLenum off[] = {GL_DITHER, GL_DEPTH_TEST, GL_CULL_FACE, GL_BLEND, GL_LIGHTING};
    for (size_t k = 0; k < sizeof off / sizeof off[0]; k++) {
        glDisable(off[k]);
    }
    glShadeModel(GL_FLAT);
    glPointSize(1.0f);
    glLineWidth(1.0f);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearDepth(0.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* A vertex given in window coordinates of the current viewport (vx, vy,
 * vw, vh): z is the window depth in [0, 1]. */
typedef struct viewport_box {
    double x, y, w, h;
} viewport_box;

static void win_vertex(viewport_box vp, double x, double y, double z)
{
    glVertex4d(2.0 * (x - vp.x) / vp.w - 1.0, 2.0 * (y - vp.y) / vp.h - 1.0, 2.0 * z - 1.0, 1.0);
}

static viewport_box full_box(const probe_ctx *pc)
{
    return (viewport_box){0.0, 0.0, (double)pc->w, (double)pc->h};
}

static const uint8_t *pixel(const probe_ctx *pc, int x, int y)
{
    return pc->rgba + ((size_t)y * (size_t)pc->w + (size_t)x) * 4;
}

static bool lit(const probe_ctx *pc, int x, int y)
{
    const uint8_t *p = pixel(pc, x, y);
    return p[0] != 0 || p[1] != 0 || p[2] != 0 || p[3] != 0;
}

typedef struct pt2 {
    double x, y;
} pt2;

/* Draw one white triangle (window coordinates) on black; the buffer then
 * holds its coverage. */
static void draw_triangle(const probe_ctx *pc, viewport_box vp, pt2 a, pt2 b, pt2 c)
{
    ctx_reset(pc);
    glViewport((GLint)vp.x, (GLint)vp.y, (GLsizei)vp.w, (GLsizei)vp.h);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    win_vertex(vp, a.x, a.y, 0.5);
    win_vertex(vp, b.x, b.y, 0.5);
    win_vertex(vp, c.x, c.y, 0.5);
    glEnd();
    glFinish();
}

/* ---- hashing and pseudo-random numbers ---- */

static uint64_t fnv1a(uint64_t h, const void *data, size_t n)
{
    const uint8_t *p = data;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 1099511628211u;
    }
    return h;
}

static double rng_next(uint64_t *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return (double)((*s * 2685821657736338717u) >> 11) / 9007199254740992.0;
}

/* ---- output helpers ----------------------------------------------------- */

/* Print a coverage grid, top row first, from two masks (NULL: none). */
static void print_grid(int w, int h, const bool *a, const bool *b)
{
    printf("      ");
    for (int x = 0; x < w; x++) {
        printf("%d", x % 10);
    }
    printf("   (x; '.' none, 'A'/'B' one triangle, 'X' both)\n");
    for (int y = h - 1; y >= 0; y--) {
        printf("  y=%d ", y);
        for (int x = 0; x < w; x++) {
            size_t i = (size_t)y * (size_t)w + (size_t)x;
            bool ia = a != NULL && a[i];
            bool ib = b != NULL && b[i];
            putchar(ia && ib ? 'X' : ia ? 'A' : ib ? 'B' : '.');
        }
        putchar('\n');
    }
}

static void read_mask(const probe_ctx *pc, bool *mask)
{
    for (int y = 0; y < pc->h; y++) {
        for (int x = 0; x < pc->w; x++) {
            mask[(size_t)y * (size_t)pc->w + (size_t)x] = lit(pc, x, y);
        }
    }
}

static void print_lit_list(const probe_ctx *pc)
{
    bool any = false;
    for (int y = 0; y < pc->h; y++) {
        for (int x = 0; x < pc->w; x++) {
            if (lit(pc, x, y)) {
                printf(" (%d,%d)", x, y);
                any = true;
            }
        }
    }
    if (!any) {
        printf(" none");
    }
}

/* ---- info --------------------------------------------------------------- */

static void section_info(void)
{
    probe_ctx pc = {0};
    if (!ctx_open(&pc, 4, 4)) {
        ctx_close(&pc);
        return;
    }
    GLint dims[2] = {0, 0}, subpixel = 0, depth_bits = 0;
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
    glGetIntegerv(GL_SUBPIXEL_BITS, &subpixel);
    glGetIntegerv(GL_DEPTH_BITS, &depth_bits);
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    const char *env = getenv("LP_NUM_THREADS");
    printf("== info\n");
    printf("GL_RENDERER  %s\n", (const char *)glGetString(GL_RENDERER));
    printf("GL_VERSION   %s\n", (const char *)glGetString(GL_VERSION));
    printf("LP_NUM_THREADS %s\n", env != NULL ? env : "unset");
    printf("GL_MAX_VIEWPORT_DIMS %d x %d, GL_SUBPIXEL_BITS %d, GL_DEPTH_BITS %d\n", dims[0],
           dims[1], subpixel, depth_bits);
    printf("GL_ARB_viewport_array %s, GL_ARB_depth_clamp %s, GL_ARB_provoking_vertex %s\n",
           ext != NULL && strstr(ext, "GL_ARB_viewport_array") ? "yes" : "no",
           ext != NULL && strstr(ext, "GL_ARB_depth_clamp") ? "yes" : "no",
           ext != NULL && strstr(ext, "GL_ARB_provoking_vertex") ? "yes" : "no");
    ctx_close(&pc);
}

/* ---- buffer order, provoking vertex, culling ------------------------------ */

static void section_order(void)
{
    probe_ctx pc = {0};
    if (!ctx_open(&pc, 4, 4)) {
        ctx_close(&pc);
        return;
    }
    viewport_box vp = full_box(&pc);
    printf("== order: buffer rows, provoking vertex, front faces\n");

    /* A point at window (0.5, 0.5): the lower-left pixel. */
    ctx_reset(&pc);
    glColor4f(1.0f, 0.0f, 0.0f, 1.0f);
    glBegin(GL_POINTS);
    win_vertex(vp, 0.5, 0.5, 0.5);
    glEnd();
    glFinish();
    printf("point at window (0.5,0.5) lands at buffer byte offset %s\n",
           pc.rgba[0] == 255 ? "0 (first row = bottom row)"
                             : "elsewhere (first row is NOT bottom)");

    /* Flat shading: three different colours, which one wins? */
    ctx_reset(&pc);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.0f, 0.0f, 1.0f);
    win_vertex(vp, 0.0, 0.0, 0.5);
    glColor4f(0.0f, 1.0f, 0.0f, 1.0f);
    win_vertex(vp, 4.0, 0.0, 0.5);
    glColor4f(0.0f, 0.0f, 1.0f, 1.0f);
    win_vertex(vp, 0.0, 4.0, 0.5);
    glEnd();
    glFinish();
    const uint8_t *p = pixel(&pc, 1, 1);
    printf("flat triangle, vertex colours red, green, blue: pixel (1,1) = %d %d %d (%s)\n", p[0],
           p[1], p[2],
           p[2] == 255   ? "last vertex"
           : p[0] == 255 ? "first vertex"
                         : "other");

    ctx_reset(&pc);
    glShadeModel(GL_FLAT);
    glBegin(GL_LINES);
    glColor4f(1.0f, 0.0f, 0.0f, 1.0f);
    win_vertex(vp, 0.0, 1.5, 0.5);
    glColor4f(0.0f, 1.0f, 0.0f, 1.0f);
    win_vertex(vp, 4.0, 1.5, 0.5);
    glEnd();
    glFinish();
    p = pixel(&pc, 1, 1);
    printf("flat line, vertex colours red, green: pixel (1,1) = %d %d %d (%s)\n", p[0], p[1], p[2],
           p[1] == 255   ? "last vertex"
           : p[0] == 255 ? "first vertex"
                         : "other");

    /* The depth buffer's row order: the bottom row at window z = 1, the rest 0. */
    ctx_reset(&pc);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    win_vertex(vp, 0.0, 0.0, 1.0);
    win_vertex(vp, 8.0, 0.0, 1.0);
    win_vertex(vp, 0.0, 1.0, 1.0);
    glEnd();
    glFinish();
    {
        GLint dw = 0, dh = 0, bpv = 0;
        void *buf = NULL;
        if (OSMesaGetDepthBuffer(pc.ctx, &dw, &dh, &bpv, &buf) && buf != NULL && bpv == 4) {
            const uint32_t *d = buf;
            printf("depth buffer (%dx%d, %d bytes a value): first value 0x%08x, last 0x%08x "
                   "after writing z = 1 into the bottom row: %s\n",
                   dw, dh, bpv, d[0], d[(size_t)dw * (size_t)dh - 1],
                   (d[0] & 0xffffffu) == 0xffffffu ? "first row = bottom row"
                                                   : "first row is NOT the bottom row");
        }
        glDisable(GL_DEPTH_TEST);
    }

    /* Culling: a triangle counter-clockwise in window coordinates (y up). */
    ctx_reset(&pc);
    glEnable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    win_vertex(vp, 0.0, 0.0, 0.5);
    win_vertex(vp, 4.0, 0.0, 0.5);
    win_vertex(vp, 0.0, 4.0, 0.5);
    glEnd();
    glFinish();
    printf("CCW (window, y up) triangle with GL_CULL_FACE/GL_BACK/GL_CCW: %s\n",
           lit(&pc, 1, 1) ? "drawn (front)" : "culled");
    ctx_close(&pc);
}

/* ---- fill rule ------------------------------------------------------------ */

typedef struct tri {
    pt2 a, b, c;
} tri;

static void fill_case(probe_ctx *pc, const char *title, tri ta, tri tb)
{
    size_t n = (size_t)pc->w * (size_t)pc->h;
    bool *ma = calloc(n, sizeof *ma);
    bool *mb = calloc(n, sizeof *mb);
    if (ma == NULL || mb == NULL) {
        free(ma);
        free(mb);
        return;
    }
    viewport_box vp = full_box(pc);
    draw_triangle(pc, vp, ta.a, ta.b, ta.c);
    read_mask(pc, ma);
    draw_triangle(pc, vp, tb.a, tb.b, tb.c);
    read_mask(pc, mb);
    printf("-- %s\n   A = (%g,%g) (%g,%g) (%g,%g)   B = (%g,%g) (%g,%g) (%g,%g)\n", title, ta.a.x,
           ta.a.y, ta.b.x, ta.b.y, ta.c.x, ta.c.y, tb.a.x, tb.a.y, tb.b.x, tb.b.y, tb.c.x, tb.c.y);
    print_grid(pc->w, pc->h, ma, mb);
    free(ma);
    free(mb);
}

static void swap_i64(int64_t *a, int64_t *b)
{
    int64_t t = *a;
    *a = *b;
    *b = t;
}

/* The coverage model rast copies: vertices snapped to 1/256 pixel (ties to
 * even), integer edge functions evaluated at pixel centres, and a centre on
 * an edge kept only for a left edge or a bottom edge (y up). Returns whether
 * the pixel (px, py) is covered by the triangle a, b, c (either winding). */
static bool model_covers(pt2 a, pt2 b, pt2 c, int px, int py)
{
    int64_t x[3] = {(int64_t)rint(a.x * 256.0), (int64_t)rint(b.x * 256.0),
                    (int64_t)rint(c.x * 256.0)};
    int64_t y[3] = {(int64_t)rint(a.y * 256.0), (int64_t)rint(b.y * 256.0),
                    (int64_t)rint(c.y * 256.0)};
    int64_t area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
    if (area == 0) {
        return false;
    }
    if (area < 0) { /* make it counter-clockwise */
        swap_i64(&x[1], &x[2]);
        swap_i64(&y[1], &y[2]);
    }
    int64_t cx = (int64_t)px * 256 + 128, cy = (int64_t)py * 256 + 128;
    for (int e = 0; e < 3; e++) {
        int n = (e + 1) % 3;
        int64_t dx = x[n] - x[e], dy = y[n] - y[e];
        /* > 0: the centre is on the interior (left) side of e -> n. */
        int64_t f = dx * (cy - y[e]) - dy * (cx - x[e]);
        bool left_or_bottom = dy < 0 || (dy == 0 && dx > 0);
        if (f < 0 || (f == 0 && !left_or_bottom)) {
            return false;
        }
    }
    return true;
}

/* Random triangles, vertices on the 1/1024 grid (so that many sit on 1/512
 * ties and many edges pass through pixel centres), against the model. */
static void fill_random(int size, int tris)
{
    probe_ctx pc = {0};
    if (!ctx_open(&pc, size, size)) {
        ctx_close(&pc);
        return;
    }
    uint64_t s = 0x853c49e6748fea9bu;
    int same = 0, differ_pixels = 0, lit_total = 0;
    /* vertices from -size/8 to 9 size/8, the viewport 2 size wide */
    uint64_t span = (uint64_t)size + (uint64_t)size / 4;
    double lo = (double)size / 8.0;
    for (int n = 0; n < tris; n++) {
        pt2 v[3];
        for (int k = 0; k < 3; k++) {
            s ^= s >> 12;
            s ^= s << 25;
            s ^= s >> 27;
            uint64_t r = s * 2685821657736338717u;
            /* coarse grids for half the triangles: more exact hits */
            uint64_t grid = n % 2 == 0 ? 1024u : 2u;
            v[k].x = (double)((r >> 16) % (span * grid)) / (double)grid - lo;
            v[k].y = (double)((r >> 40) % (span * grid)) / (double)grid - lo;
        }
        viewport_box vp = {-size / 2.0, -size / 2.0, 2.0 * size, 2.0 * size};
        ctx_reset(&pc);
        draw_triangle(&pc, vp, v[0], v[1], v[2]);
        bool all = true;
        for (int j = 0; j < pc.h; j++) {
            for (int i = 0; i < pc.w; i++) {
                bool g = lit(&pc, i, j);
                lit_total += g;
                if (g != model_covers(v[0], v[1], v[2], i, j)) {
                    all = false;
                    differ_pixels++;
                }
            }
        }
        same += all;
    }
    printf("-- %d random triangles in %dx%d (vertices on the 1/1024 or 1/2 grid, viewport "
           "larger than the image):\n   fact: %d covered exactly the model's pixels (snap "
           "half-even to 1/256, left and bottom edges own their centres); %d of %d lit pixels "
           "differ\n",
           tris, size, size, same, differ_pixels, lit_total);
    ctx_close(&pc);
}

static void section_fill(void)
{
    probe_ctx pc = {0};
    if (!ctx_open(&pc, 8, 8)) {
        ctx_close(&pc);
        return;
    }
    printf("== fill: edges exactly through pixel centres (window coordinates, y up,\n"
           "   pixel (i,j) has its centre at (i+0.5, j+0.5))\n");
    /* The square [2.5,5.5]^2: all four sides run through pixel centres. */
    fill_case(&pc, "square [2.5,5.5]^2 cut along the diagonal y = x (CCW)",
              (tri){{2.5, 2.5}, {5.5, 2.5}, {5.5, 5.5}}, (tri){{2.5, 2.5}, {5.5, 5.5}, {2.5, 5.5}});
    fill_case(&pc, "the same, clockwise vertex order", (tri){{2.5, 2.5}, {5.5, 5.5}, {5.5, 2.5}},
              (tri){{2.5, 2.5}, {2.5, 5.5}, {5.5, 5.5}});
    fill_case(&pc, "square [2.5,5.5]^2 cut along the diagonal x + y = 8",
              (tri){{2.5, 2.5}, {5.5, 2.5}, {2.5, 5.5}}, (tri){{5.5, 2.5}, {5.5, 5.5}, {2.5, 5.5}});
    fill_case(&pc, "diamond about (3.5,3.5), radius 3, cut along x = 3.5",
              (tri){{3.5, 0.5}, {6.5, 3.5}, {3.5, 6.5}}, (tri){{3.5, 0.5}, {3.5, 6.5}, {0.5, 3.5}});
    fill_case(&pc, "diamond about (3.5,3.5), radius 3, cut along y = 3.5",
              (tri){{0.5, 3.5}, {3.5, 0.5}, {6.5, 3.5}}, (tri){{0.5, 3.5}, {6.5, 3.5}, {3.5, 6.5}});
    fill_case(&pc, "shallow edges: (0.5,0.5) (6.5,3.5) (0.5,6.5) and its mirror",
              (tri){{0.5, 0.5}, {6.5, 3.5}, {0.5, 6.5}}, (tri){{6.5, 0.5}, {6.5, 6.5}, {0.5, 3.5}});
    ctx_close(&pc);
    fill_random(16, 3000);
    fill_random(512, 100);
}

/* ---- vertex snapping -------------------------------------------------------- */

/*
 * A vertex V on a tie t between two 1/256 grid points lo and hi = lo + 1/256.
 * The triangle V, U, W is built so that its edge V-U passes exactly through
 * the pixel centre C when V sits at lo, and 1/512 pixel beside C, on the
 * triangle's inside, when V sits at hi; V-U is a right edge, which (see the
 * fill section) does not own the centres on it. Drawing the triangle with V
 * at lo, at hi and at the tie t, and looking at C, shows where t went.
 *   tie in x: V = (t, 0.5), C = (cs, 1.5), U = (2cs - lo, 2.5), W = (lo - 3, 2.5)
 *   tie in y: V = (2.5, t), C = (1.5, cs), U = (0.5, 2cs - lo), W = (0.5, lo)
 */
static bool snap_draw(probe_ctx *pc, viewport_box vp, double lo, double cs, double vpos,
                      bool along_y)
{
    int ps = (int)floor(cs);
    if (!along_y) {
        draw_triangle(pc, vp, (pt2){vpos, 0.5}, (pt2){2.0 * cs - lo, 2.5}, (pt2){lo - 3.0, 2.5});
        return lit(pc, ps, 1);
    }
    draw_triangle(pc, vp, (pt2){2.5, vpos}, (pt2){0.5, 2.0 * cs - lo}, (pt2){0.5, lo});
    return lit(pc, 1, ps);
}

static void section_snap(void)
{
    probe_ctx pc = {0};
    if (!ctx_open(&pc, 8, 8)) {
        ctx_close(&pc);
        return;
    }
    printf("== snap: a vertex on a 1/512-pixel tie t between the 1/256 grid points lo and\n"
           "   hi = lo + 1/256. The triangle's edge passes through a pixel centre when the\n"
           "   vertex sits at lo, and just beside it at hi; the tie's coverage tells which.\n");
    printf("   %-5s %-10s %-12s %-9s %-9s %-9s %s\n", "axis", "t", "t*256", "cov(lo)", "cov(hi)",
           "cov(t)", "t went to");
    /* Ties next to the pixel centre 3.5 (on screen) and -2.5 (with the
     * viewport moved left/down so that the vertex is inside the clip volume
     * but outside the framebuffer). */
    int ties = 0, to_even = 0;
    const double centres[] = {3.5, -2.5};
    const int ks[] = {-3, -1, 1, 3};
    for (int axis = 0; axis < 2; axis++) {
        for (size_t ci = 0; ci < sizeof centres / sizeof centres[0]; ci++) {
            double c = centres[ci];
            double cs = c < 0 ? 0.5 : c + 1.0; /* the pixel centre C, on screen */
            viewport_box vp = full_box(&pc);
            if (c < 0) {
                vp = axis == 0 ? (viewport_box){-8, 0, 16, 8} : (viewport_box){0, -8, 8, 16};
            }
            for (size_t ki = 0; ki < sizeof ks / sizeof ks[0]; ki++) {
                double t = c + ks[ki] / 512.0;
                double lo = floor(t * 256.0) / 256.0;
                double hi = lo + 1.0 / 256.0;
                bool cl = snap_draw(&pc, vp, lo, cs, lo, axis == 1);
                bool ch = snap_draw(&pc, vp, lo, cs, hi, axis == 1);
                bool ct = snap_draw(&pc, vp, lo, cs, t, axis == 1);
                const char *went = cl == ch ? "(undecided)" : ct == cl ? "lo (down)" : "hi (up)";
                /* lo * 256 is an integer; the even one of lo, hi. */
                bool lo_even = fmod(lo * 256.0, 2.0) == 0.0;
                ties++;
                to_even += cl != ch && (ct == cl) == lo_even;
                printf("   %-5s %-10.6f %-12.1f %-9d %-9d %-9d %s\n", axis == 0 ? "x" : "y", t,
                       t * 256.0, cl, ch, ct, went);
            }
        }
    }
    printf("   fact: %d of %d ties went to the even 1/256 step\n", to_even, ties);
    ctx_close(&pc);
}

/* ---- colour conversion ----------------------------------------------------- */

static uint8_t draw_flat_red(probe_ctx *pc, float c)
{
    viewport_box vp = full_box(pc);
    ctx_reset(pc);
    glColor4f(c, 0.0f, 0.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    win_vertex(vp, 0.0, 0.0, 0.5);
    win_vertex(vp, 2.0 * pc->w, 0.0, 0.5);
    win_vertex(vp, 0.0, 2.0 * pc->h, 0.5);
    glEnd();
    glFinish();
    return pixel(pc, 0, 0)[0];
}

static void section_color(void)
{
    probe_ctx pc = {0};
    if (!ctx_open(&pc, 2, 2)) {
        ctx_close(&pc);
        return;
    }
    printf("== color: a flat red c (float) -> stored byte\n");
    /* Every tie (k + 0.5)/255 for k = 0..254: the float nearest to it and
     * the floats on either side. */
    int agree_exact = 0, agree_floor = 0, total = 0, tie_floats = 0;
    printf("   samples (c as float, 255c exact in double, 255c rounded to float, stored):\n");
    for (int k = 0; k < 255; k++) {
        float f0 = (float)((k + 0.5) / 255.0);
        float fs[3] = {nextafterf(f0, 0.0f), f0, nextafterf(f0, 1.0f)};
        for (int j = 0; j < 3; j++) {
            float f = fs[j];
            double exact = 255.0 * (double)f;
            float prod = 255.0f * f;
            uint8_t got = draw_flat_red(&pc, f);
            total++;
            if ((double)got == floor(exact + 0.5)) {
                agree_exact++;
            }
            if ((double)got == floor(exact)) {
                agree_floor++;
            }
            if (prod == (float)k + 0.5f) {
                tie_floats++;
            }
            if (k < 3 || k == 127 || k == 128 || k > 252 || (double)got != floor(exact + 0.5)) {
                printf("   k=%3d c=%.9g 255c=%.9f f32(255c)=%.9g -> %d%s\n", k, (double)f, exact,
                       (double)prod, got,
                       (double)got != floor(exact + 0.5) ? "   <- not round(255c)" : "");
            }
        }
    }
    printf("   %d floats around the 255 ties: %d stored round-half-up(255c exact), %d "
           "floor(255c); %d of them have 255c rounding (in float) onto k+0.5 exactly\n",
           total, agree_exact, agree_floor, tie_floats);
    /* Random colours over [0, 1]: the model is rint(fl32(fl32(c) * 255.0f)),
     * the product rounded to float, then to the nearest integer, ties to
     * even. */
    uint64_t seed = 0x243f6a8885a308d3u;
    int r_n = 2000, r_round = 0, r_model = 0;
    for (int i = 0; i < r_n; i++) {
        seed ^= seed >> 12;
        seed ^= seed << 25;
        seed ^= seed >> 27;
        float f = (float)((double)((seed * 2685821657736338717u) >> 11) / 9007199254740992.0);
        uint8_t got = draw_flat_red(&pc, f);
        r_round += (double)got == floor(255.0 * (double)f + 0.5);
        r_model += (double)got == rint((double)(255.0f * f));
    }
    /* The same model over the tie floats above. */
    int t_model = 0;
    for (int k = 0; k < 255; k++) {
        float f0 = (float)((k + 0.5) / 255.0);
        float fs[3] = {nextafterf(f0, 0.0f), f0, nextafterf(f0, 1.0f)};
        for (int j = 0; j < 3; j++) {
            t_model += (double)draw_flat_red(&pc, fs[j]) == rint((double)(255.0f * fs[j]));
        }
    }
    printf("   model rint(fl32(c * 255.0f)) (ties to even): %d of %d tie floats; %d random c: "
           "%d round(255c exact), %d the model\n",
           t_model, total, r_n, r_round, r_model);
    /* glClear with a clear colour on the same ties. */
    int c_model = 0, c_n = 0;
    for (int k = 0; k < 255; k++) {
        float f0 = (float)((k + 0.5) / 255.0);
        float fs[3] = {nextafterf(f0, 0.0f), f0, nextafterf(f0, 1.0f)};
        for (int j = 0; j < 3; j++) {
            ctx_reset(&pc);
            glClearColor(fs[j], 0.0f, 0.0f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            glFinish();
            c_n++;
            c_model += (double)pixel(&pc, 0, 0)[0] == rint((double)(255.0f * fs[j]));
        }
    }
    printf("   glClearColor on the same tie floats: %d of %d follow the model\n", c_model, c_n);
    const float extra[] = {0.0f, 1.0f, 0.5f, -0.5f, 1.5f, 0.25f, 0.75f, 1.0f / 3.0f, 2.0f / 3.0f};
    printf("   other values:");
    for (size_t i = 0; i < sizeof extra / sizeof extra[0]; i++) {
        printf(" %.6g->%d", (double)extra[i], draw_flat_red(&pc, extra[i]));
    }
    printf("\n");
    ctx_close(&pc);
}

/* ---- depth conversion -------------------------------------------------------- */

static uint32_t depth_at(const probe_ctx *pc, int x, int y, GLint *bytes_per_value)
{
    GLint w = 0, h = 0, bpv = 0;
    void *buf = NULL;
    if (!OSMesaGetDepthBuffer(pc->ctx, &w, &h, &bpv, &buf) || buf == NULL) {
        *bytes_per_value = 0;
        return 0;
    }
    *bytes_per_value = bpv;
    size_t i = (size_t)y * (size_t)w + (size_t)x;
    if (bpv == 4) {
        return ((const uint32_t *)buf)[i];
    }
    if (bpv == 2) {
        return ((const uint16_t *)buf)[i];
    }
    return 0;
}

/* The float window depth llvmpipe computes for a vertex given with window
 * depth z: the clip z 2z - 1 is rounded to float by glVertex4d, then the
 * viewport transform z_ndc * 0.5 + 0.5 runs in float. */
static float window_z_float(double z)
{
    float zc = (float)(2.0 * z - 1.0);
    return zc * 0.5f + 0.5f;
}

/* The 24-bit depth llvmpipe stores for the float window depth zw: the
 * product with 2^24 - 1 in float, rounded half to even (rint, in the default
 * rounding mode). */
static double depth_model(float zw)
{
    float scaled = zw * 16777215.0f;
    return rint((double)scaled);
}

/* A full-screen quad at window depth z. GL writes depth only while the test
 * is enabled, so the caller's func is GL_ALWAYS to see the value itself. */
static void draw_depth_quad(const probe_ctx *pc, double z, GLenum func, float red)
{
    viewport_box vp = full_box(pc);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(func);
    glColor4f(red, 1.0f - red, 0.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    win_vertex(vp, 0.0, 0.0, z);
    win_vertex(vp, 2.0 * pc->w, 0.0, z);
    win_vertex(vp, 0.0, 2.0 * pc->h, z);
    glEnd();
    glFinish();
}

static void section_depth(void)
{
    probe_ctx pc = {0};
    if (!ctx_open(&pc, 2, 2)) {
        ctx_close(&pc);
        return;
    }
    const double zr = 16777215.0;
    GLint bpv = 0;
    printf("== depth: window z -> stored 24-bit depth\n");
    const double clears[] = {0.0, 0.5, 1.0};
    for (size_t i = 0; i < 3; i++) {
        ctx_reset(&pc);
        glClearDepth(clears[i]);
        glClear(GL_DEPTH_BUFFER_BIT);
        glFinish();
        uint32_t raw = depth_at(&pc, 0, 0, &bpv);
        printf("   glClearDepth(%g): raw 0x%08x (%d bytes per value)\n", clears[i], raw, bpv);
    }
    /* z values whose z * (2^24 - 1) sits at or beside k + 0.5. The window
     * depth that reaches the depth stage is not z itself: the clip z = 2z - 1
     * is rounded to a float (which loses the low bits of small z), and the
     * viewport maps it back with z_ndc * 0.5 + 0.5 in float. 'z_w' is that
     * float; 'model' is rint(fl32(z_w * 16777215.0f)), rounding half to even. */
    const double ks[] = {0,       1,       2,       3,       100,     1000,     65535,    1048575,
                         4194303, 4194304, 8388606, 8388607, 8388608, 12582911, 16777213, 16777214};
    int n_round = 0, n_model = 0, n = 0;
    printf("   %-14s %-14s %-20s %-9s %-9s %-9s\n", "z asked", "z_w (float)", "z_w*(2^24-1) exact",
           "round", "model", "stored");
    for (size_t i = 0; i < sizeof ks / sizeof ks[0]; i++) {
        float f0 = (float)((ks[i] + 0.5) / zr);
        float fs[3] = {nextafterf(f0, 0.0f), f0, nextafterf(f0, 1.0f)};
        for (int j = 0; j < 3; j++) {
            float f = fs[j];
            ctx_reset(&pc);
            draw_depth_quad(&pc, (double)f, GL_ALWAYS, 1.0f);
            uint32_t raw = depth_at(&pc, 0, 0, &bpv) & 0xffffffu;
            float zw = window_z_float((double)f);
            double exact = (double)zw * zr;
            double model = depth_model(zw);
            n++;
            n_round += (double)raw == floor(exact + 0.5);
            n_model += (double)raw == model;
            printf("   %-14.9g %-14.9g %-20.6f %-9.0f %-9.0f %-9u%s\n", (double)f, (double)zw,
                   exact, floor(exact + 0.5), model, raw,
                   (double)raw != model ? "  <- not the model" : "");
        }
    }
    printf("   %d values: %d stored round(z_w*(2^24-1)) (exact, half up), %d the model\n", n,
           n_round, n_model);
    /* Random depths over [0, 1]. */
    uint64_t seed = 0x9e3779b97f4a7c15u;
    int r_round = 0, r_model = 0, r_n = 2000;
    for (int i = 0; i < r_n; i++) {
        seed ^= seed >> 12;
        seed ^= seed << 25;
        seed ^= seed >> 27;
        double z = (double)((seed * 2685821657736338717u) >> 11) / 9007199254740992.0;
        ctx_reset(&pc);
        draw_depth_quad(&pc, z, GL_ALWAYS, 1.0f);
        uint32_t raw = depth_at(&pc, 0, 0, &bpv) & 0xffffffu;
        float zw = window_z_float(z);
        r_round += (double)raw == floor((double)zw * zr + 0.5);
        r_model += (double)raw == depth_model(zw);
    }
    printf("   %d random z in [0,1]: %d stored round(z_w*(2^24-1)), %d the model\n", r_n, r_round,
           r_model);
    const double plain[] = {0.0, 1.0, 0.5, 0.25, 0.75, 1.0 / 3.0, 2.0 / 3.0, 0.1};
    printf("   plain values:");
    for (size_t i = 0; i < sizeof plain / sizeof plain[0]; i++) {
        ctx_reset(&pc);
        draw_depth_quad(&pc, plain[i], GL_ALWAYS, 1.0f);
        printf(" %.6g->%u", plain[i], depth_at(&pc, 0, 0, &bpv) & 0xffffffu);
    }
    printf("\n");

    /* Depth ties under GL_GREATER (clear 0): the second quad at the same
     * depth, and at a depth that differs only below the 24-bit step. */
    printf("   GL_GREATER, clear 0: quad A (red) then quad B (green):\n");
    const double pairs[][2] = {{0.5, 0.5},
                               {0.25, 0.25 + 1.0 / 67108864.0},
                               {0.25, 0.25 + 3.0 / 67108864.0},
                               {0.0, 0.0},
                               {1.0, 1.0}};
    for (size_t i = 0; i < sizeof pairs / sizeof pairs[0]; i++) {
        ctx_reset(&pc);
        draw_depth_quad(&pc, pairs[i][0], GL_GREATER, 1.0f);
        uint32_t da = depth_at(&pc, 0, 0, &bpv) & 0xffffffu;
        const uint8_t *pa = pixel(&pc, 0, 0);
        bool a_drawn = pa[0] == 255;
        draw_depth_quad(&pc, pairs[i][1], GL_GREATER, 0.0f);
        uint32_t db = depth_at(&pc, 0, 0, &bpv) & 0xffffffu;
        const uint8_t *pb = pixel(&pc, 0, 0);
        printf("     zA=%.10g zB=%.10g: A %s (depth %u), B %s (depth after %u)\n", pairs[i][0],
               pairs[i][1], a_drawn ? "drawn" : "not drawn", da,
               pb[1] == 255 ? "drawn" : "not drawn", db);
    }
    /* Clipping in z: a quad just beyond the near plane (z_ndc > 1). */
    ctx_reset(&pc);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    glVertex4d(-1.0, -1.0, 1.0 + 1.0 / 1024.0, 1.0);
    glVertex4d(3.0, -1.0, 1.0 + 1.0 / 1024.0, 1.0);
    glVertex4d(-1.0, 3.0, 1.0 + 1.0 / 1024.0, 1.0);
    glEnd();
    glFinish();
    printf("   a quad at z_ndc = 1 + 1/1024 (just nearer than the near plane): %s\n",
           lit(&pc, 0, 0) ? "drawn (not clipped)" : "clipped");
    ctx_close(&pc);
}

/* ---- points ------------------------------------------------------------------ */

static void section_points(void)
{
    probe_ctx pc = {0};
    if (!ctx_open(&pc, 8, 8)) {
        ctx_close(&pc);
        return;
    }
    viewport_box vp = full_box(&pc);
    printf("== points, size 1: which pixel a point at (x, y) lights\n");
    /* The rule the sweep below shows, checked on every 1/512 step. */
    int rule_ok = 0, rule_n = 0;
    for (int k = -512; k <= 512; k++) {
        for (int axis = 0; axis < 2; axis++) {
            double v = 3.5 + k / 512.0;
            double x = axis == 0 ? v : 3.5, y = axis == 0 ? 3.5 : v;
            ctx_reset(&pc);
            glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
            glBegin(GL_POINTS);
            win_vertex(vp, x, y, 0.5);
            glEnd();
            glFinish();
            /* x to the nearest 1/256, ties up; y likewise, ties down. */
            int px = (int)floor(floor(x * 256.0 + 0.5) / 256.0);
            int py = (int)floor(ceil(y * 256.0 - 0.5) / 256.0);
            int count = 0;
            for (int j = 0; j < pc.h; j++) {
                for (int i = 0; i < pc.w; i++) {
                    count += lit(&pc, i, j);
                }
            }
            rule_n++;
            rule_ok += count == 1 && lit(&pc, px, py);
        }
    }
    printf("   fact: points light pixel (floor(x), floor(y)) of x rounded half up, y rounded "
           "half down, to 1/256: %d of %d positions\n",
           rule_ok, rule_n);
    /* Sweep one axis in 1/512 steps and report where the lit pixel changes. */
    for (int axis = 0; axis < 2; axis++) {
        int prev = -100;
        printf("   sweep %s from 2.5 to 5.0 (other coordinate 3.5): lit pixel changes at",
               axis == 0 ? "x" : "y");
        for (int k = 0; k <= 1280; k++) {
            double v = 2.5 + k / 512.0;
            ctx_reset(&pc);
            glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
            glBegin(GL_POINTS);
            win_vertex(vp, axis == 0 ? v : 3.5, axis == 0 ? 3.5 : v, 0.5);
            glEnd();
            glFinish();
            int at = -1, n = 0;
            for (int j = 0; j < pc.h; j++) {
                for (int i = 0; i < pc.w; i++) {
                    if (lit(&pc, i, j)) {
                        at = axis == 0 ? i : j;
                        n++;
                    }
                }
            }
            if (at != prev || n != 1) {
                printf(" %s=%.6f (%g/512 past 2.5)->%d%s", axis == 0 ? "x" : "y", v, (double)k, at,
                       n != 1 ? "(count!=1)" : "");
                prev = at;
            }
        }
        printf("\n");
    }
    const double fr[] = {0.0, 1.0 / 512.0,       0.25, 0.5 - 1.0 / 512.0,
                         0.5, 0.5 + 1.0 / 512.0, 0.75, 1.0 - 1.0 / 512.0};
    for (int axis = 0; axis < 2; axis++) {
        for (size_t i = 0; i < sizeof fr / sizeof fr[0]; i++) {
            double x = axis == 0 ? 3.0 + fr[i] : 3.5;
            double y = axis == 0 ? 3.5 : 3.0 + fr[i];
            ctx_reset(&pc);
            glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
            glBegin(GL_POINTS);
            win_vertex(vp, x, y, 0.5);
            glEnd();
            glFinish();
            printf("   (%.6f, %.6f):", x, y);
            print_lit_list(&pc);
            printf("\n");
        }
    }
    ctx_close(&pc);
}

/* ---- lines ------------------------------------------------------------------- */

/* The L1 distance from the pixel centre c to the nearest point of the
 * segment a + t (b - a), 0 <= t <= 1: a convex piecewise-linear function of
 * t, so its minimum lies at an end or where x or y passes the centre. */
static double segment_l1(pt2 a, pt2 b, pt2 c)
{
    double dx = b.x - a.x, dy = b.y - a.y;
    double ts[4] = {0.0, 1.0, -1.0, -1.0};
    if (dx != 0.0) {
        ts[2] = (c.x - a.x) / dx;
    }
    if (dy != 0.0) {
        ts[3] = (c.y - a.y) / dy;
    }
    double best = INFINITY;
    for (int i = 0; i < 4; i++) {
        if (ts[i] < 0.0 || ts[i] > 1.0) {
            continue;
        }
        double d = fabs(a.x + ts[i] * dx - c.x) + fabs(a.y + ts[i] * dy - c.y);
        best = d < best ? d : best;
    }
    return best;
}

/* The GL "diamond exit" rule: pixel (i, j) is lit when the segment meets the
 * open diamond |x - xc| + |y - yc| < 1/2 about its centre and leaves it,
 * that is, the end point b is not inside. */
static bool diamond_lit(pt2 a, pt2 b, int i, int j)
{
    pt2 c = {i + 0.5, j + 0.5};
    bool b_inside = fabs(b.x - c.x) + fabs(b.y - c.y) < 0.5;
    return !b_inside && segment_l1(a, b, c) < 0.5;
}

static void diamond_exit(pt2 a, pt2 b, int w, int h)
{
    bool any = false;
    for (int j = 0; j < h; j++) {
        for (int i = 0; i < w; i++) {
            if (diamond_lit(a, b, i, j)) {
                printf(" (%d,%d)", i, j);
                any = true;
            }
        }
    }
    if (!any) {
        printf(" none");
    }
}

static void draw_line(const probe_ctx *pc, pt2 a, pt2 b)
{
    viewport_box vp = full_box(pc);
    ctx_reset(pc);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glBegin(GL_LINES);
    win_vertex(vp, a.x, a.y, 0.5);
    win_vertex(vp, b.x, b.y, 0.5);
    glEnd();
    glFinish();
}

/* Random segments (ends on the 1/256 grid, so snapping leaves them alone)
 * against the diamond-exit rule, pixel by pixel. */
static void lines_random(void)
{
    probe_ctx pc = {0};
    if (!ctx_open(&pc, 16, 16)) {
        ctx_close(&pc);
        return;
    }
    uint64_t s = 0x2545f4914f6cdd1du;
    int segs = 2000, same = 0, extra = 0, missing = 0, ties = 0, lit_total = 0;
    int shown = 0;
    for (int n = 0; n < segs; n++) {
        pt2 e[2];
        for (int k = 0; k < 2; k++) {
            s ^= s >> 12;
            s ^= s << 25;
            s ^= s >> 27;
            uint64_t r = s * 2685821657736338717u;
            e[k].x = (double)((r >> 20) % 4097u) / 256.0;
            e[k].y = (double)((r >> 40) % 4097u) / 256.0;
        }
        draw_line(&pc, e[0], e[1]);
        bool all = true;
        for (int j = 0; j < pc.h; j++) {
            for (int i = 0; i < pc.w; i++) {
                bool g = lit(&pc, i, j), d = diamond_lit(e[0], e[1], i, j);
                lit_total += g;
                if (g == d) {
                    continue;
                }
                all = false;
                /* A tie: the segment only touches the diamond's boundary, or
                 * an end lies on it. */
                pt2 c = {i + 0.5, j + 0.5};
                double m = segment_l1(e[0], e[1], c);
                double fb = fabs(e[1].x - c.x) + fabs(e[1].y - c.y);
                double fa = fabs(e[0].x - c.x) + fabs(e[0].y - c.y);
                if (m == 0.5 || fb == 0.5 || fa == 0.5) {
                    ties++;
                } else if (g) {
                    extra++;
                } else {
                    missing++;
                }
                if (shown < 6 && m != 0.5 && fb != 0.5 && fa != 0.5) {
                    printf("     differs: (%.6f,%.6f)->(%.6f,%.6f) pixel (%d,%d) llvmpipe %d "
                           "diamond %d (min L1 %.5f, end L1 %.5f)\n",
                           e[0].x, e[0].y, e[1].x, e[1].y, i, j, g, d, m, fb);
                    shown++;
                }
            }
        }
        same += all;
    }
    printf("   %d random segments in 16x16 (ends on the 1/256 grid): %d light exactly the "
           "diamond-exit pixels; of %d lit pixels, %d differ at a tie (segment or end on a "
           "diamond's boundary), %d extra and %d missing elsewhere\n",
           segs, same, lit_total, ties, extra, missing);
    ctx_close(&pc);
}

/* Two segments on which llvmpipe's line set-up, computed in float, snaps a
 * corner of the line's quad (v + offset - 1/2, within float rounding of a
 * 1/512 step) to the other 1/256 step than the same set-up in exact
 * arithmetic would: the pixels it lights, and the pixel the exact set-up
 * would light instead. */
static void lines_float(void)
{
    probe_ctx pc = {0};
    if (!ctx_open(&pc, 512, 512)) {
        ctx_close(&pc);
        return;
    }
    const pt2 seg[][2] = {
        {{424.4765625, 212.7421875}, {427.62890625, 213.53515625}},
        {{297.1904296875, 186.662109375}, {299.6572265625, 182.353515625}},
    };
    const char *exact[] = {"(425,213) instead of (425,212)", "(298,183) instead of (299,183)"};
    for (size_t i = 0; i < sizeof seg / sizeof seg[0]; i++) {
        draw_line(&pc, seg[i][0], seg[i][1]);
        printf("   float set-up (%.10g,%.10g)->(%.10g,%.10g) in 512x512:", seg[i][0].x, seg[i][0].y,
               seg[i][1].x, seg[i][1].y);
        print_lit_list(&pc);
        printf("; exact arithmetic would light %s\n", exact[i]);
    }
    ctx_close(&pc);
}

static void section_lines(void)
{
    probe_ctx pc = {0};
    if (!ctx_open(&pc, 8, 8)) {
        ctx_close(&pc);
        return;
    }
    printf("== lines, width 1: pixels lit (llvmpipe) and what the diamond-exit rule lights\n");
    const pt2 seg[][2] = {
        {{1.5, 3.5}, {6.5, 3.5}}, {{6.5, 3.5}, {1.5, 3.5}},     {{1.0, 3.5}, {6.0, 3.5}},
        {{1.0, 3.0}, {6.0, 3.0}}, {{1.25, 3.25}, {6.75, 3.25}}, {{3.5, 1.5}, {3.5, 6.5}},
        {{3.5, 6.5}, {3.5, 1.5}}, {{3.0, 1.0}, {3.0, 6.0}},     {{1.5, 1.5}, {6.5, 6.5}},
        {{6.5, 6.5}, {1.5, 1.5}}, {{1.0, 1.0}, {6.0, 6.0}},     {{1.5, 1.5}, {6.5, 3.5}},
        {{1.0, 1.0}, {7.0, 4.0}}, {{1.5, 6.5}, {6.5, 1.5}},     {{2.0, 2.0}, {2.0, 2.0}},
        {{3.2, 3.2}, {3.7, 3.4}},
    };
    for (size_t i = 0; i < sizeof seg / sizeof seg[0]; i++) {
        draw_line(&pc, seg[i][0], seg[i][1]);
        printf("   (%g,%g)->(%g,%g)\n      llvmpipe:", seg[i][0].x, seg[i][0].y, seg[i][1].x,
               seg[i][1].y);
        print_lit_list(&pc);
        printf("\n      diamond: ");
        diamond_exit(seg[i][0], seg[i][1], pc.w, pc.h);
        printf("\n");
    }
    ctx_close(&pc);
    lines_random();
    lines_float();
}

/* ---- window coordinates -------------------------------------------------------- */

/* Mesa computes window coordinates in float. The model measured here, for
 * a modelview y' = s y - 1 (s = fl(2/h) for a viewport h rows high at the
 * bottom of a framebuffer fb_h rows high) and an identity projection:
 * y_c = fl(fl(s y) - 1), each step rounded (the vertex program's multiply,
 * then its add), then y_down = fma(y_c, -h/2, fb_h - h/2) rounded once (the
 * viewport mapping, in llvmpipe's y-down frame). volatile keeps each
 * rounding where it is written. */
static float window_y_down_model(float y, float s, float h, float fb_h)
{
    volatile float p = y * s;
    volatile float yc = p - 1.0f;
    return fmaf(yc, -h / 2.0f, fb_h - h / 2.0f);
}

/* Two other models, which the measurement rules out: the vertex program's
 * multiply-add fused, or the viewport's multiply and add rounded apart. */
static float window_y_down_fused_vertex(float y, float s, float h, float fb_h)
{
    volatile float yc = fmaf(y, s, -1.0f);
    return fmaf(yc, -h / 2.0f, fb_h - h / 2.0f);
}

static float window_y_down_split_viewport(float y, float s, float h, float fb_h)
{
    volatile float p = y * s;
    volatile float yc = p - 1.0f;
    volatile float q = yc * (-h / 2.0f);
    return q + (fb_h - h / 2.0f);
}

/* The row (y up) a size-1 point at y_down lights: util_iround(256 y_down),
 * minus 1, to pixels (the points section's rule in the y-down frame). */
static int point_row(float y_down, int fb_h)
{
    float f = 256.0f * y_down;
    int snapped = (int)(f >= 0.0f ? f + 0.5f : f - 0.5f);
    int py_down = (snapped - 1) >> 8;
    return fb_h - 1 - py_down;
}

/* The lit row of column col, or -1. */
static int lit_row(const probe_ctx *pc, int col)
{
    for (int y = 0; y < pc->h; y++) {
        if (lit(pc, col, y)) {
            return y;
        }
    }
    return -1;
}

/* Points at y = m - 1/512, m = 1 .. h - 1, for viewports of heights that
 * are not powers of two: exactly on a snapping tie that decides between
 * rows m - 1 and m, so the float error of the window y shows as the row. */
static void section_window(void)
{
    probe_ctx pc = {0};
    const int fb_w = 64, fb_h = 512;
    if (!ctx_open(&pc, fb_w, fb_h)) {
        ctx_close(&pc);
        return;
    }
    printf("== window coordinates: float arithmetic, measured with points on 1/512 ties\n");
    const int heights[] = {40, 48, 60, 80, 100, 120, 144, 200, 240, 300, 360, 480};
    int n = 0, model_ok = 0, exact_ok = 0, apart = 0, fused_ok = 0, split_ok = 0;
    for (size_t hi = 0; hi < sizeof heights / sizeof heights[0]; hi++) {
        int h = heights[hi];
        const float sx = 2.0f / (float)fb_w, sy = 2.0f / (float)h;
        /* Column-major: x' = sx x - 1, y' = sy y - 1. */
        const GLfloat mv[16] = {sx, 0, 0, 0, 0, sy, 0, 0, 0, 0, 1, 0, -1, -1, 0, 1};
        for (int m0 = 1; m0 < h; m0 += fb_w - 2) {
            /* One frame: a point per column, each at its own tie. */
            ctx_reset(&pc);
            glViewport(0, 0, fb_w, h);
            glMatrixMode(GL_MODELVIEW);
            glLoadMatrixf(mv);
            glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
            glBegin(GL_POINTS);
            for (int col = 1; col < fb_w - 1 && m0 + col - 1 < h; col++) {
                glVertex3d(col + 0.5, (m0 + col - 1) - 1.0 / 512.0, 0.0);
            }
            glEnd();
            glFinish();
            for (int col = 1; col < fb_w - 1 && m0 + col - 1 < h; col++) {
                double y = (m0 + col - 1) - 1.0 / 512.0;
                int model =
                    point_row(window_y_down_model((float)y, sy, (float)h, (float)fb_h), fb_h);
                int exact = point_row((float)(fb_h - y), fb_h);
                float fy = (float)y, fh = (float)h, ffb = (float)fb_h;
                int fused = point_row(window_y_down_fused_vertex(fy, sy, fh, ffb), fb_h);
                int split = point_row(window_y_down_split_viewport(fy, sy, fh, ffb), fb_h);
                int got = lit_row(&pc, col);
                n++;
                model_ok += got == model;
                exact_ok += got == exact;
                fused_ok += got == fused;
                split_ok += got == split;
                apart += model != exact;
            }
        }
    }
    printf("   %d ties at y = m - 1/512 in viewports 40 .. 480 rows high (scale fl(2/h)); "
           "the model and the exact y differ on %d\n",
           n, apart);
    printf("   fact: %d of %d points light the row of y_c = fl(fl(s y) - 1), "
           "y_down = fma(y_c, -h/2, fb_h - h/2); %d the row of the exact y\n",
           model_ok, n, exact_ok);
    printf("   with the vertex multiply-add fused: %d; with the viewport's multiply and add "
           "rounded apart: %d\n",
           fused_ok, split_ok);
    ctx_close(&pc);
}

/* ---- perspective-correct interpolation ------------------------------------------ */

/* Random perspective triangles: every lit pixel's colour against
 * round(255 c) with c interpolated perspective-correct at the pixel centre
 * (in double), and its depth against z_w (2^24 - 1), z_w affine in window
 * coordinates. */
static void persp_random(void)
{
    probe_ctx pc = {0};
    if (!ctx_open(&pc, 64, 64)) {
        ctx_close(&pc);
        return;
    }
    uint64_t s = 0xda3e39cb94b95bdbu;
    int tris = 300, pixels = 0, col_exact = 0, depth_exact = 0, depth_within1 = 0;
    double max_col = 0.0, max_depth = 0.0, max_rel = 0.0;
    for (int n = 0; n < tris; n++) {
        double sx[3], sy[3], w[3], zw[3];
        float col[3][3];
        ctx_reset(&pc);
        glShadeModel(GL_SMOOTH);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        glBegin(GL_TRIANGLES);
        for (int k = 0; k < 3; k++) {
            double r[7];
            for (int q = 0; q < 7; q++) {
                r[q] = rng_next(&s);
            }
            double nx = 2.4 * r[0] - 1.2, ny = 2.4 * r[1] - 1.2, nz = 1.8 * r[2] - 0.9;
            w[k] = 0.5 + 3.5 * r[3];
            for (int c = 0; c < 3; c++) {
                col[k][c] = (float)r[4 + c];
            }
            float xc = (float)(nx * w[k]), yc = (float)(ny * w[k]), zc = (float)(nz * w[k]);
            float wf = (float)w[k];
            w[k] = (double)wf;
            /* the window position as the float inputs give it, in double */
            sx[k] = ((double)xc / w[k] + 1.0) * 32.0;
            sy[k] = ((double)yc / w[k] + 1.0) * 32.0;
            zw[k] = ((double)zc / w[k] + 1.0) * 0.5;
            glColor4f(col[k][0], col[k][1], col[k][2], 1.0f);
            glVertex4f(xc, yc, zc, wf);
        }
        glEnd();
        glFinish();
        double area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]);
        if (fabs(area) < 1.0) {
            continue;
        }
        GLint bpv = 0;
        for (int y = 0; y < pc.h; y++) {
            for (int x = 0; x < pc.w; x++) {
                if (!lit(&pc, x, y)) {
                    continue;
                }
                double px = x + 0.5, py = y + 0.5, l[3];
                l[0] = ((sx[1] - px) * (sy[2] - py) - (sx[2] - px) * (sy[1] - py)) / area;
                l[1] = ((sx[2] - px) * (sy[0] - py) - (sx[0] - px) * (sy[2] - py)) / area;
                l[2] = 1.0 - l[0] - l[1];
                double q = l[0] / w[0] + l[1] / w[1] + l[2] / w[2];
                const uint8_t *p = pixel(&pc, x, y);
                bool exact = true;
                for (int c = 0; c < 3; c++) {
                    double v = 0.0;
                    for (int k = 0; k < 3; k++) {
                        v += (l[k] / w[k]) / q * (double)col[k][c];
                    }
                    exact = exact && p[c] == (uint8_t)floor(v * 255.0 + 0.5);
                    max_col = fmax(max_col, fabs(p[c] - v * 255.0));
                }
                double z = (l[0] * zw[0] + l[1] * zw[1] + l[2] * zw[2]) * 16777215.0;
                double d = (double)(depth_at(&pc, x, y, &bpv) & 0xffffffu);
                max_depth = fmax(max_depth, fabs(d - z));
                {
                    /* z's change across one pixel in x and in y, in depth units */
                    double gx = ((sy[1] - sy[2]) * zw[0] + (sy[2] - sy[0]) * zw[1] +
                                 (sy[0] - sy[1]) * zw[2]) /
                                area,
                           gy = ((sx[2] - sx[1]) * zw[0] + (sx[0] - sx[2]) * zw[1] +
                                 (sx[1] - sx[0]) * zw[2]) /
                                area;
                    double grad = (fabs(gx) + fabs(gy)) * 16777215.0;
                    if (grad > 0.0 && fabs(d - z) > 1.0) {
                        max_rel = fmax(max_rel, fabs(d - z) / grad);
                    }
                }
                depth_exact += d == floor(z + 0.5);
                depth_within1 += fabs(d - floor(z + 0.5)) <= 1.0;
                col_exact += exact;
                pixels++;
            }
        }
    }
    printf("   %d random perspective triangles in 64x64, %d pixels: colour = round(255 c) "
           "(c perspective-correct) at %d, max |stored - 255 c| = %.4f;\n   depth = "
           "round(z_w (2^24-1)) at %d, within 1 at %d, max |stored - z_w (2^24-1)| = %.3f\n",
           tris, pixels, col_exact, max_col, depth_exact, depth_within1, max_depth);
    printf("   the depth error in units of the triangle's depth change across one pixel "
           "(|dz/dx| + |dz/dy|): at most %.2e\n",
           max_rel);
    ctx_close(&pc);
}

/* Exact ties of interpolated colours: a smooth triangle with w = 1 whose
 * vertices sit on half pixels, so that every barycentric weight at a pixel
 * centre is a fraction num / A2 of integers (in half-pixel units), and
 * 255 num / A2 often lands exactly on k + 1/2. Which way llvmpipe's float
 * interpolation takes each such tie. */
static void persp_ties(void)
{
    probe_ctx pc = {0};
    if (!ctx_open(&pc, 64, 64)) {
        ctx_close(&pc);
        return;
    }
    /* window (61.5, 40.5) (61.5, 61.5) (31.5, 58.5), red, green, blue */
    const int64_t hx[3] = {123, 123, 63}, hy[3] = {81, 123, 117};
    viewport_box vp = full_box(&pc);
    ctx_reset(&pc);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 3; k++) {
        glColor4f(k == 0 ? 1.0f : 0.0f, k == 1 ? 1.0f : 0.0f, k == 2 ? 1.0f : 0.0f, 1.0f);
        win_vertex(vp, (double)hx[k] / 2.0, (double)hy[k] / 2.0, 0.5);
    }
    glEnd();
    glFinish();
    int64_t a2 = (hx[1] - hx[0]) * (hy[2] - hy[0]) - (hx[2] - hx[0]) * (hy[1] - hy[0]);
    int up[3] = {0, 0, 0}, down[3] = {0, 0, 0}, even[3] = {0, 0, 0}, other = 0;
    for (int y = 0; y < pc.h; y++) {
        for (int x = 0; x < pc.w; x++) {
            if (!lit(&pc, x, y)) {
                continue;
            }
            int64_t px = 2 * x + 1, py = 2 * y + 1, num[3];
            num[0] = (hx[1] - px) * (hy[2] - py) - (hx[2] - px) * (hy[1] - py);
            num[1] = (hx[2] - px) * (hy[0] - py) - (hx[0] - px) * (hy[2] - py);
            num[2] = a2 - num[0] - num[1];
            const uint8_t *p = pixel(&pc, x, y);
            for (int c = 0; c < 3; c++) {
                if ((510 * num[c]) % (2 * a2) != a2) {
                    continue; /* not a tie */
                }
                int64_t lo = (510 * num[c] - a2) / (2 * a2);
                if (p[c] == lo + 1) {
                    up[c]++;
                } else if (p[c] == lo) {
                    down[c]++;
                } else {
                    other++;
                }
                even[c] += p[c] % 2 == 0;
            }
        }
    }
    printf("   exact ties of 255 c on a smooth w = 1 triangle (red, green, blue): up %d %d %d, "
           "down %d %d %d, to the even byte %d %d %d, neither %d\n",
           up[0], up[1], up[2], down[0], down[1], down[2], even[0], even[1], even[2], other);
    ctx_close(&pc);
}

static void section_persp(void)
{
    probe_ctx pc = {0};
    if (!ctx_open(&pc, 16, 16)) {
        ctx_close(&pc);
        return;
    }
    printf("== persp: colour and depth across a triangle whose vertices have w = 1, 4, 2\n");
    /* NDC positions, w and window depth of the three vertices. */
    const double nx[3] = {-0.875, 0.875, -0.875}, ny[3] = {-0.875, -0.875, 0.875};
    const double w[3] = {1.0, 4.0, 2.0};
    const double zw[3] = {0.25, 0.75, 0.5};
    const float col[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    ctx_reset(&pc);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3; i++) {
        glColor4f(col[i][0], col[i][1], col[i][2], 1.0f);
        glVertex4d(nx[i] * w[i], ny[i] * w[i], (2.0 * zw[i] - 1.0) * w[i], w[i]);
    }
    glEnd();
    glFinish();
    GLint bpv = 0;
    /* Window positions of the vertices. */
    double sx[3], sy[3];
    for (int i = 0; i < 3; i++) {
        sx[i] = (nx[i] + 1.0) * 8.0;
        sy[i] = (ny[i] + 1.0) * 8.0;
    }
    double area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]);
    int count = 0, col_exact = 0, col_affine = 0, depth_exact = 0;
    double max_col_err = 0.0, max_depth_err = 0.0;
    for (int y = 0; y < pc.h; y++) {
        for (int x = 0; x < pc.w; x++) {
            if (!lit(&pc, x, y)) {
                continue;
            }
            double px = x + 0.5, py = y + 0.5;
            double l[3];
            l[0] = ((sx[1] - px) * (sy[2] - py) - (sx[2] - px) * (sy[1] - py)) / area;
            l[1] = ((sx[2] - px) * (sy[0] - py) - (sx[0] - px) * (sy[2] - py)) / area;
            l[2] = 1.0 - l[0] - l[1];
            double q = l[0] / w[0] + l[1] / w[1] + l[2] / w[2];
            const uint8_t *p = pixel(&pc, x, y);
            bool exact = true, affine = true;
            for (int c = 0; c < 3; c++) {
                double persp = 0.0, aff = 0.0;
                for (int i = 0; i < 3; i++) {
                    persp += (l[i] / w[i]) / q * col[i][c];
                    aff += l[i] * col[i][c];
                }
                exact = exact && p[c] == (uint8_t)floor(persp * 255.0 + 0.5);
                affine = affine && p[c] == (uint8_t)floor(aff * 255.0 + 0.5);
                double e = fabs(p[c] - persp * 255.0);
                max_col_err = e > max_col_err ? e : max_col_err;
            }
            double z = l[0] * zw[0] + l[1] * zw[1] + l[2] * zw[2];
            uint32_t d = depth_at(&pc, x, y, &bpv) & 0xffffffu;
            double de = fabs((double)d - z * 16777215.0);
            max_depth_err = de > max_depth_err ? de : max_depth_err;
            depth_exact += (double)d == floor(z * 16777215.0 + 0.5);
            count++;
            col_exact += exact;
            col_affine += affine;
            if ((x == 2 && y == 2) || (x == 8 && y == 4) || (x == 4 && y == 8) ||
                (x == 6 && y == 6) || (x == 12 && y == 2)) {
                printf("   pixel (%2d,%2d): stored rgb %3d %3d %3d, perspective 255c = %.3f %.3f "
                       "%.3f, depth %u vs z*(2^24-1) = %.3f\n",
                       x, y, p[0], p[1], p[2], 255.0 * (l[0] / w[0]) / q, 255.0 * (l[1] / w[1]) / q,
                       255.0 * (l[2] / w[2]) / q, d, z * 16777215.0);
            }
        }
    }
    printf("   %d pixels: colour = round(255 * perspective-correct) at %d, = round(255 * "
           "screen-affine) at %d; max |stored - 255c| = %.3f\n",
           count, col_exact, col_affine, max_col_err);
    printf("   depth = round(z_affine * (2^24-1)) at %d of %d; max |stored - z*(2^24-1)| = %.3f\n",
           depth_exact, count, max_depth_err);
    ctx_close(&pc);
    persp_random();
    persp_ties();
}

/* ---- viewport ------------------------------------------------------------------ */

static void viewport_case(probe_ctx *pc, GLint x, GLint y, GLsizei w, GLsizei h, double extent)
{
    ctx_reset(pc);
    glViewport(x, y, w, h);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    /* A triangle from NDC (-extent, -extent), far beyond the viewport when
     * extent > 1: it shows whether anything outside the viewport is drawn. */
    glBegin(GL_TRIANGLES);
    glVertex4d(-extent, -extent, 0.0, 1.0);
    glVertex4d(3.0 * extent, -extent, 0.0, 1.0);
    glVertex4d(-extent, 3.0 * extent, 0.0, 1.0);
    glEnd();
    glFinish();
    int x0 = pc->w, x1 = -1, y0 = pc->h, y1 = -1;
    for (int j = 0; j < pc->h; j++) {
        for (int i = 0; i < pc->w; i++) {
            if (lit(pc, i, j)) {
                x0 = i < x0 ? i : x0;
                x1 = i > x1 ? i : x1;
                y0 = j < y0 ? j : y0;
                y1 = j > y1 ? j : y1;
            }
        }
    }
    printf("   glViewport(%d, %d, %d, %d), triangle to NDC +-%g: pixels x %d..%d, y %d..%d\n", x, y,
           w, h, extent, x0, x1, y0, y1);
}

/* The lit bounding box after drawing a quad over NDC [-extent, extent]^2
 * (two triangles), printed after `what`. */
static void print_quad_box(probe_ctx *pc, const char *what, double extent)
{
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    glVertex4d(-extent, -extent, 0.0, 1.0);
    glVertex4d(extent, -extent, 0.0, 1.0);
    glVertex4d(extent, extent, 0.0, 1.0);
    glVertex4d(-extent, -extent, 0.0, 1.0);
    glVertex4d(extent, extent, 0.0, 1.0);
    glVertex4d(-extent, extent, 0.0, 1.0);
    glEnd();
    glFinish();
    int x0 = pc->w, x1 = -1, y0 = pc->h, y1 = -1;
    for (int j = 0; j < pc->h; j++) {
        for (int i = 0; i < pc->w; i++) {
            if (lit(pc, i, j)) {
                x0 = i < x0 ? i : x0;
                x1 = i > x1 ? i : x1;
                y0 = j < y0 ? j : y0;
                y1 = j > y1 ? j : y1;
            }
        }
    }
    printf("   %s, quad over NDC +-%g: pixels x %d..%d, y %d..%d\n", what, extent, x0, x1, y0, y1);
}

/* Fractional viewports through GL_ARB_viewport_array's glViewportIndexedf. */
static void viewport_fractional(probe_ctx *pc)
{
    typedef void (*viewport_indexed_fn)(GLuint, GLfloat, GLfloat, GLfloat, GLfloat);
    OSMESAproc proc = OSMesaGetProcAddress("glViewportIndexedf");
    if (proc == NULL) {
        printf("   glViewportIndexedf: not available\n");
        return;
    }
    viewport_indexed_fn viewport_indexed;
    memcpy(&viewport_indexed, &proc, sizeof viewport_indexed);
    const float cases[][4] = {{1.5f, 1.5f, 5.0f, 5.0f},   {1.25f, 1.25f, 5.5f, 5.5f},
                              {1.75f, 1.75f, 5.0f, 5.0f}, {1.0f, 1.0f, 5.5f, 5.5f},
                              {0.5f, 0.5f, 6.0f, 6.0f},   {1.25f, 1.25f, 5.0f, 5.0f}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const float *c = cases[i];
        char what[128];
        snprintf(what, sizeof what, "glViewportIndexedf(0, %g, %g, %g, %g) = window x %g..%g",
                 (double)c[0], (double)c[1], (double)c[2], (double)c[3], (double)c[0],
                 (double)(c[0] + c[2]));
        ctx_reset(pc);
        viewport_indexed(0, c[0], c[1], c[2], c[3]);
        print_quad_box(pc, what, 4.0);
        ctx_reset(pc);
        viewport_indexed(0, c[0], c[1], c[2], c[3]);
        snprintf(what, sizeof what, "   the same, inner quad = window x %g..%g",
                 (double)(c[0] + c[2] * 0.25f), (double)(c[0] + c[2] * 0.75f));
        print_quad_box(pc, what, 0.5);
    }
}

static void section_viewport(void)
{
    probe_ctx pc = {0};
    if (!ctx_open(&pc, 12, 12)) {
        ctx_close(&pc);
        return;
    }
    printf("== viewport\n");
    viewport_case(&pc, 2, 2, 6, 6, 1.0);
    viewport_case(&pc, 2, 2, 6, 6, 4.0);
    viewport_case(&pc, 2, 3, 5, 7, 4.0);
    viewport_case(&pc, -3, -3, 8, 8, 4.0);
    /* A point at NDC (0, 0) of an odd-sized viewport: centre 1 + 5/2 = 3.5. */
    ctx_reset(&pc);
    glViewport(1, 1, 5, 5);
    glBegin(GL_POINTS);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glVertex4d(0.0, 0.0, 0.0, 1.0);
    glEnd();
    glFinish();
    printf("   glViewport(1, 1, 5, 5), point at NDC (0,0) = window (3.5,3.5): lit");
    print_lit_list(&pc);
    printf("\n");
    GLint vp[4] = {0, 0, 0, 0};
    glViewport(0, 0, 7, 7);
    glGetIntegerv(GL_VIEWPORT, vp);
    printf("   glViewport(0, 0, 7, 7) reads back %d %d %d %d; a C double 2.7 passed to "
           "glViewport's GLint parameter is converted by C (truncation) to %d\n",
           vp[0], vp[1], vp[2], vp[3], (GLint)2.7);
    viewport_fractional(&pc);
    ctx_close(&pc);
}

/* ---- determinism ------------------------------------------------------------------ */

static void section_hash(void)
{
    probe_ctx pc = {0};
    if (!ctx_open(&pc, 256, 256)) {
        ctx_close(&pc);
        return;
    }
    ctx_reset(&pc);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    uint64_t s = 88172645463325252u;
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3 * 400; i++) {
        glColor4d(rng_next(&s), rng_next(&s), rng_next(&s), 1.0);
        double w = 0.5 + 2.0 * rng_next(&s);
        glVertex4d((2.4 * rng_next(&s) - 1.2) * w, (2.4 * rng_next(&s) - 1.2) * w,
                   (2.0 * rng_next(&s) - 1.0) * w, w);
    }
    glEnd();
    glFinish();
    GLint w = 0, h = 0, bpv = 0;
    void *buf = NULL;
    uint64_t hc = fnv1a(14695981039346656037u, pc.rgba, (size_t)pc.w * (size_t)pc.h * 4);
    uint64_t hd = 0;
    if (OSMesaGetDepthBuffer(pc.ctx, &w, &h, &bpv, &buf) && buf != NULL) {
        hd = fnv1a(14695981039346656037u, buf, (size_t)w * (size_t)h * (size_t)bpv);
    }
    const char *env = getenv("LP_NUM_THREADS");
    printf("== hash: 400 random perspective triangles, 256x256, LP_NUM_THREADS=%s\n",
           env != NULL ? env : "unset");
    printf("   colour %016llx depth %016llx\n", (unsigned long long)hc, (unsigned long long)hd);
    ctx_close(&pc);
}

/* ---- main ------------------------------------------------------------------------- */

typedef struct section {
    const char *name;
    void (*run)(void);
} section;

static const section sections[] = {
    {"info", section_info},         {"order", section_order},   {"fill", section_fill},
    {"snap", section_snap},         {"color", section_color},   {"depth", section_depth},
    {"points", section_points},     {"lines", section_lines},   {"persp", section_persp},
    {"viewport", section_viewport}, {"window", section_window}, {"hash", section_hash},
};

int main(int argc, char **argv)
{
    size_t n = sizeof sections / sizeof sections[0];
    if (argc < 2 || strcmp(argv[1], "all") == 0) {
        for (size_t i = 0; i < n; i++) {
            sections[i].run();
        }
        return 0;
    }
    for (int a = 1; a < argc; a++) {
        bool found = false;
        for (size_t i = 0; i < n; i++) {
            if (strcmp(argv[a], sections[i].name) == 0) {
                sections[i].run();
                found = true;
            }
        }
        if (!found) {
            fprintf(stderr, "rast-osmesa-probe: unknown section '%s'\n", argv[a]);
            return 2;
        }
    }
    return 0;
}
