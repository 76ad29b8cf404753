/* function.c: the machine that runs compiled functions (function.h).
 *
 * A program is a straight list of stack instructions with jumps for
 * select() and sum()/prod(); the stack and the variables (parameters, then
 * loop counters) live in this frame, so an evaluation allocates nothing.
 * The compiler has already checked the stack depth and the call nesting
 * (FN_MAX_STACK, FN_MAX_CALL_DEPTH), so nothing is checked per instruction.
 *
 * Run-time domain errors (ln(0), x/0, acos(2)) give what C's maths give, as
 * POV-Ray 3.7's VM does: it reports nothing either.
 */
#include "geometry/function.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

static _Thread_local bool loop_overrun;

/* sin and cos for the machine. The library's are exact to the last bit
 * nearly always and pay for it in time, which the isosurface solver feels
 * (its scenes' functions are mostly sines and cosines, evaluated millions
 * of times one after another). Here x is reduced by pi/2 in three parts
 * (33, 33 and 53 bits, so k * part is exact for |k| < 2^20) to r in
 * [-pi/4, pi/4], where the Taylor series to r^15 (sin) and r^16 (cos) is
 * within a tenth of an ulp; the result is within one ulp of the library's
 * (about one value in seven differs, by that one ulp). Large or non-finite
 * x, and x so small that sin x rounds to x, go to the library. */
#define TRIG_INV_PIO2 0x1.45f306dc9c883p-1
#define TRIG_PIO2_1 0x1.921fb54400000p+0
#define TRIG_PIO2_2 0x1.0b4611a600000p-34
#define TRIG_PIO2_3 0x1.3198a2e037073p-69
#define TRIG_SHIFT 0x1.8p52             /* adding it rounds to an integer */

static inline double taylor_sin(double r, double z)
{
	const double s1 = -1.0 / 6, s2 = 1.0 / 120, s3 = -1.0 / 5040, s4 = 1.0 / 362880,
	             s5 = -1.0 / 39916800, s6 = 1.0 / 6227020800.0, s7 = -1.0 / 1307674368000.0;
	double z2 = z * z;
	double p = (s2 + z * s3) + z2 * ((s4 + z * s5) + z2 * (s6 + z * s7));
	return r + r * z * (s1 + z * p);
}

static inline double taylor_cos(double z)
{
	const double c2 = 1.0 / 24, c3 = -1.0 / 720, c4 = 1.0 / 40320, c5 = -1.0 / 3628800,
	             c6 = 1.0 / 479001600, c7 = -1.0 / 87178291200.0, c8 = 1.0 / 20922789888000.0;
	double z2 = z * z;
	double q = (c2 + z * c3) + z2 * ((c4 + z * c5) + z2 * ((c6 + z * c7) + z2 * c8));
	/* 1 - z/2 with the rounding error of the subtraction put back */
	double hz = 0.5 * z, w = 1.0 - hz;
	return w + (((1.0 - w) - hz) + z2 * q);
}

/* sin(x) for quarter = 0, cos(x) for quarter = 1 */
static inline double trig(double x, int quarter)
{
	double kd = (x * TRIG_INV_PIO2 + TRIG_SHIFT) - TRIG_SHIFT;
	int n = (int)kd + quarter;
	double r = ((x - kd * TRIG_PIO2_1) - kd * TRIG_PIO2_2) - kd * TRIG_PIO2_3;
	double z = r * r;
	double v = (n & 1) ? taylor_cos(z) : taylor_sin(r, z);
	return (n & 2) ? -v : v;
}

static double fn_sin(double x)
{
	double a = fabs(x);
	if (!(a < 1e5) || a < 1e-9)
		return a < 1e-9 ? x : sin(x);
	return trig(x, 0);
}

static double fn_cos(double x)
{
	if (!(fabs(x) < 1e5))
		return cos(x);
	return trig(x, 1);
}

double fn_math1(int which, double a)
{
	switch (which) {
	case FM_SIN: return fn_sin(a);
	case FM_COS: return fn_cos(a);
	case FM_TAN: return tan(a);
	case FM_ASIN: return asin(a);
	case FM_ACOS: return acos(a);
	case FM_ATAN: return atan(a);
	case FM_SINH: return sinh(a);
	case FM_COSH: return cosh(a);
	case FM_TANH: return tanh(a);
	case FM_ASINH: return asinh(a);
	case FM_ACOSH: return acosh(a);
	case FM_ATANH: return atanh(a);
	case FM_FLOOR: return floor(a);
	case FM_CEIL: return ceil(a);
	case FM_SQRT: return sqrt(a);
	case FM_EXP: return exp(a);
	case FM_LN: return log(a);
	case FM_LOG: return log10(a);
	case FM_INT:
		/* POV-Ray casts to a 32-bit int; out of that range the cast is
		 * undefined in C, so truncate there instead */
		if (a > -2147483648.0 && a < 2147483648.0)
			return (double)(int)a;
		return trunc(a);
	}
	return 0;
}

