/* fuzz_parse.c: libFuzzer target for the front end alone (lexer,
 * directives and macros, expressions, the scene parser). Any input must
 * end either in a Scene or in a diagnostic, without a sanitizer report. */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	Options o;
	Scene *s = fuzz_parse(data, size, &o, 160, 120);
	if (s)
		scene_free(s);
	fuzz_done(&o);
	return 0;
}
