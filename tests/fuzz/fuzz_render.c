/* fuzz_render.c: libFuzzer target for the whole pipeline: parse, analyse
 * the scene, build the BVH and render an 8x6 image on one thread. The
 * trace depth is capped at 4 so that a deep mirror box cannot make one
 * input slow; everything else is what snell does with the file. */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	Options o;
	Scene *s = fuzz_parse(data, size, &o, 8, 6);
	if (s) {
		/* antialiasing on half of the inputs, chosen by the data */
		fuzz_render(s, 8, 6, size > 0 && (data[size - 1] & 1));
		scene_free(s);
	}
	fuzz_done(&o);
	return 0;
}
