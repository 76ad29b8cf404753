/* mesh.c: mesh { triangle {...} smooth_triangle {...} ... [inside_vector V] },
 * many triangles that act as one object.
 *
 * The triangles sit under their own bounding volume hierarchy: a flat array
 * of nodes in depth-first order (the left child follows its parent, the
 * right child's index is stored), built by splitting at the median centroid
 * along the widest axis, and walked nearest child first with a small
 * explicit stack, so that a caller asking for one crossing gets a true
 * nearest-hit search (the cut shrinks as soon as its slots are full). The
 * ray/triangle test is the watertight one from triangle.c, so rays never
 * slip through the edges between neighbouring triangles.
 *
 * A mesh is a solid only when it has an inside_vector: then a point is
 * inside when a ray from it along that vector crosses the mesh an odd
 * number of times (POV-Ray's rule; the mesh should be closed). We take the
 * vector in the mesh's local space, so it turns with the mesh; POV-Ray
 * keeps it in world space, which for a closed mesh gives the same answer.
 * Each triangle may carry its own texture, handed to the tracer through the
 * hit_texture hook, or three (one per vertex, mesh2's face_indices with
 * three texture indices or a triangle's texture_list), which the tracer
 * blends by the hit's barycentric weights (hit_weights), as POV-Ray's
 * Determine_Textures does. Per-vertex uv coordinates (uv_vectors) are
 * interpolated the same way (hit_uv). Both live in a side table of
 * "extras", so a plain mesh pays four bytes a triangle for them.
 *
 * Corners and vertex normals are indices into tables of distinct points
 * and unit normals, as POV-Ray keeps them: the builder hashes each point
 * and normal it is given (by its bits), so a mesh2's shared vertices and
 * a mesh's repeated corners are stored once. A triangle then takes 64
 * bytes instead of six vectors' 184, and the tables a few dozen bytes a
 * vertex.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "geometry/shapes.h"
#include "base/stats.h"
#include "base/diag.h"

typedef struct {
	int v[3];            /* corners: indices into the point table */
	int n[3];            /* vertex normals (smooth only): into the normal table */
	Vec3 fn;
	int tex;             /* index into Mesh.texs, -1 = the object's texture */
	int extra;           /* index into the extras, -1 = none */
	int given;           /* its place in the scene's order (leaf order moves it) */
	bool smooth;
} MeshTri;

/* What only some triangles have: uv per vertex and a texture per vertex. */
typedef struct {
	float uv[3][2];
	int tex[3];          /* indices into Mesh.texs; tex[0] < 0: one texture only */
} MeshExtra;

typedef struct {
	Vec3 lo, hi;
	int start, count;    /* count > 0: a leaf over order[start .. start+count) */
	int right;           /* inner node: index of the right child */
} Node;

/* Triangles live in fixed-size chunks from the scene arena, so building a
 * mesh needs no malloc'ed scratch that a parse error (which unwinds past
 * mesh_end) would leak. mesh_end then permutes them in place into leaf
 * order, so a leaf's triangles sit together in memory. */
#define CHUNK_BITS 10
#define CHUNK (1 << CHUNK_BITS)
typedef struct TriChunk { struct TriChunk *next; MeshTri t[CHUNK]; } TriChunk;
typedef struct ExtraChunk { struct ExtraChunk *next; MeshExtra e[CHUNK]; } ExtraChunk;

/* A table of distinct vectors (a mesh's points, or its unit normals): in
 * chunks, so that it grows without moving, with an open-addressing hash
 * over the vectors' bits that finds a repeated one (the hash dies with the
 * builder; its outgrown arrays stay in the arena, at most as much again). */
typedef struct {
	Vec3 **chunks;       /* vector k is chunks[k / CHUNK][k % CHUNK] */
	int n, capchunks;
	int *hash;           /* -1 = empty */
	size_t hmask;
} VecTable;

typedef struct {
	MeshTri **chunks;    /* triangle k is chunks[k / CHUNK][k % CHUNK], in leaf order */
	int ntris;
	Vec3 **pts, **nrm;   /* the point and normal tables' chunks */
	MeshExtra **extras;  /* extra k is extras[k / CHUNK][k % CHUNK] */
	int nextras;
	const TextureStack **texs;   /* distinct per-triangle textures */
	int ntexs;
	Node *nodes;
	int nnodes;
	bool has_inside;
	Vec3 inside_dir;
	double size;
	Vec3 lo, hi;
	int *given_at;       /* mesh_camera: the leaf position of given face i */
} Mesh;

