/* fn_lower.c: a compiled function's stack code -> the register form that
 * function.c runs (function.h's FnRInstr).
 *
 * The stack code is walked once with the stack kept symbolically: each
 * place holds the frame slot its value is in, or a constant. A push of a
 * variable or a constant emits nothing, an operation reads its operands
 * where they are (a constant goes into the instruction) and writes the
 * temporary of its place, so only the operations become instructions.
 * On top of that:
 *  - a store of a variable or a constant into a slot (the arguments of an
 *    inlined call) emits nothing either: the slot is an alias of where the
 *    value is, until that is overwritten or control flow joins;
 *  - a store of a computed value retargets the instruction that computed
 *    it, when nothing since has read or written the slot stored to;
 *  - a multiplication followed by the addition or subtraction that takes
 *    its product becomes one multiply-add instruction (still two roundings,
 *    so every result is the same bit for bit as the stack form's);
 *  - a call whose arguments start with variables in consecutive slots
 *    (x, y, z) passes them in place, the other arguments after them.
 * At a jump, a jump target or a call every place and alias is written out
 * to its own slot, so all paths into a label agree on where things are.
 * Each temporary is read once, by the operation that pops its place, which
 * is what makes the retargeting and the fusing safe. Code not shaped as the
 * compiler makes it, or too big for the frame, keeps its stack form.
 */
#include "geometry/function.h"

#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#ifdef FN_LOWER_DUMP
#include <stdio.h>
#endif

typedef struct {
	const FnProg *f;
	int tbase;                     /* the first temporary's slot */
	double *kpool;                 /* constants met, one per stack instruction at most */
	int nk;
	int st[FN_MAX_STACK + 2];      /* each stack place: its slot, or ~i for kpool[i] */
	int sp;                        /* places in use */
	int alias[FN_MAX_VARS];        /* where variable i's value is (a slot or ~i) */
	FnRInstr *out;
	int *target;                   /* per instruction: its source jump target (-1) */
	int n, cap;
	int last;                      /* the instruction fusing may rewrite (-1: none) */
	int prod[FN_MAX_STACK + 2];    /* the instruction that wrote each place's temporary (-1) */
	int barrier;                   /* no instruction before this one is rewritten */
	bool fail;
	FnRInstr spare;                /* written instead when out is full */
} Lw;

static bool is_k(int r) { return r < 0; }
static double kval(const Lw *w, int r) { return w->kpool[~r]; }
static bool is_temp(const Lw *w, int r) { return r >= w->tbase; }

static FnRInstr *emit(Lw *w, int op, int d, int a, int b)
{
	if (w->n == w->cap) {
		w->fail = true;
		return &w->spare;
	}
	FnRInstr *in = &w->out[w->n];
	*in = (FnRInstr){.op = (unsigned short)op, .d = (unsigned short)d, .a = (unsigned short)a,
	                 .b = (unsigned short)b};
	w->target[w->n] = -1;
	w->last = w->n++;
	return in;
}

static FnRInstr *emitk(Lw *w, int op, int d, int a, double k)
{
	FnRInstr *in = emit(w, op, d, a, 0);
	in->k = k;
	return in;
}

static int konst(Lw *w, double k)
{
	for (int i = w->nk - 1; i >= 0 && i >= w->nk - 64; i--)
		if (memcmp(&w->kpool[i], &k, sizeof k) == 0)
			return ~i;
	w->kpool[w->nk] = k;
	return ~w->nk++;
}

/* r as a slot: a constant is loaded into temporary t first. */
static int in_slot(Lw *w, int r, int t)
{
	if (!is_k(r))
		return r;
	emitk(w, FR_LDK, t, 0, kval(w, r));
	return t;
}

/* Put stack place i into its own temporary. */
static void place(Lw *w, int i)
{
	int t = w->tbase + i;
	if (is_k(w->st[i]))
		emitk(w, FR_LDK, t, 0, kval(w, w->st[i]));
	else if (w->st[i] != t)
		emit(w, FR_MOV, t, w->st[i], 0);
	w->st[i] = t;
	w->prod[i] = -1;
}

