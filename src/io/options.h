/* options.h: POV-Ray's command line and INI files.
 *
 * Options are applied in the order given; later ones win, as in POV-Ray.
 * `+X`/`-X` switches, `Key=Value` pairs, INI files (optionally with a
 * [Section]) and a bare scene.pov are all accepted on the command line.
 */
#ifndef SNELL_OPTIONS_H
#define SNELL_OPTIONS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

typedef struct { char *name, *value; } Declare;

/* What the scene sees of the clock for the frame being parsed (POV-Ray's
 * `clock`, `clock_on` and predeclared identifiers), already rounded as
 * POV-Ray rounds them. opt_finish sets a still's; the frame loop each
 * frame's (io/anim.h). */
typedef struct {
	double clock;
	bool clock_on;
	double clock_delta, frame_number, initial_frame, final_frame, initial_clock, final_clock;
} FrameVars;

typedef struct Options {
	char *input;                   /* scene file */
	/* input_file_name: the scene file as named, without its folder (and
	 * without the .pov snell may have added), as POV-Ray gives it */
	char *input_name;
	char *output;                  /* NULL = derive from input */
	bool output_off;               /* -F */
	int width, height;             /* default 160x120 like POV-Ray's built-in */
	bool antialias;
	double aa_threshold;           /* 0.3 */
	int aa_method;                 /* 1 */
	int aa_depth;                  /* 3, clamped 1..9 */
	bool jitter;                   /* on by default */
	double jitter_amount;          /* 1.0 */
	double aa_gamma;               /* 2.5 */
	bool verbose;
	bool display;                  /* accepted and ignored */
	int threads;                   /* 0 = all cores */
	int format;                    /* -1 = from the output name, else ImgType */
	int bits;                      /* 8 or 16 (0 = default for the type) */
	bool alpha;                    /* +UA */
	bool grey;                     /* +FNg, Grayscale_Output: grey PNG, 16 bits */
	char **lib_paths;
	int nlib;
	Declare *declares;
	int ndeclares;
	/* partial render, as given: fractions in [0,1) or 1-based pixels; <0 unset */
	double start_row, end_row, start_col, end_col;
	int quality;                   /* 9 */
	double clock;                  /* +K, 0 */
	bool clock_given;              /* +K seen */
	/* animation, as given (io/anim.c turns it into frames) */
	double clock_initial, clock_final;  /* +KI/+KF, 0/1 */
	int frame_initial, frame_final;     /* +KFI/+KFF */
	bool frame_initial_set, frame_final_set;
	double subset_start, subset_end;    /* +SF/+EF: frame numbers, or fractions in (0,1) */
	bool subset_start_set, subset_end_set;
	bool cyclic;                   /* +KC */
	int frame_step;                /* +STP / Frame_Step, 1 */
	FrameVars frame;               /* the frame being parsed */
	bool file_gamma_set;
	bool file_gamma_srgb;          /* File_Gamma=sRGB (the default) */
	double file_gamma;             /* File_Gamma=g */
	double version;                /* +MV / Version=, 0 = unset */
	bool quiet_all;                /* -GA */
	int stream_flags;              /* other +G switches, kept for completeness */
	/* snell's own long options */
	char *stats_file;              /* --stats=FILE */
	bool trace_pixel;              /* --trace-pixel X,Y */
	int trace_x, trace_y;
	bool help, version_flag;       /* --help, --version */
	bool parse_only;               /* --parse-only: parse, report, render nothing */
	bool schlick;                  /* --fresnel=schlick (snell-only) */
	bool rad_from_file, rad_to_file;  /* +RFI, +RFO: the radiosity cache file */
	char *rad_file;                /* +RF, Radiosity_File_Name (NULL: object.rca) */
	int max_iterations;            /* --max-loop=N: #while/#for bound (default 10,000,000) */
	bool tile;                     /* --tile: write only the window, placed (io/tile.h) */
	int tile_k, tile_n;            /* --tile=K/N: the window is row strip K of N */
	int motion_blur;               /* --motion-blur=N: subframes per frame, 0 = off */
	double shutter;                /* ...,S: open for S frame intervals (default 0.5) */
} Options;

void opt_init(Options *o);
void opt_free(Options *o);

/* Parse argv[1..argc-1]. Returns 0 on success, -1 with a message in err
 * (the caller prints it and exits with status 2). */
int opt_parse_args(Options *o, int argc, char **argv, char *err, size_t errlen);
/* Apply one switch or Key=Value item (also used for INI lines). */
int opt_apply(Options *o, const char *item, char *err, size_t errlen);
/* Read an INI file; section NULL = only the unsectioned part. */
int opt_parse_ini(Options *o, const char *path, const char *section, char *err, size_t errlen);
/* After parsing: check consistency and resolve derived values (the output
 * name from the input, the partial-render window in pixels). */
int opt_finish(Options *o, char *err, size_t errlen);

/* Resolved partial-render window, 0-based inclusive pixel indices. */
void opt_window(const Options *o, int *x0, int *x1, int *y0, int *y1);

void opt_print_help(FILE *out);

#endif
