/* scene.h: the scene graph, the one data structure between front end and
 * renderer.
 *
 * The parser builds a Scene through plain structs and the constructors at
 * the bottom; the renderer reads it and never parses. Everything here is
 * allocated from scene->arena and lives until scene_free(). Shapes work in
 * their own local space: an Object carries an optional Transform and the
 * tracer moves rays into local space before calling the shape's methods.
 */
#ifndef SNELL_SCENE_H
#define SNELL_SCENE_H

#include <stdbool.h>
#include <stdint.h>
#include "base/vec.h"
#include "base/colour.h"
#include "base/arena.h"
#include "base/diag.h"
#include "base/stats.h"

/* ---- pigments ---------------------------------------------------------- */

typedef enum {
	PAT_SOLID,      /* colour */
	/* list patterns: map entries 0, 1, ... hold the colours or pigments */
	PAT_CHECKER, PAT_HEXAGON, PAT_BRICK, PAT_SQUARE, PAT_TRIANGULAR, PAT_CUBIC,
	/* patterns with a colour_map or pigment_map */
	PAT_GRADIENT, PAT_AGATE, PAT_BOXED, PAT_BOZO, PAT_BUMPS, PAT_CELLS,
	PAT_CRACKLE, PAT_CYLINDRICAL, PAT_DENTS, PAT_GRANITE, PAT_LEOPARD,
	PAT_MARBLE, PAT_ONION, PAT_PLANAR, PAT_QUILTED, PAT_RADIAL, PAT_RIPPLES,
	PAT_SPHERICAL, PAT_SPIRAL1, PAT_SPIRAL2, PAT_SPOTTED, PAT_WAVES, PAT_WOOD,
	PAT_WRINKLES, PAT_MANDEL, PAT_JULIA, PAT_MAGNET1M, PAT_MAGNET1J,
	PAT_MAGNET2M, PAT_MAGNET2J,
	PAT_AVERAGE,    /* the weighted mean of the pigment_map's pigments */
	PAT_IMAGE_MAP,  /* image: appearance/image_map.h */
	PAT_BUMP_MAP,   /* image (in a normal): appearance/image_map.h */
	PAT_MATERIAL_MAP, /* image (a texture's): the entry its index picks */
	PAT_IMAGE_PATTERN, /* image: its grey or alpha as the value */
	PAT_FACETS,     /* normals only */
	PAT_DENSITY_FILE,   /* a df3 voxel grid over the unit cube */
	PAT_FUNCTION,   /* a user function of the point (geometry/function.h) */
	PAT_PIGMENT_PATTERN,    /* the grey of a pigment (sub) */
	PAT_OBJECT,     /* list pattern: 1 inside the object, 0 outside */
	PAT_SLOPE,      /* the surface normal's slope (and altitude): slope */
	PAT_AOI,        /* the angle between the normal and the ray */
	/* uv_mapping: what follows it (a pigment's sub, a normal's map[0], a
	 * texture's tmap[0]) is evaluated at the hit's <u, v, 0>, the point
	 * and the outer pattern's own warps unused (POV-Ray's UV_MAP_PATTERN) */
	PAT_UV,
	PAT_TILING,     /* one of POV-Ray's tilings (tiling_type), in the x-z plane */
	PAT_PAVEMENT,   /* a pavement of polyforms (the pave_ fields), in the x-z plane */
} PatternKind;

/* The slope pattern's parameters (POV-Ray's Vals.Slope): the direction
 * the normal is measured along (unit, or a point with point_at), the
 * altitude direction, each with its low end and range (range 0: none), and
 * their weights (dir_len + alt_len = 1). */
typedef struct SlopeSpec {
	Vec3 dir, alt;
	double lo, range, alt_lo, alt_range;
	double dir_len, alt_len;
	bool point_at;
} SlopeSpec;

/* A df3 file: sx*sy*sz big-endian samples of `bytes` bytes (1, 2 or 4),
 * x fastest, read whole when the scene is parsed. */
typedef struct DensityFile {
	int sx, sy, sz;
	int bytes;
	const unsigned char *data;
} DensityFile;

struct ImageMap;

typedef enum { WAVE_RAMP, WAVE_TRIANGLE, WAVE_SINE, WAVE_SCALLOP, WAVE_CUBIC, WAVE_POLY } WaveKind;

/* A warp, or a transform, applied to the point before the pattern. */
typedef enum {
	WARP_TRANSFORM,      /* xf (its inverse is applied) */
	WARP_TURB,           /* warp { turbulence } */
	WARP_CLASSIC_TURB,   /* the pigment's own turbulence: always the innermost */
	WARP_REPEAT, WARP_BLACK_HOLE, WARP_PLANAR, WARP_CYLINDRICAL,
	WARP_SPHERICAL, WARP_TOROIDAL, WARP_CUBIC,
} WarpKind;

