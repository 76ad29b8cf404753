/* trace.c: the recursive Whitted tracer, as POV-Ray 3.7 computes it
 * (pov-semantics §2-§5), and the scene analysis that runs before it.
 *
 * tracer_new() looks at the scene once: it resolves, for every object, the
 * texture, interior and flags it inherits from its CSG ancestors, marks
 * which objects are opaque, finds which effects are live and builds the
 * BVH. After that the Tracer is read-only, so any number of threads may
 * trace with it; each call counts into the caller's Stats.
 *
 * A ray carries its trace level, its weight (for adc_bailout) and the list
 * of interiors it is inside. A hit is shaded layer by layer (§3.3): ambient
 * and emission, then every light (shadow rays through filtering blockers,
 * area lights by POV-Ray's corner subdivision), then one transmitted or
 * refracted ray for whatever the layers let through, then one mirror ray
 * per reflective layer; each layer lights, reflects and refracts about its
 * own normal, bent by its normal block if it has one. A patterned texture
 * shades the textures its pattern picks at the point its warps make and
 * blends their colours, each with its own reflections and refractions
 * (ComputeOneTextureColour). Dead effects cost nothing: a finish without
 * reflection never computes reflectivity, a light behind the surface gets
 * no shadow ray, and a scene whose objects are all opaque stops each shadow
 * ray at the first blocker it meets.
 *
 * Where snell deliberately differs from POV-Ray, for numerical robustness
 * (issue 6), and why:
 *  - POV-Ray starts secondary rays at the hit point and ignores every
 *    crossing nearer than 1e-4 (shadow rays: 1e-3). That absolute epsilon
 *    causes acne at scale 1e5 and swallows whole objects at scale 1e-5.
 *    snell moves the origin off the surface along the geometric normal by
 *    a bound on the error of the hit point, relative to the magnitudes it
 *    was computed from (the pbrt approach), and accepts any crossing
 *    beyond it.
 *  - POV-Ray drops crossings beyond 1e7; snell has no far limit.
 *  - A shadow ray stops short of the light by a relative 1e-9 of its
 *    length instead of an absolute 1e-3.
 *  - Cosines are clamped before acos/pow and refracted directions are
 *    renormalised, so grazing angles and total internal reflection can
 *    never produce NaN.
 * At ordinary scales these change only what lies within 1e-4 of a surface.
 */
#include <float.h>
#include <math.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "trace/trace.h"
#include "base/bigmem.h"
#include "trace/media.h"
#include "geometry/bvh.h"
#include "geometry/bvh_walk.h"
#include "geometry/shapes.h"
#include "appearance/pigment.h"
#include "appearance/normal.h"
#include "appearance/pattern.h"
#include "trace/shade.h"
#include "trace/atmosphere.h"
#include "trace/camera.h"
#include "trace/radiosity.h"
#include "trace/photons.h"

#define EPSILON 1e-10
#define MAX_INTERIORS 32        /* nesting depth a ray can track */
#define MAX_LAYERS 32           /* reflective layers remembered per hit */
#define MAX_TEX_DEPTH 16        /* patterned textures nested in one another */
#define MAX_LIGHT_CACHE 64      /* lights whose shadow is reused across layers */
#define MAX_AREA_GRID 1024      /* area-light samples cached per shadow test */
#define MAX_SHADOW_STEPS 256    /* transparent blockers crossed by one shadow ray */
#define SHADOW_BATCH 16         /* crossings a shadow ray's one walk collects */
#define MAX_SHADOW_CACHE 64     /* lights whose last blocker is remembered */
#define REL_ERR 1e-12           /* relative error bound of a hit point */

enum { F_NO_SHADOW = 1, F_NO_IMAGE = 2, F_NO_REFLECTION = 4, F_DOUBLE_ILLUM = 8, F_NO_RADIOSITY = 16 };

typedef enum { K_CAMERA, K_REFLECT, K_REFRACT, K_TRANSMIT, K_RADIOSITY } RayKind;
/* what a ray's ancestry has done (H_RAD: it descends from a radiosity sample ray) */
enum { H_REFL = 1, H_REFR = 2, H_RAD = 4 };
static const char *const kind_names[] = {"camera", "reflected", "refracted", "transmitted", "radiosity"};

/* fmax and fmin as glibc computes them (NaN yields the other argument,
 * otherwise a > b ? a : b), inline: gcc calls libm for them. */
static inline double maxd(double a, double b)
{
	if (a != a)
		return b;
	if (b != b)
		return a;
	return a > b ? a : b;
}

static inline double mind(double a, double b)
{
	if (a != a)
		return b;
	if (b != b)
		return a;
	return a < b ? a : b;
}

/* What an object inherits, resolved once. Pointers first, then the
 * four-byte fields, then the bytes: 80 bytes, one table entry per object
 * (a million spheres' table is 80 MB of fresh pages). */
typedef struct ObjInfo {
	const Object *obj;
	const TextureStack *tex;        /* effective stack (never empty) */
	const TextureStack *itex;       /* interior_texture, inherited; NULL: none */
	const Interior *interior;       /* effective interior */
	const void *ikey;               /* identity of that interior for the ray's list */
	/* cutaway_textures: an untextured member of such an intersection or
	 * difference has no texture of its own (tex is then the default, for
	 * the analysis only); cut_root is the outermost CSG around it that
	 * judges crossings, whose members holding the hit lend their textures
	 * (cut_textures) */
	const Object *cut_root;
	double scale;                   /* magnitude of its world box, for ray offsets */
	int index;                      /* for --trace-pixel */
	float rad_importance;           /* radiosity { importance }, inherited; 0: the default 1 */
	int group;                      /* the innermost light_group with lights around it (0: none) */
	float ph_density;               /* a target's spacing multiplier */
	uint8_t flags;                  /* F_* of the object and its ancestors */
	bool opaque;                    /* POV-Ray's OPAQUE flag: some layer lets nothing through */
	bool shadow_stop;               /* a shadow ray blocked here ends (see add_info) */
	bool hollow;                    /* it or an ancestor says `hollow`: fog still applies inside */
	bool no_global;                 /* a light_group without global_lights holds it */
	bool uv;                        /* uv_mapping on it or inherited: its textures see the uv */
	unsigned char ph;               /* PH_* as POV-Ray promotes them from CSG parents */
} ObjInfo;

_Static_assert(sizeof(ObjInfo) <= 80, "the tracer's table entry is meant to stay within 80 bytes");

typedef struct { const void *key; const Interior *in; bool hollow; } InteriorRef;
typedef struct { InteriorRef e[MAX_INTERIORS]; int n; } InteriorList;

struct Tracer {
	const Scene *scene;
	unsigned long id;               /* unique per tracer, keys the shadow cache */
	unsigned flag_mask;             /* F_* set on some object (0: no skips ever) */
	TraceOptions opt;
	unsigned effects;
	int mtl;
	double adc;
	bool legacy;                    /* language version < 3.7 */
	bool q_reflect, q_refract, q_shadow, q_area, q_ambient_only, q_normal;
	bool all_opaque;                /* shadow rays may stop at any blocker */
	bool any_caster;                /* some object casts shadows */
	ObjInfo *info;
	int ninfo;
	TextureStack default_stack;
	Texture *default_layer[1];
	Bvh *bvh;
	Object **linked;                /* the objects as linked into the tree (unions split) */
	int nlinked;
	double cam_max;                 /* mesh_camera's longest camera ray (INFINITY: none) */
	Vec3 cam_loc;                   /* interiors containing the camera, cached */
	InteriorList cam_ins;
	RadCache *rad;                  /* radiosity on (at +Q9): the cache, filled by the pretrace */
	bool rad_pretraced;
	bool rad_filed;                 /* +RFI/+RFO done (tracer_pretrace runs once) */
	/* photons on (at +Q9): the map, shot and built by tracer_pretrace,
	 * and the settings with the scene's defaults filled in */
	PhotonMap *pmap;
	PhotonMap *mmap;                /* photons in media (`media` in the block): their map */
	PhotonSettings ps;
	bool ph_source;                 /* a photon target, or a map loaded from a file */
	bool uses_uv;                   /* some uv_mapping: each hit found gets its uv */
	bool shadow_batch;              /* every shape reports all its crossings (find_all) */
};

typedef struct Ctx {
	const Tracer *t;
	Stats *st;
	FILE *log;
	uint64_t seed;                  /* from the camera ray: area-light jitter */
	int mtl;                        /* max_trace_level and adc_bailout of this ray tree */
	double adc;                     /* (radiosity sample rays change them) */
	RadTicket rt;
	double rad_dist;                /* distance the last radiosity ray travelled */
	const ObjInfo *lit;             /* the object a shadow ray lights (photons' shadow rule) */
	float band;                     /* a dispersed ray's wavelength (nm; 0: all of them) */
	const Ray *seed_ray;            /* not NULL: seed is still to be hashed from it (ctx_seed) */
} Ctx;

typedef struct Hit {
	Isect is;
	Vec3 p;
	const ObjInfo *info;
	bool has_uv;                    /* uv found (only in scenes that use uv_mapping) */
	Vec3 uv;                        /* <u, v, 0> */
} Hit;

/* What uv_mapping patterns at this hit are evaluated at (NULL: none). */
static inline const Vec3 *hit_uv(const Hit *h)
{
	return h->has_uv ? &h->uv : NULL;
}

/* The point the hit's textures start from: the hit point, or its uv for
 * an object with uv_mapping. */
static inline Vec3 hit_tpoint(const Hit *h)
{
	return h->info->uv && h->has_uv ? h->uv : h->p;
}

/* ---- object information ---------------------------------------------- */

/* The object's entry, through the slot add_info wrote into it (no hash:
 * at a million objects a table of pointers is one more cache miss per
 * hit). NULL for an object outside the table. Tracers of one scene number
 * its objects alike, so a slot another of them wrote is still right. */
static inline bool slot_is_ours(const Tracer *t, const Object *o)
{
	int k = o->info_slot - 1;
	return k >= 0 && k < t->ninfo && t->info[k].obj == o;
}

static const ObjInfo *info_of(const Tracer *t, const Object *o)
{
	return slot_is_ours(t, o) ? &t->info[o->info_slot - 1] : NULL;
}

static int count_objects(const Object *o)
{
	int n = 1;
	for (int i = 0; i < o->nchildren; i++)
		n += count_objects(o->children[i]);
	return n;
}

/* One layer without filter or transmit anywhere hides everything below;
 * a patterned texture is opaque when every texture it may pick is. */
static bool stack_opaque(const TextureStack *ts)
{
	for (int i = 0; i < ts->nlayers; i++) {
		const Texture *tx = ts->layers[i];
		if (!tx)
			continue;
		if (tx->pattern) {
			bool all = true;
			for (int k = 0; k < tx->ntmap && all; k++)
				all = stack_opaque(tx->tmap[k].tex);
			if (all)
				return true;
		} else if (!pigment_can_transmit(tx->pigment)) {
			return true;
		}
	}
	return false;
}

/* The effects a texture's layers (and a patterned texture's entries) use. */
static unsigned stack_effects(const TextureStack *ts, int depth)
{
	unsigned fx = 0;
	for (int k = 0; k < ts->nlayers; k++) {
		const Texture *tx = ts->layers[k];
		if (tx->pattern) {
			for (int i = 0; i < tx->ntmap && depth < MAX_TEX_DEPTH; i++)
				fx |= stack_effects(tx->tmap[i].tex, depth + 1);
			continue;
		}
		if (tx->normal)
			fx |= FX_NORMALS;
		const Finish *f = tx->finish;
		if (f && f->crand > 0)
			fx |= FX_CRAND;
		if (f && f->irid > 0)
			fx |= FX_IRID;
		if (f && shade_finish_reflects(f)) {
			fx |= FX_REFLECTION;
			if (f->refl_fresnel)
				fx |= FX_FRESNEL;
		}
	}
	return fx;
}

static double vmaxabs(Vec3 v)
{
	return maxd(fabs(v.x), maxd(fabs(v.y), fabs(v.z)));
}

/* Opacity follows POV-Ray's bookkeeping, which decides how many shadow
 * tests a blocked ray costs (and so the statistics): a primitive is opaque
 * if one of its layers is; a CSG only if it has a texture of its own (or
 * inherited from a CSG parent) that is; and a shadow ray blocked by a member
 * of an intersection, merge or difference stops only if the outermost such
 * CSG is opaque, otherwise it goes on (in black) to the next crossing.
 * `stop` carries that outermost CSG's flag down, -1 if there is none. */
/* POV-Ray's Post_Process hands a CSG's photon flags down to its children:
 * target (with its density), pass_through and collect off are added, and
 * a parent's refraction or reflection setting replaces the child's. */
static unsigned char promote_photons(unsigned char own, unsigned char up)
{
	unsigned char f = own | (up & (PH_TARGET | PH_PASSTHRU | PH_IGNORE));
	if (up & PH_RFL_ON)
		f = (unsigned char)((f | PH_RFL_ON) & ~PH_RFL_OFF);
	else if (up & PH_RFL_OFF)
		f = (unsigned char)((f | PH_RFL_OFF) & ~PH_RFL_ON);
	if (up & PH_RFR_ON)
		f = (unsigned char)((f | PH_RFR_ON) & ~PH_RFR_OFF);
	else if (up & PH_RFR_OFF)
		f = (unsigned char)((f | PH_RFR_OFF) & ~PH_RFR_ON);
	/* a pass_through target does not refract (CheckPassThru) */
	if ((f & PH_PASSTHRU) && (f & PH_TARGET) && !(f & PH_RFR_OFF)) {
		if (f & PH_RFR_ON)
			f = (unsigned char)(f & ~PH_PASSTHRU);
		else
			f = (unsigned char)(f | PH_RFR_OFF);
	}
	return f;
}

/* Light groups, as POV-Ray promotes their lights: an object is lit by the
 * lights of the innermost group around it that has lights and objects, and
 * the outermost group decides whether global lights reach it too (`lg` is
 * that group's no_global, -1 outside every group). */
/* Does o or anything inside it carry a texture (POV-Ray's TEXTURED_OBJECT,
 * which a CSG takes from its children)? */
static bool subtree_textured(const Object *o)
{
	if (o->tex.nlayers || o->int_tex.nlayers)
		return true;
	for (int i = 0; i < o->nchildren; i++)
		if (subtree_textured(o->children[i]))
			return true;
	return false;
}

/* The outermost CSG above o that decides which crossings count, and so
 * the last to claim the hit (POV-Ray's Intersection.Csg): intersections,
 * differences, merges, and unions that are clipped. */
static const Object *csg_root(const Object *o)
{
	const Object *root = NULL;
	for (const Object *c = o->parent; c; c = c->parent)
		if (c->csg == CSG_INTERSECTION || c->csg == CSG_DIFFERENCE || c->csg == CSG_MERGE ||
		    (c->csg == CSG_UNION && c->nclip))
			root = c;
	return root;
}

/* cut: CUT_FLAG when a CSG around o says cutaway_textures (POV-Ray hands
 * the flag down to every child), CUT_PARENT when o's own parent is such an
 * intersection or difference. tex NULL: no texture above o yet. */
enum { CUT_FLAG = 1, CUT_PARENT = 2 };

static void add_info(Tracer *t, Object *o, const TextureStack *tex, const TextureStack *itex,
                     const Interior *in, const void *ikey, unsigned flags, int stop, bool hollow,
                     float importance, int group, int lg, unsigned char ph, float ph_density, bool uv,
                     int cut)
{
	if (!(ph & PH_TARGET))
		ph_density = o->ph_density;   /* else the parent's replaces it */
	ph = promote_photons(o->ph_flags, ph);
	hollow = hollow || o->hollow;
	if (o->light_group) {
		if (o->nlights && o->nchildren)
			group = o->group_id;
		if (lg < 0)
			lg = !o->global_lights;
	}
	if (o->rad_importance > 0)
		importance = o->rad_importance;
	/* POV-Ray's Post_Process: a child takes its parent's uv_mapping with
	 * the texture or interior_texture it takes from it */
	uv = o->uv_mapping || (uv && (!o->tex.nlayers || !o->int_tex.nlayers));
	if (o->tex.nlayers)
		tex = &o->tex;
	/* POV-Ray's Post_Process: an object that finds no texture above it
	 * takes the default, unless something inside it is textured (a CSG
	 * whose untextured children take the default one by one) or its parent
	 * is a cutaway intersection (an untextured member has none at all) */
	if (!tex && !(cut & CUT_PARENT) && (o->csg == CSG_NONE || !subtree_textured(o)))
		tex = &t->default_stack;
	const TextureStack *child_tex = tex;
	const Object *cut_root = NULL;
	if (!tex) {
		if (o->csg == CSG_NONE)
			cut_root = csg_root(o);
		tex = &t->default_stack;
	}
	if (o->int_tex.nlayers)
		itex = &o->int_tex;
	if (o->interior) {
		in = o->interior;
		ikey = o->interior;
	}
	flags |= (o->no_shadow ? F_NO_SHADOW : 0) | (o->no_image ? F_NO_IMAGE : 0) |
	         (o->no_reflection ? F_NO_REFLECTION : 0) | (o->double_illuminate ? F_DOUBLE_ILLUM : 0) |
	         (o->no_radiosity ? F_NO_RADIOSITY : 0);
	ObjInfo *oi = &t->info[t->ninfo];
	t->flag_mask |= flags;
	oi->obj = o;
	oi->tex = tex;
	oi->itex = itex;
	oi->interior = in;
	oi->ikey = ikey;
	oi->flags = (uint8_t)flags;
	oi->hollow = hollow;
	oi->rad_importance = importance;
	oi->group = group;
	oi->no_global = lg > 0;
	oi->ph = ph;
	oi->ph_density = ph_density;
	oi->uv = uv;
	oi->cut_root = cut_root;
	if (ph & PH_TARGET)
		t->ph_source = true;
	if (o->csg == CSG_NONE)
		oi->opaque = stack_opaque(tex) && !(o->ops && o->ops->hit_texture);
	else
		oi->opaque = tex != &t->default_stack && stack_opaque(tex);
	if ((itex && !stack_opaque(itex)) || cut_root)
		oi->opaque = false;
	if (o->csg != CSG_NONE && o->csg != CSG_UNION && stop < 0)
		stop = oi->opaque;
	oi->shadow_stop = stop >= 0 ? stop : oi->opaque;
	oi->index = t->ninfo;
	Vec3 lo, hi;
	oi->scale = bvh_object_bounds(o, &lo, &hi) ? maxd(vmaxabs(lo), vmaxabs(hi)) : 0;
	if (!isfinite(oi->scale))
		oi->scale = 0;
	/* an object placed twice keeps its first entry */
	if (!slot_is_ours(t, o))
		o->info_slot = t->ninfo + 1;
	t->ninfo++;
	int ccut = (cut & CUT_FLAG) || o->cutaway ? CUT_FLAG : 0;
	if (ccut && (o->csg == CSG_INTERSECTION || o->csg == CSG_DIFFERENCE))
		ccut |= CUT_PARENT;
	for (int c = 0; c < o->nchildren; c++)
		add_info(t, o->children[c], child_tex, itex, in, ikey, flags, stop, hollow, importance, group, lg,
		         ph, ph_density, uv, ccut);
}

