/* fn_lower.c: a compiled function's stack code -> the register form that
 * function.c runs (function.h's FnRInstr).
 *
 * The stack code is walked once with the stack kept symbolically: each
 * place holds the frame slot its value is in. A push of a variable or a
 * constant emits nothing (the place names that slot), an operation reads
 * its operands where they are and writes the temporary of its place, so
 * only the operations themselves become instructions. On top of that:
 *  - a store of a variable or a constant into a slot (the arguments of an
 *    inlined call) emits nothing either: the slot is an alias of where the
 *    value is, until that is overwritten or control flow joins;
 *  - a store of a temporary the previous instruction wrote retargets that
 *    instruction instead of copying;
 *  - a multiplication followed by the addition or subtraction that takes
 *    its product becomes one multiply-add instruction (still two roundings,
 *    so every result is the same bit for bit).
 * At a jump, a jump target or a call every place and alias is written out
 * to its own slot, so all paths into a label agree on where things are.
 * Each temporary is read once, by the operation that pops its place, which
 * is what makes the retargeting and the fusing safe.
 */
#include "geometry/function.h"

#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
	const FnProg *f;
	int tbase, kbase, nk;          /* frame layout */
	double kpool[FN_RFRAME];
	int st[FN_MAX_STACK + 1];      /* the slot each stack place is in */
	int sp;                        /* places in use */
	int alias[FN_MAX_VARS];        /* where variable i's value is */
	FnRInstr *out;
	int *target;                   /* per instruction: its source jump target (-1) */
	int n, cap;
	int last;                      /* the instruction fusing may rewrite (-1: none) */
	bool fail;
} Lw;

static int emit(Lw *w, int op, int d, int a, int b, int c, int e)
{
	if (w->n == w->cap) {
		w->fail = true;
		return 0;
	}
	w->out[w->n] = (FnRInstr){(unsigned short)op, (unsigned short)d, (unsigned short)a, (unsigned short)b, c, e};
	w->target[w->n] = -1;
	w->last = w->n;
	return w->n++;
}

static int konst(Lw *w, double k)
{
	for (int i = 0; i < w->nk; i++)
		if (memcmp(&w->kpool[i], &k, sizeof k) == 0)
			return w->kbase + i;
	if (w->kbase + w->nk >= FN_RFRAME) {
		w->fail = true;
		return w->kbase;
	}
	w->kpool[w->nk] = k;
	return w->kbase + w->nk++;
}

static bool is_temp(const Lw *w, int r) { return r >= w->tbase && r < w->kbase; }

/* Put stack place i into its own temporary. */
static void place(Lw *w, int i)
{
	int t = w->tbase + i;
	if (w->st[i] != t) {
		emit(w, FR_MOV, t, w->st[i], 0, 0, 0);
		w->st[i] = t;
	}
}

/* Write every place and alias out (before a jump, a label, a call). */
static void flush(Lw *w)
{
	for (int i = 0; i < w->sp; i++)
		place(w, i);
	for (int v = 0; v < w->f->nvars; v++)
		if (w->alias[v] != v) {
			emit(w, FR_MOV, v, w->alias[v], 0, 0, 0);
			w->alias[v] = v;
		}
	w->last = -1;
}

/* Variable v is about to change: what still reads its old value copies it. */
static void before_store(Lw *w, int v)
{
	for (int i = 0; i < w->sp; i++)
		if (w->st[i] == v)
			place(w, i);
	for (int u = 0; u < w->f->nvars; u++)
		if (w->alias[u] == v && u != v) {
			emit(w, FR_MOV, u, v, 0, 0, 0);
			w->alias[u] = u;
		}
}

static int pop(Lw *w) { return w->st[--w->sp]; }

/* The destination of an operation whose result goes to place sp. */
static int dest(Lw *w) { return w->tbase + w->sp; }

static void push_result(Lw *w, int d) { w->st[w->sp++] = d; }

static void unary(Lw *w, int op, int a, int b)
{
	int s = pop(w);
	int d = dest(w);
	emit(w, op, d, s, b, 0, 0);
	(void)a;
	push_result(w, d);
}

