/* func_compile.c: POV-Ray 3.7's function language -> stack programs.
 *
 * A function body is read from the token stream (so macros and #if work in
 * it, as in POV-Ray) into a small tree, folded where its operands are
 * constants, and emitted as geometry/function.h's instructions. The syntax
 * is POV-Ray's own, not the scene expressions': `|` below `&` below the
 * comparisons (all one level, exact, no 1e-10 tolerance) below `+ -` below
 * `* /`, one optional sign before an operand, no `!` and no `? :`. A name is
 * a parameter (x and u are one, y and v are one), else a declared float
 * (its value now: later #declares do not change the function), else a
 * declared function; anything else is an error at the name.
 *
 * Calls to other functions are compiled as calls to their programs, which
 * already exist: a function can only call what was declared before it, so
 * there is no recursion, and the nesting depth is known and bounded here.
 */
#include "lang/func_compile.h"
#include "lang/parse_api.h"
#include "lang/parse_spline.h"
#include "appearance/fn_pattern.h"
#include "appearance/pattern.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const double FN_PI = 3.14159265358979323846;

enum { MAX_TREE_DEPTH = 200, MAX_CODE = 1 << 20 };

typedef enum { N_K, N_VAR, N_BIN, N_NEG, N_ABS, N_SQR, N_MATH1, N_MATH2, N_SELECT,
               N_CALL, N_LOOP } NodeKind;

typedef struct Node {
	NodeKind kind;
	int op;                        /* N_BIN: FOP_*; N_MATH*: FM_*; N_LOOP: FOP_ADD/MUL */
	double k;                      /* N_K */
	int var;                       /* N_VAR; N_LOOP: its counter's slot */
	int nargs;
	struct Node **arg;
	const FnProg *fn;              /* N_CALL */
	bool exact_div;                /* N_BIN FOP_DIV by a constant that was a loop
	                                  counter: divide, do not multiply by 1/k */
	SrcLoc loc;
} Node;

typedef struct {
	const char *name;
	int len;
	int slot;
} Name;

typedef struct {
	Parse *p;
	const char *fname;
	Name param[FN_MAX_PARAMS];
	int nparams;
	int x_slot, y_slot, z_slot;    /* -1: not a parameter, reads 0 */
	Name local[FN_MAX_VARS];
	int nlocal, nslots, maxslots;
	int tree_depth;
	/* emitting */
	FnInstr *code;
	int n, cap, barrier;
	int sp, maxsp;
	const FnProg **callee;
	int ncallee, capcallee;
	int depth;
} Fc;

static Node *node(Fc *c, NodeKind k, SrcLoc at)
{
	Node *n = arena_alloc(&c->p->arena, sizeof *n);
	n->kind = k;
	n->loc = at;
	return n;
}

static Node *konst(Fc *c, double v, SrcLoc at)
{
	Node *n = node(c, N_K, at);
	n->k = v;
	return n;
}

static bool is_punct(const PTok *t, int ch) { return t->t.kind == TK_PUNCT && t->t.code == ch; }

static void expect(Parse *p, int ch, const char *ctx)
{
	PTok t = tok_next(p);
	if (!is_punct(&t, ch)) {
		char what[96];
		snprintf(what, sizeof what, "'%c' %s", ch, ctx);
		parse_expected(p, &t, what);
	}
}

static Node *parse_or(Fc *c);

/* ---- folding ---- */

static double fold_bin(int op, double a, double b)
{
	switch (op) {
	case FOP_ADD: return a + b;
	case FOP_SUB: return a - b;
	case FOP_MUL: return a * b;
	case FOP_DIV: return a / b;
	case FOP_LT: return a < b;
	case FOP_LE: return a <= b;
	case FOP_GT: return a > b;
	case FOP_GE: return a >= b;
	case FOP_EQ: return a == b;
	case FOP_NE: return a != b;
	case FOP_AND: return (a != 0) && (b != 0);
	case FOP_OR: return (a != 0) || (b != 0);
	case FOP_MIN: return b < a ? b : a;
	case FOP_MAX: return b > a ? b : a;
	}
	return 0;
}

static Node *binary(Fc *c, int op, Node *a, Node *b, SrcLoc at)
{
	if (op == FOP_DIV && b->kind == N_K && b->k == 0 && a->kind != N_K)
		diag_error(at, "division by zero in a function");
	if (a->kind == N_K && b->kind == N_K)
		return konst(c, fold_bin(op, a->k, b->k), at);
	Node *n = node(c, N_BIN, at);
	n->op = op;
	n->nargs = 2;
	n->arg = arena_alloc(&c->p->arena, 2 * sizeof *n->arg);
	n->arg[0] = a;
	n->arg[1] = b;
	return n;
}

/* ---- the tree ---- */

static const Name *find_name(const Name *tab, int n, const Token *t)
{
	for (int i = n - 1; i >= 0; i--)
		if (tab[i].len == t->len && memcmp(tab[i].name, t->text, (size_t)t->len) == 0)
			return &tab[i];
	return NULL;
}

static Node *var_node(Fc *c, int slot, SrcLoc at)
{
	if (slot < 0)
		return konst(c, 0, at);
	Node *n = node(c, N_VAR, at);
	n->var = slot;
	return n;
}

/* fn_args = "(" fn_or { "," fn_or } ")" ; */
static int call_args(Fc *c, Node ***out, const PTok *fn)
{
	Parse *p = c->p;
	expect(p, '(', "after a function name");
	Node *tmp[FN_MAX_PARAMS];
	int n = 0;
	for (;;) {
		if (n == FN_MAX_PARAMS)
			diag_error(tok_peek(p)->t.loc, "too many arguments for `%.*s` (at most %d)", fn->t.len,
			           fn->t.text, FN_MAX_PARAMS);
		tmp[n++] = parse_or(c);
		if (is_punct(tok_peek(p), ')'))
			break;
		expect(p, ',', "between function arguments");
	}
	tok_next(p);
	*out = arena_dup(&p->arena, tmp, (size_t)n * sizeof *tmp);
	return n;
}

