/* blob.c: blob { threshold T sphere { C, r, s } cylinder { A, B, r, s } ... },
 * the surface where a sum of component fields equals the threshold.
 *
 * Each component's field is POV-Ray's s (1 - d²/r²)² inside its reach and 0
 * outside, d being the distance to the centre (a sphere; an ellipsoid once
 * the sphere is transformed unevenly) or to the axis (a cylinder, which
 * POV-Ray closes with a hemisphere of the same field at either end). A
 * negative strength subtracts. The field is s c0 d⁴ + c1 d² + c2 in d², and
 * d² is a quadratic along a ray, so between two points where a component
 * starts or stops reaching the ray the total is a quartic.
 *
 * The intersection is POV-Ray's sweep: find the stretch of the ray each
 * component reaches, sort their ends, and solve the quartic of the
 * components reaching each stretch, keeping the roots inside it. Here the
 * ray is first moved to its point nearest the blob's origin (so far cameras
 * keep their digits), each stretch's quartic is summed afresh from its
 * components rather than by adding and subtracting as components come and
 * go (no drift), and the roots come from roots.c, which neither loses roots
 * near double roots nor needs `sturm` (accepted, and changing nothing).
 * `hierarchy` (POV-Ray's bounding spheres) only speeds POV-Ray up; it is
 * accepted and changes nothing.
 *
 * Components with their own textures: POV-Ray blends the textures of every
 * component reaching a point, weighted by the size of its field there;
 * blob_hit_weights gives those weights to the tracer.
 */
#include "geometry/shapes.h"
#include "geometry/roots.h"
#include "base/stats.h"

#include <stdlib.h>

enum { EL_SPHERE, EL_CYLINDER, EL_BASE_CAP, EL_APEX_CAP };

typedef struct {
	int type;
	int comp;                     /* which component of the statement (textures) */
	Transform xf;                 /* element space -> blob space */
	double rad2, len;             /* reach squared; cylinder length */
	double c0, c1, c2;            /* field = c0 d^4 + c1 d^2 + c2 */
	Vec3 lo, hi;                  /* blob-space box of the reach */
} Element;

/* A bounding-box tree over the elements (what POV-Ray's `hierarchy` of
 * spheres is for): leaves hold runs of b->el, a node's left child follows
 * it, `right` is the other's index. */
typedef struct {
	Vec3 lo, hi;
	int first, count;             /* count > 0: a leaf */
	int right;
} Node;

struct Blob {
	Element *el;
	int nel, ncomp;
	Node *nodes;
	int nnodes;
	double threshold;
	double size;
	const TextureStack **tex;     /* per component; NULL entries: the blob's */
	bool any_tex;
};
typedef struct Blob Blob;

/* The element-space point of blob-space p (apex caps measured from their end). */
static Vec3 el_point(const Element *e, Vec3 p)
{
	Vec3 q = mat_point(&e->xf.inv, p);
	if (e->type == EL_APEX_CAP)
		q.z -= e->len;
	return q;
}

/* d² of element-space point q, or -1 outside the element's reach. */
static double el_d2(const Element *e, Vec3 q)
{
	switch (e->type) {
	case EL_SPHERE: {
		double d2 = v3dot(q, q);
		return d2 < e->rad2 ? d2 : -1;
	}
	case EL_CYLINDER: {
		if (q.z < 0 || q.z > e->len)
			return -1;
		double d2 = q.x * q.x + q.y * q.y;
		return d2 <= e->rad2 ? d2 : -1;
	}
	case EL_BASE_CAP:
		if (q.z > 0)
			return -1;
		break;
	default:
		if (q.z < 0)
			return -1;
	}
	double d2 = v3dot(q, q);
	return d2 <= e->rad2 ? d2 : -1;
}

static double el_field(const Element *e, Vec3 p)
{
	double d2 = el_d2(e, el_point(e, p));
	return d2 < 0 ? 0 : d2 * (d2 * e->c0 + e->c1) + e->c2;
}

