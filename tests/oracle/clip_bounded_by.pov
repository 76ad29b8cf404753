// Tests: bounded_by as POV-Ray honours it: a right bound changes nothing, a wrong one cuts whole
// rays (a top-level sphere keeps only the bound's box; a bounded union and a child inside it keep
// the bound object itself, here a sphere; POV-Ray would split an unbounded union and drop the
// child's bound); a clipped difference member (POV-Ray inverts its shape, not
// its clip). The wrongly bounded objects cast no shadow: POV-Ray's shadow cache tests the last
// blocker again without its box, so their shadows depend on the order pixels are rendered in.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.13, 3.1, -7.3> look_at <0.07, 0.21, 0> angle 52 }
light_source { <-6.3, 9.1, -7.7> rgb 1 }
light_source { <5.1, 4.3, -3.9> rgb 0.4 }
plane { y, -1.03 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
sphere { <-2.2, 0, 0.3>, 0.93 bounded_by { box { <-2.71, -0.52, -0.2>, <-1.63, 0.61, 0.77> } }
	pigment { rgb <1, 0.35, 0.2> } no_shadow }
union {
	sphere { <-0.31, 0, 0>, 0.61 bounded_by { sphere { <-0.31, 0.2, 0>, 0.43 } } }
	sphere { <0.33, 0.11, 0>, 0.57 }
	bounded_by { box { <-1.1, -1, -1>, <1.1, 1, 1> } }
	pigment { rgb <0.35, 0.4, 1> } no_shadow
	translate <0.1, 0, 0.23>
}
union {
	box { -0.6, 0.6 rotate <10, 33, 0> }
	cylinder { -y, y, 0.3 translate <0.6, 0, -0.3> }
	bounded_by { sphere { <0, 0.1, 0>, 0.71 } }
	pigment { rgb <0.3, 0.8, 0.35> } no_shadow
	translate <2.2, 0, 0.3>
}
difference {
	box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6> }
	sphere { <0.6, 0.6, -0.6>, 0.7 clipped_by { plane { x, 0.31 } } }
	pigment { rgb <0.9, 0.6, 0.2> }
	rotate y * 17
	translate <-0.8, 1.9, 2.2>
}
sphere { <1.4, 1.8, 2.4>, 0.7 bounded_by { sphere { <1.4, 1.8, 2.4>, 0.81 } } pigment { rgb <0.9, 0.5, 0.9> } }
