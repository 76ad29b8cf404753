/* bicubic.c: bicubic_patch { type 0|1 flatness F u_steps U v_steps V
 * [uv_vectors ...] 16 control points }, a Bezier patch drawn as POV-Ray
 * draws it: not the exact surface, but flat triangles over subpatches.
 *
 * The patch is split in de Casteljau halves, in u while the depth is below
 * u_steps and in v while it is below v_steps, and a subpatch stops
 * splitting early once its control points lie within `flatness` of the
 * plane through three of its corners. Each final subpatch is two
 * triangles over its corners, shaded with the patch's true normals at the
 * corners, interpolated across the triangle. Every node of the split
 * carries the sphere around its control points, and a ray is tested only
 * against the subpatches whose spheres it passes through. POV-Ray's type 0
 * redoes this split for every ray and type 1 keeps it as a tree; both give
 * the same subpatches, so here both keep the tree.
 *
 * Because flatness is a distance, POV-Ray splits the patch after moving it:
 * a transform goes into the control points (absorb) and the tree is built
 * again, so a scaled patch is split as POV-Ray splits it. A patch has no
 * inside.
 */
#include <string.h>
#include "geometry/shapes.h"
#include "base/stats.h"
#include "base/diag.h"

/* POV-Ray's constants (bezier.cpp): the relative test for a degenerate
 * cross product, and the margin of the sphere test. */
#define BEZ_EPS 1e-10

typedef struct {
	bool ok;             /* false: degenerate, never hit */
	Vec3 v0;
	Vec3 ib[3];          /* dual basis of (edge1, edge2, unit normal) */
	double uu[3], vv[3]; /* the patch parameters at the three corners */
	Vec3 n[3];           /* the patch's normals there */
} Tri;

typedef struct {
	Vec3 centre;
	double r2;           /* squared radius of the sphere around the control points */
	int nkids;           /* 0: a leaf, whose triangles are tris[2*leaf], tris[2*leaf+1] */
	int kid[4];
	int leaf;
} BNode;

typedef struct {
	Vec3 cp[4][4];       /* cp[i][j]: i runs along u, j along v */
	int type, usteps, vsteps;
	double flatness;
	double st[4][2];     /* uv_vectors: the uv of the corners (0,0) (1,0) (1,1) (0,1) */
	BNode *nodes;
	int nnodes;
	Tri *tris;
	int nleaves;
	double size;
	Vec3 lo, hi;
} Patch;

/* Position derivative and normal of the patch at (u, v) (POV-Ray's
 * bezier_value): the cross product of the two tangents, or <1,0,0> where
 * it vanishes. */
static Vec3 patch_normal_at(const Patch *pt, double u, double v)
{
	static const double C[4] = {1, 3, 3, 1};
	double up[4], um[4], vp[4], vm[4], dup[4], dum[4], dvp[4], dvm[4];
	up[0] = um[0] = vp[0] = vm[0] = 1;
	dup[0] = dum[0] = dvp[0] = dvm[0] = 0;
	for (int i = 1; i < 4; i++) {
		up[i] = up[i - 1] * u;
		um[i] = um[i - 1] * (1 - u);
		vp[i] = vp[i - 1] * v;
		vm[i] = vm[i - 1] * (1 - v);
		dup[i] = i * up[i - 1];
		dum[i] = -i * um[i - 1];
		dvp[i] = i * vp[i - 1];
		dvm[i] = -i * vm[i - 1];
	}
	Vec3 tu = {0, 0, 0}, tv = {0, 0, 0};
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			double c = C[i] * C[j];
			double bu = up[i] * um[3 - i], bv = vp[j] * vm[3 - j];
			tu = v3add(tu, v3scale(pt->cp[i][j], c * bv * (dup[i] * um[3 - i] + up[i] * dum[3 - i])));
			tv = v3add(tv, v3scale(pt->cp[i][j], c * bu * (dvp[j] * vm[3 - j] + vp[j] * dvm[3 - j])));
		}
	Vec3 n = v3cross(tu, tv);
	double l2 = v3dot(n, n);
	if (l2 > BEZ_EPS * v3dot(tu, tu) * v3dot(tv, tv))
		return v3scale(n, 1 / sqrt(l2));
	return v3(1, 0, 0);
}

static void sphere_of(const Vec3 (*cp)[4], Vec3 *centre, double *r2)
{
	Vec3 c = {0, 0, 0};
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) c = v3add(c, cp[i][j]);
	c = v3scale(c, 1.0 / 16);
	double r = 0;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			Vec3 d = v3sub(cp[i][j], c);
			r = fmax(r, v3dot(d, d));
		}
	*centre = c;
	*r2 = r;
}