static bool box_holds(Vec3 lo, Vec3 hi, Vec3 p)
{
	return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
}

enum { TREE_STACK = 64 };

/* Calls visit for every element whose box holds p. */
static void visit_point(const Blob *b, Vec3 p, void (*visit)(const Element *e, Vec3 p, void *ctx),
                        void *ctx)
{
	int stack[TREE_STACK], sp = 0;
	stack[sp++] = 0;
	while (sp > 0) {
		const Node *n = &b->nodes[stack[--sp]];
		if (!box_holds(n->lo, n->hi, p))
			continue;
		if (n->count > 0) {
			for (int i = n->first; i < n->first + n->count; i++)
				if (box_holds(b->el[i].lo, b->el[i].hi, p))
					visit(&b->el[i], p, ctx);
			continue;
		}
		if (sp + 2 > TREE_STACK)
			continue;              /* deeper than any tree built here */
		stack[sp++] = n->right;
		stack[sp++] = (int)(n - b->nodes) + 1;
	}
}

/* Does q + s d cross the box for some s in [s0, s1]? */
static bool ray_box(Vec3 lo, Vec3 hi, Vec3 q, Vec3 d, double s0, double s1)
{
	const double o[3] = {q.x, q.y, q.z}, dd[3] = {d.x, d.y, d.z};
	const double l[3] = {lo.x, lo.y, lo.z}, h[3] = {hi.x, hi.y, hi.z};
	for (int k = 0; k < 3; k++) {
		if (dd[k] == 0) {
			if (o[k] < l[k] || o[k] > h[k])
				return false;
			continue;
		}
		double a = (l[k] - o[k]) / dd[k], c = (h[k] - o[k]) / dd[k];
		if (a > c) { double t = a; a = c; c = t; }
		if (a > s0) s0 = a;
		if (c < s1) s1 = c;
		if (s0 > s1)
			return false;
	}
	return true;
}

static void add_field(const Element *e, Vec3 p, void *ctx)
{
	*(double *)ctx += el_field(e, p);
}

static double blob_field(const Blob *b, Vec3 p)
{
	double sum = 0;
	visit_point(b, p, add_field, &sum);
	return sum;
}

/* The stretch [s0, s1] of the ray q + s d (blob space, d unit) an element
 * reaches, with the coefficients of its field along the ray (s^0..s^4);
 * false when it reaches none of it. */
static bool el_span(const Element *e, Vec3 q, Vec3 d, double *s0, double *s1, double f[5])
{
	Vec3 a = el_point(e, q);
	Vec3 b = mat_dir(&e->xf.inv, d);
	double t0, t1, t2;
	double lo = -INFINITY, hi = INFINITY;
	if (e->type == EL_CYLINDER) {
		t0 = a.x * a.x + a.y * a.y;
		t1 = a.x * b.x + a.y * b.y;
		t2 = b.x * b.x + b.y * b.y;
	} else {
		t0 = v3dot(a, a);
		t1 = v3dot(a, b);
		t2 = v3dot(b, b);
	}
	/* t2 s² + 2 t1 s + t0 - rad2 < 0 */
	double r0, r1;
	if (shape_quadratic(t2, t1, t0 - e->rad2, &r0, &r1) != 2) {
		if (!(t2 == 0 && t0 < e->rad2))
			return false;
	} else {
		lo = r0;
		hi = r1;
	}
	if (e->type != EL_SPHERE) {
		/* the slab 0 <= z <= len, or the half-space of a cap */
		double zlo = e->type == EL_BASE_CAP ? -INFINITY : 0;
		double zhi = e->type == EL_APEX_CAP ? INFINITY : e->type == EL_BASE_CAP ? 0 : e->len;
		if (b.z == 0) {
			if (a.z < zlo || a.z > zhi)
				return false;
		} else {
			double u = (zlo - a.z) / b.z, v = (zhi - a.z) / b.z;
			if (u > v) { double w = u; u = v; v = w; }
			if (u > lo) lo = u;
			if (v < hi) hi = v;
		}
	}
	if (!(lo < hi) || !isfinite(lo) || !isfinite(hi))
		return false;
	*s0 = lo;
	*s1 = hi;
	f[0] = t0 * (e->c0 * t0 + e->c1) + e->c2;
	f[1] = 2 * t1 * (2 * e->c0 * t0 + e->c1);
	f[2] = e->c0 * (4 * t1 * t1 + 2 * t0 * t2) + e->c1 * t2;
	f[3] = 4 * e->c0 * t1 * t2;
	f[4] = e->c0 * t2 * t2;
	return true;
}

