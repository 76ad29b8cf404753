/* parse_camera.c: `camera { }` -> the Scene's Camera.
 *
 * POV-Ray 3.5+ collects the camera's items first and applies them in one
 * fixed order whatever order the scene wrote (pov-semantics §1.2): the type
 * keyword must come first, then up and right, angle, look_at, the
 * orthographic rescale, focal_point and last the transforms. So parsing
 * fills a CameraSpec (the camera as written) and parse_camera_finish turns
 * the last one into the final vectors. A camera identifier keeps its spec
 * unfinished: `camera { C rotate … }` composes its transforms and finishes
 * once, as POV-Ray does.
 */
#include "lang/parse_api.h"
#include "geometry/shapes.h"

#include <math.h>
#include <string.h>

static const double CAM_PI = 3.14159265358979323846;

static const char *type_name(CameraType t)
{
	switch (t) {
	case CAM_PERSPECTIVE: return "perspective";
	case CAM_ORTHOGRAPHIC: return "orthographic";
	case CAM_FISHEYE: return "fisheye";
	case CAM_ULTRA_WIDE_ANGLE: return "ultra_wide_angle";
	case CAM_OMNIMAX: return "omnimax";
	case CAM_PANORAMIC: return "panoramic";
	case CAM_SPHERICAL: return "spherical";
	case CAM_MESH: return "mesh_camera";
	default: return "cylinder";
	}
}

/* The 10 by 10 uv grid of method 3 (POV-Ray's U_Xref and V_Xref): each
 * face marks the columns its uv box reaches, truncated to tenths and
 * clamped at 9 as POV-Ray does. */
static void mesh_camera_xref(Parse *p, MeshCamera *mc)
{
	const Object *o = mc->meshes[0];
	int n = mc->total[0];
	mc->xwords = (n + 31) / 32;
	mc->xref = arena_alloc(&p->scene->arena, sizeof *mc->xref * (size_t)(20 * (mc->xwords ? mc->xwords : 1)));
	memset(mc->xref, 0, sizeof *mc->xref * (size_t)(20 * mc->xwords));
	for (int i = 0; i < n; i++) {
		MeshFaceView f;
		mesh_face_at(o, i, &f);
		for (int a = 0; a < 2; a++) {
			int c0 = 9, c1 = 0;
			for (int k = 0; k < 3; k++) {
				int c = expr_to_int(f.uv[k][a] * 10);
				c0 = c < c0 ? c : c0;
				c1 = c > c1 ? c : c1;
			}
			c0 = c0 < 9 ? c0 : 9;
			c1 = c1 < 9 ? c1 : 9;
			for (int c = c0; c <= c1; c++)
				if (c >= 0)
					mc->xref[(size_t)(c + 10 * a) * mc->xwords + i / 32] |= 1u << (i % 32);
		}
	}
}

/* mesh_camera = "mesh_camera" "{" float float [ float ] ( "mesh" mesh_body | "mesh2" mesh2_body )
 *     { "mesh" mesh_body | "mesh2" mesh2_body } [ "smooth" ] "}" ;
 * rays per pixel, the face distribution method and the longest camera ray,
 * with POV-Ray's checks of each. */
