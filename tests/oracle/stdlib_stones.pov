// stdlib_stones.pov: the textures of stones.inc (stones1.inc, stones2.inc) without crand or normals, one sphere each, lit.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "stones1.inc"
#include "stones2.inc"
camera { orthographic location <0,0,-10> look_at <0,0,0> right x*20 up y*16 }
light_source { <-20, 30, -40> rgb 1 }
background { rgb 0.3 }
sphere { 0, 0.95 texture { T_Grnt0 } translate <-9,7,0> }
sphere { 0, 0.95 texture { T_Grnt1 } translate <-7,7,0> }
sphere { 0, 0.95 texture { T_Grnt2 } translate <-5,7,0> }
sphere { 0, 0.95 texture { T_Grnt3 } translate <-3,7,0> }
sphere { 0, 0.95 texture { T_Grnt4 } translate <-1,7,0> }
sphere { 0, 0.95 texture { T_Grnt5 } translate <1,7,0> }
sphere { 0, 0.95 texture { T_Grnt6 } translate <3,7,0> }
sphere { 0, 0.95 texture { T_Grnt7 } translate <5,7,0> }
sphere { 0, 0.95 texture { T_Grnt8 } translate <7,7,0> }
sphere { 0, 0.95 texture { T_Grnt9 } translate <9,7,0> }
sphere { 0, 0.95 texture { T_Grnt10 } translate <-9,5,0> }
sphere { 0, 0.95 texture { T_Grnt11 } translate <-7,5,0> }
sphere { 0, 0.95 texture { T_Grnt12 } translate <-5,5,0> }
sphere { 0, 0.95 texture { T_Grnt13 } translate <-3,5,0> }
sphere { 0, 0.95 texture { T_Grnt14 } translate <-1,5,0> }
sphere { 0, 0.95 texture { T_Grnt15 } translate <1,5,0> }
sphere { 0, 0.95 texture { T_Grnt16 } translate <3,5,0> }
sphere { 0, 0.95 texture { T_Grnt17 } translate <5,5,0> }
sphere { 0, 0.95 texture { T_Grnt18 } translate <7,5,0> }
sphere { 0, 0.95 texture { T_Grnt23 } translate <9,5,0> }
sphere { 0, 0.95 texture { T_Grnt24 } translate <-9,3,0> }
sphere { 0, 0.95 texture { T_Grnt25 } translate <-7,3,0> }
sphere { 0, 0.95 texture { T_Grnt27 } translate <-5,3,0> }
sphere { 0, 0.95 texture { T_Grnt29 } translate <-3,3,0> }
sphere { 0, 0.95 texture { T_Grnt0a } translate <-1,3,0> }
sphere { 0, 0.95 texture { T_Grnt1a } translate <1,3,0> }
sphere { 0, 0.95 texture { T_Grnt2a } translate <3,3,0> }
sphere { 0, 0.95 texture { T_Grnt3a } translate <5,3,0> }
sphere { 0, 0.95 texture { T_Grnt4a } translate <7,3,0> }
sphere { 0, 0.95 texture { T_Grnt5a } translate <9,3,0> }
sphere { 0, 0.95 texture { T_Grnt6a } translate <-9,1,0> }
sphere { 0, 0.95 texture { T_Grnt7a } translate <-7,1,0> }
sphere { 0, 0.95 texture { T_Grnt8a } translate <-5,1,0> }
sphere { 0, 0.95 texture { T_Grnt9a } translate <-3,1,0> }
sphere { 0, 0.95 texture { T_Grnt10a } translate <-1,1,0> }
sphere { 0, 0.95 texture { T_Grnt11a } translate <1,1,0> }
sphere { 0, 0.95 texture { T_Grnt12a } translate <3,1,0> }
sphere { 0, 0.95 texture { T_Grnt13a } translate <5,1,0> }
sphere { 0, 0.95 texture { T_Grnt14a } translate <7,1,0> }
sphere { 0, 0.95 texture { T_Grnt15a } translate <9,1,0> }
sphere { 0, 0.95 texture { T_Grnt16a } translate <-9,-1,0> }
sphere { 0, 0.95 texture { T_Grnt17a } translate <-7,-1,0> }
sphere { 0, 0.95 texture { T_Grnt18a } translate <-5,-1,0> }
sphere { 0, 0.95 texture { T_Grnt22a } translate <-3,-1,0> }
sphere { 0, 0.95 texture { T_Grnt23a } translate <-1,-1,0> }
sphere { 0, 0.95 texture { T_Grnt24a } translate <1,-1,0> }
sphere { 0, 0.95 texture { T_Crack1 } translate <3,-1,0> }
sphere { 0, 0.95 texture { T_Crack2 } translate <5,-1,0> }
sphere { 0, 0.95 texture { T_Crack3 } translate <7,-1,0> }
sphere { 0, 0.95 texture { T_Crack4 } translate <9,-1,0> }
sphere { 0, 0.95 texture { T_Stone1 } translate <-9,-3,0> }
sphere { 0, 0.95 texture { T_Stone2 } translate <-7,-3,0> }
sphere { 0, 0.95 texture { T_Stone3 } translate <-5,-3,0> }
sphere { 0, 0.95 texture { T_Stone4 } translate <-3,-3,0> }
sphere { 0, 0.95 texture { T_Stone5 } translate <-1,-3,0> }
sphere { 0, 0.95 texture { T_Stone7 } translate <1,-3,0> }
sphere { 0, 0.95 texture { T_Stone9 } translate <3,-3,0> }
sphere { 0, 0.95 texture { T_Stone10 } translate <5,-3,0> }
sphere { 0, 0.95 texture { T_Stone23 } translate <7,-3,0> }
sphere { 0, 0.95 texture { T_Stone24 } translate <9,-3,0> }
sphere { 0, 0.95 texture { T_Stone25 } translate <-9,-5,0> }
sphere { 0, 0.95 texture { T_Stone26 } translate <-7,-5,0> }
sphere { 0, 0.95 texture { T_Stone27 } translate <-5,-5,0> }
sphere { 0, 0.95 texture { T_Stone28 } translate <-3,-5,0> }
sphere { 0, 0.95 texture { T_Stone29 } translate <-1,-5,0> }
sphere { 0, 0.95 texture { T_Stone30 } translate <1,-5,0> }
sphere { 0, 0.95 texture { T_Stone31 } translate <3,-5,0> }
sphere { 0, 0.95 texture { T_Stone32 } translate <5,-5,0> }
sphere { 0, 0.95 texture { T_Stone33 } translate <7,-5,0> }
sphere { 0, 0.95 texture { T_Stone34 } translate <9,-5,0> }
sphere { 0, 0.95 texture { T_Stone35 } translate <-9,-7,0> }
