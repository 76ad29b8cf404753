/* symtab.c: the identifier tables.
 *
 * Scopes form a stack (global, then one per #include and macro call).
 * Lookups go from the innermost scope out. A macro parameter passed by
 * reference is a symbol whose `ref` points at the caller's symbol, so both
 * reading and assigning go straight through to the caller's variable.
 * Everything is allocated from the parse arena; a popped scope's symbols
 * are simply forgotten with it.
 */
#include "lang/symtab.h"

#include <string.h>

static unsigned hash(const char *s, int len)
{
	unsigned h = 2166136261u;
	for (int i = 0; i < len; i++)
		h = (h ^ (unsigned char)s[i]) * 16777619u;
	return h;
}

/* nbucket is a power of two, so that a bucket is the hash's low bits. */
static Scope *new_scope(SymTab *st, int nbucket)
{
	Scope *sc = arena_alloc(st->arena, sizeof *sc);
	sc->nbucket = nbucket;
	sc->bucket = arena_alloc(st->arena, (size_t)nbucket * sizeof *sc->bucket);
	return sc;
}

void sym_init(SymTab *st, Arena *a)
{
	st->arena = a;
	st->global = new_scope(st, 4096);
	st->inner = st->global;
	st->depth = 0;
	st->gen = 1;
}

void sym_push(SymTab *st)
{
	Scope *sc = new_scope(st, 64);
	sc->outer = st->inner;
	st->inner = sc;
	st->depth++;
}

void sym_pop(SymTab *st)
{
	if (st->inner != st->global) {
		st->inner = st->inner->outer;
		st->depth--;
		st->gen++;
	}
}

static Sym *find_hashed(const Scope *sc, const char *name, int len, unsigned h)
{
	for (Sym *s = sc->bucket[h & (unsigned)(sc->nbucket - 1)]; s; s = s->next)
		if (s->len == len && memcmp(s->name, name, (size_t)len) == 0)
			return s;
	return NULL;
}

Sym *sym_find_in(Scope *sc, const char *name, int len)
{
	return find_hashed(sc, name, len, hash(name, len));
}

static Sym *follow(Sym *s)
{
	while (s && s->ref)
		s = s->ref;
	return s;
}

Sym *sym_lookup(SymTab *st, const char *name, int len)
{
	unsigned h = hash(name, len);
	for (Scope *sc = st->inner; sc; sc = sc->outer) {
		Sym *s = find_hashed(sc, name, len, h);
		if (s)
			return follow(s);
	}
	return NULL;
}

Sym *sym_define(SymTab *st, Scope *sc, const char *name, int len)
{
	Sym *s = sym_find_in(sc, name, len);
	if (s)
		return follow(s);
	s = arena_alloc(st->arena, sizeof *s);
	s->name = arena_alloc(st->arena, (size_t)len + 1);
	memcpy(s->name, name, (size_t)len);
	s->len = len;
	unsigned b = hash(name, len) & (unsigned)(sc->nbucket - 1);
	s->next = sc->bucket[b];
	sc->bucket[b] = s;
	st->gen++;
	return s;
}

bool sym_undef(SymTab *st, const char *name, int len)
{
	for (Scope *sc = st->inner; sc; sc = sc->outer) {
		Sym **pp = &sc->bucket[hash(name, len) & (unsigned)(sc->nbucket - 1)];
		for (; *pp; pp = &(*pp)->next) {
			if ((*pp)->len == len && memcmp((*pp)->name, name, (size_t)len) == 0) {
				*pp = (*pp)->next;
				st->gen++;
				return true;
			}
		}
	}
	return false;
}

const char *val_kind_article(ValKind k)
{
	return strchr("aeiou", val_kind_name(k)[0]) ? "an" : "a";
}

const char *val_kind_name(ValKind k)
{
	switch (k) {
	case VAL_NONE: return "nothing";
	case VAL_FLOAT: return "float";
	case VAL_VECTOR: return "vector";
	case VAL_COLOUR: return "colour";
	case VAL_STRING: return "string";
	case VAL_OBJECT: return "object";
	case VAL_LIGHT: return "light_source";
	case VAL_CAMERA: return "camera";
	case VAL_PIGMENT: return "pigment";
	case VAL_FINISH: return "finish";
	case VAL_NORMAL: return "normal";
	case VAL_TEXTURE: return "texture";
	case VAL_INTERIOR: return "interior";
	case VAL_MATERIAL: return "material";
	case VAL_TRANSFORM: return "transform";
	case VAL_COLOUR_MAP: return "colour_map";
	case VAL_PIGMENT_MAP: return "pigment_map";
	case VAL_TEXTURE_MAP: return "texture_map";
	case VAL_NORMAL_MAP: return "normal_map";
	case VAL_SLOPE_MAP: return "slope_map";
	case VAL_ARRAY: return "array";
	case VAL_MACRO: return "macro";
	case VAL_FUNCTION: return "function";
	case VAL_SPLINE: return "spline";
	case VAL_FOG: return "fog";
	case VAL_SKY_SPHERE: return "sky_sphere";
	case VAL_RAINBOW: return "rainbow";
	case VAL_MEDIA: return "media";
	case VAL_FILE: return "file identifier";
	case VAL_LAZY: return "unsupported declaration";
	}
	return "value";
}