struct MeshBuilder {
	Scene *scene;
	VecTable pts, nrm;
	TriChunk *head, *tail;
	int n;
	ExtraChunk *ehead, *etail;
	int nextras;
	const TextureStack **texs;
	int ntexs, captexs;
	int degenerate;
	bool has_inside;
	Vec3 inside_dir;
};

#ifndef LEAF_MAX
#define LEAF_MAX 4
#endif
#define STACK_MAX 64

static MeshTri *tri_at(const Mesh *m, int k)
{
	return &m->chunks[k >> CHUNK_BITS][k & (CHUNK - 1)];
}

static Vec3 pt(const Mesh *m, int k)
{
	return m->pts[k >> CHUNK_BITS][k & (CHUNK - 1)];
}

/* Triangle t's corner i and vertex normal i. */
static Vec3 corner(const Mesh *m, const MeshTri *t, int i)
{
	return pt(m, t->v[i]);
}

static Vec3 vnormal(const Mesh *m, const MeshTri *t, int i)
{
	int k = t->n[i];
	return m->nrm[k >> CHUNK_BITS][k & (CHUNK - 1)];
}

static Vec3 vt_at(const VecTable *vt, int k)
{
	return vt->chunks[k >> CHUNK_BITS][k & (CHUNK - 1)];
}

static size_t vec_hash(Vec3 v)
{
	uint64_t b[3];
	memcpy(b, &v, sizeof b);
	uint64_t h = b[0] * 0x9e3779b97f4a7c15ULL;
	h = (h ^ (h >> 29) ^ b[1]) * 0xbf58476d1ce4e5b9ULL;
	h = (h ^ (h >> 31) ^ b[2]) * 0x94d049bb133111ebULL;
	return (size_t)(h ^ (h >> 32));
}

static bool same_bits(Vec3 a, Vec3 b)
{
	return memcmp(&a, &b, sizeof a) == 0;
}

static void vt_rehash(Arena *a, VecTable *vt, size_t cap)
{
	vt->hash = arena_alloc(a, sizeof *vt->hash * cap);
	memset(vt->hash, 0xff, sizeof *vt->hash * cap);
	vt->hmask = cap - 1;
	for (int k = 0; k < vt->n; k++) {
		size_t i = vec_hash(vt_at(vt, k)) & vt->hmask;
		while (vt->hash[i] >= 0)
			i = (i + 1) & vt->hmask;
		vt->hash[i] = k;
	}
}

/* The index of v in the table, added if it is not there yet. */
static int vt_index(Arena *a, VecTable *vt, Vec3 v)
{
	if (!vt->hash || (size_t)vt->n * 2 >= vt->hmask + 1)
		vt_rehash(a, vt, vt->hash ? 2 * (vt->hmask + 1) : 1024);
	size_t i = vec_hash(v) & vt->hmask;
	for (; vt->hash[i] >= 0; i = (i + 1) & vt->hmask)
		if (same_bits(vt_at(vt, vt->hash[i]), v))
			return vt->hash[i];
	if ((vt->n & (CHUNK - 1)) == 0) {
		int c = vt->n >> CHUNK_BITS;
		if (c == vt->capchunks) {
			int cap = vt->capchunks ? 2 * vt->capchunks : 16;
			Vec3 **nc = arena_alloc(a, sizeof *nc * (size_t)cap);
			for (int k = 0; k < vt->capchunks; k++) nc[k] = vt->chunks[k];
			vt->chunks = nc;
			vt->capchunks = cap;
		}
		vt->chunks[c] = arena_alloc(a, sizeof(Vec3) * CHUNK);
	}
	vt->chunks[vt->n >> CHUNK_BITS][vt->n & (CHUNK - 1)] = v;
	vt->hash[i] = vt->n;
	return vt->n++;
}

static const MeshExtra *extra_of(const Mesh *m, const MeshTri *t)
{
	return t->extra < 0 ? NULL : &m->extras[t->extra >> CHUNK_BITS][t->extra & (CHUNK - 1)];
}

MeshBuilder *mesh_begin(Scene *s)
{
	MeshBuilder *mb = arena_alloc(&s->arena, sizeof *mb);
	mb->scene = s;
	return mb;
}

/* Triangles usually come in runs with the same texture, so the last one is
 * checked first. */
