/* test_options.c: the command line and INI files behave as POV-Ray's do.
 *
 * Each test parses a command line (as main() would) and checks the fields
 * it should set, and that everything else kept its default. The expected
 * values for the partial-render window and the output names were taken
 * from renders with the installed povray, not from reading options.c.
 * INI files are written to a scratch folder made for each test.
 */
#define _GNU_SOURCE
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <cmocka.h>

#include "io/image.h"
#include "io/options.h"

static char scratch[64];
static char err[512];

static int make_scratch(void **state)
{
	(void)state;
	strcpy(scratch, "/tmp/test_options.XXXXXX");
	assert_non_null(mkdtemp(scratch));
	return 0;
}

static int remove_scratch(void **state)
{
	(void)state;
	char cmd[128];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", scratch);
	return system(cmd) == 0 ? 0 : -1;
}

static char *path_in(const char *name)
{
	static char buf[4][256];
	static int k;
	k = (k + 1) % 4;
	snprintf(buf[k], sizeof buf[k], "%s/%s", scratch, name);
	return buf[k];
}

static void write_text(const char *path, const char *text)
{
	FILE *f = fopen(path, "w");
	assert_non_null(f);
	fputs(text, f);
	fclose(f);
}

/* Parse a NULL-terminated list of arguments; returns opt_parse_args' result. */
static int parse(Options *o, ...)
{
	char *argv[64] = {"snell"};
	int argc = 1;
	va_list ap;
	va_start(ap, o);
	for (char *a; (a = va_arg(ap, char *)) != NULL;)
		argv[argc++] = a;
	va_end(ap);
	opt_init(o);
	err[0] = '\0';
	return opt_parse_args(o, argc, argv, err, sizeof err);
}

static int parse_finish(Options *o, ...)
{
	char *argv[64] = {"snell"};
	int argc = 1;
	va_list ap;
	va_start(ap, o);
	for (char *a; (a = va_arg(ap, char *)) != NULL;)
		argv[argc++] = a;
	va_end(ap);
	opt_init(o);
	err[0] = '\0';
	if (opt_parse_args(o, argc, argv, err, sizeof err) != 0)
		return -1;
	return opt_finish(o, err, sizeof err);
}

static void test_defaults(void **state)
{
	(void)state;
	Options o;
	assert_int_equal(parse_finish(&o, "scene.pov", NULL), 0);
	assert_string_equal(o.input, "scene.pov");
	assert_string_equal(o.output, "scene.png");
	assert_int_equal(o.format, IMG_PNG);
	assert_int_equal(o.bits, 8);
	assert_int_equal(o.width, 160);
	assert_int_equal(o.height, 120);
	assert_false(o.antialias);
	assert_float_equal(o.aa_threshold, 0.3, 0);
	assert_int_equal(o.aa_method, 1);
	assert_int_equal(o.aa_depth, 3);
	assert_true(o.jitter);
	assert_float_equal(o.jitter_amount, 1.0, 0);
	assert_float_equal(o.aa_gamma, 2.5, 0);
	assert_int_equal(o.threads, 0);
	assert_int_equal(o.quality, 9);
	assert_false(o.alpha);
	assert_false(o.output_off);
	assert_false(o.file_gamma_set);
	assert_true(o.file_gamma_srgb);
	assert_int_equal(o.nlib, 0);
	assert_int_equal(o.ndeclares, 0);
	assert_float_equal(o.clock, 0, 0);
	assert_float_equal(o.version, 0, 0);
	assert_int_equal(o.max_iterations, 10000000);
	assert_false(o.schlick);
	assert_false(o.trace_pixel);
	int x0, x1, y0, y1;
	opt_window(&o, &x0, &x1, &y0, &y1);
	assert_int_equal(x0, 0);
	assert_int_equal(x1, 159);
	assert_int_equal(y0, 0);
	assert_int_equal(y1, 119);
	opt_free(&o);
}

static void test_size_and_case(void **state)
{
	(void)state;
	Options o;
	assert_int_equal(parse(&o, "+w320", "+H240", NULL), 0);
	assert_int_equal(o.width, 320);
	assert_int_equal(o.height, 240);
	opt_free(&o);
	/* POV-Ray truncates a fractional size */
	assert_int_equal(parse(&o, "+H5.5", NULL), 0);
	assert_int_equal(o.height, 5);
	opt_free(&o);
	assert_int_equal(parse(&o, "width=64", "HEIGHT = 48", NULL), 0);
	assert_int_equal(o.width, 64);
	assert_int_equal(o.height, 48);
	opt_free(&o);
}