typedef struct {
	WarpKind kind;
	const Transform *xf;           /* WARP_TRANSFORM */
	Vec3 turb;                     /* turbulence amount */
	int octaves;                   /* 6 */
	double omega, lambda;          /* 0.5, 2 */
	int axis;                      /* repeat: 0..2 */
	double width;                  /* repeat */
	Vec3 offset, flip;             /* repeat (flip: +-1 per axis) */
	Vec3 centre;                   /* black_hole */
	double radius, strength, falloff;
	bool inverse, bh_repeat, uncertain;
	Vec3 repeat_vec, uncertainty;
	Vec3 orientation;              /* mapping warps, default <0,0,1> */
	double dist_exp, major_radius, plane_offset;
} Warp;

/* One entry of a colour_map, pigment_map or list pattern. */
typedef struct MapEntry {
	double value;
	Colour colour;
	const struct Pigment *pigment; /* non-NULL: a pigment_map entry */
} MapEntry;

typedef struct Pigment {
	PatternKind kind;
	Colour colour;                 /* PAT_SOLID */
	/* the point's way into pattern space, outermost first (POV-Ray's list
	 * order): each new transform or warp goes in front */
	const Warp *warps;
	int nwarps;
	const MapEntry *map;           /* NULL = the pattern's default map */
	int nmap;
	int nsub;                      /* list patterns: how many entries */
	double frequency, phase;       /* defaults 1, 0; frequency 0 skips the step */
	WaveKind wave;
	double exponent;               /* poly_wave, default 1 */
	int noise_generator;           /* 0 = global_settings' */
	Vec3 gradient;                 /* normalised */
	Vec3 brick_size;               /* default <8,3,4.5> */
	double mortar;                 /* default 0.5 */
	double agate_turb;             /* default 1 */
	Vec3 crackle_form;             /* default <-1,1,0> */
	double crackle_metric, crackle_offset;
	bool crackle_solid;
	double control0, control1;     /* quilted, 1 and 1 */
	int arms;                      /* spiral1/2 */
	int tiling_type;               /* tiling: 1 to 27 */
	/* pavement: number_of_sides (3), number_of_tiles (1), pattern (1),
	 * exterior, interior, form (0), each kept in a byte as POV-Ray does */
	unsigned char pave_sides, pave_tiles, pave_pattern, pave_exterior, pave_interior, pave_form;
	int iterations, fractal_exponent;
	int interior_type, exterior_type;
	double ifactor, efactor;
	double julia_x, julia_y;
	const struct ImageMap *image;  /* PAT_IMAGE_MAP, PAT_BUMP_MAP, PAT_MATERIAL_MAP, PAT_IMAGE_PATTERN */
	const DensityFile *df3;        /* PAT_DENSITY_FILE ... */
	int df3_interpolate;           /* ... 0 nearest, 1 trilinear, 2-9 tricubic */
	const struct FnProg *fn;       /* PAT_FUNCTION */
	const struct Pigment *sub;     /* PAT_PIGMENT_PATTERN, PAT_UV */
	const struct Object *object;   /* PAT_OBJECT (in pattern space) */
	const SlopeSpec *slope;        /* PAT_SLOPE */
} Pigment;

/* ---- normals ------------------------------------------------------------ */

/* One entry of a normal_map, slope_map or a list pattern's normals. */
typedef struct NormalEntry {
	double value;
	const struct Normal *normal;   /* normal_map / list (NULL: unperturbed) */
	double point, slope;           /* slope_map */
} NormalEntry;

/* A normal perturbation (POV-Ray's TNORMAL): a pattern, with its warps,
 * wave and parameters, that bends the surface normal. */
typedef struct Normal {
	Pigment pat;                   /* kind PAT_SOLID: no pattern given yet */
	double amount;                 /* bump_size, default 0.5 (single precision) */
	double delta;                  /* accuracy, default 0.02 (single precision) */
	bool no_bump_scale;
	const NormalEntry *map;        /* normal_map or list normals; NULL = none */
	int nmap;
	const NormalEntry *slope;      /* slope_map; NULL = none */
	int nslope;
	double facets_size, facets_coords, facets_metric;   /* 0.1, 0, 2 */
} Normal;

/* ---- finish, texture, interior ---------------------------------------- */

