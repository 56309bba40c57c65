/*
 * rast-diff EXPECTED.png ACTUAL.png [--diff OUT.png] [--json] [policy options]
 *
 * The judge of the image regression tests: compares two PNGs, at their own
 * depth, under the tolerance policy of rast/diff.h and says PASS or FAIL, in
 * one line or as JSON. Either file may be '-', standard input. Exit codes:
 * 0 pass, 1 differ, 2 error, 3 size mismatch. The manual is
 * docs/rast-diff.md.
 */
#include "options.h"

#include "args/outputs.h"

#include "rast/diff.h"
#include "rast/image.h"

#include <errno.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

enum { EXIT_PASS = 0, EXIT_DIFFER = 1, EXIT_ERROR = 2, EXIT_SIZE = 3 };

/* "-" is standard input, called <stdin> in messages and reports. */
static bool is_stdin(const char *path)
{
    return strcmp(path, "-") == 0;
}

static const char *shown(const char *path)
{
    return is_stdin(path) ? "<stdin>" : path;
}

static rast_status read_png(const char *path, rast_image16 *img, rast_error *err)
{
    return is_stdin(path) ? rast_png_read16_stream(stdin, shown(path), img, err)
                          : rast_png_read16(path, img, err);
}

/* 1 when the two files hold the same bytes, 0 when not, -1 when one cannot
 * be read (msg says why). Standard input is never read here: a pair with
 * it is always decoded. */
static int same_bytes(const char *p, const char *q, char *msg, size_t n)
{
    if (is_stdin(p) || is_stdin(q)) {
        return 0;
    }
    struct stat sp, sq;
    const char *bad = stat(p, &sp) != 0 ? p : stat(q, &sq) != 0 ? q : NULL;
    if (bad != NULL) {
        snprintf(msg, n, "%s: error: cannot open: %s", bad, strerror(errno));
        return -1;
    }
    if (sp.st_size != sq.st_size || !S_ISREG(sp.st_mode) || !S_ISREG(sq.st_mode)) {
        return 0;
    }
    FILE *fp = fopen(p, "rb"), *fq = fopen(q, "rb");
    int same = (fp != NULL && fq != NULL) ? 1 : 0;
    unsigned char bp[65536], bq[65536];
    while (same == 1) {
        size_t np = fread(bp, 1, sizeof bp, fp), nq = fread(bq, 1, sizeof bq, fq);
        if (np != nq || memcmp(bp, bq, np) != 0 || ferror(fp) || ferror(fq)) {
            same = 0;
        } else if (np == 0) {
            break;
        }
    }
    if (fp != NULL) {
        fclose(fp);
    }
    if (fq != NULL) {
        fclose(fq);
    }
    return same; /* on a read problem: decode, and let the reader report it */
}

/* Draw and write the picture of the comparison, from 8-bit copies. */
static int write_picture(const char *path, const rast_image16 *e, const rast_image16 *a,
                         const rast_diff_result *res)
{
    rast_error err;
    rast_image e8 = {0}, a8 = {0}, pic = {0};
    rast_status st = rast_image16_to_image(e, &e8, &err);
    if (st == RAST_OK) {
        st = rast_image16_to_image(a, &a8, &err);
    }
    if (st == RAST_OK) {
        st = rast_diff_image(&e8, &a8, res, &pic, &err);
    }
    if (st == RAST_OK) {
        st = rast_png_write_image(path, &pic, RAST_PNG_RGB8, &err);
    }
    rast_image_free(&pic);
    rast_image_free(&e8);
    rast_image_free(&a8);
    if (st != RAST_OK) {
        fprintf(stderr, "rast-diff: %s\n", err.message);
        return -1;
    }
    return 0;
}

/* Identical files: pass at once; decode only to draw a requested picture. */
static int report_identical_files(const diff_options *o)
{
    if (o->diff_path != NULL) {
        rast_error err;
        rast_image16 img;
        rast_diff_result res;
        if (rast_png_read16(o->expected, &img, &err) != RAST_OK) {
            fprintf(stderr, "rast-diff: %s\n", err.message);
            return EXIT_ERROR;
        }
        int bad = rast_diff_compare16(&img, &img, &o->policy, &res, &err) != RAST_OK;
        if (bad) {
            fprintf(stderr, "rast-diff: %s\n", err.message);
        }
        bad = bad || write_picture(o->diff_path, &img, &img, &res) != 0;
        rast_diff_result_free(&res);
        rast_image16_free(&img);
        if (bad) {
            return EXIT_ERROR;
        }
    }
    if (o->quiet) {
        return EXIT_PASS;
    }
    if (o->json) {
        rast_diff_write_json_identical_files(stdout, o->expected, o->actual);
    } else {
        printf("%s vs %s: PASS identical files\n", o->expected, o->actual);
    }
    return EXIT_PASS;
}

