/* text.c: text { ttf "font.ttf" "string" thickness, offset }.
 *
 * A string becomes a union of glyphs, one primitive per character, each a
 * TrueType outline extruded from z = 0 to z = thickness, in em units (one
 * unit is the font's units-per-em, so capitals are about 0.7 high). The
 * outline comes from FreeType in raw font units (no scaling, no hinting);
 * the layout (which glyph, where it starts, how far the next one moves, and
 * the kerning) is POV-Ray 3.7's own, read from the font's cmap, hmtx and
 * kern tables as POV-Ray reads them, quirks included: the first glyph is
 * shifted so that its left edge sits at x = 0, the others start at the pen
 * position plus their left side bearing, kerning pairs match the previous
 * glyph with the current one's metrics glyph, and the offset vector is added
 * after every character.
 *
 * Each contour is walked once, as POV-Ray walks it, into a list of straight
 * and quadratic segments (two off-curve points in a row have an implied
 * on-curve point between them). A ray meets a wall where its x-y projection
 * crosses a segment (a quadratic in the segment's parameter) between the
 * caps, and a cap where the point lies inside the outline by even-odd
 * crossings of a half-line towards +x; inside() is the same test between
 * the caps. The tolerances are POV-Ray's (1e-10 on coefficients and
 * discriminants), so tangent and grazing rays are decided as POV-Ray
 * decides them.
 */
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_TRUETYPE_TABLES_H
#include FT_TRUETYPE_TAGS_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "geometry/shapes.h"
#include "base/stats.h"

#define TEXT_EPS 1e-10         /* POV-Ray's EPSILON in truetype.cpp */
#define COEFF_LIMIT 1e-20

typedef struct {
	double x0, y0, x1, y1, x2, y2;  /* p1 unused for a line */
	bool line;
} TSeg;

typedef struct {
	TSeg *seg;
	int nseg;
	/* POV-Ray's glyph header: font units, widened to the points read */
	int xmin, ymin, xmax, ymax;
	unsigned index, metrics;       /* glyph index, and the one giving hmtx */
	uint32_t c;
} Glyph;

typedef struct {
	const Glyph *g;
	double depth, upem;
	double size;                   /* the glyph's extent, for the self-hit cut */
} GlyphShape;

enum { PART_BASE, PART_CAP, PART_WALL };

/* ---- the outline tests ------------------------------------------------ */

/* Roots of x[0] s^2 + x[1] s + x[2] in [lo, hi], as POV-Ray's solve_quad
 * finds them (a discriminant below 1e-10 gives none). */
static int solve_quad(const double x[3], double r[2], double lo, double hi)
{
	double a = x[0], b = -x[1], c = x[2];
	if (fabs(a) < COEFF_LIMIT) {
		if (fabs(b) < COEFF_LIMIT)
			return 0;
		double q = c / b;
		if (q >= lo && q <= hi) {
			r[0] = q;
			return 1;
		}
		return 0;
	}
	double d = b * b - 4.0 * a * c;
	if (d < TEXT_EPS)
		return 0;
	d = sqrt(d);
	double t = 2.0 * a, q = (b + d) / t;
	int n = 0;
	if (q >= lo && q <= hi)
		r[n++] = q;
	q = (b - d) / t;
	if (q >= lo && q <= hi)
		r[n++] = q;
	return n;
}

