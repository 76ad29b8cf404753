// Tests: [inc] [CSG] shapes3.inc's shape macros, part 2: Round_Pyramid_N_out and Round_Pyramid_N_in (filled and wire frame, union and merge), Rounded_Tube and Rounded_Tube_AB, Round_Cylinder_Tube (filled and open), Round_Conic_Torus, Round_Conic_Prism, Half_Hollowed_Rounded_Cylinder1 and Half_Hollowed_Rounded_Cylinder2.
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
object { Round_Pyramid_N_out(6, <0, -0.9, 0>, 0.8, <0, 0.8, 0>, 0.35, 0.08, 1, 0) texture { T1 } At(0, 0) }
object { Round_Pyramid_N_out(4, <0, -0.9, 0>, 0.7, <0.2, 0.8, 0.1>, 0.4, 0.05, 0, 0) texture { T2 } At(1, 0) }
object { Round_Pyramid_N_in(5, <0, -0.9, 0>, 0.7, <0, 0.7, 0>, 0.3, 0.1, 1, 1) texture { T3 } At(2, 0) }
object { Round_Pyramid_N_in(3, <0, -0.9, 0>, 0.5, <0, 0.8, 0>, 0.5, 0.06, 0, 1) texture { T1 } At(3, 0) }
object { Rounded_Tube(0.8, 0.5, 0.1, 1.2, 0) rotate -25*x texture { T2 } translate -0.6*y At(4, 0) }
// row 1
object { Rounded_Tube(0.8, 0.55, 0.12, 0.9, 1) rotate -25*x texture { T3 } translate -0.5*y At(0, 1) }
object { Rounded_Tube_AB(<0, -0.9, 0>, <0.4, 0.7, 0.2>, 0.6, 0.4, 0.08, 0) texture { T1 } At(1, 1) }
object { Round_Cylinder_Tube(<0, -0.8, 0>, <0.3, 0.7, -0.2>, 0.6, 0.15, 1, 0) texture { T2 } At(2, 1) }
object { Round_Cylinder_Tube(<0, -0.8, 0>, <0, 0.6, 0.3>, 0.65, 0.12, 0, 1) texture { T3 } At(3, 1) }
object { Round_Conic_Torus(0.9, 0.35, 0.75, 0.2, 0) rotate -30*x texture { T1 } translate -0.7*y At(4, 1) }
// row 2
object { Round_Conic_Torus(1.0, 0.7, 0.4, 0.15, 1) rotate -30*x texture { T3 } translate -0.7*y At(0, 2) }
object { Round_Conic_Prism(1.1, 0.35, 0.7, 0.8, 0.15, 0) rotate <-20, 30, 0> texture { T2 } translate -0.6*y At(1, 2) }
object { Round_Conic_Prism(0.9, 0.6, 0.4, 0.6, 0, 1) rotate <-20, -30, 0> texture { T3 } translate -0.6*y At(2, 2) }
object { Half_Hollowed_Rounded_Cylinder1(1.8, 0.6, 0.1, 0.5, 0) rotate 25*y texture { T1 } At(3, 2) }
object { Half_Hollowed_Rounded_Cylinder1(1.6, 0.55, 0.12, 0, 1) rotate -25*y texture { T2 } At(4, 2) }
// row 3
object { Half_Hollowed_Rounded_Cylinder2(1.8, 0.6, 0.4, 0.1, 0.5, 0) rotate 25*y texture { T2 } At(1, 3) }
object { Half_Hollowed_Rounded_Cylinder2(1.6, 0.55, 0.35, 0.12, 0.8, 1) rotate <10, -30, 0> texture { T3 } At(3, 3) }
