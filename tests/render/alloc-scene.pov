// The scene alloc-fail.test renders with each allocation failing in turn:
// small, but it reaches every stage that allocates (an include, a macro,
// a loop, CSG, a mesh, textures, an area light, antialiasing, the PNG).
#version 3.7;
#include "alloc-scene.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -4> look_at <0, 0.3, 0> }
light_source { <3, 5, -3> rgb 1 area_light x, z, 3, 3 }
#declare Gold = texture { pigment { rgb <1, 0.8, 0.3> } finish { specular 0.5 reflection 0.3 } }
plane { y, 0 pigment { checker rgb 0.2 rgb 0.8 } }
difference {
	box { -0.5, 0.5 }
	sphere { 0, 0.65 }
	texture { Gold }
	translate 0.5 * y
}
object { Ring(1.3, 6) pigment { rgb <0.2, 0.4, 1> } }
mesh {
	triangle { <-2, 0, 1>, <-1, 0, 1>, <-1.5, 1, 1.2> }
	triangle { <1, 0, 1>, <2, 0, 1>, <1.5, 1, 1.2> }
	pigment { rgbf <0.9, 0.9, 1, 0.5> }
}
