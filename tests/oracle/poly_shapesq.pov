// Tests: shapesq.inc quartics with sturm: the clipped Helix, Piriform, Bicorn and Lemniscate clipped, Steiner_Surface and Quartic_Cylinder inside intersections.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "shapes.inc"
#include "shapesq.inc"
camera { location <0.13, 4.1, -7.3> look_at <0.07, 0.11, 0> angle 55 }
light_source { <-6.3, 9.1, -7.7> rgb 1 }
light_source { <5.1, 4.3, -3.9> rgb 0.4 }
plane { y, -1.03 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
object { Helix sturm pigment { rgb <1, 0.35, 0.2> } scale 0.6 rotate <-70, 20, 0> translate <-2.1, 0, 1.1> }
object { Bicorn sturm clipped_by { sphere { 0, 1.5 } } pigment { rgb <0.3, 0.8, 0.35> } scale 0.8 translate <0.3, 0, 1.3> }
object { Piriform sturm clipped_by { box { -2, 2 } } pigment { rgb <0.35, 0.4, 1> } rotate <0, 0, 90> translate <2.0, 0, 1.2> }
object { Lemniscate sturm clipped_by { box { -2, 2 } } pigment { rgb <0.9, 0.8, 0.3> } translate <-0.5, 0, -1.5> }
intersection { object { Steiner_Surface sturm } sphere { 0, 1.1 } pigment { rgb <0.4, 0.9, 0.9> } scale 0.8 rotate <20, 40, 0> translate <1.6, -0.1, -1.4> }
intersection { object { Quartic_Cylinder sturm } box { -0.9, 0.9 } pigment { rgb <0.9, 0.5, 0.9> } scale 0.7 rotate <0, -30, 0> translate <-2.4, 0, -1.0> }