/* ---- scene analysis ---------------------------------------------------- */

static bool light_is_area(const Light *l)
{
	return l->n1 > 0 && (l->n1 > 1 || l->n2 > 1);
}

static bool light_is_black(const Light *l)
{
	return l->colour.r == 0 && l->colour.g == 0 && l->colour.b == 0;
}

static void analyse(Tracer *t)
{
	const Scene *s = t->scene;
	unsigned fx = 0;
	t->all_opaque = true;
	t->any_caster = false;
	t->shadow_batch = true;
	for (int i = 0; i < t->ninfo; i++) {
		const ObjInfo *oi = &t->info[i];
		if (oi->obj->csg != CSG_NONE)
			continue;
		/* shapes that report every crossing a ray makes with them (a
		 * julia fractal, for one, reports the first only) */
		int kind = oi->obj->ops ? oi->obj->ops->kind : -1;
		if (kind != SHAPE_SPHERE && kind != SHAPE_PLANE && kind != SHAPE_BOX && kind != SHAPE_TRIANGLE &&
		    kind != SHAPE_DISC)
			t->shadow_batch = false;
		if (!(oi->flags & F_NO_SHADOW))
			t->any_caster = true;
		if (!oi->shadow_stop)
			t->all_opaque = false;
		if (!oi->opaque) {
			t->all_opaque = false;
			fx |= FX_TRANSMISSION;
			double ior = oi->interior->ior;
			if (ior != 0 && fabs(ior - 1) >= EPSILON)
				fx |= FX_REFRACTION;
			if (oi->interior->ior_given && ior > 0 && fabs(oi->interior->dispersion - 1) >= EPSILON)
				fx |= FX_REFRACTION | FX_DISPERSION;
			if (fabs(oi->interior->fade_distance) > EPSILON)
				fx |= FX_FADE;
		}
		fx |= stack_effects(oi->tex, 0);
		if (oi->itex)
			fx |= stack_effects(oi->itex, 0);
		/* textures a shape carries itself (mesh triangles, blob parts) */
		const Object *o = oi->obj;
		if (o->ops && o->ops->own_textures) {
			const TextureStack *const *own;
			int n = o->ops->own_textures(o, &own);
			for (int k = 0; k < n; k++)
				if (own[k])
					fx |= stack_effects(own[k], 0);
		}
	}
	bool casting_light = false;
	for (int i = 0; i < s->nlights; i++) {
		const Light *l = &s->lights[i];
		if (light_is_black(l))
			continue;
		if (l->fade_power > 0 && fabs(l->fade_distance) > EPSILON)
			fx |= FX_FADE;
		if (l->projected_through && t->q_shadow)
			fx |= FX_PROJECTED_THROUGH;
		if (light_is_area(l) && t->q_area && l->area_illumination)
			fx |= FX_AREA_ILLUMINATION;
		if (!l->shadowless) {
			casting_light = true;
			if (light_is_area(l) && t->q_area)
				fx |= FX_AREA_LIGHTS;
		}
	}
	if (casting_light && t->any_caster && t->q_shadow)
		fx |= FX_SHADOWS;
	/* fog is POV-Ray's "volume" quality (+Q9) */
	for (int i = 0; i < s->nfogs; i++)
		if (fabs(s->fogs[i].distance) > EPSILON && t->opt.quality >= 9)
			fx |= FX_FOG;
	if (s->sky_sphere)
		fx |= FX_SKY_SPHERE;
	/* rainbows, like fog, are POV-Ray's "volume" quality */
	for (int i = 0; i < s->nrainbows; i++) {
		const Rainbow *rb = &s->rainbows[i];
		if (rb->pigment && rb->distance != 0 && rb->width != 0 && t->opt.quality >= 9)
			fx |= FX_RAINBOW;
	}
	/* media, like fog, is POV-Ray's "volume" quality */
	bool media = s->nmedia > 0;
	for (int i = 0; i < t->ninfo && !media; i++)
		media = t->info[i].interior->nmedia > 0;
	if (media && t->opt.quality >= 9)
		fx |= FX_MEDIA;
	if (s->camera.aperture != 0 && s->camera.blur_samples > 0)
		fx |= FX_FOCAL_BLUR;
	if (t->rad)
		fx |= FX_RADIOSITY;
	if (t->pmap && t->ph_source)
		fx |= FX_PHOTONS;
	if (t->mmap && t->ph_source && (fx & FX_MEDIA))
		fx |= FX_MEDIA_PHOTONS;
	/* uv_mapping somewhere: every hit found looks its uv up */
	t->uses_uv = s->settings.uses_uv;
	if (t->uses_uv)
		fx |= FX_UV_MAPPING;
	if (!t->q_reflect)
		fx &= ~(unsigned)(FX_REFLECTION | FX_FRESNEL);
	if (!t->q_refract)
		fx &= ~(unsigned)(FX_REFRACTION | FX_TRANSMISSION);
	if (!t->q_normal)
		fx &= ~(unsigned)FX_NORMALS;
	t->effects = fx;
}

Tracer *tracer_new(const Scene *s, const TraceOptions *opt)
{
	Tracer *t = calloc(1, sizeof *t);
	if (!t)
		return NULL;
	static atomic_ulong next_id = 1;
	t->scene = s;
	t->id = atomic_fetch_add(&next_id, 1);
	if (opt)
		t->opt = *opt;
	else
		t->opt.quality = 9;
	int q = t->opt.quality;
	t->q_reflect = q >= 8;
	t->q_refract = q >= 6;
	t->q_area = q >= 5;
	t->q_shadow = q >= 4;
	t->q_ambient_only = q <= 1;
	t->q_normal = q >= 8;
	int mtl = s->settings.max_trace_level;
	t->mtl = mtl < 1 ? 1 : mtl > 256 ? 256 : mtl;
	t->adc = s->settings.adc_bailout;
	t->legacy = s->settings.version < 3.7 - 1e-9;
	/* POV-Ray switches radiosity off below +Q9 (Q_ADVANCED_LIGHT) */
	if (s->settings.radiosity.enabled && q >= 9) {
		t->rad = rad_new(&s->settings.radiosity, s->camera.location);
		if (!t->rad) {
			free(t);
			return NULL;
		}
	}

	t->default_layer[0] = s->default_texture;
	t->default_stack.layers = t->default_layer;
	t->default_stack.nlayers = s->default_texture ? 1 : 0;

	int n = 0;
	for (int i = 0; i < s->nobjects; i++)
		n += count_objects(s->objects[i]);
	/* on huge pages from 2 MB on: a million objects' table is 21,000
	 * pages of first touches otherwise; not zeroed, as add_info sets every
	 * field of every entry */
	t->info = bigmem_alloc((size_t)n + 1, sizeof *t->info);
	if (!t->info) {
		tracer_free(t);
		return NULL;
	}
	static const Interior air = {.ior = 1, .dispersion = 1, .disp_samples = 7, .old_refract = 1};
	const Interior *def_in = s->default_interior ? s->default_interior : &air;
	for (int i = 0; i < s->nobjects; i++)
		add_info(t, s->objects[i], NULL, NULL, def_in, s->objects[i], 0, -1, false, 0, 0, -1,
		         0, 0, false, 0);
	/* photons, like radiosity, are POV-Ray's Q_ADVANCED_LIGHT (+Q9); with
	 * no target there is nothing to shoot at and they cost nothing, unless
	 * the map comes from a file */
	if (s->settings.photons.loaded)
		t->ph_source = true;
	if (s->settings.photons.enabled && q >= 9 && t->ph_source) {
		t->pmap = calloc(1, sizeof *t->pmap);
		if (!t->pmap) {
			tracer_free(t);
			return NULL;
		}
		t->ps = s->settings.photons;
		if (t->ps.max_trace_level < 0)
			t->ps.max_trace_level = s->settings.max_trace_level;
		if (t->ps.adc_bailout < 0)
			t->ps.adc_bailout = s->settings.adc_bailout;
		if (t->ps.gather_max > PHOTON_GATHER_MAX)
			t->ps.gather_max = PHOTON_GATHER_MAX;
		if (t->ps.max_media_steps > 0 && !(t->mmap = calloc(1, sizeof *t->mmap))) {
			tracer_free(t);
			return NULL;
		}
	} else if (s->settings.photons.enabled && q >= 9 && s->settings.photons.file &&
	           !s->settings.photons.load) {
		/* POV-Ray shoots at no target, stores nothing and says so */
		diag_warning(s->settings.photons.file_at,
		             "the photon map is not saved to '%s': no photons were stored",
		             s->settings.photons.file);
	}
	analyse(t);
	/* the tree holds the objects as POV-Ray links them: unions split */
	t->linked = scene_prepare(s) ? scene_link(s, &t->nlinked) : NULL;
	t->bvh = t->linked ? bvh_build_mt(t->linked, t->nlinked, t->opt.threads) : NULL;

	if (!t->bvh) {
		tracer_free(t);
		return NULL;
	}
	t->cam_loc = s->camera.location;
	t->cam_max = s->camera.type == CAM_MESH && s->camera.mesh.max_dist >= 1e-10 ? s->camera.mesh.max_dist
	                                                                           : INFINITY;
	/* the linked objects, not the scene's: a split union's children carry
	 * their own interiors, and those are what rays enter and leave */
	for (int i = 0; i < t->nlinked && t->cam_ins.n < MAX_INTERIORS; i++) {
		if (!object_inside(t->linked[i], t->cam_loc))
			continue;
		const ObjInfo *oi = info_of(t, t->linked[i]);
		t->cam_ins.e[t->cam_ins.n++] = (InteriorRef){oi->ikey, oi->interior, oi->hollow};
	}
	return t;
}

void tracer_free(Tracer *t)
{
	if (!t)
		return;
	bvh_free(t->bvh);
	free(t->linked);
	rad_free(t->rad);
	if (t->pmap)
		photon_map_free(t->pmap);
	free(t->pmap);
	if (t->mmap)
		photon_map_free(t->mmap);
	free(t->mmap);
	free(t->info);
	free(t);
}

unsigned tracer_effects(const Tracer *t)
{
	return t->effects;
}

/* ---- finding intersections ------------------------------------------- */

typedef struct {
	const Tracer *t;
	const Ray *r;
	double tmin;
	unsigned skip;                  /* F_* to skip, already masked by flag_mask */
	Stats *st;
	Hit *best;
	bool found;
	const Object *plane;            /* visit_nearest: a bare plane is the nearest so far */
	const Object *self;             /* visit_any: an object the ray cannot meet (or NULL) */
} FindCtx;

/* Objects are only looked up (info_of) when some object carries a flag
 * this ray skips; the hit's information is found once, at the end. This
 * and visit_any are always inlined into the walk (bvh_walk calls them
 * from four places, and GCC kept them out of line: a call per object a
 * ray reaches, the FindCtx through memory). */
static inline __attribute__((always_inline)) bool visit_nearest(void *vc, const Object *o, double *tmax)
{
	FindCtx *c = vc;
	if (c->skip && (info_of(c->t, o)->flags & c->skip))
		return false;
	if (plane_is_bare(o)) {
		/* whether a plane lies ahead and nearer is decided without a
		 * branch (a radiosity room's six walls: half of them behind every
		 * ray, the branches mispredicted on the division's result); the
		 * crossing is made a hit at the end (find_nearest) */
		double t = plane_distance(o, c->r), tm = *tmax;
		bool hit = (t > c->tmin) & (t < tm);
#if defined(__SSE2__) && !defined(SNELL_NO_SIMD)
		__m128d vt = _mm_set_sd(t), vm = _mm_set_sd(tm);
		__m128d ok = _mm_and_pd(_mm_cmpgt_sd(vt, _mm_set_sd(c->tmin)), _mm_cmplt_sd(vt, vm));
		*tmax = _mm_cvtsd_f64(_mm_or_pd(_mm_and_pd(ok, vt), _mm_andnot_pd(ok, vm)));
#else
		*tmax = hit ? t : tm;
#endif
		c->plane = hit ? o : c->plane;
		c->found |= hit;
		if (c->st) {
			c->st->isect_tests[SHAPE_PLANE]++;
			c->st->isect_hits[SHAPE_PLANE] += hit;
		}
		return false;
	}
	Isect buf[ISECT_MAX];
	int n = object_intersect(o, c->r, c->tmin, *tmax, buf, ISECT_MAX, c->st);
	for (int i = 0; i < n; i++) {
		if (!(buf[i].t > c->tmin && buf[i].t < *tmax))
			continue;
		if (c->skip && (info_of(c->t, buf[i].obj)->flags & c->skip))
			continue;
		c->best->is = buf[i];
		*tmax = buf[i].t;
		c->found = true;
		c->plane = NULL;
	}
	return false;
}

/* A crossing found becomes a hit: its point p, its object's information
 * and (in scenes that use uv_mapping) its uv. */
static void hit_complete(const Tracer *t, Hit *h, Vec3 p, Stats *st)
{
	h->p = p;
	h->info = info_of(t, h->is.obj);
	h->has_uv = t->uses_uv;
	if (h->has_uv) {
		h->uv = object_uv(&h->is, h->p);
		if (st)
			st->uv_lookups++;
	}
}

/* Whether this thread's last find_nearest got into the tree (bvh_walk:
 * a ray that does, as its neighbour did, skips the root's box test). */
static _Thread_local bool nearest_entered;

/* Nearest crossing in (tmin, tmax) on objects not flagged `skip`. */
static bool find_nearest(const Tracer *t, const Ray *r, double tmin, double tmax,
                         unsigned skip, Hit *h, Stats *st)
{
	FindCtx c = {t, r, tmin, skip & t->flag_mask, st, h, false, NULL, NULL};
	if (t->bvh) {
		/* the ray one coordinate at a time: a camera ray comes from
		 * trace_camera_ray's copy, just stored field by field */
		bvh_walk(t->bvh, v3reread(&r->o), v3reread(&r->d), tmin, &tmax, visit_nearest, &c, NULL,
		         &nearest_entered);
	} else {
		for (int i = 0; i < t->scene->nobjects; i++)
			visit_nearest(&c, t->scene->objects[i], &tmax);
	}
	if (c.plane) {
		/* plane_intersect's crossing */
		h->is.t = tmax;
		h->is.obj = c.plane;
		h->is.p_local = v3madd(r->o, r->d, tmax);
		h->is.part = 0;
	}
	if (c.found)
		hit_complete(t, h, v3madd(r->o, r->d, h->is.t), st);
	return c.found;
}

/* Every crossing in (tmin, tmax) on objects not flagged `skip`, in one
 * walk: they go into xs (at most max of them) sorted by distance. Only
 * for scenes whose shapes report all their crossings (shadow_batch). */
typedef struct {
	FindCtx f;
	Isect *xs;
	int n, max;
	bool full;
} AllCtx;

static bool visit_all(void *vc, const Object *o, double *tmax)
{
	AllCtx *c = vc;
	if (c->f.skip && (info_of(c->f.t, o)->flags & c->f.skip))
		return false;
	Isect buf[ISECT_MAX];
	int n = object_intersect(o, c->f.r, c->f.tmin, *tmax, buf, ISECT_MAX, c->f.st);
	if (n == ISECT_MAX) {
		c->full = true;         /* some may be missing */
		return true;
	}
	for (int i = 0; i < n; i++) {
		if (!(buf[i].t > c->f.tmin && buf[i].t < *tmax))
			continue;
		if (c->f.skip && (info_of(c->f.t, buf[i].obj)->flags & c->f.skip))
			continue;
		if (c->n == c->max) {
			c->full = true;
			return true;
		}
		int j = c->n++;
		for (; j > 0 && c->xs[j - 1].t > buf[i].t; j--)
			c->xs[j] = c->xs[j - 1];
		c->xs[j] = buf[i];
	}
	return false;
}

/* The number of crossings find_all put into xs, or -1 when there were more
 * than max. */
static int find_all(const Tracer *t, const Ray *r, double tmin, double tmax, unsigned skip,
                    Isect *xs, int max, Stats *st)
{
	AllCtx c = {{t, r, tmin, skip & t->flag_mask, st, NULL, false, NULL, NULL}, xs, 0, max, false};
	if (t->bvh) {
		bvh_walk(t->bvh, r->o, r->d, tmin, &tmax, visit_all, &c, NULL, NULL);
	} else {
		for (int i = 0; i < t->scene->nobjects && !c.full; i++)
			visit_all(&c, t->scene->objects[i], &tmax);
	}
	return c.full ? -1 : c.n;
}

static inline __attribute__((always_inline)) bool visit_any(void *vc, const Object *o, double *tmax)
{
	FindCtx *c = vc;
	if (o == c->self || (c->skip && (info_of(c->t, o)->flags & c->skip)))
		return false;
	if (plane_is_bare(o)) {
		/* plane_intersect's answer without its call and its Isect */
		double t = plane_distance(o, c->r);
		bool hit = t > c->tmin && t < *tmax;
		if (c->st) {
			c->st->isect_tests[SHAPE_PLANE]++;
			c->st->isect_hits[SHAPE_PLANE] += hit;
		}
		if (hit)
			c->found = true;
		return hit;
	}
	Isect buf[ISECT_MAX];
	int n = object_intersect(o, c->r, c->tmin, *tmax, buf, ISECT_MAX, c->st);
	for (int i = 0; i < n; i++)
		if (buf[i].t > c->tmin && buf[i].t < *tmax &&
		    !(c->skip && (info_of(c->t, buf[i].obj)->flags & c->skip))) {
			c->found = true;
			return true;
		}
	return false;
}