/* Write every place and alias out (before a jump, a label, a call). */
static void flush(Lw *w)
{
	for (int i = 0; i < w->sp; i++)
		place(w, i);
	for (int v = 0; v < w->f->nvars; v++)
		if (w->alias[v] != v) {
			if (is_k(w->alias[v]))
				emitk(w, FR_LDK, v, 0, kval(w, w->alias[v]));
			else
				emit(w, FR_MOV, v, w->alias[v], 0);
			w->alias[v] = v;
		}
	w->last = -1;
	w->barrier = w->n;
}

/* Variable v is about to change: what still reads its old value copies it. */
static void before_store(Lw *w, int v)
{
	for (int i = 0; i < w->sp; i++)
		if (w->st[i] == v)
			place(w, i);
	for (int u = 0; u < w->f->nvars; u++)
		if (w->alias[u] == v && u != v) {
			emit(w, FR_MOV, u, v, 0);
			w->alias[u] = u;
		}
}

static int pop(Lw *w) { return w->st[--w->sp]; }

/* The slot of the place an operation's result goes to. */
static int dest(Lw *w) { return w->tbase + w->sp; }

static bool writes_only_d(int op)
{
	return op != FR_CALL && op != FR_CALLV && op != FR_JMP && op != FR_SEL && op != FR_LOOP && op != FR_RET;
}

static void push(Lw *w, int r)
{
	int j = w->n - 1;
	w->prod[w->sp] = is_temp(w, r) && j >= w->barrier && w->out[j].d == r && writes_only_d(w->out[j].op) ? j : -1;
	w->st[w->sp++] = r;
}

/* Does instruction j read or write slot v? */
static bool touches(const FnRInstr *in, int v)
{
	if (in->d == v || in->a == v || in->b == v)
		return true;
	return (in->op == FR_MADD || in->op == FR_MSUB || in->op == FR_NMADD) && in->c == v;
}

static void unary(Lw *w, int op, int which)
{
	int d = dest(w) - 1;
	int s = in_slot(w, pop(w), d);
	emit(w, op, d, s, which);
	push(w, d);
}

/* The previous instruction multiplied into temporary t, which op (add or
 * subtract, t on the left if left) takes with x: make them one. */
static bool fuse(Lw *w, int op, bool left, int x, int d)
{
	FnRInstr *l = &w->out[w->last];
	bool mk = l->op == FR_MULK;
	if (is_k(x)) {
		if (mk)
			return false;
		double k = kval(w, x);
		if (op == FR_ADD || left) {
			l->op = FR_MADDK;           /* p*q + k, p*q - k = p*q + -k */
			l->k = op == FR_ADD ? k : -k;
		} else {
			l->op = FR_NMADDK;          /* k - p*q */
			l->k = k;
		}
	} else if (mk) {
		l->op = op == FR_ADD ? FR_MKADD : left ? FR_MKSUB : FR_NMKADD;
		l->b = (unsigned short)x;
	} else {
		l->op = op == FR_ADD ? FR_MADD : left ? FR_MSUB : FR_NMADD;
		l->c = x;
	}
	l->d = (unsigned short)d;
	w->last = -1;
	return true;
}

/* a op b into the place of a (both already popped). */
static void binary(Lw *w, int op, int a, int b)
{
	int d = dest(w);
	if ((op == FR_ADD || op == FR_SUB) && w->last >= 0 && a != b) {
		const FnRInstr *l = &w->out[w->last];
		if ((l->op == FR_MUL || l->op == FR_MULK) && is_temp(w, l->d)) {
			if (l->d == a && fuse(w, op, true, b, d)) {
				push(w, d);
				return;
			}
			if (l->d == b && fuse(w, op, false, a, d)) {
				push(w, d);
				return;
			}
		}
	}
	switch (op) {
	case FR_ADD: case FR_MUL: {
		int kop = op == FR_ADD ? FR_ADDK : FR_MULK;
		if (is_k(b)) {
			emitk(w, kop, d, in_slot(w, a, d), kval(w, b));
			push(w, d);
			return;
		}
		if (is_k(a)) {
			emitk(w, kop, d, b, kval(w, a));
			push(w, d);
			return;
		}
		break;
	}
	case FR_SUB:
		if (is_k(b)) {
			/* a - k is a + -k exactly */
			emitk(w, FR_ADDK, d, in_slot(w, a, d), -kval(w, b));
			push(w, d);
			return;
		}
		if (is_k(a)) {
			emitk(w, FR_KSUB, d, b, kval(w, a));
			push(w, d);
			return;
		}
		break;
	case FR_DIV:
		if (is_k(b)) {
			emitk(w, FR_DIVK, d, in_slot(w, a, d), kval(w, b));
			push(w, d);
			return;
		}
		if (is_k(a)) {
			emitk(w, FR_KDIV, d, b, kval(w, a));
			push(w, d);
			return;
		}
		break;
	}
	int ra = in_slot(w, a, d), rb = in_slot(w, b, d + 1);
	emit(w, op, d, ra, rb);
	push(w, d);
}