static _Noreturn void arg_count(const PTok *fn, int given, const char *want)
{
	diag_error(fn->t.loc, "`%.*s` takes %s, found %d", fn->t.len, fn->t.text, want, given);
}

static void need_args(const PTok *fn, int given, int lo, int hi)
{
	if (given >= lo && given <= hi)
		return;
	char want[64];
	if (lo == hi)
		snprintf(want, sizeof want, "%d argument%s", lo, lo == 1 ? "" : "s");
	else if (hi > 1000)
		snprintf(want, sizeof want, "at least %d arguments", lo);
	else
		snprintf(want, sizeof want, "%d or %d arguments", lo, hi);
	arg_count(fn, given, want);
}

static int math1_of(int kw)
{
	switch (kw) {
	case KW_SIN: return FM_SIN;
	case KW_COS: return FM_COS;
	case KW_TAN: return FM_TAN;
	case KW_ASIN: return FM_ASIN;
	case KW_ACOS: return FM_ACOS;
	case KW_ATAN: return FM_ATAN;
	case KW_SINH: return FM_SINH;
	case KW_COSH: return FM_COSH;
	case KW_TANH: return FM_TANH;
	case KW_ASINH: return FM_ASINH;
	case KW_ACOSH: return FM_ACOSH;
	case KW_ATANH: return FM_ATANH;
	case KW_FLOOR: return FM_FLOOR;
	case KW_CEIL: return FM_CEIL;
	case KW_SQRT: return FM_SQRT;
	case KW_EXP: return FM_EXP;
	case KW_LN: return FM_LN;
	case KW_LOG: return FM_LOG;
	case KW_INT: return FM_INT;
	}
	return -1;
}

static int math2_of(int kw)
{
	switch (kw) {
	case KW_POW: return FM2_POW;
	case KW_ATAN2: return FM2_ATAN2;
	case KW_MOD: return FM2_MOD;
	case KW_DIV: return FM2_DIV;
	}
	return -1;
}

/* fn_loop = ( "sum" | "prod" ) "(" IDENT "," fn_or "," fn_or "," fn_or ")" ;
 * The name is a new local (the counter), seen by the last argument only. */
static Node *loop_call(Fc *c, const PTok *kw)
{
	Parse *p = c->p;
	expect(p, '(', "after a function name");
	PTok v = tok_next(p);
	if (v.t.kind != TK_IDENT && v.t.kind != TK_KEYWORD)
		parse_expected(p, &v, "the name of the counter");
	if (c->nlocal == FN_MAX_VARS || c->nparams + c->nslots + 3 > FN_MAX_VARS)
		diag_error(v.t.loc, "too many nested sum() and prod() in one function");
	expect(p, ',', "between function arguments");
	Node *from = parse_or(c);
	expect(p, ',', "between function arguments");
	Node *to = parse_or(c);
	expect(p, ',', "between function arguments");
	int slot = c->nparams + c->nslots;
	c->nslots += 3;
	if (c->nslots > c->maxslots)
		c->maxslots = c->nslots;
	c->local[c->nlocal++] = (Name){v.t.text, v.t.len, slot};
	Node *body = parse_or(c);
	c->nlocal--;
	c->nslots -= 3;
	PTok close = tok_next(p);
	if (!is_punct(&close, ')')) {
		if (is_punct(&close, ','))
			arg_count(kw, 5, "4 arguments");
		parse_expected(p, &close, "')' to close the arguments");
	}
	Node *n = node(c, N_LOOP, kw->t.loc);
	n->op = kw->t.code == KW_SUM ? FOP_ADD : FOP_MUL;
	n->var = slot;
	n->nargs = 3;
	n->arg = arena_alloc(&p->arena, 3 * sizeof *n->arg);
	n->arg[0] = from;
	n->arg[1] = to;
	n->arg[2] = body;
	return n;
}

/* fn_builtin = ( "sin" | "cos" | "tan" | "asin" | "acos" | "atan" | "sinh" | "cosh" | "tanh"
 *     | "asinh" | "acosh" | "atanh" | "floor" | "ceil" | "sqrt" | "exp" | "ln" | "log" | "int"
 *     | "abs" | "radians" | "degrees" | "pow" | "atan2" | "mod" | "div" | "min" | "max"
 *     | "select" ) fn_args | fn_loop ;
 * After the keyword; the argument counts are POV-Ray's. */
static Node *builtin_call(Fc *c, const PTok *kw)
{
	int code = kw->t.code;
	SrcLoc at = kw->t.loc;
	if (code == KW_SUM || code == KW_PROD)
		return loop_call(c, kw);
	Node **a;
	int n = call_args(c, &a, kw);
	int m1 = math1_of(code), m2 = math2_of(code);
	if (m1 >= 0) {
		need_args(kw, n, 1, 1);
		if (a[0]->kind == N_K)
			return konst(c, fn_math1(m1, a[0]->k), at);
		Node *r = node(c, N_MATH1, at);
		r->op = m1;
		r->nargs = 1;
		r->arg = a;
		return r;
	}
	if (m2 >= 0) {
		need_args(kw, n, 2, 2);
		if ((m2 == FM2_MOD || m2 == FM2_DIV) && a[1]->kind == N_K && a[1]->k == 0)
			diag_error(at, "division by zero in '%.*s'", kw->t.len, kw->t.text);
		if (a[0]->kind == N_K && a[1]->kind == N_K)
			return konst(c, fn_math2(m2, a[0]->k, a[1]->k), at);
		if (m2 == FM2_POW && a[1]->kind == N_K && a[1]->k == 2) {
			Node *r = node(c, N_SQR, at);
			r->nargs = 1;
			r->arg = a;
			return r;
		}
		Node *r = node(c, N_MATH2, at);
		r->op = m2;
		r->nargs = 2;
		r->arg = a;
		return r;
	}
	switch (code) {
	case KW_ABS: case KW_RADIANS: case KW_DEGREES: {
		need_args(kw, n, 1, 1);
		if (code == KW_RADIANS)
			return binary(c, FOP_MUL, a[0], konst(c, FN_PI / 180.0, at), at);
		if (code == KW_DEGREES)
			return binary(c, FOP_MUL, a[0], konst(c, 180.0 / FN_PI, at), at);
		if (a[0]->kind == N_K)
			return konst(c, fabs(a[0]->k), at);
		Node *r = node(c, N_ABS, at);
		r->nargs = 1;
		r->arg = a;
		return r;
	}
	case KW_MIN: case KW_MAX: {
		need_args(kw, n, 2, 1 << 20);
		Node *r = a[0];
		for (int i = 1; i < n; i++)
			r = binary(c, code == KW_MIN ? FOP_MIN : FOP_MAX, r, a[i], at);
		return r;
	}
	case KW_SELECT: {
		need_args(kw, n, 3, 4);
		if (a[0]->kind == N_K) {
			double s = a[0]->k;
			if (s < 0)
				return a[1];
			if (n == 3 || !(s > 0))
				return a[2];
			return a[3];
		}
		Node *r = node(c, N_SELECT, at);
		r->nargs = n;
		r->arg = a;
		return r;
	}
	}
	char buf[96];
	PTok t = *kw;
	(void)buf;
	parse_expected(c->p, &t, "an operand in a function");
}

