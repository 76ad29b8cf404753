# snell: one non-recursive Makefile. src/ has one folder per stage of the
# pipeline (src/README.md); the groups below follow those folders.
ACLOCAL_AMFLAGS = -I m4
AM_CFLAGS = $(AX_CFLAGS)
# Only src/snell is linked with link-time optimisation (configure.ac); every
# other program links the objects' ordinary code.
AM_LDFLAGS = $(NO_LTO_LDFLAGS)
AM_CPPFLAGS = -D_POSIX_C_SOURCE=200809L -I$(top_builddir) -I$(top_srcdir)/src \
	-DSNELL_MODULE_DIR='"$(modulesdir)"'

bin_PROGRAMS = src/snell src/snell-compare
noinst_LIBRARIES = src/libsnell.a

# base: vectors, arena, diagnostics, statistics.
BASE_SRC = \
	src/base/vec.c src/base/vec.h src/base/colour.h \
	src/base/arena.c src/base/arena.h src/base/diag.c src/base/diag.h \
	src/base/stats.c src/base/stats.h src/base/chi2.c src/base/chi2.h \
	src/base/file.c src/base/file.h src/base/bigmem.c src/base/bigmem.h

# geometry: the scene graph, one file per shape, CSG, the BVH.
GEOMETRY_SRC = \
	src/geometry/scene.c src/geometry/scene.h src/geometry/shapes.h \
	src/geometry/sphere.c src/geometry/plane.c src/geometry/box.c \
	src/geometry/cylinder.c src/geometry/torus.c src/geometry/disc.c \
	src/geometry/triangle.c src/geometry/mesh.c src/geometry/polygon.c \
	src/geometry/quadric.c src/geometry/csg.c src/geometry/clip.c src/geometry/clip.h \
	src/geometry/roots.c src/geometry/roots.h src/geometry/prism.c src/geometry/lathe.c \
	src/geometry/superellipsoid.c src/geometry/ovus.c src/geometry/poly.c src/geometry/blob.c \
	src/geometry/bvh.c src/geometry/bvh.h src/geometry/bvh_walk.h \
	src/geometry/function.c src/geometry/function.h src/geometry/fn_internal.c src/geometry/fn_lower.c \
	src/geometry/isosurface.c src/geometry/text.c src/geometry/hfield.c \
	src/geometry/spline.c src/geometry/spline.h \
	src/geometry/bicubic.c src/geometry/julia.c \
	src/geometry/sweep.c src/geometry/parametric.c

# appearance: pigments, normals, patterns and warps, POV-Ray's noise.
APPEARANCE_SRC = \
	src/appearance/pigment.c src/appearance/pigment.h \
	src/appearance/normal.c src/appearance/normal.h \
	src/appearance/image_map.c src/appearance/image_map.h \
	src/appearance/pattern.c src/appearance/pattern.h \
	src/appearance/pavement.c src/appearance/pavement.h \
	src/appearance/fn_pattern.c src/appearance/fn_pattern.h \
	src/appearance/noise.c src/appearance/noise.h src/appearance/noise_rtable.inc

# lang: bytes -> tokens -> directives/expressions -> scene graph.
LANG_SRC = \
	src/lang/lexer.c src/lang/lexer.h src/lang/keywords.c src/lang/keywords.h \
	src/lang/symtab.c src/lang/symtab.h src/lang/directive.c src/lang/directive.h \
	src/lang/expr.c src/lang/expr.h src/lang/parse_api.h \
	src/lang/func_compile.c src/lang/func_compile.h src/lang/parse_iso.c src/lang/parse_text.c \
	src/lang/parse_spline.c src/lang/parse_spline.h \
	src/lang/parser.c src/lang/parse_shapes.c src/lang/parse_texture.c \
	src/lang/parse_pattern.c src/lang/parse_image.c src/lang/parser.h \
	src/lang/parse_camera.c src/lang/parse_atmosphere.c src/lang/fileio.c \
	src/lang/parse_radiosity.c src/lang/parse_media.c src/lang/parse_photons.c

# trace: lighting, the tracer, the camera, the pixel loop.
TRACE_SRC = \
	src/trace/shade.c src/trace/shade.h src/trace/trace.c src/trace/trace.h \
	src/trace/camera.c src/trace/camera.h src/trace/atmosphere.c src/trace/atmosphere.h \
	src/trace/focal.c src/trace/focal.h src/trace/radiosity.c src/trace/radiosity.h \
	src/trace/radiosity_file.c \
	src/trace/media.c src/trace/media.h src/trace/photons.c src/trace/photons.h

# io: options and INI files, image files, the output file.
IO_SRC = \
	src/io/options.h src/io/options.c src/io/anim.h src/io/anim.c \
	src/io/image.h src/io/image.c src/io/image_bridge.h src/io/image_codec.h \
	src/io/image_png.c src/io/image_pnm.c src/io/image_gif.c src/io/image_tga.c

src_libsnell_a_SOURCES = $(BASE_SRC) $(GEOMETRY_SRC) $(APPEARANCE_SRC) \
	$(LANG_SRC) $(TRACE_SRC) $(IO_SRC)