static int fr_of(int fop)
{
	switch (fop) {
	case FOP_ADD: return FR_ADD;
	case FOP_SUB: return FR_SUB;
	case FOP_MUL: return FR_MUL;
	case FOP_DIV: return FR_DIV;
	case FOP_LT: return FR_LT;
	case FOP_LE: return FR_LE;
	case FOP_GT: return FR_GT;
	case FOP_GE: return FR_GE;
	case FOP_EQ: return FR_EQ;
	case FOP_NE: return FR_NE;
	case FOP_AND: return FR_AND;
	case FOP_OR: return FR_OR;
	case FOP_MIN: return FR_MIN;
	case FOP_MAX: return FR_MAX;
	case FOP_NEG: return FR_NEG;
	case FOP_ABS: return FR_ABS;
	case FOP_SIN: return FR_SIN;
	case FOP_COS: return FR_COS;
	case FOP_SQRT: return FR_SQRT;
	case FOP_EXP: return FR_EXP;
	}
	return -1;
}

static void lower(Lw *w, int *newpc, const int *depth_at, const bool *is_target)
{
	const FnProg *f = w->f;
	const FnInstr *code = f->code;
	bool reachable = true;
	for (int pc = 0; pc < f->ninstr && !w->fail; pc++) {
		const FnInstr *in = &code[pc];
		if (is_target[pc]) {
			if (reachable)
				flush(w);
			else
				w->sp = depth_at[pc];
			for (int i = 0; i < w->sp; i++)
				w->st[i] = w->tbase + i;
			w->last = -1;
			w->barrier = w->n;
		}
		newpc[pc] = w->n;
		reachable = true;
		switch (in->op) {
		case FOP_K:
			push(w, konst(w, in->k));
			break;
		case FOP_VAR:
			push(w, w->alias[in->a]);
			break;
		case FOP_VADDK: case FOP_VMULK: {
			int k = konst(w, in->k);
			binary(w, in->op == FOP_VADDK ? FR_ADD : FR_MUL, w->alias[in->a], k);
			break;
		}
		case FOP_STORE: {
			int v = in->a;
			int s = pop(w);
			before_store(w, v);
			w->alias[v] = v;
			if (!is_temp(w, s)) {
				w->alias[v] = s;             /* a constant or another variable */
				break;
			}
			/* the instruction that computed s writes v instead, if
			 * nothing after it reads or writes v */
			int j = w->prod[w->sp];
			bool free = j >= w->barrier && j < w->n && w->out[j].d == s;
			for (int i = j + 1; free && i < w->n; i++)
				free = !touches(&w->out[i], v);
			if (free)
				w->out[j].d = (unsigned short)v;
			else
				emit(w, FR_MOV, v, s, 0);
			w->last = -1;
			break;
		}
		case FOP_ADD: case FOP_SUB: case FOP_MUL: case FOP_DIV:
		case FOP_LT: case FOP_LE: case FOP_GT: case FOP_GE: case FOP_EQ: case FOP_NE:
		case FOP_AND: case FOP_OR: case FOP_MIN: case FOP_MAX: {
			int b = pop(w), a = pop(w);
			binary(w, fr_of(in->op), a, b);
			break;
		}
		case FOP_ADDK: case FOP_MULK: {
			int k = konst(w, in->k);
			binary(w, in->op == FOP_ADDK ? FR_ADD : FR_MUL, pop(w), k);
			break;
		}
		case FOP_KSUB: case FOP_KDIV: {
			int k = konst(w, in->k);
			binary(w, in->op == FOP_KSUB ? FR_SUB : FR_DIV, k, pop(w));
			break;
		}
		case FOP_SQR: {
			int d = dest(w) - 1;
			int s = in_slot(w, pop(w), d);
			binary(w, FR_MUL, s, s);
			break;
		}
		case FOP_NEG: case FOP_ABS: case FOP_SIN: case FOP_COS: case FOP_SQRT: case FOP_EXP:
			unary(w, fr_of(in->op), 0);
			break;
		case FOP_MATH1:
			unary(w, FR_MATH1, in->a);
			break;
		case FOP_MATH2: {
			int b = pop(w), a = pop(w);
			int d = dest(w);
			int ra = in_slot(w, a, d), rb = in_slot(w, b, d + 1);
			emit(w, FR_MATH2, d, ra, rb)->e = in->a;
			push(w, d);
			break;
		}
		case FOP_JMP:
			flush(w);
			emit(w, FR_JMP, 0, 0, 0);
			w->target[w->n - 1] = in->a;
			w->last = -1;
			reachable = false;
			break;
		case FOP_SEL: {
			/* the condition stays where it is: a flush writes only the
			 * places below it and the variables' own slots */
			int s = in_slot(w, pop(w), dest(w));
			flush(w);
			FnRInstr *j = emit(w, FR_SEL, 0, s, 0);
			w->target[w->n - 1] = in->a;
			j->e = in->b;                 /* remapped with the target below */
			w->last = -1;
			break;
		}
		case FOP_LOOP:
			flush(w);
			emit(w, FR_LOOP, 0, in->a, 0);
			w->target[w->n - 1] = in->b;
			w->last = -1;
			break;
		case FOP_CALL: case FOP_CALLV: {
			int nargs = in->b;
			/* a callee reads its arguments from consecutive slots: where
			 * they start with variables in a row up to the first
			 * temporary (x, y, z of a function of x, y, z), the rest go
			 * to the temporaries after them, if those are free */
			int p = w->sp - nargs, m = 0, s0 = nargs ? w->st[p] : -1;
			if (s0 >= 0 && !is_temp(w, s0))
				while (m < nargs && w->st[p + m] == s0 + m && s0 + m < w->tbase)
					m++;
			bool run = m > 0 && (m == nargs || s0 + m == w->tbase);
			for (int j = 0; run && m < nargs && j < nargs - m; j++)
				run = j >= w->sp || w->st[j] != w->tbase + j;
			int base;
			if (run) {
				for (int i = m; i < nargs; i++) {
					int t = w->tbase + i - m, r = w->st[p + i];
					if (is_k(r))
						emitk(w, FR_LDK, t, 0, kval(w, r));
					else if (r != t)
						emit(w, FR_MOV, t, r, 0);
				}
				base = s0;
			} else {
				for (int i = p; i < w->sp; i++)
					place(w, i);
				base = w->tbase + p;
			}
			w->sp -= nargs;
			int d = dest(w);
			FnRInstr *c = emit(w, in->op == FOP_CALL ? FR_CALL : FR_CALLV, d, 0, base);
			c->c = in->a;
			c->e = in->op == FOP_CALLV ? (int)in->k : 0;
			w->last = -1;
			w->barrier = w->n;
			push(w, d);
			break;
		}
		case FOP_RET: {
			int s = in_slot(w, pop(w), dest(w) - 1);
			emit(w, FR_RET, 0, s, 0);
			w->last = -1;
			reachable = false;
			break;
		}
		default:
			w->fail = true;               /* FOP_NATIVE: not a user function */
			break;
		}
	}
}

