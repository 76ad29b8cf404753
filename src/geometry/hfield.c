/* hfield.c: height_field, a grid of heights read as a surface of triangles.
 *
 * The shape lives in POV-Ray's unit box: x and z run 0..1 over the grid's
 * columns and rows, y is the height over 65536 (16-bit heights). Each
 * grid cell is split into two triangles along the diagonal from (x+1, z)
 * to (x, z+1), as POV-Ray 3.7 splits it, and the surface is never stored:
 * a ray walks the cells under it front to back (a 2-D grid walk in the
 * cell coordinates, where every height is an integer) and only the cells
 * whose height range meets the ray's are tested. A square block of cells
 * keeps its own height range too, so that a ray high above the terrain
 * skips blocks at a time. Since the walk is ordered, a caller asking for
 * one crossing stops at the first cell that has one.
 *
 * What POV-Ray decides and we keep: water_level cuts the surface by the
 * shape's box (the part below it is simply not there), the box reaches
 * 0.001 below the lowest and above the highest height, a point is inside
 * when it lies below the surface (water counted as the floor), and a
 * `smooth` field interpolates vertex normals, each the normalised sum of
 * the four faces around the vertex, stored as POV-Ray stores them (16-bit
 * integers) and blended bilinearly over the cell in world space.
 */
#include <stdlib.h>
#include <string.h>
#include "geometry/shapes.h"
#include "base/stats.h"

#define HF_OFFSET 0.001          /* the box beyond the extreme heights */
#define HF_TOL 1e-4              /* POV-Ray's slack in the in-triangle test */
#define BLOCK 8                  /* cells per block side */

typedef struct {
	int w, h;                    /* vertices per row and per column */
	const uint16_t *y;           /* h rows of w heights, row z = 0 first */
	double ylo, yhi;             /* the box in grid units */
	double water;                /* the inside test's floor (= ylo) */
	bool smooth;
	short (*vn)[3];              /* smooth: per-vertex normal, grid space */
	int bw, bh;                  /* blocks */
	float (*brange)[2];          /* per block: min, max height of its vertices */
} HField;

static double hgt(const HField *f, int x, int z)
{
	return f->y[(size_t)z * f->w + x];
}

/* Grid space: vertex (i, j) sits at x = i, z = j, y = its height. */
static Vec3 to_grid(const HField *f, Vec3 p)
{
	return v3(p.x * (f->w - 1), p.y * 65536.0, p.z * (f->h - 1));
}

/* A normal from grid space to the unit box (the inverse transpose of the
 * grid-to-box scale). */
static Vec3 normal_to_local(const HField *f, Vec3 n)
{
	return v3(n.x * (f->w - 1), n.y * 65536.0, n.z * (f->h - 1));
}

typedef struct {
	const HField *f;
	const Object *o;
	Vec3 o_g, d_g;               /* the ray in grid space (same t) */
	double lim, tmax, tbox0, tbox1;
	Isect *out;
	int max, n;
	double tcut;
	double on_plane;             /* distance (local units) that counts as on a face */
} Walk;

/* g: the hit in grid space, on the triangle's plane by construction, so
 * that a ray leaving it starts on that plane to within rounding. */
static void keep(Walk *w, double t, int part, Vec3 g)
{
	if (!(t > w->lim && t < w->tcut && t >= w->tbox0 && t <= w->tbox1))
		return;
	if (!w->out) {
		w->n++;
		return;
	}
	Isect *h = isect_slot(w->out, &w->n, w->max, t);
	if (!h)
		return;
	h->t = t;
	h->obj = w->o;
	h->part = part;
	h->p_local = v3(g.x / (w->f->w - 1), g.y / 65536.0, g.z / (w->f->h - 1));
	h->u = 0;
	if (w->n == w->max) {
		double far = w->out[0].t;
		for (int k = 1; k < w->n; k++) far = fmax(far, w->out[k].t);
		w->tcut = far;
	}
}

/* The two triangles of cell (x, z): the lower one (x, z), (x+1, z),
 * (x, z+1) and the upper one (x+1, z+1), (x, z+1), (x+1, z). */
