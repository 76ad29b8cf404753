/* fuzz_render.c: libFuzzer target for the whole pipeline: parse, analyse
 * the scene, build the BVH and render an 8x6 image on one thread. The
 * trace depth is capped at 4 so that a deep mirror box cannot make one
 * input slow; everything else is what snell does with the file. */
#include "fuzz_common.h"
#include "trace/render.h"
#include "trace/trace.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	Options o;
	Scene *s = fuzz_parse(data, size, &o, 8, 6);
	if (s) {
		if (s->settings.max_trace_level > 4)
			s->settings.max_trace_level = 4;
		TraceOptions topt = {.quality = 9};
		Tracer *tr = tracer_new(s, &topt);
		RenderParams p = {0};
		p.width = 8;
		p.height = 6;
		p.x1 = 7;
		p.y1 = 5;
		p.method = 1;
		p.threshold = 0.3;
		p.depth = 2;
		p.jitter_amount = 1.0;
		p.aa_exponent = 1.0;
		p.threads = 1;
		/* antialiasing on half of the inputs, chosen by the data */
		p.antialias = size > 0 && (data[size - 1] & 1);
		Stats st;
		memset(&st, 0, sizeof st);
		float *img = render_image(tr, &s->camera, &p, &st);
		free(img);
		tracer_free(tr);
		scene_free(s);
	}
	fuzz_done(&o);
	return 0;
}