/* Minus half the field's gradient at p (POV-Ray's normal before
 * normalising), and the field itself. */
typedef struct { Vec3 g; double sum; } Slope;

static void add_slope(const Element *e, Vec3 p, void *ctx)
{
	Slope *sl = ctx;
	Vec3 q = el_point(e, p);
	double d2 = el_d2(e, q);
	if (d2 < 0)
		return;
	if (e->type == EL_CYLINDER)
		q.z = 0;
	sl->sum += d2 * (d2 * e->c0 + e->c1) + e->c2;
	/* minus the field's gradient in element space, taken to blob space */
	double w = -(2 * e->c0 * d2 + e->c1);
	sl->g = v3madd(sl->g, mat_normal(&e->xf.inv, q), w);
}

static Vec3 field_slope(const Blob *b, Vec3 p, double *field)
{
	Slope sl = {v3(0, 0, 0), 0};
	visit_point(b, p, add_slope, &sl);
	*field = sl.sum;
	return sl.g;
}

/* The hit point back onto the surface (see poly.c's onto_surface): the
 * gradient is -2 field_slope. */
static Vec3 onto_surface(const Blob *b, Vec3 p)
{
	double f;
	Vec3 g = field_slope(b, p, &f);
	f -= b->threshold;
	for (int it = 0; it < 2 && f != 0; it++) {
		double gg = v3dot(g, g);
		if (!(gg > 0) || !isfinite(gg))
			break;
		Vec3 np = v3madd(p, g, f / (2 * gg));
		double nf;
		Vec3 ng = field_slope(b, np, &nf);
		nf -= b->threshold;
		if (!(fabs(nf) < fabs(f)))
			break;
		p = np;
		f = nf;
		g = ng;
	}
	return p;
}

/* Per-ray scratch (the per-ray path never mallocs): a ray reaching more
 * elements than this sees only the first BLOB_MAX_SPANS of them. */
enum { BLOB_MAX_SPANS = 2048 };
typedef struct { double s; int k; } Event;
static _Thread_local struct {
	double s0[BLOB_MAX_SPANS], s1[BLOB_MAX_SPANS], f[BLOB_MAX_SPANS][5];
	Event ev[2 * BLOB_MAX_SPANS];
} scratch;

static int event_cmp(const void *a, const void *b)
{
	double x = ((const Event *)a)->s, y = ((const Event *)b)->s;
	return x < y ? -1 : x > y;
}

