/* test_tracer.c: the tracer against closed-form answers and against the
 * values POV-Ray 3.7 was measured to produce (pov-semantics.md, "verified"
 * items). Scenes are built in C and traced one ray at a time; every
 * expected value is computed by hand from POV-Ray's formulas, and the ray
 * counters are checked where POV-Ray's own statistics were recorded.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>
#include "geometry/scene.h"
#include "trace/trace.h"
#include "trace/camera.h"
#include "base/stats.h"

static Colour col(double r, double g, double b, double f, double t)
{
	Colour c = {r, g, b, f, t};
	return c;
}

static Scene *new_scene(void)
{
	Scene *s = scene_new();
	s->settings.version = 3.7;
	s->settings.version_seen = true;
	return s;
}

static Texture *texture(Scene *s, Object *o, Colour c)
{
	Texture *t = scene_new_texture(s);
	t->pigment->colour = c;
	o->tex.layers = arena_alloc(&s->arena, sizeof(Texture *));
	o->tex.layers[0] = t;
	o->tex.nlayers = 1;
	return t;
}

static Light *add_light(Scene *s, Vec3 at, RGB c)
{
	Light l;
	scene_default_light(&l);
	l.location = at;
	l.colour = c;
	scene_add_light(s, &l);
	return &s->lights[s->nlights - 1];
}

/* A white floor y = 0 that shows exactly diffuse * cos * light. */
static Object *floor_plane(Scene *s)
{
	Object *p = plane_new(s, v3(0, 1, 0), 0);
	Texture *t = texture(s, p, col(1, 1, 1, 0, 0));
	t->finish->ambient = rgb(0, 0, 0);
	t->finish->diffuse = 1;
	scene_add_object(s, p);
	return p;
}

static Colour trace1(Scene *s, Ray r, Stats *st)
{
	TraceOptions opt = {9, false, false, 0};
	Tracer *t = tracer_new(s, &opt);
	memset(st, 0, sizeof *st);
	Colour c = trace_camera_ray(t, r, st, NULL);
	tracer_free(t);
	return c;
}

static Ray down(double x, double z)
{
	Ray r = {v3(x, 1, z), v3(0, -1, 0)};
	return r;
}

#define PI 3.14159265358979323846
#define assert_close(a, b) assert_true(fabs((a) - (b)) < 1e-6)

/* §3.1: 0.5 * 0.1 + 0.5 * 0.6 */
static void test_lit_plane(void **state)
{
	(void)state;
	Scene *s = new_scene();
	Object *p = plane_new(s, v3(0, 1, 0), 0);
	texture(s, p, col(0.5, 0.5, 0.5, 0, 0));
	scene_add_object(s, p);
	add_light(s, v3(0, 100, 0), rgb(1, 1, 1));
	Stats st;
	Colour c = trace1(s, down(0, 0), &st);
	assert_close(c.r, 0.35);
	assert_close(c.g, 0.35);
	assert_int_equal(st.shadow_rays, 1);
	assert_int_equal(st.shadow_hits, 0);
	scene_free(s);
}

static Scene *mirror_sphere(int mtl)
{
	Scene *s = new_scene();
	Object *o = sphere_new(s, v3(0, 0, 0), 10);
	Texture *t = texture(s, o, col(1, 1, 1, 0, 0));
	t->finish->refl_min = t->finish->refl_max = rgb(0.5, 0.5, 0.5);
	scene_add_object(s, o);
	s->settings.max_trace_level = mtl;
	return s;
}

/* §5.1 and §5.2: camera inside a mirror sphere, no lights. */
static void test_trace_levels(void **state)
{
	(void)state;
	Ray r = {v3(0, 0, 0), v3(0, 0, 1)};
	const double expect[] = {0, 0.1, 0.15, 0.175, 0.1875, 0.19375};
	for (int mtl = 1; mtl <= 5; mtl++) {
		Scene *s = mirror_sphere(mtl);
		Stats st;
		Colour c = trace1(s, r, &st);
		assert_close(c.r, expect[mtl]);
		assert_int_equal(st.rays, mtl + 1);
		assert_int_equal(st.max_level, mtl);
		assert_int_equal(st.reflected_rays, mtl);
		assert_int_equal(st.saved, 0);
		scene_free(s);
	}
	/* 0.5^8 < 1/255: the ninth ray is saved by adc_bailout */
	Scene *s = mirror_sphere(10);
	Stats st;
	Colour c = trace1(s, r, &st);
	assert_close(c.r, 0.1 * (1 - pow(0.5, 8)) / 0.5);
	assert_int_equal(st.saved, 1);
	assert_int_equal(st.max_level, 8);
	scene_free(s);
}

