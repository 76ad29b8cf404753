// snell-test: +A0.0 +AM1 +R5 -J
// Tests: [area] [AA] area_illumination with crand: every sample of the area light draws its own random dither (up to crand, times the sample's share of the light), as in finish_crand.pov averaged over 26 samples a pixel.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> }
light_source { <-3.3, 4.1, -3.2> rgb 1.2 area_light 3.1 * x, 2.3 * y, 5, 4 area_illumination }
light_source { <6, 4, -3> rgb 0.4 }
plane { y, 0 pigment { checker rgb <0.8, 0.7, 0.5> rgb <0.3, 0.4, 0.6> translate 0.013 } finish { crand 0.06 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.2> } finish { crand 0.15 phong 0.5 } }
sphere { <2, 0.6, 1>, 0.6 pigment { rgb <0.2, 0.8, 0.3> } finish { crand 0.2 diffuse 0.8, 0.3 } }