static int blob_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                          Isect *out, int max, struct Stats *st)
{
	(void)st;
	const Blob *b = o->data;
	double dl = v3len(r->d);
	if (!(dl > 0))
		return 0;
	Vec3 dn = v3scale(r->d, 1.0 / dl);
	double ts = -v3dot(r->o, dn);
	Vec3 q = v3madd(r->o, dn, ts);
	double slo = tmin * dl - ts, shi = tmax * dl - ts;
	int ns = 0;
	int stack[TREE_STACK], sp = 0;
	stack[sp++] = 0;
	while (sp > 0 && ns < BLOB_MAX_SPANS) {
		const Node *n = &b->nodes[stack[--sp]];
		if (!ray_box(n->lo, n->hi, q, dn, slo, shi))
			continue;
		if (n->count > 0) {
			for (int i = n->first; i < n->first + n->count && ns < BLOB_MAX_SPANS; i++)
				if (el_span(&b->el[i], q, dn, &scratch.s0[ns], &scratch.s1[ns], scratch.f[ns]))
					ns++;
			continue;
		}
		if (sp + 2 > TREE_STACK)
			continue;
		stack[sp++] = n->right;
		stack[sp++] = (int)(n - b->nodes) + 1;
	}
	if (ns == 0)
		return 0;
	Event *ev = scratch.ev;
	for (int i = 0; i < ns; i++) {
		ev[2 * i].s = scratch.s0[i];
		ev[2 * i].k = i;
		ev[2 * i + 1].s = scratch.s1[i];
		ev[2 * i + 1].k = i;
	}
	qsort(ev, (size_t)(2 * ns), sizeof *ev, event_cmp);

	double lim = fmax(tmin, shape_root_self_t(r, b->size));
	int nh = 0;
	double last = -INFINITY;
	for (int i = 0; i + 1 < 2 * ns && nh < max; i++) {
		double a = ev[i].s, c = ev[i + 1].s;
		if (!(c > a) || c < slo || a > shi)
			continue;
		/* the components reaching this stretch: those whose span holds its middle */
		double mid = 0.5 * (a + c);
		double poly[5] = {-b->threshold, 0, 0, 0, 0};
		int nact = 0;
		for (int k = 0; k < ns; k++)
			if (scratch.s0[k] <= mid && mid <= scratch.s1[k]) {
				for (int j = 0; j < 5; j++)
					poly[j] += scratch.f[k][j];
				nact++;
			}
		if (nact == 0)
			continue;
		double roots[4];
		int nr = roots_in(poly, 4, a, c, roots);
		for (int j = 0; j < nr && nh < max; j++) {
			double s = roots[j];
			if (s <= last + 1e-12 * (fabs(s) + b->size))
				continue;           /* on the shared end of two stretches */
			last = s;
			double t = (ts + s) / dl;
			if (!(t > lim && t < tmax))
				continue;
			out[nh].t = t;
			out[nh].obj = o;
			out[nh].part = 0;
			out[nh].p_local = onto_surface(b, v3madd(r->o, r->d, t));
			nh++;
		}
	}
	return nh;
}

static Vec3 blob_normal(const Object *o, const Isect *h)
{
	const Blob *b = o->data;
	double f;
	Vec3 g = field_slope(b, h->p_local, &f);
	double l = v3len(g);
	if (!(l > 0) || !isfinite(l))
		return v3(1, 0, 0);
	return v3scale(g, 1.0 / l);
}

static bool blob_inside(const Object *o, Vec3 p)
{
	const Blob *b = o->data;
	return blob_field(b, p) >= b->threshold;
}

static bool blob_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const Blob *b = o->data;
	if (b->threshold <= 0)
		return false;              /* the field is 0 >= threshold everywhere outside */
	Vec3 l = v3(INFINITY, INFINITY, INFINITY), h = v3(-INFINITY, -INFINITY, -INFINITY);
	for (int i = 0; i < b->nel; i++) {
		const Element *e = &b->el[i];
		if (e->c2 <= 0)
			continue;              /* a negative component adds no solid */
		l = v3(fmin(l.x, e->lo.x), fmin(l.y, e->lo.y), fmin(l.z, e->lo.z));
		h = v3(fmax(h.x, e->hi.x), fmax(h.y, e->hi.y), fmax(h.z, e->hi.z));
	}
	if (!(l.x <= h.x)) {
		l = h = v3(0, 0, 0);       /* nothing can be solid */
	}
	*lo = l;
	*hi = h;
	return true;
}

typedef struct { const Blob *b; const TextureStack *best; double w; } Strongest;

static void strongest(const Element *e, Vec3 p, void *ctx)
{
	Strongest *st = ctx;
	double f = fabs(el_field(e, p));
	if (f > st->w) {
		st->w = f;
		st->best = st->b->tex[e->comp];
	}
}

/* The texture of the component with the strongest field at the hit (NULL:
 * the blob's): what shadow rays see of a blob whose components carry
 * textures. Shading blends them all (blob_hit_weights). */