static void cell(Walk *w, int x, int z)
{
	const HField *f = w->f;
	double y1 = hgt(f, x, z), y2 = hgt(f, x + 1, z);
	double y3 = hgt(f, x, z + 1), y4 = hgt(f, x + 1, z + 1);
	Vec3 o = w->o_g, d = w->d_g;
	for (int k = 0; k < 2; k++) {
		Vec3 p, n;
		if (k == 0) {
			p = v3(x, y1, z);
			n = v3(y1 - y2, 1, y1 - y3);
		} else {
			p = v3(x + 1, y4, z + 1);
			n = v3(y3 - y4, 1, y2 - y4);
		}
		double dn = v3dot(n, d);
		if (dn == 0)
			continue;
		double t = v3dot(n, v3sub(p, o)) / dn;
		/* a ray that starts on this triangle's plane leaves it: the tracer
		 * moves a new ray's origin off the surface along the shading normal,
		 * which on a smooth field can put it a hair behind the face */
		if (fabs(t * dn) <= w->on_plane * v3len(normal_to_local(f, n)))
			continue;

		double s = o.x + t * d.x - x, u = o.z + t * d.z - z;
		bool in = k == 0 ? s >= -HF_TOL && u >= -HF_TOL && s + u <= 1 + HF_TOL
		                 : s <= 1 + HF_TOL && u <= 1 + HF_TOL && s + u >= 1 - HF_TOL;
		if (!in)
			continue;
		double gy = k == 0 ? y1 + (y2 - y1) * s + (y3 - y1) * u
		                   : y4 + (y3 - y4) * (1 - s) + (y2 - y4) * (1 - u);
		keep(w, t, (int)(((size_t)z * (f->w - 1) + x) * 2 + k), v3(x + s, gy, z + u));
	}
}

/* The ray's height over [ta, tb] against a range. */
static bool meets(const Walk *w, double ta, double tb, double lo, double hi)
{
	double ya = w->o_g.y + ta * w->d_g.y, yb = w->o_g.y + tb * w->d_g.y;
	double rlo = fmin(ya, yb), rhi = fmax(ya, yb);
	double slack = 1e-9 * (fabs(rlo) + fabs(rhi) + 1);
	return rlo <= hi + slack && rhi >= lo - slack;
}

/* A 2-D walk over a grid of `nx` by `nz` squares of side `size` (cells or
 * blocks) along the ray from t0 to t1, visiting each square the ray's
 * footprint crosses, in order. */
typedef struct {
	int ix, iz, sx, sz;
	double tnx, tnz, dtx, dtz;
} Dda;

static void dda_start(Dda *g, const Walk *w, double t0, double size, int nx, int nz)
{
	Vec3 p = v3madd(w->o_g, w->d_g, t0);
	double fx = p.x / size, fz = p.z / size;
	g->ix = (int)floor(fx);
	g->iz = (int)floor(fz);
	if (g->ix < 0) g->ix = 0;
	if (g->ix > nx - 1) g->ix = nx - 1;
	if (g->iz < 0) g->iz = 0;
	if (g->iz > nz - 1) g->iz = nz - 1;
	double dx = w->d_g.x / size, dz = w->d_g.z / size;
	g->sx = dx > 0 ? 1 : -1;
	g->sz = dz > 0 ? 1 : -1;
	double ox = w->o_g.x / size, oz = w->o_g.z / size;
	if (dx != 0) {
		g->dtx = fabs(1 / dx);
		g->tnx = ((g->ix + (dx > 0 ? 1 : 0)) - ox) / dx;
	} else {
		g->dtx = INFINITY;
		g->tnx = INFINITY;
	}
	if (dz != 0) {
		g->dtz = fabs(1 / dz);
		g->tnz = ((g->iz + (dz > 0 ? 1 : 0)) - oz) / dz;
	} else {
		g->dtz = INFINITY;
		g->tnz = INFINITY;
	}
}

/* Steps to the next square; returns the exit distance of the current one. */
static double dda_exit(const Dda *g)
{
	return fmin(g->tnx, g->tnz);
}

static void dda_step(Dda *g)
{
	if (g->tnx < g->tnz) {
		g->ix += g->sx;
		g->tnx += g->dtx;
	} else {
		g->iz += g->sz;
		g->tnz += g->dtz;
	}
}

