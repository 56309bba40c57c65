/* Translation and scaling, notes §2.2-§2.3 (see rast/transform.h). */
#include "rast/transform.h"

#include "math/transform_internal.h"

rast_mat4 rast_mat4_translate(rast_vec3 v)
{
    /* Row vectors: the displacement sits in the bottom row. */
    rast_mat4 t = rast_mat4_identity();
    t.m[3][0] = v.x;
    t.m[3][1] = v.y;
    t.m[3][2] = v.z;
    return t;
}

rast_mat4 rast_then_translate_(rast_mat4 a, rast_vec3 p)
{
    /* a . T_p only adds p, scaled by each row's w entry, to the first three
     * columns; written out it is exact where the full product would add zeros. */
    for (int i = 0; i < 4; i++) {
        a.m[i][0] += a.m[i][3] * p.x;
        a.m[i][1] += a.m[i][3] * p.y;
        a.m[i][2] += a.m[i][3] * p.z;
    }
    return a;
}

rast_mat4 rast_mat4_scale(rast_vec3 s)
{
    rast_mat4 m = rast_mat4_identity();
    m.m[0][0] = s.x;
    m.m[1][1] = s.y;
    m.m[2][2] = s.z;
    return m;
}

rast_mat4 rast_mat4_scale_about(rast_vec3 s, rast_vec3 centre)
{
    /* T_-c . S . T_c: move the centre c to the origin, scale, move back. */
    rast_mat4 m = rast_mat4_mul(rast_mat4_translate(rast_vec3_neg(centre)), rast_mat4_scale(s));
    return rast_then_translate_(m, centre);
}
