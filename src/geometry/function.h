/* function.h: POV-Ray's user functions (`function { ... }`) as compiled
 * programs, and the machine that runs them.
 *
 * The language (lang/func_compile.c) compiles a function body into an FnProg
 * in the scene arena; the parser calls it for F(1, 2) in scene expressions,
 * and shapes (isosurface) and patterns call it per point while rendering. A
 * program is a flat array of stack-machine instructions with the constants
 * inline; running it allocates nothing and touches nothing but its
 * arguments and a stack on the caller's C stack, so any thread may run any
 * program at any time.
 *
 * POV-Ray 3.7's internal functions (`internal(N)`, functions.inc's f_sphere,
 * f_torus, ...) are FnProgs too, whose one instruction calls native code.
 */
#ifndef SNELL_FUNCTION_H
#define SNELL_FUNCTION_H

#include <stdbool.h>
#include "base/arena.h"
#include "base/vec.h"

/* At most this many parameters (POV-Ray's MAX_PARAMETER_LIST is 56) and
 * locals (sum/prod counters) per function, and this much stack. */
enum { FN_MAX_PARAMS = 56, FN_MAX_VARS = 64, FN_MAX_STACK = 256, FN_MAX_CALL_DEPTH = 64 };
/* sum() and prod() loops stop after this many rounds in one evaluation. */
#define FN_MAX_LOOP 10000000L

typedef enum {
	FOP_K,          /* push k */
	FOP_VAR,        /* push vars[a] */
	FOP_STORE,      /* vars[a] = pop */
	FOP_ADD, FOP_SUB, FOP_MUL, FOP_DIV,
	FOP_ADDK, FOP_MULK, FOP_KSUB, FOP_KDIV,   /* top op k; k - top; k / top */
	FOP_VADDK, FOP_VMULK,                     /* push vars[a] + k, vars[a] * k */
	FOP_NEG, FOP_ABS, FOP_SQR,
	FOP_LT, FOP_LE, FOP_GT, FOP_GE, FOP_EQ, FOP_NE,
	FOP_AND, FOP_OR,
	FOP_MIN, FOP_MAX,
	FOP_MATH1,      /* top = fn_math1[a](top) */
	FOP_SIN, FOP_COS, FOP_SQRT, FOP_EXP,      /* the commonest of them, without the call */
	FOP_MATH2,      /* b = pop, top = fn_math2[a](top, b) */
	FOP_JMP,        /* goto a */
	FOP_SEL,        /* c = pop: c < 0 goto a, c > 0 goto b, else next */
	FOP_LOOP,       /* vars[a] > vars[a+1] goto b (sum/prod loop test) */
	FOP_CALL,       /* call callee[a] with the top b values as arguments */
	FOP_CALLV,      /* the same for a vector function: its component (int)k */
	FOP_NATIVE,     /* return native(vars) */
	FOP_RET,        /* return top */
} FnOp;

typedef struct {
	int op, a, b;
	double k;
} FnInstr;

/* The register form a program is lowered to for running (fn_lower.c):
 * a frame of doubles holds the variables, then one temporary per stack
 * place; every operand names a frame slot or is a constant in the
 * instruction, so `x*3.1 + y` is one instruction where the stack form has
 * four. */
typedef enum {
	FR_MOV,         /* d = a */
	FR_LDK,         /* d = k */
	FR_ADD, FR_SUB, FR_MUL, FR_DIV,            /* d = a op b */
	FR_ADDK, FR_MULK, FR_DIVK,                 /* d = a op k */
	FR_KSUB, FR_KDIV,                          /* d = k op a */
	FR_MADD,        /* d = a*b + c */
	FR_MSUB,        /* d = a*b - c */
	FR_NMADD,       /* d = c - a*b */
	FR_MADDK,       /* d = a*b + k */
	FR_NMADDK,      /* d = k - a*b */
	FR_MKADD,       /* d = a*k + b */
	FR_MKSUB,       /* d = a*k - b */
	FR_NMKADD,      /* d = b - a*k */
	FR_NEG, FR_ABS, FR_SQRT, FR_SIN, FR_COS, FR_EXP,
	FR_MATH1,       /* d = fn_math1(b, a) */
	FR_MATH2,       /* d = fn_math2(e, a, b) */
	FR_LT, FR_LE, FR_GT, FR_GE, FR_EQ, FR_NE, FR_AND, FR_OR, FR_MIN, FR_MAX,
	FR_JMP,         /* goto c */
	FR_SEL,         /* a < 0 goto c, a > 0 goto e, else next */
	FR_LOOP,        /* frame[a] > frame[a+1] goto c */
	FR_CALL,        /* d = callee[c](frame + b) */
	FR_CALLV,       /* d = component e of callee[c](frame + b) */
	FR_RET,         /* return a */
	/* the same operations with operand a (FR_SUB_B: b) read from the
	 * previous instruction's result as it left it, not from the frame:
	 * a chain of operations, which is what most of a function is, then
	 * waits on no store and load between each two (fn_lower.c's last
	 * pass picks them) */
	FR_ADD_A, FR_SUB_A, FR_SUB_B, FR_MUL_A, FR_DIV_A,
	FR_ADDK_A, FR_MULK_A, FR_DIVK_A, FR_KSUB_A, FR_KDIV_A,
	FR_MADD_A, FR_MSUB_A, FR_NMADD_A, FR_MADDK_A, FR_NMADDK_A, FR_MKADD_A, FR_MKSUB_A, FR_NMKADD_A,
	FR_NEG_A, FR_ABS_A, FR_SQRT_A, FR_SIN_A, FR_COS_A, FR_EXP_A, FR_RET_A,
	FR_NOPS
} FnROp;

