/* frontcheck: the front end on its own, for the data-file tests.
 *
 *   frontcheck tokens FILE   one line per token: line:col kind text
 *   frontcheck parse FILE    parse the scene and print a summary of it
 *
 * Diagnostics go to stderr as snell prints them; the exit status is 1 when
 * the file did not lex or parse. tests/front-driver.sh compares both
 * streams with the expectation written in each case file.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/diag.h"
#include "lang/lexer.h"
#include "io/options.h"
#include "lang/parser.h"

static const char *kind_name(TokKind k)
{
	switch (k) {
	case TK_EOF: return "eof";
	case TK_NUMBER: return "number";
	case TK_STRING: return "string";
	case TK_IDENT: return "ident";
	case TK_KEYWORD: return "keyword";
	case TK_DIRECTIVE: return "directive";
	case TK_PUNCT: return "punct";
	}
	return "?";
}

static int tokens(const char *path)
{
	FILE *f = fopen(path, "rb");
	if (!f) {
		fprintf(stderr, "frontcheck: cannot open %s\n", path);
		return 2;
	}
	static char text[1 << 20];
	size_t n = fread(text, 1, sizeof text - 1, f);
	fclose(f);
	jmp_buf jb;
	static TokArray a;
	if (setjmp(jb)) {
		lex_free(&a);
		return 1;
	}
	diag_recovery = &jb;
	const char *name = diag_register_source(path, text, n);
	lex_file(name, text, n, &a);
	for (int i = 0; i < a.n; i++) {
		const Token *t = &a.tok[i];
		printf("%d:%d %s", t->loc.line, t->loc.col, kind_name(t->kind));
		if (t->kind == TK_NUMBER)
			printf(" %.*s = %.17g", t->len, t->text, t->num);
		else if (t->kind != TK_EOF)
			printf(" %.*s", t->len, t->text);
		putchar('\n');
	}
	lex_free(&a);
	return 0;
}

static void vec(const char *name, Vec3 v)
{
	/* + 0.0 prints -0 as 0 */
	printf(" %s <%.6g,%.6g,%.6g>", name, v.x + 0.0, v.y + 0.0, v.z + 0.0);
}

static int parse(const char *path)
{
	Options o;
	opt_init(&o);
	o.input = strdup(path);
	Scene *s = parse_scene(&o);
	if (!s) {
		opt_free(&o);
		return 1;
	}
	const Camera *c = &s->camera;
	static const char *const cam_types[] = {"perspective", "orthographic", "fisheye",
		"ultra_wide_angle", "omnimax", "panoramic", "cylinder 1", "cylinder 2", "cylinder 3",
		"cylinder 4", "spherical"};
	printf("camera %s", cam_types[c->type]);
	vec("location", c->location);
	vec("direction", c->direction);
	vec("up", c->up);
	vec("right", c->right);
	if (c->type == CAM_SPHERICAL)
		printf(" angle %g,%g", c->h_angle, c->v_angle);
	else if (c->type != CAM_PERSPECTIVE && c->type != CAM_ORTHOGRAPHIC)
		printf(" angle %g", c->angle);
	putchar('\n');
	for (int i = 0; i < s->nlights; i++) {
		const Light *l = &s->lights[i];
		printf("light");
		vec("at", l->location);
		printf(" rgb <%.6g,%.6g,%.6g>%s%s%s", l->colour.r, l->colour.g, l->colour.b,
		       l->shadowless ? " shadowless" : "", l->parallel ? " parallel" : "",
		       l->spotlight ? " spotlight" : "");
		if (l->spotlight || l->parallel)
			vec("point_at", l->point_at);
		if (l->spotlight)
			printf(" radius_cos %.6g falloff_cos %.6g tightness %.6g", l->radius_cos, l->falloff_cos,
			       l->tightness);
		if (l->cylinder)
			printf(" cylinder radius %.6g falloff %.6g tightness %.6g", l->cyl_radius, l->cyl_falloff,
			       l->tightness);
		if (l->n1)
			printf(" area %dx%d adaptive %d%s", l->n1, l->n2, l->adaptive,
			       l->area_illumination ? " area_illumination" : "");
		if (l->projected_through)
			printf(" projected_through");
		if (l->group)
			printf(" group %d", l->group);
		putchar('\n');
	}
	for (int i = 0; i < s->nfogs; i++) {
		const Fog *f = &s->fogs[i];
		printf("fog type %d distance %.6g rgbft <%.6g,%.6g,%.6g,%.6g,%.6g> offset %.6g alt %.6g",
		       (int)f->type, f->distance, f->colour.r, f->colour.g, f->colour.b, f->colour.f,
		       f->colour.t, f->offset, f->alt);
		vec("up", f->up);
		putchar('\n');
	}
	if (s->sky_sphere)
		printf("sky_sphere pigments %d emission <%.6g,%.6g,%.6g>%s\n", s->sky_sphere->npigments,
		       s->sky_sphere->emission.r, s->sky_sphere->emission.g, s->sky_sphere->emission.b,
		       s->sky_sphere->have_xf ? " transformed" : "");
	for (int i = 0; i < s->nrainbows; i++) {
		const Rainbow *r = &s->rainbows[i];
		printf("rainbow angle %.6g width %.6g distance %.6g direction <%.6g,%.6g,%.6g> arc %.6g falloff %.6g\n",
		       r->angle, r->width, r->distance, r->antisolar.x, r->antisolar.y, r->antisolar.z,
		       r->arc_angle, r->falloff_angle);
	}
	printf("objects %d\n", s->nobjects);
	const Settings *g = &s->settings;
	printf("settings version %.2f%s max_trace_level %d adc_bailout %.6g", g->version,
	       g->version_seen ? " (seen)" : "", g->max_trace_level, g->adc_bailout);
	if (g->assumed_gamma_set)
		printf(" assumed_gamma %s", g->assumed_gamma_srgb ? "srgb" : "");
	if (g->assumed_gamma_set && !g->assumed_gamma_srgb)
		printf("%.6g", g->assumed_gamma);
	putchar('\n');
	scene_free(s);
	opt_free(&o);
	return 0;
}

int main(int argc, char **argv)
{
	/* unbuffered, so that stdout and stderr interleave in program order */
	setvbuf(stdout, NULL, _IONBF, 0);
	if (argc != 3) {
		fprintf(stderr, "usage: frontcheck tokens|parse FILE\n");
		return 2;
	}
	if (strcmp(argv[1], "tokens") == 0)
		return tokens(argv[2]);
	if (strcmp(argv[1], "parse") == 0)
		return parse(argv[2]);
	fprintf(stderr, "frontcheck: unknown mode %s\n", argv[1]);
	return 2;
}
