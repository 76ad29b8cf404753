/* parse_text.c: the text statement, and where its font file is.
 *
 * POV-Ray looks for a font as for any file: as named, then in each
 * library path (its system povray.ini puts the include folder, where the
 * four fonts it ships live, on that path), trying the name with ".ttf"
 * appended when it has no such ending. `internal N` names the fonts
 * POV-Ray 3.7 carries compiled in, which are those same four files:
 * 1 timrom, 2 cyrvetic, 3 crystal, anything else povlogo.
 *
 * A string is turned into code points as POV-Ray turns it: without
 * `charset utf8` (or a byte order mark opening the scene file) every byte
 * above 127 becomes a space (with POV-Ray's warning); with it the bytes
 * are decoded as UTF-8.
 */
#include "lang/parse_api.h"
#include "geometry/shapes.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

static bool exists(const char *path)
{
	return access(path, R_OK) == 0;
}

static char *find_in_paths(Parse *p, const char *name)
{
	if (exists(name))
		return arena_strdup(&p->arena, name);
	if (name[0] == '/')
		return NULL;
	char path[4096];
	for (int i = 0; i < p->opt->nlib; i++) {
		const char *lp = p->opt->lib_paths[i];
		size_t l = strlen(lp);
		snprintf(path, sizeof path, "%.2000s%s%.2000s", lp, l && lp[l - 1] == '/' ? "" : "/", name);
		if (exists(path))
			return arena_strdup(&p->arena, path);
	}
	snprintf(path, sizeof path, "%s/%.2000s", dir_pov_include_dir(), name);
	if (exists(path))
		return arena_strdup(&p->arena, path);
	const char *main_path = p->files[0]->path;
	const char *slash = strrchr(main_path, '/');
	if (slash) {
		int dl = (int)(slash - main_path) > 2000 ? 2000 : (int)(slash - main_path);
		snprintf(path, sizeof path, "%.*s/%.2000s", dl, main_path, name);
		if (exists(path))
			return arena_strdup(&p->arena, path);
	}
	return NULL;
}

static char *find_font(Parse *p, const char *name)
{
	size_t n = strlen(name);
	if (n > 2000)
		return NULL;
	if (!(n > 4 && strcasecmp(name + n - 4, ".ttf") == 0)) {
		char with[2100];
		snprintf(with, sizeof with, "%s.ttf", name);
		char *f = find_in_paths(p, with);
		if (f)
			return f;
	}
	return find_in_paths(p, name);
}

/* The string's characters as code points (parse arena). */
static uint32_t *code_points(Parse *p, SrcLoc at, const char *s, int *n)
{
	size_t len = strlen(s);
	uint32_t *cp = arena_alloc(&p->arena, (len + 1) * sizeof *cp);
	int k = 0;
	for (size_t i = 0; i < len;) {
		unsigned char c = (unsigned char)s[i];
		if (!p->charset_utf8) {
			if (c > 127 && p->lang_version >= 3.5 - 1e-9) {
				/* once per byte, as POV-Ray */
				diag_warning(at, "non-ASCII character has been replaced by space character");
				c = ' ';
			}
			cp[k++] = c;
			i++;
			continue;
		}
		/* UTF-8; a malformed byte stands for itself */
		int extra = c >= 0xF0 && c < 0xF8 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
		if (c >= 0xF8)
			extra = 0;
		uint32_t v = extra == 3 ? c & 7u : extra == 2 ? c & 15u : extra == 1 ? c & 31u : c;
		size_t j = 1;
		for (; j <= (size_t)extra && i + j < len && ((unsigned char)s[i + j] & 0xC0) == 0x80; j++)
			v = v << 6 | ((unsigned char)s[i + j] & 0x3Fu);
		if (j != (size_t)extra + 1) {
			v = c;
			j = 1;
		}
		cp[k++] = v;
		i += j;
	}
	*n = k;
	return cp;
}

/* text = "text" "{" ( "ttf" string | "internal" float ) [","] string [","]
 *        float [","] vector object_modifiers "}" ; */
Object *parse_text(Parse *p, const PTok *kw)
{
	(void)kw;
	const PTok *t = tok_peek(p);
	SrcLoc font_at = t->t.loc;
	char *path = NULL;
	if (parse_take_kw(p, KW_TTF)) {
		font_at = tok_peek(p)->t.loc;
		char *name = expr_string(p);
		path = find_font(p, name);
		if (!path)
			diag_error(font_at, "cannot find font file '%s' (searched the working directory, the "
			           "library paths, %s and the scene's folder, also with .ttf appended)",
			           name, dir_pov_include_dir());
	} else if (parse_take_kw(p, KW_INTERNAL)) {
		font_at = tok_peek(p)->t.loc;
		int id = expr_to_int(expr_float(p));
		static const char *const builtin[] = {"povlogo.ttf", "timrom.ttf", "cyrvetic.ttf", "crystal.ttf"};
		const char *name = builtin[id >= 1 && id <= 3 ? id : 0];
		char full[4096];
		snprintf(full, sizeof full, "%s/%s", dir_pov_include_dir(), name);
		if (!exists(full))
			diag_error(font_at, "internal font %d needs %s, which is not in %s", id, name,
			           dir_pov_include_dir());
		path = arena_strdup(&p->arena, full);
	} else {
		PTok bad = tok_next(p);
		parse_expected(p, &bad, "'ttf' or 'internal'");
	}
	parse_optional_comma(p);
	SrcLoc str_at = tok_peek(p)->t.loc;
	char *str = expr_string(p);
	int n = 0;
	uint32_t *chars = code_points(p, str_at, str, &n);
	double depth = parse_comma_float(p);
	parse_optional_comma(p);
	Vec3 offset = expr_vector(p);
	char err[512];
	Object *o = text_new(p->scene, path, chars, n, depth, offset,
	                     p->charset_utf8, err, sizeof err);
	if (!o)
		diag_error(font_at, "%s", err);
	/* POV-Ray turns every text a thousandth of a degree about each axis,
	 * against cracks along the axes */
	Transform xf;
	xf_rotate(&xf, v3(0.001, 0.001, 0.001));
	object_transform(p->scene, o, &xf);
	return o;
}
