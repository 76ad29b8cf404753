/* diag.h: every message the user sees about a scene file.
 *
 * Errors print `file:line:col: error: message`, the source line and a caret
 * under the column, then unwind to the single recovery point set with
 * diag_catch(); nothing after an error runs. Warnings use the same location
 * format and do not stop anything.
 */
#ifndef SNELL_DIAG_H
#define SNELL_DIAG_H

#include <setjmp.h>
#include <stddef.h>

/* A position in a registered source; file == NULL means "no location". */
typedef struct { const char *file; int line, col; } SrcLoc;

/* Remember a file's text so that messages can quote its lines. The text must
 * stay alive until diag_reset(). Returns the stored name (stable pointer). */
const char *diag_register_source(const char *name, const char *text, size_t len);
/* Hand a registered text (malloc'ed) over to diag, which frees it at
 * diag_reset(): the parse is done with it, but a warning given while
 * rendering (a photon file not saved) still quotes its line. A text never
 * registered is freed at once. */
void diag_adopt_text(char *text);
/* Free the adopted texts (a frame is done with them); later messages about
 * those files give their location without the quoted line. */
void diag_release_texts(void);

/* The recovery point: diag_error() longjmps here with value 1. */
extern jmp_buf *diag_recovery;

_Noreturn void diag_error(SrcLoc loc, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
void diag_warning(SrcLoc loc, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
/* An error with no scene location (bad option, I/O failure): prints
 * "snell: error: ..." and unwinds like diag_error. */
_Noreturn void diag_fatal(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

int diag_error_count(void);
int diag_warning_count(void);
void diag_reset(void);         /* forget sources and counts */
void diag_set_quiet(int quiet);  /* -GA: suppress warnings */

/* The C stack. Recursion in the front end (blocks, expressions, macros
 * expanded inside directives) is bounded by counts, but a count cannot know
 * how big each level's frames are (a sanitizer build makes them several
 * times larger), so the recursive paths also stop with an error at `loc`
 * once they have used half of the stack's limit. diag_stack_mark() records
 * where the stack is at the start of a parse. */
void diag_stack_mark(void);
void diag_stack_check(SrcLoc loc);

/* For the stages that report to a caller's buffer (options, images):
 * format the message into err (if errlen > 0) and return -1. */
int diag_errbuf(char *err, size_t errlen, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

#endif
