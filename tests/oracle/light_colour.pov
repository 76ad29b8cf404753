// Tests: a single coloured point light (light colour multiplies diffuse) with a cast shadow.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 2.4, -5.2> look_at <0, 0.6, 0> }
light_source { <-3.3, 6.1, -2.7> color rgb <1.0, 0.75, 0.4> }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.9, 0.9> } }
plane { y, 0 pigment { rgb <0.6, 0.8, 0.9> } }
