/* directive.h: the token stream the parser reads, with the language's
 * directives (#declare, #if, #while, #macro, #include, ...) already run.
 *
 * Parse is the whole front end's state; directive.c owns the token-source
 * stack (files and macro bodies), the control stack (#if/#while/#for/
 * #switch) and the symbol tables, expr.c and parser.c read through
 * tok_peek()/tok_next(). */
#ifndef SNELL_DIRECTIVE_H
#define SNELL_DIRECTIVE_H

#include <setjmp.h>
#include <stdbool.h>
#include "lang/lexer.h"
#include "lang/symtab.h"
#include "io/options.h"
#include "geometry/scene.h"

/* The symbol an identifier token named when last read, and the symbol
 * table's gen then (see SymTab). */
typedef struct { Sym *sym; unsigned long long gen; } SymMemo;

struct TokFile {
	const char *name;              /* as registered with diag */
	char *path;                    /* where it was read from */
	char *text;
	size_t len;
	TokArray toks;
	/* One per token, made when a loop goes round or a macro is called in
	 * this file (their tokens are read again and again); NULL before, and
	 * for files too big to be worth it. */
	SymMemo *memo;
};

typedef enum { FR_FILE, FR_MACRO } FrameKind;

typedef struct {
	FrameKind kind;
	const TokFile *file;
	int pos, end;                  /* next token; the frame ends at `end` */
	int ctl_base;                  /* control entries below this belong to outer frames */
	const Macro *mac;
	SrcLoc call;                   /* where the include or macro call was */
} Frame;

typedef enum { CTL_IF, CTL_WHILE, CTL_FOR, CTL_SWITCH } CtlKind;

typedef struct {
	CtlKind kind;
	int loop_pos;                  /* WHILE: its '('; FOR: first body token */
	Sym *var;                      /* FOR */
	double end, step;
	double value;                  /* SWITCH */
	SrcLoc loc;
} Ctl;

/* A token as the parser sees it: identifiers come with their symbol,
 * resolved when the token was read (so later scope changes cannot affect
 * it). */
typedef struct {
	Token t;
	Sym *sym;
} PTok;

typedef struct UserFile UserFile;

typedef struct Parse {
	const Options *opt;
	Scene *scene;
	Arena arena;                   /* the parse's own memory: values, symbols */
	SymTab syms;
	TokFile **files;
	int nfiles;
	Frame *frames;
	int nframes, capframes;
	Ctl *ctl;
	int nctl, capctl;
	PTok look;
	bool have_look;
	const Token *look_src;         /* where look.t came from (stays valid after it is consumed) */
	const Token *prev;             /* the last token consumed, for messages */
	Token conv[2];                 /* tokens changed on the way (`#sphere`), alternately */
	int nconv;
	long iterations, max_iterations;
	unsigned *rng;
	int nrng;
	double lang_version;           /* #version in force (3.7 when none) */
	bool version_seen;             /* a #version anywhere, includes too (+MV counts) */
	bool uses_noise;               /* a pattern, turbulence or warp that needs the noise tables */
	bool version_from_include;     /* ... and the first one was in an included file */
	SrcLoc first_version;          /* where that first one was */
	bool statement_seen;           /* anything before the first #version? */
	bool version_semicolon;        /* the last #version ended with its ';' */
	int depth;                     /* nesting guard for the recursive parsers */
	int declare_frame;             /* frame of the #declare whose value is being read, 0 = none */
	Token declare_name;
	struct CachedImage *images;    /* image files read so far (parse_image.c) */
	UserFile *user_files;          /* #fopen'ed files (fileio.c) */
	int declare_braces;            /* `braces` when that value began */
	int braces;                    /* '{' less '}' handed to the parser so far */
	bool rvalue_in_args;           /* the value being read is a macro's argument */
	/* the parser's own state (parser.c) */
	int ncameras;
	CameraSpec camera;
	bool camera_set;
	SrcLoc camera_loc;
	bool assumed_gamma_seen;
	bool charset_utf8;             /* global_settings { charset utf8 } (text strings) */
	bool rad_min_reuse_set, rad_max_reuse_set;   /* radiosity: for the end-of-scene check */
	jmp_buf *lazy_jmp;             /* set while a #declare may fall back to lazy */
	SrcLoc lazy_loc;
	int lazy_kw;
} Parse;

