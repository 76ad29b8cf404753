// stdlib_metals.pov: textures of golds.inc and metals.inc (every third and fourth), one sphere each, lit, over a checkered backdrop they reflect.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "golds.inc"
#include "metals.inc"
camera { orthographic location <0,0,-10> look_at <0,0,0> right x*16 up y*12 }
light_source { <-20, 30, -40> rgb 1 }
plane { z, 3 pigment { checker rgb 0.9 rgb 0.2 } finish { ambient 1 diffuse 0 } }
sphere { 0, 0.95 texture { T_Gold_1A } translate <-7,5,0> }
sphere { 0, 0.95 texture { T_Gold_1D } translate <-5,5,0> }
sphere { 0, 0.95 texture { T_Gold_2B } translate <-3,5,0> }
sphere { 0, 0.95 texture { T_Gold_2E } translate <-1,5,0> }
sphere { 0, 0.95 texture { T_Gold_3C } translate <1,5,0> }
sphere { 0, 0.95 texture { T_Gold_4A } translate <3,5,0> }
sphere { 0, 0.95 texture { T_Gold_4D } translate <5,5,0> }
sphere { 0, 0.95 texture { T_Gold_5B } translate <7,5,0> }
sphere { 0, 0.95 texture { T_Gold_5E } translate <-7,3,0> }
sphere { 0, 0.95 texture { T03 } translate <-5,3,0> }
sphere { 0, 0.95 texture { T06 } translate <-3,3,0> }
sphere { 0, 0.95 texture { T09 } translate <-1,3,0> }
sphere { 0, 0.95 texture { T12 } translate <1,3,0> }
sphere { 0, 0.95 texture { T15 } translate <3,3,0> }
sphere { 0, 0.95 texture { T18 } translate <5,3,0> }
sphere { 0, 0.95 texture { T21 } translate <7,3,0> }
sphere { 0, 0.95 texture { T24 } translate <-7,1,0> }
sphere { 0, 0.95 texture { T_Brass_1A } translate <-5,1,0> }
sphere { 0, 0.95 texture { T_Brass_1E } translate <-3,1,0> }
sphere { 0, 0.95 texture { T_Brass_2D } translate <-1,1,0> }
sphere { 0, 0.95 texture { T_Brass_3C } translate <1,1,0> }
sphere { 0, 0.95 texture { T_Brass_4B } translate <3,1,0> }
sphere { 0, 0.95 texture { T_Brass_5A } translate <5,1,0> }
sphere { 0, 0.95 texture { T_Brass_5E } translate <7,1,0> }
sphere { 0, 0.95 texture { T_Copper_1D } translate <-7,-1,0> }
sphere { 0, 0.95 texture { T_Copper_2C } translate <-5,-1,0> }
sphere { 0, 0.95 texture { T_Copper_3B } translate <-3,-1,0> }
sphere { 0, 0.95 texture { T_Copper_4A } translate <-1,-1,0> }
sphere { 0, 0.95 texture { T_Copper_4E } translate <1,-1,0> }
sphere { 0, 0.95 texture { T_Copper_5D } translate <3,-1,0> }
sphere { 0, 0.95 texture { T_Chrome_1C } translate <5,-1,0> }
sphere { 0, 0.95 texture { T_Chrome_2B } translate <7,-1,0> }
sphere { 0, 0.95 texture { T_Chrome_3A } translate <-7,-3,0> }
sphere { 0, 0.95 texture { T_Chrome_3E } translate <-5,-3,0> }
sphere { 0, 0.95 texture { T_Chrome_4D } translate <-3,-3,0> }
sphere { 0, 0.95 texture { T_Chrome_5C } translate <-1,-3,0> }
sphere { 0, 0.95 texture { T_Silver_1B } translate <1,-3,0> }
sphere { 0, 0.95 texture { T_Silver_2A } translate <3,-3,0> }
sphere { 0, 0.95 texture { T_Silver_2E } translate <5,-3,0> }
sphere { 0, 0.95 texture { T_Silver_3D } translate <7,-3,0> }
sphere { 0, 0.95 texture { T_Silver_4C } translate <-7,-5,0> }
sphere { 0, 0.95 texture { T_Silver_5B } translate <-5,-5,0> }