/* Is anything (not flagged `skip`) in (tmin, tmax)? Stops at the first.
 * hint (may be NULL): the BVH position of the blocker found last time,
 * tried first and updated (bvh_traverse_hint). self (may be NULL): an
 * object the ray is known not to meet, not tested. The walk is inlined
 * here, with visit_any inlined into it (bvh_walk.h). */
static bool find_any(const Tracer *t, const Ray *r, double tmin, double tmax,
                     unsigned skip, Stats *st, int *hint, const Object *self)
{
	FindCtx c = {t, r, tmin, skip & t->flag_mask, st, NULL, false, NULL, self};
	if (t->bvh)
		return bvh_walk(t->bvh, r->o, r->d, tmin, &tmax, visit_any, &c, hint, NULL);
	for (int i = 0; i < t->scene->nobjects && !c.found; i++)
		visit_any(&c, t->scene->objects[i], &tmax);
	return c.found;
}

/* ---- robust ray origins ---------------------------------------------- */

/* A bound on the absolute error of a hit point: relative to the largest
 * magnitude that went into it (the ray origin, the distance travelled, the
 * point itself and the object's own size). */
/* The largest of a hit's magnitudes, with plain maxima (maxsd): a hit's
 * point, ray and distance are never NaN (a NaN distance is no hit), and
 * a NaN would still end as DBL_MIN. glibc's fmax, which skips NaNs, cost
 * four compares and branches per maximum here. */
static inline double max2(double a, double b)
{
	return a > b ? a : b;
}

static inline double vmaxabs2(Vec3 v)
{
	return max2(fabs(v.x), max2(fabs(v.y), fabs(v.z)));
}

static double hit_error(const Hit *h, const Ray *r)
{
	double m = max2(max2(vmaxabs2(h->p), vmaxabs2(r->o)),
	                max2(fabs(h->is.t) * vmaxabs2(r->d), h->info->scale));
	double e = REL_ERR * m;
	return e > DBL_MIN ? e : DBL_MIN;
}

/* Start a new ray at p, just off the surface on the side `dir` leaves to. */
static Vec3 offset_origin(Vec3 p, Vec3 ng, double err, Vec3 dir)
{
	return v3madd(p, ng, v3dot(dir, ng) >= 0 ? err : -err);
}

/* ---- interiors --------------------------------------------------------- */

static int ins_find(const InteriorList *l, const void *key)
{
	for (int i = l->n - 1; i >= 0; i--)
		if (l->e[i].key == key)
			return i;
	return -1;
}

/* *dst = *src, but only the entries in use: a list is 776 bytes and rays
 * are mostly inside nothing (whole-struct copies per shadow ray and per
 * refraction were 3% of glass.pov's instructions). */
static void ins_copy(InteriorList *dst, const InteriorList *src)
{
	dst->n = src->n;
	memcpy(dst->e, src->e, (size_t)src->n * sizeof src->e[0]);
}

static void ins_remove(InteriorList *l, int i)
{
	memmove(&l->e[i], &l->e[i + 1], (size_t)(l->n - i - 1) * sizeof l->e[0]);
	l->n--;
}

static void ins_push(InteriorList *l, const ObjInfo *oi)
{
	if (l->n < MAX_INTERIORS)
		l->e[l->n++] = (InteriorRef){oi->ikey, oi->interior, oi->hollow};
}

/* POV-Ray's "hollow ray": inside nothing but hollow objects, where the
 * atmosphere (fog) is. */
static bool ins_hollow(const InteriorList *l)
{
	for (int i = 0; i < l->n; i++)
		if (!l->e[i].hollow)
			return false;
	return true;
}

/* (POV-Ray gives an interior without an ior the atmosphere's dispersion, 1) */
static double disp_of(const Interior *in)
{
	return in->ior_given && in->ior > 0 ? in->dispersion : 1.0;
}

static double ior_of(const Interior *in)
{
	return in->ior > 0 ? in->ior : 1.0;     /* 0 means "the atmosphere's" */
}

/* Distance-based absorption inside an interior (§4.4). */
static RGB interior_fade(const Interior *in, double d)
{
	RGB fc = in->fade_colour;
	if (in->fade_power >= 1000) {
		double k = d / in->fade_distance;
		return rgb(exp(-(1 - fc.r) * k), exp(-(1 - fc.g) * k), exp(-(1 - fc.b) * k));
	}
	double a = 1 + pow(d / in->fade_distance, in->fade_power);
	return rgb(fc.r + (1 - fc.r) / a, fc.g + (1 - fc.g) / a, fc.b + (1 - fc.b) / a);
}

/* ---- logging (--trace-pixel) ------------------------------------------ */

static void log_rgb(FILE *f, const char *what, RGB c)
{
	fprintf(f, " %s=(%.6g,%.6g,%.6g)", what, c.r, c.g, c.b);
}

static void indent(FILE *f, int level)
{
	for (int i = 0; i < level; i++)
		fputs("  ", f);
}

/* ---- shadows ----------------------------------------------------------- */

/* The texture of a hit by a ray going direction d: the shape's own (a
 * mesh triangle's), else the interior_texture when the ray meets the
 * surface from inside (its outward normal along d, as POV-Ray decides),
 * else the object's. */
static const TextureStack *hit_stack(const Hit *h, Vec3 d)
{
	const Object *o = h->is.obj;
	if (h->info->itex && v3dot(object_normal(&h->is), d) > 0)
		return h->info->itex;
	if (o->ops && o->ops->hit_texture) {
		const TextureStack *ts = o->ops->hit_texture(o, &h->is);
		if (ts && ts->nlayers)
			return ts;
	}
	return h->info->tex;
}

/* Textures one hit blends at most (blob components, mesh vertices, cutaway members). */
enum { MAX_BLEND = 16 };

/* cutaway_textures (POV-Ray's CSG::Determine_Textures): the textures of
 * the members of CSG o that hold p, appended to tex from n on (at most
 * max), each with the same share of the members found at this level (a
 * member that is itself a CSG lends its own members' textures, which
 * then share with this level's). A difference lends only its first
 * member's. A member without a texture lends none. Members are asked
 * without their clips, as POV-Ray asks them. */
static int cut_textures(const Tracer *t, const Object *o, Vec3 p, const TextureStack **tex,
                        double *w, int n, int max)
{
	int first = n;
	int nc = o->csg == CSG_DIFFERENCE ? (o->nchildren > 0) : o->nchildren;
	for (int i = 0; i < nc && n < max; i++) {
		const Object *c = o->children[i];
		if (!object_inside_unclipped(c, p))
			continue;
		if (c->csg != CSG_NONE) {
			n = cut_textures(t, c, p, tex, w, n, max);
			continue;
		}
		const ObjInfo *ci = info_of(t, c);
		if (ci && !ci->cut_root) {
			tex[n] = ci->tex;
			w[n++] = 1;
		}
	}
	if (o->csg != CSG_DIFFERENCE)
		for (int i = first; i < n; i++)
			w[i] = 1.0 / (n - first);
	return n;
}

/* Does this hit take its textures from its CSG (cut_textures)? Not when
 * it is met from inside and has an interior_texture. */
static bool hit_cutaway(const Hit *h, Vec3 d)
{
	return h->info->cut_root && !(h->info->itex && v3dot(object_normal(&h->is), d) > 0);
}

/* The layer's own normal: N bent by its normal block (Perturb_Normal),
 * through the patterned textures above it (their transforms move it as
 * they move the point). */
static inline __attribute__((always_inline)) Vec3 layer_normal(const Ctx *c, const Normal *n, Vec3 N, Vec3 tp, const Vec3 *uv,
                         const Pigment *const *parents, int nparents)
{
	for (int i = 0; i < nparents; i++)
		N = normal_warp_into(parents[i], N, false);
	N = normal_perturb_uv(n, N, tp, uv);
	pattern_hit_normal(N);          /* slope and aoi read it from here on */
	for (int i = nparents - 1; i >= 0; i--)
		N = normal_warp_back(parents[i], N, false);
	c->st->normal_perturbs++;
	return N;
}

static void tmap_search(const TexMapEntry *m, int n, double v, const TexMapEntry **prev,
                        const TexMapEntry **cur);

static inline RGB plain_filter(const Ctx *c, const Hit *h, const TextureStack *ts, Vec3 tp,
                               Vec3 n, Vec3 dir, const Pigment *const *parents, int np);

/* The filter colour of one texture at tp for a shadow ray
 * (ComputeShadowTexture); a patterned texture's is the blend of its
 * entries', as its colour is. */
static RGB texture_filter(const Ctx *c, const Hit *h, const TextureStack *ts, Vec3 tp, Vec3 n,
                          Vec3 dir, const Pigment **parents, int np)
{
	if (ts->nlayers && ts->layers[0]->pattern) {
		const Texture *tx = ts->layers[0];
		const Pigment *pat = tx->pattern;
		Vec3 tq = pat->kind == PAT_UV ? (h->has_uv ? h->uv : v3(h->p.x, h->p.y, 0))
		                              : pattern_warp(pat, tp);
		if (np >= MAX_TEX_DEPTH)
			return texture_filter(c, h, tx->tmap[0].tex, tq, n, dir, parents, np);
		parents[np] = pat;
		if (pat->kind == PAT_UV)
			return texture_filter(c, h, tx->tmap[0].tex, tq, n, dir, parents, np + 1);
		if (pat->kind == PAT_AVERAGE) {
			RGB sum = rgb(0, 0, 0);
			float total = 0;
			for (int i = 0; i < tx->ntmap; i++) {
				float w = (float)tx->tmap[i].value;
				sum = rgb_add(sum, rgb_scale(texture_filter(c, h, tx->tmap[i].tex, tq, n, dir, parents, np + 1), w));
				total += w;
			}
			return rgb_scale(sum, 1.0 / total);
		}
		double v = pattern_eval(pat, tq);
		const TexMapEntry *prev, *cur;
		tmap_search(tx->tmap, tx->ntmap, v, &prev, &cur);
		RGB r = texture_filter(c, h, cur->tex, tq, n, dir, parents, np + 1);
		if (prev != cur) {
			RGB r2 = texture_filter(c, h, prev->tex, tq, n, dir, parents, np + 1);
			double f = (v - prev->value) / (cur->value - prev->value);
			r = rgb_add(rgb_scale(r, f), rgb_scale(r2, 1.0 - f));
		}
		return r;
	}
	return plain_filter(c, h, ts, tp, n, dir, parents, np);
}

/* The filter of a plain (possibly layered) texture. */
static inline RGB plain_filter(const Ctx *c, const Hit *h, const TextureStack *ts, Vec3 tp,
                               Vec3 n, Vec3 dir, const Pigment *const *parents, int np)
{
	const Interior *in = h->info->interior;
	RGB f = rgb(1, 1, 1);
	for (int k = 0; k < ts->nlayers; k++) {
		const Texture *tx = ts->layers[k];
		Colour pc = pigment_eval_uv(tx->pigment, tp, hit_uv(h));
		f = rgb_mul(f, rgb(pc.r * pc.f + pc.t, pc.g * pc.f + pc.t, pc.b * pc.f + pc.t));
		if (in->caustics != 0) {
			Vec3 ln = n;
			/* bent from the normal facing the shadow ray, as POV-Ray has it */
			if (tx->normal && c->t->q_normal)
				ln = layer_normal(c, tx->normal, v3dot(n, dir) > 0 ? v3neg(n) : n, tp, hit_uv(h), parents, np);
			f = rgb_scale(f, 1 + pow(fabs(v3dot(ln, dir)), in->caustics));
		}
	}
	return f;
}

static RGB stack_filter(const Ctx *c, const Hit *h, const TextureStack *ts, Vec3 n, Vec3 dir)
{
	if (ts->nlayers && ts->layers[0]->pattern) {
		const Pigment *parents[MAX_TEX_DEPTH];
		return texture_filter(c, h, ts, hit_tpoint(h), n, dir, parents, 0);
	}
	return plain_filter(c, h, ts, hit_tpoint(h), n, dir, NULL, 0);
}

/* How much light one transparent blocker lets through (ComputeShadowTexture). */
static RGB blocker_filter(const Ctx *c, const Hit *h, Vec3 dir, const InteriorList *ins)
{
	const Interior *in = h->info->interior;
	const TextureStack *ts = hit_stack(h, dir);
	Vec3 n = object_normal(&h->is);
	/* slope and aoi see the normal facing the shadow ray */
	PatternHit ph = {h->p, v3dot(n, dir) > 0 ? v3neg(n) : n, dir};
	PatternHit *outer = pattern_hit_enter(&ph);
	RGB f;
	if (hit_cutaway(h, dir)) {
		/* the members' filters blended by their shares; none: no light */
		const TextureStack *tex[MAX_BLEND];
		double w[MAX_BLEND];
		int nt = cut_textures(c->t, h->info->cut_root, h->p, tex, w, 0, MAX_BLEND);
		f = rgb(0, 0, 0);
		for (int i = 0; i < nt; i++)
			if (w[i] >= c->adc)
				f = rgb_add(f, rgb_scale(stack_filter(c, h, tex[i], n, dir), w[i]));
	} else {
		f = stack_filter(c, h, ts, n, dir);
	}
	pattern_hit_leave(outer);
	if (ins_find(ins, h->info->ikey) >= 0 && in->fade_power > 0 &&
	    fabs(in->fade_distance) > EPSILON)
		f = rgb_mul(f, interior_fade(in, h->is.t));
	return f;
}

static bool is_dark(RGB c)
{
	return fabs(c.r) < EPSILON && fabs(c.g) < EPSILON && fabs(c.b) < EPSILON;
}

/* One shadow ray from p (already off the surface) toward the light, with
 * POV-Ray's restart after each transparent blocker (TracePointLightShadowRay). */
/* The last opaque blocker of each light's shadow rays, per thread: the
 * blocker of the previous shadow ray toward the same light, when it was
 * blocked, is tried first, as POV-Ray does (neighbouring points mostly
 * share their shadows). The answer is the same with or without it. */
typedef struct {
	unsigned long tracer;           /* Tracer.id the entries belong to */
	int last[MAX_SHADOW_CACHE];     /* BVH positions, -1 = none */
} ShadowCache;
static _Thread_local ShadowCache shadow_cache;

static int *shadow_slot(const Tracer *t, const Light *l)
{
	int li = (int)(l - t->scene->lights);
	if (li < 0 || li >= MAX_SHADOW_CACHE)
		return NULL;
	if (shadow_cache.tracer != t->id) {
		for (int i = 0; i < MAX_SHADOW_CACHE; i++)
			shadow_cache.last[i] = -1;
		shadow_cache.tracer = t->id;
	}
	return &shadow_cache.last[li];
}

static RGB segment_media(Ctx *c, const Ray *r, double depth, RGB col, const InteriorList *ins,
                         bool shadow);

static uint64_t ray_seed(const Ray *r);

/* The camera ray's seed, hashed when first asked for: most scenes (no
 * area light, media, crand or rainbow) never ask, and the hash was a
 * chain of six multiplications on every camera ray. */
static inline uint64_t ctx_seed(Ctx *c)
{
	if (c->seed_ray) {
		c->seed = ray_seed(c->seed_ray);
		c->seed_ray = NULL;
	}
	return c->seed;
}

static RGB shadow_ray_from(Ctx *c, const Light *l, const Vec3 *pp, const Vec3 *dirp, double depth,
                           const RGB *colp, const InteriorList *in0, double tmin, const Object *self);

static RGB shadow_ray(Ctx *c, const Light *l, const Vec3 *p, const Vec3 *dir, double depth, const RGB *col,
                      const InteriorList *in0, const Object *self)
{
	return shadow_ray_from(c, l, p, dir, depth, col, in0, 0, self);
}

/* media_attenuation: the atmosphere's media and the fog dim a light over
 * a stretch of its shadow ray outside non-hollow objects (POV-Ray's
 * ComputeShadowMedia); on a shadow ray the fog adds none of its colour. */
static RGB shadow_atmosphere(Ctx *c, const Light *l, const Ray *r, double len, RGB col,
                             const InteriorList *ins)
{
	const Tracer *t = c->t;
	if (!l->media_attenuation || !l->media_interaction || !ins_hollow(ins))
		return col;
	Colour cc = {col.r, col.g, col.b, 0, 0};
	if ((t->effects & FX_MEDIA) && t->scene->nmedia) {
		MediaEnv e = {t->scene, c->st, NULL, NULL, ctx_seed(c), 0, false, NULL, NULL, NULL};
		cc = media_apply(&e, t->scene->media, t->scene->nmedia, r, len, cc, true);
	}
	if (t->effects & FX_FOG) {
		/* atmo_fog is fog colour + attenuation * colour: keep the second */
		Colour none = {0, 0, 0, 0, 0};
		Colour added = atmo_fog(t->scene, r, len, none);
		cc = atmo_fog(t->scene, r, len, cc);
		cc.r -= added.r;
		cc.g -= added.g;
		cc.b -= added.b;
	}
	return rgb(cc.r, cc.g, cc.b);
}

/* projected_through: the distance from p to where the shadow ray toward
 * the light crosses the object first (POV-Ray's MIN_ISECT_DEPTH on), or -1
 * when it misses it or meets it only beyond the light. */
static double projected_depth(Ctx *c, const Light *l, Vec3 p, Vec3 dir, double depth)
{
	c->st->projected_tests++;
	Ray r = {p, dir};
	Isect buf[ISECT_MAX];
	int n = object_intersect(l->projected_through, &r, 1e-4, INFINITY, buf, ISECT_MAX, c->st);
	double t = INFINITY;
	for (int i = 0; i < n; i++)
		if (buf[i].t >= 1e-4 && buf[i].t < t)
			t = buf[i].t;
	return t < depth ? t : -1;
}

/* With photons, a target that refracts the light's photons casts a full
 * shadow: its caustic is the light that comes through (POV-Ray's
 * ComputeShadowColour), unless the lit object does not collect photons. */
static bool photon_blocks(const Ctx *c, const Light *l, const ObjInfo *b)
{
	const PhotonMap *m = c->t->pmap;
	if (!m || m->n == 0 || (c->lit && (c->lit->ph & PH_IGNORE)))
		return false;
	unsigned o = b->ph, lf = l->ph_flags;
	return (o & PH_TARGET) && !(o & PH_RFR_OFF) && !(lf & PH_RFR_OFF) &&
	       ((o & PH_RFR_ON) || (lf & PH_RFR_ON));
}

/* A scene whose objects are all opaque: is anything in (tmin, len) along
 * r (a shadow ray, counted)? Out of line, the walk inlined into it: the
 * one piece every lit hit's shadow rays share. */
