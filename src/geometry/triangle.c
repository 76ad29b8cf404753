/* triangle.c: triangle { P1, P2, P3 } and smooth_triangle { P1, N1, P2,
 * N2, P3, N3 }, plus the ray/triangle test that meshes share.
 *
 * The test is Woop, Benthin and Wald's watertight one: the ray is sheared
 * so it runs along an axis, the triangle is projected onto the plane across
 * that axis, and three 2D edge functions decide coverage. Shared edges give
 * bit-identical edge functions from both sides, so no ray slips between two
 * triangles of a mesh. The hit point is rebuilt from the barycentric
 * weights, which puts it on the triangle's plane to within rounding of the
 * vertices rather than of the ray origin. Triangles are not solids: their
 * inside test is always false, as in POV-Ray.
 *
 * POV-Ray instead intersects the plane and tests the point against the
 * edges in the plane of the dominant axis, edges included. Away from edges
 * both agree exactly; on an edge shared by two triangles POV-Ray may count
 * the hit twice or (through rounding) not at all, where this test counts
 * it once, by a fixed tie-break (see triangle_ray_hit).
 */
#include "geometry/shapes.h"
#include "base/stats.h"

typedef struct {
	Vec3 p[3], n[3];
	Vec3 fn;              /* POV-Ray's face normal, (P1-P2) x (P3-P2) */
	bool smooth, degenerate;
	double size;
} Tri;

static double vc(Vec3 v, int i) { return i == 0 ? v.x : i == 1 ? v.y : v.z; }

void triangle_ray_setup(TriRay *tr, const Ray *r)
{
	double ax = fabs(r->d.x), ay = fabs(r->d.y), az = fabs(r->d.z);
	int kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
	int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
	if (vc(r->d, kz) < 0) { int t = kx; kx = ky; ky = t; }
	tr->o = r->o;
	tr->kx = kx;
	tr->ky = ky;
	tr->kz = kz;
	double dz = vc(r->d, kz);
	tr->sx = vc(r->d, kx) / dz;
	tr->sy = vc(r->d, ky) / dz;
	tr->sz = 1.0 / dz;
}

bool triangle_ray_hit(const TriRay *tr, Vec3 p0, Vec3 p1, Vec3 p2, double *t, double b[3])
{
	if (!isfinite(tr->sz)) return false;
	Vec3 A = v3sub(p0, tr->o), B = v3sub(p1, tr->o), C = v3sub(p2, tr->o);
	double Az = vc(A, tr->kz), Bz = vc(B, tr->kz), Cz = vc(C, tr->kz);
	double Ax = vc(A, tr->kx) - tr->sx * Az, Ay = vc(A, tr->ky) - tr->sy * Az;
	double Bx = vc(B, tr->kx) - tr->sx * Bz, By = vc(B, tr->ky) - tr->sy * Bz;
	double Cx = vc(C, tr->kx) - tr->sx * Cz, Cy = vc(C, tr->ky) - tr->sy * Cz;
	double U = Cx * By - Cy * Bx;
	double V = Ax * Cy - Ay * Cx;
	double W = Bx * Ay - By * Ax;
	if (U == 0 || V == 0 || W == 0) {
		/* on an edge to double precision: decide it in extended precision
		 * so that both neighbours agree */
		U = (double)((long double)Cx * By - (long double)Cy * Bx);
		V = (double)((long double)Ax * Cy - (long double)Ay * Cx);
		W = (double)((long double)Bx * Ay - (long double)By * Ax);
	}
	/* Exactly on an edge or vertex (now in extended precision too): decide
	 * as if the ray were nudged by (e, e^2) for an infinitesimal e. The
	 * nudged ray lies strictly inside one of the triangles sharing the
	 * edge, so a closed mesh counts each crossing once and inside parity
	 * holds even for rays through edges; both orientations of a shared
	 * edge agree because the nudge is fixed in the ray's frame. */
	double su = U != 0 ? U : (Cy != By ? Cy - By : Bx - Cx);
	double sv = V != 0 ? V : (Ay != Cy ? Ay - Cy : Cx - Ax);
	double sw = W != 0 ? W : (By != Ay ? By - Ay : Ax - Bx);
	if ((su < 0 || sv < 0 || sw < 0) && (su > 0 || sv > 0 || sw > 0)) return false;
	double det = U + V + W;
	if (det == 0) return false;
	double T = U * (tr->sz * Az) + V * (tr->sz * Bz) + W * (tr->sz * Cz);
	double inv = 1.0 / det;
	*t = T * inv;
	b[0] = U * inv;
	b[1] = V * inv;
	b[2] = W * inv;
	return true;
}

