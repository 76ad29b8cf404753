// snell-test: +A0.0 +AM1 +R5 -J
// Tests: [AA] finish crand (0.04, 0.1, 0.12 with diffuse_back): each light's diffuse intensity loses a random amount up to crand. POV-Ray's numbers are random, snell's a function of the ray; 26 samples a pixel (+A0.0 +R5) average the dither, so the mean must match: 52.7 dB, where ignoring crand gives 34.4 dB.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> }
light_source { <-5, 8, -6> rgb 1 }
light_source { <6, 4, -3> rgb 0.5 }
plane { y, 0 pigment { checker rgb <0.8, 0.7, 0.5> rgb <0.3, 0.4, 0.6> translate 0.013 } finish { crand 0.04 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.2> } finish { crand 0.1 phong 0.5 } }
sphere { <2, 0.6, 1>, 0.6 pigment { rgb <0.2, 0.8, 0.3> } finish { crand 0.12 diffuse 0.8, 0.3 } }