static __attribute__((noinline)) bool shadow_blocked(Ctx *c, const Light *l, const Ray *r, double len,
                                                     double tmin, const Object *self)
{
	const Tracer *t = c->t;
	c->st->shadow_rays++;
	int *slot = shadow_slot(t, l);
	if (len > 0 && find_any(t, r, tmin, len * (1 - 1e-9), F_NO_SHADOW, c->st, slot, self)) {
		c->st->shadow_hits++;
		return true;
	}
	/* the last blocker is tried only while the rays toward this light
	 * stay blocked: after a ray that got through, the next one most
	 * likely gets through too (noise.pov: 91% of them), and its hint's
	 * box and object were tested for nothing */
	if (slot)
		*slot = -1;
	return false;
}

/* tmin: blockers nearer than this to p do not count (POV-Ray's
 * SMALL_TOLERANCE, for a start point that is not offset off a surface).
 * self (may be NULL): an object the ray cannot meet (shadow_self), left
 * out of the all-opaque search. */
static RGB shadow_ray_from(Ctx *c, const Light *l, const Vec3 *pp, const Vec3 *dirp, double depth,
                           const RGB *colp, const InteriorList *in0, double tmin, const Object *self)
{
	const Tracer *t = c->t;
	Vec3 p = *pp, dir = *dirp;
	RGB col = *colp;
	const double shadow_tolerance = 1e-3;   /* POV-Ray's SHADOW_TOLERANCE */
	/* a projected_through light arrives only through its object, and
	 * only blockers before the object shadow it (POV-Ray: nearer than the
	 * object's crossing less SMALL_TOLERANCE); a shadowless one is not
	 * tested further */
	double skip = 0;
	if (l->projected_through) {
		double pt = projected_depth(c, l, p, dir, depth);
		if (pt < 0)
			return rgb(0, 0, 0);
		if (l->shadowless)
			return col;
		skip = depth - pt + 1e-3;
	}
	if (!t->any_caster) {
		c->st->shadow_rays++;    /* POV-Ray still counts the search */
		if (l->media_attenuation && depth > shadow_tolerance) {
			Ray r = {p, dir};
			col = shadow_atmosphere(c, l, &r, depth, col, in0);
		}
		return col;
	}
	if (t->all_opaque) {
		Ray r = {p, dir};
		if (shadow_blocked(c, l, &r, depth - skip, tmin, self))
			return rgb(0, 0, 0);
		if (l->media_attenuation && depth > shadow_tolerance)
			col = shadow_atmosphere(c, l, &r, depth, col, in0);
		return col;
	}
	InteriorList ins;
	ins_copy(&ins, in0);
	/* All the crossings up to the light from one walk, taken in order as
	 * if each blocker's restart had found them: one beyond the point the
	 * last blocker's restart starts from is the next (a walk per blocker
	 * cost nested.pov a third of its searches). More than fit: a walk per
	 * blocker. */
	Isect xs[SHADOW_BATCH];
	int nx = -1, ix = 0;
	Vec3 p0 = p;
	double idd = 0;
	if (depth - skip > 0 && t->shadow_batch) {
		Ray r0 = {p, dir};
		nx = find_all(t, &r0, tmin, (depth - skip) * (1 - 1e-9), F_NO_SHADOW, xs, SHADOW_BATCH, c->st);
		idd = 1 / v3dot(dir, dir);
	}
	for (int step = 0; step < MAX_SHADOW_STEPS; step++) {
		c->st->shadow_rays++;
		Ray r = {p, dir};
		Hit h;
		if (depth - skip <= 0)
			break;
		if (nx >= 0) {
			double s = 0;
			Vec3 q = p;
			for (; ix < nx; ix++) {
				q = v3madd(p0, dir, xs[ix].t);
				if ((s = v3dot(v3sub(q, p), dir) * idd) > 0)
					break;
			}
			if (ix == nx)
				break;
			h.is = xs[ix++];
			h.is.t = s;
			hit_complete(t, &h, q, c->st);
		} else if (!find_nearest(t, &r, step ? 0 : tmin, (depth - skip) * (1 - 1e-9), F_NO_SHADOW, &h,
		                         c->st)) {
			break;
		}
		c->st->shadow_hits++;
		col = h.info->opaque || photon_blocks(c, l, h.info) ? rgb(0, 0, 0)
		                                                   : rgb_mul(col, blocker_filter(c, &h, dir, &ins));
		if (is_dark(col) && h.info->shadow_stop)
			return rgb(0, 0, 0);
		/* the media of the interiors the segment ran through (POV-Ray's
		 * ComputeShadowColour; nothing between the last blocker and the
		 * light) */
		if ((t->effects & FX_MEDIA) && ins.n && ins_hollow(&ins))
			col = segment_media(c, &r, h.is.t, col, &ins, true);
		if (l->media_attenuation)
			col = shadow_atmosphere(c, l, &r, h.is.t, col, &ins);
		int at = ins_find(&ins, h.info->ikey);
		if (at >= 0)
			ins_remove(&ins, at);
		else
			ins_push(&ins, h.info);
		Vec3 ng = object_normal(&h.is);
		p = offset_origin(h.p, ng, hit_error(&h, &r), dir);
		depth -= h.is.t;
	}
	if (l->media_attenuation && depth > shadow_tolerance) {
		Ray r = {p, dir};
		col = shadow_atmosphere(c, l, &r, depth, col, &ins);
	}
	return col;
}

/* ---- media ------------------------------------------------------------ */

typedef struct { Ctx *c; const InteriorList *ins; } MediaUser;

static RGB area_shadow(Ctx *c, const Light *l, Vec3 p, Vec3 ng, double err, Vec3 ldir,
                       RGB col, const InteriorList *ins, int salt, double tmin);

/* The light reaching a media sample: TestShadow's point shadow ray from
 * the sample toward the light's centre, through the interiors the viewing
 * ray is in. */
static RGB media_light(void *user, const Light *l, Vec3 p, Vec3 *to)
{
	MediaUser *mu = user;
	LightRay lr = shade_light_ray_centre(l, p);
	*to = lr.dir;
	if (is_dark(lr.colour))
		return rgb(0, 0, 0);
	if ((l->shadowless || !(mu->c->t->effects & FX_SHADOWS)) && !(l->projected_through && mu->c->t->q_shadow))
		return lr.colour;
	if (light_is_area(l) && mu->c->t->q_area)
		return area_shadow(mu->c, l, p, v3(0, 0, 0), 0, lr.dir, lr.colour, mu->ins, 977, 0.001);
	return shadow_ray_from(mu->c, l, &p, &lr.dir, lr.depth, &lr.colour, mu->ins, 0.001, NULL);
}

/* The media of the interiors `ins` over [0, depth] along r. */
static RGB segment_media(Ctx *c, const Ray *r, double depth, RGB col, const InteriorList *ins,
                         bool shadow)
{
	const Media *ms[64];
	int n = 0;
	for (int i = 0; i < ins->n; i++)
		for (int k = 0; k < ins->e[i].in->nmedia && n < 64; k++)
			ms[n++] = ins->e[i].in->media[k];
	if (!n)
		return col;
	MediaUser mu = {c, ins};
	MediaEnv e = {c->t->scene, c->st, shadow ? NULL : media_light, &mu, ctx_seed(c), 0, false, NULL, NULL, NULL};
	Colour in = {col.r, col.g, col.b, 0, 0};
	Colour out = media_apply(&e, ms, n, r, depth, in, shadow);
	return rgb(out.r, out.g, out.b);
}

/* end: the object the segment ends on (NULL: none), whose lights scatter */
static Colour media_over(Ctx *c, const Media *const *ms, int n, const Ray *r, double depth,
                         Colour col, const InteriorList *ins, const ObjInfo *end)
{
	MediaUser mu = {c, ins};
	MediaEnv e = {c->t->scene, c->st, media_light, &mu, ctx_seed(c),
	              end ? end->group : 0, end ? end->no_global : false,
	              c->t->mmap, &c->t->ps, NULL};
	return media_apply(&e, ms, n, r, depth, col, false);
}

/* A reproducible uniform number in [0,1) from the camera ray and the sample. */
static double jitter01(uint64_t seed, int u, int v, int salt)
{
	uint64_t x = seed ^ ((uint64_t)(unsigned)u * 0x9e3779b97f4a7c15ULL) ^
	             ((uint64_t)(unsigned)v * 0xc2b2ae3d27d4eb4fULL) ^ ((uint64_t)(unsigned)salt << 40);
	x ^= x >> 30;
	x *= 0xbf58476d1ce4e5b9ULL;
	x ^= x >> 27;
	x *= 0x94d049bb133111ebULL;
	x ^= x >> 31;
	return (double)(x >> 11) * (1.0 / 9007199254740992.0);
}

typedef struct {
	Ctx *c;
	const Light *l;
	Vec3 p, ng;
	double err;
	Vec3 axis1, axis2;
	RGB col;
	const InteriorList *ins;
	RGB *grid;                      /* MAX_AREA_GRID cached samples ... */
	int *key;                       /* ... and the cell + 1 of each (0 = none) */
	int salt;
	double tmin;                    /* see shadow_ray_from */
} AreaCtx;

static RGB area_sample(AreaCtx *a, int u, int v)
{
	const Light *l = a->l;
	int cell = u * l->n2 + v, slot = cell % MAX_AREA_GRID;
	if (a->key[slot] == cell + 1)
		return a->grid[slot];
	double ju = u, jv = v;
	if (l->jitter) {
		ju += jitter01(ctx_seed(a->c), u, v, a->salt) - 0.5;
		jv += jitter01(ctx_seed(a->c), v, u, a->salt + 1) - 0.5;
	}
	Vec3 off;
	if (l->circular) {
		ju = ju / (l->n1 - 1) - 0.5 + 0.001;
		jv = jv / (l->n2 - 1) - 0.5 + 0.001;
		double s = maxd(fabs(ju), fabs(jv)) / sqrt(ju * ju + jv * jv);
		off = v3add(v3scale(a->axis1, ju * s), v3scale(a->axis2, jv * s));
	} else {
		Vec3 o1 = l->n1 > 1 ? v3scale(a->axis1, ju / (l->n1 - 1) - 0.5) : v3(0, 0, 0);
		Vec3 o2 = l->n2 > 1 ? v3scale(a->axis2, jv / (l->n2 - 1) - 0.5) : v3(0, 0, 0);
		off = v3add(o1, o2);
	}
	Vec3 dir;
	double depth;
	shade_light_geometry(l, a->p, off, &dir, &depth);
	Vec3 o = offset_origin(a->p, a->ng, a->err, dir);
	RGB r = shadow_ray_from(a->c, l, &o, &dir, depth, &a->col, a->ins, a->tmin, NULL);
	a->grid[slot] = r;
	a->key[slot] = cell + 1;
	return r;
}

static double colour_distance(RGB a, RGB b)
{
	return fabs(a.r - b.r) + fabs(a.g - b.g) + fabs(a.b - b.b);
}

/* POV-Ray's recursive corner subdivision (§2.6): the mean of 4 corners, or
 * of 4 sub-rectangles when the region is larger than a cell and either the
 * adaptive depth is not reached or two neighbouring corners differ. */
static RGB area_region(AreaCtx *a, int u1, int v1, int u2, int v2, int level)
{
	RGB s[4] = {area_sample(a, u1, v1), area_sample(a, u2, v1),
	            area_sample(a, u1, v2), area_sample(a, u2, v2)};
	if ((u2 - u1 > 1 || v2 - v1 > 1) &&
	    (level < a->l->adaptive || colour_distance(s[0], s[1]) > 0.1 ||
	     colour_distance(s[1], s[3]) > 0.1 || colour_distance(s[3], s[2]) > 0.1 ||
	     colour_distance(s[2], s[0]) > 0.1)) {
		int um0 = (int)floor((u1 + u2) / 2.0), um1 = (int)ceil((u1 + u2) / 2.0);
		int vm0 = (int)floor((v1 + v2) / 2.0), vm1 = (int)ceil((v1 + v2) / 2.0);
		s[0] = area_region(a, u1, v1, um0, vm0, level + 1);
		s[1] = area_region(a, um1, v1, u2, vm0, level + 1);
		s[2] = area_region(a, u1, vm1, um0, v2, level + 1);
		s[3] = area_region(a, um1, vm1, u2, v2, level + 1);
	}
	return rgb_scale(rgb_add(rgb_add(s[0], s[1]), rgb_add(s[2], s[3])), 0.25);
}

/* Never inlined: its cache is 28 KB of stack, which inlined into shade()
 * every recursion level would carry, light or no light (at
 * max_trace_level 256 that overflowed a thread's 8 MB stack). */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static RGB area_shadow(Ctx *c, const Light *l, Vec3 p, Vec3 ng, double err, Vec3 ldir,
                       RGB col, const InteriorList *ins, int salt, double tmin)
{
	/* A sample shared by neighbouring regions is traced once. A light of
	 * more cells shares slots (cell mod MAX_AREA_GRID); the subdivision is
	 * depth-first, so the samples it reuses are recent and few are lost. */
	RGB grid[MAX_AREA_GRID];
	int key[MAX_AREA_GRID];
	int cells = l->n1 * l->n2;
	AreaCtx a = {c, l, p, ng, err, l->axis1, l->axis2, col, ins, grid, key, salt, tmin};
	memset(key, 0, (size_t)(cells < MAX_AREA_GRID ? cells : MAX_AREA_GRID) * sizeof *key);
	if (l->orient) {
		double len = v3len(l->axis1);
		Vec3 up = fabs(fabs(ldir.z) - 1) < 0.01 ? v3(0, 1, 0) : v3(0, 0, 1);
		a.axis1 = v3scale(v3norm(v3cross(ldir, up)), len);
		a.axis2 = v3scale(v3norm(v3cross(ldir, a.axis1)), len);
	}
	return area_region(&a, 0, 0, l->n1 - 1, l->n2 - 1, 0);
}

/* ---- shading ----------------------------------------------------------- */

typedef struct {
	Ctx *c;
	const Hit *h;
	Vec3 D, ng;                     /* incoming direction, geometric normal */
	double err;
	const InteriorList *ins;
	int level;
	unsigned hist;                  /* H_* of the incoming ray */
	RGB light_col[MAX_LIGHT_CACHE]; /* shadowed light colour, shared by layers */
	bool light_done[MAX_LIGHT_CACHE];
	Vec3 N;                         /* the geometric normal facing the ray */
	double weight;
	bool alpha_bg;
	const Pigment *parents[MAX_TEX_DEPTH];   /* patterned textures above, outermost first */
	int nparents;
} Surface;


/* The object a shadow ray from hit h toward dir cannot meet again, so need
 * not test: a plane (a line crosses it once, at the start point), a
 * sphere or box when the ray leaves it outward (it stays on the far side
 * of the tangent plane, which the convex solid lies behind; a transform
 * keeps that, clipping only takes surface away). ng is object_normal's
 * (flipped for an inverse object). NULL for every other hit; only a
 * primitive the BVH holds itself is ever skipped (visit_any compares). */
static const Object *shadow_self(const Hit *h, Vec3 ng, Vec3 dir)
{
	const Object *o = h->is.obj;
	int k = o->ops->kind;
	if (k == SHAPE_PLANE)
		return o;
	if (k != SHAPE_SPHERE && k != SHAPE_BOX)
		return NULL;
	double d = v3dot(dir, ng);
	return (o->inverse ? d < 0 : d > 0) ? o : NULL;
}

/* The light after shadows (TraceShadowRay), computed once per hit. The
 * light ray comes as values, not by address: lights() keeps them in
 * registers, where a LightRay in memory was written field by field and
 * read back with 16-byte loads that waited for those stores (the noise
 * scene: docs/performance.md, run 12b). */
static inline __attribute__((always_inline)) RGB lit_colour(Surface *sf, int li, const Light *l, Vec3 ldir,
                                                            double depth, RGB col)
{
	if (li < MAX_LIGHT_CACHE && sf->light_done[li])
		return sf->light_col[li];
	Ctx *c = sf->c;
	c->lit = sf->h->info;
	if ((!l->shadowless && (c->t->effects & FX_SHADOWS)) || (l->projected_through && c->t->q_shadow)) {
		/* radiosity sample rays see area lights as points (POV-Ray drops
		 * Q_AREA_LIGHT for them) */
		if (light_is_area(l) && c->t->q_area && !(sf->hist & H_RAD)) {
			col = area_shadow(c, l, sf->h->p, sf->ng, sf->err, ldir, col, sf->ins,
			                  sf->level * 131 + li * 7, 0);
		} else {
			Vec3 o = offset_origin(sf->h->p, sf->ng, sf->err, ldir);
			const Object *self = shadow_self(sf->h, sf->ng, ldir);
			const Tracer *t = c->t;
			if (t->all_opaque && t->any_caster && !l->projected_through) {
				/* shadow_ray_from's all-opaque case, without its set-up */
				Ray r = {o, ldir};
				if (shadow_blocked(c, l, &r, depth, 0, self))
					col = rgb(0, 0, 0);
				else if (l->media_attenuation && depth > 1e-3)
					col = shadow_atmosphere(c, l, &r, depth, col, sf->ins);
			} else {
				Vec3 d = ldir;
				RGB lc = col;
				col = shadow_ray(c, l, &o, &d, depth, &lc, sf->ins, self);
			}
		}
	}
	if (li < MAX_LIGHT_CACHE) {
		sf->light_done[li] = true;
		sf->light_col[li] = col;
	}
	return col;
}

/* crand's random amount for light li at this hit: POV-Ray draws it from a
 * per-thread generator, snell from the camera ray (c->seed), the hit point
 * and the light, so the picture is the same for any thread count or tile. */
static double crand01(Ctx *c, Vec3 p, int li, int level)
{
	double v[3] = {p.x, p.y, p.z};
	uint64_t h = ctx_seed(c);
	for (int i = 0; i < 3; i++) {
		uint64_t b;
		memcpy(&b, &v[i], sizeof b);
		h = (h ^ b) * 0x100000001b3ULL;
		h ^= h >> 29;
	}
	return jitter01(h, li, level, 0x6372);
}

/* area_illumination (ComputeFullAreaDiffuseLight): every sample of the
 * area light shades the point as a light of its own, with its own
 * direction and attenuation and 1/(n1 n2) of the light, all of them
 * dimmed by the one area shadow already found (col). Each sample draws
 * its own crand amount; iridescence tints each sample, but POV-Ray takes
 * its angle from the light's centre direction (cdir), not the sample's. */
