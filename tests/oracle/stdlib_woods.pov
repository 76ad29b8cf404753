// stdlib_woods.pov: the textures of woods.inc (with woodmaps.inc), one sphere each, lit.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "woods.inc"
camera { orthographic location <0,0,-10> look_at <0,0,0> right x*14 up y*10 }
light_source { <-20, 30, -40> rgb 1 }
background { rgb 0.3 }
sphere { 0, 0.95 texture { T_Wood1 } translate <-6,4,0> }
sphere { 0, 0.95 texture { T_Wood2 } translate <-4,4,0> }
sphere { 0, 0.95 texture { T_Wood3 } translate <-2,4,0> }
sphere { 0, 0.95 texture { T_Wood4 } translate <0,4,0> }
sphere { 0, 0.95 texture { T_Wood5 } translate <2,4,0> }
sphere { 0, 0.95 texture { T_Wood6 } translate <4,4,0> }
sphere { 0, 0.95 texture { T_Wood7 } translate <6,4,0> }
sphere { 0, 0.95 texture { T_Wood8 } translate <-6,2,0> }
sphere { 0, 0.95 texture { T_Wood9 } translate <-4,2,0> }
sphere { 0, 0.95 texture { T_Wood10 } translate <-2,2,0> }
sphere { 0, 0.95 texture { T_Wood11 } translate <0,2,0> }
sphere { 0, 0.95 texture { T_Wood12 } translate <2,2,0> }
sphere { 0, 0.95 texture { T_Wood13 } translate <4,2,0> }
sphere { 0, 0.95 texture { T_Wood14 } translate <6,2,0> }
sphere { 0, 0.95 texture { T_Wood15 } translate <-6,0,0> }
sphere { 0, 0.95 texture { T_Wood16 } translate <-4,0,0> }
sphere { 0, 0.95 texture { T_Wood17 } translate <-2,0,0> }
sphere { 0, 0.95 texture { T_Wood18 } translate <0,0,0> }
sphere { 0, 0.95 texture { T_Wood19 } translate <2,0,0> }
sphere { 0, 0.95 texture { T_Wood20 } translate <4,0,0> }
sphere { 0, 0.95 texture { T_Wood21 } translate <6,0,0> }
sphere { 0, 0.95 texture { T_Wood22 } translate <-6,-2,0> }
sphere { 0, 0.95 texture { T_Wood23 } translate <-4,-2,0> }
sphere { 0, 0.95 texture { T_Wood24 } translate <-2,-2,0> }
sphere { 0, 0.95 texture { T_Wood25 } translate <0,-2,0> }
sphere { 0, 0.95 texture { T_Wood26 } translate <2,-2,0> }
sphere { 0, 0.95 texture { T_Wood27 } translate <4,-2,0> }
sphere { 0, 0.95 texture { T_Wood28 } translate <6,-2,0> }
sphere { 0, 0.95 texture { T_Wood29 } translate <-6,-4,0> }
sphere { 0, 0.95 texture { T_Wood30 } translate <-4,-4,0> }
sphere { 0, 0.95 texture { T_Wood31 } translate <-2,-4,0> }
sphere { 0, 0.95 texture { T_Wood32 } translate <0,-4,0> }
sphere { 0, 0.95 texture { T_Wood33 } translate <2,-4,0> }
sphere { 0, 0.95 texture { T_Wood34 } translate <4,-4,0> }
sphere { 0, 0.95 texture { T_Wood35 } translate <6,-4,0> }
