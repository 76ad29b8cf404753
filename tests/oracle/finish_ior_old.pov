// Tests: the pre-3.1 interior items in a finish (ior, caustics, refraction), which POV-Ray moves to the interior of an object whose top texture is plain: a glass sphere with finish { ior refraction }, refraction attenuating what comes through, a union whose finish ior its children take, an interior refraction that a plain texture's finish sets back to 1 and that counts under a patterned texture, and finish caustics moved without the interior's factor of 45.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 2.2, -6> look_at <0, 0.7, 0> }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.5 }
plane { y, 0 pigment { checker color rgb <0.9, 0.8, 0.5> color rgb <0.2, 0.3, 0.6> scale 0.5 translate 0.013 } }
plane { z, 4 pigment { gradient x color_map { [0 rgb <1, 0.3, 0.2>] [0.5 rgb <0.2, 1, 0.3>] [1 rgb <0.2, 0.3, 1>] } scale 1.3 translate 0.011 } }
sphere { <-2.3, 1, 0.4>, 0.9 pigment { rgbf <1, 1, 1, 0.95> } finish { ior 1.5 refraction 1 phong 0.8 } }
sphere { <-0.5, 0.8, -0.3>, 0.75 pigment { rgbf <0.9, 1, 0.9, 0.9> } finish { ior 1.33 refraction 0.6 } }
union {
	sphere { <1.2, 0.6, -0.6>, 0.55 }
	box { <1.9, 0.05, -0.2>, <2.8, 1.4, 0.7> rotate 10*y }
	pigment { rgbf <1, 0.9, 0.8, 0.9> }
	finish { ior 1.7 }
}
sphere { <0.4, 2.2, 1.2>, 0.6 pigment { rgbf <1, 1, 1, 0.9> } interior { ior 1.4 refraction 0.3 } }
sphere { <2.1, 2.3, 1.4>, 0.6
	texture { checker texture { pigment { rgbf <1, 1, 1, 0.9> } } texture { pigment { rgbf <1, 0.6, 0.6, 0.8> } } scale 0.4 translate 0.013 }
	interior { ior 1.4 refraction 0.4 } }
sphere { <-1.6, 2.4, 1.5>, 0.55 pigment { rgbf <0.8, 0.9, 1, 0.9> } finish { ior 1.2 caustics 20 } }
