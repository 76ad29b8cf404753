/* scene.c: the scene graph's constructors, defaults and object-level
 * geometry.
 *
 * Defaults are POV-Ray 3.7's (pov-semantics §1.1, §2.1, §3.1, §4.1, §9.2).
 * Everything lives in the scene's arena except the two growable top-level
 * arrays. A transform is composed into the object's own Transform; a CSG
 * object never carries one itself but pushes it down to its children, so
 * every primitive's transform maps its local space straight to the world
 * and CSG can hand the same world ray to all of its children. Textures that
 * are already attached move with the object; they are copied first, since
 * textures are shared between objects (copy-on-write).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "geometry/scene.h"
#include "geometry/clip.h"
#include "base/stats.h"
#include "base/diag.h"
#include "base/bigmem.h"

Scene *scene_new(void)
{
	Scene *s = calloc(1, sizeof *s);
	/* The defaults below are the arena's first allocations, small enough
	 * for its first block: once that exists they cannot fail, so no error
	 * can unwind past a half-made Scene. */
	if (s && !arena_try_alloc(&s->arena, 1)) {
		free(s);
		s = NULL;
	}
	if (!s)
		diag_fatal("out of memory");
	scene_default_camera(&s->camera);
	Settings *g = &s->settings;
	g->noise_generator = 2;
	g->irid_wavelength = rgb(0.70, 0.52, 0.48);
	g->number_of_waves = 10;
	g->max_trace_level = 5;
	g->adc_bailout = 1.0 / 255.0;
	g->ambient_light = rgb(1, 1, 1);
	g->assumed_gamma = 1.0;
	g->version = 3.62;
	g->background = (Colour){0, 0, 0, 0, 1};
	g->radiosity = (RadiositySettings){
		.brightness = 1, .count = 35, .directions = 1600, .error_bound = 1.8,
		.low_error_factor = 0.5, .minimum_reuse = 0.015, .maximum_reuse = 0.2,
		.nearest_count = 5, .recursion_limit = 2, .max_sample = -1, .adc_bailout = 0.01,
		.pretrace_start = 0.08, .pretrace_end = 0.04};
	s->default_texture = scene_new_texture(s);
	s->default_interior = scene_new_interior(s);
	return s;
}

static void release_tree(Object *o)
{
	for (int i = 0; i < o->nchildren; i++)
		release_tree(o->children[i]);
	if (o->ops && o->ops->release)
		o->ops->release(o);
}

void scene_free(Scene *s)
{
	if (!s)
		return;
	for (int i = 0; i < s->nobjects; i++)
		release_tree(s->objects[i]);
	free(s->lights);
	free(s->objects);
	arena_free(&s->arena);
	free(s);
}

/* The light sources inside a placed CSG join the scene's lights; a
 * light_group's own lights carry its number (nested CSGs' lights stay
 * global, as in POV-Ray). */
static void place_lights(Scene *s, Object *o)
{
	if (o->light_group)
		o->group_id = ++s->nlight_groups;
	for (int i = 0; i < o->nlights; i++) {
		Light l = o->lights[i];
		l.group = o->light_group ? o->group_id : 0;
		scene_add_light(s, &l);
	}
	for (int i = 0; i < o->nchildren; i++)
		place_lights(s, o->children[i]);
}

void scene_add_object(Scene *s, Object *o)
{
	if (s->nobjects == s->capobjects) {
		int cap = s->capobjects ? 2 * s->capobjects : 16;
		Object **n = realloc(s->objects, (size_t)cap * sizeof *n);
		if (!n)
			diag_fatal("out of memory");
		s->objects = n;
		s->capobjects = cap;
	}
	clip_link_top(o);
	s->objects[s->nobjects++] = o;
	place_lights(s, o);
}

void scene_add_light(Scene *s, const Light *l)
{
	if (s->nlights == s->caplights) {
		int cap = s->caplights ? 2 * s->caplights : 8;
		Light *n = realloc(s->lights, (size_t)cap * sizeof *n);
		if (!n)
			diag_fatal("out of memory");
		s->lights = n;
		s->caplights = cap;
	}
	s->lights[s->nlights] = *l;
	Light *in = &s->lights[s->nlights++];
	if (in->looks_like) {
		/* the scene's light owns the placed object, so that a CSG's
		 * transforms after it move both */
		light_own_looks_like(s, in);
		scene_add_object(s, in->looks_like);
	}
}