# PNG goes through libpng; PPM, GIF (and pot) and Targa input through
# image_pnm.c, image_gif.c and image_tga.c. Every other image
# format goes through OpenImageIO, whose Debian build loads ~260 shared
# libraries (~0.4 s) -- too slow to link into a renderer that must start in
# milliseconds. So image_oiio.cc, the only C++, is a shared module that
# image.c opens with dlopen when such a file is to be written or read (snell
# starts that on a thread of its own while it renders). It is installed in
# $(pkglibdir); in the build tree image.c finds it beside the program.
modulesdir = $(pkglibdir)
modules_PROGRAMS = src/snell-oiio.so
src_snell_oiio_so_SOURCES = src/io/image_oiio.cc src/io/image_bridge.h src/io/image.h
src_snell_oiio_so_CXXFLAGS = $(AM_CXXFLAGS) -fPIC -fvisibility=hidden
src_snell_oiio_so_LDFLAGS = -shared
src_snell_oiio_so_LDADD = $(OIIO_LIBS)

# The program: main, the pixel loop and the output file, which the tests'
# programs do not link.
src_snell_SOURCES = src/main.c src/trace/render.c src/trace/render.h \
	src/io/output.c src/io/output.h src/io/tile.c src/io/tile.h
src_snell_LDADD = src/libsnell.a -lm
src_snell_LDFLAGS = $(LTO_LDFLAGS)
# A test build (--enable-alloc-inject) routes every allocation snell's own
# code makes through alloc_inject.c, which can fail the N-th one.
if ALLOC_INJECT
src_snell_SOURCES += src/base/alloc_inject.c
src_snell_LDFLAGS += -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=strdup,--wrap=strndup,--wrap=aligned_alloc,--wrap=asprintf
endif

# snell-compare: a tool of its own, which uses only the image files of io/.
src_snell_compare_SOURCES = tools/compare/compare.c
src_snell_compare_LDADD = src/libsnell.a -lm

AM_CXXFLAGS = -std=c++17 -Wall -Wextra $(OIIO_CFLAGS)

dist_man_MANS = doc/snell.1

EXTRA_DIST = autogen.sh README.md grammar examples tests tools bench docs farm .ci

# tests/ is distributed whole; leave out what an in-tree build put there.
dist-hook:
	cd $(distdir) && rm -rf tests/oracle-cache tests/report && \
	find tests examples -name '*.o' -o -name '*.log' -o -name '*.trs' \
		-o -name '.dirstamp' -o -name '.deps' -o -name '__pycache__' | xargs rm -rf
	for p in $(check_PROGRAMS); do rm -f $(distdir)/$$p; done

# ---- tests ---------------------------------------------------------------
# Test cases are data files; the extension picks the driver:
#   .pov  an oracle scene, rendered with povray and snell and compared
#   .cnt  a scene whose ray counts (snell --stats) are checked exactly
TEST_EXTENSIONS = .pov .cnt
TESTS =
XFAIL_TESTS =
check_PROGRAMS =

CNT_LOG_COMPILER = python3 $(top_srcdir)/tests/counts/driver.py
AM_CNT_LOG_FLAGS = $(top_builddir)/src/snell
COUNT_TESTS = \
	tests/counts/base.cnt tests/counts/shadowless.cnt \
	tests/counts/normals.cnt tests/counts/dead-normals.cnt \
	tests/counts/media.cnt tests/counts/dead-media.cnt \
	tests/counts/reflection.cnt tests/counts/refraction.cnt tests/counts/dispersion.cnt tests/counts/dispersion-no-ior.cnt \
	tests/counts/transmission.cnt tests/counts/area-light.cnt \
	tests/counts/antialias.cnt tests/counts/antialias-centres.cnt tests/counts/unreachable-mirror.cnt \
	tests/counts/dead-reflection.cnt tests/counts/dead-transmit.cnt \
	tests/counts/dead-highlights.cnt tests/counts/isosurface.cnt tests/counts/poly-blob.cnt \
	tests/counts/union-split.cnt tests/counts/union-split-all.cnt \
	tests/counts/fog.cnt tests/counts/dead-fog.cnt tests/counts/sky-sphere.cnt tests/counts/focal-blur.cnt \
	tests/counts/text.cnt tests/counts/text-base.cnt \
	tests/counts/radiosity.cnt tests/counts/radiosity-q8.cnt tests/counts/radiosity-load.cnt \
	tests/counts/rainbow.cnt tests/counts/dead-rainbow.cnt \
	tests/counts/projected-through.cnt tests/counts/area-illumination.cnt \
	tests/counts/photons.cnt tests/counts/photons-off.cnt tests/counts/photons-media.cnt tests/counts/photons-media-off.cnt tests/counts/photons-media-none.cnt tests/counts/photons-projected.cnt tests/counts/photons-projected-off.cnt tests/counts/photons-no-target.cnt tests/counts/photons-load.cnt \
	tests/counts/lit-b.cnt tests/counts/crand.cnt tests/counts/irid.cnt \
	tests/counts/uv-mapping.cnt