static RGB area_illuminate(Surface *sf, const Light *l, const Finish *f, Vec3 N, RGB pig, double att,
                           RGB col, Vec3 cdir, bool dbl, int salt, int li, double film)
{
	Ctx *c = sf->c;
	Vec3 p = sf->h->p;
	Vec3 a1 = l->axis1, a2 = l->axis2;
	if (l->orient) {
		double len = v3len(l->axis1);
		Vec3 up = fabs(fabs(cdir.z) - 1) < 0.01 ? v3(0, 1, 0) : v3(0, 0, 1);
		a1 = v3scale(v3norm(v3cross(cdir, up)), len);
		a2 = v3scale(v3norm(v3cross(cdir, a1)), len);
	}
	RGB each = rgb_scale(col, 1.0 / ((double)l->n1 * l->n2));
	RGB sum = rgb(0, 0, 0);
	for (int v = 0; v < l->n2; v++)
		for (int u = 0; u < l->n1; u++) {
			double ju = u, jv = v;
			if (l->jitter) {
				ju += jitter01(ctx_seed(c), u, v, salt) - 0.5;
				jv += jitter01(ctx_seed(c), v, u, salt + 1) - 0.5;
			}
			Vec3 off;
			if (l->circular) {
				ju = ju / (l->n1 - 1) - 0.5 + 0.001;
				jv = jv / (l->n2 - 1) - 0.5 + 0.001;
				double k = maxd(fabs(ju), fabs(jv)) / sqrt(ju * ju + jv * jv);
				off = v3add(v3scale(a1, ju * k), v3scale(a2, jv * k));
			} else {
				Vec3 o1 = l->n1 > 1 ? v3scale(a1, ju / (l->n1 - 1) - 0.5) : v3(0, 0, 0);
				Vec3 o2 = l->n2 > 1 ? v3scale(a2, jv / (l->n2 - 1) - 0.5) : v3(0, 0, 0);
				off = v3add(o1, o2);
			}
			Vec3 dir;
			double depth;
			shade_light_geometry(l, p, off, &dir, &depth);
			RGB lc = rgb_scale(each, shade_light_attenuation(l, p, dir, depth));
			bool back = false;
			if (!dbl && v3dot(N, dir) < EPSILON) {
				if (f->diffuse_back == 0)
					continue;
				back = true;
			}
			c->st->area_lit_samples++;
			RGB one = shade_diffuse(f, N, dir, pig, lc, att, back);
			if (f->crand > 0 && (back ? f->diffuse_back : f->diffuse) > 0) {
				double r = crand01(c, p, li * 4099 + v * l->n1 + u + 1, sf->level) * f->crand;
				one = rgb_add(one, rgb_scale(rgb_mul(pig, lc), -r));
			}
			if (!l->shadowless && !back && !(sf->hist & H_RAD)) {
				if (f->phong > 0)
					one = rgb_add(one, shade_phong(f, sf->D, N, dir, pig, lc));
				if (f->specular > 0)
					one = rgb_add(one, shade_specular(f, sf->D, N, dir, pig, lc));
			}
			if (f->irid > 0)
				one = rgb_mul(one, shade_irid(f, film, c->t->scene->settings.irid_wavelength, cdir, sf->D, N));
			sum = rgb_add(sum, one);
		}
	return sum;
}

/* Diffuse, phong and specular from every light (ComputeDiffuseLight),
 * each light's sum tinted by iridescence (ComputeIridColour). Compiled
 * twice, with and without the --trace-pixel log (lights() picks): without it,
 * nothing keeps each light's terms apart for the log, and the loop's
 * values stay in registers. */
static inline __attribute__((always_inline)) RGB lights_any(Surface *sf, const Finish *f, Vec3 N, RGB pig,
                                                            double att, const bool logged)
{
	const Scene *s = sf->c->t->scene;
	FILE *log = logged ? sf->c->log : NULL;
	RGB sum = rgb(0, 0, 0);
	const ObjInfo *oi = sf->h->info;
	bool dbl = oi->flags & F_DOUBLE_ILLUM;
	double film = f->irid > 0 ? shade_irid_thickness(f, sf->h->p, s->settings.noise_generator) : 0;
	for (int i = 0; i < s->nlights; i++) {
		const Light *l = &s->lights[i];
		/* light groups (POV-Ray's global and local lights) */
		if (l->group ? l->group != oi->group : oi->no_global)
			continue;
		LightRay lr = shade_light_ray_centre(l, sf->h->p);
		/* area_illumination attenuates each sample instead (radiosity
		 * sample rays see area lights as points); POV-Ray then also skips
		 * the test for a light behind the surface, area light or not */
		bool full = l->area_illumination && light_is_area(l) && sf->c->t->q_area &&
		            !(sf->hist & H_RAD);
		if (full)
			lr.colour = l->colour;
		if (is_dark(lr.colour))
			continue;
		bool back = false;
		if (!dbl && !l->area_illumination && v3dot(N, lr.dir) < EPSILON) {
			if (f->diffuse_back == 0)
				continue;       /* behind the surface: no shadow ray either */
			back = true;
		}
		RGB col = lit_colour(sf, i, l, lr.dir, lr.depth, lr.colour);
		if (!(fabs(col.r) > EPSILON || fabs(col.g) > EPSILON || fabs(col.b) > EPSILON))
			continue;
		if (full) {
			RGB a = area_illuminate(sf, l, f, N, pig, att, col, lr.dir, dbl, sf->level * 131 + i * 7 + 3, i,
			                        film);
			sum = rgb_add(sum, a);
			if (log) {
				indent(log, sf->level);
				fprintf(log, "light %d:", i);
				log_rgb(log, "light", col);
				log_rgb(log, "area_illumination", a);
				fputc('\n', log);
			}
			continue;
		}
		RGB d = shade_diffuse(f, N, lr.dir, pig, col, att, back);
		if (f->crand > 0 && (back ? f->diffuse_back : f->diffuse) > 0) {
			double u = crand01(sf->c, sf->h->p, i, sf->level) * f->crand;
			d = rgb_add(d, rgb_scale(rgb_mul(pig, col), -u));
		}
		RGB ph = rgb(0, 0, 0), sp = rgb(0, 0, 0);
		/* no highlights for radiosity sample rays (POV-Ray: they make splotches) */
		if (!l->shadowless && !back && !(sf->hist & H_RAD)) {
			if (f->phong > 0)
				ph = shade_phong(f, sf->D, N, lr.dir, pig, col);
			if (f->specular > 0)
				sp = shade_specular(f, sf->D, N, lr.dir, pig, col);
		}
		RGB one = rgb_add(d, rgb_add(ph, sp)), irid = rgb(1, 1, 1);
		if (f->irid > 0) {
			irid = shade_irid(f, film, s->settings.irid_wavelength, lr.dir, sf->D, N);
			one = rgb_mul(one, irid);
		}
		sum = rgb_add(sum, one);
		if (log) {
			indent(log, sf->level);
			fprintf(log, "light %d:", i);
			log_rgb(log, "light", col);
			log_rgb(log, "diffuse", d);
			log_rgb(log, "phong", ph);
			log_rgb(log, "specular", sp);
			if (f->irid > 0) {
				fprintf(log, " film=%.6g", film);
				log_rgb(log, "irid", irid);
			}
			fputc('\n', log);
		}
	}
	return sum;
}

static inline __attribute__((always_inline)) RGB lights(Surface *sf, const Finish *f, Vec3 N, RGB pig,
                                                        double att)
{
	return sf->c->log ? lights_any(sf, f, N, pig, att, true) : lights_any(sf, f, N, pig, att, false);
}

/* The photons lighting one hit, gathered once for all its layers. */
typedef struct {
	bool done;
	int n;
	double r;
	const Photon **list;
} PhotonGathered;

/* ComputePhotonDiffuseLight: each photon near the hit is a small light
 * from the direction it came from, its flux spread over the gather disc;
 * the cosine it arrived at is divided out (it is counted again by the
 * diffuse term), no more than tenfold. */
static RGB photon_light(Surface *sf, PhotonGathered *pg, const Finish *f, Vec3 LN, RGB pig,
                        double att)
{
	const Tracer *t = sf->c->t;
	if (f->diffuse == 0 && f->diffuse_back == 0 && f->specular == 0 && f->phong == 0)
		return rgb(0, 0, 0);
	sf->c->st->photon_gathers++;
	if (!pg->done) {
		pg->n = photon_gather(t->pmap, &t->ps, sf->h->p, LN, pg->list, &pg->r);
		pg->done = true;
	}
	bool dbl = sf->h->info->flags & F_DOUBLE_ILLUM;
	RGB sum = rgb(0, 0, 0);
	for (int j = 0; j < pg->n; j++) {
		RGB lc = photon_colour(pg->list[j]);
		Vec3 L = photon_direction(pg->list[j]);
		double a = v3dot(sf->N, L);
		if (a > 1)
			a = 1;
		if (a < 0.1)
			a = 0.1;
		lc = rgb_scale(lc, 1.0 / fabs(a));
		bool back = false;
		if (!dbl && v3dot(LN, L) < EPSILON) {
			if (f->diffuse_back == 0)
				continue;
			back = true;
		}
		RGB d = shade_diffuse(f, LN, L, pig, lc, att, back);
		if (!(sf->hist & H_RAD) && !back) {
			if (f->phong > 0)
				d = rgb_add(d, shade_phong(f, sf->D, LN, L, pig, lc));
			if (f->specular > 0)
				d = rgb_add(d, shade_specular(f, sf->D, LN, L, pig, lc));
		}
		sum = rgb_add(sum, d);
	}
	return rgb_scale(sum, 1.0 / (3.14159265358979323846 * pg->r * pg->r));
}

static Colour trace_ray(Ctx *c, const Ray *ray, int level, double weight, RayKind kind,
                        unsigned hist, const InteriorList *ins, bool alpha_bg);
static Colour trace_rad_ray(Ctx *c, const Ray *ray, int level, double weight, const InteriorList *ins);

/* D mirrored about N (ComputeReflection), unit; when a perturbed N sends
 * it below the surface of raw normal rawN, it is mirrored back above. */
static Vec3 reflect_dir(Vec3 D, Vec3 N, Vec3 rawN)
{
	Vec3 M = v3madd(D, N, -2 * v3dot(D, N));
	double n = v3dot(M, rawN);
	if (n < 0) {
		if (v3dot(M, N) < 0)
			M = v3madd(D, rawN, -2 * v3dot(D, rawN));
		else
			M = v3madd(M, rawN, -2 * n);
	}
	return v3norm(M);
}

/* Mirror ray about N, traced one level deeper and tinted by the finish's
 * iridescence (f may be NULL: none). */
static Colour reflect_ray(Surface *sf, const Finish *f, Vec3 N, Vec3 rawN, double weight)
{
	Vec3 M = reflect_dir(sf->D, N, rawN);
	sf->c->st->reflected_rays++;
	Ray r = {offset_origin(sf->h->p, sf->ng, sf->err, M), M};
	Colour col = trace_ray(sf->c, &r, sf->level, weight, K_REFLECT, H_REFL | (sf->hist & (H_REFR | H_RAD)),
	                       sf->ins, false);
	if (f && f->irid > 0) {
		const Settings *g = &sf->c->t->scene->settings;
		RGB k = shade_irid(f, shade_irid_thickness(f, sf->h->p, g->noise_generator),
		                   g->irid_wavelength, M, sf->D, N);
		col = (Colour){col.r * k.r, col.g * k.g, col.b * k.b, 0, 0};
	}
	return col;
}

/* The POV-Ray ratio used by the Fresnel reflectivity (ComputeRelativeIOR). */
static double fresnel_ior(const InteriorList *ins, const ObjInfo *oi)
{
	double n = ior_of(oi->interior);
	if (ins->n == 0)
		return n;
	if (ins_find(ins, oi->ikey) >= 0)
		return ins->n == 1 ? 1.0 / n : ior_of(ins->e[ins->n - 1].in) / n;
	return n / ior_of(ins->e[ins->n - 1].in);
}

/* ---- dispersion ---------------------------------------------------------- */

/* POV-Ray's spectrum (colour/spectral.cpp): 380 to 730 nm cut into equal
 * bands; a band refracts with ior x dispersion^-((wl - 555) / 350) and
 * carries the colour its slice of the spectrum integrates to, from this
 * table of the running integral every 5 nm from 375 nm (POV-Ray's third
 * variant, its old hue formula made a table). */
#define SPEC_VIOLET 380.0
#define SPEC_WIDTH 350.0
static const float spectral_integral[74][3] = {
	{0.0000, 0.0000, 0.0000}, {0.0009, 0.0000, 0.0038}, {0.0029, 0.0000, 0.0113}, {0.0058, 0.0000, 0.0222},
	{0.0094, 0.0000, 0.0363}, {0.0135, 0.0000, 0.0534}, {0.0178, 0.0000, 0.0734}, {0.0223, 0.0000, 0.0960},
	{0.0267, 0.0000, 0.1210}, {0.0308, 0.0000, 0.1482}, {0.0344, 0.0000, 0.1775}, {0.0374, 0.0000, 0.2085},
	{0.0394, 0.0000, 0.2412}, {0.0404, 0.0000, 0.2753}, {0.0404, 0.0000, 0.3106}, {0.0404, 0.0000, 0.3470},
	{0.0404, 0.0000, 0.3841}, {0.0404, 0.0000, 0.4219}, {0.0404, 0.0000, 0.4600}, {0.0404, 0.0000, 0.4984},
	{0.0404, 0.0000, 0.5368}, {0.0404, 0.0000, 0.5750}, {0.0404, 0.0000, 0.6128}, {0.0404, 0.0000, 0.6500},
	{0.0404, 0.0000, 0.6864}, {0.0404, 0.0045, 0.7218}, {0.0404, 0.0131, 0.7560}, {0.0404, 0.0256, 0.7888},
	{0.0404, 0.0417, 0.8200}, {0.0404, 0.0612, 0.8494}, {0.0404, 0.0839, 0.8768}, {0.0404, 0.1095, 0.9020},
	{0.0404, 0.1378, 0.9248}, {0.0404, 0.1684, 0.9449}, {0.0404, 0.2013, 0.9623}, {0.0404, 0.2360, 0.9767},
	{0.0404, 0.2724, 0.9878}, {0.0404, 0.3102, 0.9956}, {0.0404, 0.3492, 0.9997}, {0.0404, 0.3891, 1.0000},
	{0.0429, 0.4297, 1.0000}, {0.0502, 0.4707, 1.0000}, {0.0620, 0.5119, 1.0000}, {0.0780, 0.5530, 1.0000},
	{0.0979, 0.5937, 1.0000}, {0.1215, 0.6340, 1.0000}, {0.1483, 0.6733, 1.0000}, {0.1781, 0.7117, 1.0000},
	{0.2105, 0.7487, 1.0000}, {0.2454, 0.7841, 1.0000}, {0.2823, 0.8178, 1.0000}, {0.3210, 0.8494, 1.0000},
	{0.3611, 0.8786, 1.0000}, {0.4024, 0.9054, 1.0000}, {0.4446, 0.9293, 1.0000}, {0.4873, 0.9501, 1.0000},
	{0.5302, 0.9677, 1.0000}, {0.5731, 0.9817, 1.0000}, {0.6155, 0.9919, 1.0000}, {0.6573, 0.9981, 1.0000},
	{0.6982, 1.0000, 1.0000}, {0.7377, 1.0000, 1.0000}, {0.7756, 1.0000, 1.0000}, {0.8116, 1.0000, 1.0000},
	{0.8454, 1.0000, 1.0000}, {0.8767, 1.0000, 1.0000}, {0.9052, 1.0000, 1.0000}, {0.9306, 1.0000, 1.0000},
	{0.9525, 1.0000, 1.0000}, {0.9707, 1.0000, 1.0000}, {0.9849, 1.0000, 1.0000}, {0.9947, 1.0000, 1.0000},
	{0.9998, 1.0000, 1.0000}, {1.0000, 1.0000, 1.0000},
};

static float band_wavelength(int i, int n)
{
	return (float)(SPEC_VIOLET + SPEC_WIDTH * (((float)i + 0.5) / (float)n));
}

static double band_ior(float wl, double ior, double disp)
{
	return ior * pow(disp, -(wl - (SPEC_VIOLET + SPEC_WIDTH / 2)) / SPEC_WIDTH);
}

static RGB spectral_at(double wl)
{
	double o = (wl - 375.0) / 5.0;
	o = o < 0 ? 0 : o > 73 ? 73 : o;
	int i = (int)o < 72 ? (int)o : 72;
	float f = (float)(o - i);
	const float *a = spectral_integral[i], *b = spectral_integral[i + 1];
	return rgb((1 - f) * a[0] + f * b[0], (1 - f) * a[1] + f * b[1], (1 - f) * a[2] + f * b[2]);
}

static RGB band_hue(int i, int n)
{
	float wl = band_wavelength(i, n), bw = (float)(SPEC_WIDTH / (float)n);
	RGB hi = spectral_at(wl + bw / 2), lo = spectral_at(wl - bw / 2);
	float k = (float)(SPEC_WIDTH / bw);
	return rgb((float)(hi.r - lo.r) * k, (float)(hi.g - lo.g) * k, (float)(hi.b - lo.b) * k);
}

/* The ratios of ior and of dispersion at a crossing of oi's surface, and
 * the interiors beyond it (ComputeRefraction's bookkeeping): nested objects
 * count as outside their container, an overlap as the last one entered.
 * *bands gets how many bands a dispersed ray splits into. */
static double crossing(const InteriorList *ins, const ObjInfo *oi, InteriorList *nins,
                       double *disp, int *bands)
{
	ins_copy(nins, ins);
	const Interior *in = oi->interior;
	double n_I = ior_of(in), d_I = disp_of(in);
	*bands = in->disp_samples;
	int at = ins_find(nins, oi->ikey);
	if (nins->n == 0) {
		ins_push(nins, oi);
		*disp = 1.0 / d_I;
		return 1.0 / n_I;
	}
	if (at == nins->n - 1) {
		ins_remove(nins, at);
		if (nins->n == 0) {
			*disp = d_I;
			return n_I;
		}
		const Interior *out = nins->e[nins->n - 1].in;
		*disp = d_I / disp_of(out);
		if (out->disp_samples > *bands)
			*bands = out->disp_samples;
		return n_I / ior_of(out);
	}
	if (at >= 0) {
		ins_remove(nins, at);   /* leaving an overlap: pass straight through */
		*disp = 1.0;
		return 1.0;
	}
	const Interior *top = nins->e[nins->n - 1].in;
	*disp = disp_of(top) / d_I;
	ins_push(nins, oi);
	return ior_of(top) / n_I;
}