Pigment *scene_new_pigment(Scene *s)
{
	Pigment *p = arena_alloc(&s->arena, sizeof *p);
	p->kind = PAT_SOLID;
	p->frequency = 1;
	p->exponent = 1;
	p->brick_size = v3(8, 3, 4.5);
	p->mortar = 0.5;
	p->gradient = v3(1, 0, 0);
	p->agate_turb = 1;
	p->crackle_form = v3(-1, 1, 0);
	p->crackle_metric = 2;
	p->control0 = p->control1 = 1;
	return p;
}

Finish *scene_new_finish(Scene *s)
{
	Finish *f = arena_alloc(&s->arena, sizeof *f);
	f->ambient = rgb(0.1, 0.1, 0.1);
	f->diffuse = 0.6;
	f->brilliance = 1;
	f->phong_size = 40;
	f->roughness_exp = 20;
	f->refl_falloff = 1;
	f->refl_exponent_inv = 1;
	return f;
}

/* One object of scene_promote_finish_interiors: tex and in are what it
 * inherits (NULL: nothing above it has one). */
static void promote_interior(Scene *s, Object *o, const TextureStack *tex, const Interior *in)
{
	if (o->tex.nlayers)
		tex = &o->tex;
	if (o->interior)
		in = o->interior;
	const Texture *top = tex ? tex->layers[0] : s->default_texture;
	const Finish *f = top->finish ? top->finish : s->default_texture->finish;
	if (!top->pattern && f) {
		const Interior *base = in ? in : s->default_interior;
		double refr = f->has_refraction ? f->refraction : 1;
		bool ior = f->has_ior && (!base->ior_given || base->ior != f->ior || base->dispersion != 1);
		bool caustics = f->has_caustics && base->caustics != f->caustics;
		if (ior || caustics || base->old_refract != refr) {
			Interior *n = arena_dup(&s->arena, base, sizeof *base);
			if (f->has_ior) {
				n->ior = f->ior;
				n->dispersion = 1;     /* POV-Ray's Temp_Dispersion, always 1 */
				n->ior_given = true;
			}
			if (f->has_caustics)
				n->caustics = f->caustics;
			n->old_refract = refr;
			o->interior = n;
			in = n;
		}
	}
	for (int i = 0; i < o->nchildren; i++)
		promote_interior(s, o->children[i], tex, in);
}

void scene_promote_finish_interiors(Scene *s)
{
	for (int i = 0; i < s->nobjects; i++)
		promote_interior(s, s->objects[i], NULL, NULL);
}

Texture *scene_new_texture(Scene *s)
{
	Texture *t = arena_alloc(&s->arena, sizeof *t);
	t->pigment = scene_new_pigment(s);
	t->finish = scene_new_finish(s);
	return t;
}

Interior *scene_new_interior(Scene *s)
{
	Interior *in = arena_alloc(&s->arena, sizeof *in);
	in->ior = 1;
	in->dispersion = 1;
	in->old_refract = 1;
	in->disp_samples = 7;
	return in;
}

void scene_default_camera(Camera *c)
{
	c->type = CAM_PERSPECTIVE;
	c->location = v3(0, 0, 0);
	c->direction = v3(0, 0, 1);
	c->up = v3(0, 1, 0);
	c->right = v3(1.33, 0, 0);      /* literally 1.33, not 4/3 */
	c->angle = 90;
	c->h_angle = 360;
	c->v_angle = 180;
	c->aperture = 0;
	c->blur_samples = c->blur_samples_min = 0;
	c->confidence = 0.9;
	c->variance = 1.0 / 10000.0;
	c->focal_distance = 1;
	c->normal = NULL;
}

void scene_default_light(Light *l)
{
	memset(l, 0, sizeof *l);
	l->colour = rgb(0, 0, 0);      /* a light without a colour is black */
	l->point_at = v3(0, 0, 1);
	l->radius_cos = cos(30.0 * 3.14159265358979323846 / 180.0);
	l->falloff_cos = cos(45.0 * 3.14159265358979323846 / 180.0);
	l->cyl_radius = 0.75;
	l->cyl_falloff = 1;
	l->adaptive = 100;
	l->media_interaction = true;
}