TESTS += $(COUNT_TESTS)

# The error catalogue (issue 9): each tests/errors/*.err case runs snell on
# a scene and checks the exact message, the exit status and that an existing
# output file is left alone (tests/errors/README).
TEST_EXTENSIONS += .err
ERR_LOG_COMPILER = python3 $(top_srcdir)/tests/errors/driver.py
AM_ERR_LOG_FLAGS = $(top_builddir)/src/snell
ERROR_TESTS = \
	tests/errors/photon-load-bad.err \
	tests/errors/photon-save-folder.err \
	tests/errors/radiosity-from-file.err tests/errors/radiosity-file-garbled.err \
	tests/errors/bicubic-no-type.err tests/errors/bicubic-old-syntax.err tests/errors/bicubic-type2.err tests/errors/julia-quaternion-sin.err tests/errors/julia-slice-t-zero.err \
	tests/errors/mesh2-face-range.err tests/errors/mesh2-texture-range.err tests/errors/mesh2-no-faces.err tests/errors/mesh2-no-vertices.err \
	tests/errors/mesh2-uv-count.err tests/errors/mesh2-normals-missing.err tests/errors/mesh2-normal-index-range.err tests/errors/mesh2-two-textures.err tests/errors/mesh2-zero-normal.err \
	tests/errors/quartic-too-few.err tests/errors/cubic-too-many.err tests/errors/poly-order-range.err \
	tests/errors/blob-degenerate-cylinder.err tests/errors/blob-empty.err tests/errors/polynomial-term-range.err \
	tests/errors/fopen-missing.err tests/errors/read-bad-datum.err tests/errors/read-from-written.err \
	tests/errors/write-to-read.err tests/errors/fopen-mode.err \
	tests/errors/text-font-missing.err tests/errors/text-font-not-ttf.err tests/errors/text-ttf-or-internal.err \
	tests/errors/extent-not-object.err \
	tests/errors/normal-notype.err tests/errors/normal-bumpsize.err tests/errors/normal-slopechecker.err \
	tests/errors/normal-cmapnormal.err tests/errors/normal-commaafter.err tests/errors/normal-avgnomap.err \
	tests/errors/normal-coordsbumps.err tests/errors/normal-imagenormal.err \
	tests/errors/texture-layer-over-patterned.err tests/errors/texture-patterned-over-layer.err \
	tests/errors/texture-pattern-no-map.err tests/errors/texture-default-patterned.err \
	tests/errors/texture-pigment-over-patterned.err \
	tests/errors/uv-mapping-after-texture.err tests/errors/uv-mapping-not-first.err \
	tests/errors/uv-mapping-sky-sphere.err tests/errors/uv-mapping-function.err \
	tests/errors/media-method.err tests/errors/media-eccentricity.err tests/errors/media-samples-order.err \
	tests/errors/density-file-missing.err \
	tests/errors/declare-sets-local.err \
	tests/errors/clip-empty.err tests/errors/clip-linked.err tests/errors/clip-textured.err \
	tests/errors/cutaway-not-intersection.err tests/errors/cutaway-on-shape.err \
	tests/errors/array-huge-index.err \
	tests/errors/iso-max-gradient.err \
	tests/errors/rainbow-arc-falloff.err tests/errors/rainbow-direction-zero.err tests/errors/rainbow-arc-range.err \
	tests/errors/projected-through-twice.err tests/errors/projected-through-texture.err \
	tests/errors/light-group-modifier.err \
	tests/errors/function-args-in-function.err \
	tests/errors/function-pigment-params.err \
	tests/errors/trace-normal-not-vector.err \
	tests/errors/inside-not-object.err \
	tests/errors/spline-empty.err \
	tests/errors/spline-call-kind.err \
	tests/errors/sweep-too-few.err tests/errors/sweep-no-spline.err \
	tests/errors/function-not.err \
	tests/errors/function-div-zero.err \
	tests/errors/function-arg-count.err \
	tests/errors/function-undeclared.err \
	tests/errors/array-negative-index.err \
	tests/errors/array-out-of-range.err \
	tests/errors/array-size-zero.err \
	tests/errors/array-too-large.err \
	tests/errors/array-unset.err \
	tests/errors/tiles-no-tile2.err tests/errors/tiles-no-first.err tests/errors/interior-texture-alone.err \
	tests/errors/bad-component.err \
	tests/errors/binary-garbage.err \
	tests/errors/bom-error.err \
	tests/errors/bom-only.err \
	tests/errors/bom.err \
	tests/errors/braces-20000.err \
	tests/errors/break-outside.err \
	tests/errors/chr-out-of-range.err \
	tests/errors/cr-line-ends.err \
	tests/errors/csg-ident-then-object.err \
	tests/errors/csg-too-deep.err \
	tests/errors/degenerate-cylinder.err \
	tests/errors/division-by-zero.err \
	tests/errors/empty.err \
	tests/errors/error-directive.err \
	tests/errors/error-in-include.err \
	tests/errors/extra-brace.err \
	tests/errors/for-step-zero.err \
	tests/errors/identifier-too-long.err \
	tests/errors/if-depth.err \
	tests/errors/if-too-deep.err \
	tests/errors/image-in-include-dir.err \
	tests/errors/include-depth.err \
	tests/errors/include-folder.err \
	tests/errors/include-too-deep.err \
	tests/errors/input-folder.err tests/errors/input-file-name.err \
	tests/errors/input-missing.err \
	tests/errors/keyword-as-value.err \
	tests/errors/long-line.err \
	tests/errors/look-at-location.err \
	tests/errors/shape-object-then-comma.err \
	tests/errors/camera-type-late.err \
	tests/errors/camera-cylinder-type.err \
	tests/errors/camera-normal.err \
	tests/errors/sky-sphere-empty.err \
	tests/errors/fog-bad-item.err \
	tests/errors/blur-samples-order.err \
	tests/errors/macro-body-error.err \
	tests/errors/macro-depth.err \
	tests/errors/macro-recursion.err \
	tests/errors/macro-too-few-args.err \
	tests/errors/macro-too-many-args.err \
	tests/errors/memory-too-big.err \
	tests/errors/missing-comma.err \
	tests/errors/missing-include.err \
	tests/errors/non-ascii-name.err \
	tests/errors/nul-and-ctrl-z.err \
	tests/errors/number-overflow.err \
	tests/errors/open-comment.err \
	tests/errors/open-if.err \
	tests/errors/open-macro.err \
	tests/errors/open-string.err \
	tests/errors/output-no-folder.err \
	tests/errors/output-read-only.err \
	tests/errors/output-under-file.err \
	tests/errors/parse-only-error.err \
	tests/errors/parse-only.err \
	tests/errors/plane-zero-normal.err \
	tests/errors/self-include.err \
	tests/errors/size-huge.err \
	tests/errors/skipped-if-too-deep.err \
	tests/errors/split-union-intersection.err \
	tests/errors/sqrt-negative.err \
	tests/errors/stats-no-folder.err \
	tests/errors/str-too-wide.err \
	tests/errors/stray-else.err \
	tests/errors/stray-end.err \
	tests/errors/string-too-long.err \
	tests/errors/tab-before-error.err \
	tests/errors/trace-depth.err \
	tests/errors/unclosed-brace.err \
	tests/errors/undeclared-in-if.err \
	tests/errors/unknown-directive.err \
	tests/errors/unknown-option.err \
	tests/errors/parametric-precompute-depth.err \
	tests/errors/utf16.err \
	tests/errors/utf8-before-error.err \
	tests/errors/vector-empty-component.err \
	tests/errors/vector-six-components.err \
	tests/errors/version-include-kept.err \
	tests/errors/while-runaway.err \
	tests/errors/width-negative.err \
	tests/errors/width-zero.err \
	tests/errors/wrong-type-object.err \
	tests/errors/wrong-type-string.err \
	tests/errors/zero-scale.err
