// Radiosity: a closed room lit by one light through the gathered light alone
// (colour bleeding from the walls, a sphere and a box in the corner), with
// the radiosity knobs as declares: CNT (count, 35), EB (error_bound, 1.8),
// PE (pretrace_end, 0.04) and RL (recursion_limit, 2) at POV-Ray's defaults
// when not declared.
#version 3.7;
#ifndef (CNT) #declare CNT = 35; #end
#ifndef (EB) #declare EB = 1.8; #end
#ifndef (PE) #declare PE = 0.04; #end
#ifndef (RL) #declare RL = 2; #end
global_settings { assumed_gamma 1.0
  radiosity { count CNT error_bound EB pretrace_end PE recursion_limit RL } }
camera { location <0.03, 1.53, -4.01> look_at <0, 1, 0> right x*image_width/image_height }
light_source { <1.01, 2.47, -1.03> rgb 1 }
plane { y, 0 pigment { rgb <0.8, 0.8, 0.8> } }
plane { z, 3 pigment { rgb <0.9, 0.3, 0.3> } }
plane { x, -2.5 pigment { rgb <0.3, 0.9, 0.3> } }
plane { x, 2.5 pigment { rgb <0.3, 0.3, 0.9> } }
plane { y, 3.2 pigment { rgb 0.8 } }
plane { z, -4.5 pigment { rgb 0.7 } }
sphere { <0.01, 0.7, 0.02>, 0.7 pigment { rgb <1, 0.9, 0.6> } }
box { <-1.8, 0, 1>, <-0.8, 1.2, 2> rotate 20*y pigment { rgb 0.9 } }