static void binary(Lw *w, int op, int ra, int rb)
{
	int d = dest(w);
	if ((op == FR_ADD || op == FR_SUB) && w->last >= 0) {
		FnRInstr *l = &w->out[w->last];
		if (l->op == FR_MUL && is_temp(w, l->d) && l->d == ra && ra != rb) {
			/* (p*q) + b, (p*q) - b */
			l->op = op == FR_ADD ? FR_MADD : FR_MSUB;
			l->d = (unsigned short)d;
			l->c = rb;
			push_result(w, d);
			w->last = -1;
			return;
		}
		if (l->op == FR_MUL && is_temp(w, l->d) && l->d == rb && ra != rb) {
			/* a + (p*q), a - (p*q) */
			l->op = op == FR_ADD ? FR_MADD : FR_NMADD;
			l->d = (unsigned short)d;
			l->c = ra;
			push_result(w, d);
			w->last = -1;
			return;
		}
	}
	emit(w, op, d, ra, rb, 0, 0);
	push_result(w, d);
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

static void lower(Lw *w, int *newpc, int *depth_at, bool *is_target)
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
		}
		newpc[pc] = w->n;
		reachable = true;
		if (w->sp < 0 || w->sp > f->maxstack + 1) {
			w->fail = true;
			break;
		}
		switch (in->op) {
		case FOP_K:
			push_result(w, konst(w, in->k));
			break;
		case FOP_VAR:
			if (in->a < 0 || in->a >= f->nvars) {
				w->fail = true;
				break;
			}
			push_result(w, w->alias[in->a]);
			break;
		case FOP_VADDK: case FOP_VMULK: {
			if (in->a < 0 || in->a >= f->nvars) {
				w->fail = true;
				break;
			}
			int k = konst(w, in->k);
			push_result(w, w->alias[in->a]);
			binary(w, in->op == FOP_VADDK ? FR_ADD : FR_MUL, pop(w), k);
			break;
		}
		case FOP_STORE: {
			int v = in->a;
			if (v < 0 || v >= f->nvars) {
				w->fail = true;
				break;
			}
			int s = pop(w);
			before_store(w, v);
			w->alias[v] = v;
			if (!is_temp(w, s)) {
				if (s != v)
					w->alias[v] = s;
			} else if (w->last >= 0 && w->out[w->last].d == s && w->out[w->last].op != FR_CALL &&
			           w->out[w->last].op != FR_CALLV && w->n - 1 == w->last) {
				w->out[w->last].d = (unsigned short)v;
				w->last = -1;
			} else {
				emit(w, FR_MOV, v, s, 0, 0, 0);
				w->last = -1;
			}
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
			int s = pop(w);
			binary(w, FR_MUL, s, s);
			break;
		}
		case FOP_NEG: case FOP_ABS: case FOP_SIN: case FOP_COS: case FOP_SQRT: case FOP_EXP:
			unary(w, fr_of(in->op), 0, 0);
			break;
		case FOP_MATH1:
			unary(w, FR_MATH1, 0, in->a);
			break;
		case FOP_MATH2: {
			int b = pop(w), a = pop(w);
			int d = dest(w);
			emit(w, FR_MATH2, d, a, b, 0, in->a);
			push_result(w, d);
			break;
		}
		case FOP_JMP:
			flush(w);
			w->target[emit(w, FR_JMP, 0, 0, 0, 0, 0)] = in->a;
			w->last = -1;
			reachable = false;
			break;
		case FOP_SEL: {
			int s = pop(w);
			/* the condition stays where it is: a flush writes only the
			 * places below it and the variables' own slots */
			flush(w);
			int i = emit(w, FR_SEL, 0, s, 0, 0, 0);
			w->target[i] = in->a;
			w->out[i].e = in->b;   /* remapped with the target below */
			w->last = -1;
			break;
		}
		case FOP_LOOP: {
			if (in->a < 0 || in->a + 1 >= f->nvars) {
				w->fail = true;
				break;
			}
			flush(w);
			w->target[emit(w, FR_LOOP, 0, in->a, 0, 0, 0)] = in->b;
			w->last = -1;
			break;
		}
		case FOP_CALL: case FOP_CALLV: {
			int nargs = in->b;
			if (nargs < 0 || nargs > w->sp) {
				w->fail = true;
				break;
			}
			/* a callee reads its arguments from consecutive slots */
			for (int i = w->sp - nargs; i < w->sp; i++)
				place(w, i);
			w->sp -= nargs;
			int base = w->tbase + w->sp;
			if (in->op == FOP_CALL)
				emit(w, FR_CALL, base, 0, base, in->a, 0);
			else
				emit(w, FR_CALLV, base, 0, base, in->a, (int)in->k);
			w->last = -1;
			push_result(w, base);
			break;
		}
		case FOP_RET:
			if (w->sp < 1) {
				w->fail = true;
				break;
			}
			emit(w, FR_RET, 0, pop(w), 0, 0, 0);
			w->last = -1;
			reachable = false;
			break;
		default:
			w->fail = true;   /* FOP_NATIVE: not a user function */
			break;
		}
	}
}