static bool is_function_keyword(int code)
{
	if (math1_of(code) >= 0 || math2_of(code) >= 0)
		return true;
	switch (code) {
	case KW_ABS: case KW_RADIANS: case KW_DEGREES: case KW_MIN: case KW_MAX:
	case KW_SELECT: case KW_SUM: case KW_PROD:
		return true;
	}
	return false;
}

/* fn_user_call = IDENT fn_args [ "." component ] ;
 * A declared function, after its name; a vector function needs the member. */
static Node *user_call(Fc *c, const PTok *id, const FnProg *f)
{
	Node **a;
	int n = call_args(c, &a, id);
	if (n != f->nparams) {
		char want[48];
		snprintf(want, sizeof want, "%d argument%s", f->nparams, f->nparams == 1 ? "" : "s");
		arg_count(id, n, want);
	}
	Node *r = node(c, N_CALL, id->t.loc);
	r->fn = f;
	r->nargs = n;
	r->arg = a;
	r->var = -1;
	if (f->nret > 1) {
		/* a vector function gives one component: F(x, y, z).x */
		Parse *p = c->p;
		expect(p, '.', "and a component after a vector function");
		PTok m = tok_next(p);
		int idx = -1;
		if (m.t.kind == TK_KEYWORD)
			switch (m.t.code) {
			case KW_X: case KW_U: case KW_RED: idx = 0; break;
			case KW_Y: case KW_V: case KW_GREEN: idx = 1; break;
			case KW_Z: case KW_BLUE: idx = 2; break;
			case KW_T: case KW_FILTER: idx = 3; break;
			case KW_TRANSMIT: idx = 4; break;
			case KW_GRAY: idx = FN_COMP_GRAY; break;
			}
		if (idx < 0)
			parse_expected(p, &m, "a component name (x y z t u v red green blue filter transmit gray)");
		if (idx == FN_COMP_GRAY && f->nret < 3)
			diag_error(m.t.loc, "`%.*s` gives %d components; it has no .gray", id->t.len, id->t.text, f->nret);
		if (idx != FN_COMP_GRAY && idx >= f->nret)
			diag_error(m.t.loc, "`%.*s` gives %d components; it has no .%.*s", id->t.len, id->t.text,
			           f->nret, m.t.len, m.t.text);
		r->var = idx;
	}
	return r;
}

/* fn_operand = NUMBER | IDENT | fn_user_call | "x" | "y" | "z" | "u" | "v" | "pi" | "clock"
 *     | "(" fn_or ")" | fn_builtin ; */
static Node *operand(Fc *c)
{
	Parse *p = c->p;
	PTok t = tok_next(p);
	SrcLoc at = t.t.loc;
	switch (t.t.kind) {
	case TK_NUMBER:
		return konst(c, t.t.num, at);
	case TK_PUNCT:
		if (t.t.code == '(') {
			Node *n = parse_or(c);
			expect(p, ')', "to close the parenthesis");
			return n;
		}
		break;
	case TK_KEYWORD:
		switch (t.t.code) {
		case KW_X: case KW_U: return var_node(c, c->x_slot, at);
		case KW_Y: case KW_V: return var_node(c, c->y_slot, at);
		case KW_Z: return var_node(c, c->z_slot, at);
		case KW_PI: return konst(c, FN_PI, at);
		case KW_CLOCK:
			return konst(c, p->opt->clock_given ? p->opt->clock : p->opt->clock_initial, at);
		}
		if (is_function_keyword(t.t.code))
			return builtin_call(c, &t);
		if (t.t.code == KW_SQR)
			diag_error(at, "`sqr` is reserved but not a function in POV-Ray 3.7 (write x*x)");
		if (!kw_supported(t.t.code))
			parse_unsupported(p, &t.t);
		break;
	case TK_IDENT: {
		const Name *nm = find_name(c->local, c->nlocal, &t.t);
		if (!nm)
			nm = find_name(c->param, c->nparams, &t.t);
		if (nm)
			return var_node(c, nm->slot, at);
		if (!t.sym)
			diag_error(at, "`%.*s` is not a parameter of this function, nor a declared float or "
			           "function", t.t.len, t.t.text);
		Value *v = &t.sym->val;
		if (v->kind == VAL_LAZY)
			parse_ident_value(p, &t, VAL_FUNCTION);     /* reports it (or stays lazy) */
		if (v->kind == VAL_FLOAT)
			return konst(c, v->v[0], at);
		if (v->kind == VAL_FUNCTION)
			return user_call(c, &t, v->ptr);
		diag_error(at, "`%.*s` is %s %s; a function can use only parameters, floats and functions",
		           t.t.len, t.t.text, val_kind_article(v->kind), val_kind_name(v->kind));
	}
	default:
		break;
	}
	parse_expected(p, &t, "an operand in a function");
}