static int exit_code_of(const rast_diff_result *res)
{
    return res->pass ? EXIT_PASS : (res->reasons & RAST_DIFF_FAIL_SIZE) ? EXIT_SIZE : EXIT_DIFFER;
}

/* Both files decoded: an 8-bit and a 16-bit PNG are compared only when
 * asked to (the library would refuse them too, without the file names). */
static int check_depths(const diff_options *o, const rast_image16 *e, const rast_image16 *a)
{
    if (e->bits == a->bits || o->policy.allow_depth_mismatch) {
        return 0;
    }
    fprintf(stderr,
            "rast-diff: error: %s has %d bits per sample and %s %d; images are compared at one "
            "depth: --allow-depth-mismatch compares them at 8 bits\n",
            shown(o->expected), e->bits, shown(o->actual), a->bits);
    return -1;
}

/* Decode, compare, draw, report. */
static int compare_files(const diff_options *o)
{
    rast_error err;
    rast_image16 e = {0}, a = {0};
    rast_diff_result res = {0};
    int code = EXIT_ERROR;
    if (read_png(o->expected, &e, &err) != RAST_OK || read_png(o->actual, &a, &err) != RAST_OK) {
        fprintf(stderr, "rast-diff: %s\n", err.message);
        goto done;
    }
    if (check_depths(o, &e, &a) != 0) {
        goto done;
    }
    if (rast_diff_compare16(&e, &a, &o->policy, &res, &err) != RAST_OK) {
        fprintf(stderr, "rast-diff: %s\n", err.message);
        goto done;
    }
    if (!o->quiet && o->json) {
        rast_diff_write_json(stdout, &res, &o->policy, shown(o->expected), shown(o->actual));
    } else if (!o->quiet) {
        printf("%s vs %s: ", shown(o->expected), shown(o->actual));
        rast_diff_write_summary(stdout, &res, &o->policy);
    }
    code = exit_code_of(&res);
    if (o->diff_path != NULL && write_picture(o->diff_path, &e, &a, &res) != 0) {
        code = EXIT_ERROR;
    }
done:
    rast_diff_result_free(&res);
    rast_image16_free(&e);
    rast_image16_free(&a);
    return code;
}

/* --diff may not overwrite either picture it compares. */
static bool diff_path_distinct(const diff_options *o)
{
    rast_scene_input inputs[2];
    size_t n = 0;
    n += rast_input_of_path(o->expected, &inputs[n]);
    n += rast_input_of_path(o->actual, &inputs[n]);
    rast_output out = {"--diff", o->diff_path, false};
    char why[1024];
    if (!rast_outputs_distinct(&out, 1, inputs, n, why, sizeof why)) {
        fprintf(stderr, "rast-diff: error: %s; nothing was written\n", why);
        return false;
    }
    return true;
}

int main(int argc, char **argv)
{
    rast_png_remove_temps_on_signals();
    diff_options o;
    char msg[512];
    if (diff_options_parse(argc, argv, &o, msg, sizeof msg) != 0) {
        fprintf(stderr, "rast-diff: error: %s\n%s", msg, diff_usage);
        return EXIT_ERROR;
    }
    if (o.help) {
        fputs(diff_usage, stdout);
        return EXIT_PASS;
    }
    if (o.version) {
        printf("rast-diff %s\n", RAST_VERSION_STRING);
        return EXIT_PASS;
    }
    rast_error err;
    if (rast_diff_policy_check(&o.policy, &err) != RAST_OK) {
        fprintf(stderr, "rast-diff: %s\n", err.message);
        return EXIT_ERROR;
    }
    if (!diff_path_distinct(&o)) {
        return EXIT_ERROR;
    }
    int same = same_bytes(o.expected, o.actual, msg, sizeof msg);
    if (same < 0) {
        fprintf(stderr, "rast-diff: %s\n", msg);
        return EXIT_ERROR;
    }
    int code = same ? report_identical_files(&o) : compare_files(&o);
    if (fflush(stdout) != 0) {
        fprintf(stderr, "rast-diff: error: cannot write the report: %s\n", strerror(errno));
        return EXIT_ERROR;
    }
    return code;
}