void dir_init(Parse *p, const Options *opt, Scene *scene);
/* As POV-Ray: unless global_settings chose one, the noise generator is the
 * original one (1) while the #version in force is below 3.5, else 2. */
void dir_version_noise(Parse *p);
void dir_free(Parse *p);
/* Open the main scene file (errors are diag_fatal). */
void dir_open_main(Parse *p, const char *path);

/* Read scene text from memory instead (unit tests). */
void dir_open_text(Parse *p, const char *name, const char *text);

/* The next parser-level token, directives run and macros expanded.
 * Inline: the parser peeks about twice per token, and the lookahead is
 * usually full already. dir_fill() fills it. */
void dir_fill(Parse *p);
static inline const PTok *tok_peek(Parse *p)
{
	if (!p->have_look)
		dir_fill(p);
	return &p->look;
}
static inline PTok tok_next(Parse *p)
{
	if (!p->have_look)
		dir_fill(p);
	p->have_look = false;
	p->prev = p->look_src;
	return p->look;
}
/* Is the next raw token of the current source the punctuation c? Reads no
 * further, so no directive after it runs yet (used for optional ';'). */
bool tok_raw_is(Parse *p, int c);
/* Consume one raw token (no directive processing, no macro expansion). */
Token tok_raw_next(Parse *p);
const Token *tok_raw_peek(Parse *p);

/* Where the stream is, for a #declare that may be rewound and kept lazy. */
typedef struct { int nframes, pos, nctl, scope_depth; const TokFile *file; double version; int braces; } TokMark;
/* Does this keyword code name a directive (`#declare`, `#fopen`, ...)? A
 * '#' before any other word is dropped, as POV-Ray drops it. */
bool dir_is_directive_word(int code);
/* Run directive d, whose keyword the caller has read (statements that
 * POV-Ray still takes without the '#': `include`, `version`). */
void dir_run(Parse *p, const Token *d);
/* The element of array s (named `name`) whose indices follow as raw
 * tokens from '[': for #declare, #undef and #ifdef of A[i]. */
Value *dir_array_element(Parse *p, Sym *s, const Token *name);
/* POV-Ray's include folder, searched after the library paths (as the
 * system povray.ini's Library_Path makes POV-Ray do) for includes and
 * image files. */
const char *dir_pov_include_dir(void);
TokMark dir_mark(Parse *p);
bool dir_rewind(Parse *p, TokMark m);
/* Skip raw tokens of one value starting at the mark position: a block
 * `word {...}` or anything up to a ';' or an unmatched closer at nesting
 * level 0 (in a macro's arguments, in_args, up to a ',' too). */
void dir_skip_value(Parse *p, bool in_args);

/* A data file for #read, read and lexed afresh (never from the include
 * cache), or NULL with errno set; and forget a cached include of `name`,
 * about to be rewritten by #fopen ... write. */
const TokFile *dir_load_data_file(Parse *p, const char *path, const char *shown);
void dir_forget_file(Parse *p, const char *name);
/* The user-file directives (fileio.c), their keyword read; and closing
 * every file still open at the end of the parse. */
void fileio_fopen(Parse *p, const Token *d);
void fileio_fclose(Parse *p, const Token *d);
void fileio_read(Parse *p, const Token *d);
void fileio_write(Parse *p, const Token *d);
void fileio_close_all(Parse *p);

/* A data file the scene names (#fopen ... read, density_file): as given,
 * then under each library path, the installed include folder and the main
 * scene's folder, as an include is looked up; the name itself if none has
 * it (the caller's open then fails with its reason). */
char *dir_find_file(Parse *p, const char *name);

/* Count one loop iteration against the --max-loop bound. */
void dir_count_iteration(Parse *p, SrcLoc at);

/* Messages that name the token found. */
_Noreturn void parse_expected(Parse *p, const PTok *found, const char *what);
_Noreturn void parse_unsupported(Parse *p, const Token *t);
/* The same for a construct rather than a word: "<what> is not supported
 * yet" at t; a declaration kept lazy names keyword kw when it is used. */
_Noreturn void parse_unsupported_as(Parse *p, const Token *t, int kw, const char *what);

/* Provided by parser.c: any value a #declare or a macro argument can hold. */
void parse_rvalue(Parse *p, Value *out);
/* Provided by parser.c: the block after #default. */
void parse_default(Parse *p);

#endif