static void parse_mesh_camera(Parse *p, const PTok *kw, MeshCamera *mc)
{
	parse_open_block(p, kw);
	memset(mc, 0, sizeof *mc);
	SrcLoc at = tok_peek(p)->t.loc;
	double rays = expr_float(p);
	if (!(rays >= 1 && rays < 1e9))
		diag_error(at, "rays per pixel may not be 0 (found %g)", rays);
	mc->rays = (int)rays;
	parse_optional_comma(p);
	at = tok_peek(p)->t.loc;
	double method = expr_float(p);
	if (!(method >= 0 && method < 4))
		diag_error(at, "unrecognized mesh_camera distribution method %g (0, 1, 2 or 3)", method);
	mc->method = (int)method;
	if ((mc->method == 2 || mc->method == 3) && mc->rays != 1)
		diag_error(at, "rays per pixel must be 1 for distribution method %d", mc->method);
	parse_optional_comma(p);
	if (parse_at_float(p))
		mc->max_dist = expr_float(p);
	Object **meshes = NULL;
	int n = 0, cap = 0;
	for (;;) {
		const PTok *t = tok_peek(p);
		if (t->t.kind != TK_KEYWORD || (t->t.code != KW_MESH && t->t.code != KW_MESH2))
			break;
		PTok mk = tok_next(p);
		Object *o = parse_object_item(p, &mk);
		if (!o || !object_is_mesh(o))
			diag_error(mk.t.loc, "a mesh_camera needs a mesh (this is another object)");
		parse_push_object(p, &meshes, &n, &cap, o);
	}
	SrcLoc smooth_at = tok_peek(p)->t.loc;
	mc->smooth = parse_take_kw(p, KW_SMOOTH);
	if (mc->smooth && mc->method != 3)
		diag_error(smooth_at, "smooth can only be used with distribution method 3");
	if (n == 0)
		parse_expected(p, tok_peek(p), "mesh or mesh2");
	parse_close_block(p, kw);
	if (mc->method == 0 && mc->rays > n)
		diag_error(kw->t.loc, "rays per pixel (%d) must be at most the number of meshes (%d) for distribution method 0",
		           mc->rays, n);
	/* the list lives on past the parse: the scene's arena keeps it */
	mc->meshes = arena_alloc(&p->scene->arena, sizeof *mc->meshes * (size_t)n);
	memcpy(mc->meshes, meshes, sizeof *mc->meshes * (size_t)n);
	mc->nmeshes = n;
	mc->total = arena_alloc(&p->scene->arena, sizeof *mc->total * (size_t)n);
	int faces = 0;
	for (int i = 0; i < n; i++)
		mc->total[i] = faces += mesh_index_faces(p->scene, meshes[i]);
	if (mc->method == 3) {
		if (n > 1)
			diag_warning(kw->t.loc, "additional meshes after the first are ignored for distribution method 3");
		mesh_camera_xref(p, mc);
	}
}

/* A camera type keyword (taken) or false. */
static bool parse_camera_type(Parse *p, CameraType *type, bool *is_type, MeshCamera *mesh)
{
	const PTok *t = tok_peek(p);
	*is_type = false;
	if (t->t.kind != TK_KEYWORD)
		return false;
	switch (t->t.code) {
	case KW_PERSPECTIVE: *type = CAM_PERSPECTIVE; break;
	case KW_ORTHOGRAPHIC: *type = CAM_ORTHOGRAPHIC; break;
	case KW_FISHEYE: *type = CAM_FISHEYE; break;
	case KW_ULTRA_WIDE_ANGLE: *type = CAM_ULTRA_WIDE_ANGLE; break;
	case KW_OMNIMAX: *type = CAM_OMNIMAX; break;
	case KW_PANORAMIC: *type = CAM_PANORAMIC; break;
	case KW_SPHERICAL: *type = CAM_SPHERICAL; break;
	case KW_CYLINDER: {
		tok_next(p);
		SrcLoc at = tok_peek(p)->t.loc;
		int n = (int)expr_float(p);
		if (n < 1 || n > 4)
			diag_error(at, "cylinder camera type must be 1, 2, 3 or 4 (found %d)", n);
		*type = (CameraType)(CAM_CYLINDER_1 + n - 1);
		*is_type = true;
		return true;
	}
	case KW_MESH_CAMERA: {
		PTok k = tok_next(p);
		parse_mesh_camera(p, &k, mesh);
		*type = CAM_MESH;
		*is_type = true;
		return true;
	}
	default:
		return false;
	}
	tok_next(p);
	*is_type = true;
	return true;
}

/* camera = "camera" "{" ( IDENT { transform_item } | { camera_type } { camera_item } ) "}" ;
 * camera_type = "perspective" | "orthographic" | "fisheye" | "ultra_wide_angle"
 *     | "omnimax" | "panoramic" | "spherical" | "cylinder" float | mesh_camera ;
 * camera_item = "location" vector | "direction" vector
 *     | "right" vector | "up" vector | "sky" vector | "look_at" vector
 *     | "angle" [ float [ [","] float ] ] | "aperture" float
 *     | "blur_samples" float [ [","] float ] | "focal_point" vector
 *     | "confidence" float | "variance" float | "normal" normal_body | transform_item ;
 * (`angle` takes one float, none only for orthographic, and a second,
 * optional one only for spherical.) */