Object *object_copy(Scene *s, const Object *o)
{
	Object *c = arena_dup(&s->arena, o, sizeof *o);
	if (o->xf)
		c->xf = arena_dup(&s->arena, o->xf, sizeof *o->xf);
	if (o->tex.nlayers)
		c->tex.layers = arena_dup(&s->arena, o->tex.layers,
		                          (size_t)o->tex.nlayers * sizeof *o->tex.layers);
	if (o->int_tex.nlayers)
		c->int_tex.layers = arena_dup(&s->arena, o->int_tex.layers,
		                              (size_t)o->int_tex.nlayers * sizeof *o->int_tex.layers);
	c->parent = NULL;
	if (o->nlights) {
		c->lights = arena_dup(&s->arena, o->lights, (size_t)o->nlights * sizeof *o->lights);
		for (int i = 0; i < o->nlights; i++)
			light_own_looks_like(s, &c->lights[i]);
	}
	if (o->csg != CSG_NONE)
		c->data = NULL;         /* a CSG's data is its prepared tree: never shared */
	clip_copy(s, c, o);
	if (o->nchildren) {
		c->children = arena_alloc(&s->arena, (size_t)o->nchildren * sizeof *c->children);
		for (int i = 0; i < o->nchildren; i++) {
			c->children[i] = object_copy(s, o->children[i]);
			c->children[i]->parent = c;
		}
	}
	return c;
}

/* Sub-pigments are evaluated at the same world point as their parent, so
 * the transform reaches them too (as POV-Ray transforms blend maps). p must
 * be the caller's own; what it points to may be shared (pigments are
 * copy-on-write, see parse_texture.c), so the transform and the
 * sub-pigments are replaced by new ones, never changed in place. */
/* POV-Ray's Transform_Tpattern: a transform joins the outermost warp when
 * that is a transform, else goes in front as a new one. The warp array is
 * shared between copies of a pigment, so it is never changed in place.
 * Sub-pigments are not touched: they see the point their parent made. */
void pigment_transform(Scene *s, Pigment *p, const Transform *t)
{
	if (!p)
		return;
	Transform *xf = arena_alloc(&s->arena, sizeof *xf);
	if (p->nwarps && p->warps[0].kind == WARP_TRANSFORM) {
		xf_compose(xf, p->warps[0].xf, t);
		Warp *w = arena_alloc(&s->arena, sizeof *w * (size_t)p->nwarps);
		memcpy(w, p->warps, sizeof *w * (size_t)p->nwarps);
		w[0].xf = xf;
		p->warps = w;
		return;
	}
	*xf = *t;
	Warp nw = {.kind = WARP_TRANSFORM, .xf = xf};
	pigment_add_warp(s, p, &nw);
}

void normal_transform(Scene *s, Normal *n, const Transform *t)
{
	if (n)
		pigment_transform(s, &n->pat, t);
}

void pigment_add_warp(Scene *s, Pigment *p, const Warp *w)
{
	Warp *nw = arena_alloc(&s->arena, sizeof *nw * (size_t)(p->nwarps + 1));
	nw[0] = *w;
	if (p->nwarps)
		memcpy(nw + 1, p->warps, sizeof *nw * (size_t)p->nwarps);
	p->warps = nw;
	p->nwarps++;
}

Warp *pigment_classic_turb(Scene *s, Pigment *p)
{
	if (p->nwarps && p->warps[p->nwarps - 1].kind == WARP_CLASSIC_TURB) {
		Warp *nw = arena_alloc(&s->arena, sizeof *nw * (size_t)p->nwarps);
		memcpy(nw, p->warps, sizeof *nw * (size_t)p->nwarps);
		p->warps = nw;
		return &nw[p->nwarps - 1];
	}
	Warp *nw = arena_alloc(&s->arena, sizeof *nw * (size_t)(p->nwarps + 1));
	if (p->nwarps)
		memcpy(nw, p->warps, sizeof *nw * (size_t)p->nwarps);
	nw[p->nwarps] = (Warp){.kind = WARP_CLASSIC_TURB, .octaves = 6, .omega = 0.5, .lambda = 2};
	p->warps = nw;
	p->nwarps++;
	return &nw[p->nwarps - 1];
}