/* The cells of block (bx, bz) the ray crosses between ta and tb. */
static void walk_cells(Walk *w, double ta, double tb, int bx, int bz)
{
	const HField *f = w->f;
	int cx0 = bx * BLOCK, cz0 = bz * BLOCK;
	int cx1 = cx0 + BLOCK - 1, cz1 = cz0 + BLOCK - 1;
	if (cx1 > f->w - 2) cx1 = f->w - 2;
	if (cz1 > f->h - 2) cz1 = f->h - 2;
	Dda g;
	dda_start(&g, w, ta, 1.0, f->w - 1, f->h - 1);
	if (g.ix < cx0) g.ix = cx0;
	if (g.ix > cx1) g.ix = cx1;
	if (g.iz < cz0) g.iz = cz0;
	if (g.iz > cz1) g.iz = cz1;
	/* the stepping distances follow the clamped cell */
	double ox = w->o_g.x, oz = w->o_g.z, dx = w->d_g.x, dz = w->d_g.z;
	if (dx != 0) g.tnx = ((g.ix + (dx > 0 ? 1 : 0)) - ox) / dx;
	if (dz != 0) g.tnz = ((g.iz + (dz > 0 ? 1 : 0)) - oz) / dz;
	double t = ta;
	for (;;) {
		double te = fmin(dda_exit(&g), tb);
		if (t > w->tcut) return;
		int x = g.ix, z = g.iz;
		double lo = hgt(f, x, z), hi = lo;
		double hs[3] = {hgt(f, x + 1, z), hgt(f, x, z + 1), hgt(f, x + 1, z + 1)};
		for (int k = 0; k < 3; k++) {
			lo = fmin(lo, hs[k]);
			hi = fmax(hi, hs[k]);
		}
		if (meets(w, t - 1e-9 * fabs(t), te + 1e-9 * fabs(te), lo, hi))
			cell(w, x, z);
		if (te >= tb) return;
		dda_step(&g);
		if (g.ix < cx0 || g.ix > cx1 || g.iz < cz0 || g.iz > cz1) return;
		t = te;
	}
}

static int walk(Walk *w)
{
	const HField *f = w->f;
	/* the box in grid space */
	double t0 = -INFINITY, t1 = INFINITY;
	double lo[3] = {0, f->ylo, 0}, hi[3] = {f->w - 1, f->yhi, f->h - 1};
	double o[3] = {w->o_g.x, w->o_g.y, w->o_g.z}, d[3] = {w->d_g.x, w->d_g.y, w->d_g.z};
	for (int i = 0; i < 3; i++) {
		if (d[i] == 0) {
			if (o[i] < lo[i] || o[i] > hi[i]) return 0;
			continue;
		}
		double a = (lo[i] - o[i]) / d[i], b = (hi[i] - o[i]) / d[i];
		if (a > b) { double tt = a; a = b; b = tt; }
		t0 = fmax(t0, a);
		t1 = fmin(t1, b);
	}
	if (!(t0 <= t1) || t1 <= w->lim || t0 >= w->tmax)
		return 0;
	w->tbox0 = t0;
	w->tbox1 = t1;
	double ta = fmax(t0, w->lim);
	double tb = fmin(t1, w->tmax);
	if (w->d_g.x == 0 && w->d_g.z == 0) {
		Vec3 p = v3madd(w->o_g, w->d_g, ta);
		int x = (int)floor(p.x), z = (int)floor(p.z);
		if (x > f->w - 2) x = f->w - 2;
		if (z > f->h - 2) z = f->h - 2;
		if (x < 0) x = 0;
		if (z < 0) z = 0;
		cell(w, x, z);
		return w->n;
	}
	Dda g;
	dda_start(&g, w, ta, BLOCK, f->bw, f->bh);
	double t = ta;
	for (;;) {
		double te = fmin(dda_exit(&g), tb);
		if (t > w->tcut) break;
		const float *r = f->brange[(size_t)g.iz * f->bw + g.ix];
		if (meets(w, t - 1e-9 * fabs(t), te + 1e-9 * fabs(te), r[0], r[1]))
			walk_cells(w, t, te, g.ix, g.iz);
		if (te >= tb) break;
		dda_step(&g);
		if (g.ix < 0 || g.ix >= f->bw || g.iz < 0 || g.iz >= f->bh) break;
		t = te;
	}
	return w->n;
}

static int hf_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                        Isect *out, int max, struct Stats *st)
{
	(void)st;
	const HField *f = o->data;
	if (max < 1) return 0;
	Walk w = {f, o, to_grid(f, r->o), to_grid(f, r->d), 0, tmax, 0, 0, out, max, 0, tmax, 0};
	w.lim = fmax(tmin, shape_self_t(r, 1.0));
	w.on_plane = 1e-10 * (1 + shape_maxabs(r->o));
	return walk(&w);
}

static Vec3 vertex_normal(const HField *f, int x, int z)
{
	const short *s = f->vn[(size_t)z * f->w + x];
	return v3(s[0], s[1], s[2]);
}

