// Tests: fog turbulence: a constant fog and a ground fog, each thinned by turbulence (vector, octaves, omega, lambda, turb_depth) at the middle of each ray's span, with a non-default noise_generator.
#version 3.7;
global_settings { assumed_gamma 1.0 noise_generator 3 }
camera { location <0.3, 1.4, -7.2> look_at <0, 0.9, 0> right x*4/3 }
light_source { <-5, 9, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.7> }
fog { distance 9.1 rgb <0.85, 0.8, 0.75> turbulence <0.7, 1.3, 0.9> octaves 4 omega 0.62 lambda 2.3 turb_depth 0.8 }
fog { fog_type 2 distance 3.7 fog_offset 0.4 fog_alt 0.6 rgbf <0.6, 0.7, 0.9, 0.3> turbulence 1.7 up <0.1, 1, 0> }
plane { y, -0.013 pigment { checker rgb 0.9 rgb 0.2 scale 1.37 translate <0.31, 0, 0.17> } }
sphere { <-1.05, 1, 0.3>, 1 pigment { rgb <0.8, 0.3, 0.2> } finish { reflection 0.3 } }
sphere { <1.05, 1, 3.3>, 1 pigment { rgb <0.2, 0.7, 0.3> } }