/* §2.6: a 3x3 area light is weighted 1/16, 2/16, 4/16 by corner, edge
 * and centre, because of the corner subdivision. */
static double area_case(int bu, int bv, int adaptive)
{
	Scene *s = new_scene();
	floor_plane(s);
	Light *l = add_light(s, v3(0, 10, 0), rgb(1, 1, 1));
	l->axis1 = v3(4, 0, 0);
	l->axis2 = v3(0, 0, 4);
	l->n1 = l->n2 = 3;
	l->adaptive = adaptive;
	if (bu >= 0) {
		Vec3 sample = v3(-2 + 2 * bu, 10, -2 + 2 * bv);
		Object *b = sphere_new(s, v3scale(sample, 0.5), 0.05);
		b->no_image = true;
		texture(s, b, col(0, 0, 0, 0, 0));
		scene_add_object(s, b);
	}
	Stats st;
	Colour c = trace1(s, down(0, 0), &st);
	scene_free(s);
	return c.r;
}

static void test_area_light_weights(void **state)
{
	(void)state;
	double open = area_case(-1, 0, 100);
	assert_close(open, 1.0);
	assert_close(area_case(2, 2, 100), 15.0 / 16);
	assert_close(area_case(1, 0, 100), 14.0 / 16);
	assert_close(area_case(1, 1, 100), 12.0 / 16);
	/* adaptive 0: the four corners agree, the blocked centre is missed */
	assert_close(area_case(1, 1, 0), 1.0);
}

/* Full subdivision shares corners between regions, and each sample is
 * traced once (without a cache, about five times). Lights of more cells
 * than the cache holds lose a few. */
static void test_area_light_samples_once(void **state)
{
	(void)state;
	const int n[] = {17, 33, 65};
	const double most[] = {1.0, 1.01, 1.1};
	for (int i = 0; i < 3; i++) {
		Scene *s = new_scene();
		floor_plane(s);
		Light *l = add_light(s, v3(0, 10, 0), rgb(1, 1, 1));
		l->axis1 = v3(4, 0, 0);
		l->axis2 = v3(0, 0, 4);
		l->n1 = l->n2 = n[i];
		l->adaptive = 100;
		Stats st;
		Colour c = trace1(s, down(0, 0), &st);
		assert_close(c.r, 1.0);
		assert_true(st.shadow_rays >= (uint64_t)(n[i] * n[i]));
		assert_true(st.shadow_rays <= (uint64_t)(most[i] * n[i] * n[i]));
		scene_free(s);
	}
}

/* §2.7: light through an rgbf slab is filtered once per surface. */
static void test_filtered_shadow(void **state)
{
	(void)state;
	Scene *s = new_scene();
	floor_plane(s);
	add_light(s, v3(0, 10, 0), rgb(1, 1, 1));
	Object *ch[2] = {plane_new(s, v3(0, 1, 0), 3), plane_new(s, v3(0, -1, 0), -2)};
	Object *slab = csg_new(s, CSG_INTERSECTION, ch, 2);
	texture(s, slab, col(1, 0.5, 0.2, 0.7, 0));
	scene_add_object(s, slab);
	Stats st;
	Colour c = trace1(s, down(0, 0), &st);
	assert_close(c.r, 0.7 * 0.7);
	assert_close(c.g, 0.35 * 0.35);
	assert_close(c.b, 0.14 * 0.14);
	assert_int_equal(st.shadow_rays, 3);   /* two blockers, then the free stretch */
	assert_int_equal(st.shadow_hits, 2);
	scene_free(s);
}