/* fn_unary = [ "+" | "-" ] fn_operand ; */
static Node *unary(Fc *c)
{
	Parse *p = c->p;
	const PTok *t = tok_peek(p);
	if (is_punct(t, '!'))
		diag_error(t->t.loc, "'!' is not allowed in a function (POV-Ray's functions have no logical not)");
	if (is_punct(t, '+') || is_punct(t, '-')) {
		PTok s = tok_next(p);
		Node *o = operand(c);
		if (s.t.code == '+')
			return o;
		if (o->kind == N_K)
			return konst(c, -o->k, s.t.loc);
		Node *n = node(c, N_NEG, s.t.loc);
		n->nargs = 1;
		n->arg = arena_alloc(&p->arena, sizeof *n->arg);
		n->arg[0] = o;
		return n;
	}
	return operand(c);
}

static int level_op(const PTok *t, int level)
{
	if (t->t.kind != TK_PUNCT)
		return -1;
	int ch = t->t.code;
	switch (level) {
	case 0: return ch == '|' ? FOP_OR : -1;
	case 1: return ch == '&' ? FOP_AND : -1;
	case 2:
		switch (ch) {
		case '<': return FOP_LT;
		case PUNCT_LE: return FOP_LE;
		case '>': return FOP_GT;
		case PUNCT_GE: return FOP_GE;
		case '=': return FOP_EQ;
		case PUNCT_NE: return FOP_NE;
		}
		return -1;
	case 3: return ch == '+' ? FOP_ADD : ch == '-' ? FOP_SUB : -1;
	case 4: return ch == '*' ? FOP_MUL : ch == '/' ? FOP_DIV : -1;
	}
	return -1;
}

/* fn_or = fn_and { "|" fn_and } ;
 * fn_and = fn_cmp { "&" fn_cmp } ;
 * fn_cmp = fn_add { ( "<" | "<=" | ">" | ">=" | "=" | "!=" ) fn_add } ;
 * fn_add = fn_mul { ( "+" | "-" ) fn_mul } ;
 * fn_mul = fn_unary { ( "*" | "/" ) fn_unary } ; */
static Node *level(Fc *c, int lv)
{
	if (lv == 5)
		return unary(c);
	Node *a = level(c, lv + 1);
	for (;;) {
		int op = level_op(tok_peek(c->p), lv);
		if (op < 0)
			return a;
		PTok o = tok_next(c->p);
		Node *b = level(c, lv + 1);
		a = binary(c, op, a, b, o.t.loc);
	}
}

static Node *parse_or(Fc *c)
{
	SrcLoc at = tok_peek(c->p)->t.loc;
	if (++c->tree_depth > MAX_TREE_DEPTH)
		diag_error(at, "function nested too deeply");
	diag_stack_check(at);
	Node *n = level(c, 0);
	c->tree_depth--;
	return n;
}

/* ---- emitting ---- */

static int emit(Fc *c, int op, int a, int b, double k)
{
	/* push-variable-then-constant-op pairs become one instruction, unless
	 * a jump lands between them */
	if (c->n > c->barrier && (op == FOP_ADDK || op == FOP_MULK) && c->code[c->n - 1].op == FOP_VAR) {
		FnInstr *last = &c->code[c->n - 1];
		last->op = op == FOP_ADDK ? FOP_VADDK : FOP_VMULK;
		last->k = k;
		return c->n - 1;
	}
	if (c->n == c->cap) {
		if (c->cap >= MAX_CODE)
			diag_error(c->p->prev->loc, "function too large to compile");
		int cap = c->cap ? c->cap * 2 : 64;
		FnInstr *nc = arena_alloc(&c->p->arena, (size_t)cap * sizeof *nc);
		if (c->n)
			memcpy(nc, c->code, (size_t)c->n * sizeof *nc);
		c->code = nc;
		c->cap = cap;
	}
	c->code[c->n] = (FnInstr){op, a, b, k};
	return c->n++;
}

/* Append without the pairing emit() does (copied code keeps its jumps). */
static void emit_raw(Fc *c, FnInstr in)
{
	emit(c, FOP_RET, 0, 0, 0);
	c->code[c->n - 1] = in;
}

static int label(Fc *c)
{
	c->barrier = c->n;
	return c->n;
}

static void push(Fc *c, int k, SrcLoc at)
{
	c->sp += k;
	if (c->sp > c->maxsp) {
		c->maxsp = c->sp;
		if (c->maxsp > FN_MAX_STACK)
			diag_error(at, "function too complex (it needs more than %d stack places)", FN_MAX_STACK);
	}
}

static int callee_index(Fc *c, const FnProg *f)
{
	for (int i = 0; i < c->ncallee; i++)
		if (c->callee[i] == f)
			return i;
	if (c->ncallee == c->capcallee) {
		int cap = c->capcallee ? c->capcallee * 2 : 8;
		const FnProg **nc = arena_alloc(&c->p->arena, (size_t)cap * sizeof *nc);
		if (c->ncallee)
			memcpy(nc, c->callee, (size_t)c->ncallee * sizeof *nc);
		c->callee = nc;
		c->capcallee = cap;
	}
	c->callee[c->ncallee] = f;
	return c->ncallee++;
}

static int callee_index(Fc *c, const FnProg *f);

/* A small function called with its arguments on the stack: copy its code
 * here, its variables moved to fresh slots of ours, so that the call costs
 * nothing. */
