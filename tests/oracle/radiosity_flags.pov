// Tests: no_radiosity (an emissive object sample rays do not see, so it lights nothing) and object radiosity { importance 0.3 } (only part of the sample rays may meet the red panel). The off-pixel allowance is the sampling noise measured between two snell renders with other jitter and direction streams (same PSNR as against POV-Ray).
// snell-test: --max-off 2
#version 3.7;
global_settings { assumed_gamma 1.0 radiosity { count 200 error_bound 0.5 pretrace_end 0.02 } }
camera { location <0.03, 1.5, -4.02> look_at <0, 0.9, 0> }
light_source { <0.51, 2.83, -2.47> rgb 0.8 }
plane { y, 0 pigment { rgb 0.8 } }
plane { y, 3 pigment { rgb 0.8 } }
plane { z, 2.5 pigment { rgb 0.8 } }
plane { z, -4.5 pigment { rgb 0.6 } }
plane { x, -2.4 pigment { rgb 0.8 } }
plane { x, 2.4 pigment { rgb 0.8 } }
box { <-2.3, 0, -2>, <-2.2, 3, 2> pigment { rgb <1, 0.8, 0.3> } finish { emission 1 diffuse 0 } no_radiosity }
box { <2.2, 0, -2>, <2.3, 3, 2> pigment { rgb <1, 0.1, 0.1> } finish { emission 1 diffuse 0 } radiosity { importance 0.3 } }
sphere { <0.01, 0.8, 0.01>, 0.8 pigment { rgb 0.9 } }
