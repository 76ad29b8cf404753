/* test_expr.c: every operator and built-in function against the value
 * povray 3.7.0.10 itself printed for the same expression.
 *
 * The expected numbers were produced by running each expression through
 * `#debug concat(str(EXPR, 0, 12), "\n")` in povray; they are data, not
 * computed here. Each case is parsed from memory by the real directive and
 * expression layers (expr_full), so precedence, promotion and the function
 * table are all exercised.
 */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/diag.h"
#include "lang/directive.h"
#include "lang/expr.h"
#include "io/options.h"
#include "geometry/scene.h"

static const struct { const char *expr; double want; } cases[] = {
	{"2+3*4-1/2", 13.500000000000},
	{"(1 | 0 & 0)", 0.000000000000},
	{"(0 ? 2 : 0 ? 4 : 5)", 5.000000000000},
	{"(1=1.0000000001)", 0.000000000000},
	{"(1=1.00000000001)", 1.000000000000},
	{"(1!=1.00000000001)", 0.000000000000},
	{"-2*3", -6.000000000000},
	{"!0", 1.000000000000},
	{"!2", 0.000000000000},
	{"(2<3)", 1.000000000000},
	{"(2<=2)", 1.000000000000},
	{"(3>2)", 1.000000000000},
	{"(2>=3)", 0.000000000000},
	{"--1", 1.000000000000},
	{"+4", 4.000000000000},
	{"(1<2)+(2<1)*10", 1.000000000000},
	{"<1,2,3>.y", 2.000000000000},
	{"<1,2>.v", 2.000000000000},
	{"(<1,2>+<1,2,3>).z", 3.000000000000},
	{"(2*<1,2,3>).z", 6.000000000000},
	{"(<4,6,8>/2).y", 3.000000000000},
	{"(<1,2,3>-1).x", 0.000000000000},
	{"abs(-3.5)", 3.500000000000},
	{"acos(0.5)", 1.047197551197},
	{"acosh(2)", 1.316957896925},
	{"asin(0.5)", 0.523598775598},
	{"asinh(1)", 0.881373587020},
	{"atan(1)", 0.785398163397},
	{"atan2(1,2)", 0.463647609001},
	{"atan2(-1,-2)", -2.677945044589},
	{"atanh(0.5)", 0.549306144334},
	{"ceil(1.2)", 2.000000000000},
	{"ceil(-1.2)", -1.000000000000},
	{"cos(1)", 0.540302305868},
	{"cosh(1)", 1.543080634815},
	{"degrees(1)", 57.295779513082},
	{"div(-7,2)", -3.000000000000},
	{"div(7,2)", 3.000000000000},
	{"exp(1)", 2.718281828459},
	{"floor(-1.2)", -2.000000000000},
	{"int(-1.5)", -1.000000000000},
	{"int(1.5)", 1.000000000000},
	{"ln(10)", 2.302585092994},
	{"log(100)", 2.000000000000},
	{"max(1,5,3)", 5.000000000000},
	{"min(4,2,8)", 2.000000000000},
	{"mod(-7,3)", -1.000000000000},
	{"mod(7.5,2)", 1.500000000000},
	{"pow(2,0.5)", 1.414213562373},
	{"pow(-2,3)", -8.000000000000},
	{"radians(180)", 3.141592653590},
	{"sin(1)", 0.841470984808},
	{"sinh(1)", 1.175201193644},
	{"sqrt(2)", 1.414213562373},
	{"tan(1)", 1.557407724655},
	{"tanh(1)", 0.761594155956},
	{"select(-1,1,2,3)", 1.000000000000},
	{"select(0,1,2,3)", 2.000000000000},
	{"select(1,1,2,3)", 3.000000000000},
	{"select(1,1,2)", 2.000000000000},
	{"strcmp(\"abc\",\"abd\")", -1.000000000000},
	{"strcmp(\"b\",\"a\")", 1.000000000000},
	{"strlen(\"hello\")", 5.000000000000},
	{"asc(\"A\")", 65.000000000000},
	{"val(\"3.5\")", 3.500000000000},
	{"vdot(<1,2,3>,<4,5,6>)", 32.000000000000},
	{"vlength(<3,4,0>)", 5.000000000000},
	{"vcross(<1,2,3>,<4,5,6>).x", -3.000000000000},
	{"vnormalize(<3,0,4>).z", 0.800000000000},
	{"vrotate(<1,2,3>,<10,20,30>).x", 1.067425379399},
	{"vrotate(<1,2,3>,<10,20,30>).y", 2.289059482621},
	{"vaxis_rotate(<1,2,3>,<1,1,0>,33).z", 2.901129658794},
	{"pi", 3.141592653590},
	{"true+yes+on", 3.000000000000},
	{"false+no+off", 0.000000000000},
	{"x.x+y.y+z.z", 3.000000000000},
	{"t.t", 1.000000000000},
	{"u.u+v.v", 2.000000000000},
	{"version", 3.700000000000},
};

/* Evaluate `text` as one full expression; *ok is false on a diagnostic. */
static double eval(const char *text, bool *ok)
{
	static Options opt;
	opt_init(&opt);
	Scene *volatile s = scene_new();
	Parse *volatile p = calloc(1, sizeof *p);
	jmp_buf jb;
	volatile double r = NAN;
	*ok = false;
	if (setjmp(jb) == 0) {
		diag_recovery = &jb;
		dir_init(p, &opt, s);
		dir_open_text(p, "expr", text);
		Value v;
		expr_full(p, &v);
		if (tok_peek(p)->t.kind == TK_EOF && v.kind == VAL_FLOAT) {
			r = v.v[0];
			*ok = true;
		}
	}
	diag_recovery = NULL;
	dir_free(p);
	free(p);
	scene_free(s);
	return r;
}

static void test_against_povray(void **state)
{
	(void)state;
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		bool ok;
		double got = eval(cases[i].expr, &ok);
		if (!ok || fabs(got - cases[i].want) > 5e-12 * (1 + fabs(cases[i].want)))
			fail_msg("%s: got %.12f, povray printed %.12f", cases[i].expr, got, cases[i].want);
	}
}

/* rand() must reproduce POV-Ray's stream exactly: seed(42) gives these. */
static void test_rand_stream(void **state)
{
	(void)state;
	bool ok;
	assert_true(fabs(eval("rand(seed(42))", &ok) - 0.72358291) < 5e-9);
	assert_true(ok);
	assert_true(fabs(eval("rand(seed(-7))", &ok) - 0.0460728682) < 5e-11);
}

/* Errors are diagnostics, not crashes or silent values. */
static void test_errors(void **state)
{
	(void)state;
	const char *bad[] = {"sqrt(-1)", "ln(0)", "pow(0,0)", "(1+", "<1>", "<1,2>.z", "undeclared_thing",
	                     "atan2(0,0)", "rand(5)", "\"a\" + 1"};
	diag_set_quiet(1);
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		bool ok;
		eval(bad[i], &ok);
		if (ok)
			fail_msg("%s was accepted", bad[i]);
	}
}

/* Division by zero warns and gives HUGE_VAL, as POV-Ray does. */
static void test_divide_by_zero(void **state)
{
	(void)state;
	bool ok;
	int w = diag_warning_count();
	double v = eval("1/0", &ok);
	assert_true(ok);
	assert_true(isinf(v) && v > 0);
	assert_int_equal(diag_warning_count(), w + 1);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_against_povray),
		cmocka_unit_test(test_rand_stream),
		cmocka_unit_test(test_errors),
		cmocka_unit_test(test_divide_by_zero),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
