// Metals and glass from POV-Ray's standard include files: T_Gold_3C (golds.inc), T_Chrome_4D
// (metals.inc), a sphere finished with F_Glass1 and I_Glass1 (glass.inc), named colours from
// colors.inc, on a checker of two colors.inc colours.
//
// Render:  snell  +Iexamples/metals.pov +Ometals.png +W640 +H480 +A0.3
//     or:  povray +Iexamples/metals.pov +Ometals.png +W640 +H480 +A0.3 -D
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }

#include "colors.inc"
#include "metals.inc"
#include "golds.inc"
#include "glass.inc"

camera {
  location <0, 2.8, -8.6>
  right x*image_width/image_height
  look_at <0, 0.9, 0>
  angle 45
}

background { color MidnightBlue }
light_source { <-5, 9, -6> color White }
light_source { <6, 5, -4> color Gray40 }
light_source { <0, 3, 8> color Gray20 }

sphere { <-2.3, 1, 0>, 1 texture { T_Gold_3C } }
sphere { < 0.0, 1, 0.8>, 1 texture { T_Chrome_4D } }
sphere { < 2.3, 1, 0>, 1 pigment { color Col_Glass_Clear } finish { F_Glass1 } interior { I_Glass1 } }

// Small coloured marbles for the metals to reflect.
sphere { <-0.9, 0.3, -1.6>, 0.3 pigment { color Red } finish { phong 0.7 } }
sphere { < 0.9, 0.3, -1.6>, 0.3 pigment { color ForestGreen } finish { phong 0.7 } }
sphere { < 0.0, 0.3, -2.3>, 0.3 pigment { color SkyBlue } finish { phong 0.7 } }

plane { y, 0 pigment { checker color Wheat color DarkSlateGray scale 0.8 } finish { reflection 0.1 } }
