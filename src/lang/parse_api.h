/* parse_api.h: what the statement parsers share (parser.c, parse_shapes.c,
 * parse_texture.c, parse_pattern.c). Each parse function is named after its
 * grammar rule in grammar/pov.ebnf. */
#ifndef SNELL_PARSE_API_H
#define SNELL_PARSE_API_H

#include "lang/directive.h"
#include "lang/expr.h"
#include "lang/keywords.h"

/* Token tests and consumption. */
bool parse_at_kw(Parse *p, int kw);
bool parse_take_kw(Parse *p, int kw);
bool parse_at_punct(Parse *p, int c);
bool parse_take_punct(Parse *p, int c);
PTok parse_expect_punct(Parse *p, int c, const char *ctx);
void parse_optional_comma(Parse *p);
/* An argument after the first: the optional comma before it, then the value. */
Vec3 parse_comma_vector(Parse *p);
double parse_comma_float(Parse *p);
/* '{' after a block keyword; returns the opener for the closing message. */
PTok parse_open_block(Parse *p, const PTok *kw);
/* A '}' is required here: reports "expected '}' to close 'kw' opened at L:C"
 * (or that `found` is a keyword snell does not support yet). */
_Noreturn void parse_block_error(Parse *p, const PTok *kw, const PTok *found);
/* The '}' that closes the block opened after `kw`, or parse_block_error. */
void parse_close_block(Parse *p, const PTok *kw);
/* The items of a keyword block, one per call: at the closing '}' (left for
 * parse_close_block) false; else the next token, which must be a keyword
 * (anything else, the end of the file too, is parse_block_error), consumed
 * into *k. A block parser switches on k->t.code and sends any keyword it
 * does not take to parse_block_error. */
bool parse_block_keyword(Parse *p, const PTok *kw, PTok *k);
/* A block that may start with an identifier (`finish { F ... }`): its
 * value, which must be of kind `want` or "expected <what>" is reported;
 * NULL if the next token is not an identifier. */
Value *parse_leading_ident(Parse *p, ValKind want, const char *what);
/* A map block's next entry (pigment_map, normal_map, slope_map,
 * texture_map; parse_pattern.c): true at '[' with the entry's value in *v,
 * false once the block is closed. */
bool parse_map_entry(Parse *p, const PTok *kw, int n, bool value_optional, const char *what, double *v);
/* Does a float expression start here? (for optional values like `metallic [f]`) */
bool parse_at_float(Parse *p);
/* An optional boolean after a flag keyword: `hollow`, `hollow on`, `hollow 0`. */
bool parse_flag_value(Parse *p);
/* RGB-only colour contexts (§9.1): a float is grey; f/t warn if nonzero. */
RGB parse_rgb(Parse *p);
/* The value an identifier names, with array indexing; NULL if not that kind
 * (lazy values are reported as unsupported). */
Value *parse_ident_value(Parse *p, const PTok *id, ValKind want);

/* Transform items (translate, rotate, scale, matrix, transform): true and
 * *t filled if the next token was one. */
bool parse_transform_item(Parse *p, Transform *t);
void parse_transform_block(Parse *p, Transform *out);

/* Textures (parse_texture.c; pigments and colour maps: parse_pattern.c).
 * Each starts from `base` (NULL = the scene's default) and returns it as
 * it is when the block changes nothing, or a new value: they are
 * copy-on-write, and nothing that may be shared (a declared value, the
 * default, another object's texture) is ever modified in place. The _copy functions are shallow copies to modify. */
Pigment *parse_pigment(Parse *p, const Pigment *base);
/* uv_mapping needs a surface hit: where a pigment (or normal) is evaluated
 * without one (a pigment function, sky_sphere, a density, the camera's
 * normal) POV-Ray stops with an error, and so does this, at `at`. */
void parse_refuse_uv(const Pigment *pg, const Normal *n, SrcLoc at, const char *where);
Normal *parse_normal(Parse *p, const Normal *base);
/* After `normal` in a texture or object (kw): tx's normal, modified or new;
 * a normal without a pattern is an error here, where it is used. */
void parse_texture_normal(Parse *p, Texture *tx, const PTok *kw);
/* POV-Ray's Link_Textures rule: nothing is layered over a patterned
 * texture, and a patterned texture over nothing else (error at `at`). */
void parse_check_layering(const TextureStack *below, const TextureStack *above, SrcLoc at);
Finish *parse_finish(Parse *p, const Finish *base);
Interior *parse_interior(Parse *p, const Interior *base);
/* media (parse_media.c), after its keyword; and adding one to the
 * atmosphere or to an interior of the parse's own. */
const Media *parse_media(Parse *p);
void parse_add_media(Parse *p, const Media *m);
void parse_interior_add_media(Parse *p, Interior *in, const Media *m);
Texture *parse_texture(Parse *p, const Texture *base, TextureStack *layered);
void parse_material(Parse *p, Material *m);
ColourMap *parse_colour_map(Parse *p);
/* Shared with patterned textures (parse_pattern.c): a pattern keyword and
 * a pattern modifier (true if k was one, its arguments read into pg), and
 * the change of a pattern's kind (a list pattern's entries dropped). */
bool parse_pattern_keyword(Parse *p, Pigment *pg, const PTok *k);
/* The entries of a texture_map, normal_map or slope_map block (after its
 * keyword), or those of the declared map it names. */
MapList *parse_texture_map_list(Parse *p, bool average);
MapList *parse_normal_map_list(Parse *p, bool average);
MapList *parse_slope_map_list(Parse *p);
/* After `object` of an object pattern: opens its block and reads the
 * object; the caller reads its list and closes the block returned. */
