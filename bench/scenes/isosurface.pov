// Isosurfaces: a rippled torus from functions.inc, a blend of three balls
// made with a user function calling another, a rounded box and a wavy
// floor, with shadows and a mirror finish on one: the function machine and
// the root finder under millions of evaluations.
//
// Render:  povray +Ibench/scenes/isosurface.pov +W640 +H480 +A0.3 -J -D
//     or:  snell  +Ibench/scenes/isosurface.pov +W640 +H480 +A0.3 -J
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }
#include "functions.inc"

camera {
  location <0.4, 3.2, -6.5>
  right x*image_width/image_height
  look_at <0, 0.3, 0>
  angle 50
}
background { rgb <0.5, 0.65, 0.9> }
light_source { <-6, 9, -7> rgb <1, 0.95, 0.85> }
light_source { <7, 5, -3> rgb <0.3, 0.35, 0.45> }

#declare Ball = function(a, b, c, r) { sqrt(a*a + b*b + c*c) - r }
#declare Blend = function {
  -ln(exp(-4*Ball(x - 0.5, y, z, 0.45)) + exp(-4*Ball(x + 0.4, y - 0.2, z, 0.4))
      + exp(-4*Ball(x, y + 0.3, z + 0.45, 0.35)))/4
}

isosurface {
  function { f_torus(x, y, z, 0.9, 0.28) + 0.05*sin(12*atan2(x, z))*cos(9*y) }
  contained_by { box { <-1.3, -0.4, -1.3>, <1.3, 0.4, 1.3> } }
  max_gradient 1.6
  pigment { rgb <0.9, 0.5, 0.2> }
  finish { specular 0.4 }
  rotate <-20, 0, 10> translate <-1.6, 0.6, 0.3>
}
isosurface {
  function { Blend(x, y, z) }
  contained_by { box { -1.2, 1.2 } }
  max_gradient 1.3
  pigment { rgb <0.3, 0.6, 0.9> }
  finish { reflection 0.3 specular 0.6 }
  translate <0.6, 0.6, 0.2>
}
isosurface {
  function { f_rounded_box(x, y, z, 0.12, 0.5, 0.35, 0.4) }
  contained_by { box { -0.6, 0.6 } }
  pigment { rgb <0.4, 0.8, 0.3> }
  rotate <0, 30, 0> translate <2.3, 0.1, -0.6>
}
isosurface {
  function { y - 0.1*sin(3.1*x + 0.4)*cos(2.3*z) }
  contained_by { box { <-7, -0.5, -4>, <7, 0.2, 9> } }
  pigment { checker rgb 0.85 rgb <0.35, 0.4, 0.5> scale 0.7 }
  translate <0, -0.35, 0>
}