# the slope pattern (src/lang/parse_pattern.c)
ERROR_TESTS += \
	tests/errors/slope-altitude-point-at.err tests/errors/slope-zero-length.err \
	tests/errors/slope-zero-range.err tests/errors/tiling-range.err
# the pavement pattern (src/appearance/pavement.c, src/lang/parse_pattern.c)
ERROR_TESTS += \
	tests/errors/pavement-sides.err tests/errors/pavement-tiles.err \
	tests/errors/pavement-pattern.err tests/errors/pavement-only.err
# POV-Ray 1's texture syntax (src/lang/parse_texture.c)
ERROR_TESTS += \
	tests/errors/texture-v1-finish.err tests/errors/texture-v1-crand.err \
	tests/errors/texture-v1-loose-items.err tests/errors/texture-v3-loose-finish.err tests/errors/finish-ior.err \
	tests/errors/texture-v3-bare-float.err
# radiosity (src/lang/parse_radiosity.c)
ERROR_TESTS += \
	tests/errors/rad-count-over-pool.err tests/errors/rad-direction-pool.err \
	tests/errors/rad-importance-range.err tests/errors/rad-load-file.err \
	tests/errors/rad-nearest-apt.err \
	tests/errors/rad-pretrace-order.err tests/errors/rad-reuse-order.err \
	tests/errors/rad-reuse-adjust.err
# mesh_camera (src/lang/parse_camera.c)
ERROR_TESTS += \
	tests/errors/mesh-camera-zero-rays.err tests/errors/mesh-camera-method.err tests/errors/mesh-triangle-texture-body.err tests/errors/mesh-triangle-texture-modifier.err \
	tests/errors/mesh-camera-method2-rays.err tests/errors/mesh-camera-smooth.err \
	tests/errors/mesh-camera-no-mesh.err tests/errors/mesh-camera-not-a-mesh.err \
	tests/errors/mesh-camera-too-many-rays.err
# photons (src/lang/parse_photons.c)
ERROR_TESTS += \
	tests/errors/photons-save-file.err tests/errors/photons-load-file.err \
	tests/errors/dispersion-samples.err tests/errors/photons-media-steps.err tests/errors/photons-media-factor.err tests/errors/photons-gather-order.err