static bool inline_call(Fc *c, const Node *n)
{
	const FnProg *g = n->fn;
	enum { INLINE_MAX = 128 };
	if (g->native || g->nret != 1 || g->ninstr > INLINE_MAX ||
	    c->nparams + c->nslots + g->nvars > FN_MAX_VARS)
		return false;
	int base = c->nparams + c->nslots;
	c->nslots += g->nvars;
	if (c->nslots > c->maxslots)
		c->maxslots = c->nslots;
	for (int i = g->nparams - 1; i >= 0; i--)
		emit(c, FOP_STORE, base + i, 0, 0);
	c->sp -= g->nparams;
	int start = c->n;
	for (int i = 0; i < g->ninstr; i++) {
		FnInstr in = g->code[i];
		switch (in.op) {
		case FOP_RET: continue;       /* only its last instruction */
		case FOP_VAR: case FOP_STORE: case FOP_VADDK: case FOP_VMULK: in.a += base; break;
		case FOP_LOOP: in.a += base; in.b += start; break;
		case FOP_JMP: in.a += start; break;
		case FOP_SEL: in.a += start; in.b += start; break;
		case FOP_CALL: case FOP_CALLV: in.a = callee_index(c, g->callee[in.a]); break;
		}
		emit_raw(c, in);
	}
	label(c);
	push(c, g->maxstack, n->loc);
	c->sp -= g->maxstack - 1;
	c->nslots -= g->nvars;
	if (g->depth > c->depth)
		c->depth = g->depth;
	return true;
}

/* ---- unrolling ---- */

/* Unrolling a sum() or prod() with constant bounds: its body once per
 * counter value, the counter a constant in each copy (folded where it
 * meets other constants), the copies' values summed or multiplied in the
 * loop's order. Every operation is the one the loop would do at run time,
 * on the same values, so the results are the same to the bit; a division
 * by the counter stays a division (a constant divisor is otherwise
 * multiplied by its reciprocal). Only a loop whose body holds no loop is
 * unrolled, up to UNROLL_MAX rounds and UNROLL_NODES nodes in all, so a
 * counted round of a loop around it still bounds the work (FN_MAX_LOOP). */
enum { UNROLL_MAX = 8, UNROLL_NODES = 400 };

/* The nodes in n's tree; -1 if it holds a loop. */
static int tree_size(const Node *n)
{
	if (n->kind == N_LOOP)
		return -1;
	int size = 1;
	for (int i = 0; i < n->nargs; i++) {
		int s = tree_size(n->arg[i]);
		if (s < 0)
			return -1;
		size += s;
	}
	return size;
}

/* n with variable var read as the constant v, folded as the machine would
 * compute it (no diagnostics: a division by zero made here is what the
 * loop would have done at run time). */
static Node *subst(Fc *c, const Node *n, int var, double v)
{
	if (n->kind == N_K)
		return (Node *)n;
	if (n->kind == N_VAR)
		return n->var == var ? konst(c, v, n->loc) : (Node *)n;
	Node *m = node(c, n->kind, n->loc);
	*m = *n;
	if (n->nargs) {
		m->arg = arena_alloc(&c->p->arena, (size_t)n->nargs * sizeof *m->arg);
		for (int i = 0; i < n->nargs; i++)
			m->arg[i] = subst(c, n->arg[i], var, v);
	}
	Node *const *a = m->arg;
	switch (n->kind) {
	case N_BIN:
		if (a[0]->kind == N_K && a[1]->kind == N_K)
			return konst(c, fold_bin(n->op, a[0]->k, a[1]->k), n->loc);
		if (n->op == FOP_DIV && a[1]->kind == N_K && n->arg[1]->kind != N_K)
			m->exact_div = true;
		return m;
	case N_NEG: return a[0]->kind == N_K ? konst(c, -a[0]->k, n->loc) : m;
	case N_ABS: return a[0]->kind == N_K ? konst(c, fabs(a[0]->k), n->loc) : m;
	case N_SQR: return a[0]->kind == N_K ? konst(c, a[0]->k * a[0]->k, n->loc) : m;
	case N_MATH1: return a[0]->kind == N_K ? konst(c, fn_math1(n->op, a[0]->k), n->loc) : m;
	case N_MATH2:
		if (a[0]->kind == N_K && a[1]->kind == N_K)
			return konst(c, fn_math2(n->op, a[0]->k, a[1]->k), n->loc);
		return m;
	default:
		return m;
	}
}

static void gen(Fc *c, const Node *n);

static bool unroll(Fc *c, const Node *n)
{
	const Node *from = n->arg[0], *to = n->arg[1], *body = n->arg[2];
	if (from->kind != N_K || to->kind != N_K)
		return false;
	int size = tree_size(body);
	if (size < 0)
		return false;
	int rounds = 0;
	/* the counter's values, as the loop steps them */
	for (double i = from->k; !(i > to->k); i += 1.0)
		if (++rounds > UNROLL_MAX)
			return false;
	if (rounds * size > UNROLL_NODES)
		return false;
	double start = n->op == FOP_ADD ? 0.0 : 1.0;
	if (rounds == 0) {
		emit(c, FOP_K, 0, 0, start);
		push(c, 1, n->loc);
		return true;
	}
	/* the body's inlined calls take slots above the loop's three, as in
	 * the loop */
	int saved = c->nslots;
	if (c->nslots < n->var - c->nparams + 3)
		c->nslots = n->var - c->nparams + 3;
	if (c->nslots > c->maxslots)
		c->maxslots = c->nslots;
	double i = from->k;
	for (int r = 0; r < rounds; r++, i += 1.0) {
		gen(c, subst(c, body, n->var, i));
		if (r == 0) {
			/* the first round's value with the start value, as the loop
			 * does it (-0 + 0 is +0) */
			emit(c, n->op == FOP_ADD ? FOP_ADDK : FOP_MULK, 0, 0, start);
		} else {
			emit(c, n->op, 0, 0, 0);
			c->sp--;
		}
	}
	c->nslots = saved;
	return true;
}