static Vec3 hf_normal(const Object *o, const Isect *h)
{
	const HField *f = o->data;
	int cells = f->w - 1;
	int part = h->part, k = part & 1, c = part >> 1;
	int x = c % cells, z = c / cells;
	if (!f->smooth) {
		Vec3 n;
		if (k == 0) {
			double y1 = hgt(f, x, z), y2 = hgt(f, x + 1, z), y3 = hgt(f, x, z + 1);
			n = v3(y1 - y2, 1, y1 - y3);
		} else {
			double y4 = hgt(f, x + 1, z + 1), y3 = hgt(f, x, z + 1), y2 = hgt(f, x + 1, z);
			n = v3(y3 - y4, 1, y2 - y4);
		}
		return v3norm(normal_to_local(f, n));
	}
	/* POV-Ray picks the cell from the hit point, not the triangle */
	Vec3 g = to_grid(f, h->p_local);
	int px = (int)g.x, pz = (int)g.z;
	if (px > f->w - 2) px = f->w - 2;
	if (pz > f->h - 2) pz = f->h - 2;
	if (px < 0) px = 0;
	if (pz < 0) pz = 0;
	double fx = g.x - px, fz = g.z - pz;
	Vec3 n[4] = {vertex_normal(f, px, pz), vertex_normal(f, px + 1, pz),
	             vertex_normal(f, px, pz + 1), vertex_normal(f, px + 1, pz + 1)};
	/* normalised in world space, as POV-Ray blends them */
	for (int i = 0; i < 4; i++) {
		n[i] = normal_to_local(f, n[i]);
		if (o->xf)
			n[i] = mat_normal(&o->xf->inv, n[i]);
		n[i] = v3norm(n[i]);
	}
	double u = 1 - fx, v = 1 - fz;
	Vec3 m = v3add(v3scale(v3add(v3scale(n[0], u), v3scale(n[1], fx)), v),
	               v3scale(v3add(v3scale(n[2], u), v3scale(n[3], fx)), fz));
	/* back to local space: object_normal applies the inverse transpose */
	if (o->xf) {
		const Mat4 *a = &o->xf->fwd;
		m = v3(a->m[0][0] * m.x + a->m[1][0] * m.y + a->m[2][0] * m.z,
		       a->m[0][1] * m.x + a->m[1][1] * m.y + a->m[2][1] * m.z,
		       a->m[0][2] * m.x + a->m[1][2] * m.y + a->m[2][2] * m.z);
	}
	double l = v3len(m);
	return l > 0 ? v3scale(m, 1 / l) : v3(0, 1, 0);
}

static bool hf_inside(const Object *o, Vec3 p)
{
	const HField *f = o->data;
	Vec3 g = to_grid(f, p);
	if (g.x < 0 || g.x >= f->w - 1 || g.z < 0 || g.z >= f->h - 1)
		return false;
	if (g.y >= f->yhi)
		return false;
	if (g.y < f->water)
		return true;
	int px = (int)g.x, pz = (int)g.z;
	double x = g.x - px, z = g.z - pz;
	Vec3 org, n;
	if (x + z < 1) {
		double y1 = fmax(hgt(f, px, pz), f->water), y2 = fmax(hgt(f, px + 1, pz), f->water);
		double y3 = fmax(hgt(f, px, pz + 1), f->water);
		org = v3(px, y1, pz);
		n = v3(y1 - y2, 1, y1 - y3);
	} else {
		px = (int)ceil(g.x);
		pz = (int)ceil(g.z);
		double y1 = fmax(hgt(f, px, pz), f->water), y2 = fmax(hgt(f, px - 1, pz), f->water);
		double y3 = fmax(hgt(f, px, pz - 1), f->water);
		org = v3(px, y1, pz);
		n = v3(y2 - y1, 1, y3 - y1);
	}
	return v3dot(g, n) < v3dot(org, n);
}

static bool hf_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const HField *f = o->data;
	*lo = v3(0, f->ylo / 65536.0, 0);
	*hi = v3(1, f->yhi / 65536.0, 1);
	return true;
}

static const ShapeOps hf_ops = {
	.kind = SHAPE_HFIELD,
	.intersect = hf_intersect,
	.normal = hf_normal,
	.inside = hf_inside,
	.bounds = hf_bounds,
	.solid_past_bounds = true,
};

/* A field of fewer than 2 x 2 points has no cells: POV-Ray draws nothing. */
static int empty_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                           Isect *out, int max, struct Stats *st)
{
	(void)o; (void)r; (void)tmin; (void)tmax; (void)out; (void)max; (void)st;
	return 0;
}

static Vec3 empty_normal(const Object *o, const Isect *h)
{
	(void)o; (void)h;
	return v3(0, 1, 0);
}

static bool empty_inside(const Object *o, Vec3 p)
{
	(void)o; (void)p;
	return false;
}

