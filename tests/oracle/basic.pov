// Tests: the smallest full scene: one sphere on a plane, one white light, ambient + diffuse only.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4.2> look_at <0, 0.8, 0> }
light_source { <-3, 5, -4> color rgb <1, 1, 1> }
sphere { <0, 1, 0>, 1 pigment { color rgb <1, 0.4, 0.2> } }
plane { y, 0 pigment { color rgb <0.5, 0.6, 0.7> } }
