/* vec.c: 4x4 affine matrices and the Transform pair (forward, inverse).
 *
 * Points transform as column vectors, p' = M p, translation in column 3
 * (vec.h). Every Transform carries its inverse so that nothing inverts a
 * matrix while tracing; composing two transforms composes both halves.
 * Rotations follow POV-Ray: about x, then y, then z, in degrees, in a
 * left-handed frame (pov-semantics §8.1).
 */
#include <math.h>
#include <string.h>
#include "base/vec.h"

void mat_identity(Mat4 *m)
{
	memset(m, 0, sizeof *m);
	for (int i = 0; i < 4; i++)
		m->m[i][i] = 1.0;
}

void mat_mul(Mat4 *out, const Mat4 *a, const Mat4 *b)
{
	Mat4 r;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			double s = 0;
			for (int k = 0; k < 4; k++)
				s += a->m[i][k] * b->m[k][j];
			r.m[i][j] = s;
		}
	*out = r;
}

/* Gauss-Jordan with partial pivoting on the full 4x4; the affine case is
 * general enough that a special path would buy nothing. */
int mat_invert(Mat4 *out, const Mat4 *m)
{
	double a[4][8];
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			a[i][j] = m->m[i][j];
			a[i][j + 4] = i == j;
		}
	for (int c = 0; c < 4; c++) {
		int p = c;
		for (int r = c + 1; r < 4; r++)
			if (fabs(a[r][c]) > fabs(a[p][c]))
				p = r;
		/* only a true zero is singular: scale <1e-8, 1e8, 1> must invert */
		if (!(fabs(a[p][c]) > 1e-300))
			return 0;
		if (p != c)
			for (int j = 0; j < 8; j++) {
				double t = a[c][j];
				a[c][j] = a[p][j];
				a[p][j] = t;
			}
		double inv = 1.0 / a[c][c];
		for (int j = 0; j < 8; j++)
			a[c][j] *= inv;
		for (int r = 0; r < 4; r++)
			if (r != c && a[r][c] != 0) {
				double f = a[r][c];
				for (int j = 0; j < 8; j++)
					a[r][j] -= f * a[c][j];
			}
	}
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			out->m[i][j] = a[i][j + 4];
	return 1;
}

Vec3 mat_dir(const Mat4 *m, Vec3 d)
{
	return v3(m->m[0][0] * d.x + m->m[0][1] * d.y + m->m[0][2] * d.z,
	          m->m[1][0] * d.x + m->m[1][1] * d.y + m->m[1][2] * d.z,
	          m->m[2][0] * d.x + m->m[2][1] * d.y + m->m[2][2] * d.z);
}

/* Normals go through the inverse transpose; `inv` is the inverse of the
 * forward matrix, so this reads its columns. Not normalised here. */
Vec3 mat_normal(const Mat4 *inv, Vec3 n)
{
	return v3(inv->m[0][0] * n.x + inv->m[1][0] * n.y + inv->m[2][0] * n.z,
	          inv->m[0][1] * n.x + inv->m[1][1] * n.y + inv->m[2][1] * n.z,
	          inv->m[0][2] * n.x + inv->m[1][2] * n.y + inv->m[2][2] * n.z);
}

double mat_similarity_scale(const Mat4 *m)
{
	Vec3 c[3];
	for (int j = 0; j < 3; j++)
		c[j] = v3(m->m[0][j], m->m[1][j], m->m[2][j]);
	double s2 = v3dot(c[0], c[0]);
	if (!(s2 > 0) || !isfinite(s2))
		return 0;
	double tol = 1e-12 * s2;
	for (int i = 0; i < 3; i++)
		for (int j = i; j < 3; j++)
			if (fabs(v3dot(c[i], c[j]) - (i == j ? s2 : 0)) > tol)
				return 0;
	return sqrt(s2);
}

void xf_identity(Transform *t)
{
	mat_identity(&t->fwd);
	mat_identity(&t->inv);
}