static bool empty_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	(void)o;
	*lo = *hi = v3(0, 0, 0);
	return true;
}

static const ShapeOps hf_empty_ops = {
	.kind = SHAPE_HFIELD,
	.intersect = empty_intersect,
	.normal = empty_normal,
	.inside = empty_inside,
	.bounds = empty_bounds,
};

/* The face normal of the triangle (x0,z0), (x1,z1), (x2,z2) added to *n,
 * pointing up; false when a corner is off the grid. */
static bool add_face(const HField *f, int x0, int z0, int x1, int z1, int x2, int z2, Vec3 *n)
{
	int xs[3] = {x0, x1, x2}, zs[3] = {z0, z1, z2};
	for (int i = 0; i < 3; i++)
		if (xs[i] < 0 || zs[i] < 0 || xs[i] > f->w - 1 || zs[i] > f->h - 1)
			return false;
	Vec3 v0 = v3(x0, hgt(f, x0, z0), z0), v1 = v3(x1, hgt(f, x1, z1), z1);
	Vec3 v2 = v3(x2, hgt(f, x2, z2), z2);
	Vec3 c = v3cross(v3sub(v2, v0), v3sub(v1, v0));
	double l = v3len(c);
	c = l > 1e-10 ? v3scale(c, 1 / l) : v3(0, 1, 0);
	if (c.y < 0)
		c = v3neg(c);
	*n = v3add(*n, c);
	return true;
}

static void smooth_normals(Scene *s, HField *f)
{
	f->vn = arena_alloc(&s->arena, (size_t)f->w * f->h * sizeof *f->vn);
	for (int z = 0; z < f->h; z++)
		for (int x = 0; x < f->w; x++) {
			Vec3 n = v3(0, 0, 0);
			add_face(f, x, z, x + 1, z, x, z + 1, &n);
			add_face(f, x, z, x, z + 1, x - 1, z, &n);
			add_face(f, x, z, x - 1, z, x, z - 1, &n);
			add_face(f, x, z, x, z - 1, x + 1, z, &n);
			double l = v3len(n);
			n = l > 1e-10 ? v3scale(n, 1 / l) : v3(0, 1, 0);
			short *d = f->vn[(size_t)z * f->w + x];
			d[0] = (short)(32767 * n.x);
			d[1] = (short)(32767 * n.y);
			d[2] = (short)(32767 * n.z);
		}
}

Object *hfield_new(Scene *s, int w, int h, const uint16_t *heights, double water_level,
                   bool smooth)
{
	HField *f = arena_alloc(&s->arena, sizeof *f);
	memset(f, 0, sizeof *f);
	Object *o = arena_alloc(&s->arena, sizeof *o);
	memset(o, 0, sizeof *o);
	o->ops = &hf_empty_ops;
	o->data = f;
	if (w < 2 || h < 2)
		return o;
	o->ops = &hf_ops;
	f->w = w;
	f->h = h;
	uint16_t *y = arena_alloc(&s->arena, (size_t)w * h * sizeof *y);
	memcpy(y, heights, (size_t)w * h * sizeof *y);
	f->y = y;
	unsigned lo = 65535, hi = 0;
	for (size_t i = 0; i < (size_t)w * h; i++) {
		if (y[i] < lo) lo = y[i];
		if (y[i] > hi) hi = y[i];
	}
	double water = 65536.0 * water_level;
	f->ylo = fmax((double)lo, water) - HF_OFFSET;
	f->yhi = (double)hi + HF_OFFSET;
	f->water = f->ylo;
	f->smooth = smooth;
	if (smooth)
		smooth_normals(s, f);
	f->bw = (w - 2) / BLOCK + 1;
	f->bh = (h - 2) / BLOCK + 1;
	f->brange = arena_alloc(&s->arena, (size_t)f->bw * f->bh * sizeof *f->brange);
	for (int bz = 0; bz < f->bh; bz++)
		for (int bx = 0; bx < f->bw; bx++) {
			double blo = INFINITY, bhi = -INFINITY;
			for (int z = bz * BLOCK; z <= bz * BLOCK + BLOCK && z < h; z++)
				for (int x = bx * BLOCK; x <= bx * BLOCK + BLOCK && x < w; x++) {
					blo = fmin(blo, hgt(f, x, z));
					bhi = fmax(bhi, hgt(f, x, z));
				}
			f->brange[(size_t)bz * f->bw + bx][0] = (float)blo;
			f->brange[(size_t)bz * f->bw + bx][1] = (float)bhi;
		}
	return o;
}
