/* shapes.h: constructors for snell's everyday shapes beyond sphere and
 * plane: box, cylinder, cone, torus, disc, triangle, smooth_triangle, mesh,
 * polygon and quadric. Each lives in its own file with a private ShapeOps.
 *
 * Every constructor allocates from s->arena and returns an Object whose
 * ops and data are set; transforms, textures and CSG are the tracer's
 * business. Arguments are exactly what the POV-Ray statement gives, after
 * the parser has evaluated them. A NULL result means the statement is
 * invalid and the parser must report the named error at its location.
 *
 * The small inline helpers at the bottom are shared numerics: a
 * scale-relative self-intersection distance (POV-Ray uses absolute depth
 * tolerances that break at very large or very small scales) and a quadratic
 * solver that avoids cancellation.
 */
#ifndef SNELL_SHAPES_H
#define SNELL_SHAPES_H

#include <stdbool.h>
#include <math.h>
#include "geometry/scene.h"
#include "base/diag.h"

/* plane.c's data, here so that the tracer's nearest-hit search inlines
 * plane_distance. axis: 0, 1 or 2 when n is +-x, +-y or +-z exactly (-1
 * otherwise), with sign its component: then N.V is sign * V[axis], the
 * same value (the other terms add zeros) without the dot product's chain
 * of operations. */
typedef struct { Vec3 n; double d; int axis; double sign; } Plane;

static inline double plane_component(Vec3 v, int k)
{
	return k == 0 ? v.x : k == 1 ? v.y : v.z;
}

/* plane_intersect's distance without its decisions, for a plane o that
 * plane_is_bare: the tracer chooses without branches whether it is the
 * nearest so far (whether a room's wall lies ahead is a coin toss for a
 * radiosity sample ray). The same value as plane_intersect's t, NaN when
 * the ray runs parallel by its test (|N.D| < 1e-10 |D|). */
static inline double plane_distance(const Object *o, const Ray *r)
{
	const Plane *p = o->data;
	double den, no;
	if (p->axis >= 0) {
		den = p->sign * plane_component(r->d, p->axis);
		no = p->sign * plane_component(r->o, p->axis);
	} else {
		den = v3dot(p->n, r->d);
		no = v3dot(p->n, r->o);
	}
	double t = (p->d - no) / den;
	return den != 0 && den * den >= 1e-20 * v3dot(r->d, r->d) ? t : NAN;
}

/* box { A, B }: corners are sorted per axis. */
Object *box_new(Scene *s, Vec3 a, Vec3 b);

/* cylinder { A, B, r [open] }. NULL when A = B ("Degenerate cone/cylinder"). */
Object *cylinder_new(Scene *s, Vec3 a, Vec3 b, double r, bool open);
/* cone { A, rA, B, rB [open] }; radii equal within 1e-10 give a cylinder.
 * NULL when A = B ("Degenerate cone/cylinder"). */
Object *cone_new(Scene *s, Vec3 a, double ra, Vec3 b, double rb, bool open);

/* `open` written among the modifiers, after the statement was built (POV-Ray
 * accepts it anywhere in the block). The shape data is copied first, since
 * object_copy shares it. No effect on other shapes. */
void cone_set_open(Scene *s, Object *o, bool open);

/* torus { R, r [sturm] }: in the x-z plane around the y axis. `sturm`
 * changes nothing here (the solver is always the careful one). */
Object *torus_new(Scene *s, double major, double minor);

/* disc { C, N, r [, hole] }. NULL when N is the zero vector. */
Object *disc_new(Scene *s, Vec3 centre, Vec3 normal, double radius, double hole);

/* triangle { P1, P2, P3 }. A degenerate triangle (zero area) is still
 * returned but never hit; *degenerate (if not NULL) tells the parser to
 * warn as POV-Ray does. */
