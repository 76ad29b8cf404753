/* main.c: snell's pipeline, end to end.
 *
 * options -> for each frame: parse the scene -> analyse it and build the
 * tracer -> render -> write the image -> statistics. A still is one frame;
 * an animation (io/anim.h) parses the scene anew for every frame, as
 * POV-Ray does, with that frame's clock. Exit status: 0 on success, 1 when
 * the scene or the render fails, 2 for a bad command line, 128 + the
 * signal's number when SIGINT or SIGTERM stopped the render (doc/snell.1,
 * SIGNALS).
 */
#include <malloc.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "config.h"
#include "io/anim.h"
#include "io/image.h"
#include "io/options.h"
#include "io/output.h"
#include "io/tile.h"
#include "lang/parser.h"
#include "trace/render.h"
#include "base/stats.h"
#include "trace/trace.h"
#include "geometry/shapes.h"

static double now_s(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static void on_signal(int sig)
{
	render_interrupted = sig;
}

static void catch_signals(void)
{
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_signal;
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
}

/* What a shape found out while rendering (isosurface max_gradient). The
 * scene's text is gone by now, so the location is printed without the
 * quoted line diag_warning would look for. */
static bool shape_warnings_quiet;
static void shape_warning(SrcLoc at, const char *msg)
{
	if (!shape_warnings_quiet)
		fprintf(stderr, "%s:%d:%d: warning: %s\n", at.file ? at.file : "snell", at.line, at.col, msg);
}

static RenderParams render_params(const Options *o, const Settings *s)
{
	RenderParams p = {0};
	p.width = o->width;
	p.height = o->height;
	opt_window(o, &p.x0, &p.x1, &p.y0, &p.y1);
	p.antialias = o->antialias;
	p.method = o->aa_method == 2 ? 2 : 1;
	p.threshold = o->aa_threshold;
	p.depth = o->aa_depth < 1 ? 1 : o->aa_depth > 9 ? 9 : o->aa_depth;
	p.jitter = o->jitter;
	p.jitter_amount = o->jitter_amount;
	WorkingGamma g = output_working_gamma(s);
	double gw = g.legacy ? 1.0 : g.srgb ? 2.2 : g.gamma;
	p.aa_exponent = gw / (o->aa_gamma > 0 ? o->aa_gamma : 2.5);
	p.threads = o->threads > 0 ? o->threads : (int)sysconf(_SC_NPROCESSORS_ONLN);
	p.progress = isatty(STDERR_FILENO) || o->verbose;
	return p;
}

/* One parse, build and render: the frame's picture, or one subframe of
 * it under motion blur. Returns 0 with *img (NULL if interrupted or out
 * of memory), or 1 when the scene fails. */
static int render_once(Options *o, Scene **scene_out, Tracer **tr_out, RenderParams *p,
                       float **img, Stats *st, double t[3])
{
	double t0 = now_s();
	Scene *scene = parse_scene(o);
	if (!scene)
		return 1;
	double t1 = now_s();
	if (o->parse_only) {
		scene_free(scene);
		return 0;
	}
	/* OpenImageIO takes ~0.4 s to load: when the output type needs it, it
	 * loads from here beside the build and the render. Not before the
	 * parse, so that a scene with an error still fails at once (exit has
	 * to wait for a load under way). */
	if (!o->output_off && !o->trace_pixel && img_type_needs_module(output_type(o)))
		img_preload();
	*p = render_params(o, &scene->settings);
	TraceOptions topt = {.quality = o->quality, .alpha = o->alpha, .schlick = o->schlick,
	                     .threads = p->threads, .rad_file = o->rad_file,
	                     .rad_load = o->rad_from_file, .rad_save = o->rad_to_file};
	Tracer *tr = tracer_new(scene, &topt);
	double t2 = now_s();
	if (!tr) {
		fprintf(stderr, "snell: error: out of memory preparing the scene for tracing\n");
		scene_free(scene);
		return 1;
	}
	*scene_out = scene;
	*tr_out = tr;
	if (o->trace_pixel) {
		*img = NULL;
		return 0;
	}
	catch_signals();
	*img = render_image(tr, &scene->camera, p, st);
	t[0] += t1 - t0;
	t[1] += t2 - t1;
	t[2] += now_s() - t2;
	return 0;
}

/* A frame: its picture (the average of its subframes under motion blur),
 * written to o->output (as a tile with --tile), and its statistics.
 * `a` and `frame` say which frame of an animation it is (a NULL plan: a
 * still). */
static int render_frame(Options *o, const AnimPlan *a, int frame)
{
	char why[1024];
	if (!o->trace_pixel && !o->parse_only && output_preflight(o, why, sizeof why) != 0) {
		fprintf(stderr, "snell: error: %s\n", why);
		return 1;
	}
	int nsub = o->motion_blur > 1 && a && !o->trace_pixel ? o->motion_blur : 1;
	double t[3] = {0, 0, 0};
	Stats st;
	memset(&st, 0, sizeof st);
	Scene *scene = NULL;
	Tracer *tr = NULL;
	RenderParams p;
	float *img = NULL;
	double *acc = NULL;
	WorkingGamma g = {0};
	double frame_clock = o->frame.clock;
	for (int i = 0; i < nsub; i++) {
		if (tr) {
			tracer_free(tr);
			scene_free(scene);
			tr = NULL;
			scene = NULL;
		}
		if (nsub > 1)
			o->frame.clock = anim_clock_at(a, frame, o->shutter * ((i + 0.5) / nsub - 0.5));
		int rc = render_once(o, &scene, &tr, &p, &img, &st, t);
		o->frame.clock = frame_clock;
		if (rc != 0) {
			free(acc);
			return rc;
		}
		if (o->parse_only)
			return 0;
		if (o->trace_pixel) {
			render_trace_pixel(tr, &scene->camera, &p, o->trace_x, o->trace_y, stdout);
			tracer_free(tr);
			scene_free(scene);
			return 0;
		}
		if (nsub == 1 || !img)
			break;
		/* subframes are averaged in linear light, in a fixed order */
		if (i == 0) {
			g = output_working_gamma(&scene->settings);
			acc = calloc((size_t)p.width * p.height * 4, sizeof *acc);
		}
		if (!acc) {
			free(img);
			img = NULL;
			break;
		}
		anim_blur_add(acc, img, (size_t)p.width * p.height, &g);
		if (i < nsub - 1) {
			free(img);
			img = NULL;
		} else {
			anim_blur_finish(img, acc, (size_t)p.width * p.height, nsub, &g);
		}
	}
	free(acc);
	shape_warnings_quiet = o->quiet_all;
	if (img && !render_interrupted)
		isosurface_report(scene, shape_warning);
	int rc = 0;
	char err[512];
	/* A signal stops the render and its picture is thrown away; one that
	 * comes while the file is written lets the (atomic) write finish. */
	bool written = false;
	if (render_interrupted) {
		rc = 128 + render_interrupted;
	} else if (!img) {
		fprintf(stderr, "snell: error: out of memory for the %dx%d image\n", p.width, p.height);
		rc = 1;
	} else if (!o->output_off &&
	           (o->tile ? tile_write(o, &scene->settings, img, p.width, p.height, p.x0, p.x1,
	                                 p.y0, p.y1, err, sizeof err)
	                    : output_write(o, &scene->settings, img, p.width, p.height, err,
	                                   sizeof err)) != 0) {
		fprintf(stderr, "snell: error: %s\n", err);
		rc = 1;
	} else {
		written = !o->output_off;
	}
	int sig = render_interrupted;
	if (sig) {
		if (p.progress)
			fputc('\n', stderr);
		fprintf(stderr, "snell: stopped by %s; %s\n", sig == SIGINT ? "SIGINT" : "SIGTERM",
		        written ? "the image had already been written" : "no image written");
		rc = 128 + sig;
	}
	/* antialiasing is the sampler's effect, not the tracer's */
	unsigned effects = tracer_effects(tr) | (p.antialias ? FX_ANTIALIASING : 0) |
	                   (nsub > 1 ? FX_MOTION_BLUR : 0);
	if (nsub > 1)
		st.subframes = (uint64_t)nsub;
	StatsReport rep = {p.width, p.height, scene->settings.max_trace_level, effects,
	                   t[0], t[1], t[2], img_load_cpu_s(),
	                   p.x0 != 0 || p.y0 != 0 || p.x1 != p.width - 1 || p.y1 != p.height - 1};
	if (rc == 0 && (o->verbose || isatty(STDERR_FILENO)))
		stats_print(stderr, &st, &rep);
	if (rc == 0 && o->stats_file && stats_write_json(o->stats_file, &st, &rep) != 0) {
		fprintf(stderr, "snell: error: cannot write statistics to '%s'\n", o->stats_file);
		rc = 1;
	}
	free(img);
	tracer_free(tr);
	scene_free(scene);
	/* the frame's texts were kept for the tracer's warnings */
	diag_release_texts();
	return rc;
}

/* One line per frame on stderr, when progress is shown. */
static void frame_line(const Options *o, const AnimPlan *a, int i, int frame)
{
	if (!(isatty(STDERR_FILENO) || o->verbose) || o->quiet_all)
		return;
	fprintf(stderr, "snell: frame %d (%d of %d, frames %d..%d), clock %g -> %s\n", frame,
	        i + 1, anim_count(a), a->initial, a->final, o->frame.clock,
	        o->output_off ? "(no file)" : o->output);
}

/* The frames of an animation, in order. Each is parsed and rendered on
 * its own; a failure stops the run there, leaving the frames before it
 * written (every write is atomic) and saying which frame failed. */
static int run(Options *o)
{
	AnimPlan a;
	anim_plan(o, &a);
	if (o->motion_blur && !a.active) {
		fprintf(stderr, "snell: --motion-blur needs an animation (+KFI/+KFF): its shutter is a "
		        "share of the frame interval\n(snell --help lists the options)\n");
		return 2;
	}
	if (!a.active || o->trace_pixel) {
		if (a.active)
			anim_vars(&a, a.first, &o->frame);
		return render_frame(o, a.active ? &a : NULL, a.first);
	}
	const char *ext = img_type_extension((ImgType)o->format);
	char *out = o->output, *stats = o->stats_file;
	int rc = 0, n = anim_count(&a), done = 0;
	for (int i = 0; i < n && rc == 0; i++) {
		int frame = anim_frame(&a, i);
		anim_vars(&a, frame, &o->frame);
		o->output = anim_name(out, ext, frame, a.digits);
		o->stats_file = stats ? anim_name(stats, NULL, frame, a.digits) : NULL;
		if (!o->output || (stats && !o->stats_file)) {
			fprintf(stderr, "snell: error: out of memory naming frame %d\n", frame);
			rc = 1;
		} else {
			frame_line(o, &a, i, frame);
			rc = render_frame(o, &a, frame);
		}
		if (rc != 0 && rc < 128) {
			fprintf(stderr, "snell: error: frame %d (clock %g) failed; ", frame, o->frame.clock);
			if (done)
				fprintf(stderr, "the %d frame%s before it %s written\n", done,
				        done == 1 ? "" : "s", done == 1 ? "is" : "are");
			else
				fprintf(stderr, "no frame was written\n");
		}
		free(o->output);
		free(o->stats_file);
		done += rc == 0;
	}
	o->output = out;
	o->stats_file = stats;
	return rc;
}

/* snell --stitch OUT TILE... (or --stitch=OUT TILE...) */
static int stitch_main(int argc, char **argv)
{
	const char *out = argv[1][8] == '=' ? argv[1] + 9 : argc > 2 ? argv[2] : "";
	int first = argv[1][8] == '=' ? 2 : 3;
	if (!*out || first >= argc) {
		fprintf(stderr, "snell: usage: snell --stitch OUT.png TILE.png...\n");
		return 2;
	}
	char err[1024];
	int rc = tile_stitch(out, argv + first, argc - first, err, sizeof err);
	if (rc != 0)
		fprintf(stderr, "snell: error: %s\n", err);
	img_preload_wait();
	return rc ? 1 : 0;
}

int main(int argc, char **argv)
{
	Options o;
	char err[1024];
	/* Memory freed while rendering stays with the process for the next
	 * allocation instead of going back to the kernel: a page given back
	 * and touched again is a fault, ~15 us on the virtual machines we are
	 * measured on, and the radiosity cache rebuilds its trees at every
	 * fill pass (glibc would map and unmap each of them). The peak is
	 * what it was. */
	mallopt(M_MMAP_THRESHOLD, 64 << 20);
	mallopt(M_TRIM_THRESHOLD, 256 << 20);
	if (argc > 1 && strncmp(argv[1], "--stitch", 8) == 0 &&
	    (argv[1][8] == '\0' || argv[1][8] == '='))
		return stitch_main(argc, argv);
	opt_init(&o);
	if (opt_parse_args(&o, argc, argv, err, sizeof err) != 0 ||
	    (!o.help && !o.version_flag && opt_finish(&o, err, sizeof err) != 0)) {
		fprintf(stderr, "snell: %s\n(snell --help lists the options)\n", err);
		opt_free(&o);
		return 2;
	}
	int rc = 0;
	if (o.help)
		opt_print_help(stdout);
	else if (o.version_flag)
		printf("snell %s\n", PACKAGE_VERSION);
	else
		rc = run(&o);
	opt_free(&o);
	if (rc > 128 && img_preload_busy()) {
		/* Stopped by a signal while OpenImageIO is still loading: leave
		 * now, as the signal's own default action would, rather than
		 * wait for the load (up to a second); exit() cannot overlap it. */
		fflush(stdout);
		fflush(stderr);
		_exit(rc);
	}
	img_preload_wait();   /* exit must not overlap loading OpenImageIO (image.h) */
	return rc;
}
