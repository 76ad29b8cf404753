// Soft shadows from an area light. Knobs: AL (samples per axis), AD (adaptive;
// not declared: none, which is POV-Ray's default of 100).
#version 3.7;
#ifndef (AL) #declare AL = 5; #end
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0.5, 0> angle 50 right x*image_width/image_height }
light_source { <2, 6, -1>, rgb 1 area_light <3, 0, 0>, <0, 0, 3>, AL, AL
  #ifdef (AD) adaptive AD #end }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.4, 0.2> } }
sphere { <-2, 0.5, 1>, 0.5 pigment { rgb <0.2, 0.5, 0.9> } }