static int tex_index(MeshBuilder *mb, const TextureStack *tex)
{
	for (int i = mb->ntexs - 1; i >= 0; i--)
		if (mb->texs[i] == tex) return i;
	if (mb->ntexs == mb->captexs) {
		/* the old table stays in the arena; textures are few */
		int cap = mb->captexs ? 2 * mb->captexs : 8;
		const TextureStack **t = arena_alloc(&mb->scene->arena, sizeof *t * (size_t)cap);
		for (int i = 0; i < mb->ntexs; i++) t[i] = mb->texs[i];
		mb->texs = t;
		mb->captexs = cap;
	}
	mb->texs[mb->ntexs] = tex;
	return mb->ntexs++;
}

void mesh_add_face(MeshBuilder *mb, const MeshFace *f)
{
	const Vec3 *p = f->p, *n = f->n;
	/* POV-Ray's face normal for mesh triangles, (P3-P1) x (P2-P1) */
	Vec3 fn = v3cross(v3sub(p[2], p[0]), v3sub(p[1], p[0]));
	double l = v3len(fn);
	if (!(l > 0)) {
		mb->degenerate++;
		return;
	}
	/* POV-Ray's mesh parser drops a smooth triangle with a zero normal
	 * outright, and flattens one whose three normals agree */
	Vec3 un[3];
	bool smooth = n != NULL;
	if (n) {
		for (int i = 0; i < 3; i++) {
			double nl = v3len(n[i]);
			if (!(nl > 0)) {
				mb->degenerate++;
				return;
			}
			un[i] = v3scale(n[i], 1.0 / nl);
		}
		Vec3 d1 = v3sub(un[0], un[1]), d2 = v3sub(un[0], un[2]);
		smooth = v3dot(d1, d1) > 1e-10 || v3dot(d2, d2) > 1e-10;
	}
	if ((mb->n & (CHUNK - 1)) == 0) {
		TriChunk *c = arena_alloc(&mb->scene->arena, sizeof *c);
		if (mb->tail) mb->tail->next = c;
		else mb->head = c;
		mb->tail = c;
	}
	MeshTri *t = &mb->tail->t[mb->n & (CHUNK - 1)];
	t->given = mb->n++;
	Arena *a = &mb->scene->arena;
	for (int i = 0; i < 3; i++) t->v[i] = vt_index(a, &mb->pts, p[i]);
	t->fn = v3scale(fn, 1.0 / l);
	t->tex = f->tex[0] ? tex_index(mb, f->tex[0]) : -1;
	t->smooth = smooth;
	for (int i = 0; i < 3; i++) t->n[i] = smooth ? vt_index(a, &mb->nrm, un[i]) : -1;
	t->extra = -1;
	bool uv = f->uv && (f->uv[0][0] != 0 || f->uv[0][1] != 0 || f->uv[1][0] != 0 || f->uv[1][1] != 0 ||
	                    f->uv[2][0] != 0 || f->uv[2][1] != 0);
	bool three = f->tex[0] && f->tex[1] && f->tex[2];
	if (!uv && !three)
		return;
	if ((mb->nextras & (CHUNK - 1)) == 0) {
		ExtraChunk *c = arena_alloc(&mb->scene->arena, sizeof *c);
		if (mb->etail) mb->etail->next = c;
		else mb->ehead = c;
		mb->etail = c;
	}
	MeshExtra *e = &mb->etail->e[mb->nextras & (CHUNK - 1)];
	t->extra = mb->nextras++;
	for (int i = 0; i < 3; i++) {
		e->uv[i][0] = uv ? (float)f->uv[i][0] : 0;
		e->uv[i][1] = uv ? (float)f->uv[i][1] : 0;
		e->tex[i] = three ? tex_index(mb, f->tex[i]) : -1;
	}
}

void mesh_add(MeshBuilder *mb, const Vec3 p[3], const Vec3 *n, const TextureStack *tex)
{
	MeshFace f = {.n = n, .tex = {tex, NULL, NULL}};
	for (int i = 0; i < 3; i++) f.p[i] = p[i];
	mesh_add_face(mb, &f);
}

void mesh_inside_vector(MeshBuilder *mb, Vec3 v)
{
	if (v3dot(v, v) > 0) {
		mb->has_inside = true;
		mb->inside_dir = v3norm(v);
	}
}

static Vec3 tri_lo(const Mesh *m, const MeshTri *t)
{
	Vec3 a = corner(m, t, 0), b = corner(m, t, 1), c = corner(m, t, 2);
	return v3(fmin(a.x, fmin(b.x, c.x)), fmin(a.y, fmin(b.y, c.y)), fmin(a.z, fmin(b.z, c.z)));
}

