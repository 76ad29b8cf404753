// Tests: constant fog (fog_type 1) with distance: attenuation exp(-d/distance) towards the fog colour on surfaces and the background.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 1.7, -6.2> look_at <0, 0.9, 0> right x*4/3 }
light_source { <-5, 9, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.7> }
fog { distance 7.3 rgb <0.8, 0.75, 0.7> }
plane { y, -0.013 pigment { checker rgb 0.9 rgb 0.2 scale 1.37 translate <0.31, 0, 0.17> } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.2> } }
sphere { <2.2, 0.7, 4.3>, 0.7 pigment { rgb <0.2, 0.8, 0.3> } }
sphere { <-2.7, 1.3, 9.1>, 1.3 pigment { rgb <0.3, 0.4, 0.9> } }
