/* A transform written back as the statement of the scene language that
 * makes it (notation/notation.h), for the trace and for `rast calc`. */
#include "notation/notation.h"

#include <stdarg.h>
#include <string.h>

typedef struct text {
    char *buf;
    size_t size, used;
    int digits;
} text;

static void put(text *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void put(text *t, const char *fmt, ...)
{
    if (t->used >= t->size) {
        return;
    }
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(t->buf + t->used, t->size - t->used, fmt, ap);
    va_end(ap);
    t->used = (n < 0) ? t->size : t->used + (size_t)n;
}

static void put_numbers(text *t, const double *v, size_t n)
{
    char b[64];
    for (size_t i = 0; i < n; i++) {
        put(t, " %s", notation_number(v[i], t->digits, b, sizeof b));
    }
}

static void put_vec3(text *t, const char *word, rast_vec3 v)
{
    const double a[3] = {v.x, v.y, v.z};
    put(t, "%s", word);
    put_numbers(t, a, 3);
}

static bool is_origin(rast_vec3 p)
{
    return p.x == 0 && p.y == 0 && p.z == 0;
}

void notation_statement(const rast_xform *xf, int digits, char *buf, size_t size)
{
    text t = {buf, size, 0, digits};
    buf[0] = '\0';
    const char *axis = xf->kind == RAST_XF_ROTATE_X   ? "x"
                       : xf->kind == RAST_XF_ROTATE_Y ? "y"
                                                      : "z";
    switch (xf->kind) {
    case RAST_XF_TRANSLATE:
        put_vec3(&t, "translate", xf->v);
        break;
    case RAST_XF_SCALE:
        put_vec3(&t, "scale", xf->v);
        if (!is_origin(xf->p)) {
            put_vec3(&t, " about", xf->p);
        }
        break;
    case RAST_XF_ROTATE_X:
    case RAST_XF_ROTATE_Y:
    case RAST_XF_ROTATE_Z:
        put(&t, "rotate %s", axis);
        put_numbers(&t, &xf->angle_deg, 1);
        break;
    case RAST_XF_ROTATE_AXIS:
        put(&t, "rotate");
        put_numbers(&t, &xf->angle_deg, 1);
        put_vec3(&t, " about", xf->v);
        if (!is_origin(xf->p)) {
            put_vec3(&t, " through", xf->p);
        }
        break;
    case RAST_XF_REFLECT:
        put_vec3(&t, "reflect normal", xf->v);
        if (!is_origin(xf->p)) {
            put_vec3(&t, " through", xf->p);
        }
        break;
    case RAST_XF_ALIGN:
        put_vec3(&t, "align", xf->v);
        put_vec3(&t, " to", xf->u);
        break;
    case RAST_XF_QUATERNION: {
        const double q[4] = {xf->q.w, xf->q.x, xf->q.y, xf->q.z};
        put(&t, "quaternion");
        put_numbers(&t, q, 4);
        break;
    }
    case RAST_XF_MATRIX:
        put(&t, "matrix");
        for (int r = 0; r < 4; r++) {
            put_numbers(&t, xf->m.m[r], 4);
        }
        break;
    }
}
