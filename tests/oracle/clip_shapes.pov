// Tests: clipped_by (a plane, a sphere, two objects, a union clipped, a plane made finite) and
// `clipped_by { bounded_by }`; the inner side of a clipped sphere is seen through the cut.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.13, 3.1, -7.3> look_at <0.07, 0.21, 0> angle 52 }
light_source { <-6.3, 9.1, -7.7> rgb 1 }
light_source { <5.1, 4.3, -3.9> rgb 0.4 }
plane { y, -1.03 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
sphere { <-2.2, 0, 0.3>, 0.93 clipped_by { plane { <0.3, 1, -0.4>, 0.21 } }
	pigment { rgb <1, 0.35, 0.2> } }
box { <-0.72, -0.81, -0.69>, <0.77, 0.73, 0.71> clipped_by { sphere { 0, 0.97 } }
	pigment { rgb <0.3, 0.8, 0.35> } translate <0.04, 0, -0.2> }
union {
	sphere { <-0.31, 0, 0>, 0.61 }
	sphere { <0.33, 0.11, 0>, 0.57 }
	clipped_by { box { <-1, -0.37, -1>, <1, 0.43, 1> } sphere { <0, 0, -0.2>, 0.83 } }
	pigment { rgb <0.35, 0.4, 1> }
	translate <2.2, 0, 0.23>
}
plane { <0.1, 0.2, -1>, -1.8 clipped_by { sphere { <-1.1, 1.7, 1.9>, 0.63 } }
	pigment { rgb <1, 0.9, 0.3> } }
cylinder { <0.2, -1.03, 2.3>, <0.2, 1.9, 2.3>, 0.41
	bounded_by { box { <-0.31, -1.1, 1.8>, <0.71, 0.97, 2.8> } }
	clipped_by { bounded_by }
	pigment { rgb <0.9, 0.5, 0.9> } }
