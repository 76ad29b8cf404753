// Tests: polynomial { N, xyz(i,j,k): c } (the poly written term by term, commas optional, terms not given 0) beside the same surface as a poly; a polynomial of order 5 (POV-Ray's Sturm path); `sturm`.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "shapes.inc"
#include "shapesq.inc"
camera { location <0.13, 4.1, -7.3> look_at <0.07, 0.11, 0> angle 55 }
light_source { <-6.3, 9.1, -7.7> rgb 1 }
light_source { <5.1, 4.3, -3.9> rgb 0.4 }
plane { y, -1.03 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
polynomial { 4, xyz(4,0,0):1, xyz(0,4,0):1, xyz(0,0,4):1, xyz(2,0,0): 0.5 xyz(1,1,0): 0.3, xyz(0,0,0):-0.8
  sturm pigment { rgb <1, 0.35, 0.2> } finish { phong 0.5 } rotate <10, 30, 0> translate <-1.9, 0, 1.0> }
poly { 4, <1,0,0,0, 0,0,0, 0,0,0, 0,0,0,0, 0,0,0,0,0,0, 1,0,0,0, 0,0,0,0,0,0, 1,0,0,0,-0.8> sturm
  pigment { rgb <0.3, 0.8, 0.35> } finish { phong 0.5 } translate <0.2, 0, 1.3> }
// order 5: (x^4 + y^4 + z^4 - 1) (y + 3), a rounded cube and a plane (tilted by the rotate)
polynomial { 5, xyz(4,1,0):1, xyz(4,0,0):3, xyz(0,5,0):1, xyz(0,4,0):3, xyz(0,0,4):3, xyz(0,1,4):1,
  xyz(0,1,0):-1, xyz(0,0,0):-3
  pigment { rgb <0.35, 0.4, 1> } finish { phong 0.5 } scale 0.8 rotate <0, 0, 20> translate <2.0, 0, 0.6> }