typedef struct Finish {
	RGB ambient;                   /* default 0.1 */
	RGB emission;                  /* default 0 */
	double diffuse;                /* default 0.6 */
	double diffuse_back;           /* default 0 */
	double brilliance;             /* default 1 */
	double phong, phong_size;      /* 0, 40 */
	double specular;               /* 0 */
	double roughness_exp;          /* 1/roughness; default 20 */
	double metallic;               /* 0 */
	/* reflection: min = max = 0 means no reflection rays at all */
	RGB refl_min, refl_max;
	bool refl_fresnel;
	double refl_falloff;           /* 1 */
	double refl_exponent_inv;      /* 1/exponent; default 1 */
	double refl_metallic;          /* 0 */
	bool conserve_energy;
	/* crand: a random amount up to crand is taken off each light's diffuse
	 * intensity (POV-Ray draws it from a generator; snell from the ray) */
	double crand;                  /* 0 */
	/* irid: thin-film interference tints light and reflections */
	double irid;                   /* 0: off */
	double irid_thickness;         /* 0 */
	double irid_turb;              /* 0 */
	/* The pre-3.1 interior items a finish may hold (`ior`, `caustics`,
	 * `refraction`): POV-Ray hands them to the interior of an object whose
	 * top texture is plain (scene_promote_finish_interiors). Caustics is
	 * the raw value there, without the interior block's factor of 45. */
	bool has_ior, has_caustics, has_refraction;
	float ior, caustics, refraction;
} Finish;

struct TextureStack;

/* One entry of a texture_map, or of a list pattern's textures. */
typedef struct TexMapEntry {
	double value;
	const struct TextureStack *tex;
} TexMapEntry;

typedef struct Texture {
	Pigment *pigment;
	Finish *finish;
	Normal *normal;                /* NULL: the surface normal as it is */
	/* A patterned texture (texture_map, list pattern, average) has a
	 * pattern and entries instead of a pigment, normal and finish: the
	 * entries' textures are shaded at the point the pattern's warps make
	 * and their colours blended. */
	Pigment *pattern;              /* NULL: a plain texture */
	const TexMapEntry *tmap;
	int ntmap;
} Texture;

/* Layered textures: layers[0] is the top layer (the last one written). */
typedef struct TextureStack {
	Texture **layers;
	int nlayers;
} TextureStack;

/* Participating media (POV-Ray's Media, interior/media.cpp): what a unit
 * of length absorbs, emits and scatters at full density; the density is
 * the product of the density pigments' colours (1 with none). */
typedef enum { SCATTER_ISOTROPIC = 1, SCATTER_MIE_HAZY, SCATTER_MIE_MURKY, SCATTER_RAYLEIGH,
               SCATTER_HENYEY_GREENSTEIN } ScatterType;

typedef struct Media {
	int method;                    /* 1, 2 or 3 (3 since #version 3.5) */
	int intervals;                 /* 1 (10 before 3.5) */
	int min_samples, max_samples;  /* 10, 10 (1, 1 before 3.5) */
	double jitter;                 /* 0 */
	double aa_threshold;           /* 0.1 */
	int aa_level;                  /* 3 */
	double confidence, variance, ratio;   /* 0.9, 1/128, 0.9 */
	RGB absorption, emission, scattering;
	RGB extinction;                /* absorption + sc_ext * scattering */
	ScatterType type;              /* isotropic */
	double eccentricity;           /* Henyey-Greenstein g */
	double sc_ext;                 /* scattering's share of extinction, 1 */
	bool use_extinction, use_emission, use_scattering;
	const Pigment **density;       /* multiplied; none = constant 1 */
	int ndensity;
	const double *threshold;       /* max_samples variance bounds (methods 1, 2) */
	bool ignore_photons;           /* `collect off`: media photons do not light it */
} Media;

typedef struct Interior {
	double ior;                    /* default 1 */
	double fade_distance;          /* 0 */
	double fade_power;             /* 0 */
	RGB fade_colour;               /* black */
	double caustics;               /* parsed value * 45 */
	/* dispersion: the ior spreads over the spectrum by this ratio, traced
	 * in disp_samples bands; it counts only where `ior` was given (POV-Ray
	 * gives an interior without one the atmosphere's ior and dispersion) */
	double dispersion;             /* 1 */
	int disp_samples;              /* 7 */
	bool ior_given;
	/* `refraction`, the pre-3.1 item: it scales what refraction brings
	 * through (and the photons it carries). A plain texture's finish
	 * always sets it, to 1 unless it says otherwise. */
	double old_refract;            /* 1 */
	const Media **media;           /* interior media, in scene order */
	int nmedia;
} Interior;

/* ---- geometry ----------------------------------------------------------- */

typedef struct { Vec3 o, d; } Ray;      /* d need not be unit length in local space */

struct Object;
struct Scene;

