// snell-test: +A0.0 +AM1 +R5 -J
// Tests: [AA] POV-Ray 1's texture syntax (#version 2.0): a bare float in a texture is its finish's crand (POV-Ray warns it should be a crand keyword above version 1.5), and crand written in the texture itself; 26 samples a pixel average POV-Ray's random dither (as finish_crand.pov).
#version 2.0;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.5 }
plane { y, 0 texture { pigment { checker color rgb <0.8, 0.7, 0.5> color rgb <0.3, 0.4, 0.6> translate 0.013 } 0.05 } }
sphere { <0, 1, 0>, 1 texture { pigment { color rgb <0.9, 0.3, 0.2> } 0.1 phong 0.5 } }
sphere { <2, 0.6, 1>, 0.6 texture { pigment { color rgb <0.2, 0.8, 0.3> } crand 0.12 diffuse 0.8 } }
