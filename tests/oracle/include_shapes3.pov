// Tests: [inc] [CSG] shapes3.inc's shape macros, part 1, one of each in a grid: Segment_of_Object, Segment_of_CylinderRing and Segment_of_Torus (under and over 180 degrees, negative), Round_N_Tube_Polygon (ring and filled), Pyramid_N, Pyramid_N_AB, Column_N, Column_N_AB, Egg_Shape and Egg, Facetted_Sphere, Facetted_Egg_Shape, Facetted_Egg and Ring_Sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "shapes3.inc"
camera { location <0.3, 6.1, -13.7> look_at <0.1, 0.2, 0> angle 48 }
light_source { <-6.3, 11.1, -8.2> color rgb 1 }
light_source { <7.1, 5.2, -6.9> color rgb 0.4 }
background { color rgb <0.1, 0.12, 0.2> }
plane { y, -1.53 pigment { checker rgb 0.8 rgb 0.55 scale 1.37 } }
#declare T1 = texture { pigment { rgb <0.9, 0.35, 0.2> } finish { phong 0.5 } }
#declare T2 = texture { pigment { rgb <0.25, 0.6, 0.9> } finish { specular 0.4 } }
#declare T3 = texture { pigment { rgbf <0.8, 1, 0.7, 0.6> } finish { phong 0.7 } }
#macro At(I, J) translate <-5.1 + 2.55 * I, 0, 3.3 - 2.45 * J> #end

// row 0
object { Segment_of_Object(sphere { 0, 0.9 }, 135) rotate -30*y texture { T1 } At(0, 0) }
object { Segment_of_Object(box { -0.7, 0.7 rotate 20*y }, 250) rotate 10*y texture { T2 } At(1, 0) }
object { Segment_of_CylinderRing(0.9, 0.5, 1.2, 120) rotate <-30, 20, 0> texture { T1 } translate -0.5*y At(2, 0) }
object { Segment_of_CylinderRing(0.9, 0.6, 0.8, -230) rotate -20*x texture { T2 } translate -0.5*y At(3, 0) }
object { Segment_of_Torus(0.7, 0.22, 250) rotate -50*x texture { T1 } At(4, 0) }
// row 1
object { Segment_of_Torus(0.7, 0.2, -100) rotate -50*x texture { T2 } At(0, 1) }
object { Round_N_Tube_Polygon(5, 0.12, 0.8, 0.25, 0, 0) rotate -60*x texture { T1 } At(1, 1) }
object { Round_N_Tube_Polygon(6, 0.1, 0.7, 0.2, 1, 1) rotate -60*x texture { T3 } At(2, 1) }
object { Pyramid_N(6, 0.8, 0.3, 1.6) texture { T2 } translate -0.9*y At(3, 1) }
object { Pyramid_N_AB(5, <0, -0.9, 0>, 0.7, <0.3, 0.8, 0.2>, 0.2) texture { T1 } At(4, 1) }
// row 2
object { Column_N(7, 0.6, 1.5) texture { T3 } translate -0.9*y At(0, 2) }
object { Column_N_AB(4, <-0.3, -0.9, 0>, <0.4, 0.8, 0.1>, 0.45) texture { T2 } At(1, 2) }
object { Egg_Shape(1.3, 0.8) scale 0.7 texture { T1 } At(2, 2) }
object { Egg scale 0.75 texture { T2 } At(3, 2) }
object { Facetted_Sphere(3, 10) scale 0.85 texture { T1 } At(4, 2) }
// row 3
object { Facetted_Egg_Shape(4, 12, 1.2, 0.75) scale 0.7 texture { T2 } At(0, 3) }
object { Facetted_Egg(3, 9) scale 0.75 texture { T3 } At(1, 3) }
object { Ring_Sphere(0.8, 0.85, 0.05, 0.04, 5, 6) texture { T1 } At(2, 3) }
object { Ring_Sphere(0.6, 0.8, 0.07, 0.05, 3, 4) texture { T2 } rotate 30*x At(3, 3) }