static void test_later_wins(void **state)
{
	(void)state;
	Options o;
	assert_int_equal(parse(&o, "+W10", "Width=20", "+W30", NULL), 0);
	assert_int_equal(o.width, 30);
	opt_free(&o);
	assert_int_equal(parse(&o, "+A", "-A", NULL), 0);
	assert_false(o.antialias);
	opt_free(&o);
	assert_int_equal(parse(&o, "-A", "Antialias=on", NULL), 0);
	assert_true(o.antialias);
	opt_free(&o);
	assert_int_equal(parse(&o, "+Ia.pov", "b.pov", NULL), 0);
	assert_string_equal(o.input, "b.pov");
	opt_free(&o);
}

static void test_antialias(void **state)
{
	(void)state;
	Options o;
	assert_int_equal(parse(&o, "+A0.1", NULL), 0);
	assert_true(o.antialias);
	assert_float_equal(o.aa_threshold, 0.1, 1e-12);
	opt_free(&o);
	/* POV-Ray refuses +A.3; accepting it does no harm */
	assert_int_equal(parse(&o, "+A.3", NULL), 0);
	assert_float_equal(o.aa_threshold, 0.3, 1e-12);
	opt_free(&o);
	/* -A with a threshold sets it but leaves antialiasing off */
	assert_int_equal(parse(&o, "-A0.2", NULL), 0);
	assert_false(o.antialias);
	assert_float_equal(o.aa_threshold, 0.2, 1e-12);
	opt_free(&o);
	/* +AM alone does not turn antialiasing on */
	assert_int_equal(parse(&o, "+AM2", "+R4", "+AG2.2", NULL), 0);
	assert_false(o.antialias);
	assert_int_equal(o.aa_method, 2);
	assert_int_equal(o.aa_depth, 4);
	assert_float_equal(o.aa_gamma, 2.2, 1e-12);
	opt_free(&o);
	/* depth is clamped to 1..9, amounts and thresholds to [0,1] */
	assert_int_equal(parse(&o, "+R12", "+J2", "+A5", NULL), 0);
	assert_int_equal(o.aa_depth, 9);
	assert_float_equal(o.jitter_amount, 1.0, 0);
	assert_float_equal(o.aa_threshold, 1.0, 0);
	opt_free(&o);
	assert_int_equal(parse(&o, "+R0", NULL), 0);
	assert_int_equal(o.aa_depth, 1);
	opt_free(&o);
	assert_int_equal(parse(&o, "-J", NULL), 0);
	assert_false(o.jitter);
	opt_free(&o);
	assert_int_equal(parse(&o, "+J0.5", NULL), 0);
	assert_true(o.jitter);
	assert_float_equal(o.jitter_amount, 0.5, 1e-12);
	opt_free(&o);
	assert_int_equal(parse(&o, "Antialias_Threshold=0.05", "Sampling_Method=2",
	                       "Antialias_Depth=2", "Jitter=off", "Jitter_Amount=0.25",
	                       "Antialias_Gamma=1.0", NULL), 0);
	assert_false(o.antialias);
	assert_float_equal(o.aa_threshold, 0.05, 1e-12);
	assert_int_equal(o.aa_method, 2);
	assert_int_equal(o.aa_depth, 2);
	assert_false(o.jitter);
	assert_float_equal(o.jitter_amount, 0.25, 1e-12);
	assert_float_equal(o.aa_gamma, 1.0, 0);
	opt_free(&o);
}