/* Crossings of the half-line from (x, y) towards +x, odd = inside. */
static bool in_glyph(const Glyph *g, double x, double y)
{
	int crossings = 0;
	for (int i = 0; i < g->nseg; i++) {
		const TSeg *s = &g->seg[i];
		double x0 = s->x0, y0 = s->y0;
		if (s->line) {
			double x1 = s->x2, y1 = s->y2;
			if (y0 == y1 || (y0 < y) == (y1 < y))
				continue;
			bool ri = x0 > x, rj = x1 > x;
			if (ri && rj) {
				crossings++;
				continue;
			}
			if (!ri && !rj)
				continue;
			double m = (y1 - y0) / (x1 - x0);
			double b = (y1 - y) - m * (x1 - x);
			if (b / m < TEXT_EPS)
				crossings++;
			continue;
		}
		double x1 = s->x1, y1 = s->y1, x2 = s->x2, y2 = s->y2;
		if ((y0 < y && y1 < y && y2 < y) || (y0 > y && y1 > y && y2 > y))
			continue;
		double yt[3] = {y0 - 2.0 * y1 + y2, 2.0 * (y1 - y0), y0 - y}, r[2];
		int k = solve_quad(yt, r, 0.0, 1.0);
		/* a root at an end counts only if y really is between the ends
		 * there (POV-Ray's rule, so a shared end point counts once) */
		int kept = 0;
		for (int j = 0; j < k; j++) {
			if (r[j] <= TEXT_EPS) {
				if ((y <= y0 && y < y1) || (y >= y0 && y > y1))
					continue;
			} else if (r[j] >= 1.0 - TEXT_EPS) {
				if ((y < y2 && y < y1) || (y > y2 && y > y1))
					continue;
			}
			r[kept++] = r[j];
		}
		double xt2 = x0 - 2.0 * x1 + x2, xt1 = 2.0 * (x1 - x0);
		for (int j = 0; j < kept; j++)
			if ((xt2 * r[j] + xt1) * r[j] + x0 > x)
				crossings++;
	}
	return crossings & 1;
}

static void add(Isect *out, int *n, int max, const Object *o, const Ray *r, double t, int part, double u)
{
	if (*n >= max)
		return;
	out[*n].t = t;
	out[*n].obj = o;
	out[*n].p_local = v3madd(r->o, r->d, t);
	out[*n].part = part;
	out[*n].u = u;
	(*n)++;
}

static int glyph_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                           Isect *out, int max, struct Stats *st)
{
	(void)st;
	const GlyphShape *gs = o->data;
	const Glyph *g = gs->g;
	if (!g->nseg)
		return 0;
	/* POV-Ray's tolerances are absolute, on a direction that is unit in
	 * world space; a unit direction here keeps them meaning the same
	 * under any scale of the text (distances along it are taken back to
	 * the ray's parameter at the end) */
	double len = v3len(r->d);
	if (!(len > 0))
		return 0;
	Vec3 P = r->o, D = v3scale(r->d, 1 / len);
	const Ray ur = {P, D};
	double lim = fmax(tmin, shape_root_self_t(r, gs->size)) * len;
	tmax *= len;
	double depth = gs->depth;
	int n = 0;
	if (fabs(D.z) >= TEXT_EPS) {
		double t = -P.z / D.z;
		if (t > lim && t < tmax && in_glyph(g, P.x + t * D.x, P.y + t * D.y))
			add(out, &n, max, o, &ur, t, PART_BASE, 0);
		t += depth / D.z;
		if (t > lim && t < tmax && in_glyph(g, P.x + t * D.x, P.y + t * D.y))
			add(out, &n, max, o, &ur, t, PART_CAP, 0);
	}
	bool use_x;
	if (fabs(D.x) < TEXT_EPS) {
		if (fabs(D.y) < TEXT_EPS) {
			for (int i = 0; i < n; i++)   /* along the walls */
				out[i].t /= len;
			return n;
		}
		use_x = false;
	} else {
		use_x = true;
	}
	/* the ray's x-y projection as a x + b y + c = 0 */
	double a = D.y, b = -D.x, c = P.y * D.x - P.x * D.y;
	for (int i = 0; i < g->nseg; i++) {
		const TSeg *s = &g->seg[i];
		if (s->line) {
			double d0 = s->x2 - s->x0, d1 = s->y2 - s->y0;
			double den = d1 * D.x - d0 * D.y;
			if (fabs(den) < TEXT_EPS)
				continue;
			double w = (D.x * (P.y - s->y0) - D.y * (P.x - s->x0)) / den;
			if (w < 0.0 || w > 1.0)
				continue;
			double t = use_x ? (s->x0 + w * d0 - P.x) / D.x : (s->y0 + w * d1 - P.y) / D.y;
			double z = P.z + t * D.z;
			if (z >= 0 && z <= depth && t > lim && t < tmax)
				add(out, &n, max, o, &ur, t, PART_WALL + i, w);
			continue;
		}
		double xt2 = s->x0 - 2.0 * s->x1 + s->x2, xt1 = 2.0 * (s->x1 - s->x0), xt0 = s->x0;
		double yt2 = s->y0 - 2.0 * s->y1 + s->y2, yt1 = 2.0 * (s->y1 - s->y0), yt0 = s->y0;
		double C[3] = {a * xt2 + b * yt2, a * xt1 + b * yt1, a * xt0 + b * yt0 + c}, S[2];
		int k = solve_quad(C, S, 0.0, 1.0);
		for (int j = 0; j < k; j++) {
			double w = S[j];
			double t = use_x ? ((w * xt2 + xt1) * w + xt0 - P.x) / D.x
			                 : ((w * yt2 + yt1) * w + yt0 - P.y) / D.y;
			double z = P.z + t * D.z;
			if (z >= 0 && z <= depth && t > lim && t < tmax)
				add(out, &n, max, o, &ur, t, PART_WALL + i, w);
		}
	}
	for (int i = 0; i < n; i++)
		out[i].t /= len;
	return n;
}