/* Check what lower() relies on, and find the stack depth at every jump
 * target (all paths into one agree on it): false if the code is not what
 * the compiler makes. */
static bool scan(const FnProg *f, int *depth_at, bool *is_target)
{
	int n = f->ninstr, sp = 0;
	for (int pc = 0; pc < n; pc++) {
		const FnInstr *in = &f->code[pc];
		if (is_target[pc] && pc > 0 && (f->code[pc - 1].op == FOP_JMP || f->code[pc - 1].op == FOP_RET))
			sp = depth_at[pc];
		int t1 = -1, t2 = -1, pops = 0, pushes = 0;
		switch (in->op) {
		case FOP_K: pushes = 1; break;
		case FOP_VAR: case FOP_VADDK: case FOP_VMULK:
			if (in->a < 0 || in->a >= f->nvars)
				return false;
			pushes = 1;
			break;
		case FOP_STORE:
			if (in->a < 0 || in->a >= f->nvars)
				return false;
			pops = 1;
			break;
		case FOP_ADD: case FOP_SUB: case FOP_MUL: case FOP_DIV: case FOP_LT: case FOP_LE:
		case FOP_GT: case FOP_GE: case FOP_EQ: case FOP_NE: case FOP_AND: case FOP_OR:
		case FOP_MIN: case FOP_MAX: case FOP_MATH2:
			pops = 2, pushes = 1;
			break;
		case FOP_ADDK: case FOP_MULK: case FOP_KSUB: case FOP_KDIV: case FOP_NEG: case FOP_ABS:
		case FOP_SQR: case FOP_MATH1: case FOP_SIN: case FOP_COS: case FOP_SQRT: case FOP_EXP:
			pops = 1, pushes = 1;
			break;
		case FOP_JMP: t1 = in->a; break;
		case FOP_SEL: pops = 1; t1 = in->a; t2 = in->b; break;
		case FOP_LOOP:
			if (in->a < 0 || in->a + 1 >= f->nvars)
				return false;
			t1 = in->b;
			break;
		case FOP_CALL: case FOP_CALLV:
			if (in->b < 0 || in->a < 0)
				return false;
			pops = in->b, pushes = 1;
			break;
		case FOP_RET: pops = 1; break;
		default: return false;
		}
		if (sp < pops)
			return false;
		sp += pushes - pops;
		if (sp > f->maxstack || sp > FN_MAX_STACK)
			return false;
		int ts[2] = {t1, t2};
		for (int i = 0; i < 2; i++) {
			if (ts[i] < 0)
				continue;
			if (ts[i] >= n)
				return false;
			if (ts[i] > pc) {
				if (is_target[ts[i]] && depth_at[ts[i]] != sp)
					return false;
				depth_at[ts[i]] = sp;
			}
			is_target[ts[i]] = true;
		}
	}
	return true;
}

