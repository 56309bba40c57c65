/*
 * notation/notation.h - numbers, points and matrices written as the notes
 * write them, and each scene transform written as its factors (notes §2.2 -
 * §2.7, §6.1): what `rast render --trace` and `rast calc` print, from one
 * place so that the two read alike. Not part of the public API.
 *
 * Convention: row vectors, P' = P . M (notes §2.5); a matrix is printed row
 * by row; a number with `digits` decimals, trailing zeros dropped ("0.5",
 * "-0.7071", "2"), never "-0".
 */
#ifndef RAST_NOTATION_H
#define RAST_NOTATION_H

#include "rast/mat.h"
#include "rast/quaternion.h"
#include "rast/scene.h"
#include "rast/status.h"

#include <stddef.h>
#include <stdio.h>

/* The most decimals a number is printed with. */
#define NOTATION_MAX_DIGITS 12

/* v with `digits` decimals (0 .. NOTATION_MAX_DIGITS), trailing zeros
 * dropped; "nan", "inf", "-inf" for the others. Returns buf. */
const char *notation_number(double v, int digits, char *buf, size_t size);

/* "(1, 0.5, -2)": n numbers in brackets. */
void notation_tuple(FILE *out, const double *v, size_t n, int digits);
/* "2 - 3i": a complex number a + bi. */
void notation_complex(FILE *out, double re, double im, int digits);
/* "q = 0.7071 + 0.7071i + 0j + 0k" without the "q = ". */
void notation_quat(FILE *out, rast_quat q, int digits);

/* v scaled so that its smallest non-zero component is ±1, as the notes
 * give axes in whole numbers (2i - j + 2k, chapter 2 tutorial 11); v when it
 * is zero. */
rast_vec3 notation_small_numbers(rast_vec3 v);

/* "NAME =" and then the rows, one a line: "  (    1     0 )". */
void notation_matrix4(FILE *out, const char *name, const rast_mat4 *m, int digits);
void notation_matrix3(FILE *out, const char *name, const rast_mat3 *m, int digits);

/* The statement that writes xf, as the scene language spells it
 * ("rotate 45 about 0 1 1 through 0 1 0"), into buf. */
void notation_statement(const rast_xform *xf, int digits, char *buf, size_t size);

/* xf written out: its statement, the notes' form it takes (for a rotation
 * about an axis through a point, T_-p . R_{theta,v} . T_p), each factor
 * with its matrix, and then the statement's own matrix, headed `name`
 * ("M1"), which is what the pipeline multiplies into M_model. *m (may be
 * NULL) receives that matrix. A transform with no finite matrix is a
 * located error, as rast_xform_matrix gives it, and nothing is printed. */
rast_status notation_xform(FILE *out, const rast_xform *xf, const char *name, int digits,
                           rast_mat4 *m, rast_error *err);

#endif