static void test_switches_misc(void **state)
{
	(void)state;
	Options o;
	assert_int_equal(parse(&o, "+WT4", "+V", "+D", "+UA", "+Q5", "+K0.25", "+MV3.6",
	                       "-GA", "+L/usr/share/x", "+Lrel", NULL), 0);
	assert_int_equal(o.threads, 4);
	assert_true(o.verbose);
	assert_true(o.display);
	assert_true(o.alpha);
	assert_int_equal(o.quality, 5);
	assert_float_equal(o.clock, 0.25, 0);
	assert_float_equal(o.version, 3.6, 1e-12);
	assert_true(o.quiet_all);
	assert_int_equal(o.nlib, 2);
	assert_string_equal(o.lib_paths[0], "/usr/share/x");
	assert_string_equal(o.lib_paths[1], "rel");
	/* +WT must not be read as +W */
	assert_int_equal(o.width, 160);
	opt_free(&o);
	assert_int_equal(parse(&o, "-V", "-D", "-UA", "+Q12", "+GA", "+GSstats.txt", "-GW",
	                       NULL), 0);
	assert_false(o.verbose);
	assert_false(o.display);
	assert_false(o.alpha);
	assert_int_equal(o.quality, 9);
	assert_false(o.quiet_all);
	opt_free(&o);
	/* accepted and without effect on the picture */
	assert_int_equal(parse(&o, "+P", "-X", "+C", "+BS16", "+SP8", "+EP2", "+MB3", "-UL",
	                       "+UV", "+WL1", "Display_Gamma=2.2", "Pause_When_Done=off", NULL), 0);
	opt_free(&o);
}

/* the radiosity cache file: +RFI, +RFO, +RF<name> and their INI keys */
static void test_radiosity_file(void **state)
{
	(void)state;
	Options o;
	assert_int_equal(parse(&o, NULL), 0);
	assert_false(o.rad_from_file);
	assert_false(o.rad_to_file);
	assert_null(o.rad_file);
	opt_free(&o);
	assert_int_equal(parse(&o, "+RFI", "+RFO", "+RFroom.rca", "+RVP", NULL), 0);
	assert_true(o.rad_from_file);
	assert_true(o.rad_to_file);
	assert_string_equal(o.rad_file, "room.rca");
	opt_free(&o);
	assert_int_equal(parse(&o, "Radiosity_From_File=on", "Radiosity_To_File=off",
	                       "Radiosity_File_Name=a/b.rca", "-RFI", NULL), 0);
	assert_false(o.rad_from_file);
	assert_false(o.rad_to_file);
	assert_string_equal(o.rad_file, "a/b.rca");
	opt_free(&o);
}

static void test_formats(void **state)
{
	(void)state;
	Options o;
	assert_int_equal(parse_finish(&o, "s.pov", "+FN16", NULL), 0);
	assert_int_equal(o.format, IMG_PNG);
	assert_int_equal(o.bits, 16);
	opt_free(&o);
	assert_int_equal(parse_finish(&o, "s.pov", "+FP", NULL), 0);
	assert_int_equal(o.format, IMG_PPM);
	assert_string_equal(o.output, "s.ppm");
	opt_free(&o);
	assert_int_equal(parse_finish(&o, "s.pov", "+FT", NULL), 0);
	assert_int_equal(o.format, IMG_TGA);
	assert_string_equal(o.output, "s.tga");
	opt_free(&o);
	assert_int_equal(parse_finish(&o, "s.pov", "+FE", NULL), 0);
	assert_int_equal(o.format, IMG_EXR);
	assert_string_equal(o.output, "s.exr");
	opt_free(&o);
	assert_int_equal(parse_finish(&o, "s.pov", "+FH", NULL), 0);
	assert_int_equal(o.format, IMG_HDR);
	opt_free(&o);
	assert_int_equal(parse_finish(&o, "s.pov", "Output_File_Type=T", "Bits_Per_Color=16",
	                              NULL), 0);
	assert_int_equal(o.format, IMG_TGA);
	assert_int_equal(o.bits, 16);
	opt_free(&o);
	assert_int_equal(parse_finish(&o, "s.pov", "+FN", "-F", NULL), 0);
	assert_true(o.output_off);
	opt_free(&o);
	assert_int_equal(parse_finish(&o, "s.pov", "-F", "+FN", NULL), 0);
	assert_false(o.output_off);
	opt_free(&o);
	assert_int_equal(parse_finish(&o, "s.pov", "Output_To_File=off", NULL), 0);
	assert_true(o.output_off);
	opt_free(&o);
	assert_int_equal(parse(&o, "+FZ", NULL), -1);
	assert_non_null(strstr(err, "+FZ"));
	opt_free(&o);
	assert_int_equal(parse(&o, "+FN12", NULL), -1);
	opt_free(&o);
	assert_int_equal(parse(&o, "+FJ", NULL), -1);
	assert_non_null(strstr(err, "not supported"));
	opt_free(&o);
}