/* TrueType fills to the right of a contour's direction, so the outward
 * normal is the left-hand one of the tangent. */
static Vec3 glyph_normal(const Object *o, const Isect *h)
{
	const GlyphShape *gs = o->data;
	if (h->part == PART_BASE)
		return v3(0, 0, -1);
	if (h->part == PART_CAP)
		return v3(0, 0, 1);
	const TSeg *s = &gs->g->seg[h->part - PART_WALL];
	double tx, ty;
	if (s->line) {
		tx = s->x2 - s->x0;
		ty = s->y2 - s->y0;
	} else {
		double w = h->u;
		tx = 2.0 * (s->x0 - 2.0 * s->x1 + s->x2) * w + 2.0 * (s->x1 - s->x0);
		ty = 2.0 * (s->y0 - 2.0 * s->y1 + s->y2) * w + 2.0 * (s->y1 - s->y0);
	}
	double l = sqrt(tx * tx + ty * ty);
	return l > 0 ? v3(-ty / l, tx / l, 0) : v3(1, 0, 0);
}

static bool glyph_inside(const Object *o, Vec3 p)
{
	const GlyphShape *gs = o->data;
	return p.z >= 0 && p.z <= gs->depth && in_glyph(gs->g, p.x, p.y);
}

static bool glyph_bounds(const Object *o, Vec3 *lo, Vec3 *hi)
{
	const GlyphShape *gs = o->data;
	const Glyph *g = gs->g;
	*lo = v3(g->xmin / gs->upem, g->ymin / gs->upem, -1e-6);
	*hi = v3(g->xmax / gs->upem, g->ymax / gs->upem, gs->depth + 1e-6);
	return true;
}

static const ShapeOps glyph_ops = {
	.kind = SHAPE_TEXT,
	.intersect = glyph_intersect,
	.normal = glyph_normal,
	.inside = glyph_inside,
	.bounds = glyph_bounds,
	.keeps_bound = true,
};

/* ---- reading the font ------------------------------------------------- */

typedef struct {
	uint16_t left, right;
	int16_t value;
} KernPair;

typedef struct {
	uint16_t coverage;
	int npairs;
	KernPair *pairs;
} KernSub;

typedef struct {
	FT_Face face;
	int upem;
	const uint8_t *loca, *glyf, *hmtx, *kern;
	size_t nloca, nglyf, nhmtx, nkern;
	int loca_long, nhmetrics;
	KernSub *sub;
	int nsub;
	int cmap[4];                   /* charmap index per choice, -1 = none */
	Glyph *cache;
	int ncache, capcache;
} Font;

static unsigned u16(const uint8_t *p) { return (unsigned)p[0] << 8 | p[1]; }
static int s16(const uint8_t *p) { return (int16_t)u16(p); }
static unsigned long u32(const uint8_t *p) { return (unsigned long)u16(p) << 16 | u16(p + 2); }