static void stack_transform(Scene *s, TextureStack *ts, const Transform *t)
{
	if (!ts->nlayers)
		return;
	Texture **layers = arena_alloc(&s->arena, (size_t)ts->nlayers * sizeof *layers);
	for (int i = 0; i < ts->nlayers; i++) {
		Texture *c = arena_dup(&s->arena, ts->layers[i], sizeof *c);
		if (c->pigment) {
			c->pigment = arena_dup(&s->arena, c->pigment, sizeof *c->pigment);
			pigment_transform(s, c->pigment, t);
		}
		if (c->normal) {
			c->normal = arena_dup(&s->arena, c->normal, sizeof *c->normal);
			normal_transform(s, c->normal, t);
		}
		if (c->pattern) {
			/* a patterned texture moves its pattern only: the entries
			 * see the point the pattern makes (Transform_Textures) */
			c->pattern = arena_dup(&s->arena, c->pattern, sizeof *c->pattern);
			pigment_transform(s, c->pattern, t);
		}
		layers[i] = c;
	}
	ts->layers = layers;
}

const Media *media_transformed(Scene *s, const Media *m, const Transform *t)
{
	if (!m->ndensity)
		return m;
	Media *n = arena_dup(&s->arena, m, sizeof *m);
	const Pigment **d = arena_alloc(&s->arena, (size_t)m->ndensity * sizeof *d);
	for (int i = 0; i < m->ndensity; i++) {
		Pigment *pg = arena_dup(&s->arena, m->density[i], sizeof *pg);
		pigment_transform(s, pg, t);
		d[i] = pg;
	}
	n->density = d;
	return n;
}

/* An interior's media densities move with its object (POV-Ray's
 * Transform_Interior); the interior may be shared, so a new one is made. */
static void interior_transform(Scene *s, Object *o, const Transform *t)
{
	const Interior *in = o->interior;
	if (!in || !in->nmedia)
		return;
	Interior *n = arena_dup(&s->arena, in, sizeof *in);
	const Media **ms = arena_alloc(&s->arena, (size_t)in->nmedia * sizeof *ms);
	for (int i = 0; i < in->nmedia; i++)
		ms[i] = media_transformed(s, in->media[i], t);
	n->media = ms;
	o->interior = n;
}

void object_transform(Scene *s, Object *o, const Transform *t)
{
	/* uv_mapping: the textures live in uv space, which the object carries
	 * along (POV-Ray's UV_FLAG test in Transform_Object) */
	if (!o->uv_mapping) {
		stack_transform(s, &o->tex, t);
		stack_transform(s, &o->int_tex, t);
	}
	interior_transform(s, o, t);
	clip_transform(s, o, t);
	if (o->ops && o->ops->transform)
		o->ops->transform(s, o, t);
	for (int i = 0; i < o->nlights; i++)
		light_transform(s, &o->lights[i], t);
	if (o->csg != CSG_NONE) {
		for (int i = 0; i < o->nchildren; i++)
			object_transform(s, o->children[i], t);
		csg_transform_pov_box(s, o, t);
	} else if (!o->xf && o->ops && o->ops->absorb && o->ops->absorb(s, o, t)) {
		/* taken into the shape's own parameters */
	} else if (!o->xf) {
		o->xf = arena_alloc(&s->arena, sizeof *o->xf);
		*o->xf = *t;
	} else {
		xf_compose(o->xf, o->xf, t);
	}
	if (o->nclip || o->nbound)
		object_limit_box(o);
}

/* A union splits unless it says `split_union off` or is inverted (POV-Ray
 * turns an inverted union into an intersection of inverted children, which
 * stays whole). POV-Ray also keeps a clipped union whole, and a bounded one
 * unless the INI option Split_Unions is on and every child is finite (that
 * option is not read yet, so a bounded union stays whole). A merge never
 * splits (its inner surfaces must stay hidden). */
bool scene_union_splits(const Object *o)
{
	return o->csg == CSG_UNION && !o->no_split && !o->inverse && !o->nclip && !o->nbound;
}

static int link_count(const Object *o)
{
	if (!scene_union_splits(o))
		return 1;
	int n = 0;
	for (int i = 0; i < o->nchildren; i++)
		n += link_count(o->children[i]);
	return n;
}

static void link_into(Object **out, int *n, Object *o)
{
	if (!scene_union_splits(o)) {
		out[(*n)++] = o;
		return;
	}
	for (int i = 0; i < o->nchildren; i++)
		link_into(out, n, o->children[i]);
}

Object **scene_link(const Scene *s, int *n)
{
	size_t total = 0;
	for (int i = 0; i < s->nobjects; i++)
		total += (size_t)link_count(s->objects[i]);
	Object **out = bigmem_alloc(total ? total : 1, sizeof *out);
	*n = 0;
	if (!out)
		return NULL;
	for (int i = 0; i < s->nobjects; i++)
		link_into(out, n, s->objects[i]);
	return out;
}

