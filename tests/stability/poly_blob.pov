// Stability of the polynomial shapes and blobs (not an oracle scene): a quartic torus (mirror), a
// sextic poly clipped by a box, a glass blob with a negative component and a cylinder component,
// and a cubic, under scale S and shift T. snell's picture must not depend on them:
//   snell +Itests/stability/poly_blob.pov Declare=S=1e-6 ...   Declare=TX=1e7 ...
// POV-Ray's does: see README.md.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
#include "shapes.inc"
#include "shapesq.inc"
#ifndef (S) #declare S = 1; #end
#ifndef (TX) #declare TX = 0; #end
#ifndef (TY) #declare TY = 0; #end
#ifndef (TZ) #declare TZ = 0; #end
#declare T = <TX, TY, TZ>;
camera { location <0.13, 4.1, -7.3> look_at <0.07, 0.11, 0> angle 55 right x*4/3 scale S translate T }
light_source { <-6.3, 9.1, -7.7> rgb 1 scale S translate T }
light_source { <5.1, 4.3, -3.9> rgb 0.4 scale S translate T }
union {
  plane { y, -1.03 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
  object { Torus_40_12 scale 0.1 rotate <20, 30, 0> translate <-2.1, 0, 1.1>
    pigment { rgb <1, 0.35, 0.2> } finish { reflection 0.4 phong 0.5 } }
  object { Twin_Glob clipped_by { box { -1.2, 1.2 } } bounded_by { clipped_by }
    scale 0.9 rotate <35, 10, 0> translate <2.0, 0, 1.2> pigment { rgb <0.35, 0.4, 1> } }
  blob { threshold 0.6
    sphere { <-0.5, 0, 0>, 1.0, 1 }
    sphere { <0.5, 0.1, 0>, 1.0, 1 }
    sphere { <0.1, 0.6, -0.3>, 0.7, -1.5 }
    cylinder { <-0.5, -0.5, 0.5>, <0.7, 0.4, 0.8>, 0.5, 1.2 }
    pigment { rgbf <0.9, 1, 0.9, 0.8> } finish { phong 0.8 } interior { ior 1.4 }
    translate <0.1, 0, -1.1> }
  cubic { <0,0,0,1, 0,0.8,0, 0,0,0, 0,0,1,0,0,0, 0,1,0,-0.6> clipped_by { sphere { 0, 1.2 } }
    rotate <10, 20, 30> translate <-0.6, 0.1, 1.8> pigment { rgb <0.9, 0.8, 0.3> } }
  scale S translate T
}