static const TextureStack *blob_hit_texture(const Object *o, const Isect *h)
{
	const Blob *b = o->data;
	Strongest st = {b, NULL, 0};
	visit_point(b, h->p_local, strongest, &st);
	return st.best;
}

/* Component textures move with the blob; the data may be shared with
 * copies (object_copy), so the moved textures go into a fresh table. */
static void blob_transform(Scene *s, Object *o, const Transform *t)
{
	const Blob *old = o->data;
	if (!old->any_tex)
		return;
	Blob *b = arena_dup(&s->arena, old, sizeof *old);
	const TextureStack **texs = arena_alloc(&s->arena, sizeof *texs * (size_t)(old->ncomp ? old->ncomp : 1));
	for (int i = 0; i < old->ncomp; i++) {
		const TextureStack *src = old->tex[i];
		if (!src) {
			texs[i] = NULL;
			continue;
		}
		TextureStack *ts = arena_dup(&s->arena, src, sizeof *src);
		ts->layers = arena_alloc(&s->arena, sizeof *ts->layers * (size_t)(src->nlayers ? src->nlayers : 1));
		for (int k = 0; k < src->nlayers; k++) {
			Texture *tx = arena_dup(&s->arena, src->layers[k], sizeof *tx);
			if (tx->pigment) {
				tx->pigment = arena_dup(&s->arena, tx->pigment, sizeof *tx->pigment);
				pigment_transform(s, tx->pigment, t);
			}
			ts->layers[k] = tx;
		}
		texs[i] = ts;
	}
	b->tex = texs;
	o->data = b;
}

static int blob_hit_weights(const Object *o, const Isect *h, const TextureStack **tex, double *w, int max);

static const ShapeOps blob_ops = {
	.kind = SHAPE_BLOB,
	.intersect = blob_intersect,
	.normal = blob_normal,
	.inside = blob_inside,
	.bounds = blob_bounds,
};

static int blob_own_textures(const Object *o, const TextureStack *const **out)
{
	const Blob *b = o->data;
	*out = b->tex;
	return b->tex ? b->ncomp : 0;
}

static const ShapeOps blob_tex_ops = {
	.kind = SHAPE_BLOB,
	.intersect = blob_intersect,
	.normal = blob_normal,
	.inside = blob_inside,
	.bounds = blob_bounds,
	.hit_texture = blob_hit_texture,
	.hit_weights = blob_hit_weights,
	.own_textures = blob_own_textures,
	.transform = blob_transform,
};

/* ---- building ------------------------------------------------------------ */

struct BlobBuilder {
	Scene *scene;
	Element *el;
	int nel, cap, ncomp;
	const TextureStack **tex;
	int texcap;
	bool any_tex;
};

BlobBuilder *blob_begin(Scene *s)
{
	BlobBuilder *bb = arena_alloc(&s->arena, sizeof *bb);
	bb->scene = s;
	return bb;
}

static Element *add_element(BlobBuilder *bb)
{
	if (bb->nel == bb->cap) {
		int cap = bb->cap ? 2 * bb->cap : 16;
		Element *n = arena_alloc(&bb->scene->arena, (size_t)cap * sizeof *n);
		for (int i = 0; i < bb->nel; i++)
			n[i] = bb->el[i];
		bb->el = n;
		bb->cap = cap;
	}
	Element *e = &bb->el[bb->nel++];
	*e = (Element){0};
	e->comp = bb->ncomp;
	return e;
}

static void set_field(Element *e, double r, double strength)
{
	e->rad2 = r * r;
	e->c2 = strength;
	e->c1 = e->rad2 > 0 ? -2 * strength / e->rad2 : 0;
	e->c0 = e->rad2 > 0 ? strength / (e->rad2 * e->rad2) : 0;
}

int blob_add_sphere(BlobBuilder *bb, Vec3 c, double r, double strength)
{
	Element *e = add_element(bb);
	e->type = EL_SPHERE;
	xf_identity(&e->xf);
	xf_translate(&e->xf, c);
	set_field(e, r, strength);
	return bb->ncomp++;
}