static uint8_t *load_table(FT_Face f, FT_ULong tag, size_t *len)
{
	FT_ULong l = 0;
	*len = 0;
	if (FT_Load_Sfnt_Table(f, tag, 0, NULL, &l) || l == 0)
		return NULL;
	uint8_t *b = malloc(l);
	if (!b || FT_Load_Sfnt_Table(f, tag, 0, b, &l)) {
		free(b);
		return NULL;
	}
	*len = l;
	return b;
}

/* The advance width and left side bearing of metrics glyph m. */
static void hmetric(const Font *f, unsigned m, int *aw, int *lsb)
{
	*aw = *lsb = 0;
	int nh = f->nhmetrics;
	if (nh <= 0 || (size_t)nh * 4 > f->nhmtx)
		return;
	if ((int)m < nh) {
		*aw = (int)u16(f->hmtx + 4 * m);
		*lsb = s16(f->hmtx + 4 * m + 2);
		return;
	}
	*aw = (int)u16(f->hmtx + 4 * (nh - 1));
	size_t at = (size_t)nh * 4 + 2 * (m - (unsigned)nh);
	if (at + 2 <= f->nhmtx)
		*lsb = s16(f->hmtx + at);
}

/* The glyph's own record in glyf (NULL for an empty glyph). */
static const uint8_t *glyf_record(const Font *f, unsigned gi)
{
	size_t a, b;
	if (f->loca_long) {
		if ((gi + 2) * 4 > f->nloca)
			return NULL;
		a = u32(f->loca + 4 * gi);
		b = u32(f->loca + 4 * gi + 4);
	} else {
		if ((gi + 2) * 2 > f->nloca)
			return NULL;
		a = 2 * (size_t)u16(f->loca + 2 * gi);
		b = 2 * (size_t)u16(f->loca + 2 * gi + 2);
	}
	if (b <= a || a + 10 > f->nglyf)
		return NULL;
	return f->glyf + a;
}

/* POV-Ray reads format 0 kerning subtables and nothing else. */
static void read_kern(Font *f)
{
	const uint8_t *k = f->kern;
	size_t len = f->nkern, at = 2;
	if (!k || len < 4)
		return;
	int n = (int)u16(k + at);
	at += 2;
	f->sub = calloc((size_t)n + 1, sizeof *f->sub);
	if (!f->sub)
		return;
	for (int i = 0; i < n && at + 6 <= len; i++) {
		size_t start = at;
		unsigned sublen = u16(k + at + 2);
		KernSub *s = &f->sub[f->nsub++];
		s->coverage = (uint16_t)u16(k + at + 4);
		at += 6;
		if ((s->coverage >> 8) == 0 && at + 8 <= len) {
			int np = (int)u16(k + at);
			at += 8;
			if (at + (size_t)np * 6 > len)
				np = (int)((len - at) / 6);
			s->pairs = malloc((size_t)(np ? np : 1) * sizeof *s->pairs);
			if (!s->pairs)
				return;
			for (int j = 0; j < np; j++, at += 6) {
				s->pairs[j].left = (uint16_t)u16(k + at);
				s->pairs[j].right = (uint16_t)u16(k + at + 2);
				s->pairs[j].value = (int16_t)s16(k + at + 4);
			}
			s->npairs = np;
		} else {
			at = start + sublen;
		}
	}
}

/* POV-Ray's search order of character maps (by platform only): the
 * Macintosh table first for ASCII strings, the Unicode ones first for
 * UTF-8. Only formats 0, 4 and 6 are read. */
static void choose_cmaps(Font *f, bool unicode)
{
	static const int ascii[4] = {1, 3, 0, 3}, utf[4] = {0, 3, 1, 3};
	const int *plat = unicode ? utf : ascii;
	for (int j = 0; j < 4; j++) {
		f->cmap[j] = -1;
		for (int i = 0; i < f->face->num_charmaps; i++) {
			FT_CharMap cm = f->face->charmaps[i];
			long fmt = FT_Get_CMap_Format(cm);
			if (cm->platform_id == plat[j] && (fmt == 0 || fmt == 4 || fmt == 6)) {
				f->cmap[j] = i;
				break;
			}
		}
	}
}