static void test_output_names(void **state)
{
	(void)state;
	Options o;
	/* povray sub/x.pov writes sub/x.png, beside the scene */
	assert_int_equal(parse_finish(&o, "sub/x.pov", NULL), 0);
	assert_string_equal(o.output, "sub/x.png");
	opt_free(&o);
	/* POV-Ray appends the type's extension when the name lacks it */
	assert_int_equal(parse_finish(&o, "x.pov", "+Oout", NULL), 0);
	assert_string_equal(o.output, "out.png");
	opt_free(&o);
	assert_int_equal(parse_finish(&o, "x.pov", "+Oout4.png", "+FT", NULL), 0);
	assert_string_equal(o.output, "out4.png.tga");
	opt_free(&o);
	/* without +F the name's extension picks the type (POV-Ray would not) */
	assert_int_equal(parse_finish(&o, "x.pov", "+Oout.exr", NULL), 0);
	assert_string_equal(o.output, "out.exr");
	assert_int_equal(o.format, IMG_EXR);
	opt_free(&o);
	assert_int_equal(parse_finish(&o, "x.pov", "+OOut.PNG", NULL), 0);
	assert_string_equal(o.output, "Out.PNG");
	opt_free(&o);
	/* a folder */
	assert_int_equal(parse_finish(&o, "scenes/x.pov", "+Oimages/", "+FP", NULL), 0);
	assert_string_equal(o.output, "images/x.ppm");
	opt_free(&o);
	assert_int_equal(parse_finish(&o, "x.pov", "+O-", NULL), 0);
	assert_string_equal(o.output, "-");
	opt_free(&o);
	assert_int_equal(parse_finish(&o, "x.y.pov", NULL), 0);
	assert_string_equal(o.output, "x.y.png");
	opt_free(&o);
}

static void test_input_extension(void **state)
{
	(void)state;
	Options o;
	write_text(path_in("found.pov"), "");
	char arg[300];
	snprintf(arg, sizeof arg, "+I%s", path_in("found"));
	assert_int_equal(parse_finish(&o, arg, NULL), 0);
	assert_string_equal(o.input, path_in("found.pov"));
	assert_string_equal(o.output, path_in("found.png"));
	opt_free(&o);
	/* not found either way: left as given for the parser to report */
	snprintf(arg, sizeof arg, "+I%s", path_in("missing"));
	assert_int_equal(parse_finish(&o, arg, NULL), 0);
	assert_string_equal(o.input, path_in("missing"));
	opt_free(&o);
	assert_int_equal(parse_finish(&o, "+W10", NULL), -1);
	assert_non_null(strstr(err, "scene"));
	opt_free(&o);
}

/* Expected windows from povray renders of a 10x10 image: which rows (or
 * columns) came out rendered. */
static void expect_rows(const char *sr, const char *er, int y0, int y1)
{
	Options o;
	char a[32], b[32];
	snprintf(a, sizeof a, "+SR%s", sr);
	snprintf(b, sizeof b, "+ER%s", er);
	assert_int_equal(parse_finish(&o, "x.pov", "+W10", "+H10", a, b, NULL), 0);
	int x0, x1, r0, r1;
	opt_window(&o, &x0, &x1, &r0, &r1);
	assert_int_equal(r0, y0);
	assert_int_equal(r1, y1);
	assert_int_equal(x0, 0);
	assert_int_equal(x1, 9);
	opt_free(&o);
}