/* §3.3: layer opacity for #version 3.7 and for legacy scenes. */
static void test_opacity_versions(void **state)
{
	(void)state;
	for (int legacy = 0; legacy < 2; legacy++) {
		Scene *s = new_scene();
		if (legacy)
			s->settings.version = 3.62;
		s->settings.background = col(0.2, 0.4, 0.6, 0, 0);
		Object *p = plane_new(s, v3(0, 0, -1), -1);
		Texture *t = texture(s, p, col(0.5, 0.5, 0.25, 0.6, 0));
		t->finish->ambient = rgb(0.3, 0.3, 0.3);
		scene_add_object(s, p);
		Ray r = {v3(0, 0, 0), v3(0, 0, 1)};
		Stats st;
		Colour c = trace1(s, r, &st);
		if (!legacy) {
			assert_close(c.r, 0.12);
			assert_close(c.g, 0.18);
			assert_close(c.b, 0.12);
		} else {
			assert_close(c.r, 0.165);
			assert_close(c.g, 0.225);
			assert_close(c.b, 0.1425);
		}
		assert_int_equal(st.transmitted_rays, 1);
		scene_free(s);
	}
}

/* §2.3: fade_distance 5, fade_power 2 at distance 10 -> 2/5. */
static void test_light_fade(void **state)
{
	(void)state;
	Scene *s = new_scene();
	floor_plane(s);
	Light *l = add_light(s, v3(0, 10, 0), rgb(1, 1, 1));
	l->fade_distance = 5;
	l->fade_power = 2;
	Stats st;
	Colour c = trace1(s, down(0, 0), &st);
	assert_close(c.r, 0.4);
	scene_free(s);
}

/* §4.2: eight stacked see-through planes at ior 1 never raise the level. */
static void test_transmit_stack(void **state)
{
	(void)state;
	Scene *s = new_scene();
	s->settings.background = col(1, 1, 1, 0, 0);
	for (int k = 1; k <= 8; k++) {
		Object *p = plane_new(s, v3(0, 0, -1), -k);
		texture(s, p, col(0, 0, 0, 0, 0.9));
		scene_add_object(s, p);
	}
	Ray r = {v3(0, 0, 0), v3(0, 0, 1)};
	Stats st;
	Colour c = trace1(s, r, &st);
	assert_close(c.r, pow(0.9, 8));
	assert_int_equal(st.max_level, 1);
	assert_int_equal(st.transmitted_rays, 8);
	assert_int_equal(st.refracted_rays, 0);
	scene_free(s);
}

/* §4.3: the camera starts inside all eight planes (z < k); crossing the
 * first seven leaves an overlap (pass-through), the last one refracts. */
static void test_camera_interiors(void **state)
{
	(void)state;
	Scene *s = new_scene();
	s->settings.background = col(1, 1, 1, 0, 0);
	for (int k = 1; k <= 8; k++) {
		Object *p = plane_new(s, v3(0, 0, 1), k);
		texture(s, p, col(0, 0, 0, 0, 0.9));
		p->interior = scene_new_interior(s);
		p->interior->ior = 1.01;
		scene_add_object(s, p);
	}
	Ray r = {v3(0, 0, 0), v3(0, 0, 1)};
	Stats st;
	trace1(s, r, &st);
	assert_int_equal(st.refracted_rays, 1);
	assert_int_equal(st.transmitted_rays, 7);
	scene_free(s);
}

/* §4.4: absorption in a unit slab, fade_colour <.5,.2,0>. */
static void test_interior_fade(void **state)
{
	(void)state;
	const double fp[3] = {2, 1001, 0};
	const double expect[3][3] = {{0.12, 0.144, 0.12},
	                             {0.2 * exp(-0.5 / 0.5), 0.4 * exp(-0.8 / 0.5), 0.6 * exp(-1 / 0.5)},
	                             {0.15, 0.24, 0.30}};
	for (int i = 0; i < 3; i++) {
		Scene *s = new_scene();
		s->settings.background = col(0.2, 0.4, 0.6, 0, 0);
		Object *ch[2] = {plane_new(s, v3(0, 0, 1), 1), plane_new(s, v3(0, 0, -1), 0)};
		Object *slab = csg_new(s, CSG_INTERSECTION, ch, 2);
		texture(s, slab, col(1, 1, 1, 1, 0));
		slab->interior = scene_new_interior(s);
		slab->interior->ior = i == 1 ? 1.3 : 1;
		slab->interior->fade_distance = 0.5;
		slab->interior->fade_power = fp[i];
		slab->interior->fade_colour = rgb(0.5, 0.2, 0);
		scene_add_object(s, slab);
		Ray r = {v3(0, 0, -1), v3(0, 0, 1)};
		Stats st;
		Colour c = trace1(s, r, &st);
		assert_close(c.r, expect[i][0]);
		assert_close(c.g, expect[i][1]);
		assert_close(c.b, expect[i][2]);
		scene_free(s);
	}
}