typedef struct {
	unsigned short op, d, a, b;
	union {
		struct { int c, e; };
		double k;
	};
} FnRInstr;

/* A frame: the variables, the temporaries, and two to spare. */
enum { FN_RFRAME = FN_MAX_VARS + FN_MAX_STACK + 2 };

typedef struct FnProg FnProg;
/* An internal function: vars holds its parameters (x, y, z first). */
typedef double (*FnNative)(const double *vars, const FnProg *self);
/* A vector function's native (pigment and spline functions): its nret
 * components into out. */
typedef void (*FnVecNative)(const double *vars, const FnProg *self, double *out);
/* The points a batched evaluation takes at once (fn_eval3_many). */
enum { FN_LANES = 4 };
/* An internal function at FN_LANES points at once: v[i][l] is parameter i
 * of lane l, out[l] lane l's value, the same to the bit as the native's. */
typedef void (*FnNative4)(const double (*v)[FN_LANES], const FnProg *self, double *out);

struct FnProg {
	const char *name;          /* as declared, for messages; may be NULL */
	int nparams;               /* arguments a call must give */
	int nvars;                 /* parameters + locals */
	int depth;                 /* nesting of calls, 1 = calls no other */
	int maxstack;              /* stack places its code needs */
	int ninstr;
	FnInstr *code;
	const FnProg **callee;
	FnNative native;
	FnNative4 native4;         /* native at FN_LANES points (NULL: lane by lane) */
	int nret;                  /* 1; 3 for a transform function, 5 for a pigment's,
	                              2..5 for a spline's (a vector) */
	const Mat4 *xform;         /* transform functions: the point's transform */
	FnVecNative vnative;       /* other vector functions */
	const void *data;          /* what a native reads: its pigment, its spline */
	const double *native_args; /* extra constants for a native (unused = NULL) */
	/* the register form (NULL: run the stack form) */
	const FnRInstr *rcode;
	int nrinstr;
};

/* The component index FOP_CALLV takes for `.gray` (of a colour's r, g, b). */
enum { FN_COMP_GRAY = 5 };

/* Built-in one- and two-argument maths, indexed by FOP_MATH1/FOP_MATH2's a. */
enum { FM_SIN, FM_COS, FM_TAN, FM_ASIN, FM_ACOS, FM_ATAN, FM_SINH, FM_COSH, FM_TANH,
       FM_ASINH, FM_ACOSH, FM_ATANH, FM_FLOOR, FM_CEIL, FM_SQRT, FM_EXP, FM_LN, FM_LOG,
       FM_INT, FM_N1 };
enum { FM2_POW, FM2_ATAN2, FM2_MOD, FM2_DIV, FM_N2 };
double fn_math1(int which, double a);
double fn_math2(int which, double a, double b);

/* Give a compiled user function its register form (in arena a); a
 * program it cannot lower keeps running in its stack form. */
void fn_lower(FnProg *f, Arena *a);

/* Run f with its nparams arguments. Thread-safe, allocation-free. */
double fn_eval(const FnProg *f, const double *args);
/* A vector function (nret > 1): its components into out[0..nret-1]. */
void fn_eval_vec(const FnProg *f, const double *args, double *out);
/* fn_eval for the common x, y, z call. */
double fn_eval3(const FnProg *f, double x, double y, double z);
/* fn_eval3 at n points, out[i] at p[i], each the same to the bit as one
 * call: the register form runs over FN_LANES points at a time (one
 * dispatch per instruction for all of them, the internal functions that
 * have a native4 taken for all lanes at once, as the noise functions'
 * SIMD noise); a select or loop whose lanes part runs them one by one. */
void fn_eval3_many(const FnProg *f, const Vec3 *p, int n, double *out);
/* Did a sum()/prod() loop in this thread hit FN_MAX_LOOP since the last
 * call? (cleared by the call) */
bool fn_loop_overrun(void);

/* POV-Ray's internal functions by number (internal(N)); NULL where snell
 * has none yet. *nparams gets the parameter count (x, y, z included). */
FnNative fn_internal(int n, int *nparams);

#endif
