// Tests: quirks: a bare float colour fills all five channels (color 0.5 = half filter, half transmit), highlights on transparent surfaces are not reduced, a light with no colour is black.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 2.1, -5.9> look_at <0, 0.9, 0> }
background { rgb <0.2, 0.35, 0.5> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
light_source { <3, 5, -3> }
sphere { <-1.6, 0.9, 0>, 0.9 pigment { color 0.5 } }
sphere { < 0.5, 0.9, 0.3>, 0.9 pigment { rgbt <0.9, 0.9, 0.2, 0.9> } finish { phong 0.9 phong_size 20 specular 0.6 roughness 0.03 } }
sphere { < 2.3, 0.6, -0.4>, 0.6 pigment { color 0.3 } }
plane { y, 0 pigment { checker rgb <0.9, 0.5, 0.2> rgb 0.9 scale 0.63 translate <0.11, 0, 0.07> } }