static unsigned char_index(Font *f, uint32_t c)
{
	for (int j = 0; j < 4; j++) {
		if (f->cmap[j] < 0)
			continue;
		FT_CharMap cm = f->face->charmaps[f->cmap[j]];
		FT_Set_Charmap(f->face, cm);
		unsigned gi = FT_Get_Char_Index(f->face, c);
		/* symbol fonts keep their characters at U+F0xx */
		if (gi == 0 && c < 0x100 && FT_Get_CMap_Format(cm) == 4)
			gi = FT_Get_Char_Index(f->face, c + 0xF000);
		return gi;
	}
	return 0;
}

/* Walk a closed contour (its first point repeated at the end) into
 * segments, as POV-Ray walks it. */
static int walk_contour(TSeg *out, const double *x, const double *y, const bool *on, int m)
{
	int n = 0;
	double x0 = x[0], y0 = y[0];
	for (int j = 1; j <= m; j++) {
		if (on[j]) {
			if (x[j] != x0 || y[j] != y0)
				out[n++] = (TSeg){x0, y0, 0, 0, x[j], y[j], true};
			x0 = x[j];
			y0 = y[j];
			continue;
		}
		double x2, y2;
		if (j == m) {
			x2 = x[0];
			y2 = y[0];
		} else {
			x2 = x[j + 1];
			y2 = y[j + 1];
			if (!on[j + 1]) {
				x2 = 0.5 * (x[j] + x2);
				y2 = 0.5 * (y[j] + y2);
			}
		}
		out[n++] = (TSeg){x0, y0, x[j], y[j], x2, y2, false};
		x0 = x2;
		y0 = y2;
	}
	return n;
}