double fn_math2(int which, double a, double b)
{
	switch (which) {
	case FM2_POW: return pow(a, b);
	case FM2_ATAN2: return atan2(a, b);
	case FM2_MOD: return fmod(a, b);
	case FM2_DIV: return fn_math1(FM_INT, a / b);
	}
	return 0;
}

static double run(const FnProg *f, double *vars)
{
	double st[FN_MAX_STACK];
	int sp = -1;
	const FnInstr *code = f->code;
	int pc = 0;
	long rounds = 0;
	for (;;) {
		const FnInstr *in = &code[pc++];
		switch (in->op) {
		case FOP_K: st[++sp] = in->k; break;
		case FOP_VAR: st[++sp] = vars[in->a]; break;
		case FOP_STORE: vars[in->a] = st[sp--]; break;
		case FOP_ADD: sp--; st[sp] += st[sp + 1]; break;
		case FOP_SUB: sp--; st[sp] -= st[sp + 1]; break;
		case FOP_MUL: sp--; st[sp] *= st[sp + 1]; break;
		case FOP_DIV: sp--; st[sp] /= st[sp + 1]; break;
		case FOP_ADDK: st[sp] += in->k; break;
		case FOP_MULK: st[sp] *= in->k; break;
		case FOP_KSUB: st[sp] = in->k - st[sp]; break;
		case FOP_KDIV: st[sp] = in->k / st[sp]; break;
		case FOP_VADDK: st[++sp] = vars[in->a] + in->k; break;
		case FOP_VMULK: st[++sp] = vars[in->a] * in->k; break;
		case FOP_NEG: st[sp] = -st[sp]; break;
		case FOP_ABS: st[sp] = fabs(st[sp]); break;
		case FOP_SQR: st[sp] *= st[sp]; break;
		case FOP_LT: sp--; st[sp] = st[sp] < st[sp + 1]; break;
		case FOP_LE: sp--; st[sp] = st[sp] <= st[sp + 1]; break;
		case FOP_GT: sp--; st[sp] = st[sp] > st[sp + 1]; break;
		case FOP_GE: sp--; st[sp] = st[sp] >= st[sp + 1]; break;
		case FOP_EQ: sp--; st[sp] = st[sp] == st[sp + 1]; break;
		case FOP_NE: sp--; st[sp] = st[sp] != st[sp + 1]; break;
		case FOP_AND: sp--; st[sp] = (st[sp] != 0) && (st[sp + 1] != 0); break;
		case FOP_OR: sp--; st[sp] = (st[sp] != 0) || (st[sp + 1] != 0); break;
		case FOP_MIN: sp--; if (st[sp + 1] < st[sp]) st[sp] = st[sp + 1]; break;
		case FOP_MAX: sp--; if (st[sp + 1] > st[sp]) st[sp] = st[sp + 1]; break;
		case FOP_MATH1: st[sp] = fn_math1(in->a, st[sp]); break;
		case FOP_SIN: st[sp] = fn_sin(st[sp]); break;
		case FOP_COS: st[sp] = fn_cos(st[sp]); break;
		case FOP_SQRT: st[sp] = sqrt(st[sp]); break;
		case FOP_EXP: st[sp] = exp(st[sp]); break;
		case FOP_MATH2: sp--; st[sp] = fn_math2(in->a, st[sp], st[sp + 1]); break;
		case FOP_JMP: pc = in->a; break;
		case FOP_SEL: {
			double c = st[sp--];
			if (c < 0)
				pc = in->a;
			else if (c > 0)
				pc = in->b;
			break;
		}
		case FOP_LOOP:
			if (vars[in->a] > vars[in->a + 1] || ++rounds > FN_MAX_LOOP) {
				if (rounds > FN_MAX_LOOP)
					loop_overrun = true;
				pc = in->b;
			}
			break;
		case FOP_CALL: {
			const FnProg *g = f->callee[in->a];
			sp -= in->b;
			/* an internal function reads its arguments where they are */
			st[sp + 1] = g->native ? g->native(&st[sp + 1], g) : fn_eval(g, &st[sp + 1]);
			sp++;
			break;
		}
		case FOP_CALLV: {
			const FnProg *g = f->callee[in->a];
			double o[5] = {0, 0, 0, 0, 0};
			int k = (int)in->k;
			sp -= in->b;
			fn_eval_vec(g, &st[sp + 1], o);
			st[++sp] = k == FN_COMP_GRAY ? 0.297 * o[0] + 0.589 * o[1] + 0.114 * o[2] : o[k];
			break;
		}
		case FOP_NATIVE: return f->native(vars, f);
		case FOP_RET: return st[sp];
		}
	}
}

