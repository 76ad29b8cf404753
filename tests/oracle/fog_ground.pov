// Tests: ground fog (fog_type 2) with fog_offset, fog_alt and a tilted up vector turned by rotate: density 1 below the offset, 1/(1+h^2) above.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 1.2, -6.2> look_at <0, 1.3, 0> right x*4/3 }
light_source { <-5, 9, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.7> }
fog { fog_type 2 distance 3.1 color rgb <0.9, 0.9, 0.85> fog_offset 0.45 fog_alt 0.7 up <0.1, 1, 0> rotate <0, 0, 7> }
plane { y, -0.013 pigment { checker rgb 0.9 rgb 0.2 scale 1.37 translate <0.31, 0, 0.17> } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.2> } }
sphere { <2.2, 2.1, 4.3>, 0.7 pigment { rgb <0.2, 0.8, 0.3> } }
sphere { <-2.7, 1.3, 9.1>, 1.3 pigment { rgb <0.3, 0.4, 0.9> } }
box { <-3.3, 0, -1.1>, <-2.1, 3.7, 0.3> pigment { rgb <0.8, 0.7, 0.2> } }