/* One surface crossing along a ray. `obj` is the primitive that was hit
 * (the one whose texture and interior apply), not its CSG parent. */
typedef struct {
	double t;
	const struct Object *obj;
	Vec3 p_local;                  /* hit point in obj's local space */
	int part;                      /* shape-private: which face/cap/root */
	double u;                      /* shape-private: a curve parameter of the hit */
	Vec3 n;                        /* shape-private: a normal found with the crossing */
} Isect;

#define ISECT_MAX 64                   /* crossings one shape may report per ray */

/* Where a crossing at t goes among the *n kept in out (at most max, the
 * nearest ones): the next free slot (counted into *n), else the farthest
 * one's if t is nearer, else NULL (the crossing is dropped). */
Isect *isect_slot(Isect *out, int *n, int max, double t);

struct Stats;                          /* base/stats.h */

typedef struct ShapeOps {
	int kind;                      /* SHAPE_* from stats.h, for the statistics */
	/* All crossings with t in (tmin, tmax), in any order; returns the count
	 * (at most max). `r` is already in the object's local space. A shape
	 * made of objects (CSG) tests them with object_intersect, which counts
	 * each into st (may be NULL); a primitive ignores st. */
	int (*intersect)(const struct Object *o, const Ray *r, double tmin, double tmax,
	                 Isect *out, int max, struct Stats *st);
	/* Unit outward normal at a hit, in local space (unit: object_normal
	 * normalises again only after a transform). */
	Vec3 (*normal)(const struct Object *o, const Isect *h);
	/* Point strictly inside the (local-space) solid? */
	bool (*inside)(const struct Object *o, Vec3 p);
	/* Local-space bounding box; false if unbounded. */
	bool (*bounds)(const struct Object *o, Vec3 *lo, Vec3 *hi);
	/* Optional: the world box POV-Ray's min_extent reports, where POV-Ray
	 * derives it from the shape under its transform xf (may be NULL)
	 * rather than by boxing the local box (cones and cylinders). */
	bool (*extent)(const struct Object *o, const Mat4 *xf, Vec3 *lo, Vec3 *hi);
	/* Optional (NULL for most shapes). hit_texture: the texture of this
	 * particular hit when the shape carries its own (a mesh triangle's),
	 * NULL to use the object's. transform: called by object_transform so
	 * that such shape-private textures move with the object. */
	const struct TextureStack *(*hit_texture)(const struct Object *o, const Isect *h);
	/* Optional. hit_weights: the textures POV-Ray blends at this hit (a
	 * blob's components', a mesh triangle's three vertices'): up to max
	 * (texture, weight) pairs, weights summing to 1, a NULL texture meaning
	 * the object's own; 0 when the hit has a single texture (hit_texture's).
	 * hit_uv: the surface's uv coordinates at the hit (uv_mapping), false
	 * when the shape has none. */
	int (*hit_weights)(const struct Object *o, const Isect *h, const struct TextureStack **tex,
	                   double *w, int max);
	bool (*hit_uv)(const struct Object *o, const Isect *h, double uv[2]);
	/* Optional, with hit_texture: every texture the shape carries of its
	 * own (NULL entries allowed), for the tracer's effect analysis. */
	int (*own_textures)(const struct Object *o, const struct TextureStack *const **out);
	void (*transform)(struct Scene *s, struct Object *o, const Transform *t);
	/* Optional. prepare: called once the scene is final (scene_prepare),
	 * to build what speeds up the object's tests (CSG: a tree over its
	 * children); false when out of memory. It may be called again and
	 * then does nothing. release: frees what prepare made (scene_free). */
	bool (*prepare)(struct Object *o);
	void (*release)(struct Object *o);
	/* Optional: take t into the shape's own parameters (a sphere's centre
	 * and radius under a similarity) instead of into o->xf, so that its
	 * tests transform no ray; false leaves t to o->xf. Only asked while
	 * o->xf is NULL; o->data may be shared with copies (replace it). */
	bool (*absorb)(struct Scene *s, struct Object *o, const Transform *t);
	/* POV-Ray drops the bounded_by of a top-level object it finds cheap to
	 * intersect (keeping only the tighter box); CSG, poly, quadric and text
	 * keep theirs. */
	bool keeps_bound;
	/* The solid reaches past the bounds, which hold only the surface (a
	 * height_field is inside all the way below its floor): a CSG
	 * intersection's box leaves it out, as POV-Ray's does. */
	bool solid_past_bounds;
} ShapeOps;

typedef enum { CSG_NONE, CSG_UNION, CSG_MERGE, CSG_INTERSECTION, CSG_DIFFERENCE } CsgKind;

