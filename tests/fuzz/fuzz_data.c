/* fuzz_data.c: libFuzzer target for the readers of data files a scene
 * names: #read's text format (floats, vectors, strings, separated by
 * commas), the df3 density grid of media's density_file, and the image
 * readers snell writes itself (GIF, Targa, POV-Ray's pot), photon
 * maps given to load_file (surface and media maps) and the radiosity
 * cache file of +RFI (its samples then answer the pretrace's and the
 * render's queries at 4x3, two bounces deep). The first byte
 * picks the reader; the rest of the input becomes the file, and a fixed
 * scene reads it. The df3 scene is rendered at 4x3 too, so that the grid's
 * lookup (every interpolation) runs on what the header claimed. Any input
 * must end in a Scene or a located diagnostic, without a sanitizer report. */
#include "fuzz_common.h"

/* GIF and Targa as an image_map and as a height field (palette indices);
 * pot only makes height fields */
static const char image_scene[] =
	"camera { location <0.5, 0.5, -2> look_at <0.5, 0.5, 0> }\n"
	"light_source { <0, 5, -5> rgb 1 }\n"
	"box { 0, <1, 1, 0.1> pigment { image_map { %s \"%s\" interpolate 2 } } }\n"
	"height_field { %s \"%s\" translate x }\n";
static const char pot_scene[] =
	"camera { location <0.5, 2, -2> look_at <0.5, 0, 0.5> }\n"
	"light_source { <0, 5, -5> rgb 1 }\n"
	"height_field { pot \"%s\" smooth }\n";

/* the photon map is checked while parsing and loaded by the tracer, whose
 * gathers then read it: a caustic through a glass sphere, media beside */
static const char photon_scene[] =
	"global_settings { photons { count 20 media 4 load_file \"%s\" } }\n"
	"camera { location <0, 2, -3> look_at 0 }\n"
	"light_source { <2, 4, -2> rgb 1 photons { refraction on reflection on } }\n"
	"plane { y, -1 pigment { rgb 1 } }\n"
	"sphere { 0, 0.5 pigment { rgbf 1 } interior { ior 1.5 } photons { target refraction on } }\n"
	"box { -1, 1 hollow pigment { rgbt 1 } interior { media { scattering { 1, 0.3 } } }\n"
	"  photons { target } }\n";

/* +RFI: the cache's samples are looked up by the pretrace and the render */
static const char radiosity_scene[] =
	"global_settings { radiosity { count 6 recursion_limit 2 pretrace_end 0.5 } }\n"
	"camera { location <0, 1, -3> look_at 0 }\n"
	"light_source { <2, 4, -2> rgb 1 }\n"
	"plane { y, -1 pigment { rgb 0.8 } }\n"
	"sphere { 0, 0.5 pigment { rgb <1, 0.5, 0.2> } }\n";

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static char data_path[64];

static const char read_scene[] =
	"#fopen F \"%s\" read\n"
	"#declare N = 0;\n"
	"#while (defined(F) & N < 64)\n"
	"  #read (F, A)\n"
	"  #declare N = N + 1;\n"
	"#end\n";

static const char df3_scene[] =
	"camera { location <0.5, 0.5, -2> look_at <0.5, 0.5, 0.5> }\n"
	"box { 0, 1 pigment { rgbt 1 } hollow interior { media {\n"
	"  emission 1 absorption 0.5 intervals 2 samples 2\n"
	"  density { density_file df3 \"%s\" interpolate %d } } } }\n";

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	if (size < 1)
		return 0;
	/* 0: #read; 1..3: df3 with interpolate 0, 1, 2; 4: gif; 5: tga; 6: pot;
	 * 7: photon map; 8: radiosity cache file */
	int mode = data[0] % 9;
	if (!data_path[0])
		snprintf(data_path, sizeof data_path, "/dev/shm/snell-fuzz-%ld.%s", (long)getpid(), "dat");
	FILE *f = fopen(data_path, "wb");
	if (!f)
		return 0;
	size_t put = fwrite(data + 1, 1, size - 1, f);
	fclose(f);
	if (put != size - 1)
		return 0;
	char text[1024];
	int n;
	if (mode == 0)
		n = snprintf(text, sizeof text, read_scene, data_path);
	else if (mode <= 3)
		n = snprintf(text, sizeof text, df3_scene, data_path, mode - 1);
	else if (mode <= 5) {
		const char *type = mode == 4 ? "gif" : "tga";
		n = snprintf(text, sizeof text, image_scene, type, data_path, type, data_path);
	} else if (mode == 6)
		n = snprintf(text, sizeof text, pot_scene, data_path);
	else if (mode == 7)
		n = snprintf(text, sizeof text, photon_scene, data_path);
	else
		n = snprintf(text, sizeof text, radiosity_scene);
	Options o;
	Scene *s = fuzz_parse((const uint8_t *)text, (size_t)n, &o, 4, 3);
	if (s) {
		fuzz_rad_load = mode == 8 ? data_path : NULL;
		if (mode != 0)
			fuzz_render(s, 4, 3, false);
		fuzz_rad_load = NULL;
		scene_free(s);
	}
	fuzz_done(&o);
	unlink(data_path);
	return 0;
}
