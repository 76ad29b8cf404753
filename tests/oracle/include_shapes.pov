// Tests: [inc] [CSG] shapes.inc's shape macros, one of each in a grid: Wedge, Spheroid, Supertorus, Supercone, Connect_Spheres, Wire_Box (union and merge), Round_Box, Round_Cylinder, Round_Cone, Round_Cone2, Round_Cone3 (union and merge), Quad, Smooth_Quad, Center_Object and Align_Object, several slanted.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "shapes.inc"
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
object { intersection { Wedge(125) sphere { 0, 0.9 } } rotate 20*y texture { T1 } At(0, 0) }
object { Spheroid(<0, 0.1, 0>, <0.6, 0.9, 0.4>) texture { T2 } rotate 30*z At(1, 0) }
object { Supertorus(0.7, 0.25, 0.4, 1.5, 0.001, 10) rotate -60*x texture { T1 } At(2, 0) }
object { Supercone(<0, -0.9, 0>, 0.8, 0.4, <0.2, 0.8, 0.3>, 0.3, 0.6) texture { T2 } At(3, 0) }
object { Connect_Spheres(<-0.6, -0.8, 0>, 0.35, <0.5, 0.7, 0.2>, 0.2) texture { T1 } At(4, 0) }
// row 1
object { Wire_Box_Union(<-0.7, -0.8, -0.6>, <0.7, 0.6, 0.5>, 0.07) rotate 25*y texture { T2 } At(0, 1) }
object { Wire_Box_Merge(<0.7, 0.6, 0.5>, <-0.7, -0.8, -0.6>, 0.12) rotate -35*y texture { T3 } At(1, 1) }
object { Round_Box_Union(<-0.8, -0.9, -0.5>, <0.7, 0.5, 0.6>, 0.2) rotate 15*y texture { T1 } At(2, 1) }
object { Round_Box_Merge(<-0.6, -0.9, -0.6>, <0.6, 0.6, 0.6>, 0.3) rotate <10, 40, 0> texture { T3 } At(3, 1) }
object { Round_Cylinder_Union(<-0.5, -0.8, 0>, <0.4, 0.7, 0.3>, 0.45, 0.15) texture { T2 } At(4, 1) }
// row 2
object { Round_Cylinder_Merge(<0, -0.9, 0>, <0, 0.6, 0>, 0.6, 0.25) texture { T3 } At(0, 2) }
object { Round_Cone_Union(<0, -0.9, 0>, 0.7, <0.3, 0.7, 0>, 0.3, 0.12) texture { T1 } At(1, 2) }
object { Round_Cone_Merge(<-0.3, -0.9, 0>, 0.3, <0.2, 0.6, 0.2>, 0.6, 0.15) texture { T3 } At(2, 2) }
object { Round_Cone2_Union(<0, -0.9, 0>, 0.6, <0.3, 0.6, 0>, 0.3) texture { T2 } At(3, 2) }
object { Round_Cone2_Merge(<0, -0.9, 0>, 0.3, <0, 0.5, 0.3>, 0.55) texture { T3 } At(4, 2) }
// row 3
object { Round_Cone3_Union(<0, -0.9, 0>, 0.6, <0.3, 0.6, 0>, 0.3) texture { T1 } At(0, 3) }
object { Round_Cone3_Merge(<0, -0.9, 0>, 0.3, <0, 0.5, 0.3>, 0.55) texture { T3 } At(1, 3) }
mesh { Quad(<-0.8, -0.9, 0>, <0.8, -0.9, 0.2>, <0.7, 0.8, 0.5>, <-0.6, 0.6, 0>) texture { T2 } At(2, 3) }
mesh { Smooth_Quad(<-0.8, -0.9, 0>, <-0.4, 0, -1>, <0.8, -0.9, 0.2>, <0.4, 0, -1>, <0.7, 0.8, 0.5>, <0.3, 0.5, -1>, <-0.6, 0.6, 0>, <-0.3, 0.4, -1>) texture { T1 } At(3, 3) }
#declare Lump = union { sphere { <1.3, 2, -0.4>, 0.5 } cylinder { <0.6, 1.5, -0.4>, <2.2, 2.6, 0.3>, 0.2 } }
object { Center_Object(Lump, x + y + z) texture { T2 } At(4, 3) }
object { Align_Object(Lump, <-1, -1, 0>, <0.5, -1.2, 0>) texture { T1 } translate <3.2, 0, 1.2> }