typedef struct Object {
	const ShapeOps *ops;
	void *data;                    /* shape-private parameters */
	Transform *xf;                 /* local -> world; NULL = identity */
	/* What a ray that reaches the object reads first (object_intersect,
	 * the tracer's visitors), kept together in its first 40 bytes: at a
	 * million objects each one reached is a cache miss. nclip, nbound and
	 * has_box are described with clip and bound below. */
	int nclip, nbound;
	bool has_box;
	bool inverse;
	/* the tracer's table entry for this object plus one (trace.c's
	 * info_of, set by tracer_new; 0: none yet) */
	int info_slot;
	TextureStack tex;              /* nlayers 0 = inherit (then default texture) */
	TextureStack int_tex;          /* interior_texture, seen from inside; 0 = inherit (then none) */
	Interior *interior;            /* NULL = inherit (then default interior) */
	bool no_shadow, no_image, no_reflection, hollow, double_illuminate;
	bool no_radiosity;             /* invisible to radiosity sample rays */
	/* `uv_mapping` as an object modifier: every texture of the object sees
	 * the hit's <u, v, 0> for the point, and the object's transforms no
	 * longer move its textures (POV-Ray's UV_FLAG) */
	bool uv_mapping;
	float rad_importance;          /* radiosity { importance }: 0 = not given */
	bool no_split;                 /* union: `split_union off` */
	/* intersection, difference: `cutaway_textures`. Its untextured
	 * children (and theirs, through nested CSG) show the textures of the
	 * members that hold the hit point (the tracer's cut_textures). */
	bool cutaway;
	/* light_group: a union whose `lights` light only what is inside it;
	 * group_id numbers it when placed (Light.group) */
	bool light_group, global_lights;
	int group_id;
	/* photons { }: PH_* flags as written on this object (inherited ones
	 * are resolved by the tracer) and the target's spacing multiplier */
	unsigned char ph_flags;
	float ph_density;
	/* CSG */
	CsgKind csg;
	struct Object **children;
	int nchildren;
	int depth;                     /* CSG levels below and including this one; 0 = shape */
	struct Light *lights;          /* a CSG's light sources: moved with it, and put in */
	int nlights;                   /* the scene when it is placed (scene_add_object) */
	struct Object *parent;
	/* POV-Ray's own box of a CSG as min_extent reports it: float corner
	 * then float lengths, boxed again by each transform of the CSG
	 * (csg.c); NULL: the members' boxes (unbounded, or not made by csg_new) */
	float *pov_box;
	/* clipped_by and bounded_by: world-space objects that move with this
	 * one. clip == bound (the same array) after `clipped_by { bounded_by }`
	 * or `bounded_by { clipped_by }`. has_box: POV-Ray's bounding box
	 * narrowed to theirs (world space, object_limit_box); a ray that misses
	 * it misses the object. (nclip, nbound and has_box are at the top.) */
	struct Object **clip, **bound;
	Vec3 box_lo, box_hi;
} Object;

/* ---- lights and camera -------------------------------------------------- */

typedef struct Light {
	Vec3 location;
	RGB colour;
	bool shadowless;
	bool parallel;
	bool spotlight;
	bool cylinder;                 /* a cylinder light: parallel, lit within a tube */
	Vec3 point_at;                 /* default <0,0,1> */
	double radius_cos, falloff_cos, tightness;   /* spotlight (tightness: cylinder too) */
	double cyl_radius, cyl_falloff;              /* cylinder: in units, default 0.75, 1 */
	double fade_distance, fade_power;
	/* area light: n1 == 0 means a point light */
	Vec3 axis1, axis2;
	int n1, n2;
	int adaptive;                  /* default 100 */
	bool jitter, circular, orient;
	bool area_illumination;        /* shade each area sample as a light of its own */
	/* looks_like: an object shown in the light's place that casts no
	 * shadow; each light owns its own, moved with it by light_transform,
	 * and scene_add_light places a copy of it in the scene */
	struct Object *looks_like;
	/* projected_through: only light passing through this object arrives
	 * (the object is not in the scene); moved and copied with the light */
	struct Object *projected_through;
	/* light_group: 0 for a global light, else the number of the placed
	 * light_group it belongs to (it lights that group's objects only) */
	int group;
	bool media_interaction;        /* lights scattering media: default on */
	bool media_attenuation;        /* media and fog dim its shadow rays: off */
	unsigned char ph_flags;        /* photons { }: PH_RFR_* and PH_RFL_* */
	bool ph_area_light;            /* photons { area_light } */
} Light;

/* photons { } flags of objects and lights (POV-Ray's PH_*_FLAG): refraction
 * and reflection each have an explicit on and off, unset meaning "as the
 * light (or object) says". */