static int tri_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                         Isect *out, int max, struct Stats *st)
{
	(void)st;
	const Tri *tri = o->data;
	if (tri->degenerate || max < 1) return 0;
	TriRay tr;
	triangle_ray_setup(&tr, r);
	double t, b[3];
	if (!triangle_ray_hit(&tr, tri->p[0], tri->p[1], tri->p[2], &t, b)) return 0;
	double lim = fmax(tmin, shape_self_t(r, tri->size));
	if (!(t > lim && t < tmax)) return 0;
	if (shape_starts_on_plane(r->o, tri->fn, tri->p[0])) return 0;
	out[0].t = t;
	out[0].obj = o;
	out[0].part = 0;
	out[0].p_local = v3add(v3add(v3scale(tri->p[0], b[0]), v3scale(tri->p[1], b[1])),
	                       v3scale(tri->p[2], b[2]));
	return 1;
}

static Vec3 tri_normal(const Object *o, const Isect *h)
{
	const Tri *tri = o->data;
	if (!tri->smooth) return tri->fn;
	Vec3 v0 = v3sub(tri->p[1], tri->p[0]), v1 = v3sub(tri->p[2], tri->p[0]);
	Vec3 v2 = v3sub(h->p_local, tri->p[0]);
	double d00 = v3dot(v0, v0), d01 = v3dot(v0, v1), d11 = v3dot(v1, v1);
	double d20 = v3dot(v2, v0), d21 = v3dot(v2, v1);
	double den = d00 * d11 - d01 * d01;
	double b1 = (d11 * d20 - d01 * d21) / den, b2 = (d00 * d21 - d01 * d20) / den;
	double b0 = 1 - b1 - b2;
	Vec3 n = v3add(v3add(v3scale(tri->n[0], b0), v3scale(tri->n[1], b1)), v3scale(tri->n[2], b2));
	double l = v3len(n);
	return l > 0 ? v3scale(n, 1.0 / l) : tri->fn;
}

static bool tri_inside(const Object *o, Vec3 p)
{
	(void)o; (void)p;
	return false;
}

static bool tri_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const Tri *tri = o->data;
	double pad = 1e-9 * tri->size;
	Vec3 a = tri->p[0], b = tri->p[1], c = tri->p[2];
	*lo = v3(fmin(a.x, fmin(b.x, c.x)) - pad, fmin(a.y, fmin(b.y, c.y)) - pad,
	         fmin(a.z, fmin(b.z, c.z)) - pad);
	*hi = v3(fmax(a.x, fmax(b.x, c.x)) + pad, fmax(a.y, fmax(b.y, c.y)) + pad,
	         fmax(a.z, fmax(b.z, c.z)) + pad);
	return true;
}

static const ShapeOps triangle_ops = {
	.kind = SHAPE_TRIANGLE,
	.intersect = tri_intersect,
	.normal = tri_normal,
	.inside = tri_inside,
	.bounds = tri_bounds,
};

static Tri *make(Scene *s, const Vec3 p[3])
{
	Tri *tri = arena_alloc(&s->arena, sizeof *tri);
	for (int i = 0; i < 3; i++) tri->p[i] = p[i];
	Vec3 n = v3cross(v3sub(p[0], p[1]), v3sub(p[2], p[1]));
	double l = v3len(n);
	tri->degenerate = !(l > 0);
	tri->fn = tri->degenerate ? v3(0, 1, 0) : v3scale(n, 1.0 / l);
	tri->size = fmax(shape_maxabs(p[0]), fmax(shape_maxabs(p[1]), shape_maxabs(p[2])));
	return tri;
}

static Object *wrap(Scene *s, Tri *tri)
{
	Object *o = arena_alloc(&s->arena, sizeof *o);
	o->ops = &triangle_ops;
	o->data = tri;
	return o;
}

Object *triangle_new(Scene *s, Vec3 p1, Vec3 p2, Vec3 p3, bool *degenerate)
{
	Vec3 p[3] = {p1, p2, p3};
	Tri *tri = make(s, p);
	if (degenerate) *degenerate = tri->degenerate;
	return wrap(s, tri);
}

Object *smooth_triangle_new(Scene *s, const Vec3 p[3], const Vec3 n[3], bool *degenerate)
{
	Tri *tri = make(s, p);
	tri->smooth = true;
	int pos = 0, neg = 0;
	for (int i = 0; i < 3; i++) {
		double l = v3len(n[i]);
		if (!(l > 0)) { tri->degenerate = true; break; }
		tri->n[i] = v3scale(n[i], 1.0 / l);
		double d = v3dot(tri->fn, tri->n[i]);
		pos += d > 0;
		neg += d < 0;
	}
	/* POV-Ray drops a smooth triangle whose normals are not all on one side
	 * of the face: the interpolation could pass through zero */
	if (pos != 3 && neg != 3) tri->degenerate = true;
	if (degenerate) *degenerate = tri->degenerate;
	return wrap(s, tri);
}