/* §3.3: conserve_energy takes the reflected share out of the transmission. */
static void test_conserve_energy(void **state)
{
	(void)state;
	for (int ce = 0; ce < 2; ce++) {
		Scene *s = new_scene();
		s->settings.background = col(0.5, 0.5, 0.5, 0, 0);
		Object *back = plane_new(s, v3(0, 0, 1), -3);      /* behind the camera, seen in the mirror */
		Texture *bt = texture(s, back, col(1, 1, 1, 0, 0));
		bt->finish->ambient = rgb(0.8, 0.8, 0.8);
		scene_add_object(s, back);
		Object *p = plane_new(s, v3(0, 0, -1), -1);
		Texture *t = texture(s, p, col(1, 1, 1, 1, 0));
		t->finish->ambient = rgb(0, 0, 0);
		t->finish->refl_min = t->finish->refl_max = rgb(0.3, 0.3, 0.3);
		t->finish->conserve_energy = ce;
		scene_add_object(s, p);
		Ray r = {v3(0, 0, 0), v3(0, 0, 1)};
		Stats st;
		Colour c = trace1(s, r, &st);
		assert_close(c.r, (ce ? 0.7 : 1.0) * 0.5 + 0.3 * 0.8);
		scene_free(s);
	}
}

/* §2.2: a shadowless light casts no shadow ray and makes no highlight. */
static void test_shadowless(void **state)
{
	(void)state;
	Scene *s = new_scene();
	Object *p = floor_plane(s);
	p->tex.layers[0]->finish->phong = 1;
	p->tex.layers[0]->finish->specular = 1;
	Light *l = add_light(s, v3(0, 10, 0), rgb(1, 1, 1));
	l->shadowless = true;
	Object *b = sphere_new(s, v3(0, 5, 0), 1);      /* would block */
	b->no_image = true;
	scene_add_object(s, b);
	Stats st;
	Colour c = trace1(s, down(0, 0), &st);
	assert_close(c.r, 1.0);
	assert_int_equal(st.shadow_rays, 0);
	scene_free(s);
}

/* §2.5: a parallel light shines along point_at - location everywhere and
 * nothing beyond its plane shadows. */
static void test_parallel(void **state)
{
	(void)state;
	Scene *s = new_scene();
	floor_plane(s);
	Light *l = add_light(s, v3(1, 1, 0), rgb(1, 1, 1));
	l->parallel = true;
	l->point_at = v3(0, 0, 0);
	Object *b = sphere_new(s, v3(5, 5, 0), 1);
	b->no_image = true;
	scene_add_object(s, b);
	Stats st;
	Colour c = trace1(s, down(0, 0), &st);
	assert_close(c.r, sqrt(0.5));
	c = trace1(s, down(-3, 2), &st);
	assert_close(c.r, sqrt(0.5));
	scene_free(s);
}

/* §2.4: spotlight interpolation in cosine space. */
static void test_spotlight(void **state)
{
	(void)state;
	Scene *s = new_scene();
	floor_plane(s);
	Light *l = add_light(s, v3(0, 10, 0), rgb(1, 1, 1));
	l->spotlight = true;
	l->point_at = v3(0, 0, 0);
	l->radius_cos = cos(10 * PI / 180);
	l->falloff_cos = cos(20 * PI / 180);
	l->tightness = 3;
	Stats st;
	for (double x = 0; x < 6; x += 0.7) {
		Colour c = trace1(s, down(x, 0), &st);
		double d = sqrt(x * x + 100), ct = 10 / d;
		double att = pow(ct, 3);
		if (ct < l->radius_cos) {
			double q = (ct - l->falloff_cos) / (l->radius_cos - l->falloff_cos);
			att *= ct < l->falloff_cos ? 0 : (3 - 2 * q) * q * q;
		}
		assert_close(c.r, att * ct);
	}
	scene_free(s);
}

/* POV-Ray's ray flags: no_image hides an object from camera rays and from
 * rays only refracted since the camera; no_reflection hides it from every
 * ray with a reflection in its ancestry. */