/* Heckbert's refraction of D at ratio eta about N; false on total
 * internal reflection. */
static bool refract_dir(Vec3 D, Vec3 N, double eta, Vec3 *T)
{
	double cn = v3dot(D, N);
	Vec3 ln = N;
	if (cn <= 0)
		cn = -cn;
	else
		ln = v3neg(N);
	double k = 1 + eta * eta * (cn * cn - 1);
	if (k < 0)
		return false;
	*T = v3norm(v3add(v3scale(D, eta), v3scale(ln, eta * cn - sqrt(k))));
	return true;
}

/* Transmitted or refracted ray (ComputeRefraction); returns true on total
 * internal reflection, with the mirror colour in *out. A dispersing
 * surface sends one ray per band (a ray already of one band keeps it),
 * each weighted by its band's hue; as in POV-Ray it then reports no total
 * internal reflection, and bands reflected inside are traced as the
 * unsplit ray. */
static bool refract_ray(Surface *sf, const Finish *f, Vec3 N, Vec3 rawN, double weight, bool alpha_bg,
                        Colour *out)
{
	InteriorList nins;
	double disp;
	int bands;
	double eta = crossing(sf->ins, sf->h->info, &nins, &disp, &bands);
	Vec3 D = sf->D;
	unsigned hist = H_REFR | (sf->hist & (H_REFL | H_RAD));
	Ctx *c = sf->c;
	if (fabs(eta - 1) < EPSILON && fabs(disp - 1) < EPSILON) {
		c->st->transmitted_rays++;
		Ray r = {offset_origin(sf->h->p, sf->ng, sf->err, D), D};
		*out = trace_ray(c, &r, sf->level, weight, K_TRANSMIT, hist, &nins, alpha_bg);
		return false;
	}
	if (fabs(disp - 1) >= EPSILON && c->band == 0) {
		c->st->dispersed_rays++;
		RGB sum = rgb(0, 0, 0);
		for (int i = 0; i < bands; i++) {
			float wl = band_wavelength(i, bands);
			Vec3 T;
			Colour bc;
			if (!refract_dir(D, N, band_ior(wl, eta, disp), &T)) {
				c->st->total_internal++;
				bc = reflect_ray(sf, f, N, rawN, weight);
			} else {
				c->st->refracted_rays++;
				Ray r = {offset_origin(sf->h->p, sf->ng, sf->err, T), T};
				c->band = wl;
				bc = trace_ray(c, &r, sf->level, weight, K_REFRACT, hist, &nins, alpha_bg);
				c->band = 0;
			}
			RGB h = band_hue(i, bands);
			sum = rgb_add(sum, rgb((float)(bc.r * h.r), (float)(bc.g * h.g), (float)(bc.b * h.b)));
		}
		*out = (Colour){sum.r / bands, sum.g / bands, sum.b / bands, 0, 0};
		return false;
	}
	if (fabs(disp - 1) >= EPSILON)
		eta = band_ior(c->band, eta, disp);
	Vec3 T;
	if (!refract_dir(D, N, eta, &T)) {
		c->st->total_internal++;
		*out = reflect_ray(sf, f, N, rawN, weight);
		return true;
	}
	c->st->refracted_rays++;
	Ray r = {offset_origin(sf->h->p, sf->ng, sf->err, T), T};
	*out = trace_ray(c, &r, sf->level, weight, K_REFRACT, hist, &nins, alpha_bg);
	return false;
}

/* ---- radiosity --------------------------------------------------------- */

/* Where a radiosity sample ray starts: the surface the sample is for. */
typedef struct {
	Ctx *c;
	Vec3 p, ng;
	double err;
} RadOrigin;

/* RadTraceFn: a radiosity sample ray, in its own ray tree (POV-Ray starts
 * it as a new ray: no interiors, its own trace level and adc_bailout). */
static RGB rad_trace(void *vo, Vec3 p, Vec3 d, int level, int mtl, double weight, double adc,
                     double *dist)
{
	RadOrigin *o = vo;
	Ctx *c = o->c;
	(void)p;
	int saved_mtl = c->mtl;
	double saved_adc = c->adc;
	if (mtl > c->mtl)
		c->mtl = mtl;
	c->adc = adc;
	InteriorList none;
	none.n = 0;
	Ray r = {offset_origin(o->p, o->ng, o->err, d), d};
	Colour col = trace_rad_ray(c, &r, level, weight, &none);
	c->mtl = saved_mtl;
	c->adc = saved_adc;
	*dist = c->rad_dist;
	return rgb_of(col);
}

/* The gathered light of one hit, computed at most once per side. */
typedef struct {
	bool done, back_done;
	RGB col, back;
} RadHit;

/* One layer's radiosity term (ComputeLightedTexture): the light is
 * gathered for the first layer it may matter to and lights every layer. */
static __attribute__((noinline)) RGB rad_layer(Surface *sf, RadHit *rh, const Finish *f, RGB pig,
                                               RGB fil, double att, Vec3 rawN, Vec3 N, double weight)
{
	Ctx *c = sf->c;
	const Tracer *t = c->t;
	double fp = rgb_grey(rgb_mul(fil, pig)) * att;
	if (!rh->done && fp * f->diffuse > c->adc) {
		RadOrigin ro = {c, sf->h->p, sf->ng, sf->err};
		rh->col = rad_ambient(t->rad, rad_trace, &ro, &c->rt, sf->h->p, rawN, N,
		                      weight * fp * f->diffuse, c->st);
		rh->done = true;
	}
	RGB add = rgb_scale(rgb_mul(pig, rh->col), att * f->diffuse);
	if (f->diffuse_back != 0) {
		if (!rh->back_done && fp * f->diffuse_back > c->adc) {
			RadOrigin rb = {c, sf->h->p, v3neg(sf->ng), sf->err};
			rh->back = rad_ambient(t->rad, rad_trace, &rb, &c->rt, sf->h->p, v3neg(rawN), v3neg(N),
			                       weight * fp * f->diffuse_back, c->st);
			rh->back_done = true;
		}
		add = rgb_add(add, rgb_scale(rgb_mul(pig, rh->back), att * f->diffuse_back));
	}
	if (c->log) {
		indent(c->log, sf->level);
		log_rgb(c->log, "radiosity", add);
		fputc('\n', c->log);
	}
	return add;
}

/* What a layer leaves for the reflection pass: ray weight, reflectivity,
 * 1/exponent. */
typedef struct { double w; RGB r; double ex; Vec3 n; const Finish *f; int layer; } LayerRefl;

/* ComputeLightedTexture: all layers, then transmission, then reflections. */
/* ComputeLightedTexture for one plain (possibly layered) texture whose
 * pigments and normals are taken at tp (the hit point, or the point a
 * patterned texture above made): all layers, then transmission, then
 * reflections. Lights are always seen from the hit point. */
static Colour lighted(Surface *sf, const TextureStack *ts, Vec3 tp)
{
	Ctx *c = sf->c;
	const Tracer *t = c->t;
	const Settings *g = &t->scene->settings;
	FILE *log = c->log;
	const Hit *h = sf->h;
	const InteriorList *ins = sf->ins;
	double weight = sf->weight;
	int level = sf->level;
	bool alpha_bg = sf->alpha_bg;
	Vec3 N = sf->N;

	Colour res = {0, 0, 0, 0, 0};
	RGB fil = rgb(1, 1, 1);
	double trans = 1;
	LayerRefl rx[MAX_LAYERS];
	RGB lastR = rgb(0, 0, 0);
	int nrx = 0, nlay = 0, layer = 0;
	/* radiosity replaces ambient (3.7 scenes); the pretrace keeps only
	 * what sample rays gather, so the rays of the image need no direct
	 * light there */
	bool rad = false, direct = true, use_ambient = true;
	RadHit rh;
	if (t->rad) {
		rad = c->rt.depth < rad_recursion_limit(t->rad);
		use_ambient = t->legacy;
		direct = (sf->hist & H_RAD) || !rad_in_pretrace(t->rad);
		rh = (RadHit){false, false, rgb(0, 0, 0), rgb(0, 0, 0)};
	}
	bool photons = t->pmap && t->pmap->n > 0 && !(h->info->ph & PH_IGNORE);
	const Photon *plist[photons ? t->ps.gather_max : 1];
	PhotonGathered pg = {false, 0, 0, plist};
	Vec3 topN = N;
	const Finish *topf = NULL;
	for (; layer < ts->nlayers && trans > c->adc; layer++) {
		const Texture *tx = ts->layers[layer];
		const Finish *f = tx->finish ? tx->finish : t->scene->default_texture->finish;
		/* the layer's own normal: bent by its normal block (Perturb_Normal) */
		Vec3 LN = N;
		if (tx->normal && t->q_normal)
			LN = layer_normal(c, tx->normal, N, tp, hit_uv(h), sf->parents, sf->nparents);
		if (layer == 0) {
			topN = LN;
			topf = f;
		}
		Colour pc = pigment_eval_uv(tx->pigment, tp, hit_uv(h));
		RGB pig = rgb_of(pc);
		if (t->q_ambient_only) {
			res = (Colour){pc.r, pc.g, pc.b, 0, 0};
		} else {
			double w = weight * trans;
			double cos_i = -v3dot(sf->D, LN);
			RGB R = rgb(0, 0, 0);
			if ((t->effects & FX_REFLECTION) && shade_finish_reflects(f)) {
				double rel = f->refl_fresnel ? fresnel_ior(ins, h->info) : 1;
				R = shade_reflectivity(f, cos_i, rel, t->opt.schlick, &w);
				if (f->refl_metallic != 0) {
					double k = f->refl_metallic * (1 - shade_metallic_curve(cos_i));
					R = rgb(R.r * (1 + k * (pig.r - 1)), R.g * (1 + k * (pig.g - 1)),
					        R.b * (1 + k * (pig.b - 1)));
				}
			}
			/* only a layer that reflects is kept for the mirror rays;
			 * conserve_energy reads the last layer's R (of the first
			 * MAX_LAYERS) from lastR */
			if (nlay < MAX_LAYERS) {
				nlay++;
				lastR = R;
				if (!(R.r == 0 && R.g == 0 && R.b == 0))
					rx[nrx++] = (LayerRefl){w, R, f->refl_exponent_inv, LN, f, layer};
			}
			double att = t->legacy ? 1 - (pc.f * rgb_max(pig) + pc.t) : 1 - pc.f - pc.t;
			RGB amb = rgb_scale(rgb_mul(pig, rgb_mul(f->ambient, g->ambient_light)), att);
			if (!use_ambient)
				amb = rgb(0, 0, 0);
			RGB emi = rgb_scale(rgb_mul(pig, f->emission), att);
			RGB tmp = rgb_add(amb, emi);
			if (rad)
				tmp = rgb_add(tmp, rad_layer(sf, &rh, f, pig, fil, att, N,
				                                    t->scene->settings.radiosity.normal ? LN : N, weight));
			if (log) {
				indent(log, level);
				fprintf(log, "layer %d: pigment=(%.6g,%.6g,%.6g,%.6g,%.6g) opacity=%.6g",
				        layer, pc.r, pc.g, pc.b, pc.f, pc.t, att);
				log_rgb(log, "ambient", amb);
				log_rgb(log, "emission", emi);
				fputc('\n', log);
			}
			if (direct && (f->diffuse != 0 || f->diffuse_back != 0 || f->specular != 0 || f->phong != 0))
				tmp = rgb_add(tmp, lights(sf, f, LN, pig, att));
			if (photons)
				tmp = rgb_add(tmp, photon_light(sf, &pg, f, LN, pig, att));
			tmp = rgb_mul(tmp, fil);
			res.r += tmp.r;
			res.g += tmp.g;
			res.b += tmp.b;
		}
		fil = rgb_mul(fil, rgb(pc.r * pc.f + pc.t, pc.g * pc.f + pc.t, pc.b * pc.f + pc.t));
		if (f->conserve_energy && nlay > 0) {
			RGB R = lastR;
			/* mind(1, x) without its branches (a NaN gives 1 either way):
			 * the branches stored each lane apart for one vector reload */
			double kr = 1 - R.r, kg = 1 - R.g, kb = 1 - R.b;
			fil = rgb_mul(fil, rgb(kr < 1 ? kr : 1, kg < 1 ? kg : 1, kb < 1 ? kb : 1));
		}
		trans = mind(1, fabs(rgb_grey(fil)));
	}

	bool tir = false;
	if (trans > c->adc && t->q_refract) {
		double w1 = maxd(fabs(fil.r), maxd(fabs(fil.g), fabs(fil.b)));
		Colour T;
		tir = refract_ray(sf, topf, topN, N, weight * w1, alpha_bg, &T);
		const Interior *in = h->info->interior;
		/* the pre-3.1 `refraction` scales it (1 unless given) */
		RGB A = rgb(in->old_refract, in->old_refract, in->old_refract);
		if (ins_find(ins, h->info->ikey) >= 0 && fabs(in->fade_distance) > EPSILON)
			A = rgb_mul(A, interior_fade(in, h->is.t));
		RGB add = tir ? rgb_mul(A, rgb_of(T)) : rgb_mul(rgb_mul(A, rgb_of(T)), fil);
		res.r += add.r;
		res.g += add.g;
		res.b += add.b;
		if (!tir)
			res.t = rgb_grey(A) * T.t * trans;
		if (log) {
			indent(log, level);
			fprintf(log, "%s:", tir ? "total internal reflection" : "transmission");
			log_rgb(log, "colour", rgb_of(T));
			log_rgb(log, "fade", A);
			log_rgb(log, "filter", fil);
			log_rgb(log, "added", add);
			fputc('\n', log);
		}
	}

	/* total internal reflection (about the top layer's normal) replaces the
	 * reflections of every layer that shares that normal */
	if (t->q_reflect) {
		for (int i = 0; i < nrx; i++) {
			RGB R = rx[i].r;
			if (tir && fabs(topN.x - rx[i].n.x) <= EPSILON && fabs(topN.y - rx[i].n.y) <= EPSILON &&
			    fabs(topN.z - rx[i].n.z) <= EPSILON)
				continue;
			Colour m = reflect_ray(sf, rx[i].f, rx[i].n, N, rx[i].w);
			RGB add;
			if (rx[i].ex != 1)
				add = rgb(R.r * pow(maxd(m.r, 0), rx[i].ex), R.g * pow(maxd(m.g, 0), rx[i].ex),
				          R.b * pow(maxd(m.b, 0), rx[i].ex));
			else
				add = rgb_mul(R, rgb_of(m));
			res.r += add.r;
			res.g += add.g;
			res.b += add.b;
			if (log) {
				indent(log, level);
				fprintf(log, "reflection (layer %d):", rx[i].layer);
				log_rgb(log, "reflectivity", R);
				log_rgb(log, "colour", rgb_of(m));
				log_rgb(log, "added", add);
				fputc('\n', log);
			}
		}
	}
	return res;
}

/* Search_Blend_Map over a texture_map */
static void tmap_search(const TexMapEntry *m, int n, double v, const TexMapEntry **prev,
                        const TexMapEntry **cur)
{
	const TexMapEntry *p, *q;
	if (v >= m[n - 1].value) {
		p = q = &m[n - 1];
	} else {
		p = q = &m[0];
		while (v > q->value)
			p = q++;
	}
	if (v == q->value)
		p = q;
	*prev = p;
	*cur = q;
}

static Colour colour_blend(Colour a, double fa, Colour b, double fb)
{
	Colour r = {fa * a.r + fb * b.r, fa * a.g + fb * b.g, fa * a.b + fb * b.b,
	            fa * a.f + fb * b.f, fa * a.t + fb * b.t};
	return r;
}

/* ComputeOneTextureColour: a patterned texture shades the textures its
 * pattern picks at the point its warps make and blends their colours (each
 * traces its own reflections and refractions); a plain one is lit. */
static Colour texture_colour(Surface *sf, const TextureStack *ts, Vec3 tp)
{
	if (!ts->nlayers || !ts->layers[0]->pattern)
		return lighted(sf, ts, tp);
	const Texture *tx = ts->layers[0];
	const Pigment *pat = tx->pattern;
	const Hit *h = sf->h;
	Vec3 tq = pat->kind == PAT_UV ? (h->has_uv ? h->uv : v3(h->p.x, h->p.y, 0))
	                              : pattern_warp(pat, tp);
	if (sf->nparents >= MAX_TEX_DEPTH)
		return lighted(sf, tx->tmap[0].tex, tq);
	sf->parents[sf->nparents++] = pat;
	Colour r;
	if (pat->kind == PAT_UV) {
		r = texture_colour(sf, tx->tmap[0].tex, tq);
	} else if (pat->kind == PAT_AVERAGE) {
		Colour sum = {0, 0, 0, 0, 0};
		float total = 0;
		for (int i = 0; i < tx->ntmap; i++) {
			float w = (float)tx->tmap[i].value;
			sum = colour_blend(sum, 1, texture_colour(sf, tx->tmap[i].tex, tq), w);
			total += w;
		}
		r = colour_blend(sum, 1.0 / total, sum, 0);
	} else {
		double v = pattern_eval(pat, tq);
		const TexMapEntry *prev, *cur;
		tmap_search(tx->tmap, tx->ntmap, v, &prev, &cur);
		r = texture_colour(sf, cur->tex, tq);
		if (prev != cur) {
			Colour c2 = texture_colour(sf, prev->tex, tq);
			double f = (v - prev->value) / (cur->value - prev->value);
			r = colour_blend(r, f, c2, 1.0 - f);
		}
	}
	sf->nparents--;
	return r;
}