# the include libraries (tests/include)
ERROR_TESTS += tests/errors/math-inc-histogram.err
# arguments and names (src/lang/expr.c, src/lang/directive.c)
ERROR_TESTS += tests/errors/args-comparison.err tests/errors/declare-macro-name.err \
	tests/errors/macro-over-float.err
TESTS += $(ERROR_TESTS)

# Include-library values: each tests/include/*.val calls the macros and
# functions of POV-Ray's include files and must print what POV-Ray printed
# (its .expected file, written by tests/include/update-expected.sh).
TEST_EXTENSIONS += .val
VAL_LOG_COMPILER = $(SHELL) $(top_srcdir)/tests/include-driver.sh
AM_VAL_LOG_FLAGS = $(top_builddir)
INCLUDE_TESTS = \
	tests/include/math_inc.val tests/include/transforms_inc.val tests/include/functions_inc.val \
	tests/include/shapes_inc.val tests/include/extents.val tests/include/lookups.val
TESTS += $(INCLUDE_TESTS)

# Oracle scenes: each tests/oracle/*.pov is one test, run through
# snell-compare against povray. The list is generated (see list.am).
include $(top_srcdir)/tests/oracle/list.am
POV_LOG_COMPILER = $(SHELL) $(top_srcdir)/tests/oracle-driver.sh
AM_POV_LOG_FLAGS = $(top_builddir)
TESTS += $(ORACLE_TESTS)
XFAIL_TESTS += $(ORACLE_XFAIL)
# The report is rebuilt by every check; POV-Ray's cached pictures depend
# only on the scenes and POV-Ray, so they survive `make clean`.
clean-local: clean-oracle-report
distclean-local: distclean-oracle-cache
clean-oracle-report:
	rm -rf tests/report
distclean-oracle-cache:
	rm -rf tests/oracle-cache
.PHONY: clean-oracle-report distclean-oracle-cache
# snell-compare against stand-in renderers: a pass, a miss, each exit
# status, the bar options, the cache and the report.
TESTS += tests/compare/selftest.sh

# (EXTRA_DIST carries the whole tests/ folder.)

# POV-Ray's own sample scenes (package povray-examples) as a test: each
# must parse, or be refused by name ("... is not supported yet"), or be one
# POV-Ray refuses too (tests/corpus/povray-failures.txt). Not part of
# `make check`: it needs the package and takes a few minutes.
check-corpus: all
	$(SHELL) $(top_srcdir)/tests/corpus/check-corpus.sh $(top_builddir)/src/snell
.PHONY: check-corpus

# Numerical stability (issue 6): each .test runs one check of check.py.
STABILITY_TESTS = \
	tests/stability/invariance.test tests/stability/finite.test \
	tests/stability/vanish.test tests/stability/mirrors.test \
	tests/stability/analytic.test tests/stability/poly_blob.test tests/stability/text.test \
	tests/stability/hfield.test tests/stability/patch_fractal.test \
	tests/stability/sweep.test
# The hard cases POV-Ray gets right are oracle scenes like any other.
STABILITY_TESTS += \
	tests/stability/grazing.pov tests/stability/touching.pov \
	tests/stability/inside_mirror.pov tests/stability/light_in_glass.pov \
	tests/stability/bubble.pov tests/stability/huge_ground.pov \
	tests/stability/facing_mirrors.pov tests/stability/iso_inside.pov \
	tests/stability/text_grazing.pov tests/stability/patch_grazing.pov \
	tests/stability/sweep_grazing.pov
TESTS += $(STABILITY_TESTS)

# The BVH against a brute-force loop (cmocka).
if HAVE_CMOCKA
check_PROGRAMS += tests/unit/test_bvh
TESTS += tests/unit/test_bvh
tests_unit_test_bvh_SOURCES = tests/unit/test_bvh.c
tests_unit_test_bvh_CFLAGS = $(AM_CFLAGS) $(CMOCKA_CFLAGS)
tests_unit_test_bvh_LDADD = src/libsnell.a $(CMOCKA_LIBS) -lm
# the test counts allocations to show that a traversal makes none
tests_unit_test_bvh_LDFLAGS = $(NO_LTO_LDFLAGS) -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc
endif

# POV-Ray's noise pinned to the bit, and its paired forms against it (cmocka).
if HAVE_CMOCKA
check_PROGRAMS += tests/unit/test_noise
TESTS += tests/unit/test_noise
tests_unit_test_noise_SOURCES = tests/unit/test_noise.c
tests_unit_test_noise_CFLAGS = $(AM_CFLAGS) $(CMOCKA_CFLAGS)
tests_unit_test_noise_LDADD = src/libsnell.a $(CMOCKA_LIBS) -lm
endif

# Shape properties over scales 1e-8..1e8 and exact POV-Ray definitions (cmocka).
if HAVE_CMOCKA
check_PROGRAMS += tests/unit/test_shapes
TESTS += tests/unit/test_shapes
tests_unit_test_shapes_SOURCES = tests/unit/test_shapes.c
tests_unit_test_shapes_CFLAGS = $(AM_CFLAGS) $(CMOCKA_CFLAGS)
tests_unit_test_shapes_LDADD = src/libsnell.a $(CMOCKA_LIBS) -lm
tests_unit_test_shapes_LDFLAGS = $(NO_LTO_LDFLAGS) -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc
endif

