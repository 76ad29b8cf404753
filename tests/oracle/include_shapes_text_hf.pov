// Tests: [inc] [CSG] shapes.inc's text and mesh macros: Bevelled_Text (union and merge), Circle_Text (upright, inverted, each justification), Circle_Text_Valigned, and the HF macros HF_Square, HF_Sphere, HF_Cylinder and HF_Torus as mesh2 (flat and smooth, uv height and uv texture); (HF_Square written to a file and included: tests/include/shapes_inc.val).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "shapes.inc"
camera { location <0.2, 5.3, -12.9> look_at <0.1, 0.4, 0> angle 50 }
light_source { <-5.3, 10.1, -9.2> color rgb 1 }
light_source { <6.1, 4.2, -7.9> color rgb 0.35 }
background { color rgb <0.1, 0.12, 0.2> }
plane { y, -1.63 pigment { checker rgb 0.8 rgb 0.55 scale 1.37 } }
#declare T1 = texture { pigment { rgb <0.9, 0.35, 0.2> } finish { phong 0.5 } }
#declare T2 = texture { pigment { rgb <0.25, 0.6, 0.9> } finish { specular 0.4 } }
#declare T3 = texture { pigment { gradient x color_map { [0 rgb <1, 0.8, 0.2>] [1 rgb <0.2, 0.4, 1>] } } finish { phong 0.4 } }

object { Bevelled_Text("timrom.ttf", "Snell", 6, 35, 0.08, 0.4, 0, 0) scale 1.1 rotate -20*x texture { T1 } translate <-5.3, 2.2, 2.5> }
object { Bevelled_Text("cyrvetic.ttf", "3.7", 5, 40, 0.1, 0.5, 0.02, 1) scale 1.2 rotate <-20, 15, 0> texture { T2 } translate <0.8, 2.1, 2.2> }
object { Circle_Text("timrom.ttf", "Around", 0.6, 0.02, 0.2, 1.1, 0, Align_Center, 90) texture { T2 } translate <-3.9, -0.6, 0.7> }
object { Circle_Text("cyrvetic.ttf", "Inside", 0.5, 0.03, 0.2, 1.1, 1, Align_Left, 200) texture { T1 } translate <-1.2, -0.6, 0.7> }
object { Circle_Text("timrom.ttf", "Right", 0.55, 0, 0.2, 1.0, 0, Align_Right, -10) texture { T1 } translate <1.6, -0.6, 0.7> }
object { Circle_Text_Valigned("timrom.ttf", "Valign", 0.5, 0.02, 0.15, 1.0, 0, Align_Center, 90, -90) rotate -30*x texture { T2 } translate <4.4, -0.2, 0.7> }

#declare Fh = function { 0.3*sin(x*4.3 + 0.3)*cos(z*3.1) + 0.2 }
#declare Fu = function { 0.5 + 0.4*sin(x*2*pi*3)*sin(y*pi*2) }
object { HF_Square(Fh, 0, 0, <14, 11>, 0, "", <-1, -0.2, -1>, <1, 0.6, 1>) texture { T1 } rotate 20*y translate <-4.7, -1.2, -2.4> }
object { HF_Sphere(Fu, 1, 1, <24, 14>, 1, "", <0, 0, 0>, 0.8, 0.3) texture { pigment { checker rgb <0.9, 0.8, 0.2> rgb <0.2, 0.5, 0.9> scale <0.125, 0.25, 1> } finish { phong 0.3 } } translate <-2.2, -0.65, -2.5> }
object { HF_Cylinder(Fu, 1, 0, <24, 8>, 1, "", <0, -0.9, 0>, <0.2, 0.6, 0.2>, 0.55, 0.25) texture { T2 } translate <0.3, -0.6, -2.6> }
object { HF_Torus(Fu, 1, 0, <28, 12>, 0, "", 0.75, 0.3, 0.25) texture { T3 } rotate -35*x translate <2.8, -0.7, -2.6> }
object { HF_Square(Fh, 0, 1, <9, 8>, 1, "", <-0.8, -0.2, -0.8>, <0.8, 0.7, 0.8>) texture { T3 } rotate -25*y translate <5.1, -1.2, -2.2> }