/* The register form (fn_lower.c): r is the frame, its parameters set.
 * With GCC and clang each instruction jumps straight to the next one's
 * code (one indirect jump per instruction, each predicted on its own);
 * elsewhere a switch does the same. */
static double run_reg(const FnProg *f, double *r)
{
	const FnRInstr *code = f->rcode, *ip = code;
	long rounds = 0;
	double acc = 0;                /* the last instruction's result */
#define SET(v) do { double v_ = (v); r[ip->d] = v_; acc = v_; } while (0)
#if defined(__GNUC__)
	static const void *const lab[FR_NOPS] = {
		[FR_MOV] = &&L_MOV, [FR_LDK] = &&L_LDK, [FR_ADD] = &&L_ADD, [FR_SUB] = &&L_SUB,
		[FR_MUL] = &&L_MUL, [FR_DIV] = &&L_DIV, [FR_ADDK] = &&L_ADDK, [FR_MULK] = &&L_MULK,
		[FR_DIVK] = &&L_DIVK, [FR_KSUB] = &&L_KSUB, [FR_KDIV] = &&L_KDIV, [FR_MADD] = &&L_MADD,
		[FR_MSUB] = &&L_MSUB, [FR_NMADD] = &&L_NMADD, [FR_MADDK] = &&L_MADDK,
		[FR_NMADDK] = &&L_NMADDK, [FR_MKADD] = &&L_MKADD, [FR_MKSUB] = &&L_MKSUB,
		[FR_NMKADD] = &&L_NMKADD, [FR_NEG] = &&L_NEG, [FR_ABS] = &&L_ABS, [FR_SQRT] = &&L_SQRT,
		[FR_SIN] = &&L_SIN, [FR_COS] = &&L_COS, [FR_EXP] = &&L_EXP, [FR_MATH1] = &&L_MATH1,
		[FR_MATH2] = &&L_MATH2, [FR_LT] = &&L_LT, [FR_LE] = &&L_LE, [FR_GT] = &&L_GT,
		[FR_GE] = &&L_GE, [FR_EQ] = &&L_EQ, [FR_NE] = &&L_NE, [FR_AND] = &&L_AND, [FR_OR] = &&L_OR,
		[FR_MIN] = &&L_MIN, [FR_MAX] = &&L_MAX, [FR_JMP] = &&L_JMP, [FR_SEL] = &&L_SEL,
		[FR_LOOP] = &&L_LOOP, [FR_CALL] = &&L_CALL, [FR_CALLV] = &&L_CALLV, [FR_RET] = &&L_RET,
		[FR_ADD_A] = &&L_ADD_A, [FR_SUB_A] = &&L_SUB_A, [FR_SUB_B] = &&L_SUB_B, [FR_MUL_A] = &&L_MUL_A,
		[FR_DIV_A] = &&L_DIV_A, [FR_ADDK_A] = &&L_ADDK_A, [FR_MULK_A] = &&L_MULK_A,
		[FR_DIVK_A] = &&L_DIVK_A, [FR_KSUB_A] = &&L_KSUB_A, [FR_KDIV_A] = &&L_KDIV_A,
		[FR_MADD_A] = &&L_MADD_A, [FR_MSUB_A] = &&L_MSUB_A, [FR_NMADD_A] = &&L_NMADD_A,
		[FR_MADDK_A] = &&L_MADDK_A, [FR_NMADDK_A] = &&L_NMADDK_A, [FR_MKADD_A] = &&L_MKADD_A,
		[FR_MKSUB_A] = &&L_MKSUB_A, [FR_NMKADD_A] = &&L_NMKADD_A, [FR_NEG_A] = &&L_NEG_A,
		[FR_ABS_A] = &&L_ABS_A, [FR_SQRT_A] = &&L_SQRT_A, [FR_SIN_A] = &&L_SIN_A, [FR_COS_A] = &&L_COS_A,
		[FR_EXP_A] = &&L_EXP_A, [FR_RET_A] = &&L_RET_A,
	};
#define OP(X) L_##X:
#define NEXT goto *lab[ip->op]
	NEXT;
#else
#define OP(X) case FR_##X:
#define NEXT continue
	for (;;) switch (ip->op) {
#endif
	OP(MOV) SET(r[ip->a]); ip++; NEXT;
	OP(LDK) SET(ip->k); ip++; NEXT;
	OP(ADD) SET(r[ip->a] + r[ip->b]); ip++; NEXT;
	OP(SUB) SET(r[ip->a] - r[ip->b]); ip++; NEXT;
	OP(MUL) SET(r[ip->a] * r[ip->b]); ip++; NEXT;
	OP(DIV) SET(r[ip->a] / r[ip->b]); ip++; NEXT;
	OP(ADDK) SET(r[ip->a] + ip->k); ip++; NEXT;
	OP(MULK) SET(r[ip->a] * ip->k); ip++; NEXT;
	OP(DIVK) SET(r[ip->a] / ip->k); ip++; NEXT;
	OP(KSUB) SET(ip->k - r[ip->a]); ip++; NEXT;
	OP(KDIV) SET(ip->k / r[ip->a]); ip++; NEXT;
	/* each product is rounded before the sum, as in the stack form */
	OP(MADD) { double p = r[ip->a] * r[ip->b]; SET(p + r[ip->c]); ip++; NEXT; }
	OP(MSUB) { double p = r[ip->a] * r[ip->b]; SET(p - r[ip->c]); ip++; NEXT; }
	OP(NMADD) { double p = r[ip->a] * r[ip->b]; SET(r[ip->c] - p); ip++; NEXT; }
	OP(MADDK) { double p = r[ip->a] * r[ip->b]; SET(p + ip->k); ip++; NEXT; }
	OP(NMADDK) { double p = r[ip->a] * r[ip->b]; SET(ip->k - p); ip++; NEXT; }
	OP(MKADD) { double p = r[ip->a] * ip->k; SET(p + r[ip->b]); ip++; NEXT; }
	OP(MKSUB) { double p = r[ip->a] * ip->k; SET(p - r[ip->b]); ip++; NEXT; }
	OP(NMKADD) { double p = r[ip->a] * ip->k; SET(r[ip->b] - p); ip++; NEXT; }
	OP(NEG) SET(-r[ip->a]); ip++; NEXT;
	OP(ABS) SET(fabs(r[ip->a])); ip++; NEXT;
	OP(SQRT) SET(sqrt(r[ip->a])); ip++; NEXT;
	OP(SIN) SET(fn_sin(r[ip->a])); ip++; NEXT;
	OP(COS) SET(fn_cos(r[ip->a])); ip++; NEXT;
	OP(EXP) SET(exp(r[ip->a])); ip++; NEXT;
	OP(MATH1) SET(fn_math1(ip->b, r[ip->a])); ip++; NEXT;
	OP(MATH2) SET(fn_math2(ip->e, r[ip->a], r[ip->b])); ip++; NEXT;
	OP(LT) SET(r[ip->a] < r[ip->b]); ip++; NEXT;
	OP(LE) SET(r[ip->a] <= r[ip->b]); ip++; NEXT;
	OP(GT) SET(r[ip->a] > r[ip->b]); ip++; NEXT;
	OP(GE) SET(r[ip->a] >= r[ip->b]); ip++; NEXT;
	OP(EQ) SET(r[ip->a] == r[ip->b]); ip++; NEXT;
	OP(NE) SET(r[ip->a] != r[ip->b]); ip++; NEXT;
	OP(AND) SET((r[ip->a] != 0) && (r[ip->b] != 0)); ip++; NEXT;
	OP(OR) SET((r[ip->a] != 0) || (r[ip->b] != 0)); ip++; NEXT;
	OP(MIN) { double a = r[ip->a], b = r[ip->b]; SET(b < a ? b : a); ip++; NEXT; }
	OP(MAX) { double a = r[ip->a], b = r[ip->b]; SET(b > a ? b : a); ip++; NEXT; }
	OP(JMP) ip = code + ip->c; NEXT;
	OP(SEL) {
		double c = r[ip->a];
		ip = c < 0 ? code + ip->c : c > 0 ? code + ip->e : ip + 1;
		NEXT;
	}
	OP(LOOP)
		if (r[ip->a] > r[ip->a + 1] || ++rounds > FN_MAX_LOOP) {
			if (rounds > FN_MAX_LOOP)
				loop_overrun = true;
			ip = code + ip->c;
		} else {
			ip++;
		}
		NEXT;
	OP(CALL) {
		const FnProg *g = f->callee[ip->c];
		double *a = r + ip->b;
		SET(g->native ? g->native(a, g) : fn_eval(g, a));
		ip++;
		NEXT;
	}
	OP(CALLV) {
		const FnProg *g = f->callee[ip->c];
		double o[5] = {0, 0, 0, 0, 0};
		int c = ip->e;
		fn_eval_vec(g, r + ip->b, o);
		SET(c == FN_COMP_GRAY ? 0.297 * o[0] + 0.589 * o[1] + 0.114 * o[2] : o[c]);
		ip++;
		NEXT;
	}
	OP(RET) return r[ip->a];
	/* operand a (SUB_B: b) is acc */
	OP(ADD_A) SET(acc + r[ip->b]); ip++; NEXT;
	OP(SUB_A) SET(acc - r[ip->b]); ip++; NEXT;
	OP(SUB_B) SET(r[ip->a] - acc); ip++; NEXT;
	OP(MUL_A) SET(acc * r[ip->b]); ip++; NEXT;
	OP(DIV_A) SET(acc / r[ip->b]); ip++; NEXT;
	OP(ADDK_A) SET(acc + ip->k); ip++; NEXT;
	OP(MULK_A) SET(acc * ip->k); ip++; NEXT;
	OP(DIVK_A) SET(acc / ip->k); ip++; NEXT;
	OP(KSUB_A) SET(ip->k - acc); ip++; NEXT;
	OP(KDIV_A) SET(ip->k / acc); ip++; NEXT;
	OP(MADD_A) { double p = acc * r[ip->b]; SET(p + r[ip->c]); ip++; NEXT; }
	OP(MSUB_A) { double p = acc * r[ip->b]; SET(p - r[ip->c]); ip++; NEXT; }
	OP(NMADD_A) { double p = acc * r[ip->b]; SET(r[ip->c] - p); ip++; NEXT; }
	OP(MADDK_A) { double p = acc * r[ip->b]; SET(p + ip->k); ip++; NEXT; }
	OP(NMADDK_A) { double p = acc * r[ip->b]; SET(ip->k - p); ip++; NEXT; }
	OP(MKADD_A) { double p = acc * ip->k; SET(p + r[ip->b]); ip++; NEXT; }
	OP(MKSUB_A) { double p = acc * ip->k; SET(p - r[ip->b]); ip++; NEXT; }
	OP(NMKADD_A) { double p = acc * ip->k; SET(r[ip->b] - p); ip++; NEXT; }
	OP(NEG_A) SET(-acc); ip++; NEXT;
	OP(ABS_A) SET(fabs(acc)); ip++; NEXT;
	OP(SQRT_A) SET(sqrt(acc)); ip++; NEXT;
	OP(SIN_A) SET(fn_sin(acc)); ip++; NEXT;
	OP(COS_A) SET(fn_cos(acc)); ip++; NEXT;
	OP(EXP_A) SET(exp(acc)); ip++; NEXT;
	OP(RET_A) return acc;
#if !defined(__GNUC__)
	}
#endif
#undef OP
#undef NEXT
#undef SET
}

