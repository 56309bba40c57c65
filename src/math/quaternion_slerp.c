/* Spherical linear interpolation of unit quaternions: see rast/quaternion.h. */
#include "rast/quaternion.h"

#include <math.h>

/* Below this angle (radians) between a and b, slerp's weights are replaced by
 * the linear ones; the two differ by O(Ω³), far below double rounding. */
#define SLERP_LINEAR_BELOW 1e-6

rast_status rast_quat_slerp(rast_quat a, rast_quat b, double t, rast_quat *out)
{
    rast_quat ua, ub;
    if (!isfinite(t) || rast_quat_normalize(a, &ua) != RAST_OK ||
        rast_quat_normalize(b, &ub) != RAST_OK) {
        return RAST_EDEGENERATE;
    }
    if (t < 0.0 || t > 1.0) {
        return RAST_EINVAL;
    }
    /* q and -q are the same rotation: go the shorter way round. */
    double dot = ua.w * ub.w + ua.x * ub.x + ua.y * ub.y + ua.z * ub.z;
    if (dot < 0.0) {
        ub = rast_quat_neg(ub);
    }
    /* The angle Ω between the unit 4-vectors, from the chord lengths
     * |a - b| = 2 sin(Ω/2) and |a + b| = 2 cos(Ω/2): accurate for all Ω,
     * unlike acos(a . b) near Ω = 0. */
    double omega =
        2.0 * atan2(rast_quat_norm(rast_quat_sub(ua, ub)), rast_quat_norm(rast_quat_add(ua, ub)));
    double wa = 1.0 - t, wb = t;
    if (omega >= SLERP_LINEAR_BELOW) {
        double s = sin(omega);
        wa = sin((1.0 - t) * omega) / s;
        wb = sin(t * omega) / s;
    }
    return rast_quat_normalize(rast_quat_add(rast_quat_scale(ua, wa), rast_quat_scale(ub, wb)),
                               out);
}