static void test_partial_render(void **state)
{
	(void)state;
	expect_rows("0.25", "0.75", 2, 6);
	expect_rows("0.29", "0.71", 2, 6);
	expect_rows("0", "0.7", 0, 5);      /* 0.7 is kept as a float: 6.99999 rows */
	expect_rows("0", "0.99", 0, 8);
	expect_rows("0.99", "1", 9, 9);
	expect_rows("0.95", "1.0", 9, 9);
	expect_rows("1", "1", 0, 9);        /* start 1 is pixel 1, end 1 the whole */
	expect_rows("2", "2", 1, 1);
	expect_rows("3", "0.5", 2, 4);
	expect_rows("0", "1.5", 0, 0);
	expect_rows("10", "10", 9, 9);
	expect_rows("0.5", "5", 5, 4);      /* empty, and POV-Ray renders nothing */

	Options o;
	assert_int_equal(parse_finish(&o, "x.pov", "+W10", "+H10", "+SC0.5", "+EC0.7", NULL), 0);
	int x0, x1, y0, y1;
	opt_window(&o, &x0, &x1, &y0, &y1);
	assert_int_equal(x0, 5);
	assert_int_equal(x1, 5);
	opt_free(&o);
	assert_int_equal(parse_finish(&o, "x.pov", "+W8", "+H6", "Start_Column=3", "End_Column=5",
	                              "Start_Row=2", "End_Row=3", NULL), 0);
	opt_window(&o, &x0, &x1, &y0, &y1);
	assert_int_equal(x0, 2);
	assert_int_equal(x1, 4);
	assert_int_equal(y0, 1);
	assert_int_equal(y1, 2);
	opt_free(&o);

	/* the ones povray refuses ("Invalid start/end column or row") */
	assert_int_equal(parse_finish(&o, "x.pov", "+W10", "+H10", "+ER0.05", NULL), -1);
	opt_free(&o);
	assert_int_equal(parse_finish(&o, "x.pov", "+W10", "+H10", "+SR11", NULL), -1);
	opt_free(&o);
	assert_int_equal(parse_finish(&o, "x.pov", "+W10", "+H10", "+EC11", NULL), -1);
	opt_free(&o);
	assert_int_equal(parse(&o, "+SR-1", NULL), -1);
	opt_free(&o);
}

static void test_declare_and_gamma(void **state)
{
	(void)state;
	Options o;
	assert_int_equal(parse(&o, "Declare=Size=2.5", "declare=Other=1", "Declare=Size=3",
	                       "File_Gamma=1.0", NULL), 0);
	assert_int_equal(o.ndeclares, 2);
	assert_string_equal(o.declares[0].name, "Size");
	assert_string_equal(o.declares[0].value, "3");
	assert_string_equal(o.declares[1].name, "Other");
	assert_true(o.file_gamma_set);
	assert_false(o.file_gamma_srgb);
	assert_float_equal(o.file_gamma, 1.0, 0);
	opt_free(&o);
	assert_int_equal(parse(&o, "File_Gamma=2.2", "File_Gamma=sRGB", NULL), 0);
	assert_true(o.file_gamma_set);
	assert_true(o.file_gamma_srgb);
	opt_free(&o);
	assert_int_equal(parse(&o, "Declare=9x=1", NULL), -1);
	opt_free(&o);
	assert_int_equal(parse(&o, "Declare=X", NULL), -1);
	opt_free(&o);
	assert_int_equal(parse(&o, "File_Gamma=-1", NULL), -1);
	opt_free(&o);
}

static void test_long_options(void **state)
{
	(void)state;
	Options o;
	assert_int_equal(parse(&o, "--stats=s.json", "--trace-pixel", "3,4", "--fresnel=schlick",
	                       "--max-loop=100", NULL), 0);
	assert_string_equal(o.stats_file, "s.json");
	assert_true(o.trace_pixel);
	assert_int_equal(o.trace_x, 3);
	assert_int_equal(o.trace_y, 4);
	assert_true(o.schlick);
	assert_int_equal(o.max_iterations, 100);
	opt_free(&o);
	assert_int_equal(parse(&o, "--trace-pixel=7,8", "--stats", "t.json", "--fresnel", "exact",
	                       NULL), 0);
	assert_int_equal(o.trace_x, 7);
	assert_int_equal(o.trace_y, 8);
	assert_string_equal(o.stats_file, "t.json");
	assert_false(o.schlick);
	opt_free(&o);
	assert_int_equal(parse(&o, "--help", NULL), 0);
	assert_true(o.help);
	opt_free(&o);
	assert_int_equal(parse(&o, "--version", NULL), 0);
	assert_true(o.version_flag);
	opt_free(&o);
	assert_int_equal(parse(&o, "--trace-pixel=7", NULL), -1);
	opt_free(&o);
	assert_int_equal(parse(&o, "--trace-pixel", NULL), -1);
	opt_free(&o);
	assert_int_equal(parse(&o, "--fresnel=fast", NULL), -1);
	opt_free(&o);
	assert_int_equal(parse(&o, "--max-loop=0", NULL), -1);
	opt_free(&o);
	assert_int_equal(parse(&o, "--colour", NULL), -1);
	assert_non_null(strstr(err, "--colour"));
	opt_free(&o);
}