static Vec3 tri_hi(const Mesh *m, const MeshTri *t)
{
	Vec3 a = corner(m, t, 0), b = corner(m, t, 1), c = corner(m, t, 2);
	return v3(fmax(a.x, fmax(b.x, c.x)), fmax(a.y, fmax(b.y, c.y)), fmax(a.z, fmax(b.z, c.z)));
}

typedef struct { Vec3 lo, hi, c; int idx; } BuildItem;

static double centre_on(const BuildItem *it, int axis)
{
	return axis == 0 ? it->c.x : axis == 1 ? it->c.y : it->c.z;
}

/* Reorders items so that items[k] is the one a full sort on `axis` would
 * put there, with nothing greater before it and nothing smaller after it
 * (quickselect: linear on average, which keeps the build O(n log n)). */
static void select_nth(BuildItem *items, int n, int k, int axis)
{
	int lo = 0, hi = n - 1;
	while (lo < hi) {
		double pivot = centre_on(&items[lo + (hi - lo) / 2], axis);
		int i = lo, j = hi;
		while (i <= j) {
			while (centre_on(&items[i], axis) < pivot) i++;
			while (centre_on(&items[j], axis) > pivot) j--;
			if (i <= j) {
				BuildItem t = items[i];
				items[i] = items[j];
				items[j] = t;
				i++;
				j--;
			}
		}
		if (k <= j) hi = j;
		else if (k >= i) lo = i;
		else return;
	}
}

/* How many nodes build makes at most over n items at this depth. */
static int node_bound(int n, int depth)
{
	if (n <= LEAF_MAX || depth >= STACK_MAX - 2)
		return 1;
	return 1 + node_bound(n / 2, depth + 1) + node_bound(n - n / 2, depth + 1);
}

/* Builds the subtree over items[0..n) at nodes[*nn]; returns its index. */
static int build(BuildItem *items, int n, int offset, Node *nodes, int *nn, int depth)
{
	int me = (*nn)++;
	Node *nd = &nodes[me];
	Vec3 lo = items[0].lo, hi = items[0].hi, clo = items[0].c, chi = items[0].c;
	for (int i = 1; i < n; i++) {
		lo = v3(fmin(lo.x, items[i].lo.x), fmin(lo.y, items[i].lo.y), fmin(lo.z, items[i].lo.z));
		hi = v3(fmax(hi.x, items[i].hi.x), fmax(hi.y, items[i].hi.y), fmax(hi.z, items[i].hi.z));
		clo = v3(fmin(clo.x, items[i].c.x), fmin(clo.y, items[i].c.y), fmin(clo.z, items[i].c.z));
		chi = v3(fmax(chi.x, items[i].c.x), fmax(chi.y, items[i].c.y), fmax(chi.z, items[i].c.z));
	}
	nd->lo = lo;
	nd->hi = hi;
	Vec3 ext = v3sub(chi, clo);
	/* depth is bounded so the traversal stack cannot overflow */
	if (n <= LEAF_MAX || depth >= STACK_MAX - 2 || (ext.x == 0 && ext.y == 0 && ext.z == 0)) {
		nd->start = offset;
		nd->count = n;
		nd->right = -1;
		return me;
	}
	int axis = ext.x >= ext.y ? (ext.x >= ext.z ? 0 : 2) : (ext.y >= ext.z ? 1 : 2);
	int half = n / 2;
	select_nth(items, n, half, axis);
	nd->count = 0;
	build(items, half, offset, nodes, nn, depth + 1);
	int r = build(items + half, n - half, offset + half, nodes, nn, depth + 1);
	nodes[me].right = r;
	return me;
}

/* Ray against a node's box over [0, tmax]; *tnear gets the entry distance. */
static bool slab(const Node *nd, Vec3 o, Vec3 inv, double tmax, double *tnear)
{
	double t0 = 0, t1 = tmax;
	double a, b;
	a = (nd->lo.x - o.x) * inv.x; b = (nd->hi.x - o.x) * inv.x;
	if (a > b) { double t = a; a = b; b = t; }
	if (a > t0) t0 = a;
	if (b < t1) t1 = b;
	a = (nd->lo.y - o.y) * inv.y; b = (nd->hi.y - o.y) * inv.y;
	if (a > b) { double t = a; a = b; b = t; }
	if (a > t0) t0 = a;
	if (b < t1) t1 = b;
	a = (nd->lo.z - o.z) * inv.z; b = (nd->hi.z - o.z) * inv.z;
	if (a > b) { double t = a; a = b; b = t; }
	if (a > t0) t0 = a;
	if (b < t1) t1 = b;
	*tnear = t0;
	/* pbrt's guard: grow the far end by a few ulps so rounding in the
	 * slab distances never culls a box the ray grazes */
	return t0 <= t1 * (1 + 8e-16);
}

