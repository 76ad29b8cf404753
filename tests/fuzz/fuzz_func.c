/* fuzz_func.c: libFuzzer target for the function compiler and machine.
 * The input becomes the body of `function(a, b, c) { ... }`, which is then
 * called at a few points (ordinary, zero, huge and tiny arguments) and used
 * as an isosurface's function, so every input is compiled, folded and run.
 * Any input must end in a Scene or a diagnostic, without a sanitizer
 * report; a runaway sum() must stop at FN_MAX_LOOP rounds. */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static const char head[] = "#declare G = function(q) { q*2 - 1 }\n#declare F = function(a, b, c) {\n";
static const char tail[] =
	"\n}\n#declare R = F(0.5, -1.25, 3) + F(0, 0, 0) + F(1e300, -1e-300, 7);\n"
	"isosurface { function { F(x, y, z) } }\n";

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	size_t n = sizeof head - 1 + size + sizeof tail - 1;
	uint8_t *text = malloc(n);
	if (!text)
		return 0;
	memcpy(text, head, sizeof head - 1);
	memcpy(text + sizeof head - 1, data, size);
	memcpy(text + sizeof head - 1 + size, tail, sizeof tail - 1);
	Options o;
	Scene *s = fuzz_parse(text, n, &o, 8, 6);
	free(text);
	if (s)
		scene_free(s);
	fuzz_done(&o);
	return 0;
}
