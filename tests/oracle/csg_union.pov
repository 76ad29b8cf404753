// Tests: CSG union of spheres (inner surfaces kept, seen through a transparent member) and a union including a plane.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 2.9, -5.6> look_at <0, 0.9, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
light_source { <4.1, 3.3, -3.2> rgb 0.3 }
union {
  sphere { <-1.6, 1, 0>, 0.8 pigment { rgb <0.9, 0.4, 0.1> } }
  sphere { <-0.9, 1.3, -0.4>, 0.6 pigment { rgbt <0.2, 0.5, 0.9, 0.6> } }
}
union {
  sphere { <1.4, 0.9, 0.2>, 0.9 }
  sphere { <1.4, 1.9, 0.2>, 0.5 }
  pigment { rgb <0.3, 0.8, 0.3> } finish { phong 0.5 }
  translate <0.1, 0, 0>
}
union {
  plane { z, 3.1 }
  sphere { <0, 0.2, 3.1>, 1.2 }
  pigment { rgb <0.7, 0.7, 0.9> }
}
plane { y, 0 pigment { checker rgb 0.85 rgb 0.35 scale 0.77 translate <0.13, 0, 0.29> } }
