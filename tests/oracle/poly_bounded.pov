// Tests: a poly's bounded_by only decides whether a ray tests the shape, and POV-Ray keeps the crossings outside the bound: shapesq.inc's Quartic_Cylinder, bounded by a slab around its flange, shows the spike pointing at the camera (whose rays go on into the bound); the same shape clipped by the slab loses it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "shapes.inc"
#include "shapesq.inc"
camera { location <0.13, 4.1, -7.3> look_at <0.07, 0.11, 0> angle 55 }
light_source { <-6.3, 9.1, -7.7> rgb 1 }
light_source { <5.1, 4.3, -3.9> rgb 0.4 }
plane { y, -1.03 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
object { Quartic_Cylinder sturm bounded_by { box { <-1.1, -0.15, -1.1>, <1.1, 0.15, 1.1> } }
  pigment { rgb <1, 0.35, 0.2> } finish { phong 0.6 } rotate <-60, 5, 0> translate <-1.4, 0.2, 0.6> }
object { Quartic_Cylinder sturm clipped_by { box { <-1.1, -0.15, -1.1>, <1.1, 0.15, 1.1> } }
  pigment { rgb <0.35, 0.4, 1> } finish { phong 0.6 } rotate <-60, 5, 0> translate <1.5, 0.2, 0.6> }