#ifdef FN_LOWER_CHECK
/* The fuzzing build (tests/fuzz/run.sh) runs every evaluation that is not
 * inside another in both forms, and stops at the first difference. */
#include <stdio.h>
#include <stdlib.h>

static _Thread_local int checking;

static double eval(const FnProg *f, double *vars)
{
	if (!f->rcode)
		return run(f, vars);
	if (checking)
		return run_reg(f, vars);
	double copy[FN_RFRAME];
	memcpy(copy, vars, sizeof(double) * (size_t)f->nparams);
	checking++;
	bool before = loop_overrun;
	double a = run_reg(f, vars);
	bool over = loop_overrun;
	loop_overrun = before;
	double b = run(f, copy);
	checking--;
	if (over != loop_overrun || (memcmp(&a, &b, sizeof a) != 0 && !(isnan(a) && isnan(b)))) {
		fprintf(stderr, "fn_lower: the register form of %s gives %.17g, the stack form %.17g\n",
		        f->name ? f->name : "a function", a, b);
		abort();
	}
	return a;
}
#else
static double eval(const FnProg *f, double *vars)
{
	return f->rcode ? run_reg(f, vars) : run(f, vars);
}
#endif

double fn_eval(const FnProg *f, const double *args)
{
	double vars[FN_RFRAME];
	memcpy(vars, args, sizeof(double) * (size_t)f->nparams);
	return eval(f, vars);
}