enum {
	PH_TARGET = 1, PH_PASSTHRU = 2, PH_IGNORE = 4,    /* ignore: collect off */
	PH_RFR_ON = 8, PH_RFR_OFF = 16, PH_RFL_ON = 32, PH_RFL_OFF = 64,
};

typedef enum {
	CAM_PERSPECTIVE, CAM_ORTHOGRAPHIC, CAM_FISHEYE, CAM_ULTRA_WIDE_ANGLE, CAM_OMNIMAX,
	CAM_PANORAMIC, CAM_CYLINDER_1, CAM_CYLINDER_2, CAM_CYLINDER_3, CAM_CYLINDER_4,
	CAM_SPHERICAL, CAM_MESH
} CameraType;

/* mesh_camera: rays per pixel, the face distribution method (0 to 3), the
 * longest a camera ray may go (0: no limit), smooth normals (method 3), and
 * the meshes with the running totals of their face counts; method 3 also
 * has a 10 by 10 grid of the first mesh's faces over uv (bit i of words
 * xref[c * xwords ...] says face i reaches u column c, for c < 10, or v
 * column c - 10). */
typedef struct {
	int rays, method;
	double max_dist;
	bool smooth;
	const struct Object **meshes;
	int nmeshes;
	int *total;
	uint32_t *xref;
	int xwords;
} MeshCamera;

/* The final camera vectors, after POV-Ray's modifier rules (scene.h does not
 * know about look_at: the parser applies it). `angle` is used as it is by
 * the fisheye, ultra_wide_angle and cylinder cameras (perspective and
 * orthographic fold it into direction); h_angle, v_angle are the spherical
 * camera's. Focal blur is on when aperture != 0 and blur_samples > 0. */
typedef struct Camera {
	CameraType type;
	Vec3 location, direction, up, right;
	double angle;                  /* default 90 */
	double h_angle, v_angle;       /* default 360, 180 */
	double aperture;               /* default 0: no focal blur */
	int blur_samples, blur_samples_min;
	double confidence, variance;   /* default 0.9, 1e-4 */
	double focal_distance;         /* from the location to focal_point */
	const Normal *normal;          /* bends every camera ray; NULL = none */
	MeshCamera mesh;               /* CAM_MESH only */
} Camera;

/* ---- atmosphere (trace/atmosphere.c applies them) ------------------------ */

typedef enum { FOG_CONSTANT = 1, FOG_GROUND = 2 } FogType;

typedef struct Fog {
	FogType type;                  /* default constant */
	double distance;               /* 0: the fog does nothing */
	Colour colour;                 /* default black */
	double offset, alt;            /* ground fog: density 1 below offset, 1/(1+h^2) above */
	Vec3 up;                       /* unit; default y */
	/* turbulence: the depth through the fog is thinned by up to turb_depth
	 * times the turbulence at the middle of the ray's span (scaled
	 * componentwise by turb), less so the thicker the span */
	bool turbulent;
	Vec3 turb;                     /* default 0 */
	int octaves;                   /* 6 */
	double omega, lambda;          /* 0.5, 2 */
	double turb_depth;             /* 0.5 */
} Fog;

/* sky_sphere: pigments seen in the direction of rays that hit nothing, the
 * last listed on top; the direction is taken back through `xf`. */
typedef struct SkySphere {
	const Pigment **pigments;
	int npigments;
	RGB emission;                  /* default 1 */
	Transform xf;
	bool have_xf;
} SkySphere;

/* rainbow: a colour_map laid over rays around the antisolar direction
 * (trace/atmosphere.c), as POV-Ray's parser leaves it: angles in radians,
 * `angle` already less half the width, up made perpendicular to the
 * direction. arc_angle and falloff_angle are half angles in radians, except
 * POV-Ray's default arc_angle, which stays 180 "radians" (no limit). */
typedef struct Rainbow {
	double angle, width;
	double distance;               /* default 1e7 */
	double jitter;                 /* of the colour_map index */
	Vec3 antisolar, up, right;     /* unit */
	double arc_angle, falloff_angle, falloff_width;
	const Pigment *pigment;        /* gradient x over the colour_map; NULL: none */
} Rainbow;

/* ---- the scene ---------------------------------------------------------- */

typedef enum { GAMMA_NONE, GAMMA_POWER } GammaMode;

/* global_settings { radiosity { } } as POV-Ray 3.7 keeps it (its
 * defaults: radiosity.h SceneRadiositySettings). */
