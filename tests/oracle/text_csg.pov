// Tests: text in CSG: letters cut out of a slab (difference), text intersected
// with a sphere, an inverse text in an intersection, and a transparent merge of
// text and a sphere (no inner surfaces), with shadows through the holes.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.3, 2.7, -3.9> look_at <1.25, 0.2, 0> angle 55 }
light_source { <-5.3, 10.1, -9.7> rgb 1 }
light_source { <6.1, 4.3, -4.9> rgb 0.35 }
plane { y, -0.41 pigment { checker rgb 0.9 rgb 0.45 scale 0.47 } }
difference {
	box { <-0.2, -0.4, 0.1>, <2.8, 1.0, 0.6> }
	text { ttf "timrom.ttf" "POV" 1, 0 scale <1, 1, 0.3> translate <0, 0, 0.05> }
	pigment { rgb <0.9, 0.8, 0.6> } finish { phong 0.3 }
}
intersection {
	text { ttf "crystal.ttf" "Qo" 1, 0 }
	sphere { <0.5, 0.4, 0.5>, 0.55 }
	translate <2.9, 0, -0.5>
	pigment { rgb <0.3, 0.9, 0.4> }
}
intersection {
	box { <0, 0, 0>, <0.9, 0.8, 0.3> }
	text { ttf "cyrvetic.ttf" "8" 1, 0 translate <0.2, 0.05, -0.5> inverse }
	rotate y * -25 translate <-1.2, -0.4, 0.9>
	pigment { rgb <0.95, 0.4, 0.35> }
}
merge {
	text { ttf "cyrvetic.ttf" "ix" 0.5, 0 }
	sphere { <0.3, 0.3, 0.25>, 0.2 }
	translate <-0.6, -0.33, -1.1>
	pigment { rgbf <1, 0.6, 0.6, 0.6> }
}