static void test_ray_flags(void **state)
{
	(void)state;
	for (int glass = 0; glass < 2; glass++) {
		Scene *s = new_scene();
		s->settings.background = col(0, 0, 1, 0, 0);
		Object *hidden = sphere_new(s, v3(0, 0, 5), 1);
		Texture *t = texture(s, hidden, col(1, 0, 0, 0, 0));
		t->finish->ambient = rgb(1, 1, 1);
		hidden->no_image = true;
		scene_add_object(s, hidden);
		if (glass) {
			Object *p = plane_new(s, v3(0, 0, -1), -1);      /* z = 1, see-through */
			Texture *pt = texture(s, p, col(1, 1, 1, 0, 1));
			pt->finish->ambient = rgb(0, 0, 0);
			scene_add_object(s, p);
		}
		/* a mirror below, seen looking down, reflects toward the sphere */
		Object *m = plane_new(s, v3(0, 1, 0), -1);
		Texture *mt = texture(s, m, col(0, 0, 0, 0, 0));
		mt->finish->ambient = rgb(0, 0, 0);
		mt->finish->refl_min = mt->finish->refl_max = rgb(1, 1, 1);
		scene_add_object(s, m);
		Stats st;
		Ray straight = {v3(0, 0, 0), v3(0, 0, 1)};
		Colour c = trace1(s, straight, &st);
		assert_close(c.r, 0);
		assert_close(c.b, 1);
		/* down to the mirror y = -1 at z = 3.25, then up into the sphere */
		Ray bounce = {v3(0, 0, 1.5), v3norm(v3(0, -1, 1.75))};
		c = trace1(s, bounce, &st);
		assert_true(c.r > 0.5);
		scene_free(s);
	}
	/* no_reflection: seen straight on, gone in the mirror */
	Scene *s = new_scene();
	s->settings.background = col(0, 0, 1, 0, 0);
	Object *o = sphere_new(s, v3(0, 0, 5), 1);
	Texture *t = texture(s, o, col(1, 0, 0, 0, 0));
	t->finish->ambient = rgb(1, 1, 1);
	o->no_reflection = true;
	scene_add_object(s, o);
	Object *m = plane_new(s, v3(0, 1, 0), -1);
	Texture *mt = texture(s, m, col(0, 0, 0, 0, 0));
	mt->finish->ambient = rgb(0, 0, 0);
	mt->finish->refl_min = mt->finish->refl_max = rgb(1, 1, 1);
	scene_add_object(s, m);
	Stats st;
	Ray straight = {v3(0, 0, 0), v3(0, 0, 1)};
	assert_close(trace1(s, straight, &st).r, 1);
	Ray bounce = {v3(0, 0, 1.5), v3norm(v3(0, -1, 1.75))};
	assert_close(trace1(s, bounce, &st).r, 0);
	scene_free(s);
}

/* A refracting sphere and TIR never produce NaN, at any scale. */
static void test_glass_finite(void **state)
{
	(void)state;
	const double scales[] = {1e-8, 1, 1e8};
	for (int k = 0; k < 3; k++) {
		double sc = scales[k];
		Scene *s = new_scene();
		s->settings.background = col(0.2, 0.3, 0.4, 0, 0);
		s->settings.max_trace_level = 20;
		/* the camera sits inside, off-centre: rays meet the surface beyond
		 * the critical angle (a ray entering a sphere never can) */
		Object *o = sphere_new(s, v3(0.8 * sc, 0, 0), sc);
		Texture *t = texture(s, o, col(1, 1, 1, 0.9, 0));
		t->finish->refl_max = rgb(1, 1, 1);
		t->finish->refl_fresnel = true;
		o->interior = scene_new_interior(s);
		o->interior->ior = 2.4;
		scene_add_object(s, o);
		add_light(s, v3(3 * sc, 3 * sc, 0), rgb(1, 1, 1));
		Camera cam;
		scene_default_camera(&cam);
		cam.location = v3(0, 0, 0);
		TraceOptions opt = {9, false, false, 0};
		Tracer *tr = tracer_new(s, &opt);
		Stats st = {0};
		for (int y = 0; y < 24; y++)
			for (int x = 0; x < 24; x++) {
				Ray r;
				camera_ray(&cam, x, y, 24, 24, &r);
				Colour c = trace_camera_ray(tr, r, &st, NULL);
				assert_true(isfinite(c.r) && isfinite(c.g) && isfinite(c.b) && isfinite(c.t));
				assert_true(c.r >= 0 && c.g >= 0 && c.b >= 0);
			}
		if (st.total_internal == 0)
			fail_msg("scale %g: no total internal reflection (%llu refracted)", sc,
			         (unsigned long long)st.refracted_rays);
		tracer_free(tr);
		scene_free(s);
	}
}

