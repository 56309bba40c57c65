/* picture.h: rast_diff_compare on the two first frames, rast's expected. */
#include "picture.h"

#include "rast/diff.h"

#include <string.h>

rast_status bench_picture_compare(bench_scene *bs, bench_renderer which, rast_error *err)
{
    bench_picture *pic = &bs->pictures[which];
    memset(pic, 0, sizeof *pic);
    const bench_run *ref = &bs->runs[BENCH_RAST], *run = &bs->runs[which];
    if (ref->first == NULL || run->first == NULL) {
        return RAST_OK;
    }
    /* Both are bottom row first, as a rast_image is; neither is copied. */
    rast_image expected = {bs->scene.width, bs->scene.height, ref->first};
    rast_image actual = {bs->scene.width, bs->scene.height, run->first};
    rast_diff_policy policy;
    rast_diff_policy_default(&policy);
    rast_diff_result res;
    rast_status st = rast_diff_compare(&expected, &actual, &policy, &res, err);
    if (st == RAST_OK) {
        pic->checked = true;
        pic->same = res.pass;
        pic->identical = res.counts[RAST_DIFF_IDENTICAL];
        pic->within = res.counts[RAST_DIFF_WITHIN];
        pic->shifted = res.counts[RAST_DIFF_SHIFTED];
        pic->failing = res.counts[RAST_DIFF_FAILING];
        pic->max_delta = res.max_delta;
    }
    rast_diff_result_free(&res);
    return st;
}