typedef struct RadiositySettings {
	bool enabled;
	double brightness;             /* 1 */
	int count;                     /* 35 */
	int directions;                /* count's second value: the pool, 1600 */
	double error_bound;            /* 1.8 */
	double gray_threshold;         /* 0 */
	double low_error_factor;       /* 0.5 */
	double minimum_reuse;          /* 0.015 */
	double maximum_reuse;          /* 0.2 */
	int nearest_count;             /* 5 */
	int nearest_count_apt;         /* its second value (adaptive pretrace): 0 */
	int recursion_limit;           /* 2 */
	double max_sample;             /* -1: no limit */
	double adc_bailout;            /* 0.01 */
	bool normal, media, subsurface, always_sample;
	double pretrace_start;         /* 0.08 */
	double pretrace_end;           /* 0.04 */
} RadiositySettings;

/* global_settings { photons { } } (POV-Ray 3.7's ScenePhotonSettings as
 * its parser fills it; -1 for max_trace_level and adc_bailout: the scene's). */
typedef struct PhotonSettings {
	bool enabled;
	double spacing;                /* 1 */
	int count;                     /* 0: spacing is used */
	int gather_min, gather_max;    /* 20, 100 */
	double jitter;                 /* 0.4 */
	int max_trace_level;           /* -1 */
	double adc_bailout;            /* -1 */
	double autostop;               /* 0.5 */
	double expand_tolerance;       /* 0.2 */
	int expand_min;                /* 35 */
	double radius, radius_mult;    /* -1 (estimated), 1 */
	/* photons in media (`media steps, factor`): 0 steps is off */
	int max_media_steps;           /* 0 */
	double media_spacing_factor;   /* 1 */
	double media_radius, media_radius_mult;  /* -1 (estimated), 1: radius's third and fourth */
	/* save_file / load_file (the later one wins): the name as written,
	 * opened relative to the working folder; NULL: neither */
	const char *file;
	bool load;
	SrcLoc file_at;
	/* load_file: the file's bytes, read and checked by the parser (scene
	 * arena); the tracer builds its maps from them instead of shooting */
	const unsigned char *loaded;
	size_t loaded_len;
} PhotonSettings;

typedef struct Settings {
	int max_trace_level;           /* default 5 */
	double adc_bailout;            /* default 1/255 */
	RGB ambient_light;             /* default 1 */
	bool assumed_gamma_set;
	bool assumed_gamma_srgb;
	double assumed_gamma;          /* 1.0 if set to srgb */
	double version;                /* effective language version, e.g. 3.7 (3.62 without #version) */
	bool version_seen;
	Colour background;             /* default black, transmit 1 */
	int noise_generator;           /* default 2; 1 in a scene below #version 3.5 */
	bool noise_generator_set;      /* given in global_settings */
	int number_of_waves;           /* default 10 */
	RGB irid_wavelength;           /* default <0.70, 0.52, 0.48> */
	bool uses_uv;                  /* some uv_mapping: hits need their uv */
	RadiositySettings radiosity;
	PhotonSettings photons;
} Settings;

typedef struct Scene {
	Arena arena;
	Camera camera;
	Settings settings;
	Light *lights;
	int nlights, caplights;
	Object **objects;              /* top-level objects in scene order */
	int nobjects, capobjects;
	Texture *default_texture;
	Interior *default_interior;
	Fog *fogs;                     /* in scene order */
	int nfogs;
	const Media **media;           /* atmospheric media */
	int nmedia;
	const SkySphere *sky_sphere;   /* NULL: none */
	Rainbow *rainbows;             /* in scene order */
	int nrainbows;
	int nlight_groups;             /* light_groups placed (Light.group 1..n) */
} Scene;

Scene *scene_new(void);
void scene_free(Scene *s);
void scene_add_object(Scene *s, Object *o);
void scene_add_light(Scene *s, const Light *l);

/* Defaults, as POV-Ray 3.7 has them (pov-semantics.md §3.1, §4.1, §9.2). */
Pigment *scene_new_pigment(Scene *s);
Finish *scene_new_finish(Scene *s);
Texture *scene_new_texture(Scene *s);
Interior *scene_new_interior(Scene *s);
/* After the parse, as POV-Ray's Post_Process: the finish of each object's
 * top texture, when that texture is plain, hands its ior, caustics and
 * refraction to the object's interior (a new one where that changes it). */
void scene_promote_finish_interiors(Scene *s);
void scene_default_camera(Camera *c);
void scene_default_light(Light *l);

/* Shape constructors (one file per shape defines its own). */
Object *sphere_new(Scene *s, Vec3 centre, double radius);
Object *plane_new(Scene *s, Vec3 normal, double distance);
/* An axis-aligned plane's half-space as a box (infinite on the other
 * axes); false for any other object (plane.c). */