PTok parse_object_pattern(Parse *p, Pigment *pg, const PTok *k);
bool parse_pattern_modifier(Parse *p, Pigment *pg, const PTok *k);
/* The checks made once a pattern's items are all read (a pavement's
 * parameters), at the token after them. */
void parse_pattern_end(Parse *p, const Pigment *pg);
void parse_set_pattern_kind(Pigment *pg, PatternKind k);
/* After `pigment_map`: its entries (average: the values may be left out). */
ColourMap *parse_pigment_map(Parse *p, bool average);
/* After `image_map`: the block, making pg an image map (parse_image.c). */
void parse_image_map(Parse *p, Pigment *pg);
/* A material_map's image and its modifiers (parse_image.c), after the
 * block's "{" (kw), into pg->image (nmats left for the caller). */
void parse_material_image(Parse *p, Pigment *pg, const PTok *kw);
/* bump_map (parse_image.c), after the keyword, into normal n. */
void parse_bump_map(Parse *p, Normal *n);
/* image_pattern (parse_image.c), after the keyword, into pg->image. */
void parse_image_pattern(Parse *p, Pigment *pg);
Pigment *parse_pigment_copy(Parse *p, const Pigment *src);
Normal *parse_normal_copy(Parse *p, const Normal *src);
Texture *parse_texture_copy(Parse *p, const Texture *src);
/* POV-Ray 1's texture (below #version 3.0) may hold pigment and normal
 * items outside their blocks (parse_pattern.c): one such item (k just
 * read) into the caller's own pg or n; false if k is none. A new normal
 * has POV-Ray's defaults and no pattern. */
bool parse_old_pigment_item(Parse *p, Pigment *pg, const PTok *k);
bool parse_old_normal_item(Parse *p, Normal *n, const PTok *k);
Normal *parse_new_normal(Parse *p);

/* Object modifiers common to all shapes; true if the token was one. */
bool parse_object_modifier(Parse *p, Object *o);

/* A shape statement: after `kw {` the shape's own arguments; modifiers and
 * the closing '}' are handled by the caller. `modifier` (may be NULL)
 * takes shape-specific keywords such as `open` or `sturm`. */
typedef struct {
	int kw;
	Object *(*parse)(Parse *p, const PTok *kw);
	bool (*modifier)(Parse *p, Object *o, const PTok *t);
} ShapeParser;

const ShapeParser *parse_find_shape(int kw);
/* isosurface (parse_iso.c), after `isosurface {`. */
Object *parse_isosurface(Parse *p, const PTok *kw);
Object *parse_parametric(Parse *p, const PTok *kw);
/* height_field (parse_image.c), after `height_field {`. */
Object *parse_height_field(Parse *p, const PTok *kw);
/* text (parse_text.c), after `text {`. */
Object *parse_text(Parse *p, const PTok *kw);

/* object_item (parse_shapes.c): a shape, CSG, `object { }` or a light
 * source after its keyword `kw`; a light is added to the scene and NULL
 * returned. */
Object *parse_object_item(Parse *p, const PTok *kw);
/* Append o to a growing list of objects (*n of *cap used), in the parse arena. */
void parse_push_object(Parse *p, Object ***list, int *n, int *cap, Object *o);
/* Does this token begin an object item: an object keyword, or the
 * identifier of a declared object or light (which POV-Ray places when it
 * is written alone)? An unsupported keyword counts, to be named. */
bool parse_starts_object(const PTok *t);
/* bound_clip (parse_shapes.c): objects, then transforms applied to all of
 * them, into *out; their count. notexture: a textured one is an error. */
int parse_bound_clip(Parse *p, Object ***out, bool notexture);
/* object_modifiers up to and with the '}' of the block `kw` opened. */
void parse_object_modifiers(Parse *p, Object *o, const PTok *kw);
/* camera (parse_camera.c), after its keyword: the spec goes to p->camera;
 * parse_camera_finish applies POV-Ray's fixed order to the last one. */
void parse_camera(Parse *p, const PTok *kw);
void parse_camera_finish(const CameraSpec *cs, Camera *out, SrcLoc at);
/* fog and sky_sphere (parse_atmosphere.c), after their keyword. */
Fog *parse_fog(Parse *p, const PTok *kw);
SkySphere *parse_sky_sphere(Parse *p, const PTok *kw);
void parse_add_fog(Parse *p, Fog *f);
void parse_rainbow(Parse *p, const PTok *kw);   /* adds it to the scene */
Rainbow *parse_rainbow_value(Parse *p, const PTok *kw);   /* for #declare */
void parse_set_sky_sphere(Parse *p, const SkySphere *s, SrcLoc at);
/* radiosity (parse_radiosity.c): the global_settings block, the object
 * block, and POV-Ray's end-of-scene checks. */
void parse_radiosity(Parse *p, const PTok *kw);
void parse_object_radiosity(Parse *p, Object *o, const PTok *kw);
void parse_radiosity_finish(Parse *p, SrcLoc at);
/* photons (parse_photons.c): the global_settings block, an object's and a
 * light's, each after its keyword. */
void parse_photons(Parse *p, const PTok *kw);
void parse_object_photons(Parse *p, Object *o, const PTok *kw);
void parse_light_photons(Parse *p, Light *l, const PTok *kw);
/* light_source (parser.c), after its keyword; the caller adds it. */
Light *parse_light_source(Parse *p, const PTok *kw);

#endif