/* de Casteljau halves of one cubic: a[0..3] -> lo[0..3], hi[0..3]. */
static void halve(const Vec3 a[4], Vec3 lo[4], Vec3 hi[4])
{
	Vec3 m01 = v3scale(v3add(a[0], a[1]), 0.5), m12 = v3scale(v3add(a[1], a[2]), 0.5);
	Vec3 m23 = v3scale(v3add(a[2], a[3]), 0.5);
	Vec3 l2 = v3scale(v3add(m01, m12), 0.5), h1 = v3scale(v3add(m12, m23), 0.5);
	Vec3 mid = v3scale(v3add(l2, h1), 0.5);
	lo[0] = a[0]; lo[1] = m01; lo[2] = l2; lo[3] = mid;
	hi[0] = mid; hi[1] = h1; hi[2] = m23; hi[3] = a[3];
}

/* Split along u (the first index) or along v (the second). */
static void split(const Vec3 (*p)[4], bool along_u, Vec3 (*a)[4], Vec3 (*b)[4])
{
	for (int k = 0; k < 4; k++) {
		Vec3 in[4], lo[4], hi[4];
		for (int m = 0; m < 4; m++) in[m] = along_u ? p[m][k] : p[k][m];
		halve(in, lo, hi);
		for (int m = 0; m < 4; m++) {
			if (along_u) { a[m][k] = lo[m]; b[m][k] = hi[m]; }
			else { a[k][m] = lo[m]; b[k][m] = hi[m]; }
		}
	}
}

/* How far the control points stray from the plane of three corners
 * (POV-Ray's determine_subpatch_flatness), -1 when no three distinct
 * corners are found. EPS here is POV-Ray's absolute 1e-10 on lengths. */
static double flatness_of(const Vec3 (*p)[4])
{
	const double eps = 1e-10;
	Vec3 a = p[0][0], b = p[0][3], c = p[3][0];
	if (v3len(v3sub(a, b)) < eps) {
		b = p[3][3];
		if (v3len(v3sub(a, b)) < eps) return -1;
	}
	if (v3len(v3sub(b, c)) < eps) return -1;
	Vec3 e1 = v3sub(a, b), e2 = v3sub(c, b);
	Vec3 n = v3cross(e1, e2);
	double l2 = v3dot(n, n);
	if (l2 <= BEZ_EPS * v3dot(e1, e1) * v3dot(e2, e2)) return -1;
	n = v3scale(n, 1 / sqrt(l2));
	double d = -v3dot(n, a), dist = 0;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) dist = fmax(dist, fabs(v3dot(p[i][j], n) + d));
	return dist;
}

/* Sets up one triangle of a leaf as POV-Ray's intersect_subpatch sees it. */
static void tri_setup(const Patch *pt, Tri *t, const Vec3 v[3], const double uu[3], const double vv[3])
{
	Vec3 b0 = v3sub(v[1], v[0]), b1 = v3sub(v[2], v[0]);
	Vec3 n = v3cross(b0, b1);
	double d = v3dot(n, n);
	t->ok = false;
	if (d <= BEZ_EPS * v3dot(b0, b0) * v3dot(b1, b1)) return;
	n = v3scale(n, 1 / sqrt(d));
	/* the dual basis: ib[i] . b[j] = (i == j). POV-Ray's MInvers3 also
	 * refuses a determinant (twice the area) below an absolute 1e-10,
	 * which drops every facet of a patch a few 1e-5 across; the relative
	 * test above is kept alone, so a patch looks the same at any scale */
	double det = v3dot(b0, v3cross(b1, n));
	if (!(fabs(det) > 0)) return;
	t->ib[0] = v3scale(v3cross(b1, n), 1 / det);
	t->ib[1] = v3scale(v3cross(n, b0), 1 / det);
	t->ib[2] = v3scale(v3cross(b0, b1), 1 / det);
	t->v0 = v[0];
	for (int k = 0; k < 3; k++) {
		t->uu[k] = uu[k];
		t->vv[k] = vv[k];
		t->n[k] = patch_normal_at(pt, uu[k], vv[k]);
	}
	t->ok = true;
}

typedef struct { Patch *pt; } Build;