# The tracer: shape properties over scales, and shading against closed
# forms and POV-Ray's measured values (cmocka).
if HAVE_CMOCKA
check_PROGRAMS += tests/unit/test_geometry tests/unit/test_tracer
TESTS += tests/unit/test_geometry tests/unit/test_tracer
tests_unit_test_geometry_SOURCES = tests/unit/test_geometry.c
tests_unit_test_geometry_CFLAGS = $(AM_CFLAGS) $(CMOCKA_CFLAGS)
tests_unit_test_geometry_LDADD = src/libsnell.a $(CMOCKA_LIBS) -lm
tests_unit_test_tracer_SOURCES = tests/unit/test_tracer.c
tests_unit_test_tracer_CFLAGS = $(AM_CFLAGS) $(CMOCKA_CFLAGS)
tests_unit_test_tracer_LDADD = src/libsnell.a $(CMOCKA_LIBS) -lm
endif

# Options (every switch and key, order, INI sections, bad options) and
# image files (round trips, 16 bits, rounding, failed writes) (cmocka).
if HAVE_CMOCKA
check_PROGRAMS += tests/unit/test_options tests/unit/test_image
TESTS += tests/unit/test_options tests/unit/test_image
tests_unit_test_options_SOURCES = tests/unit/test_options.c
tests_unit_test_options_CFLAGS = $(AM_CFLAGS) $(CMOCKA_CFLAGS)
tests_unit_test_options_LDADD = src/libsnell.a $(CMOCKA_LIBS) -lm
# the test is not beside the module, so it is told where it is
tests_unit_test_image_SOURCES = tests/unit/test_image.c
tests_unit_test_image_CPPFLAGS = $(AM_CPPFLAGS) -DTEST_MODULE='"$(abs_top_builddir)/src/snell-oiio.so"'
tests_unit_test_image_CFLAGS = $(AM_CFLAGS) $(CMOCKA_CFLAGS)
tests_unit_test_image_LDADD = src/libsnell.a $(CMOCKA_LIBS) -lm
endif

# Front end: exact token and diagnostic cases, one data file each (input,
# then "==== expect exit N ====" and the exact output), run through
# tests/frontcheck; the grammar check; lexer and expression unit tests.
TEST_EXTENSIONS += .tok .diag
TOK_LOG_COMPILER = $(SHELL) $(top_srcdir)/tests/front-driver.sh
AM_TOK_LOG_FLAGS = $(top_builddir)/tests/frontcheck
DIAG_LOG_COMPILER = $(SHELL) $(top_srcdir)/tests/front-driver.sh
AM_DIAG_LOG_FLAGS = $(top_builddir)/tests/frontcheck
check_PROGRAMS += tests/frontcheck
tests_frontcheck_SOURCES = tests/frontcheck.c
tests_frontcheck_LDADD = src/libsnell.a -lm
FRONT_TESTS = \
	tests/lexer/bom-words.tok \
	tests/lexer/comments.tok \
	tests/lexer/directives.tok \
	tests/lexer/illegal-char.tok \
	tests/lexer/numbers.tok \
	tests/lexer/open-comment.tok \
	tests/lexer/open-string.tok tests/lexer/string-backslash-eol.tok \
	tests/lexer/punct.tok \
	tests/lexer/strings.tok \
	tests/lexer/whitespace.tok \
	tests/parse/array-bounds.diag tests/parse/text-non-ascii.diag \
	tests/parse/light-type-last-wins.diag tests/parse/rainbow-declared.diag tests/parse/render-stream.diag tests/parse/macro-commas-multiline-string.diag \
	tests/parse/lazy-macro-arg.diag \
	tests/parse/functions-internal.diag \
	tests/parse/functions-inc.diag \
	tests/parse/functions-pigment.diag \
	tests/parse/splines.diag \
	tests/parse/functions-internal-more.diag \
	tests/parse/functions-loop-inline.diag \
	tests/parse/functions-register.diag \
	tests/parse/functions.diag \
	tests/parse/args-no-commas.diag \
	tests/parse/bad-component.diag \
	tests/parse/camera-angle.diag \
	tests/parse/camera-fisheye-angle.diag \
	tests/parse/camera-spherical-angles.diag \
	tests/parse/fog-declared.diag \
	tests/parse/camera-order-mirror.diag \
	tests/parse/camera-ortho-quirk.diag \
	tests/parse/camera-twice.diag \
	tests/parse/fractal-exponent-range.diag \
	tests/parse/case-sensitive.diag \
	tests/parse/csg-empty.diag \
	tests/parse/csg-unsupported-child.diag \
	tests/parse/declare-no-semicolon.diag \
	tests/parse/declare-reserved.diag \
	tests/parse/deep-nesting.diag \
	tests/parse/directives.diag \
	tests/parse/endless-loop.diag \
	tests/parse/error-directive.diag \
	tests/parse/expr-colours.diag \
	tests/parse/expr-functions.diag \
	tests/parse/expr-vturbulence.diag \
	tests/parse/expr-operators.diag \
	tests/parse/expr-strings.diag \
	tests/parse/extra-brace.diag \
	tests/parse/fractal-exponent.diag \
	tests/parse/global-settings.diag \
	tests/parse/keyword-in-block.diag \
	tests/parse/lazy-macro-call.diag \
	tests/parse/lazy-used.diag \
	tests/parse/light-colour-promoted.diag \
	tests/parse/light-radius-before-spot.diag \
	tests/parse/light-radius-no-spot.diag \
	tests/parse/lights.diag \
	tests/parse/list-colour-map.diag \
	tests/parse/macro-args.diag \
	tests/parse/macro-arity.diag \
	tests/parse/macro-recursion.diag \
	tests/parse/missing-brace.diag \
	tests/parse/missing-include.diag \
	tests/parse/missing-semicolon.diag \
	tests/parse/mortar-not-brick.diag \
	tests/parse/no-version.diag \
	tests/parse/pattern-facets-pigment.diag \
	tests/parse/pattern-magnet-julia.diag \
	tests/parse/repeat-two-axes.diag \
	tests/parse/object-ident-statement.diag \
	tests/parse/old-statements.diag \
	tests/parse/semicolon-in-block.diag \
	tests/parse/srgb-before-gamma.diag \
	tests/parse/stray-hash.diag \
	tests/parse/declared-pigment-map.diag \
	tests/parse/pattern-function.diag \
	tests/parse/texture-map.diag \
	tests/parse/texture-patterned.diag \
	tests/parse/unclosed-if.diag \
	tests/parse/undeclared.diag \
	tests/parse/undef-element.diag \
	tests/parse/unknown-in-block.diag \
	tests/parse/parametric-bare.diag \
	tests/parse/vector-commas.diag \
	tests/parse/version-from-include.diag \
	tests/parse/version-late.diag \
	tests/parse/version-no-hash.diag \
	tests/parse/version-too-new.diag \
	tests/parse/vector-no-commas.diag \
	tests/parse/version36.diag \
	tests/parse/warp-cubic.diag