Object *triangle_new(Scene *s, Vec3 p1, Vec3 p2, Vec3 p3, bool *degenerate);
/* smooth_triangle { P1, N1, P2, N2, P3, N3 }: normals are normalised and
 * interpolated. Degenerate (never hit) also when a vertex normal is zero or
 * the three normals do not all lie on one side of the face, as in POV-Ray. */
Object *smooth_triangle_new(Scene *s, const Vec3 p[3], const Vec3 n[3], bool *degenerate);

/* mesh { triangle {...} smooth_triangle {...} ... [inside_vector V] }.
 * Build with mesh_begin, one mesh_add per triangle (n == NULL for a flat
 * triangle; tex == NULL when the triangle has no texture of its own), then
 * mesh_end. Degenerate triangles are dropped and counted. The builder and
 * the triangles live in the scene arena, so a parse error between
 * mesh_begin and mesh_end leaks nothing. */
typedef struct MeshBuilder MeshBuilder;
MeshBuilder *mesh_begin(Scene *s);
void mesh_add(MeshBuilder *mb, const Vec3 p[3], const Vec3 *n, const TextureStack *tex);
/* One face with all a mesh2 face or mesh triangle may carry: n NULL for a
 * flat face; tex[0] its texture (NULL: the object's), and all three set for
 * a texture per vertex, blended at the hit; uv NULL when it has no
 * uv_vectors. mesh_add is this with one texture and no uv. */
typedef struct {
	Vec3 p[3];
	const Vec3 *n;
	const TextureStack *tex[3];
	const double (*uv)[2];
} MeshFace;
void mesh_add_face(MeshBuilder *mb, const MeshFace *f);
void mesh_inside_vector(MeshBuilder *mb, Vec3 v);
/* *ndegenerate (if not NULL) gets the number of dropped triangles. */
Object *mesh_end(MeshBuilder *mb, int *ndegenerate);
int mesh_triangle_count(const Object *o);
bool object_is_mesh(const Object *o);

/* mesh_camera's view of a mesh: its faces in the order the scene gave them
 * (degenerate ones dropped), in the mesh's own space. mesh_index_faces
 * builds that order once, when the camera is parsed, and returns the face
 * count; mesh_face_at then reads face i (its vertices, POV-Ray's face
 * normal, the vertex normals of a smooth face, the uv of each vertex, 0
 * where it has none) and mesh_face_smooth_normal interpolates the vertex
 * normals at a point of it. */
typedef struct {
	Vec3 p[3], n[3], fn;
	bool smooth;
	double uv[3][2];
} MeshFaceView;
int mesh_index_faces(Scene *s, const Object *o);
void mesh_face_at(const Object *o, int i, MeshFaceView *f);
Vec3 mesh_face_smooth_normal(const MeshFaceView *f, Vec3 p);

/* bicubic_patch { type T flatness F u_steps U v_steps V [uv_vectors ...] P00 ... P33 }:
 * cp[i][j] is the (4i+j)-th control point (i along u, j along v); st the
 * uv of the corners (default (0,0) (1,0) (1,1) (0,1)). */
typedef struct {
	Vec3 cp[4][4];
	int type, usteps, vsteps;
	double flatness;
	double st[4][2];
} BicubicSpec;
Object *bicubic_patch_new(Scene *s, const BicubicSpec *spec);

/* julia_fractal { <c> [quaternion|hypercomplex] [sqr|cube|reciprocal|exp|...|pwr(a,b)]
 * max_iteration N precision P slice <s>, d }: slice unit length with s.t != 0,
 * precision the minimum march step (1/P), iter at most JULIA_MAX_ITER. */
enum { JULIA_QUATERNION, JULIA_HYPERCOMPLEX };
enum {
	JULIA_EXP, JULIA_LN, JULIA_SIN, JULIA_ASIN, JULIA_COS, JULIA_ACOS, JULIA_TAN, JULIA_ATAN,
	JULIA_SINH, JULIA_ASINH, JULIA_COSH, JULIA_ACOSH, JULIA_TANH, JULIA_ATANH, JULIA_PWR,
	JULIA_SQR, JULIA_CUBE, JULIA_RECIPROCAL
};
#define JULIA_MAX_ITER 256
typedef struct {
	double c[4], slice[4], slice_d;
	int iter, algebra, func;
	double precision, expo[2];
} JuliaSpec;
Object *julia_new(Scene *s, const JuliaSpec *js);

