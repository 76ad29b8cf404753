// Tests: [inc] isosurface with a box and a sphere container, threshold, max_gradient, f_torus from functions.inc, translate.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 2.1, -4.7> look_at <0, 0.1, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
#include "functions.inc"
isosurface {
  function { f_torus(x, y, z, 1, 0.3) + 0.1*sin(8*x)*sin(8*z) }
  contained_by { box { <-1.5, -0.6, -1.5>, <1.5, 0.6, 1.5> } }
  max_gradient 2.5
  pigment { rgb <0.9, 0.5, 0.2> }
  translate <0.0, 0.35, 0>
}
isosurface {
  function { x*x + y*y + z*z - 0.6 }
  contained_by { sphere { 0, 0.9 } }
  threshold -0.1
  pigment { rgb <0.2, 0.6, 0.9> }
  translate <1.6, 0.3, 1.2>
}
isosurface {
  function { y + 0.2*cos(3*x) }
  contained_by { box { <-3, -1, -1>, <-1.7, 0.4, 1> } }
  pigment { rgb <0.4, 0.8, 0.3> }
}
plane { y, -0.7 pigment { rgb 0.7 } }
