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
#include "base/vec.h"
#include "base/colour.h"
#include "base/arena.h"

/* ---- pigments ---------------------------------------------------------- */

typedef enum {
	PAT_SOLID,      /* colour */
	PAT_CHECKER,    /* list pattern: sub[0], sub[1] */
	PAT_HEXAGON,    /* list pattern: sub[0..2] */
	PAT_BRICK,      /* list pattern: sub[0] mortar, sub[1] brick */
	PAT_GRADIENT,   /* colour_map over P.gradient */
	PAT_IMAGE_MAP,  /* image: appearance/image_map.h */
} PatternKind;

struct ImageMap;

typedef struct { double value; Colour colour; } MapEntry;

typedef struct Pigment {
	PatternKind kind;
	Colour colour;                 /* PAT_SOLID */
	struct Pigment *sub[3];        /* list patterns */
	int nsub;
	MapEntry *map;                 /* colour_map, NULL = black->white */
	int nmap;
	Vec3 gradient;                 /* normalised */
	double frequency, phase;       /* defaults 1, 0 */
	Vec3 brick_size;               /* default <8,3,4.5> */
	double mortar;                 /* default 0.5 */
	const struct ImageMap *image;  /* PAT_IMAGE_MAP */
	Transform *xf;                 /* pattern space; NULL = identity */
} Pigment;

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
} Finish;

typedef struct Texture {
	Pigment *pigment;
	Finish *finish;
} Texture;

/* Layered textures: layers[0] is the top layer (the last one written). */
typedef struct TextureStack {
	Texture **layers;
	int nlayers;
} TextureStack;

typedef struct Interior {
	double ior;                    /* default 1 */
	double fade_distance;          /* 0 */
	double fade_power;             /* 0 */
	RGB fade_colour;               /* black */
	double caustics;               /* parsed value * 45 */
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
} Isect;

#define ISECT_MAX 64                   /* crossings one shape may report per ray */

struct Stats;                          /* base/stats.h */

typedef struct ShapeOps {
	int kind;                      /* SHAPE_* from stats.h, for the statistics */
	/* All crossings with t in (tmin, tmax), in any order; returns the count
	 * (at most max). `r` is already in the object's local space. A shape
	 * made of objects (CSG) tests them with object_intersect, which counts
	 * each into st (may be NULL); a primitive ignores st. */
	int (*intersect)(const struct Object *o, const Ray *r, double tmin, double tmax,
	                 Isect *out, int max, struct Stats *st);
	/* Unit outward normal at a hit, in local space. */
	Vec3 (*normal)(const struct Object *o, const Isect *h);
	/* Point strictly inside the (local-space) solid? */
	bool (*inside)(const struct Object *o, Vec3 p);
	/* Local-space bounding box; false if unbounded. */
	bool (*bounds)(const struct Object *o, Vec3 *lo, Vec3 *hi);
	/* Optional (NULL for most shapes). hit_texture: the texture of this
	 * particular hit when the shape carries its own (a mesh triangle's),
	 * NULL to use the object's. transform: called by object_transform so
	 * that such shape-private textures move with the object. */
	const struct TextureStack *(*hit_texture)(const struct Object *o, const Isect *h);
	void (*transform)(struct Scene *s, struct Object *o, const Transform *t);
	/* POV-Ray drops the bounded_by of a top-level object it finds cheap to
	 * intersect (keeping only the tighter box); CSG, poly, quadric and text
	 * keep theirs. */
	bool keeps_bound;
} ShapeOps;

typedef enum { CSG_NONE, CSG_UNION, CSG_MERGE, CSG_INTERSECTION, CSG_DIFFERENCE } CsgKind;

typedef struct Object {
	const ShapeOps *ops;
	void *data;                    /* shape-private parameters */
	Transform *xf;                 /* local -> world; NULL = identity */
	TextureStack tex;              /* nlayers 0 = inherit (then default texture) */
	Interior *interior;            /* NULL = inherit (then default interior) */
	bool no_shadow, no_image, no_reflection, inverse, hollow, double_illuminate;
	/* CSG */
	CsgKind csg;
	struct Object **children;
	int nchildren;
	int depth;                     /* CSG levels below and including this one; 0 = shape */
	struct Object *parent;
	/* clipped_by and bounded_by: world-space objects that move with this
	 * one. clip == bound (the same array) after `clipped_by { bounded_by }`
	 * or `bounded_by { clipped_by }`. has_box: POV-Ray's bounding box
	 * narrowed to theirs (world space, object_limit_box); a ray that misses
	 * it misses the object. */
	struct Object **clip, **bound;
	int nclip, nbound;
	bool has_box;
	Vec3 box_lo, box_hi;
} Object;

/* ---- lights and camera -------------------------------------------------- */

typedef struct Light {
	Vec3 location;
	RGB colour;
	bool shadowless;
	bool parallel;
	bool spotlight;
	Vec3 point_at;                 /* default <0,0,1> */
	double radius_cos, falloff_cos, tightness;   /* spotlight */
	double fade_distance, fade_power;
	/* area light: n1 == 0 means a point light */
	Vec3 axis1, axis2;
	int n1, n2;
	int adaptive;                  /* default 100 */
	bool jitter, circular, orient;
} Light;

typedef enum { CAM_PERSPECTIVE, CAM_ORTHOGRAPHIC } CameraType;

/* The final camera vectors, after POV-Ray's modifier rules (scene.h does not
 * know about look_at or angle: the parser applies them). */
typedef struct Camera {
	CameraType type;
	Vec3 location, direction, up, right;
} Camera;

/* ---- the scene ---------------------------------------------------------- */

typedef enum { GAMMA_NONE, GAMMA_POWER } GammaMode;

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
void scene_default_camera(Camera *c);
void scene_default_light(Light *l);

/* Shape constructors (one file per shape defines its own). */
Object *sphere_new(Scene *s, Vec3 centre, double radius);
Object *plane_new(Scene *s, Vec3 normal, double distance);
Object *csg_new(Scene *s, CsgKind kind, Object **children, int n);

/* Deep copy for `object { Ident ... }` (textures are shared until modified). */
Object *object_copy(Scene *s, const Object *o);
/* Apply a transform to an object and to any textures already attached. */
void object_transform(Scene *s, Object *o, const Transform *t);
void pigment_transform(Scene *s, Pigment *p, const Transform *t);
/* Move a light's position, target and area-light axes by t. */
void light_transform(Light *l, const Transform *t);

/* Object-level geometry in world space (scene.c), shared by the
 * tracer, CSG and the BVH visitor: the object's transform is applied here,
 * `inverse` is honoured, and each primitive test is counted into st (may be
 * NULL) under its shape kind. */
int object_intersect(const Object *o, const Ray *r, double tmin, double tmax,
                     Isect *out, int max, struct Stats *st);
bool object_inside(const Object *o, Vec3 p);
/* Inside the object as inverted by a CSG difference: POV-Ray inverts the
 * shape but not its clipped_by, so this is "inside every clip and outside
 * the shape". */
bool object_inside_inverted(const Object *o, Vec3 p);
/* Recompute o->has_box from o's clip and bound objects (after either
 * changes or o moves): each narrows the box to the intersection of their
 * boxes when that is smaller by volume, as POV-Ray's parser does. */
void object_limit_box(Object *o);
Vec3 object_normal(const Isect *h);          /* unit, world, outward (inverse flips) */

#endif