static int build(Build *b, const Vec3 (*p)[4], double u0, double u1, double v0, double v1, int depth)
{
	Patch *pt = b->pt;
	int me = pt->nnodes++;
	BNode *nd = &pt->nodes[me];
	sphere_of(p, &nd->centre, &nd->r2);
	double fl = flatness_of(p);
	bool flat = fl >= 0 && fl < pt->flatness;
	bool su = depth < pt->usteps, sv = depth < pt->vsteps;
	if (flat || (!su && !sv)) {
		nd->nkids = 0;
		nd->leaf = pt->nleaves++;
		Tri *t = &pt->tris[2 * nd->leaf];
		Vec3 v[3] = {p[0][0], p[0][3], p[3][3]};
		double uu[3] = {u0, u0, u1}, vv[3] = {v0, v1, v1};
		tri_setup(pt, &t[0], v, uu, vv);
		Vec3 w[3] = {p[0][0], p[3][3], p[3][0]};
		double uw[3] = {u0, u1, u1}, vw[3] = {v0, v1, v0};
		tri_setup(pt, &t[1], w, uw, vw);
		return me;
	}
	Vec3 a[4][4], c[4][4], q[4][4], r[4][4];
	double um = (u0 + u1) / 2, vm = (v0 + v1) / 2;
	int kids[4], nk = 0;
	if (su && sv) {
		split(p, true, a, c);
		split((const Vec3 (*)[4])a, false, a, q);
		split((const Vec3 (*)[4])c, false, c, r);
		kids[nk++] = build(b, (const Vec3 (*)[4])a, u0, um, v0, vm, depth + 1);
		kids[nk++] = build(b, (const Vec3 (*)[4])q, u0, um, vm, v1, depth + 1);
		kids[nk++] = build(b, (const Vec3 (*)[4])c, um, u1, v0, vm, depth + 1);
		kids[nk++] = build(b, (const Vec3 (*)[4])r, um, u1, vm, v1, depth + 1);
	} else if (su) {
		split(p, true, a, c);
		kids[nk++] = build(b, (const Vec3 (*)[4])a, u0, um, v0, v1, depth + 1);
		kids[nk++] = build(b, (const Vec3 (*)[4])c, um, u1, v0, v1, depth + 1);
	} else {
		split(p, false, a, c);
		kids[nk++] = build(b, (const Vec3 (*)[4])a, u0, u1, v0, vm, depth + 1);
		kids[nk++] = build(b, (const Vec3 (*)[4])c, u0, u1, vm, v1, depth + 1);
	}
	nd = &pt->nodes[me];
	nd->nkids = nk;
	for (int k = 0; k < nk; k++) nd->kid[k] = kids[k];
	return me;
}

/* The tree over the current control points, in the scene arena, sized for
 * the worst case (every split down to the steps). */
static void patch_build(Scene *s, Patch *pt)
{
	int depth = pt->usteps > pt->vsteps ? pt->usteps : pt->vsteps;
	int both = pt->usteps < pt->vsteps ? pt->usteps : pt->vsteps;
	/* leaves: 4 per level while both split, 2 per level after */
	long leaves = 1L << (2 * both + (depth - both));
	long nodes = 2 * leaves + 1;
	pt->nodes = arena_alloc(&s->arena, sizeof *pt->nodes * (size_t)nodes);
	pt->tris = arena_alloc(&s->arena, sizeof *pt->tris * (size_t)(2 * leaves));
	pt->nnodes = pt->nleaves = 0;
	Build b = {pt};
	build(&b, (const Vec3 (*)[4])pt->cp, 0, 1, 0, 1, 0);
	Vec3 lo = pt->cp[0][0], hi = lo;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			Vec3 c = pt->cp[i][j];
			lo = v3(fmin(lo.x, c.x), fmin(lo.y, c.y), fmin(lo.z, c.z));
			hi = v3(fmax(hi.x, c.x), fmax(hi.y, c.y), fmax(hi.z, c.z));
		}
	pt->lo = lo;
	pt->hi = hi;
	pt->size = fmax(shape_maxabs(lo), shape_maxabs(hi));
}

/* POV-Ray's sphere test: true when the ray starts inside the sphere or its
 * line passes within it (behind the origin too). dir is unit length. */
static bool sphere_hit(const BNode *nd, Vec3 o, Vec3 dir)
{
	Vec3 d = v3sub(nd->centre, o);
	double d1 = v3dot(d, d);
	if (d1 < nd->r2) return true;
	double d2 = v3dot(d, dir);
	d2 *= d2;
	return d2 > 0 && d1 - d2 <= nd->r2 + BEZ_EPS;
}

typedef struct {
	const Patch *pt;
	const Object *o;
	Vec3 org, dir;       /* dir unit length */
	double inv_len;      /* POV-Ray's unit-ray distance -> ours */
	double lim, tmax;
	Isect *out;
	int max, n;
} Walk;

static void add_hit(Walk *w, double t, Vec3 p, int part)
{
	Isect *h = isect_slot(w->out, &w->n, w->max, t);
	if (!h) return;
	h->t = t;
	h->obj = w->o;
	h->p_local = p;
	h->part = part;
}