/* The last pass: an instruction that reads the result of the one just
 * before it, where no jump lands between them, takes it from the machine's
 * accumulator (the FR_*_A forms); a product's or a sum's operands swap to
 * put that result first, which changes no value (a*b and b*a are the same
 * double). */
static void chain(FnRInstr *out, int n)
{
	bool *landed = calloc((size_t)n + 1, sizeof *landed);
	if (!landed)
		return;
	for (int i = 0; i < n; i++) {
		int op = out[i].op;
		if (op == FR_JMP || op == FR_LOOP || op == FR_SEL)
			landed[out[i].c] = true;
		if (op == FR_SEL)
			landed[out[i].e] = true;
	}
	for (int i = 1; i < n; i++) {
		int prev = out[i - 1].op;
		if (landed[i] || prev == FR_JMP || prev == FR_LOOP || prev == FR_SEL || prev == FR_RET)
			continue;
		FnRInstr *in = &out[i];
		unsigned short d = out[i - 1].d;
		switch (in->op) {
		case FR_ADD: case FR_MUL: case FR_MADD: case FR_MSUB: case FR_NMADD: case FR_MADDK:
		case FR_NMADDK:
			if (in->a != d && in->b == d) {
				in->b = in->a;
				in->a = d;
			}
			break;
		}
		if (in->op == FR_SUB && in->a != d && in->b == d) {
			in->op = FR_SUB_B;
			continue;
		}
		if (in->a != d)
			continue;
		switch (in->op) {
		case FR_ADD: in->op = FR_ADD_A; break;
		case FR_SUB: in->op = FR_SUB_A; break;
		case FR_MUL: in->op = FR_MUL_A; break;
		case FR_DIV: in->op = FR_DIV_A; break;
		case FR_ADDK: in->op = FR_ADDK_A; break;
		case FR_MULK: in->op = FR_MULK_A; break;
		case FR_DIVK: in->op = FR_DIVK_A; break;
		case FR_KSUB: in->op = FR_KSUB_A; break;
		case FR_KDIV: in->op = FR_KDIV_A; break;
		case FR_MADD: in->op = FR_MADD_A; break;
		case FR_MSUB: in->op = FR_MSUB_A; break;
		case FR_NMADD: in->op = FR_NMADD_A; break;
		case FR_MADDK: in->op = FR_MADDK_A; break;
		case FR_NMADDK: in->op = FR_NMADDK_A; break;
		case FR_MKADD: in->op = FR_MKADD_A; break;
		case FR_MKSUB: in->op = FR_MKSUB_A; break;
		case FR_NMKADD: in->op = FR_NMKADD_A; break;
		case FR_NEG: in->op = FR_NEG_A; break;
		case FR_ABS: in->op = FR_ABS_A; break;
		case FR_SQRT: in->op = FR_SQRT_A; break;
		case FR_SIN: in->op = FR_SIN_A; break;
		case FR_COS: in->op = FR_COS_A; break;
		case FR_EXP: in->op = FR_EXP_A; break;
		case FR_RET: in->op = FR_RET_A; break;
		}
	}
	free(landed);
}