/* polygon { n, P1, ..., Pn }: sub-polygons are closed by repeating their
 * first point; the interior is even-odd over all of them. If the last point
 * does not close the last outline it is closed and *closed_it is set (POV-Ray
 * warns). NULL if n < 3. A polygon whose points are collinear or not
 * coplanar is returned but never hit, with *degenerate set. */
Object *polygon_new(Scene *s, const Vec3 *pts, int n, bool *closed_it, bool *degenerate);

/* quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }:
 * A x² + B y² + C z² + D xy + E xz + F yz + G x + H y + I z + J = 0,
 * inside where the value is <= 0. */
Object *quadric_new(Scene *s, Vec3 abc, Vec3 def, Vec3 ghi, double j);

/* poly { N, <...> }, cubic (N = 3), quartic (N = 4): coef holds
 * poly_term_count(N) coefficients in POV-Ray's order (x's power descending,
 * then y's, then z's: x^N, x^(N-1) y, ..., z, 1). Inside where the
 * polynomial is <= 0. NULL when N is outside 1..35. `sturm` changes
 * nothing. */
int poly_term_count(int order);
Object *poly_new(Scene *s, int order, const double *coef);

/* blob { threshold T component... }: build with blob_begin, one
 * blob_add_sphere or blob_add_cylinder per component (each returns the
 * component's number; a cylinder whose ends meet gives -1, "Degenerate
 * cylindrical component"), the component's modifiers with
 * blob_transform_component and blob_component_texture, then blob_end.
 * Inside where the summed field is >= T. `sturm` and `hierarchy` change
 * nothing. */
typedef struct BlobBuilder BlobBuilder;
BlobBuilder *blob_begin(Scene *s);
int blob_add_sphere(BlobBuilder *bb, Vec3 centre, double radius, double strength);
int blob_add_cylinder(BlobBuilder *bb, Vec3 a, Vec3 b, double radius, double strength);
void blob_transform_component(BlobBuilder *bb, int comp, const Transform *t);
void blob_component_texture(BlobBuilder *bb, int comp, const TextureStack *ts);
Object *blob_end(BlobBuilder *bb, double threshold);

/* The spline kinds of prism, lathe and sor (POV-Ray's keywords). */
enum { SPLINE_LINEAR, SPLINE_QUADRATIC, SPLINE_CUBIC, SPLINE_BEZIER };

/* prism { [spline] [linear_sweep|conic_sweep] h1, h2, n, <u,v>... [open] }:
 * the curve in x-z (u -> x, v -> z) swept from y = h1 to y = h2 (either
 * order). *status: 0, or 1 when a linear curve was not closed and has been
 * closed, or 2 when another curve was not closed and the prism is never hit
 * (POV-Ray warns for both). `sturm` changes nothing. */
Object *prism_new(Scene *s, int spline, bool conic, double h1, double h2,
                  const double (*pts)[2], int npts, bool open, bool sturm, int *status);

/* lathe { [spline] n, <r,h>... }: the curve turned around the y axis.
 * The point counts have been checked by the parser. */
Object *lathe_new(Scene *s, int spline, const double (*pts)[2], int npts);
/* sor { n, <r,h>... [open] }: r^2 a cubic of the height per piece (n - 3
 * pieces). NULL when two points that define a slope share a height
 * ("Incorrect point in surface of revolution"). */
Object *sor_new(Scene *s, const double (*pts)[2], int npts, bool open);

/* sphere_sweep { linear_spline | cubic_spline | b_spline  n, <c>, r ... [tolerance d] }:
 * NULL when n is below 2 (linear) or 4 (the others). */
