/* symtab.h: values the scene language can hold, and the scopes that name
 * them (pov-semantics §12.3): one global table, one table per #include file
 * and per macro call. */
#ifndef SNELL_SYMTAB_H
#define SNELL_SYMTAB_H

#include <stdbool.h>
#include "geometry/scene.h"
#include "lang/lexer.h"
#include "base/arena.h"

typedef enum {
	VAL_NONE,
	VAL_FLOAT,        /* n = 1 */
	VAL_VECTOR,       /* n = 2..5 */
	VAL_COLOUR,       /* n = 5: r g b f t */
	VAL_STRING,
	VAL_OBJECT,
	VAL_LIGHT,
	VAL_CAMERA,
	VAL_PIGMENT,
	VAL_FINISH,
	VAL_NORMAL,
	VAL_TEXTURE,      /* a whole (possibly layered) stack */
	VAL_INTERIOR,
	VAL_MATERIAL,
	VAL_TRANSFORM,
	VAL_COLOUR_MAP,
	VAL_PIGMENT_MAP,  /* ptr: a ColourMap whose entries are pigments */
	VAL_TEXTURE_MAP,  /* ptr: a MapList of TexMapEntry */
	VAL_NORMAL_MAP,   /* ptr: a MapList of NormalEntry (normals) */
	VAL_SLOPE_MAP,    /* ptr: a MapList of NormalEntry (point, slope) */
	VAL_ARRAY,
	VAL_MACRO,
	VAL_FUNCTION,     /* ptr: a compiled FnProg (geometry/function.h) */
	VAL_SPLINE,       /* ptr: a Spline (geometry/spline.h) */
	VAL_FOG,
	VAL_SKY_SPHERE,
	VAL_RAINBOW,      /* ptr: a Rainbow, as its declaration derived it */
	VAL_MEDIA,        /* ptr: a Media */
	VAL_FILE,         /* ptr: an open UserFile (lang/fileio.c) */
	VAL_LAZY,         /* kept unevaluated: snell cannot build it yet */
} ValKind;

typedef struct Array Array;
typedef struct Macro Macro;
typedef struct TokFile TokFile;

typedef struct { MapEntry *e; int n; } ColourMap;
/* A declared texture_map, normal_map or slope_map: its entries. */
typedef struct { const void *e; int n; } MapList;
typedef struct { TextureStack tex; Interior *interior; } Material;

/* The camera as written, before POV-Ray's fixed-order rules are applied. */
typedef struct {
	Camera cam;
	Vec3 sky, look_at;
	double angle;
	bool have_up, have_right, have_angle, have_look_at, have_focal_point;
	Vec3 focal_point;
	Transform xf;
	bool have_xf;
	SrcLoc normal_at;              /* where the camera's normal was given */
} CameraSpec;

typedef struct { const TokFile *file; int start, end; int what; SrcLoc loc; } Lazy;

typedef struct Value {
	ValKind kind;
	int n;
	double v[5];
	char *str;                     /* VAL_STRING: decoded, NUL-terminated */
	void *ptr;                     /* Object, Light, CameraSpec, Pigment, Finish,
	                                  TextureStack, Interior, Material, Transform,
	                                  ColourMap, Array, Macro, Lazy */
} Value;

struct Array {
	int ndim;
	int dims[5];
	Value *elem;                   /* VAL_NONE = not initialised */
};

struct Macro {
	char *name;
	const TokFile *file;
	int body, end;                 /* token indices: [body, end) is the body, end is its #end */
	int nparams;
	char **params;
	SrcLoc loc;
};

typedef struct Sym {
	char *name;
	int len;
	Value val;
	struct Sym *ref;               /* macro parameter passed by reference */
	struct Sym *next;
} Sym;

typedef struct Scope {
	Sym **bucket;
	int nbucket;
	struct Scope *outer;
} Scope;

/* gen changes whenever a name may come to mean another symbol (a new
 * symbol, a scope left, an #undef), so that a lookup remembered with the
 * gen it was made at is still the lookup while gen is the same. */
typedef struct SymTab {
	Arena *arena;
	Scope *global, *inner;
	int depth;
	unsigned long long gen;        /* from 1 */
} SymTab;

void sym_init(SymTab *st, Arena *a);
void sym_push(SymTab *st);
void sym_pop(SymTab *st);
/* Innermost visible symbol (references followed), or NULL. */
Sym *sym_lookup(SymTab *st, const char *name, int len);
/* The symbol itself in one scope, references not followed. */
Sym *sym_find_in(Scope *sc, const char *name, int len);
/* Create or reuse the symbol in scope sc (references followed). */
Sym *sym_define(SymTab *st, Scope *sc, const char *name, int len);
/* Remove from the innermost scope that has it; false if none. */
bool sym_undef(SymTab *st, const char *name, int len);

const char *val_kind_name(ValKind k);
/* "a" or "an", to go before val_kind_name(k) in a message. */
const char *val_kind_article(ValKind k);

#endif