/* Scale invariance: the same lit, shadowed, reflecting and refracting scene
 * at scales 1e-6 .. 1e6 gives the same pixels (no acne, no lost objects). */
static void render_scaled(double sc, Vec3 off, float *out, int W, int H)
{
	Scene *s = new_scene();
	/* plane y = -sc through the shifted frame */
	Object *p = plane_new(s, v3(0, 1, 0), -sc + off.y);
	Texture *pt = texture(s, p, col(1, 1, 1, 0, 0));
	pt->pigment->kind = PAT_CHECKER;
	Transform tf;
	xf_scale(&tf, v3(sc, sc, sc));
	Transform tt;
	xf_translate(&tt, off);
	xf_compose(&tf, &tf, &tt);
	pigment_transform(s, pt->pigment, &tf);
	scene_add_object(s, p);
	Object *m = sphere_new(s, v3add(off, v3(-1.2 * sc, 0, 0)), sc);
	Texture *mt = texture(s, m, col(0.9, 0.5, 0.3, 0, 0));
	mt->finish->refl_min = mt->finish->refl_max = rgb(0.4, 0.4, 0.4);
	mt->finish->phong = 0.5;
	scene_add_object(s, m);
	Object *g = sphere_new(s, v3add(off, v3(1.2 * sc, 0, 0)), sc);
	texture(s, g, col(1, 1, 1, 0.8, 0.1));
	g->interior = scene_new_interior(s);
	g->interior->ior = 1.5;
	scene_add_object(s, g);
	add_light(s, v3add(off, v3(4 * sc, 6 * sc, -5 * sc)), rgb(1, 1, 1));
	s->camera.location = v3add(off, v3(0, sc, -5 * sc));
	s->camera.direction = v3(0, -0.2, 1);
	s->settings.max_trace_level = 8;
	TraceOptions opt = {9, false, false, 0};
	Tracer *tr = tracer_new(s, &opt);
	Stats st = {0};
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++) {
			Ray r;
			camera_ray(&s->camera, x, y, W, H, &r);
			Colour c = trace_camera_ray(tr, r, &st, NULL);
			out[3 * (y * W + x)] = (float)c.r;
			out[3 * (y * W + x) + 1] = (float)c.g;
			out[3 * (y * W + x) + 2] = (float)c.b;
		}
	tracer_free(tr);
	scene_free(s);
}

static void test_scale_invariance(void **state)
{
	(void)state;
	enum { W = 48, H = 36 };
	static float ref[W * H * 3], img[W * H * 3];
	render_scaled(1, v3(0, 0, 0), ref, W, H);
	const double scales[] = {1e-6, 1e-3, 1e3, 1e6};
	for (int k = 0; k < 4; k++) {
		render_scaled(scales[k], v3(0, 0, 0), img, W, H);
		int bad = 0;
		for (int i = 0; i < W * H; i++)
			for (int c = 0; c < 3; c++)
				if (fabsf(img[3 * i + c] - ref[3 * i + c]) > 0.02f) {
					bad++;
					break;
				}
		/* silhouettes and checker edges may move by rounding: allow 0.5% */
		if (bad > W * H / 200)
			fail_msg("scale %g: %d of %d pixels differ", scales[k], bad, W * H);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_lit_plane),
		cmocka_unit_test(test_trace_levels),
		cmocka_unit_test(test_area_light_weights),
		cmocka_unit_test(test_area_light_samples_once),
		cmocka_unit_test(test_filtered_shadow),
		cmocka_unit_test(test_opacity_versions),
		cmocka_unit_test(test_light_fade),
		cmocka_unit_test(test_transmit_stack),
		cmocka_unit_test(test_camera_interiors),
		cmocka_unit_test(test_interior_fade),
		cmocka_unit_test(test_conserve_energy),
		cmocka_unit_test(test_shadowless),
		cmocka_unit_test(test_parallel),
		cmocka_unit_test(test_spotlight),
		cmocka_unit_test(test_ray_flags),
		cmocka_unit_test(test_glass_finite),
		cmocka_unit_test(test_scale_invariance),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