int blob_add_cylinder(BlobBuilder *bb, Vec3 a, Vec3 b, double r, double strength)
{
	Vec3 axis = v3sub(b, a);
	double len = v3len(axis);
	if (!(len >= 1e-10))
		return -1;
	axis = v3scale(axis, 1.0 / len);
	/* an orthonormal frame with z along the axis */
	Vec3 t = fabs(axis.x) < 0.9 ? v3(1, 0, 0) : v3(0, 1, 0);
	Vec3 u = v3norm(v3cross(t, axis)), v = v3cross(axis, u);
	double m[12] = {u.x, u.y, u.z, v.x, v.y, v.z, axis.x, axis.y, axis.z, a.x, a.y, a.z};
	for (int k = 0; k < 3; k++) {
		Element *e = add_element(bb);
		e->type = k == 0 ? EL_CYLINDER : k == 1 ? EL_BASE_CAP : EL_APEX_CAP;
		xf_matrix(&e->xf, m);
		e->len = len;
		set_field(e, r, strength);
	}
	return bb->ncomp++;
}

/* Elements of the last component made, moved by t (element modifiers). */
void blob_transform_component(BlobBuilder *bb, int comp, const Transform *t)
{
	for (int i = 0; i < bb->nel; i++)
		if (bb->el[i].comp == comp) {
			Transform x;
			xf_compose(&x, &bb->el[i].xf, t);
			bb->el[i].xf = x;
		}
}

void blob_component_texture(BlobBuilder *bb, int comp, const TextureStack *ts)
{
	if (comp >= bb->texcap) {
		int cap = bb->texcap ? 2 * bb->texcap : 16;
		while (cap <= comp)
			cap *= 2;
		const TextureStack **n = arena_alloc(&bb->scene->arena, (size_t)cap * sizeof *n);
		for (int i = 0; i < bb->texcap; i++)
			n[i] = bb->tex[i];
		bb->tex = n;
		bb->texcap = cap;
	}
	bb->tex[comp] = ts;
	bb->any_tex = true;
}

/* The blob-space box of an element's reach. */
static void element_box(Element *e)
{
	const Mat4 *m = &e->xf.fwd;
	double r = sqrt(e->rad2);
	/* the reach in element space: a ball (caps too), or the cylinder's ball
	 * hull along its axis */
	Vec3 c = v3(0, 0, e->type == EL_APEX_CAP ? e->len : e->type == EL_CYLINDER ? 0.5 * e->len : 0);
	double ez = e->type == EL_CYLINDER ? 0.5 * e->len : 0;
	Vec3 wc = mat_point(m, c);
	double ext[3];
	for (int i = 0; i < 3; i++) {
		double row = sqrt(m->m[i][0] * m->m[i][0] + m->m[i][1] * m->m[i][1] + m->m[i][2] * m->m[i][2]);
		ext[i] = r * row + ez * fabs(m->m[i][2]);
		ext[i] *= 1 + 1e-12;
	}
	e->lo = v3(wc.x - ext[0], wc.y - ext[1], wc.z - ext[2]);
	e->hi = v3(wc.x + ext[0], wc.y + ext[1], wc.z + ext[2]);
}

static int cmp_x(const void *a, const void *b)
{
	double u = ((const Element *)a)->lo.x + ((const Element *)a)->hi.x;
	double v = ((const Element *)b)->lo.x + ((const Element *)b)->hi.x;
	return u < v ? -1 : u > v;
}

static int cmp_y(const void *a, const void *b)
{
	double u = ((const Element *)a)->lo.y + ((const Element *)a)->hi.y;
	double v = ((const Element *)b)->lo.y + ((const Element *)b)->hi.y;
	return u < v ? -1 : u > v;
}