static void test_bad_options(void **state)
{
	(void)state;
	Options o;
	static const char *bad[] = {"+Z", "+Wabc", "+W", "+W0", "+W-3", "Widht=3", "Width=",
	                            "+AM3", "+A0.3x", "+WT-1", "+TH", "+UF", "+HIhead.inc", "+",
	                            "Antialias=maybe", "+UAx", "Pre_Scene_Command=ls"};
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		int rc = parse(&o, (char *)bad[i], NULL);
		if (rc != -1)
			fail_msg("'%s' was accepted", bad[i]);
		/* the message names the option */
		const char *shown = bad[i][0] == '+' || bad[i][0] == '-' ? bad[i] : "=";
		if (bad[i][0] != '+' && bad[i][0] != '-') {
			char key[32];
			snprintf(key, sizeof key, "%.*s", (int)strcspn(bad[i], "="), bad[i]);
			if (!strstr(err, key))
				fail_msg("message '%s' does not name '%s'", err, key);
		} else if (strlen(bad[i]) > 1 && !strstr(err, shown)) {
			fail_msg("message '%s' does not name '%s'", err, shown);
		}
		opt_free(&o);
	}
	/* turning an unsupported feature off is fine */
	assert_int_equal(parse(&o, "-TH", "-UF", NULL), 0);
	opt_free(&o);
	/* animation options are read (io/anim.c makes frames of them); a
	 * still's clock is +K alone, in single precision, and +KI does not
	 * set it (verified with povray: +KI0.5 gives clock 0, clock_on 0) */
	assert_int_equal(parse_finish(&o, "x.pov", "+KFI1", "+KFF10", "+KC", "+SF0.25", "+EF7.5",
	                              "+STP2", NULL), 0);
	assert_true(o.frame_initial_set && o.frame_final_set && o.cyclic);
	assert_int_equal(o.frame_initial, 1);
	assert_int_equal(o.frame_final, 10);
	assert_int_equal(o.frame_step, 2);
	assert_float_equal(o.subset_start, 0.25, 0);
	assert_float_equal(o.subset_end, 7, 0);
	opt_free(&o);
	assert_int_equal(parse_finish(&o, "x.pov", "Subset_End_Frame=7.5", "Cyclic_Animation=off",
	                              NULL), 0);
	assert_float_equal(o.subset_end, 7.5, 0);
	assert_false(o.cyclic);
	opt_free(&o);
	assert_int_equal(parse_finish(&o, "x.pov", "+KI0.5", "+KFI1", "+KFF1", NULL), 0);
	assert_float_equal(o.frame.clock, 0, 0);
	assert_false(o.frame.clock_on);
	opt_free(&o);
	assert_int_equal(parse_finish(&o, "x.pov", "+KI0.5", "+K0.1", NULL), 0);
	assert_float_equal(o.frame.clock, (double)0.1f, 0);
	assert_true(o.frame.clock_on);
	opt_free(&o);
}