static void gen(Fc *c, const Node *n)
{
	switch (n->kind) {
	case N_K:
		emit(c, FOP_K, 0, 0, n->k);
		push(c, 1, n->loc);
		return;
	case N_VAR:
		emit(c, FOP_VAR, n->var, 0, 0);
		push(c, 1, n->loc);
		return;
	case N_BIN: {
		const Node *a = n->arg[0], *b = n->arg[1];
		int op = n->op;
		if (b->kind == N_K && n->exact_div) {
			gen(c, a);
			emit(c, FOP_K, 0, 0, b->k);
			push(c, 1, n->loc);
			emit(c, FOP_DIV, 0, 0, 0);
			c->sp--;
			return;
		}
		if (b->kind == N_K && (op == FOP_ADD || op == FOP_SUB || op == FOP_MUL || op == FOP_DIV)) {
			gen(c, a);
			if (op == FOP_ADD || op == FOP_SUB)
				emit(c, FOP_ADDK, 0, 0, op == FOP_ADD ? b->k : -b->k);
			else
				emit(c, FOP_MULK, 0, 0, op == FOP_MUL ? b->k : 1.0 / b->k);
			return;
		}
		if (a->kind == N_K && (op == FOP_ADD || op == FOP_MUL || op == FOP_SUB || op == FOP_DIV)) {
			gen(c, b);
			int kop = op == FOP_ADD ? FOP_ADDK : op == FOP_MUL ? FOP_MULK : op == FOP_SUB ? FOP_KSUB : FOP_KDIV;
			emit(c, kop, 0, 0, a->k);
			return;
		}
		gen(c, a);
		gen(c, b);
		emit(c, op, 0, 0, 0);
		c->sp--;
		return;
	}
	case N_NEG: case N_ABS: case N_SQR: case N_MATH1: {
		gen(c, n->arg[0]);
		int op = n->kind == N_NEG ? FOP_NEG : n->kind == N_ABS ? FOP_ABS : n->kind == N_SQR ? FOP_SQR : FOP_MATH1;
		if (op == FOP_MATH1)
			switch (n->op) {
			case FM_SIN: op = FOP_SIN; break;
			case FM_COS: op = FOP_COS; break;
			case FM_SQRT: op = FOP_SQRT; break;
			case FM_EXP: op = FOP_EXP; break;
			}
		emit(c, op, n->op, 0, 0);
		return;
	}
	case N_MATH2:
		gen(c, n->arg[0]);
		gen(c, n->arg[1]);
		emit(c, FOP_MATH2, n->op, 0, 0);
		c->sp--;
		return;
	case N_SELECT: {
		/* c; SEL -> less, greater; [equal]; JMP end; less: ...; JMP end; greater: ... */
		gen(c, n->arg[0]);
		c->sp--;
		int sel = emit(c, FOP_SEL, 0, 0, 0);
		int base = c->sp;
		gen(c, n->arg[2]);                       /* c = 0 (and c > 0 with three arguments) */
		int j1 = emit(c, FOP_JMP, 0, 0, 0);
		c->sp = base;
		c->code[sel].a = label(c);
		gen(c, n->arg[1]);                       /* c < 0 */
		int j2 = -1;
		if (n->nargs == 4) {
			j2 = emit(c, FOP_JMP, 0, 0, 0);
			c->sp = base;
			c->code[sel].b = label(c);
			gen(c, n->arg[3]);               /* c > 0 */
		} else {
			c->code[sel].b = sel + 1;
		}
		int end = label(c);
		c->code[j1].a = end;
		if (j2 >= 0)
			c->code[j2].a = end;
		return;
	}
	case N_CALL: {
		for (int i = 0; i < n->nargs; i++)
			gen(c, n->arg[i]);
		if (n->var < 0 && inline_call(c, n))
			return;
		if (n->fn->depth + 1 > c->depth)
			c->depth = n->fn->depth + 1;
		if (c->depth > FN_MAX_CALL_DEPTH)
			diag_error(n->loc, "functions call each other more than %d deep", FN_MAX_CALL_DEPTH);
		if (n->var >= 0)
			emit(c, FOP_CALLV, callee_index(c, n->fn), n->nargs, n->var);
		else
			emit(c, FOP_CALL, callee_index(c, n->fn), n->nargs, 0);
		c->sp -= n->nargs - 1;
		return;
	}
	case N_LOOP: {
		if (unroll(c, n))
			return;
		int s = n->var;
		gen(c, n->arg[0]);
		emit(c, FOP_STORE, s, 0, 0);
		c->sp--;
		gen(c, n->arg[1]);
		emit(c, FOP_STORE, s + 1, 0, 0);
		c->sp--;
		emit(c, FOP_K, 0, 0, n->op == FOP_ADD ? 0.0 : 1.0);
		emit(c, FOP_STORE, s + 2, 0, 0);
		int top = label(c);
		int test = emit(c, FOP_LOOP, s, 0, 0);
		/* the body's inlined calls take slots above this loop's three */
		int saved = c->nslots;
		if (c->nslots < s - c->nparams + 3)
			c->nslots = s - c->nparams + 3;
		if (c->nslots > c->maxslots)
			c->maxslots = c->nslots;
		gen(c, n->arg[2]);
		c->nslots = saved;
		emit(c, FOP_VAR, s + 2, 0, 0);
		push(c, 1, n->loc);
		emit(c, n->op, 0, 0, 0);
		c->sp -= 2;
		emit(c, FOP_STORE, s + 2, 0, 0);
		emit(c, FOP_VAR, s, 0, 0);
		emit(c, FOP_ADDK, 0, 0, 1.0);
		emit(c, FOP_STORE, s, 0, 0);
		emit(c, FOP_JMP, top, 0, 0);
		c->code[test].b = label(c);
		emit(c, FOP_VAR, s + 2, 0, 0);
		push(c, 1, n->loc);
		return;
	}
	}
}

/* ---- declarations ---- */

static void set_xyz(Fc *c, const Name *nm)
{
	if (nm->len != 1)
		return;
	switch (nm->name[0]) {
	case 'x': case 'u': c->x_slot = nm->slot; break;
	case 'y': case 'v': c->y_slot = nm->slot; break;
	case 'z': c->z_slot = nm->slot; break;
	}
}

/* fn_params = "(" fn_param { [","] fn_param } ")" ;
 * fn_param = IDENT | "x" | "y" | "z" | "u" | "v" ; */
