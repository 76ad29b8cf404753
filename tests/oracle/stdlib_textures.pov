// stdlib_textures.pov: the pigment-only textures of textures.inc, one sphere each, lit.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "textures.inc"
camera { orthographic location <0,0,-10> look_at <0,0,0> right x*14 up y*12 }
light_source { <-20, 30, -40> rgb 1 }
background { rgb 0.3 }
sphere { 0, 0.95 pigment { Jade } translate <-6,5,0> }
sphere { 0, 0.95 pigment { Red_Marble } translate <-4,5,0> }
sphere { 0, 0.95 pigment { White_Marble } translate <-2,5,0> }
sphere { 0, 0.95 pigment { Blood_Marble } translate <0,5,0> }
sphere { 0, 0.95 pigment { Blue_Agate } translate <2,5,0> }
sphere { 0, 0.95 pigment { Sapphire_Agate } translate <4,5,0> }
sphere { 0, 0.95 pigment { Brown_Agate } translate <6,5,0> }
sphere { 0, 0.95 pigment { Pink_Granite } translate <-6,3,0> }
sphere { 0, 0.95 texture { PinkAlabaster } translate <-4,3,0> }
sphere { 0, 0.95 pigment { Blue_Sky } translate <-2,3,0> }
sphere { 0, 0.95 pigment { Bright_Blue_Sky } translate <0,3,0> }
sphere { 0, 0.95 pigment { Blue_Sky2 } translate <2,3,0> }
sphere { 0, 0.95 pigment { Blue_Sky3 } translate <4,3,0> }
sphere { 0, 0.95 pigment { Blood_Sky } translate <6,3,0> }
sphere { 0, 0.95 pigment { Apocalypse } translate <-6,1,0> }
sphere { 0, 0.95 pigment { Clouds } translate <-4,1,0> }
sphere { 0, 0.95 pigment { FBM_Clouds } translate <-2,1,0> }
sphere { 0, 0.95 texture { Shadow_Clouds } translate <0,1,0> }
sphere { 0, 0.95 pigment { Cherry_Wood } translate <2,1,0> }
sphere { 0, 0.95 pigment { Pine_Wood } translate <4,1,0> }
sphere { 0, 0.95 pigment { Dark_Wood } translate <6,1,0> }
sphere { 0, 0.95 pigment { Tan_Wood } translate <-6,-1,0> }
sphere { 0, 0.95 pigment { White_Wood } translate <-4,-1,0> }
sphere { 0, 0.95 pigment { Tom_Wood } translate <-2,-1,0> }
sphere { 0, 0.95 pigment { DMFWood1 } translate <0,-1,0> }
sphere { 0, 0.95 pigment { DMFWood2 } translate <2,-1,0> }
sphere { 0, 0.95 pigment { DMFWood3 } translate <4,-1,0> }
sphere { 0, 0.95 pigment { DMFWood4 } translate <6,-1,0> }
sphere { 0, 0.95 pigment { DMFWood5 } translate <-6,-3,0> }
sphere { 0, 0.95 texture { DMFWood6 } translate <-4,-3,0> }
sphere { 0, 0.95 pigment { DMFLightOak } translate <-2,-3,0> }
sphere { 0, 0.95 pigment { DMFDarkOak } translate <0,-3,0> }
sphere { 0, 0.95 texture { Yellow_Pine } translate <2,-3,0> }
sphere { 0, 0.95 texture { Rosewood } translate <4,-3,0> }
sphere { 0, 0.95 texture { Sandalwood } translate <6,-3,0> }
sphere { 0, 0.95 pigment { Candy_Cane } translate <-6,-5,0> }
sphere { 0, 0.95 pigment { Peel } translate <-4,-5,0> }
sphere { 0, 0.95 pigment { Y_Gradient } translate <-2,-5,0> }
sphere { 0, 0.95 pigment { X_Gradient } translate <0,-5,0> }
sphere { 0, 0.95 texture { Cork } translate <2,-5,0> }
sphere { 0, 0.95 texture { Lightning1 } translate <4,-5,0> }
sphere { 0, 0.95 texture { Lightning2 } translate <6,-5,0> }