/* Walks the tree; with out == NULL only counts crossings (inside test). */
static int walk(const Mesh *m, const Object *o, const Ray *r, double lim, double tmax,
                Isect *out, int max)
{
	TriRay tr;
	triangle_ray_setup(&tr, r);
	Vec3 inv = v3(1.0 / r->d.x, 1.0 / r->d.y, 1.0 / r->d.z);
	int stack[STACK_MAX], sp = 0, n = 0;
	double entry[STACK_MAX];      /* each stacked node's entry distance */
	if (m->nnodes == 0) return 0;
	double tcut = tmax, tn;
	if (!slab(&m->nodes[0], r->o, inv, tcut, &tn)) return 0;
	stack[sp] = 0;
	entry[sp++] = tn;
	while (sp > 0) {
		sp--;
		if (entry[sp] > tcut) continue;   /* the cut moved past it meanwhile */
		const Node *nd = &m->nodes[stack[sp]];
		if (nd->count == 0) {
			/* children nearest first, so that once the caller's slots are
			 * full the shrinking cut prunes the far side */
			int l = (int)(nd - m->nodes) + 1, rc = nd->right;
			double tl, tr2;
			bool hl = slab(&m->nodes[l], r->o, inv, tcut, &tl);
			bool hr = slab(&m->nodes[rc], r->o, inv, tcut, &tr2);
			if (hl && hr) {
				bool lnear = tl <= tr2;
				stack[sp] = lnear ? rc : l;        /* the far one first */
				entry[sp++] = lnear ? tr2 : tl;
				stack[sp] = lnear ? l : rc;
				entry[sp++] = lnear ? tl : tr2;
			} else if (hl) {
				stack[sp] = l;
				entry[sp++] = tl;
			} else if (hr) {
				stack[sp] = rc;
				entry[sp++] = tr2;
			}
			continue;
		}
		for (int i = nd->start; i < nd->start + nd->count; i++) {
			const MeshTri *t = tri_at(m, i);
			double th, b[3];
			Vec3 p0 = corner(m, t, 0), p1 = corner(m, t, 1), p2 = corner(m, t, 2);
			if (!triangle_ray_hit(&tr, p0, p1, p2, &th, b)) continue;
			if (!(th > lim && th < tcut)) continue;
			if (shape_starts_on_plane(r->o, t->fn, p0)) continue;
			if (!out) { n++; continue; }
			Isect *h = isect_slot(out, &n, max, th);
			if (!h) continue;
			h->t = th;
			h->obj = o;
			h->part = i;
			h->p_local = v3add(v3add(v3scale(p0, b[0]), v3scale(p1, b[1])), v3scale(p2, b[2]));
			if (n == max) {
				double far = out[0].t;
				for (int k = 1; k < n; k++) far = fmax(far, out[k].t);
				tcut = far;
			}
		}
	}
	return n;
}

static int mesh_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                          Isect *out, int max, struct Stats *st)
{
	(void)st;
	const Mesh *m = o->data;
	if (max < 1) return 0;
	double lim = fmax(tmin, shape_self_t(r, m->size));
	return walk(m, o, r, lim, tmax, out, max);
}

/* The hit's barycentric weights on the triangle c, from the local point. */
static void bary(const Vec3 c[3], Vec3 p, double w[3])
{
	Vec3 v0 = v3sub(c[1], c[0]), v1 = v3sub(c[2], c[0]);
	Vec3 v2 = v3sub(p, c[0]);
	double d00 = v3dot(v0, v0), d01 = v3dot(v0, v1), d11 = v3dot(v1, v1);
	double d20 = v3dot(v2, v0), d21 = v3dot(v2, v1);
	double den = d00 * d11 - d01 * d01;
	w[1] = (d11 * d20 - d01 * d21) / den;
	w[2] = (d00 * d21 - d01 * d20) / den;
	w[0] = 1 - w[1] - w[2];
}

/* The vertex normals n blended by the barycentric weights of p, unit; fn
 * where they cancel. */
static Vec3 smooth_at(const Vec3 n[3], Vec3 fn, const double b[3])
{
	Vec3 r = v3add(v3add(v3scale(n[0], b[0]), v3scale(n[1], b[1])), v3scale(n[2], b[2]));
	double l = v3len(r);
	return l > 0 ? v3scale(r, 1.0 / l) : fn;
}

