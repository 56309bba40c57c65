/*
 * The comparison policy: its defaults, its checks, and the tolerance and
 * edge threshold it gives for a depth (see rast/diff.h).
 */
#include "image/diff_internal.h"

#include <math.h>
#include <string.h>

/* The largest sample of any depth compared: 16 bits. */
#define MAX_SAMPLE 65535

void rast_diff_policy_default(rast_diff_policy *policy)
{
    memset(policy, 0, sizeof *policy);
    policy->tolerance = 1;
    policy->radius = 1;
    policy->edge_threshold = -1;
    policy->shift_budget_is_ratio = true;
    policy->shift_budget_ppm = 1000;
    policy->window = 8;
    policy->window_max = 4;
}

int rast_diff_policy_edge_threshold(const rast_diff_policy *policy)
{
    return policy->edge_threshold < 0 ? policy->tolerance : policy->edge_threshold;
}

rast_status rast_diff_policy_add_mask(rast_diff_policy *policy, rast_diff_rect rect,
                                      rast_diff_coords coords, rast_error *err)
{
    if (policy->mask_count < 0 || policy->mask_count >= RAST_DIFF_MAX_MASKS) {
        return rast_error_set(err, RAST_ELIMIT, "error: more than %d masks", RAST_DIFF_MAX_MASKS);
    }
    policy->masks[policy->mask_count] = rect;
    policy->mask_coords[policy->mask_count] = coords;
    policy->mask_count++;
    return RAST_OK;
}

static rast_status check_masks(const rast_diff_policy *p, rast_error *err)
{
    const rast_ellipse2 *e = &p->inside;
    if (p->mask_outside && !(isfinite(e->cx) && isfinite(e->cy) && e->rx > 0.0 && e->ry > 0.0 &&
                             isfinite(e->rx) && isfinite(e->ry))) {
        return rast_error_set(err, RAST_EINVAL,
                              "error: the ellipse to keep needs a finite centre and finite radii "
                              "greater than 0");
    }
    if (p->mask_count < 0 || p->mask_count > RAST_DIFF_MAX_MASKS) {
        return rast_error_set(err, RAST_EINVAL, "error: %d masks (at most %d)", p->mask_count,
                              RAST_DIFF_MAX_MASKS);
    }
    for (int i = 0; i < p->mask_count; i++) {
        const rast_diff_rect *m = &p->masks[i];
        if (m->w <= 0 || m->h <= 0) {
            return rast_error_set(err, RAST_EINVAL, "error: mask %d,%d,%d,%d is empty", m->x, m->y,
                                  m->w, m->h);
        }
        if (p->mask_coords[i] != RAST_DIFF_IMAGE_COORDS &&
            p->mask_coords[i] != RAST_DIFF_WINDOW_COORDS) {
            return rast_error_set(err, RAST_EINVAL, "error: mask %d has no coordinate system", i);
        }
    }
    return RAST_OK;
}

rast_status rast_diff_policy_check(const rast_diff_policy *p, rast_error *err)
{
    if (p == NULL) {
        return rast_error_set(err, RAST_EINVAL, "error: no comparison policy");
    }
    if (p->tolerance < 0 || p->tolerance > MAX_SAMPLE) {
        return rast_error_set(err, RAST_EINVAL, "error: tolerance %d is outside 0..%d",
                              p->tolerance, MAX_SAMPLE);
    }
    if (p->tolerance_is_fraction && (p->tolerance_ppb < 0 || p->tolerance_ppb > RAST_DIFF_PPB)) {
        return rast_error_set(err, RAST_EINVAL, "error: the tolerance fraction is outside 0..1");
    }
    if (p->radius < 0 || p->radius > 16) {
        return rast_error_set(err, RAST_EINVAL, "error: radius %d is outside 0..16", p->radius);
    }
    if (p->edge_threshold < -1 || p->edge_threshold > MAX_SAMPLE) {
        return rast_error_set(err, RAST_EINVAL, "error: edge threshold %d is outside 0..%d",
                              p->edge_threshold, MAX_SAMPLE);
    }
    if (p->shift_budget_count < 0 || p->shift_budget_ppm < 0 || p->shift_budget_ppm > 1000000) {
        return rast_error_set(err, RAST_EINVAL, "error: the shift budget is outside 0..100%%");
    }
    if (p->window < 1 || p->window > 64) {
        return rast_error_set(err, RAST_EINVAL, "error: window size %d is outside 1..64",
                              p->window);
    }
    if (p->window_max < 0) {
        return rast_error_set(err, RAST_EINVAL, "error: window maximum %d is negative",
                              p->window_max);
    }
    return check_masks(p, err);
}

rast_status rast_diff_policy_resolve_(const rast_diff_policy *p, int max, int *t, int *thr,
                                      rast_error *err)
{
    int bits = max == 255 ? 8 : 16;
    /* floor(ppb * max / 10^9): both factors below 2^30 and 2^17. */
    *t = p->tolerance_is_fraction ? (int)(p->tolerance_ppb * max / RAST_DIFF_PPB) : p->tolerance;
    if (*t > max) {
        return rast_error_set(err, RAST_EINVAL,
                              "error: tolerance %d is beyond %d, the largest %d-bit sample", *t,
                              max, bits);
    }
    *thr = p->edge_threshold < 0 ? *t : p->edge_threshold;
    if (*thr > max) {
        return rast_error_set(err, RAST_EINVAL,
                              "error: edge threshold %d is beyond %d, the largest %d-bit sample",
                              *thr, max, bits);
    }
    return RAST_OK;
}

const char *rast_diff_class_name(rast_diff_class cls)
{
    switch (cls) {
    case RAST_DIFF_IDENTICAL:
        return "identical";
    case RAST_DIFF_WITHIN:
        return "within_tolerance";
    case RAST_DIFF_SHIFTED:
        return "shift_accepted";
    case RAST_DIFF_ANTIALIASED:
        return "antialiased";
    case RAST_DIFF_FAILING:
        return "failing";
    case RAST_DIFF_MASKED:
        return "masked";
    case RAST_DIFF_CLASS_COUNT:
        break;
    }
    return "unknown";
}