double fn_eval3(const FnProg *f, double x, double y, double z)
{
	double vars[FN_RFRAME];
	vars[0] = x;
	vars[1] = y;
	vars[2] = z;
	return eval(f, vars);
}

/* ---- the register form over FN_LANES points (fn_eval3_many) ----------
 * Each frame slot holds one value per lane and each instruction does its
 * operation on every lane, the same operation in the same order as
 * run_reg does on one, so each lane's value is the one-point value to the
 * bit. Most of what a function pattern costs per point besides its maths
 * is the dispatch and the calls' set-up, paid here once for four points,
 * and an internal function with a native4 (the noise functions) takes all
 * four points in one SIMD call. Control flow is shared: when the lanes of
 * a select or a loop test go different ways, run_lanes gives up and the
 * caller runs the lanes one by one (functions are pure, so starting again
 * is safe). The _A forms read their operand from the frame, where the
 * instruction before also left it. */
#if defined(__GNUC__)
typedef double V4 __attribute__((vector_size(32)));
typedef long long V4i __attribute__((vector_size(32)));
/* deeper user calls than this inside a batch run lane by lane (each level
 * puts a frame of FN_RFRAME * 32 bytes on the stack) */
enum { LANES_MAX_LEVEL = 4 };

/* f applied lane by lane (no vector form of it): inlined, with f a
 * constant, so each lane is a direct call or instruction */