static Vec3 mesh_normal(const Object *o, const Isect *h)
{
	const Mesh *m = o->data;
	const MeshTri *t = tri_at(m, h->part);
	if (!t->smooth) return t->fn;
	Vec3 c[3] = {corner(m, t, 0), corner(m, t, 1), corner(m, t, 2)};
	Vec3 n[3] = {vnormal(m, t, 0), vnormal(m, t, 1), vnormal(m, t, 2)};
	double b[3];
	bary(c, h->p_local, b);
	return smooth_at(n, t->fn, b);
}

/* POV-Ray's weight of vertex a at p (Calculate_Smooth_T): one minus how far
 * p lies along the line from a through p to the opposite edge b-c. The same
 * as the barycentric weight, except in its fallbacks: each 2-D determinant
 * whose square is below 1e-10 is passed over, and when all are, the weight
 * is 1 (so tiny triangles blend their textures equally). */
static double vertex_weight(Vec3 p, Vec3 a, Vec3 b, Vec3 c)
{
	const double eps = 1e-10;
	Vec3 ap = v3sub(p, a), cb = v3sub(b, c), ab = v3sub(b, a);
	double dxy = ap.x * cb.y - ap.y * cb.x;
	double dxz = ap.x * cb.z - ap.z * cb.x;
	double dyz = ap.y * cb.z - ap.z * cb.y;
	double s;
	if (dxy * dxy >= eps)
		s = (ap.x * ab.y - ap.y * ab.x) / dxy;
	else if (dxz * dxz >= eps)
		s = (ap.x * ab.z - ap.z * ab.x) / dxz;
	else if (dyz * dyz >= eps)
		s = (ap.y * ab.z - ap.z * ab.y) / dyz;
	else
		return 1;
	/* q: where the line a->p meets the edge; t = |ap| / |aq| along one axis */
	Vec3 aq = v3sub(v3add(b, v3scale(v3sub(c, b), s)), a);
	double t;
	if (aq.x * aq.x >= eps) t = ap.x / aq.x;
	else if (aq.y * aq.y >= eps) t = ap.y / aq.y;
	else if (aq.z * aq.z >= eps) t = ap.z / aq.z;
	else t = 0;
	return 1 - t;
}

static int mesh_hit_weights(const Object *o, const Isect *h, const TextureStack **tex, double *w,
                            int max)
{
	const Mesh *m = o->data;
	if (h->part < 0 || h->part >= m->ntris || max < 3) return 0;
	const MeshTri *t = tri_at(m, h->part);
	const MeshExtra *e = extra_of(m, t);
	if (!e || e->tex[0] < 0) return 0;
	Vec3 p = h->p_local;
	Vec3 c0 = corner(m, t, 0), c1 = corner(m, t, 1), c2 = corner(m, t, 2);
	w[0] = vertex_weight(p, c0, c1, c2);
	w[1] = vertex_weight(p, c1, c2, c0);
	w[2] = vertex_weight(p, c2, c0, c1);
	double sum = w[0] + w[1] + w[2];
	for (int i = 0; i < 3; i++) {
		w[i] /= sum;
		tex[i] = m->texs[e->tex[i]];
	}
	return 3;
}

/* The uv coordinates of a hit: the vertices' uv_vectors, blended by the
 * barycentric weights (POV-Ray's Mesh::UVCoord); (0, 0) where the triangle
 * has none, as POV-Ray's default uv vectors are. */
static bool mesh_hit_uv(const Object *o, const Isect *h, double uv[2])
{
	const Mesh *m = o->data;
	uv[0] = uv[1] = 0;
	if (h->part < 0 || h->part >= m->ntris) return true;
	const MeshTri *t = tri_at(m, h->part);
	const MeshExtra *e = extra_of(m, t);
	if (!e) return true;
	Vec3 c[3] = {corner(m, t, 0), corner(m, t, 1), corner(m, t, 2)};
	double b[3];
	bary(c, h->p_local, b);
	for (int i = 0; i < 3; i++) {
		uv[0] += b[i] * e->uv[i][0];
		uv[1] += b[i] * e->uv[i][1];
	}
	return true;
}

static bool mesh_inside(const Object *o, Vec3 p)
{
	const Mesh *m = o->data;
	if (!m->has_inside) return false;
	Ray r = {p, m->inside_dir};
	return (walk(m, o, &r, shape_self_t(&r, m->size), INFINITY, NULL, 0) & 1) != 0;
}

