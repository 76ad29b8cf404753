// Tests: standard include files: T_Gold_3C (golds.inc), T_Chrome_4D (metals.inc), F_Glass1/I_Glass1 (glass.inc), colours from colors.inc.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "metals.inc"
#include "golds.inc"
#include "glass.inc"
camera { location <0.3, 2.4, -6.4> look_at <0, 0.8, 0> }
background { color MidnightBlue }
light_source { <-3.7, 6.3, -4.9> color White }
light_source { <4.1, 4.3, -3.2> color Gray50 }
sphere { <-2.1, 0.9, 0>, 0.9 texture { T_Gold_3C } }
sphere { < 0.0, 0.9, 0>, 0.9 texture { T_Chrome_4D } }
sphere { < 2.1, 0.9, 0>, 0.9 pigment { color Col_Glass_Clear } finish { F_Glass1 } interior { I_Glass1 } }
plane { y, 0 pigment { checker color Firebrick color Wheat scale 0.83 translate <0.11, 0, 0.07> } }