void parse_camera(Parse *p, const PTok *kw)
{
	parse_open_block(p, kw);
	CameraSpec cs;
	memset(&cs, 0, sizeof cs);
	scene_default_camera(&cs.cam);
	cs.sky = v3(0, 1, 0);
	cs.look_at = v3(0, 0, 1);
	xf_identity(&cs.xf);
	Value *v = parse_leading_ident(p, VAL_CAMERA, "a camera identifier or camera item");
	if (v) {
		cs = *(CameraSpec *)v->ptr;
		for (;;) {
			Transform xf;
			if (!parse_transform_item(p, &xf))
				break;
			xf_compose(&cs.xf, &cs.xf, &xf);
			cs.have_xf = true;
		}
	} else {
		CameraType type;
		bool is_type;
		while (parse_camera_type(p, &type, &is_type, &cs.cam.mesh))
			cs.cam.type = type;
		for (;;) {
			Transform xf;
			if (parse_transform_item(p, &xf)) {
				xf_compose(&cs.xf, &cs.xf, &xf);
				cs.have_xf = true;
				continue;
			}
			SrcLoc at = tok_peek(p)->t.loc;
			if (parse_camera_type(p, &type, &is_type, &cs.cam.mesh))
				diag_error(at, "the camera type `%s` must come before the other camera items",
				           type_name(type));
			PTok k;
			if (!parse_block_keyword(p, kw, &k))
				break;
			switch (k.t.code) {
			case KW_LOCATION: cs.cam.location = expr_vector(p); break;
			case KW_DIRECTION: cs.cam.direction = expr_vector(p); break;
			case KW_RIGHT: cs.cam.right = expr_vector(p); cs.have_right = true; break;
			case KW_UP: cs.cam.up = expr_vector(p); cs.have_up = true; break;
			case KW_SKY: cs.sky = expr_vector(p); break;
			case KW_LOOK_AT: cs.look_at = expr_vector(p); cs.have_look_at = true; break;
			case KW_ANGLE: {
				CameraType t = cs.cam.type;
				double a = 0;
				if (t != CAM_ORTHOGRAPHIC || parse_at_float(p))
					a = expr_float(p);
				if (a < 0)
					diag_error(k.t.loc, "camera angle must not be negative");
				if ((t == CAM_PERSPECTIVE || t == CAM_ORTHOGRAPHIC) && a >= 180)
					diag_error(k.t.loc, "camera angle must be less than 180 degrees");
				cs.have_angle = true;
				cs.angle = a;
				if (t == CAM_SPHERICAL) {
					cs.cam.h_angle = a;
					parse_optional_comma(p);
					cs.cam.v_angle = parse_at_float(p) ? expr_float(p) : a / 2;
					if (cs.cam.v_angle < 0)
						diag_error(k.t.loc, "camera angle must not be negative");
				} else {
					cs.cam.angle = a;
				}
				break;
			}
			case KW_APERTURE: cs.cam.aperture = expr_float(p); break;
			case KW_BLUR_SAMPLES: {
				int lo = (int)expr_float(p);
				if (lo <= 0)
					diag_error(k.t.loc, "blur_samples must be at least 1");
				parse_optional_comma(p);
				int hi = parse_at_float(p) ? (int)expr_float(p) : 0;
				if (hi == 0) {
					cs.cam.blur_samples = lo;
					cs.cam.blur_samples_min = 0;
				} else if (lo > hi) {
					diag_error(k.t.loc, "blur_samples minimum %d is larger than the maximum %d", lo, hi);
				} else {
					cs.cam.blur_samples_min = lo;
					cs.cam.blur_samples = hi;
				}
				break;
			}
			case KW_FOCAL_POINT:
				cs.focal_point = expr_vector(p);
				cs.have_focal_point = true;
				break;
			case KW_CONFIDENCE: {
				double c = expr_float(p);
				if (c > 0 && c < 1)
					cs.cam.confidence = c;
				else
					diag_warning(k.t.loc, "confidence must lie between 0 and 1; default 0.9 used");
				break;
			}
			case KW_VARIANCE: {
				double c = expr_float(p);
				if (c >= 0 && c <= 1)
					cs.cam.variance = c;
				else
					diag_warning(k.t.loc, "variance must lie between 0 and 1; default 1/10000 used");
				break;
			}
			case KW_NORMAL:
				cs.cam.normal = parse_normal(p, cs.cam.normal);
				parse_refuse_uv(NULL, cs.cam.normal, k.t.loc, "the camera's normal");
				if (cs.cam.normal->pat.kind == PAT_SOLID)
					diag_error(k.t.loc, "no normal type given (a normal needs a pattern)");
				cs.normal_at = k.t.loc;
				break;
			default:
				parse_block_error(p, kw, &k);
			}
		}
	}
	parse_close_block(p, kw);
	if (++p->ncameras > 1)
		diag_warning(kw->t.loc, "more than one camera in scene; ignoring previous camera(s)");
	p->camera = cs;
	p->camera_set = true;
	p->camera_loc = kw->t.loc;
}