static bool mesh_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const Mesh *m = o->data;
	/* an empty mesh keeps its zero box: it bounds nothing, which is true */
	*lo = m->lo;
	*hi = m->hi;
	return true;
}

static const TextureStack *mesh_hit_texture(const Object *o, const Isect *h)
{
	const Mesh *m = o->data;
	if (h->part < 0 || h->part >= m->ntris) return NULL;
	const MeshTri *t = tri_at(m, h->part);
	const MeshExtra *e = extra_of(m, t);
	if (e && e->tex[0] >= 0) {
		/* what shadow rays see of a three-texture triangle: the vertex
		 * texture that weighs most at the hit (shading blends all three) */
		const TextureStack *tx[3];
		double w[3];
		mesh_hit_weights(o, h, tx, w, 3);
		int best = w[1] > w[0] ? (w[2] > w[1] ? 2 : 1) : (w[2] > w[0] ? 2 : 0);
		return tx[best];
	}
	return t->tex < 0 ? NULL : m->texs[t->tex];
}

/* Per-triangle textures move with the mesh. The mesh data may be shared
 * with copies of the object (object_copy), so the transformed textures go
 * into a fresh table on a fresh Mesh header; triangles and tree stay shared. */
static void mesh_transform(Scene *s, Object *o, const Transform *t)
{
	const Mesh *old = o->data;
	/* with uv_mapping the triangles' textures stay in uv space (POV-Ray's
	 * Mesh::Transform) */
	if (old->ntexs == 0 || o->uv_mapping) return;
	Mesh *m = arena_dup(&s->arena, old, sizeof *old);
	const TextureStack **texs = arena_alloc(&s->arena, sizeof *texs * (size_t)old->ntexs);
	for (int i = 0; i < old->ntexs; i++) {
		const TextureStack *src = old->texs[i];
		TextureStack *ts = arena_dup(&s->arena, src, sizeof *src);
		if (src->nlayers) {
			ts->layers = arena_alloc(&s->arena, sizeof *ts->layers * (size_t)src->nlayers);
			for (int k = 0; k < src->nlayers; k++) {
				Texture *tx = arena_dup(&s->arena, src->layers[k], sizeof *tx);
				if (tx->pigment) {
					tx->pigment = arena_dup(&s->arena, tx->pigment, sizeof *tx->pigment);
					pigment_transform(s, tx->pigment, t);
				}
				if (tx->normal) {
					tx->normal = arena_dup(&s->arena, tx->normal, sizeof *tx->normal);
					normal_transform(s, tx->normal, t);
				}
				if (tx->pattern) {
					tx->pattern = arena_dup(&s->arena, tx->pattern, sizeof *tx->pattern);
					pigment_transform(s, tx->pattern, t);
				}
				ts->layers[k] = tx;
			}
		}
		texs[i] = ts;
	}
	m->texs = texs;
	o->data = m;
}

static int mesh_own_textures(const Object *o, const TextureStack *const **out)
{
	const Mesh *m = o->data;
	*out = m->texs;
	return m->ntexs;
}

static const ShapeOps mesh_ops = {
	.kind = SHAPE_MESH,
	.intersect = mesh_intersect,
	.normal = mesh_normal,
	.inside = mesh_inside,
	.bounds = mesh_bounds,
	.hit_texture = mesh_hit_texture,
	.hit_weights = mesh_hit_weights,
	.hit_uv = mesh_hit_uv,
	.own_textures = mesh_own_textures,
	.transform = mesh_transform,
};

