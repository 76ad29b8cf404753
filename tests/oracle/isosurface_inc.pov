// Tests: [inc] isosurfaces of functions.inc's internal functions (f_rounded_box, f_superellipsoid, f_heart, f_sphere) under rotate and scale.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 2.6, -5.3> look_at <0, 0.1, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
#include "functions.inc"
isosurface {
  function { f_rounded_box(x, y, z, 0.15, 0.6, 0.4, 0.5) }
  contained_by { box { -0.7, 0.7 } }
  pigment { rgb <0.9, 0.4, 0.3> }
  rotate <10, 33, 0> translate <-1.4, 0.1, 0.3>
}
isosurface {
  function { f_superellipsoid(x, y, z, 0.3, 0.6) }
  contained_by { box { -1.05, 1.05 } }
  max_gradient 3
  pigment { rgb <0.3, 0.8, 0.4> }
  scale 0.55 rotate <0, -21, 0> translate <0.2, 0.0, 0.4>
}
isosurface {
  function { f_heart(x, y, z, 1) }
  contained_by { box { <-1, -1, -1.2>, <1, 1, 1.2> } }
  max_gradient 4.5
  pigment { rgb <0.9, 0.2, 0.4> }
  rotate <-90, 0, 0> scale 0.6 rotate <0, 17, 0> translate <1.5, 0.2, 0.2>
}
isosurface {
  function { f_sphere(x, y, z, 0.31) - 0.04*sin(21*y) }
  contained_by { sphere { 0, 0.4 } }
  max_gradient 2
  pigment { rgb <0.3, 0.4, 0.9> }
  translate <0.45, -0.32, -1.3>
}
plane { y, -0.72 pigment { rgb 0.7 } }