static inline __attribute__((always_inline)) void lanewise(V4 *d, const V4 *a, double (*f)(double))
{
	V4 v;
	for (int l = 0; l < FN_LANES; l++)
		v[l] = f((*a)[l]);
	*d = v;
}

/* a comparison's lanes as 1 and 0 */
#define LANES_BOOL(m) ((V4)((m) & (V4i){0x3ff0000000000000LL, 0x3ff0000000000000LL, \
                                         0x3ff0000000000000LL, 0x3ff0000000000000LL}))


static void eval_lanes(const FnProg *f, V4 *r, V4 *out, int level);

/* callee g of a batch with its arguments at args, its values into *res
 * (vectors go through memory: the build does not assume AVX) */
static void call_lanes(const FnProg *g, const V4 *args, int level, V4 *res)
{
	V4 o;
	if (g->native4) {
		double v[FN_MAX_PARAMS][FN_LANES], r[FN_LANES];
		for (int i = 0; i < g->nparams; i++)
			for (int l = 0; l < FN_LANES; l++)
				v[i][l] = args[i][l];
		g->native4((const double (*)[FN_LANES])v, g, r);
		for (int l = 0; l < FN_LANES; l++)
			o[l] = r[l];
		*res = o;
		return;
	}
	if (!g->native && g->rcode && level < LANES_MAX_LEVEL) {
		V4 fr[FN_RFRAME];
		memcpy(fr, args, sizeof(V4) * (size_t)g->nparams);
		eval_lanes(g, fr, res, level + 1);
		return;
	}
	for (int l = 0; l < FN_LANES; l++) {
		double v[FN_MAX_PARAMS];
		for (int i = 0; i < g->nparams; i++)
			v[i] = args[i][l];
		o[l] = g->native ? g->native(v, g) : fn_eval(g, v);
	}
	*res = o;
}

static void callv_lanes(const FnProg *g, const V4 *args, int c, V4 *res)
{
	V4 o;
	for (int l = 0; l < FN_LANES; l++) {
		double v[FN_MAX_PARAMS], w[5] = {0, 0, 0, 0, 0};
		for (int i = 0; i < g->nparams; i++)
			v[i] = args[i][l];
		fn_eval_vec(g, v, w);
		o[l] = c == FN_COMP_GRAY ? 0.297 * w[0] + 0.589 * w[1] + 0.114 * w[2] : w[c];
	}
	*res = o;
}