static void parse_params(Fc *c)
{
	Parse *p = c->p;
	tok_next(p);
	for (;;) {
		PTok t = tok_next(p);
		bool kw_ok = t.t.kind == TK_KEYWORD && (t.t.code == KW_X || t.t.code == KW_Y || t.t.code == KW_Z ||
		                                        t.t.code == KW_U || t.t.code == KW_V);
		if (t.t.kind != TK_IDENT && !kw_ok)
			parse_expected(p, &t, "a parameter name");
		if (c->nparams == FN_MAX_PARAMS)
			diag_error(t.t.loc, "a function has at most %d parameters", FN_MAX_PARAMS);
		Name nm = {t.t.text, t.t.len, c->nparams};
		c->param[c->nparams++] = nm;
		set_xyz(c, &nm);
		if (is_punct(tok_peek(p), ','))
			tok_next(p);
		if (is_punct(tok_peek(p), ')'))
			break;
	}
	tok_next(p);
}

static FnProg *native_prog(Fc *c, int n, const PTok *at)
{
	int np;
	FnNative fn = fn_internal(n, &np);
	if (!fn && (fn = fnpat_internal(n, &np)) != NULL)
		c->p->uses_noise = true;
	if (!fn) {
		/* an internal function snell lacks: a #declare of it stays lazy */
		Token t = at->t;
		parse_unsupported(c->p, &t);
	}
	FnProg *f = arena_alloc(&c->p->scene->arena, sizeof *f);
	f->nparams = f->nvars = np;
	f->nret = 1;
	f->depth = 1;
	f->native = fn;
	f->native4 = fnpat_internal4(n);
	size_t state = fnpat_state_size(n);
	if (state)
		f->data = arena_alloc(&c->p->scene->arena, state);
	f->ninstr = 1;
	f->code = arena_alloc(&c->p->scene->arena, sizeof *f->code);
	f->code[0].op = FOP_NATIVE;
	return f;
}

/* How deep the functions a pigment's patterns call nest (0: none). */
static int pigment_depth(const Pigment *pg, int guard)
{
	if (!pg || guard > 1000)
		return 0;
	int d = pg->kind == PAT_FUNCTION && pg->fn ? pg->fn->depth : 0;
	for (int i = 0; i < pg->nmap; i++) {
		int e = pigment_depth(pg->map[i].pigment, guard + 1);
		if (e > d)
			d = e;
	}
	return d;
}

/* fn_pigment = ( "pigment" | "pattern" ) pigment_body ;
 * After the keyword: a pigment (a colour, 5 components) or a pattern (its
 * value) of the point, as POV-Ray's f_pigment and f_pattern. Both start
 * from a black pigment, whatever #default says. */
static FnProg *pigment_function(Parse *p, const PTok *kw)
{
	Pigment *base = scene_new_pigment(p->scene);
	const Pigment *pg = parse_pigment(p, base);
	parse_refuse_uv(pg, NULL, kw->t.loc, "a pigment function");
	p->uses_noise = true;
	FnProg *f = arena_alloc(&p->scene->arena, sizeof *f);
	f->nparams = f->nvars = 3;
	f->depth = pigment_depth(pg, 0) + 1;
	if (f->depth > FN_MAX_CALL_DEPTH)
		diag_error(kw->t.loc, "functions call each other more than %d deep", FN_MAX_CALL_DEPTH);
	f->data = pg;
	f->ninstr = 1;
	f->code = arena_alloc(&p->scene->arena, sizeof *f->code);
	f->code[0].op = FOP_NATIVE;
	if (kw->t.code == KW_PIGMENT) {
		f->nret = 5;
		f->vnative = fnpat_pigment;
	} else {
		f->nret = 1;
		f->native = fnpat_pattern;
		f->native4 = fnpat_pattern4;
	}
	return f;
}

/* fn_decl = "function" [ fn_params ] "{" ( "internal" "(" NUMBER ")"
 *     | "transform" transform_body | fn_pigment | fn_or ) "}" ; */
