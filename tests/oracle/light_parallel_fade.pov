// Tests: fade_distance/fade_power on a parallel light, where the distance used is the one projected on the light direction.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 5.3, -7.1> look_at <0, 0, 0.5> }
light_source { <-1.5, 2.5, -2> rgb 1 parallel point_at <1.1, 0, 0.9> fade_distance 2.2 fade_power 2 }
sphere { <0.3, 0.6, 0.6>, 0.6 pigment { rgb <0.9, 0.6, 0.3> } }
plane { y, 0 pigment { checker rgb 0.85 rgb 0.35 scale 0.77 translate <0.13, 0, 0.29> } }