/* POV-Ray's fixed order (§1.2), whatever order the scene wrote. */
void parse_camera_finish(const CameraSpec *cs, Camera *out, SrcLoc at)
{
	Camera c = cs->cam;
	bool flat = c.type == CAM_PERSPECTIVE || c.type == CAM_ORTHOGRAPHIC;
	if (c.normal && !flat)
		diag_error(cs->normal_at, "a camera normal with the %s camera is not supported yet",
		           type_name(c.type));
	/* the default focal distance: POV-Ray's direction length as last
	 * measured by angle or look_at, else 1 */
	double focal = 1;
	if (flat && cs->have_angle && cs->angle > 0) {
		double rl = v3len(c.right);
		focal = (rl / 2) / tan(cs->angle * CAM_PI / 360);
		c.direction = v3scale(v3norm(c.direction), focal);
	}
	if (cs->have_look_at) {
		double dl = v3len(c.direction), ul = v3len(c.up), rl = v3len(c.right);
		focal = dl;
		double h = v3dot(v3cross(c.up, c.direction), c.right);
		Vec3 d = v3sub(cs->look_at, c.location);
		/* POV-Ray refuses |d|^2 < 1e-10, which rejects any scene scaled
		 * below ~1e-5; the same point means the same to 12 digits here. */
		double m = fmax(v3dot(c.location, c.location), v3dot(cs->look_at, cs->look_at));
		if (v3dot(d, d) == 0 || v3dot(d, d) <= 1e-24 * m)
			diag_error(at, "camera location and look_at are the same point");
		d = v3norm(d);
		Vec3 r = v3cross(cs->sky, d);
		if (v3len(r) < 1e-10) {
			diag_warning(at, "camera location to look_at direction and sky direction should be different");
			r = v3norm(c.right);
		} else {
			r = v3norm(r);
		}
		Vec3 u = v3cross(d, r);
		c.direction = v3scale(d, dl);
		/* as POV-Ray: anything but a right-handed up, direction, right
		 * mirrors, a degenerate one (up along direction, h = 0) too */
		c.right = v3scale(r, rl * (h > 0 ? 1 : -1));
		c.up = v3scale(u, ul);
	}
	if (c.type == CAM_ORTHOGRAPHIC && ((!cs->have_up && !cs->have_right) || cs->have_angle)) {
		double k = v3len(v3sub(cs->look_at, c.location)) / v3len(c.direction);
		c.right = v3scale(c.right, k);
		c.up = v3scale(c.up, k);
	}
	if (cs->have_focal_point)
		focal = v3len(v3sub(cs->focal_point, c.location));
	c.focal_distance = focal == 0 ? 1 : focal;
	if (cs->have_xf) {
		c.location = mat_point(&cs->xf.fwd, c.location);
		c.direction = mat_dir(&cs->xf.fwd, c.direction);
		c.up = mat_dir(&cs->xf.fwd, c.up);
		c.right = mat_dir(&cs->xf.fwd, c.right);
	}
	*out = c;
}