/* The glyph for character c, built once per font. */
static const Glyph *get_glyph(Scene *sc, Font *f, uint32_t c, char *err, size_t errlen)
{
	for (int i = 0; i < f->ncache; i++)
		if (f->cache[i].c == c)
			return &f->cache[i];
	unsigned gi = char_index(f, c);
	for (int i = 0; i < f->ncache; i++)
		if (f->cache[i].index == gi)
			return &f->cache[i];
	if (f->ncache == f->capcache) {
		int cap = f->capcache ? 2 * f->capcache : 16;
		Glyph *ng = realloc(f->cache, (size_t)cap * sizeof *ng);
		if (!ng) {
			snprintf(err, errlen, "out of memory");
			return NULL;
		}
		f->cache = ng;
		f->capcache = cap;
	}
	Glyph *g = &f->cache[f->ncache];
	memset(g, 0, sizeof *g);
	g->c = c;
	g->index = g->metrics = gi;
	const uint8_t *rec = c == ' ' ? NULL : glyf_record(f, gi);
	if (!rec) {
		f->ncache++;
		return g;
	}
	int nc = s16(rec);
	g->xmin = s16(rec + 2);
	g->ymin = s16(rec + 4);
	g->xmax = s16(rec + 6);
	g->ymax = s16(rec + 8);
	if (nc < 0) {
		/* a composite: which part lends its metrics */
		if (!FT_Load_Glyph(f->face, gi, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_RECURSE)) {
			for (unsigned k = 0; k < f->face->glyph->num_subglyphs; k++) {
				FT_Int idx, a1, a2;
				FT_UInt fl;
				FT_Matrix mx;
				if (!FT_Get_SubGlyph_Info(f->face->glyph, k, &idx, &fl, &a1, &a2, &mx) &&
				    (fl & FT_SUBGLYPH_FLAG_USE_MY_METRICS))
					g->metrics = (unsigned)idx;
			}
		}
	}
	if (FT_Load_Glyph(f->face, gi, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP)) {
		snprintf(err, errlen, "cannot read glyph %u of the font", gi);
		return NULL;
	}
	FT_Outline *ol = &f->face->glyph->outline;
	/* FreeType moves the outline so that x = 0 is the glyph origin (by
	 * its lsb - xMin); POV-Ray reads the points as stored */
	int aw, lsb;
	hmetric(f, gi, &aw, &lsb);
	double shift = (double)(g->xmin - lsb);
	double upem = f->upem;
	int npts = ol->n_points;
	double *x = malloc((size_t)(npts + 1) * sizeof *x), *y = malloc((size_t)(npts + 1) * sizeof *y);
	bool *on = malloc((size_t)(npts + 1) * sizeof *on);
	TSeg *seg = arena_alloc(&sc->arena, (size_t)(2 * npts + 1) * sizeof *seg);
	if (!x || !y || !on) {
		free(x); free(y); free(on);
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	/* POV-Ray widens the header box to the points it reads; for a
	 * composite it compares em units with font units in a short, which
	 * the casts below repeat */
	int ns = 0, first = 0;
	for (int ci = 0; ci < ol->n_contours; ci++) {
		int last = ol->contours[ci];
		int m = last - first + 1;
		if (m <= 0) {
			first = last + 1;
			continue;
		}
		for (int k = 0; k < m; k++) {
			double fx = (double)ol->points[first + k].x + shift, fy = (double)ol->points[first + k].y;
			x[k] = fx / upem;
			y[k] = fy / upem;
			on[k] = FT_CURVE_TAG(ol->tags[first + k]) == FT_CURVE_TAG_ON;
			if (nc > 0) {
				if (fx > g->xmax) g->xmax = (int)fx;
				if (fx < g->xmin) g->xmin = (int)fx;
				if (fy > g->ymax) g->ymax = (int)fy;
				if (fy < g->ymin) g->ymin = (int)fy;
			} else {
				if (x[k] < g->xmin) g->xmin = (short)x[k];
				if (x[k] > g->xmax) g->xmax = (short)x[k];
				if (y[k] < g->ymin) g->ymin = (short)y[k];
				if (y[k] > g->ymax) g->ymax = (short)y[k];
			}
		}
		x[m] = x[0];
		y[m] = y[0];
		on[m] = on[0];
		ns += walk_contour(seg + ns, x, y, on, m);
		first = last + 1;
	}
	free(x); free(y); free(on);
	g->seg = seg;
	g->nseg = ns;
	f->ncache++;
	return g;
}

static void font_close(Font *f, FT_Library lib)
{
	for (int i = 0; i < f->nsub; i++)
		free(f->sub[i].pairs);
	free(f->sub);
	free((void *)f->loca);
	free((void *)f->glyf);
	free((void *)f->hmtx);
	free((void *)f->kern);
	free(f->cache);
	if (f->face)
		FT_Done_Face(f->face);
	FT_Done_FreeType(lib);
}

/* Kerning between the previous glyph (its index) and this one (its
 * metrics glyph), as POV-Ray sums it: every subtable is read with the
 * first subtable's coverage bits, the first matching pair of each counts,
 * minimum tables only clamp, and the result is at least -1 em. */
static void kerning(const Font *f, unsigned left, unsigned right, int *kx, int *ky)
{
	enum { HORIZONTAL = 1, MINIMUM = 2, CROSS = 4, OVERRIDE = 8 };
	int16_t vx = 0, vy = 0, minx = (int16_t)-f->upem, miny = (int16_t)-f->upem;
	for (int j = 0; j < f->nsub; j++) {
		unsigned cov = f->sub[0].coverage;
		if (!(cov & HORIZONTAL))
			continue;
		const KernSub *s = &f->sub[j];
		for (int k = 0; k < s->npairs; k++) {
			const KernPair *p = &s->pairs[k];
			if (p->left == left && p->right == right) {
				if (cov & MINIMUM) {
					if (cov & CROSS)
						miny = p->value;
					else
						minx = p->value;
				} else if (cov & CROSS) {
					if (p->value == (int16_t)0x8000)
						vy = 0;
					else
						vy = (int16_t)(cov & OVERRIDE ? p->value : vy + p->value);
				} else {
					vx = (int16_t)(cov & OVERRIDE ? p->value : vx + p->value);
				}
				break;
			}
			if (p->left > left)
				break;
		}
	}
	*kx = vx > minx ? vx : minx;
	*ky = vy > miny ? vy : miny;
}

Object *text_new(Scene *sc, const char *path, const uint32_t *chars, int nchars,
                 double depth, Vec3 offset, bool unicode, char *err, size_t errlen)
{
	FT_Library lib;
	if (FT_Init_FreeType(&lib)) {
		snprintf(err, errlen, "cannot start FreeType");
		return NULL;
	}
	Font f;
	memset(&f, 0, sizeof f);
	Object *result = NULL;
	if (FT_New_Face(lib, path, 0, &f.face) || !FT_IS_SFNT(f.face)) {
		snprintf(err, errlen, "cannot read font file '%s': not a TrueType font", path);
		goto done;
	}
	TT_Header *head = FT_Get_Sfnt_Table(f.face, FT_SFNT_HEAD);
	TT_HoriHeader *hhea = FT_Get_Sfnt_Table(f.face, FT_SFNT_HHEA);
	f.loca = load_table(f.face, TTAG_loca, &f.nloca);
	f.glyf = load_table(f.face, TTAG_glyf, &f.nglyf);
	f.hmtx = load_table(f.face, TTAG_hmtx, &f.nhmtx);
	f.kern = load_table(f.face, TTAG_kern, &f.nkern);
	if (!head || !hhea || !f.loca || !f.glyf || !f.hmtx || head->Units_Per_EM < 16) {
		snprintf(err, errlen, "cannot read font file '%s': it has no TrueType outlines", path);
		goto done;
	}
	f.upem = head->Units_Per_EM;
	f.loca_long = head->Index_To_Loc_Format != 0;
	f.nhmetrics = hhea->number_Of_HMetrics;
	read_kern(&f);
	choose_cmaps(&f, unicode);

	Object **kids = arena_alloc(&sc->arena, (size_t)(nchars > 0 ? nchars : 1) * sizeof *kids);
	/* first all glyphs (the cache moves while it grows), then the layout */
	int *ord = malloc((size_t)(nchars > 0 ? nchars : 1) * sizeof *ord);
	if (!ord) {
		snprintf(err, errlen, "out of memory");
		goto done;
	}
	for (int i = 0; i < nchars; i++) {
		const Glyph *g = get_glyph(sc, &f, chars[i], err, errlen);
		if (!g) {
			free(ord);
			goto done;
		}
		ord[i] = (int)(g - f.cache);
	}
	Glyph *glyphs = arena_dup(&sc->arena, f.cache, (size_t)(f.ncache ? f.ncache : 1) * sizeof *glyphs);
	double fu = 1.0 / f.upem;
	Vec3 pen = v3(0, 0, 0);
	unsigned last = 0;
	for (int i = 0; i < nchars; i++) {
		const Glyph *g = &glyphs[ord[i]];
		GlyphShape *gs = arena_alloc(&sc->arena, sizeof *gs);
		gs->g = g;
		gs->depth = depth;
		gs->upem = f.upem;
		gs->size = fmax(fmax(abs(g->xmin), abs(g->xmax)), fmax(abs(g->ymin), abs(g->ymax))) * fu;
		gs->size = fmax(gs->size, fabs(depth));
		Object *o = arena_alloc(&sc->arena, sizeof *o);
		o->ops = &glyph_ops;
		o->data = gs;
		int aw, lsb;
		hmetric(&f, g->metrics, &aw, &lsb);
		/* the pen's z (the offset's) never reaches a glyph, as in POV-Ray */
		Vec3 at;
		if (i == 0) {
			at = v3(-g->xmin * fu, 0, 0);
			pen = v3((aw - lsb) * fu, 0, 0);
		} else {
			int kx, ky;
			kerning(&f, last, g->metrics, &kx, &ky);
			at = v3(pen.x + (double)(lsb - g->xmin + kx) * fu, pen.y + (double)ky * fu, 0);
			pen.x += (aw + kx) * fu;
		}
		pen = v3add(pen, offset);
		Transform xf;
		xf_translate(&xf, at);
		object_transform(sc, o, &xf);
		kids[i] = o;
		last = g->index;
	}
	free(ord);
	result = csg_new(sc, CSG_UNION, kids, nchars);
done:
	font_close(&f, lib);
	return result;
}