TESTS += $(FRONT_TESTS) tests/grammar-check.sh
# src/'s folders include only what their READMEs allow, with no cycle.
TESTS += tests/layout-check.sh
if HAVE_CMOCKA
check_PROGRAMS += tests/unit/test_lexer tests/unit/test_expr
TESTS += tests/unit/test_lexer tests/unit/test_expr
tests_unit_test_lexer_SOURCES = tests/unit/test_lexer.c
tests_unit_test_lexer_CFLAGS = $(AM_CFLAGS) $(CMOCKA_CFLAGS)
tests_unit_test_lexer_LDADD = src/libsnell.a $(CMOCKA_LIBS) -lm
tests_unit_test_expr_SOURCES = tests/unit/test_expr.c
tests_unit_test_expr_CFLAGS = $(AM_CFLAGS) $(CMOCKA_CFLAGS)
tests_unit_test_expr_LDADD = src/libsnell.a $(CMOCKA_LIBS) -lm
endif

# Threads and partial renders give identical pixels (issue 5).
TESTS += tests/render/determinism.test
TESTS += tests/render/focal-determinism.test
TESTS += tests/render/media-determinism.test
TESTS += tests/render/crand-determinism.test

# Out of memory at each allocation of a small scene: a clean message, no
# leak, the output left alone (issue 9; runs in --enable-alloc-inject
# builds, skips in others).
TESTS += tests/render/alloc-fail.test

# SIGINT and SIGTERM stop a long render within a second, exit 128 + the
# signal and leave the existing output file alone (issue 9).
TESTS += tests/render/signals.test

# OpenImageIO is loaded only for a file libpng and image_pnm.c do not
# handle, and a module that will not load is a clean error.
TESTS += tests/render/bridge.test

# issue 2's done-when, end to end
TESTS += tests/cli/done-when.test
# PNG transfer tags (gAMA, sRGB) as POV-Ray writes them
TESTS += tests/cli/gamma-tags.test
# #fopen, #read, #write, #fclose: the bytes written and the values read are POV-Ray's; photon map files in POV-Ray's layout
TESTS += tests/cli/fileio.test tests/cli/photon-file.test
# the radiosity cache file (+RFI, +RFO) in POV-Ray's layout, both ways
TESTS += tests/cli/radiosity-file.test
# +FNg: grey PNG output as POV-Ray writes it
TESTS += tests/cli/grey-output.test

# Image files in (issue 15): oracle scenes reading the small pictures that
# tests/images/make-images.py writes into tests/image-files/ of the build
# tree (the scenes name them relative to it, where the tests run), the
# errors a bad image file gives, and the one-load-per-file cache.
IMAGE_TESTS = \
	tests/images/image_png.pov tests/images/image_formats.pov \
	tests/images/image_formats_oiio.pov tests/images/image_alpha.pov \
	tests/images/image_interpolate.pov tests/images/image_maptypes.pov \
	tests/images/image_gamma.pov tests/images/image_legacy.pov \
	tests/images/image_gamma36.pov tests/images/image_working22.pov \
	tests/images/image_working_srgb.pov \
	tests/images/hfield_png.pov tests/images/hfield_formats.pov \
	tests/images/hfield_smooth.pov tests/images/hfield_csg.pov \
	tests/images/bump_map.pov tests/images/material_map.pov \
	tests/images/image_pattern.pov tests/images/image_repeat.pov \
	tests/images/image_palette_formats.pov tests/images/hfield_palette.pov