/* r: the frame, its parameters set. false: the lanes parted. */
static bool run_lanes(const FnProg *f, V4 *r, V4 *out, int level)
{
	const FnRInstr *code = f->rcode, *ip = code;
	long rounds = 0;
	const V4i sign = {INT64_MIN, INT64_MIN, INT64_MIN, INT64_MIN};
	for (;;) {
		const FnRInstr *in = ip++;
		V4 *d = &r[in->d];
		switch ((FnROp)in->op) {
		case FR_MOV: *d = r[in->a]; break;
		case FR_LDK: *d = (V4){in->k, in->k, in->k, in->k}; break;
		case FR_ADD: case FR_ADD_A: *d = r[in->a] + r[in->b]; break;
		case FR_SUB: case FR_SUB_A: case FR_SUB_B: *d = r[in->a] - r[in->b]; break;
		case FR_MUL: case FR_MUL_A: *d = r[in->a] * r[in->b]; break;
		case FR_DIV: case FR_DIV_A: *d = r[in->a] / r[in->b]; break;
		case FR_ADDK: case FR_ADDK_A: *d = r[in->a] + in->k; break;
		case FR_MULK: case FR_MULK_A: *d = r[in->a] * in->k; break;
		case FR_DIVK: case FR_DIVK_A: *d = r[in->a] / in->k; break;
		case FR_KSUB: case FR_KSUB_A: *d = in->k - r[in->a]; break;
		case FR_KDIV: case FR_KDIV_A: *d = in->k / r[in->a]; break;
		/* each product rounded before the sum, as run_reg does */
		case FR_MADD: case FR_MADD_A: { V4 p = r[in->a] * r[in->b]; *d = p + r[in->c]; break; }
		case FR_MSUB: case FR_MSUB_A: { V4 p = r[in->a] * r[in->b]; *d = p - r[in->c]; break; }
		case FR_NMADD: case FR_NMADD_A: { V4 p = r[in->a] * r[in->b]; *d = r[in->c] - p; break; }
		case FR_MADDK: case FR_MADDK_A: { V4 p = r[in->a] * r[in->b]; *d = p + in->k; break; }
		case FR_NMADDK: case FR_NMADDK_A: { V4 p = r[in->a] * r[in->b]; *d = in->k - p; break; }
		case FR_MKADD: case FR_MKADD_A: { V4 p = r[in->a] * in->k; *d = p + r[in->b]; break; }
		case FR_MKSUB: case FR_MKSUB_A: { V4 p = r[in->a] * in->k; *d = p - r[in->b]; break; }
		case FR_NMKADD: case FR_NMKADD_A: { V4 p = r[in->a] * in->k; *d = r[in->b] - p; break; }
		case FR_NEG: case FR_NEG_A: *d = -r[in->a]; break;
		case FR_ABS: case FR_ABS_A: *d = (V4)((V4i)r[in->a] & ~sign); break;
		case FR_SQRT: case FR_SQRT_A: lanewise(d, &r[in->a], sqrt); break;
		case FR_SIN: case FR_SIN_A: lanewise(d, &r[in->a], fn_sin); break;
		case FR_COS: case FR_COS_A: lanewise(d, &r[in->a], fn_cos); break;
		case FR_EXP: case FR_EXP_A: lanewise(d, &r[in->a], exp); break;
		case FR_MATH1: {
			V4 a = r[in->a], v;
			for (int l = 0; l < FN_LANES; l++)
				v[l] = fn_math1(in->b, a[l]);
			*d = v;
			break;
		}
		case FR_MATH2: {
			V4 a = r[in->a], b = r[in->b], v;
			for (int l = 0; l < FN_LANES; l++)
				v[l] = fn_math2(in->e, a[l], b[l]);
			*d = v;
			break;
		}
		case FR_LT: *d = LANES_BOOL(r[in->a] < r[in->b]); break;
		case FR_LE: *d = LANES_BOOL(r[in->a] <= r[in->b]); break;
		case FR_GT: *d = LANES_BOOL(r[in->a] > r[in->b]); break;
		case FR_GE: *d = LANES_BOOL(r[in->a] >= r[in->b]); break;
		case FR_EQ: *d = LANES_BOOL(r[in->a] == r[in->b]); break;
		case FR_NE: *d = LANES_BOOL(r[in->a] != r[in->b]); break;
		case FR_AND: *d = LANES_BOOL((r[in->a] != 0) & (r[in->b] != 0)); break;
		case FR_OR: *d = LANES_BOOL((r[in->a] != 0) | (r[in->b] != 0)); break;
		case FR_MIN: case FR_MAX: {
			V4 a = r[in->a], b = r[in->b];
			V4i m = in->op == FR_MIN ? b < a : b > a;
			*d = (V4)(((V4i)b & m) | ((V4i)a & ~m));
			break;
		}
		case FR_JMP: ip = code + in->c; break;
		case FR_SEL: {
			V4 c = r[in->a];
			int neg = 0, pos = 0;
			for (int l = 0; l < FN_LANES; l++) {
				neg += c[l] < 0;
				pos += c[l] > 0;
			}
			if (neg == FN_LANES)
				ip = code + in->c;
			else if (pos == FN_LANES)
				ip = code + in->e;
			else if (neg || pos)
				return false;
			break;
		}
		case FR_LOOP: {
			V4 a = r[in->a], b = r[in->a + 1];
			int past = 0;
			for (int l = 0; l < FN_LANES; l++)
				past += a[l] > b[l];
			if (past && past != FN_LANES)
				return false;
			if (past || ++rounds > FN_MAX_LOOP) {
				if (rounds > FN_MAX_LOOP)
					loop_overrun = true;
				ip = code + in->c;
			}
			break;
		}
		case FR_CALL: call_lanes(f->callee[in->c], r + in->b, level, d); break;
		case FR_CALLV: callv_lanes(f->callee[in->c], r + in->b, in->e, d); break;
		case FR_RET: case FR_RET_A: *out = r[in->a]; return true;
		case FR_NOPS: return false;
		}
	}
}