void fn_lower(FnProg *f, Arena *arena)
{
	int n = f->ninstr;
	if (f->native || f->vnative || f->xform || n <= 0 || !f->code || f->nvars > FN_MAX_VARS ||
	    f->maxstack > FN_MAX_STACK || f->nvars + f->maxstack + 1 >= FN_RFRAME)
		return;
	Lw *w = calloc(1, sizeof *w);
	int *newpc = calloc((size_t)n + 1, sizeof *newpc);
	int *depth_at = calloc((size_t)n + 1, sizeof *depth_at);
	bool *is_target = calloc((size_t)n + 1, sizeof *is_target);
	/* each stack instruction gives itself and at most a flush's copies;
	 * past this bound (huge generated functions) the stack form runs */
	long worst = (long)n * (2 + f->maxstack + f->nvars);
	int cap = worst < 4L * n + 4096 ? (int)worst : 4 * n + 4096;
	FnRInstr *out = calloc((size_t)cap, sizeof *out);
	int *target = calloc((size_t)cap, sizeof *target);
	if (!w || !newpc || !depth_at || !is_target || !out || !target)
		goto done;
	w->f = f;
	w->tbase = f->nvars;
	w->kbase = f->nvars + f->maxstack + 1;
	for (int v = 0; v < FN_MAX_VARS; v++)
		w->alias[v] = v;
	w->out = out;
	w->target = target;
	w->cap = cap;
	w->last = -1;

	/* the stack depth at every jump target (all paths in agree on it) */
	int sp = 0;
	for (int pc = 0; pc < n; pc++) {
		const FnInstr *in = &f->code[pc];
		if (is_target[pc] && pc > 0 && (f->code[pc - 1].op == FOP_JMP || f->code[pc - 1].op == FOP_RET))
			sp = depth_at[pc];
		int t1 = -1, t2 = -1;
		switch (in->op) {
		case FOP_K: case FOP_VAR: case FOP_VADDK: case FOP_VMULK: sp++; break;
		case FOP_STORE: sp--; break;
		case FOP_ADD: case FOP_SUB: case FOP_MUL: case FOP_DIV: case FOP_LT: case FOP_LE:
		case FOP_GT: case FOP_GE: case FOP_EQ: case FOP_NE: case FOP_AND: case FOP_OR:
		case FOP_MIN: case FOP_MAX: case FOP_MATH2:
			sp--;
			break;
		case FOP_JMP: t1 = in->a; break;
		case FOP_SEL: sp--; t1 = in->a; t2 = in->b; break;
		case FOP_LOOP: t1 = in->b; break;
		case FOP_CALL: case FOP_CALLV: sp -= in->b - 1; break;
		case FOP_RET: sp--; break;
		default: break;
		}
		if (sp < 0 || sp > f->maxstack + 1)
			goto done;
		int ts[2] = {t1, t2};
		for (int i = 0; i < 2; i++) {
			if (ts[i] < 0)
				continue;
			if (ts[i] >= n)
				goto done;
			if (ts[i] > pc) {
				if (is_target[ts[i]] && depth_at[ts[i]] != sp)
					goto done;
				depth_at[ts[i]] = sp;
			}
			is_target[ts[i]] = true;
		}
	}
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
	f->rcode = arena_dup(arena, out, (size_t)w->n * sizeof *out);
	f->nrinstr = w->n;
	f->kbase = w->kbase;
	f->nk = w->nk;
	f->kpool = w->nk ? arena_dup(arena, w->kpool, (size_t)w->nk * sizeof(double)) : NULL;
done:
	free(w);
	free(newpc);
	free(depth_at);
	free(is_target);
	free(out);
	free(target);
}
