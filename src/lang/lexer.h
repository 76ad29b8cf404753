/* lexer.h: bytes -> tokens. The lexer runs no directive; it only cuts a
 * whole file into an array of located tokens (see lexer.c). */
#ifndef SNELL_LEXER_H
#define SNELL_LEXER_H

#include <stddef.h>
#include "base/diag.h"

typedef enum {
	TK_EOF,
	TK_NUMBER,      /* num */
	TK_STRING,      /* text/len: the raw characters between the quotes */
	TK_IDENT,       /* a word that is not a keyword */
	TK_KEYWORD,     /* code = KW_* */
	TK_DIRECTIVE,   /* `#word`: text/len = word, code = KW_* or -1 */
	TK_PUNCT,       /* code = the character, or one of PUNCT_* below */
} TokKind;

enum { PUNCT_LE = 256, PUNCT_GE, PUNCT_NE };

/* A file is held as tokens whole (a 50 MB mesh is 16 million of them), so
 * the fields are packed: 40 bytes, not the 48 of their natural order. */
typedef struct Token {
	const char *text;              /* into the source text, not terminated */
	double num;
	SrcLoc loc;
	int len;
	short code;                    /* KW_*, a character or PUNCT_*, -1 */
	unsigned char kind;            /* TokKind */
} Token;
_Static_assert(sizeof(Token) <= 40, "Token grew past 40 bytes");

typedef struct {
	Token *tok;                    /* ends with one TK_EOF token, located just after the last token */
	int n, cap;
} TokArray;

/* Cut `text` (len bytes, registered with diag under `name`) into tokens.
 * Errors are located diag_error()s. The array is malloc'd: lex_free(). */
void lex_file(const char *name, const char *text, size_t len, TokArray *out);
void lex_free(TokArray *a);

/* A printable description of a token for messages: "`sphere`", "'{'",
 * "end of file", "number 1.5", ... written into buf. */
const char *lex_describe(const Token *t, char *buf, size_t n);

#endif