void xf_translate(Transform *t, Vec3 v)
{
	xf_identity(t);
	t->fwd.m[0][3] = v.x;
	t->fwd.m[1][3] = v.y;
	t->fwd.m[2][3] = v.z;
	t->inv.m[0][3] = -v.x;
	t->inv.m[1][3] = -v.y;
	t->inv.m[2][3] = -v.z;
}

void xf_scale(Transform *t, Vec3 v)
{
	xf_identity(t);
	t->fwd.m[0][0] = v.x;
	t->fwd.m[1][1] = v.y;
	t->fwd.m[2][2] = v.z;
	t->inv.m[0][0] = 1.0 / v.x;
	t->inv.m[1][1] = 1.0 / v.y;
	t->inv.m[2][2] = 1.0 / v.z;
}

/* Exact values at multiples of 90 degrees keep axis-aligned scenes free of
 * 6e-17 residues, which otherwise decide ties on coincident surfaces. */
static void sincos_deg(double deg, double *s, double *c)
{
	double q = deg / 90.0;
	if (isfinite(q) && q == floor(q)) {
		double r4 = fmod(q, 4.0);          /* exact, and defined for any q */
		int k = (int)(r4 < 0 ? r4 + 4 : r4);
		static const double S[4] = {0, 1, 0, -1}, C[4] = {1, 0, -1, 0};
		*s = S[k];
		*c = C[k];
		return;
	}
	double r = deg * (3.14159265358979323846 / 180.0);
	*s = sin(r);
	*c = cos(r);
}

void xf_rotate(Transform *t, Vec3 degrees)
{
	double sx, cx, sy, cy, sz, cz;
	sincos_deg(degrees.x, &sx, &cx);
	sincos_deg(degrees.y, &sy, &cy);
	sincos_deg(degrees.z, &sz, &cz);
	Mat4 rx, ry, rz, tmp;
	mat_identity(&rx);
	rx.m[1][1] = cx; rx.m[1][2] = -sx;
	rx.m[2][1] = sx; rx.m[2][2] = cx;
	mat_identity(&ry);
	ry.m[0][0] = cy; ry.m[0][2] = sy;
	ry.m[2][0] = -sy; ry.m[2][2] = cy;
	mat_identity(&rz);
	rz.m[0][0] = cz; rz.m[0][1] = -sz;
	rz.m[1][0] = sz; rz.m[1][1] = cz;
	/* x first, then y, then z: M = Rz Ry Rx */
	mat_mul(&tmp, &ry, &rx);
	mat_mul(&t->fwd, &rz, &tmp);
	/* a rotation's inverse is its transpose */
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			t->inv.m[i][j] = (i < 3 && j < 3) ? t->fwd.m[j][i] : (i == j);
}

int xf_matrix(Transform *t, const double m12[12])
{
	double m[12];
	memcpy(m, m12, sizeof m);
	/* POV-Ray repairs an all-zero column by setting its diagonal to 1
	 * (the parser prints the warning) */
	for (int j = 0; j < 3; j++)
		if (m[j] == 0 && m[3 + j] == 0 && m[6 + j] == 0)
			m[3 * j + j] = 1;
	xf_identity(t);
	/* row-vector form: x' = m00 x + m10 y + m20 z + m30, ... */
	for (int r = 0; r < 3; r++) {
		for (int c = 0; c < 3; c++)
			t->fwd.m[r][c] = m[3 * c + r];
		t->fwd.m[r][3] = m[9 + r];
	}
	return mat_invert(&t->inv, &t->fwd);
}

void xf_compose(Transform *out, const Transform *a, const Transform *b)
{
	Transform r;
	mat_mul(&r.fwd, &b->fwd, &a->fwd);
	mat_mul(&r.inv, &a->inv, &b->inv);
	*out = r;
}

void xf_inverse(Transform *out, const Transform *t)
{
	Transform r = {t->inv, t->fwd};
	*out = r;
}

int xf_is_identity(const Transform *t)
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			if (t->fwd.m[i][j] != (i == j))
				return 0;
	return 1;
}