Object *mesh_end(MeshBuilder *mb, int *ndegenerate)
{
	Scene *s = mb->scene;
	Mesh *m = arena_alloc(&s->arena, sizeof *m);
	int n = mb->n;
	m->ntris = n;
	m->has_inside = mb->has_inside;
	m->inside_dir = mb->inside_dir;
	if (ndegenerate) *ndegenerate = mb->degenerate;
	m->ntexs = mb->ntexs;
	m->texs = mb->texs;
	m->pts = mb->pts.chunks;
	m->nrm = mb->nrm.chunks;
	int nchunks = (n + CHUNK - 1) / CHUNK;
	m->chunks = arena_alloc(&s->arena, sizeof *m->chunks * (size_t)(nchunks > 0 ? nchunks : 1));
	int ci = 0;
	for (TriChunk *c = mb->head; c; c = c->next) m->chunks[ci++] = c->t;
	m->nextras = mb->nextras;
	if (mb->nextras) {
		m->extras = arena_alloc(&s->arena, sizeof *m->extras * (size_t)((mb->nextras + CHUNK - 1) / CHUNK));
		int ei = 0;
		for (ExtraChunk *c = mb->ehead; c; c = c->next) m->extras[ei++] = c->e;
	}
	if (n > 0) {
		/* build scratch: malloc'ed, so nothing between here and the frees
		 * may raise a parse error (the nodes' arena copy is tried, not
		 * demanded) */
		/* the tree goes straight into the arena, sized by the splits
		 * build will make (it may stop early and use fewer) */
		int maxnodes = node_bound(n, 0);
		m->nodes = arena_try_alloc(&s->arena, sizeof *m->nodes * (size_t)maxnodes);
		BuildItem *items = m->nodes ? malloc(sizeof *items * (size_t)n) : NULL;
		int *perm = items ? malloc(sizeof *perm * (size_t)n) : NULL;
		if (!perm) {
			free(items);
			diag_fatal("out of memory building a mesh");
		}
		Node *nodes = m->nodes;
		for (int i = 0; i < n; i++) {
			items[i].lo = tri_lo(m, tri_at(m, i));
			items[i].hi = tri_hi(m, tri_at(m, i));
			items[i].c = v3scale(v3add(items[i].lo, items[i].hi), 0.5);
			items[i].idx = i;
		}
		int nn = 0;
		build(items, n, 0, nodes, &nn, 0);
		/* position j of the leaf order takes triangle perm[j]: follow each
		 * cycle of the permutation once, marking done slots with -1 */
		for (int i = 0; i < n; i++) perm[i] = items[i].idx;
		for (int j = 0; j < n; j++) {
			if (perm[j] < 0 || perm[j] == j) continue;
			MeshTri first = *tri_at(m, j);
			int k = j;
			while (perm[k] != j) {
				int from = perm[k];
				*tri_at(m, k) = *tri_at(m, from);
				perm[k] = -1;
				k = from;
			}
			*tri_at(m, k) = first;
			perm[k] = -1;
		}
		m->nnodes = nn;
		free(items);
		free(perm);
		m->size = fmax(shape_maxabs(m->nodes[0].lo), shape_maxabs(m->nodes[0].hi));
		/* the same whisker as single triangles, for flat meshes */
		double pad = 1e-9 * m->size;
		for (int i = 0; i < nn; i++) {
			m->nodes[i].lo = v3(m->nodes[i].lo.x - pad, m->nodes[i].lo.y - pad, m->nodes[i].lo.z - pad);
			m->nodes[i].hi = v3(m->nodes[i].hi.x + pad, m->nodes[i].hi.y + pad, m->nodes[i].hi.z + pad);
		}
		m->lo = m->nodes[0].lo;
		m->hi = m->nodes[0].hi;
	}
	Object *o = arena_alloc(&s->arena, sizeof *o);
	o->ops = &mesh_ops;
	o->data = m;
	return o;
}

int mesh_triangle_count(const Object *o)
{
	const Mesh *m = o->data;
	return m->ntris;
}

bool object_is_mesh(const Object *o)
{
	return o->ops == &mesh_ops;
}

int mesh_index_faces(Scene *s, const Object *o)
{
	Mesh *m = o->data;
	if (!m->given_at && m->ntris > 0) {
		int *at = arena_alloc(&s->arena, sizeof *at * (size_t)m->ntris);
		for (int k = 0; k < m->ntris; k++)
			at[tri_at(m, k)->given] = k;
		m->given_at = at;
	}
	return m->ntris;
}

void mesh_face_at(const Object *o, int i, MeshFaceView *f)
{
	const Mesh *m = o->data;
	const MeshTri *t = tri_at(m, m->given_at[i]);
	const MeshExtra *e = extra_of(m, t);
	for (int k = 0; k < 3; k++) {
		f->p[k] = corner(m, t, k);
		f->n[k] = t->smooth ? vnormal(m, t, k) : t->fn;
		f->uv[k][0] = e ? e->uv[k][0] : 0;
		f->uv[k][1] = e ? e->uv[k][1] : 0;
	}
	f->fn = t->fn;
	f->smooth = t->smooth;
}

Vec3 mesh_face_smooth_normal(const MeshFaceView *f, Vec3 p)
{
	if (!f->smooth)
		return f->fn;
	double b[3];
	bary(f->p, p, b);
	return smooth_at(f->n, f->fn, b);
}