enum { SPHERE_SWEEP_LINEAR, SPHERE_SWEEP_CUBIC, SPHERE_SWEEP_B };
Object *sphere_sweep_new(Scene *s, int kind, const Vec3 *centres, const double *radii, int n,
                         double tolerance);

/* superellipsoid { <e, n> }: inside the cube [-1,1]^3. */
Object *superellipsoid_new(Scene *s, double e, double n);
/* ovus { r_bottom, r_top }: a sphere when r_top >= 2 r_bottom (POV-Ray
 * substitutes one and warns). */
Object *ovus_new(Scene *s, double r_bottom, double r_top);

/* text { ttf "font" "string" depth, offset }: a union of glyphs, one per
 * character (chars holds code points), laid out as POV-Ray 3.7 lays them
 * out, read from the TrueType file at path through FreeType. unicode
 * picks POV-Ray's character map order for UTF-8 strings. NULL and a
 * message in err when the file is no usable TrueType font. */
#include <stdint.h>
Object *text_new(Scene *s, const char *path, const uint32_t *chars, int nchars,
                 double depth, Vec3 offset, bool unicode, char *err, size_t errlen);

/* ---- numerics shared by the shape files ------------------------------- */

/* uv_mapping's u around the y axis, as POV-Ray's sphere, lathe and sor
 * have it: the angle of (x, z) from +x towards +z over 2 pi, in [0, 1);
 * 0 on the axis itself. */
static inline double shape_uv_turn(double x, double z)
{
	const double pi = 3.14159265358979323846;
	double len = x * x + z * z;
	if (!(len > 1e-10))
		return 0;
	len = sqrt(len);
	double a;
	if (z == 0) {
		a = x > 0 ? 0 : pi;
	} else {
		a = acos(x / len);
		if (z < 0)
			a = 2 * pi - a;
	}
	return a / (2 * pi);
}

static inline double shape_maxabs(Vec3 v)
{
	double m = fabs(v.x);
	if (fabs(v.y) > m) m = fabs(v.y);
	if (fabs(v.z) > m) m = fabs(v.z);
	return m;
}

/* Roots nearer than this to the ray origin belong to the surface the ray
 * starts on. POV-Ray drops roots below an absolute 1e-6 (1e-4 for tori),
 * which eats every hit on a 1e-8-sized object and is far too small at 1e8.
 * Here it is a few hundred ulps of the coordinates involved: `size` is the
 * shape's own extent, so the cut scales with the scene. */
#define SHAPE_SELF_EPS 1e-13

static inline double shape_self_t(const Ray *r, double size)
{
	double dl = v3len(r->d);
	if (!(dl > 0)) return INFINITY;
	return SHAPE_SELF_EPS * (shape_maxabs(r->o) + size) / dl;
}

/* The same cut for shapes whose crossings come from an iterative root
 * finder (prism, lathe, sor, superellipsoid, ovus, poly, blob): their roots
 * carry an error of some 1e-12 of the shape's size, so a ray leaving the
 * surface would meet it again there; a billionth of the size is cut. */
static inline double shape_root_self_t(const Ray *r, double size)
{
	double dl = v3len(r->d);
	if (!(dl > 0)) return INFINITY;
	return (SHAPE_SELF_EPS * shape_maxabs(r->o) + 1e-9 * size) / dl;
}

/* A ray that starts on a plane (to within the rounding of the numbers
 * involved) cannot cross it again, so a flat shape skips it outright. This
 * catches the self-hit the distance cut cannot: a mirror ray bent by a
 * smooth normal to nearly graze the face meets it again at (rounding error
 * / sin angle), which can be far beyond the cut. n must be unit length. */
static inline bool shape_starts_on_plane(Vec3 o, Vec3 n, Vec3 p0)
{
	double d = n.x * (o.x - p0.x) + n.y * (o.y - p0.y) + n.z * (o.z - p0.z);
	return fabs(d) <= SHAPE_SELF_EPS * (shape_maxabs(o) + shape_maxabs(p0));
}