static Colour shade_stack(Ctx *c, const Ray *ray, const Hit *h, int level, double weight,
                          unsigned hist, const InteriorList *ins, bool alpha_bg,
                          const TextureStack *ts)
{
	Surface sf;
	sf.c = c;
	sf.h = h;
	sf.D = ray->d;
	sf.ng = object_normal(&h->is);
	sf.err = hit_error(h, ray);
	sf.ins = ins;
	sf.level = level;
	sf.hist = hist;
	sf.weight = weight;
	sf.alpha_bg = alpha_bg;
	sf.nparents = 0;
	memset(sf.light_done, 0, sizeof sf.light_done);
	sf.N = v3dot(sf.ng, sf.D) > 0 ? v3neg(sf.ng) : sf.ng;
	PatternHit ph = {h->p, sf.N, sf.D};
	PatternHit *outer = pattern_hit_enter(&ph);
	Colour r = ts->nlayers && ts->layers[0]->pattern ? texture_colour(&sf, ts, hit_tpoint(h))
	                                                  : lighted(&sf, ts, hit_tpoint(h));
	pattern_hit_leave(outer);
	return colour_reread(&r);
}

/* A blob whose components carry textures, a mesh triangle with a texture per
 * vertex: POV-Ray shades the hit with each texture reaching it and blends
 * the results by their weights (the components' fields, the barycentric
 * weights). */
static Colour shade(Ctx *c, const Ray *ray, const Hit *h, int level, double weight,
                    unsigned hist, const InteriorList *ins, bool alpha_bg)
{
	const TextureStack *tex[MAX_BLEND];
	double w[MAX_BLEND];
	const Object *o = h->is.obj;
	int n;
	if (hit_cutaway(h, ray->d)) {
		/* no member holding the point has a texture: POV-Ray adds nothing */
		n = cut_textures(c->t, h->info->cut_root, h->p, tex, w, 0, MAX_BLEND);
		if (n == 0)
			return (Colour){0, 0, 0, 0, 0};
	} else {
		n = o->ops && o->ops->hit_weights ? o->ops->hit_weights(o, &h->is, tex, w, MAX_BLEND) : 0;
	}
	if (n == 0)
		return shade_stack(c, ray, h, level, weight, hist, ins, alpha_bg, hit_stack(h, ray->d));
	Colour sum = {0, 0, 0, 0, 0};
	for (int i = 0; i < n; i++) {
		const TextureStack *ts = tex[i] && tex[i]->nlayers ? tex[i] : h->info->tex;
		Colour one = shade_stack(c, ray, h, level, weight * w[i], hist, ins, alpha_bg, ts);
		sum.r += w[i] * one.r;
		sum.g += w[i] * one.g;
		sum.b += w[i] * one.b;
		sum.f += w[i] * one.f;
		sum.t += w[i] * one.t;
	}
	return sum;
}

static uint64_t ray_seed(const Ray *r);

/* The rainbow's jitter: a number per ray and rainbow (POV-Ray draws one
 * from its generator), so a pixel gets the same whatever the threads. */
typedef struct { uint64_t seed; int level; } RainbowRand;

static double rainbow_u(int k, void *user)
{
	const RainbowRand *rr = user;
	return jitter01(rr->seed, k, rr->level, 0x5b);
}

/* TraceRay: `level` is the trace level the ray is started at; the hit is
 * shaded one level deeper unless the ray continues through an ior-1
 * surface. Cut rays return black and still count. */
static inline Colour trace_ray_any(Ctx *c, const Ray *ray, int level, double weight, RayKind kind,
                                   unsigned hist, const InteriorList *ins, bool alpha_bg,
                                   const bool rad)
{
	const Tracer *t = c->t;
	c->st->rays++;
	if (rad)
		c->rad_dist = INFINITY;
	if (level >= c->mtl || weight < c->adc) {
		if (weight < c->adc)
			c->st->saved++;
		if (c->log) {
			indent(c->log, level);
			fprintf(c->log, "%s ray cut (%s)\n", kind_names[kind],
			        weight < c->adc ? "adc_bailout" : "max_trace_level");
		}
		if (rad)
			c->rt.imp_found = 1;
		return (Colour){0, 0, 0, 0, 0};
	}
	int shade_level = kind == K_TRANSMIT ? level : level + 1;
	if (shade_level > c->st->max_level)
		c->st->max_level = shade_level;
	/* POV-Ray's ray flags: a ray is an "image" ray while it has only been
	 * refracted since the camera, and a "reflection" ray once reflected */
	bool image = kind == K_CAMERA || ((hist & H_REFR) && !(hist & H_REFL));
	unsigned skip = (image ? F_NO_IMAGE : 0) | ((hist & H_REFL) ? F_NO_REFLECTION : 0) |
	                ((hist & H_RAD) ? F_NO_RADIOSITY : 0);
	Hit h;
	bool found = find_nearest(t, ray, 0, kind == K_CAMERA ? t->cam_max : INFINITY, skip, &h, c->st);
	float imp_queried = rad ? c->rt.imp_queried : -1;
	if (rad) {
		/* a sample ray that meets something less important than its rank
		 * among the sample's rays is dropped (POV-Ray's importance) */
		double hit_t = found ? h.is.t : INFINITY;
		float imp = found && h.info->rad_importance > 0 ? h.info->rad_importance : 1;
		c->rt.imp_found = imp;
		if (imp < imp_queried) {
			c->rad_dist = hit_t;
			return (Colour){0, 0, 0, 0, 0};
		}
		c->rt.imp_queried = -1;
	}
	if (c->log) {
		indent(c->log, level);
		fprintf(c->log, "%s ray level %d weight %.6g o=(%.9g,%.9g,%.9g) d=(%.9g,%.9g,%.9g)",
		        kind_names[kind], shade_level, weight, ray->o.x, ray->o.y, ray->o.z,
		        ray->d.x, ray->d.y, ray->d.z);
		if (found)
			fprintf(c->log, " hit #%d %s t=%.9g at (%.9g,%.9g,%.9g)\n", h.info->index,
			        stats_shape_names[h.is.obj->ops->kind], h.is.t, h.p.x, h.p.y, h.p.z);
		else
			fprintf(c->log, " -> background\n");
	}
	Colour col = found ? shade(c, ray, &h, shade_level, weight, hist, ins, alpha_bg)
	                   : atmo_sky(t->scene, ray->d, alpha_bg, t->legacy);
	if (rad) {
		c->rt.imp_queried = imp_queried;
		c->rad_dist = found ? h.is.t : INFINITY;
	}
	/* rainbows, as fog, outside non-hollow objects (POV-Ray's ComputeRainbow
	 * comes before the atmosphere's media and fog) */
	if ((t->effects & FX_RAINBOW) && ins_hollow(ins) &&
	    !((hist & H_RAD) && !t->scene->settings.radiosity.media)) {
		RainbowRand rr = {ctx_seed(c) ^ ray_seed(ray), level};
		int n;
		col = atmo_rainbow(t->scene, ray, found ? h.is.t : ATMO_MISS_DEPTH, col, rainbow_u, &rr, &n);
		if (n)
			c->st->rainbow_rays++;
		if (c->log && n) {
			indent(c->log, level);
			fprintf(c->log, "rainbow -> (%.6g,%.6g,%.6g)\n", col.r, col.g, col.b);
		}
	}
	/* interior media between the ray's start and its hit, atmospheric
	 * media after (POV-Ray's ComputeTextureColour and TraceRay); radiosity
	 * sample rays see them only with radiosity's `media on` */
	if ((t->effects & FX_MEDIA) && ins_hollow(ins) &&
	    !((hist & H_RAD) && !t->scene->settings.radiosity.media)) {
		if (found && ins->n) {
			const Media *ms[64];
			int n = 0;
			for (int i = 0; i < ins->n; i++)
				for (int k = 0; k < ins->e[i].in->nmedia && n < 64; k++)
					ms[n++] = ins->e[i].in->media[k];
			if (n)
				col = media_over(c, ms, n, ray, h.is.t, col, ins, h.info);
		}
		if (t->scene->nmedia)
			col = media_over(c, t->scene->media, t->scene->nmedia, ray,
			                 found ? h.is.t : ATMO_MISS_DEPTH, col, ins, found ? h.info : NULL);
		if (c->log) {
			indent(c->log, level);
			fprintf(c->log, "media -> (%.6g,%.6g,%.6g)\n", col.r, col.g, col.b);
		}
	}
	/* fog fills the space outside non-hollow objects (POV-Ray's hollow ray);
	 * radiosity sample rays see it only with radiosity's `media on` */
	if ((t->effects & FX_FOG) && ins_hollow(ins) &&
	    !((hist & H_RAD) && !t->scene->settings.radiosity.media)) {
		col = atmo_fog(t->scene, ray, found ? h.is.t : ATMO_MISS_DEPTH, col);
		if (c->log) {
			indent(c->log, level);
			fprintf(c->log, "fog over %.9g -> (%.6g,%.6g,%.6g)\n", found ? h.is.t : ATMO_MISS_DEPTH,
			        col.r, col.g, col.b);
		}
	}
	if (c->log) {
		indent(c->log, level);
		fprintf(c->log, "= (%.6g,%.6g,%.6g) transmit %.6g\n", col.r, col.g, col.b, col.t);
	}
	return col;
}

/* Every ray but radiosity sample rays; the two share one body, each
 * compiled with only its own tests. */
static Colour trace_ray(Ctx *c, const Ray *ray, int level, double weight, RayKind kind,
                        unsigned hist, const InteriorList *ins, bool alpha_bg)
{
	return trace_ray_any(c, ray, level, weight, kind, hist, ins, alpha_bg, false);
}

/* A radiosity sample ray: also records what it hit (importance, distance). */
static Colour trace_rad_ray(Ctx *c, const Ray *ray, int level, double weight, const InteriorList *ins)
{
	return trace_ray_any(c, ray, level, weight, K_RADIOSITY, H_RAD, ins, false, true);
}

static uint64_t ray_seed(const Ray *r)
{
	double v[6] = {r->o.x, r->o.y, r->o.z, r->d.x, r->d.y, r->d.z};
	uint64_t h = 0x243f6a8885a308d3ULL;
	for (int i = 0; i < 6; i++) {
		uint64_t b;
		memcpy(&b, &v[i], sizeof b);
		h = (h ^ b) * 0x100000001b3ULL;
		h ^= h >> 29;
	}
	return h;
}

Colour trace_camera_ray(const Tracer *t, Ray r, Stats *st, FILE *log)
{
	/* the seed is the ray's as camera.c made it (r0 when it is renormalised) */
	Ray r0;
	Ctx c = {t, st, log, 0, t->mtl, t->adc, {0, 1, -1, 1}, INFINITY, NULL, 0, &r};
	st->camera_rays++;
	/* camera.c's rays come unit length already: a second normalisation
	 * put a square root and a division before everything else the ray
	 * does (a third of this function's time on noise.pov) */
	double dd = v3dot(r.d, r.d);
	if (!(fabs(dd - 1) <= 8 * DBL_EPSILON)) {
		r0 = r;
		c.seed_ray = &r0;
		r.d = v3norm(r.d);
	}
	/* the interiors holding the camera, found once (not copied per ray) */
	if (r.o.x == t->cam_loc.x && r.o.y == t->cam_loc.y && r.o.z == t->cam_loc.z)
		return trace_ray(&c, &r, 0, 1.0, K_CAMERA, 0, &t->cam_ins, t->opt.alpha);
	/* orthographic cameras start every ray somewhere else */
	InteriorList ins;
	ins.n = 0;
	for (int i = 0; i < t->nlinked; i++)
		if (object_inside(t->linked[i], r.o)) {
			const ObjInfo *oi = info_of(t, t->linked[i]);
			ins_push(&ins, oi);
		}
	return trace_ray(&c, &r, 0, 1.0, K_CAMERA, 0, &ins, t->opt.alpha);
}

/* ---- the photon pass ----------------------------------------------------- */

/* One photon's journey (POV-Ray's PhotonTrace): the light and target it
 * was shot for, how far it has come, and POV-Ray's pass-through state. */
typedef struct {
	Ctx c;
	const Light *light;
	const Object *target;
	double spread, depth;
	bool pass_prev, pass_this, hit;
	PhotonRand media_rnd;           /* the photon media's own sequence (POV-Ray's) */
} PhotonRun;

static void photon_trace(PhotonRun *pr, Ray ray, RGB col, double weight, int level, unsigned hist,
                         const InteriorList *ins);

static bool in_target(const Object *o, const Object *target)
{
	for (; o; o = o->parent)
		if (o == target)
			return true;
	return false;
}

/* The photon's light and ray weight at one surface (ComputeLightedTexture
 * in its photon form). */
typedef struct {
	PhotonRun *pr;
	const Hit *h;
	Ray ray;
	Vec3 N, ng;
	double err;
	int level;
	unsigned hist;
	const InteriorList *ins;
	double weight;
	const Pigment *parents[MAX_TEX_DEPTH];
	int nparents;
} PhotonHit;

static void photon_reflect(PhotonHit *ph, Vec3 N, RGB col, double weight)
{
	Vec3 M = reflect_dir(ph->ray.d, N, ph->N);
	ph->pr->c.st->reflected_rays++;
	Ray r = {offset_origin(ph->h->p, ph->ng, ph->err, M), M};
	photon_trace(ph->pr, r, col, weight, ph->level, H_REFL | (ph->hist & H_REFR), ph->ins);
}

/* ComputeRefractionForPhotons: true on total internal reflection. A
 * dispersing surface splits the photon into one photon per band, each
 * with its share of the colour (its hue over the band count). */
static bool photon_refract(PhotonHit *ph, Vec3 N, RGB col, RGB fil, double weight)
{
	InteriorList nins;
	double disp;
	int bands;
	double eta = crossing(ph->ins, ph->h->info, &nins, &disp, &bands);
	Vec3 D = ph->ray.d, T = D;
	unsigned hist = H_REFR | (ph->hist & H_REFL);
	Ctx *c = &ph->pr->c;
	if (fabs(eta - 1) < EPSILON && fabs(disp - 1) < EPSILON) {
		c->st->transmitted_rays++;
	} else if (fabs(disp - 1) >= EPSILON && c->band == 0) {
		c->st->dispersed_rays++;
		for (int i = 0; i < bands; i++) {
			float wl = band_wavelength(i, bands);
			RGB h = band_hue(i, bands);
			RGB bc = rgb((float)(col.r * h.r / bands), (float)(col.g * h.g / bands),
			             (float)(col.b * h.b / bands));
			if (!refract_dir(D, N, band_ior(wl, eta, disp), &T)) {
				c->st->total_internal++;
				photon_reflect(ph, N, bc, weight);
				continue;
			}
			c->st->refracted_rays++;
			Ray r = {offset_origin(ph->h->p, ph->ng, ph->err, T), T};
			c->band = wl;
			photon_trace(ph->pr, r, rgb_mul(bc, fil), weight, ph->level, hist, &nins);
			c->band = 0;
		}
		return false;
	} else {
		if (fabs(disp - 1) >= EPSILON)
			eta = band_ior(c->band, eta, disp);
		if (!refract_dir(D, N, eta, &T)) {
			c->st->total_internal++;
			photon_reflect(ph, N, col, weight);
			return true;
		}
		c->st->refracted_rays++;
	}
	Ray r = {offset_origin(ph->h->p, ph->ng, ph->err, T), T};
	photon_trace(ph->pr, r, rgb_mul(col, fil), weight, ph->level, hist, &nins);
	return false;
}

static bool photon_path_on(unsigned obj, unsigned light, int on, int off)
{
	return ((obj & on) && !(light & off)) || (!(obj & off) && (light & on));
}

/* A photon left in media (addMediaPhoton): as a surface photon, with the
 * distance it has come to there. */
typedef struct {
	PhotonRun *pr;
	Vec3 from;
} MediaDeposit;

static void media_photon_store(void *user, Vec3 p, double dist, RGB col)
{
	MediaDeposit *md = user;
	PhotonRun *pr = md->pr;
	const Light *l = pr->light;
	double depth = pr->depth + dist, a = 1;
	if (l->fade_power > 0 && fabs(l->fade_distance) > EPSILON)
		a = 2.0 / (1.0 + pow(depth / l->fade_distance, l->fade_power));
	RGB c2 = rgb_scale(col, a * pr->spread * pr->spread);
	if (!l->parallel)
		c2 = rgb_scale(c2, depth * depth);
	photon_store(pr->c.t->mmap, p, md->from, c2);
	pr->c.st->media_photons_stored++;
}

/* The media a photon crossed to reach this hit (POV-Ray's photon
 * ComputeLightedTexture, per texture as there): once past its target it
 * leaves photons in them; either way they dim it (and add their emission). */
static RGB photon_media(PhotonHit *ph, RGB col)
{
	PhotonRun *pr = ph->pr;
	const Tracer *t = pr->c.t;
	const InteriorList *ins = ph->ins;
	if (!(t->effects & FX_MEDIA) || !ins->n || !ins_hollow(ins))
		return col;
	const Media *ms[64];
	int n = 0;
	for (int i = 0; i < ins->n; i++)
		for (int k = 0; k < ins->e[i].in->nmedia && n < 64; k++)
			ms[n++] = ins->e[i].in->media[k];
	if (!n)
		return col;
	const ObjInfo *oi = ph->h->info;
	MediaEnv e = {t->scene, pr->c.st, NULL, NULL, 0, oi->group, oi->no_global, NULL, NULL,
	              &pr->media_rnd};
	if (ph->level > 1 && !pr->pass_prev && t->mmap) {
		MediaDeposit md = {pr, ph->ray.o};
		MediaPhotonPass pp = {pr->light->parallel, pr->spread, pr->depth, t->ps.media_spacing_factor,
		                      t->ps.jitter, t->ps.max_media_steps, media_photon_store, &md};
		return media_deposit(&e, ms, n, &ph->ray, ph->h->is.t, col, &pp);
	}
	Colour cc = {col.r, col.g, col.b, 0, 0};
	cc = media_apply(&e, ms, n, &ph->ray, ph->h->is.t, cc, false);
	return rgb(cc.r, cc.g, cc.b);
}