TESTS += $(IMAGE_TESTS) tests/images/cache.test tests/images/tga-zero-size.test tests/images/huge-header.test \
	tests/errors/image-missing.err tests/errors/image-not-png.err \
	tests/errors/image-sys.err tests/errors/image-filter-not-mapped.err \
	tests/errors/image-bad-extension.err tests/errors/image-map-type.err \
	tests/errors/image-iff.err \
	tests/errors/hfield-missing.err tests/errors/hfield-pot-missing.err tests/errors/hfield-iff.err \
	tests/errors/hfield-function-size.err tests/errors/hf-gray-16.err \
	tests/errors/map-normal-empty.err \
	tests/errors/map-pigment-empty.err \
	tests/errors/map-slope-too-many.err \
	tests/errors/map-texture-too-many.err \
	tests/errors/material-map-empty.err \
	tests/errors/image-repeat-zero.err tests/errors/image-pattern-missing.err \
	tests/errors/image-gif-bad.err tests/errors/image-tga-bad.err
check_DATA = tests/image-files/stamp
tests/image-files/stamp: $(top_srcdir)/tests/images/make-images.py
	$(AM_V_GEN)python3 $(top_srcdir)/tests/images/make-images.py tests/image-files
# photons' save_file and load_file name files relative to the working
# folder, as POV-Ray opens them: the scenes that use them find their folder
# here, under the build folder the tests run in, and the map to load beside
# them (photons_load.ph, saved by POV-Ray 3.7.0.10).
check_DATA += tests/photon-files/photons_load.ph tests/radiosity-files/radiosity-load.rca
tests/radiosity-files/radiosity-load.rca: $(top_srcdir)/tests/counts/radiosity-load.rca
	$(AM_V_GEN)mkdir -p tests/radiosity-files && cp $(top_srcdir)/tests/counts/radiosity-load.rca $@
tests/photon-files/photons_load.ph: $(top_srcdir)/tests/oracle/photons_load.ph
	$(AM_V_GEN)mkdir -p tests/photon-files && cp $(top_srcdir)/tests/oracle/photons_load.ph $@
clean-local: clean-image-files
clean-image-files:
	rm -rf tests/image-files tests/photon-files tests/radiosity-files
.PHONY: clean-image-files

# Animation (issue 20): the clock and frame identifiers and the file names
# exactly POV-Ray's, the frame loop, and frames 1..4 of an animated scene
# against POV-Ray's.
TESTS += tests/anim/values.test tests/anim/loop.test tests/anim/frames.test
# Tiles stitch into the single render's file, byte for byte; motion blur
# is the linear average of its subframes.
TESTS += tests/anim/tiles.test tests/anim/motion-blur.test tests/anim/motion-blur-stats.test
# The farm recipes on the real engines: GNU Parallel with -j2 (and its
# --sshlogin path), and a one-node Slurm cluster the test starts and stops.
TESTS += tests/anim/parallel.test tests/anim/slurm.test

# every input a fuzzer crashed on (issue 9)
TESTS += tests/fuzz/regress.test

# Shape and CSG scenes against POV-Ray (issue 5).
SHAPE_TESTS = \
	tests/shapes/shapes_csg.pov tests/shapes/shapes_disc_box.pov \
	tests/shapes/shapes_each.pov tests/shapes/shapes_invariance.pov \
	tests/shapes/shapes_merge_glass.pov tests/shapes/shapes_mesh_open.pov \
	tests/shapes/shapes_textured_mesh.pov
TESTS += $(SHAPE_TESTS)

# The finished examples must match POV-Ray at the oracle bar too.
EXAMPLE_TESTS = \
	examples/csg.pov \
	examples/glass.pov \
	examples/metals.pov \
	examples/mirror.pov \
	examples/nested.pov \
	examples/spiral.pov \
	examples/spotlights.pov
TESTS += $(EXAMPLE_TESTS)

# The performance regression check (issue 22): instruction counts on small
# bench scenes against tests/perf/baseline.txt (tests/perf/README.md).
TEST_EXTENSIONS += .perf
PERF_LOG_COMPILER = $(SHELL) $(top_srcdir)/tests/perf/driver.sh
AM_PERF_LOG_FLAGS = $(top_builddir)/src/snell
PERF_TESTS = tests/perf/sombrero.perf tests/perf/difference200.perf \
	tests/perf/nested.perf tests/perf/field.perf tests/perf/noise.perf \
	tests/perf/isosurface.perf tests/perf/function_pattern.perf \
	tests/perf/caustics.perf tests/perf/radiosity.perf
TESTS += $(PERF_TESTS)