static void walk(Walk *w, int node)
{
	const BNode *nd = &w->pt->nodes[node];
	if (!sphere_hit(nd, w->org, w->dir)) return;
	if (nd->nkids) {
		for (int k = 0; k < nd->nkids; k++) walk(w, nd->kid[k]);
		return;
	}
	for (int k = 0; k < 2; k++) {
		const Tri *t = &w->pt->tris[2 * nd->leaf + k];
		if (!t->ok) continue;
		double dd = v3dot(w->dir, t->ib[2]);
		if (fabs(dd) < BEZ_EPS) continue;
		double tu = v3dot(v3sub(t->v0, w->org), t->ib[2]) / dd;
		double tt = tu * w->inv_len;
		if (!(tt > w->lim && tt < w->tmax)) continue;
		Vec3 p = v3add(w->org, v3scale(w->dir, tu));
		Vec3 q = v3sub(p, t->v0);
		double a = v3dot(q, t->ib[0]), b = v3dot(q, t->ib[1]);
		if (a < 0 || b < 0 || a + b > 1) continue;
		add_hit(w, tt, p, 2 * nd->leaf + k);
	}
}

static int patch_intersect(const Object *o, const Ray *r, double tmin, double tmax, Isect *out, int max,
                           struct Stats *st)
{
	(void)st;
	const Patch *pt = o->data;
	double len = v3len(r->d);
	if (!(len > 0) || max < 1) return 0;
	Walk w = {pt, o, r->o, v3scale(r->d, 1 / len), 1 / len, fmax(tmin, shape_self_t(r, pt->size)), tmax,
	          out, max, 0};
	walk(&w, 0);
	return w.n;
}

/* The hit's weights on its triangle: r for the first corner, a, b. */
static void tri_weights(const Tri *t, Vec3 p, double w[3])
{
	Vec3 q = v3sub(p, t->v0);
	w[1] = v3dot(q, t->ib[0]);
	w[2] = v3dot(q, t->ib[1]);
	w[0] = 1 - w[1] - w[2];
}

static Vec3 patch_normal(const Object *o, const Isect *h)
{
	const Patch *pt = o->data;
	const Tri *t = &pt->tris[h->part];
	double w[3];
	tri_weights(t, h->p_local, w);
	Vec3 n = v3add(v3add(v3scale(t->n[0], w[0]), v3scale(t->n[1], w[1])), v3scale(t->n[2], w[2]));
	double l2 = v3dot(n, n);
	return l2 > BEZ_EPS ? v3scale(n, 1 / sqrt(l2)) : v3(1, 0, 0);
}

static bool patch_inside(const Object *o, Vec3 p)
{
	(void)o;
	(void)p;
	return false;
}

static bool patch_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const Patch *pt = o->data;
	*lo = pt->lo;
	*hi = pt->hi;
	return true;
}

/* The uv of a hit: the patch parameters blended over the triangle, then
 * mapped through the uv_vectors quadrilateral (v picks along its first
 * edge, u between its edges, as POV-Ray's Compute_Texture_UV). */
static bool patch_hit_uv(const Object *o, const Isect *h, double uv[2])
{
	const Patch *pt = o->data;
	const Tri *t = &pt->tris[h->part];
	double w[3];
	tri_weights(t, h->p_local, w);
	double u = w[0] * t->uu[0] + w[1] * t->uu[1] + w[2] * t->uu[2];
	double v = w[0] * t->vv[0] + w[1] * t->vv[1] + w[2] * t->vv[2];
	const double (*st)[2] = pt->st;
	for (int k = 0; k < 2; k++) {
		double a = st[0][k] + v * (st[1][k] - st[0][k]);
		double b = st[3][k] + v * (st[2][k] - st[3][k]);
		uv[k] = a + u * (b - a);
	}
	return true;
}

/* Every transform goes into the control points and the patch is split
 * again, as POV-Ray does: its flatness is measured where the patch ends up. */
static bool patch_absorb(Scene *s, Object *o, const Transform *t)
{
	Patch *pt = arena_dup(&s->arena, o->data, sizeof *pt);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) pt->cp[i][j] = mat_point(&t->fwd, pt->cp[i][j]);
	patch_build(s, pt);
	o->data = pt;
	return true;
}

static const ShapeOps patch_ops = {
	.kind = SHAPE_BICUBIC,
	.intersect = patch_intersect,
	.normal = patch_normal,
	.inside = patch_inside,
	.bounds = patch_bounds,
	.hit_uv = patch_hit_uv,
	.absorb = patch_absorb,
};

Object *bicubic_patch_new(Scene *s, const BicubicSpec *spec)
{
	Patch *pt = arena_alloc(&s->arena, sizeof *pt);
	memcpy(pt->cp, spec->cp, sizeof pt->cp);
	pt->type = spec->type;
	pt->usteps = spec->usteps < 0 ? 0 : spec->usteps;
	pt->vsteps = spec->vsteps < 0 ? 0 : spec->vsteps;
	pt->flatness = spec->flatness;
	memcpy(pt->st, spec->st, sizeof pt->st);
	patch_build(s, pt);
	Object *o = arena_alloc(&s->arena, sizeof *o);
	o->ops = &patch_ops;
	o->data = pt;
	return o;
}
