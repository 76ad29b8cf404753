/* vec.h: three-component double vectors and 4x4 affine matrices.
 *
 * Geometry is double throughout (as in POV-Ray); these are small inline
 * helpers so that every stage shares one vocabulary for points and
 * directions. Matrices are stored so that a point transforms as a column
 * vector: p' = M p, with M.m[row][col] and the translation in column 3.
 */
#ifndef SNELL_VEC_H
#define SNELL_VEC_H

#include <math.h>

typedef struct { double x, y, z; } Vec3;

static inline Vec3 v3(double x, double y, double z) { Vec3 r = {x, y, z}; return r; }
static inline Vec3 v3add(Vec3 a, Vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline Vec3 v3sub(Vec3 a, Vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline Vec3 v3mul(Vec3 a, Vec3 b) { return v3(a.x * b.x, a.y * b.y, a.z * b.z); }
static inline Vec3 v3scale(Vec3 a, double s) { return v3(a.x * s, a.y * s, a.z * s); }
static inline Vec3 v3neg(Vec3 a) { return v3(-a.x, -a.y, -a.z); }
static inline double v3dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline Vec3 v3cross(Vec3 a, Vec3 b)
{
	return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline double v3len(Vec3 a) { return sqrt(v3dot(a, a)); }
static inline Vec3 v3norm(Vec3 a)
{
	double l = v3len(a);
	return l > 0 ? v3scale(a, 1.0 / l) : a;
}
/* a + b*s, the ray-point idiom */
static inline Vec3 v3madd(Vec3 a, Vec3 b, double s) { return v3(a.x + b.x * s, a.y + b.y * s, a.z + b.z * s); }
/* A vector just stored component by component, read again one component
 * at a time: GCC copies a Vec3 with a 16-byte load, which cannot be
 * forwarded from two 8-byte stores still in the store buffer and waits for
 * them to drain (docs/performance.md, run 11e); the volatile reads stay
 * single loads, which are forwarded. */
static inline Vec3 v3reread(const Vec3 *p)
{
	const volatile Vec3 *v = p;
	return v3(v->x, v->y, v->z);
}

typedef struct { double m[4][4]; } Mat4;

/* A transform keeps both directions so nothing inverts a matrix per ray. */
typedef struct { Mat4 fwd, inv; } Transform;

void mat_identity(Mat4 *m);
void mat_mul(Mat4 *out, const Mat4 *a, const Mat4 *b);      /* out = a * b */
int mat_invert(Mat4 *out, const Mat4 *m);                    /* 0 if singular */
/* Inline: the per-hit paths (a pattern's warps, an object's transform)
 * take it for every point. */
static inline Vec3 mat_point(const Mat4 *m, Vec3 p)
{
	return v3(m->m[0][0] * p.x + m->m[0][1] * p.y + m->m[0][2] * p.z + m->m[0][3],
	          m->m[1][0] * p.x + m->m[1][1] * p.y + m->m[1][2] * p.z + m->m[1][3],
	          m->m[2][0] * p.x + m->m[2][1] * p.y + m->m[2][2] * p.z + m->m[2][3]);
}
Vec3 mat_dir(const Mat4 *m, Vec3 d);
Vec3 mat_normal(const Mat4 *inv, Vec3 n);                    /* inverse transpose */
/* The scale of m if its linear part is a rotation times a uniform scale
 * (to 1e-12 relative rounding), else 0. */
double mat_similarity_scale(const Mat4 *m);

void xf_identity(Transform *t);
void xf_translate(Transform *t, Vec3 v);
void xf_scale(Transform *t, Vec3 v);                         /* caller rejects 0 */
void xf_rotate(Transform *t, Vec3 degrees);                  /* x, then y, then z */
/* POV-Ray's 12-number row-vector matrix; returns 0 if singular */
int xf_matrix(Transform *t, const double m12[12]);
/* t = then after t: compose so that b is applied after a */
void xf_compose(Transform *out, const Transform *a, const Transform *b);
void xf_inverse(Transform *out, const Transform *t);
int xf_is_identity(const Transform *t);

#endif