static void test_ini_files(void **state)
{
	(void)state;
	Options o;
	/* verified with povray: t.ini gives 3x7, t.ini[s2] 5x7, a missing
	 * section only the unsectioned part */
	write_text(path_in("t.ini"),
	           "; a comment line\n"
	           "Width=3\n"
	           "Height = 7   ; trailing comment\n"
	           "\n"
	           "[s2]\n"
	           "Width=5\n"
	           "[S3]\n"
	           "Width=6\n"
	           "+H2 +A0.2 -J\n"
	           "Library_Path=\"/quoted path\"\n");
	char arg[300];
	assert_int_equal(parse(&o, path_in("t.ini"), NULL), 0);
	assert_int_equal(o.width, 3);
	assert_int_equal(o.height, 7);
	assert_false(o.antialias);
	opt_free(&o);
	snprintf(arg, sizeof arg, "%s[s2]", path_in("t.ini"));
	assert_int_equal(parse(&o, arg, NULL), 0);
	assert_int_equal(o.width, 5);
	assert_int_equal(o.height, 7);
	opt_free(&o);
	snprintf(arg, sizeof arg, "%s[s3]", path_in("t"));   /* .ini appended, case-blind */
	assert_int_equal(parse(&o, arg, NULL), 0);
	assert_int_equal(o.width, 6);
	assert_int_equal(o.height, 2);
	assert_true(o.antialias);
	assert_float_equal(o.aa_threshold, 0.2, 1e-12);
	assert_false(o.jitter);
	assert_int_equal(o.nlib, 1);
	assert_string_equal(o.lib_paths[0], "/quoted path");
	opt_free(&o);
	snprintf(arg, sizeof arg, "%s[nope]", path_in("t.ini"));
	assert_int_equal(parse(&o, arg, NULL), 0);
	assert_int_equal(o.width, 3);
	opt_free(&o);
	/* order: the command line around an INI file */
	assert_int_equal(parse(&o, "+W100", path_in("t.ini"), "+H50", NULL), 0);
	assert_int_equal(o.width, 3);
	assert_int_equal(o.height, 50);
	opt_free(&o);

	/* an INI naming the scene and another INI */
	write_text(path_in("inner.ini"), "Output_File_Type=E\n");
	char text[600];
	snprintf(text, sizeof text, "Input_File_Name=%s\n%s\nAntialias=on\n",
	         path_in("scene.pov"), path_in("inner.ini"));
	write_text(path_in("outer.ini"), text);
	assert_int_equal(parse_finish(&o, path_in("outer.ini"), NULL), 0);
	assert_string_equal(o.input, path_in("scene.pov"));
	assert_int_equal(o.format, IMG_EXR);
	assert_string_equal(o.output, path_in("scene.exr"));
	assert_true(o.antialias);
	opt_free(&o);

	/* errors name the file and line */
	write_text(path_in("bad.ini"), "Width=3\n\nWidht=4\n");
	assert_int_equal(parse(&o, path_in("bad.ini"), NULL), -1);
	assert_non_null(strstr(err, "bad.ini:3"));
	assert_non_null(strstr(err, "Widht"));
	opt_free(&o);
	assert_int_equal(parse(&o, path_in("absent.ini"), NULL), -1);
	assert_non_null(strstr(err, "absent.ini"));
	opt_free(&o);
	/* a file that names itself stops instead of recursing forever */
	snprintf(text, sizeof text, "%s\n", path_in("loop.ini"));
	write_text(path_in("loop.ini"), text);
	assert_int_equal(parse(&o, path_in("loop.ini"), NULL), -1);
	opt_free(&o);
	/* a bare folder is a library path */
	assert_int_equal(parse(&o, "/usr/share/povray-3.7/include/", NULL), 0);
	assert_int_equal(o.nlib, 1);
	opt_free(&o);
}

static void test_help_mentions_everything(void **state)
{
	(void)state;
	char *buf = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&buf, &len);
	assert_non_null(f);
	opt_print_help(f);
	fclose(f);
	static const char *words[] = {"+I", "+O", "+W", "+H", "+A", "+AM", "+R", "+J", "+AG",
	                              "+D", "+V", "+GA", "+WT", "+F", "+L", "Declare", "+SR",
	                              "+EC", "+Q", "+K", "+UA", "+MV", "File_Gamma", "--help",
	                              "--version", "--stats", "--trace-pixel", "--fresnel",
	                              "--max-loop", "Input_File_Name", "Work_Threads", "+RFI", "+RFO",
	                              "povray.ini"};
	for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
		if (!strstr(buf, words[i]))
			fail_msg("--help does not mention %s", words[i]);
	free(buf);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_defaults),
		cmocka_unit_test(test_size_and_case),
		cmocka_unit_test(test_later_wins),
		cmocka_unit_test(test_antialias),
		cmocka_unit_test(test_switches_misc),
		cmocka_unit_test(test_radiosity_file),
		cmocka_unit_test(test_formats),
		cmocka_unit_test(test_output_names),
		cmocka_unit_test(test_input_extension),
		cmocka_unit_test(test_partial_render),
		cmocka_unit_test(test_declare_and_gamma),
		cmocka_unit_test(test_long_options),
		cmocka_unit_test(test_bad_options),
		cmocka_unit_test(test_ini_files),
		cmocka_unit_test(test_help_mentions_everything),
	};
	return cmocka_run_group_tests(tests, make_scratch, remove_scratch);
}
