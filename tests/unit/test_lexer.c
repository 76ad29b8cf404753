/* test_lexer.c: the lexer and the keyword table on their own.
 *
 * Token kinds, values and 1-based locations for each token form, the
 * located errors, and a round trip of every reserved word through
 * kw_lookup (the table must stay sorted for the binary search).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <string.h>

#include "base/diag.h"
#include "lang/keywords.h"
#include "lang/lexer.h"

static TokArray toks;

/* Lex `text`; false if the lexer reported an error. */
static bool lex(const char *text)
{
	static jmp_buf jb;
	lex_free(&toks);
	if (setjmp(jb)) {
		diag_recovery = NULL;
		return false;
	}
	diag_recovery = &jb;
	const char *name = diag_register_source("t.pov", text, strlen(text));
	lex_file(name, text, strlen(text), &toks);
	diag_recovery = NULL;
	return true;
}

static void expect_tok(int i, TokKind kind, const char *text, int line, int col)
{
	assert_true(i < toks.n);
	const Token *t = &toks.tok[i];
	assert_int_equal(t->kind, kind);
	assert_int_equal(t->len, (int)strlen(text));
	assert_memory_equal(t->text, text, strlen(text));
	assert_int_equal(t->loc.line, line);
	assert_int_equal(t->loc.col, col);
}

static void test_numbers(void **state)
{
	(void)state;
	assert_true(lex("1 1. .5 1e-3 2E+2 7e"));
	double want[] = {1, 1, 0.5, 0.001, 200, 7};
	for (int i = 0; i < 6; i++) {
		assert_int_equal(toks.tok[i].kind, TK_NUMBER);
		assert_true(toks.tok[i].num == want[i]);
	}
	/* "7e" is the number 7 and the identifier e */
	expect_tok(6, TK_IDENT, "e", 1, 20);
	expect_tok(7, TK_EOF, "", 1, 21);
}

static void test_comments_nest(void **state)
{
	(void)state;
	assert_true(lex("/* a /* b */ c */ x // y\nz"));
	expect_tok(0, TK_KEYWORD, "x", 1, 19);
	expect_tok(1, TK_KEYWORD, "z", 2, 1);
	assert_false(lex("/* a /* b */"));
}

static void test_strings(void **state)
{
	(void)state;
	assert_true(lex("\"a\\\"b\" \"\""));
	expect_tok(0, TK_STRING, "a\\\"b", 1, 1);
	expect_tok(1, TK_STRING, "", 1, 8);
	/* as in POV-Ray a string may span lines (the break is kept), but a
	 * backslash may not end a line inside one, nor the file end in one */
	assert_true(lex("\"abc\ndef\" x"));
	expect_tok(0, TK_STRING, "abc\ndef", 1, 1);
	expect_tok(1, TK_KEYWORD, "x", 2, 6);
	assert_false(lex("\"abc\\\ndef\""));
	assert_false(lex("\"abc\ndef"));
}

static void test_punct_and_directives(void **state)
{
	(void)state;
	assert_true(lex("a<=b >= c != d\n#  declare X"));
	assert_int_equal(toks.tok[1].code, PUNCT_LE);
	assert_int_equal(toks.tok[3].code, PUNCT_GE);
	assert_int_equal(toks.tok[5].code, PUNCT_NE);
	expect_tok(7, TK_DIRECTIVE, "declare", 2, 1);
	assert_int_equal(toks.tok[7].code, KW_DECLARE);
	/* as POV-Ray, a '#' before anything but a word is dropped */
	assert_true(lex("# 5"));
	expect_tok(0, TK_NUMBER, "5", 1, 3);
}

static void test_illegal_and_bom(void **state)
{
	(void)state;
	assert_false(lex("sphere @"));
	assert_true(lex("\xEF\xBB\xBFsphere\t\r\n\x1a box"));
	expect_tok(0, TK_KEYWORD, "sphere", 1, 1);
	expect_tok(1, TK_KEYWORD, "box", 2, 3);
}

static void test_keywords_roundtrip(void **state)
{
	(void)state;
	assert_true(KW_NKEYWORDS > 490);
	for (int k = 0; k < KW_NKEYWORDS; k++) {
		const char *w = kw_name(k);
		assert_int_equal(kw_lookup(w, (int)strlen(w)), k);
		if (k > 0)
			assert_true(strcmp(kw_name(k - 1), w) < 0);
	}
	assert_int_equal(kw_lookup("Sphere", 6), -1);
	assert_int_equal(kw_lookup("spher", 5), -1);
	assert_int_equal(kw_lookup("tau", 3), -1);
	assert_true(kw_supported(KW_SPHERE));
	assert_false(kw_supported(KW_MM_PER_UNIT));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_numbers),
		cmocka_unit_test(test_comments_nest),
		cmocka_unit_test(test_strings),
		cmocka_unit_test(test_punct_and_directives),
		cmocka_unit_test(test_illegal_and_bom),
		cmocka_unit_test(test_keywords_roundtrip),
	};
	diag_set_quiet(1);
	int r = cmocka_run_group_tests(tests, NULL, NULL);
	lex_free(&toks);
	return r;
}