static const FnProg *parse_function(Parse *p, const PTok *kw, const char *name, bool params)
{
	Fc c = {0};
	c.p = p;
	c.fname = name;
	c.x_slot = c.y_slot = c.z_slot = -1;
	bool user_params = params && is_punct(tok_peek(p), '(');
	if (user_params)
		parse_params(&c);
	if (c.nparams == 0) {
		c.nparams = 3;
		c.param[0] = (Name){"x", 1, 0};
		c.param[1] = (Name){"y", 1, 1};
		c.param[2] = (Name){"z", 1, 2};
		c.x_slot = 0, c.y_slot = 1, c.z_slot = 2;
	}
	PTok open = parse_open_block(p, kw);
	(void)open;
	const PTok *t = tok_peek(p);
	if (t->t.kind == TK_KEYWORD && t->t.code == KW_INTERNAL) {
		PTok ik = tok_next(p);
		expect(p, '(', "after `internal`");
		PTok num = tok_next(p);
		if (num.t.kind != TK_NUMBER)
			parse_expected(p, &num, "the number of an internal function");
		expect(p, ')', "to close `internal(`");
		parse_close_block(p, kw);
		int n = expr_to_int(num.t.num);
		int np;
		if (n < 0 || n != num.t.num || (!fn_internal(n, &np) && n > 78))
			diag_error(num.t.loc, "function 'internal(%.15g)' does not exist", num.t.num);
		FnProg *f = native_prog(&c, n, &ik);
		f->name = name;
		return f;
	}
	if (!params && t->t.kind == TK_KEYWORD &&
	    (t->t.code == KW_PIGMENT || t->t.code == KW_PATTERN || t->t.code == KW_TRANSFORM ||
	     t->t.code == KW_SPLINE))
		/* POV-Ray's Parse_Function takes only an expression here */
		diag_error(t->t.loc, "expected an operand in a function, found `%s` (a %s function is "
		           "declared first, then called: F(x, y, z))", kw_name(t->t.code), kw_name(t->t.code));
	if (t->t.kind == TK_KEYWORD && t->t.code == KW_TRANSFORM) {
		PTok tk = tok_next(p);
		if (user_params)
			diag_error(tk.t.loc, "a transform function takes no parameter list");
		Transform *xf = arena_alloc(&p->scene->arena, sizeof *xf);
		if (tok_peek(p)->t.kind == TK_IDENT) {
			parse_transform_block(p, xf);
		} else {
			parse_open_block(p, &tk);
			parse_transform_block(p, xf);
			parse_close_block(p, &tk);
		}
		parse_close_block(p, kw);
		FnProg *f = arena_alloc(&p->scene->arena, sizeof *f);
		f->name = name;
		f->nparams = f->nvars = 3;
		f->nret = 3;
		f->depth = 1;
		f->xform = &xf->fwd;
		return f;
	}
	if (t->t.kind == TK_KEYWORD && (t->t.code == KW_PIGMENT || t->t.code == KW_PATTERN)) {
		PTok pk = tok_next(p);
		if (user_params)
			diag_error(pk.t.loc, "a %s function takes no parameter list", kw_name(pk.t.code));
		FnProg *f = pigment_function(p, &pk);
		parse_close_block(p, kw);
		f->name = name;
		return f;
	}
	if (t->t.kind == TK_KEYWORD && t->t.code == KW_SPLINE) {
		PTok sk = tok_next(p);
		if (user_params)
			diag_error(sk.t.loc, "a spline function takes no parameter list");
		const Spline *s = parse_spline(p, &sk);
		parse_close_block(p, kw);
		FnProg *f = arena_alloc(&p->scene->arena, sizeof *f);
		f->name = name;
		f->nparams = f->nvars = 1;
		f->nret = s->terms;
		f->depth = 1;
		f->vnative = spline_fn;
		f->data = s;
		f->ninstr = 1;
		f->code = arena_alloc(&p->scene->arena, sizeof *f->code);
		f->code[0].op = FOP_NATIVE;
		return f;
	}
	if (t->t.kind == TK_STRING) {
		Token u = t->t;
		diag_error(u.loc, "a function body written as a string is not supported yet");
	}
	Node *body = parse_or(&c);
	const PTok *end = tok_peek(p);
	if (!is_punct(end, '}')) {
		PTok e = *end;
		if (e.t.kind == TK_PUNCT && (e.t.code == '?' || e.t.code == '!'))
			diag_error(e.t.loc, "'%c' is not allowed in a function", e.t.code);
		if (e.t.kind == TK_PUNCT && e.t.code == '^')
			diag_error(e.t.loc, "'^' is not an operator in POV-Ray 3.7's functions; use pow()");
		parse_expected(p, &e, "an operator or '}' to end the function");
	}
	parse_close_block(p, kw);
	c.sp = 0;
	c.depth = 1;
	gen(&c, body);
	emit(&c, FOP_RET, 0, 0, 0);

	Arena *sa = &p->scene->arena;
	FnProg *f = arena_alloc(sa, sizeof *f);
	f->name = name;
	f->nret = 1;
	f->nparams = c.nparams;
	f->nvars = c.nparams + c.maxslots;
	f->depth = c.depth;
	f->maxstack = c.maxsp;
	f->ninstr = c.n;
	f->code = arena_dup(sa, c.code, (size_t)c.n * sizeof *c.code);
	if (c.ncallee)
		f->callee = arena_dup(sa, c.callee, (size_t)c.ncallee * sizeof *c.callee);
	fn_lower(f, sa);
	return f;
}

const FnProg *fnc_parse(Parse *p, const PTok *kw, const char *name)
{
	return parse_function(p, kw, name, true);
}

const FnProg *fnc_parse_xyz(Parse *p, const PTok *kw)
{
	return parse_function(p, kw, NULL, false);
}

/* fn_call = IDENT "(" add { [","] add } ")" ;
 * Exactly as many arguments as the function has parameters, each a float
 * read as POV-Ray's Parse_Float reads it (a comparison needs parentheses). */
void fnc_call(Parse *p, const PTok *id, const FnProg *f, Value *out)
{
	double args[FN_MAX_PARAMS];
	PTok open = tok_next(p);
	if (!is_punct(&open, '('))
		parse_expected(p, &open, "'(' to call the function");
	for (int i = 0; i < f->nparams; i++) {
		if (i > 0 && is_punct(tok_peek(p), ','))
			tok_next(p);
		SrcLoc at = tok_peek(p)->t.loc;
		if (is_punct(tok_peek(p), ')'))
			diag_error(at, "`%.*s` takes %d argument%s, found %d", id->t.len, id->t.text, f->nparams,
			           f->nparams == 1 ? "" : "s", i);
		Value v;
		expr_add(p, &v);
		if (v.kind != VAL_FLOAT)
			diag_error(at, "a function argument must be a float, found %s %s", val_kind_article(v.kind),
			           val_kind_name(v.kind));
		args[i] = v.v[0];
	}
	PTok close = tok_next(p);
	if (!is_punct(&close, ')')) {
		if (is_punct(&close, ','))
			diag_error(close.t.loc, "`%.*s` takes %d argument%s, found more", id->t.len, id->t.text,
			           f->nparams, f->nparams == 1 ? "" : "s");
		parse_expected(p, &close, "')' to close the function call");
	}
	memset(out, 0, sizeof *out);
	/* a pattern evaluated while parsing needs the noise tables now */
	if (p->uses_noise)
		pattern_set_globals(p->scene->settings.noise_generator, p->scene->settings.number_of_waves);
	if (f->nret > 1) {
		fn_eval_vec(f, args, out->v);
		out->kind = VAL_VECTOR;
		out->n = f->nret;
		return;
	}
	double r = fn_eval(f, args);
	if (fn_loop_overrun())
		diag_error(id->t.loc, "a sum() or prod() in `%.*s` ran more than %ld rounds", id->t.len, id->t.text,
		           FN_MAX_LOOP);
	out->kind = VAL_FLOAT;
	out->n = 1;
	out->v[0] = r;
}
