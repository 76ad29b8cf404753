// Tests: a scene with no camera statement uses the default camera (origin, looking +z, right 1.33).
#version 3.7;
global_settings { assumed_gamma 1.0 }
light_source { <-3, 6, -2> rgb 1 }
sphere { <0.3, 0.2, 4.1>, 1 pigment { rgb <0.2, 0.8, 0.3> } }
sphere { <-1.4, -0.6, 6.3>, 1 pigment { rgb <0.8, 0.2, 0.6> } }
plane { y, -1.2 pigment { checker rgb 0.8 rgb 0.3 } }
