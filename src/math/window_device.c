/*
 * Circular windows (notes ch. 1 tutorial 6) and the inside test of their
 * image on a device, the workstation transformation (tutorial 5) and the
 * two-stage complete viewing transformation (tutorial 3); see
 * rast/viewing2d.h.
 */
#include "rast/viewing2d.h"

rast_circle2 rast_circle2_make(double cx, double cy, double r)
{
    rast_circle2 c = {cx, cy, r};
    return c;
}

rast_rect2 rast_circle2_bounding_square(rast_circle2 c)
{
    if (!(c.r > 0.0)) {
        return rast_rect2_make(0, 0, 0, 0); /* also catches a NaN radius */
    }
    return rast_rect2_make(c.cx - c.r, c.cy - c.r, c.cx + c.r, c.cy + c.r);
}

rast_ellipse2 rast_ellipse2_make(double cx, double cy, double rx, double ry)
{
    rast_ellipse2 e = {cx, cy, rx, ry};
    return e;
}

bool rast_ellipse2_contains(rast_ellipse2 e, rast_vec2 p)
{
    double dx = p.x - e.cx, dy = p.y - e.cy;
    if (e.rx == e.ry) {
        return dx * dx + dy * dy <= e.rx * e.rx;
    }
    return dx * dx * (e.ry * e.ry) + dy * dy * (e.rx * e.rx) <= (e.rx * e.rx) * (e.ry * e.ry);
}

rast_status rast_mat3_circle_window_to_viewport(rast_circle2 window, rast_circle2 viewport,
                                                rast_mat3 *out)
{
    /* Mapping the bounding squares maps centre to centre and scales by
     * r_viewport / r_window on both axes, so the circle goes onto the circle. */
    return rast_mat3_window_to_viewport(rast_circle2_bounding_square(window),
                                        rast_circle2_bounding_square(viewport), out);
}

rast_status rast_mat3_workstation(rast_rect2 device, rast_mat3 *out)
{
    return rast_mat3_window_to_viewport(rast_rect2_unit(), device, out);
}

rast_status rast_mat3_viewing_complete(rast_rect2 window, rast_rect2 ndc_viewport,
                                       rast_rect2 ndc_window, rast_rect2 device_viewport,
                                       rast_mat3 *out)
{
    rast_mat3 normalise, workstation;
    rast_status st = rast_mat3_window_to_viewport(window, ndc_viewport, &normalise);
    if (st == RAST_OK) {
        st = rast_mat3_window_to_viewport(ndc_window, device_viewport, &workstation);
    }
    if (st == RAST_OK) {
        *out = rast_mat3_mul(normalise, workstation);
    }
    return st;
}