void fn_lower(FnProg *f, Arena *arena)
{
	int n = f->ninstr;
	if (f->native || f->vnative || f->xform || n <= 0 || !f->code || f->nvars > FN_MAX_VARS ||
	    f->maxstack > FN_MAX_STACK)
		return;
	/* each stack instruction gives itself and at most a flush's copies;
	 * past this bound (huge generated functions) the stack form runs */
	long worst = (long)n * (2 + f->maxstack + f->nvars);
	int cap = worst < 4L * n + 4096 ? (int)worst : 4 * n + 4096;
	Lw *w = calloc(1, sizeof *w);
	int *newpc = calloc((size_t)n + 1, sizeof *newpc);
	int *depth_at = calloc((size_t)n + 1, sizeof *depth_at);
	bool *is_target = calloc((size_t)n + 1, sizeof *is_target);
	double *kpool = calloc((size_t)n + 1, sizeof *kpool);
	FnRInstr *out = calloc((size_t)cap, sizeof *out);
	int *target = calloc((size_t)cap, sizeof *target);
	if (!w || !newpc || !depth_at || !is_target || !kpool || !out || !target)
		goto done;
	if (!scan(f, depth_at, is_target))
		goto done;
	w->f = f;
	w->tbase = f->nvars;
	w->kpool = kpool;
	for (int v = 0; v < FN_MAX_VARS; v++)
		w->alias[v] = v;
	w->out = out;
	w->target = target;
	w->cap = cap;
	w->last = -1;
	lower(w, newpc, depth_at, is_target);
	if (w->fail)
		goto done;
	for (int i = 0; i < w->n; i++) {
		if (target[i] < 0)
			continue;
		out[i].c = newpc[target[i]];
		if (out[i].op == FR_SEL)
			out[i].e = newpc[out[i].e];
	}
	chain(out, w->n);
#ifdef FN_LOWER_DUMP
	fprintf(stderr, "fn %s: %d stack -> %d register instructions\n", f->name ? f->name : "?", n, w->n);
	for (int i = 0; i < w->n; i++) {
		const FnRInstr *r = &out[i];
		fprintf(stderr, "  %3d op%-2d d%-3d a%-3d b%-3d c%d e%d k%g\n", i, r->op, r->d, r->a, r->b, r->c, r->e,
		        r->k);
	}
#endif
	f->rcode = arena_dup(arena, out, (size_t)w->n * sizeof *out);
	f->nrinstr = w->n;
done:
	free(w);
	free(newpc);
	free(depth_at);
	free(is_target);
	free(kpool);
	free(out);
	free(target);
}