static void photon_lighted(PhotonHit *ph, const TextureStack *ts, Vec3 tp, RGB col)
{
	PhotonRun *pr = ph->pr;
	Ctx *c = &pr->c;
	const Tracer *t = c->t;
	const Hit *h = ph->h;
	const ObjInfo *oi = h->info;
	const Interior *in = oi->interior;
	col = photon_media(ph, col);
	col = rgb_scale(col, in->old_refract);   /* pre-3.1 `refraction`, 1 unless given */
	if (ins_find(ph->ins, oi->ikey) >= 0 && in->fade_power > 0 && fabs(in->fade_distance) > EPSILON)
		col = rgb_mul(col, interior_fade(in, h->is.t));
	pr->depth += h->is.t;
	if (ph->level > 1 && !pr->pass_prev && !(oi->ph & PH_IGNORE)) {
		/* undo the light's distance attenuation, which the gather's
		 * lighting applies again; keep the flux of the photon's cone */
		const Light *l = pr->light;
		double a = 1;
		if (l->fade_power > 0 && fabs(l->fade_distance) > EPSILON)
			a = 2.0 / (1.0 + pow(pr->depth / l->fade_distance, l->fade_power));
		RGB c2 = rgb_scale(col, a * pr->spread * pr->spread);
		if (!l->parallel)
			c2 = rgb_scale(c2, pr->depth * pr->depth);
		photon_store(t->pmap, h->p, ph->ray.o, c2);
		c->st->photons_stored++;
	}
	RGB fil = rgb(1, 1, 1);
	double trans = 1;
	LayerRefl rx[MAX_LAYERS];
	int nrx = 0;
	Vec3 N = ph->N, topN = N, LN = N;
	for (int layer = 0; layer < ts->nlayers && trans > c->adc; layer++) {
		const Texture *tx = ts->layers[layer];
		const Finish *f = tx->finish ? tx->finish : t->scene->default_texture->finish;
		LN = N;
		if (tx->normal && t->q_normal)
			LN = layer_normal(c, tx->normal, N, tp, hit_uv(h), ph->parents, ph->nparents);
		if (layer == 0)
			topN = LN;
		Colour pc = pigment_eval_uv(tx->pigment, tp, hit_uv(h));
		RGB pig = rgb_of(pc);
		double w = ph->weight * trans;
		double cos_i = -v3dot(ph->ray.d, LN);
		RGB R = rgb(0, 0, 0);
		if (shade_finish_reflects(f)) {
			double rel = f->refl_fresnel ? fresnel_ior(ph->ins, oi) : 1;
			R = shade_reflectivity(f, cos_i, rel, t->opt.schlick, &w);
			if (f->refl_metallic != 0) {
				double k = f->refl_metallic * (1 - shade_metallic_curve(cos_i));
				R = rgb(R.r * (1 + k * (pig.r - 1)), R.g * (1 + k * (pig.g - 1)),
				        R.b * (1 + k * (pig.b - 1)));
			}
		}
		if (nrx < MAX_LAYERS)
			rx[nrx++] = (LayerRefl){w, R, f->refl_exponent_inv, LN, f, layer};
		fil = rgb_mul(fil, rgb(pc.r * pc.f + pc.t, pc.g * pc.f + pc.t, pc.b * pc.f + pc.t));
		if (f->conserve_energy)
			fil = rgb_mul(fil, rgb(mind(1, 1 - R.r), mind(1, 1 - R.g), mind(1, 1 - R.b)));
		trans = mind(1, fabs(rgb_grey(fil)));
	}
	const Light *l = pr->light;
	if (pr->pass_this) {
		/* through a pass_through object, filtered by it, unbent */
		double w1 = maxd(fil.r, maxd(fil.g, fil.b));
		InteriorList nins;
		ins_copy(&nins, ph->ins);
		int at = ins_find(&nins, oi->ikey);
		if (at >= 0)
			ins_remove(&nins, at);
		else
			ins_push(&nins, oi);
		Ray r = {offset_origin(h->p, ph->ng, ph->err, ph->ray.d), ph->ray.d};
		photon_trace(pr, r, rgb_mul(col, fil), ph->weight * maxd(w1, 0), ph->level, ph->hist, &nins);
		pr->depth -= h->is.t;
		return;
	}
	bool tir = false;
	if (photon_path_on(oi->ph, l->ph_flags, PH_RFR_ON, PH_RFR_OFF) && trans > c->adc && t->q_refract) {
		double w1 = maxd(fil.r, maxd(fil.g, fil.b));
		tir = photon_refract(ph, topN, col, fil, ph->weight * maxd(w1, 0));
	}
	if (photon_path_on(oi->ph, l->ph_flags, PH_RFL_ON, PH_RFL_OFF) && t->q_reflect) {
		for (int i = 0; i < nrx; i++) {
			RGB R = rx[i].r;
			if (tir && fabs(topN.x - rx[i].n.x) <= EPSILON && fabs(topN.y - rx[i].n.y) <= EPSILON &&
			    fabs(topN.z - rx[i].n.z) <= EPSILON)
				continue;
			if (R.r == 0 && R.g == 0 && R.b == 0)
				continue;
			RGB rc;
			if (rx[i].ex != 1)
				rc = rgb(R.r * pow(col.r, rx[i].ex), R.g * pow(col.g, rx[i].ex),
				         R.b * pow(col.b, rx[i].ex));
			else
				rc = rgb_mul(R, col);
			/* POV-Ray reflects every layer about the last layer's normal */
			photon_reflect(ph, LN, rc, rx[i].w * maxd(R.r, maxd(R.g, R.b)));
		}
	}
	pr->depth -= h->is.t;
}

/* A patterned texture shares the photon's light between the two textures
 * its pattern falls between (ComputeOneTextureColour's photon pass). */
static void photon_texture(PhotonHit *ph, const TextureStack *ts, Vec3 tp, RGB col)
{
	if (!ts->nlayers || !ts->layers[0]->pattern) {
		photon_lighted(ph, ts, tp, col);
		return;
	}
	const Texture *tx = ts->layers[0];
	const Pigment *pat = tx->pattern;
	const Hit *h = ph->h;
	Vec3 tq = pat->kind == PAT_UV ? (h->has_uv ? h->uv : v3(h->p.x, h->p.y, 0))
	                              : pattern_warp(pat, tp);
	if (ph->nparents >= MAX_TEX_DEPTH) {
		photon_lighted(ph, tx->tmap[0].tex, tq, col);
		return;
	}
	ph->parents[ph->nparents++] = pat;
	if (pat->kind == PAT_UV) {
		photon_texture(ph, tx->tmap[0].tex, tq, col);
	} else if (pat->kind == PAT_AVERAGE) {
		float total = 0;
		for (int i = 0; i < tx->ntmap; i++)
			total += (float)tx->tmap[i].value;
		for (int i = 0; i < tx->ntmap; i++)
			photon_texture(ph, tx->tmap[i].tex, tq, rgb_scale(col, tx->tmap[i].value / total));
	} else {
		double v = pattern_eval(pat, tq);
		const TexMapEntry *prev, *cur;
		tmap_search(tx->tmap, tx->ntmap, v, &prev, &cur);
		if (prev == cur) {
			photon_texture(ph, cur->tex, tq, col);
		} else {
			double f = (v - prev->value) / (cur->value - prev->value);
			photon_texture(ph, cur->tex, tq, rgb_scale(col, f));
			photon_texture(ph, prev->tex, tq, rgb_scale(col, 1 - f));
		}
	}
	ph->nparents--;
}

/* PhotonTrace::TraceRay: a photon that has not reached its target yet
 * may only cross pass_through objects; once it has, it is stored at every
 * surface it meets after the first. */
static void photon_trace(PhotonRun *pr, Ray ray, RGB col, double weight, int level, unsigned hist,
                         const InteriorList *ins)
{
	Ctx *c = &pr->c;
	const Tracer *t = c->t;
	c->st->rays++;
	if (level >= c->mtl || weight < c->adc)
		return;
	level++;
	/* no_shadow objects are invisible to photons too */
	bool image = hist == 0 || ((hist & H_REFR) && !(hist & H_REFL));
	unsigned skip = F_NO_SHADOW | (image ? F_NO_IMAGE : 0) | ((hist & H_REFL) ? F_NO_REFLECTION : 0);
	Hit h;
	if (!find_nearest(t, &ray, 0, INFINITY, skip, &h, c->st))
		return;
	bool old = pr->pass_prev;
	pr->pass_prev = pr->pass_this;
	if (level == 1 || pr->pass_prev) {
		pr->pass_this = false;
		bool pass = h.info->ph & PH_PASSTHRU;
		if ((h.info->ph & PH_TARGET) && in_target(h.is.obj, pr->target)) {
			pr->hit = true;
		} else if (pass) {
			pr->pass_this = true;
		} else {
			pr->pass_this = pr->pass_prev;
			pr->pass_prev = old;
			return;
		}
	}
	PhotonHit ph;
	ph.pr = pr;
	ph.h = &h;
	ph.ray = ray;
	ph.ng = object_normal(&h.is);
	ph.err = hit_error(&h, &ray);
	ph.N = v3dot(ph.ng, ray.d) > 0 ? v3neg(ph.ng) : ph.ng;
	ph.level = level;
	ph.hist = hist;
	ph.ins = ins;
	ph.weight = weight;
	ph.nparents = 0;
	const TextureStack *tex[MAX_BLEND];
	double w[MAX_BLEND];
	const Object *o = h.is.obj;
	bool cut = hit_cutaway(&h, ray.d);
	int n = cut ? cut_textures(c->t, h.info->cut_root, h.p, tex, w, 0, MAX_BLEND)
	            : o->ops && o->ops->hit_weights ? o->ops->hit_weights(o, &h.is, tex, w, MAX_BLEND) : 0;
	PatternHit pat_hit = {h.p, ph.N, ray.d};
	PatternHit *outer = pattern_hit_enter(&pat_hit);
	if (n == 0 && !cut) {
		photon_texture(&ph, hit_stack(&h, ray.d), hit_tpoint(&h), col);
	} else {
		for (int i = 0; i < n; i++)
			if (w[i] >= c->adc)
				photon_texture(&ph, tex[i] && tex[i]->nlayers ? tex[i] : h.info->tex, hit_tpoint(&h),
				               rgb_scale(col, w[i]));
	}
	pattern_hit_leave(outer);
	pr->pass_this = pr->pass_prev;
	pr->pass_prev = old;
}

/* PhotonRayFn: one photon from the light, in the interiors that hold its
 * starting point. */
static bool photon_ray(void *vp, Vec3 o, Vec3 d, RGB col, double spread)
{
	PhotonRun *pr = vp;
	const Tracer *t = pr->c.t;
	pr->pass_prev = true;
	pr->pass_this = false;
	pr->depth = 0;
	pr->hit = false;
	pr->spread = spread;
	const Object *pt = pr->light->projected_through;
	if (pt) {
		/* a projected_through light's photons start where they leave its
		 * object for the last time; one that misses it is not shot
		 * (POV-Ray's shooting loop, EPSILON past each crossing) */
		Ray q = {o, d};
		Isect buf[ISECT_MAX];
		bool any = false;
		for (;;) {
			pr->c.st->projected_tests++;
			int n = object_intersect(pt, &q, 1e-4, INFINITY, buf, ISECT_MAX, pr->c.st);
			double t = INFINITY;
			for (int i = 0; i < n; i++)
				if (buf[i].t >= 1e-4 && buf[i].t < t)
					t = buf[i].t;
			if (t == INFINITY)
				break;
			any = true;
			q.o = v3madd(q.o, d, t + EPSILON);
			pr->depth += t + EPSILON;
		}
		if (!any)
			return false;
		o = q.o;
	}
	InteriorList ins;
	ins.n = 0;
	for (int i = 0; i < t->nlinked; i++)
		if (object_inside(t->linked[i], o))
			ins_push(&ins, info_of(t, t->linked[i]));
	Ray r = {o, d};
	photon_trace(pr, r, col, 1.0, 0, 0, &ins);
	return pr->hit;
}

static bool path_set(unsigned m, int on, int off)
{
	return (m & on) && !(m & off);
}

/* count: POV-Ray's guess of how many photons spacing 1 would store at
 * one target (its PhotonEstimationTask), from the bounding sphere. */
static double estimate_photons(const Light *l, const ObjInfo *oi, Vec3 lo, Vec3 hi,
                               double spacing)
{
	unsigned m = oi->ph | l->ph_flags;
	Vec3 ctr = v3scale(v3add(lo, hi), 0.5);
	double x = v3len(v3sub(ctr, lo)) / (oi->ph_density * spacing);
	x = x * x * 3.14159265358979323846;
	bool rfr = path_set(m, PH_RFR_ON, PH_RFR_OFF), rfl = path_set(m, PH_RFL_ON, PH_RFL_OFF);
	if (rfr && rfl)
		x *= 1.5;
	if (!(oi->ph & PH_IGNORE) && rfr)
		x *= rfl ? 3 : 2;
	return x * 0.5;
}

/* Each target under o (a target's members are its own), for one light:
 * photons shot, or (rnd NULL) only counted into *estimate. */
static void shoot_at(PhotonRun *pr, const Object *o, PhotonRand *rnd, double *estimate)
{
	const Tracer *t = pr->c.t;
	const ObjInfo *oi = info_of(t, o);
	if (!(oi->ph & PH_TARGET)) {
		for (int i = 0; i < o->nchildren; i++)
			shoot_at(pr, o->children[i], rnd, estimate);
		return;
	}
	unsigned m = oi->ph | pr->light->ph_flags;
	if (!path_set(m, PH_RFR_ON, PH_RFR_OFF) && !path_set(m, PH_RFL_ON, PH_RFL_OFF))
		return;
	Vec3 lo, hi;
	if (!bvh_object_bounds(o, &lo, &hi))
		return;
	if (!rnd) {
		*estimate += estimate_photons(pr->light, oi, lo, hi, t->ps.spacing);
		return;
	}
	pr->target = o;
	photon_shoot(&t->ps, pr->light, lo, hi, oi->ph_density, rnd, photon_ray, pr, pr->c.st);
}

/* Shadowless lights are POV-Ray's fill lights, and 3.7 leaves the lights
 * of light groups out of its photon pass (its loop over them is still a
 * to-do): neither shoots photons. */
static bool shoots(const Light *l)
{
	return !l->shadowless && !l->group;
}

/* save_file: the built maps, as POV-Ray writes them once sorted; as there,
 * a file that cannot be written is a warning and the render goes on. */
static void save_photons(const Tracer *t)
{
	const PhotonSettings *ps = &t->ps;
	if (!ps->file || ps->load)
		return;
	if (t->pmap->n == 0 && (!t->mmap || t->mmap->n == 0)) {
		diag_warning(ps->file_at, "the photon map is not saved to '%s': no photons were stored",
		             ps->file);
		return;
	}
	int err = photon_map_save(t->pmap, t->mmap, ps->file);
	if (err)
		diag_warning(ps->file_at, "cannot save the photon map to '%s': %s", ps->file, strerror(err));
}

/* POV-Ray's photon pass: every light at every target, in scene order, on
 * one thread; then the kd-tree and the gather radius. */
static void shoot_photons(const Tracer *t, Stats *st)
{
	PhotonMap *m = t->pmap;
	if (!m || m->steps)
		return;
	if (t->ps.loaded) {
		/* load_file: POV-Ray's photon sorting task reads the maps and
		 * shoots nothing; they come in kd-tree order, and only the gather
		 * radii are chosen again */
		if (!photon_map_load(m, t->mmap, &t->ps, t->ps.loaded, t->ps.loaded_len))
			m->failed = true;
		st->photons_loaded += (uint64_t)m->n + (t->mmap ? (uint64_t)t->mmap->n : 0);
		m->steps = 2;
		return;
	}
	const Scene *s = t->scene;
	int nlinked;
	Object **linked = scene_link(s, &nlinked);
	if (linked) {
		PhotonRun pr;
		memset(&pr, 0, sizeof pr);
		pr.c = (Ctx){t, st, NULL, 0, t->ps.max_trace_level, t->ps.adc_bailout, {0, 1, -1, 1},
		             INFINITY, NULL, 0, NULL};
		PhotonRand rnd = {0};
		PhotonSettings *ps = (PhotonSettings *)&t->ps;   /* the pass owns it until built */
		if (ps->count > 0) {
			double est = 0;
			for (int li = 0; li < s->nlights; li++) {
				pr.light = &s->lights[li];
				for (int i = 0; i < nlinked && shoots(pr.light); i++)
					shoot_at(&pr, linked[i], NULL, &est);
			}
			ps->spacing *= sqrt(est / ps->count);
		}
		for (int li = 0; li < s->nlights; li++) {
			pr.light = &s->lights[li];
			for (int i = 0; i < nlinked && shoots(pr.light); i++)
				shoot_at(&pr, linked[i], &rnd, NULL);
		}
		free(linked);
	}
	photon_map_build(m, t->mmap, &t->ps);
	m->steps = 2;
	save_photons(t);
}

/* ---- the radiosity pretrace ------------------------------------------- */

typedef struct {
	const Tracer *t;
	const Camera *cam;
	int w, h;
	Stats *st;
} PretraceCtx;

static void pretrace_pixel(void *v, double x, double y)
{
	PretraceCtx *pc = v;
	Ray r;
	if (camera_ray(pc->cam, x, y, pc->w, pc->h, &r))
		trace_camera_ray(pc->t, r, pc->st, NULL);
}

/* +RFI and +RFO around the pretrace (radiosity_file.c), as POV-Ray's
 * view does: the file is read before the pretrace, which runs all the
 * same, and written with what the cache then holds (appended when it was
 * read: only the new samples). POV-Ray opens the file to write even when
 * radiosity is off, so +RFO then leaves an empty one. */
static void rad_file_pretrace(const Tracer *t, const Camera *cam, int width, int height,
                              Stats *st)
{
	const TraceOptions *o = &t->opt;
	const char *name = o->rad_file ? o->rad_file : "object.rca";
	bool loaded = false;
	if (o->rad_load) {
		if (t->rad) {
			loaded = rad_file_load(t->rad, name, st);
		} else {
			FILE *f = fopen(name, "r");
			loaded = f != NULL;
			if (f)
				fclose(f);
		}
	}
	int from = t->rad ? rad_sample_count(t->rad) : 0;
	if (t->rad) {
		PretraceCtx pc = {t, cam, width, height, st};
		rad_pretrace(t->rad, width, height, pretrace_pixel, &pc);
	}
	if (o->rad_save)
		rad_file_save(t->rad, name, from, loaded);
}

void tracer_pretrace(const Tracer *t, const Camera *cam, int width, int height, Stats *st)
{
	shoot_photons(t, st);
	if (t->opt.rad_load || t->opt.rad_save) {
		if (!t->rad_filed) {
			((Tracer *)t)->rad_filed = true;
			rad_file_pretrace(t, cam, width, height, st);
		}
		return;
	}
	if (!t->rad)
		return;
	PretraceCtx pc = {t, cam, width, height, st};
	rad_pretrace(t->rad, width, height, pretrace_pixel, &pc);
}