bool plane_half_box(const Object *o, Vec3 *lo, Vec3 *hi);
/* A plane in world space (no transform, clip or bound); plane_distance
 * (shapes.h) is where a ray meets it. */
bool plane_is_bare(const Object *o);
Object *csg_new(Scene *s, CsgKind kind, Object **children, int n);
/* object_transform's step for a CSG's own box (see Object.pov_box). */
void csg_transform_pov_box(Scene *s, Object *o, const Transform *t);

/* Deep copy for `object { Ident ... }` (textures are shared until modified). */
Object *object_copy(Scene *s, const Object *o);
/* Apply a transform to an object and to any textures already attached. */
void object_transform(Scene *s, Object *o, const Transform *t);
void pigment_transform(Scene *s, Pigment *p, const Transform *t);
/* The same for a normal's pattern (n must be the caller's own). */
void normal_transform(Scene *s, Normal *n, const Transform *t);
/* A media whose densities are moved by t (a new one: media are shared). */
const Media *media_transformed(Scene *s, const Media *m, const Transform *t);
/* Put w in front of p's warps (it becomes the outermost). */
void pigment_add_warp(Scene *s, Pigment *p, const Warp *w);
/* p's classic turbulence (the innermost warp), made if p has none; p's
 * warp array is copied first, so the result may be changed. */
Warp *pigment_classic_turb(Scene *s, Pigment *p);
/* Move a light's position, target and area-light axes by t. */
void light_transform(Scene *s, Light *l, const Transform *t);
/* Give l a looks_like of its own (a copy), before a copy of a declared
 * light is transformed. */
void light_own_looks_like(Scene *s, Light *l);  /* and its projected_through */

/* Union splitting, as POV-Ray links objects into its scene (Link_To_Frame
 * in parse.cpp of 3.7): scene_link() returns, in scene order, the objects
 * the bounding hierarchy holds, with every union that splits replaced by
 * its children, recursively; *n gets the count, and the array (malloc'd,
 * NULL only when out of memory) is the caller's to free. The tree in
 * s->objects stays as it is: what a child inherits from the unions above
 * it (texture, interior, flags) is still read from there. */
bool scene_union_splits(const Object *o);
Object **scene_link(const Scene *s, int *n);
/* Run every object's prepare hook (unions that split are skipped: their
 * children are tested on their own). Call it once the scene is final,
 * before rendering and from one thread; false when out of memory. */
bool scene_prepare(const Scene *s);

/* Object-level geometry in world space (scene.c), shared by the
 * tracer, CSG and the BVH visitor: the object's transform is applied here,
 * `inverse` is honoured, and each primitive test is counted into st (may be
 * NULL) under its shape kind. */
int object_intersect_placed(const Object *o, const Ray *r, double tmin, double tmax,
                            Isect *out, int max, struct Stats *st);
/* Most objects the tracer tests are a bare shape in world space (no
 * transform, clip or bound): for them the test is the shape's own, inline
 * here, without the general path's frame (its save and restore of
 * registers was a quarter of the work per object on field.pov). */
static inline int object_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                                   Isect *out, int max, struct Stats *st)
{
	if (o->has_box || o->nbound || o->xf || o->nclip)
		return object_intersect_placed(o, r, tmin, tmax, out, max, st);
	int n = o->ops->intersect(o, r, tmin, tmax, out, max, st);
	if (st) {
		st->isect_tests[o->ops->kind]++;
		if (n > 0)
			st->isect_hits[o->ops->kind]++;
	}
	return n;
}
bool object_inside(const Object *o, Vec3 p);
/* Inside the object as inverted by a CSG difference: POV-Ray inverts the
 * shape but not its clipped_by, so this is "inside every clip and outside
 * the shape". */
/* The shape's inside with its own inverse but without its clip, as
 * POV-Ray's Inside method answers it (cutaway_textures asks this). */
bool object_inside_unclipped(const Object *o, Vec3 p);
bool object_inside_inverted(const Object *o, Vec3 p);
/* Recompute o->has_box from o's clip and bound objects (after either
 * changes or o moves): each narrows the box to the intersection of their
 * boxes when that is smaller by volume, as POV-Ray's parser does. */
void object_limit_box(Object *o);
Vec3 object_normal(const Isect *h);          /* unit, world, outward (inverse flips) */
/* The point uv_mapping evaluates patterns at, <u, v, 0>: the hit
 * primitive's uv (ShapeOps.hit_uv), or, for a shape without uv, the world
 * hit point wp's x and y (POV-Ray's default UVCoord). */
Vec3 object_uv(const Isect *h, Vec3 wp);

#endif
