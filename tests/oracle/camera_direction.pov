// Tests: camera without look_at: explicit direction/right/up lengths used as written, then a camera rotate/translate.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4.4> direction <0, 0, 1.2> right <1.3, 0, 0> up <0, 0.95, 0> rotate <12, -7, 0> translate <0.3, 1.9, 0> }
light_source { <-5, 7, -5> rgb 1 }
sphere { <0, 1, 0>, 1 pigment { rgb <0.6, 0.3, 0.8> } }
sphere { <-1.5, 0.45, 0.6>, 0.45 pigment { rgb <0.9, 0.6, 0.1> } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 } }