/* Real roots of a t² + 2 b t + c = 0 in increasing order; returns how many
 * (0, 1 when a = 0, else 2; a double root is reported twice so that crossing
 * parity survives tangent rays). The product form avoids the cancellation
 * of the textbook formula. */
static inline int shape_quadratic(double a, double b, double c, double *t0, double *t1)
{
	if (a == 0) {
		if (b == 0) return 0;
		*t0 = *t1 = -0.5 * c / b;
		return 1;
	}
	double disc = b * b - a * c;
	if (disc < 0) return 0;
	double q = -(b + copysign(sqrt(disc), b));
	double r0, r1;
	if (q == 0) { r0 = r1 = 0; }
	else { r0 = q / a; r1 = c / q; }
	if (r0 > r1) { double tmp = r0; r0 = r1; r1 = tmp; }
	*t0 = r0;
	*t1 = r1;
	return 2;
}

/* The watertight ray/triangle test of Woop, Benthin and Wald (JCGT 2013),
 * shared by triangle.c and mesh.c: edges shared by two triangles are never
 * missed by both, so meshes have no pinholes. Set up once per ray. */
typedef struct { Vec3 o; int kx, ky, kz; double sx, sy, sz; } TriRay;
void triangle_ray_setup(TriRay *tr, const Ray *r);
/* On a hit: *t along the ray and b[0..2] the barycentric weights of p0..p2. */
bool triangle_ray_hit(const TriRay *tr, Vec3 p0, Vec3 p1, Vec3 p2, double *t, double b[3]);

/* height_field { ... [water_level L] [smooth] }: w x h 16-bit heights,
 * row z = 0 first (the image's bottom row), in POV-Ray's unit box (x, z
 * 0..1, y = height / 65536). water_level L (0..1) cuts away what lies
 * below L. A grid of fewer than 2 rows or columns has no cells and is
 * never hit (POV-Ray draws nothing either). */
Object *hfield_new(Scene *s, int w, int h, const uint16_t *heights, double water_level,
                   bool smooth);

/* isosurface { function { F } ... }: the surface F = threshold inside the
 * container (a box lo..hi, or a sphere), solid where F < threshold
 * (isosurface.c). fn takes x, y, z and lives at least as long as the scene. */
struct FnProg;
typedef struct {
	bool sphere;                   /* container: sphere (centre, radius) or box (lo, hi) */
	Vec3 lo, hi, centre;
	double radius;
	double threshold, accuracy, max_gradient;
	bool eval;                     /* evaluate P0, P1, P2 */
	double eval_param[3];
	bool closed;                   /* false: `open` */
	int max_trace;                 /* 1..10 */
	SrcLoc loc;                    /* where the max_gradient report points */
} IsoParams;
Object *isosurface_new(Scene *s, const struct FnProg *fn, const IsoParams *prm);
/* parametric { function { X } function { Y } function { Z } <u1,v1>, <u2,v2> ... }:
 * the surface (X, Y, Z)(u, v) over the rectangle (either corner order), found
 * inside the container (default box <-1,-1,-1>, <1,1,1>); accuracy 0.001 and
 * max_gradient 1 by default; precompute_flags bits 1, 2, 4 for x, y, z
 * (parametric.c). Each fn takes u, v as x, y. */
typedef struct {
	const struct FnProg *fn[3];
	double u1, v1, u2, v2;
	bool sphere;
	Vec3 lo, hi, centre;
	double radius;
	double accuracy, max_gradient;
	int precompute_depth, precompute_flags;
} ParametricSpec;
Object *parametric_new(Scene *s, const ParametricSpec *spec);

/* After the render: POV-Ray's "max_gradient too low / too high" report for
 * each isosurface of the scene whose gradient was misjudged. */
void isosurface_report(const Scene *s, void (*warn)(SrcLoc at, const char *msg));

#endif