static bool prepare_tree(Object *o)
{
	for (int i = 0; i < o->nchildren; i++)
		if (!prepare_tree(o->children[i]))
			return false;
	if (scene_union_splits(o) || !o->ops || !o->ops->prepare)
		return true;
	return o->ops->prepare(o);
}

bool scene_prepare(const Scene *s)
{
	for (int i = 0; i < s->nobjects; i++)
		if (!prepare_tree(s->objects[i]))
			return false;
	/* projected_through objects are outside the scene, tested on their own */
	for (int i = 0; i < s->nlights; i++)
		if (s->lights[i].projected_through && !prepare_tree(s->lights[i].projected_through))
			return false;
	return true;
}

void light_own_looks_like(Scene *s, Light *l)
{
	if (l->looks_like)
		l->looks_like = object_copy(s, l->looks_like);
	if (l->projected_through)
		l->projected_through = object_copy(s, l->projected_through);
}

void light_transform(Scene *s, Light *l, const Transform *t)
{
	if (l->looks_like)
		object_transform(s, l->looks_like, t);
	if (l->projected_through)
		object_transform(s, l->projected_through, t);
	l->location = mat_point(&t->fwd, l->location);
	l->point_at = mat_point(&t->fwd, l->point_at);
	l->axis1 = mat_dir(&t->fwd, l->axis1);
	l->axis2 = mat_dir(&t->fwd, l->axis2);
}

/* object_intersect for an object with a transform, clip or bound. */
int object_intersect_placed(const Object *o, const Ray *r, double tmin, double tmax,
                            Isect *out, int max, struct Stats *st)
{
	const Ray *wr = r;
	if ((o->has_box || o->nbound) && !clip_ray_may_hit(o, r, tmin, tmax, st))
		return 0;
	Ray lr;
	if (o->xf) {                   /* (a CSG has none: its children carry it) */
		/* the direction keeps its length, so t means the same in both spaces */
		lr.o = mat_point(&o->xf->inv, r->o);
		lr.d = mat_dir(&o->xf->inv, r->d);
		r = &lr;
	}
	int n = o->ops->intersect(o, r, tmin, tmax, out, max, st);
	if (o->nclip)
		n = clip_filter(o, wr, out, n, st);
	if (st) {
		st->isect_tests[o->ops->kind]++;
		if (n > 0)
			st->isect_hits[o->ops->kind]++;
	}
	return n;
}

/* The shape alone, in world space: neither clip nor inverse applied. */
static bool shape_inside(const Object *o, Vec3 p)
{
	if (o->csg != CSG_NONE)
		return o->ops->inside(o, p);
	return o->ops->inside(o, o->xf ? mat_point(&o->xf->inv, p) : p);
}

bool object_inside(const Object *o, Vec3 p)
{
	if (o->nclip && !clip_contains(o, p))
		return false;
	return shape_inside(o, p) != o->inverse;
}

bool object_inside_unclipped(const Object *o, Vec3 p)
{
	return shape_inside(o, p) != o->inverse;
}

bool object_inside_inverted(const Object *o, Vec3 p)
{
	if (o->nclip && !clip_contains(o, p))
		return false;
	return shape_inside(o, p) == o->inverse;
}

Isect *isect_slot(Isect *out, int *n, int max, double t)
{
	if (*n < max)
		return &out[(*n)++];
	int far = 0;
	for (int k = 1; k < *n; k++)
		if (out[k].t > out[far].t)
			far = k;
	return t < out[far].t ? &out[far] : NULL;
}

Vec3 object_normal(const Isect *h)
{
	const Object *o = h->obj;
	Vec3 n = o->ops->normal(o, h);
	/* the shape's normal is unit already; only a transform changes that */
	if (o->xf)
		n = v3norm(mat_normal(&o->xf->inv, n));
	return o->inverse ? v3neg(n) : n;
}

Vec3 object_uv(const Isect *h, Vec3 wp)
{
	const Object *o = h->obj;
	double uv[2];
	if (o->ops && o->ops->hit_uv && o->ops->hit_uv(o, h, uv))
		return v3(uv[0], uv[1], 0);
	return v3(wp.x, wp.y, 0);
}