static int cmp_z(const void *a, const void *b)
{
	double u = ((const Element *)a)->lo.z + ((const Element *)a)->hi.z;
	double v = ((const Element *)b)->lo.z + ((const Element *)b)->hi.z;
	return u < v ? -1 : u > v;
}

/* The node over b->el[first .. first+n): halves at the median of the
 * longest axis of the elements' boxes, down to leaves of 4. */
static int build(Blob *b, int first, int n)
{
	int at = b->nnodes++;
	Node *nd = &b->nodes[at];
	Vec3 lo = v3(INFINITY, INFINITY, INFINITY), hi = v3(-INFINITY, -INFINITY, -INFINITY);
	for (int i = first; i < first + n; i++) {
		const Element *e = &b->el[i];
		lo = v3(fmin(lo.x, e->lo.x), fmin(lo.y, e->lo.y), fmin(lo.z, e->lo.z));
		hi = v3(fmax(hi.x, e->hi.x), fmax(hi.y, e->hi.y), fmax(hi.z, e->hi.z));
	}
	nd->lo = lo;
	nd->hi = hi;
	nd->first = first;
	nd->count = n;
	nd->right = 0;
	if (n <= 4)
		return at;
	Vec3 ext = v3sub(hi, lo);
	int (*cmp)(const void *, const void *) =
		ext.x >= ext.y && ext.x >= ext.z ? cmp_x : ext.y >= ext.z ? cmp_y : cmp_z;
	qsort(b->el + first, (size_t)n, sizeof *b->el, cmp);
	int half = n / 2;
	nd->count = 0;
	build(b, first, half);
	int right = build(b, first + half, n - half);
	b->nodes[at].right = right;
	return at;
}

Object *blob_end(BlobBuilder *bb, double threshold)
{
	Scene *s = bb->scene;
	Blob *b = arena_alloc(&s->arena, sizeof *b);
	b->el = bb->el;
	b->nel = bb->nel;
	b->ncomp = bb->ncomp;
	b->threshold = threshold;
	double size = 0;
	for (int i = 0; i < b->nel; i++) {
		element_box(&b->el[i]);
		size = fmax(size, shape_maxabs(b->el[i].lo));
		size = fmax(size, shape_maxabs(b->el[i].hi));
	}
	b->size = size > 0 ? size : 1;
	b->nodes = arena_alloc(&s->arena, (size_t)(2 * b->nel + 1) * sizeof *b->nodes);
	build(b, 0, b->nel);
	if (bb->any_tex) {
		b->tex = arena_alloc(&s->arena, (size_t)(b->ncomp > 0 ? b->ncomp : 1) * sizeof *b->tex);
		for (int i = 0; i < b->ncomp && i < bb->texcap; i++)
			b->tex[i] = bb->tex[i];
		b->any_tex = true;
	}
	Object *o = arena_alloc(&s->arena, sizeof *o);
	o->ops = b->any_tex ? &blob_tex_ops : &blob_ops;
	o->data = b;
	return o;
}

typedef struct { const Blob *b; const TextureStack **tex; double *w; int max, n; double sum; } Weights;

static void add_weight(const Element *e, Vec3 p, void *ctx)
{
	Weights *wt = ctx;
	double f = fabs(el_field(e, p));
	if (!(f > 0) || wt->n >= wt->max)
		return;
	wt->tex[wt->n] = wt->b->tex[e->comp];
	wt->w[wt->n] = f;
	wt->sum += f;
	wt->n++;
}

/* POV-Ray's texture weights at a hit: each component reaching the point
 * weighs |its field| there, normalised; a component without a texture of
 * its own lends its weight to the blob's (tex[i] NULL). */
static int blob_hit_weights(const Object *o, const Isect *h, const TextureStack **tex, double *w, int max)
{
	Vec3 p = h->p_local;
	const Blob *b = o->data;
	if (!b->any_tex)
		return 0;
	Weights wt = {b, tex, w, max, 0, 0};
	visit_point(b, p, add_weight, &wt);
	for (int i = 0; i < wt.n; i++)
		w[i] /= wt.sum;
	return wt.n;
}
