// Tests: poly, cubic and quartic: shapesq.inc's Torus_40_12 (quartic, sturm on the declared object), Twin_Glob (poly 6, clipped and bounded), a clipped cubic, a poly 2 sphere, a quartic in a CSG difference.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "shapes.inc"
#include "shapesq.inc"
camera { location <0.13, 4.1, -7.3> look_at <0.07, 0.11, 0> angle 55 }
light_source { <-6.3, 9.1, -7.7> rgb 1 }
light_source { <5.1, 4.3, -3.9> rgb 0.4 }
plane { y, -1.03 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
object { Torus_40_12 sturm pigment { rgb <1, 0.35, 0.2> } scale 0.1 rotate <20, 30, 0> translate <-2.1, 0, 1.1> }
poly { 2, <1,0,0,0, 1,0,0, 1,0,-0.5> pigment { rgb <0.3, 0.8, 0.35> } translate <0.3, 0, 1.3> }
object { Twin_Glob sturm clipped_by { box { <-1.2,-1.2,-1.2>, <1.2,1.2,1.2> } } bounded_by { clipped_by }
  pigment { rgb <0.35, 0.4, 1> } scale 0.9 rotate <35, 10, 0> translate <2.0, 0, 1.2> }
cubic { <0,0,0,1, 0,0.8,0, 0,0,0, 0,0,1,0,0,0, 0,1,0,-0.6> sturm
  clipped_by { sphere { 0, 1.2 } } pigment { rgb <0.9, 0.8, 0.3> } rotate <10, 20, 30> translate <-1.0, -0.2, -1.3> }
difference {
  quartic { <1,0,0,0, 2,0,0, 2,0,-104, 0,0,0,0, 0,0,0,0,0,0, 1,0,0,2, 0,56,0,0,0,0, 1,0,-104,0,784> sturm scale 0.09 }
  box { <-1, 0.05, -1>, <1, 1, 1> }
  pigment { rgb <0.9, 0.5, 0.9> } rotate <-20, 0, 0> translate <1.4, -0.5, -1.4>
}