/* run_lanes, and the lanes one by one where they part; r's parameters
 * are kept for that (an inlined call's arguments may overwrite them) */
static void eval_lanes(const FnProg *f, V4 *r, V4 *out, int level)
{
	V4 args[FN_MAX_PARAMS];
	memcpy(args, r, sizeof(V4) * (size_t)f->nparams);
	bool before = loop_overrun;
	if (run_lanes(f, r, out, level))
		return;
	loop_overrun = before;
	for (int l = 0; l < FN_LANES; l++) {
		double v[FN_MAX_PARAMS];
		for (int i = 0; i < f->nparams; i++)
			v[i] = args[i][l];
		(*out)[l] = fn_eval(f, v);
	}
}
#endif

void fn_eval3_many(const FnProg *f, const Vec3 *p, int n, double *out)
{
#if defined(__GNUC__)
	if (f->rcode || (f->native4 && f->nparams == 3)) {
		for (int i = 0; i < n; i += FN_LANES) {
			int m = n - i < FN_LANES ? n - i : FN_LANES;
			V4 r[FN_RFRAME], o;
			/* a short batch repeats its last point */
			for (int l = 0; l < FN_LANES; l++) {
				const Vec3 *q = &p[i + (l < m ? l : m - 1)];
				r[0][l] = q->x;
				r[1][l] = q->y;
				r[2][l] = q->z;
			}
#ifdef FN_LOWER_CHECK
			checking++;
			bool before = loop_overrun;
#endif
			if (f->rcode)
				eval_lanes(f, r, &o, 0);
			else
				call_lanes(f, r, 0, &o);
#ifdef FN_LOWER_CHECK
			/* each lane against the stack form (or the native alone) */
			bool over = loop_overrun, lanes_over = before;
			for (int l = 0; l < m; l++) {
				double v[FN_RFRAME] = {p[i + l].x, p[i + l].y, p[i + l].z};
				loop_overrun = before;
				double b = run(f, v);
				lanes_over |= loop_overrun;
				double a = o[l];
				if (memcmp(&a, &b, sizeof b) != 0 && !(isnan(a) && isnan(b))) {
					fprintf(stderr, "fn_eval3_many: lane %d of %s gives %.17g, one point %.17g\n", l,
					        f->name ? f->name : "a function", a, b);
					abort();
				}
			}
			if (over != lanes_over) {
				fprintf(stderr, "fn_eval3_many: %s: the loop bound differs\n", f->name ? f->name : "a function");
				abort();
			}
			loop_overrun = over;
			checking--;
#endif
			for (int l = 0; l < m; l++)
				out[i + l] = o[l];
		}
		return;
	}
#endif
	for (int i = 0; i < n; i++)
		out[i] = fn_eval3(f, p[i].x, p[i].y, p[i].z);
}

void fn_eval_vec(const FnProg *f, const double *args, double *out)
{
	if (!f->xform) {
		f->vnative(args, f, out);
		return;
	}
	Vec3 q = mat_point(f->xform, v3(args[0], args[1], args[2]));
	out[0] = q.x;
	out[1] = q.y;
	out[2] = q.z;
}

bool fn_loop_overrun(void)
{
	bool o = loop_overrun;
	loop_overrun = false;
	return o;
}
