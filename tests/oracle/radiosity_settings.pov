// Tests: radiosity settings away from their defaults: recursion_limit 2, brightness 1.3, gray_threshold 0.4, nearest_count 8, error_bound 0.5, minimum_reuse 0.01, maximum_reuse 0.1, max_sample 1.5, count 200; a bright emissive panel. The off-pixel allowance is the sampling noise measured between two snell renders with other jitter and direction streams (same PSNR as against POV-Ray).
// snell-test: --max-off 4
#version 3.7;
global_settings { assumed_gamma 1.0
  radiosity { count 200 recursion_limit 2 brightness 1.3 gray_threshold 0.4 nearest_count 8
              error_bound 0.5 minimum_reuse 0.01 maximum_reuse 0.1 max_sample 1.5
              pretrace_start 0.08 pretrace_end 0.02 low_error_factor 0.6 } }
camera { location <0.02, 1.6, -3.97> look_at <0, 1.1, 0> }
light_source { <-1.53, 2.71, -2.02> rgb 0.7 }
plane { y, 0 pigment { rgb 0.75 } }
plane { z, 2.5 pigment { rgb <0.85, 0.7, 0.3> } }
plane { x, -2.2 pigment { rgb <0.9, 0.2, 0.2> } }
plane { x, 2.2 pigment { rgb 0.8 } }
plane { y, 3 pigment { rgb 0.8 } }
plane { z, -4.5 pigment { rgb 0.6 } }
box { <-1.5, 2.9, -1.5>, <1.5, 2.95, 1.5> pigment { rgb 1 } finish { emission 1.6 diffuse 0 } }
sphere { <-0.51, 0.6, 0.31>, 0.6 pigment { rgb <0.3, 0.6, 1> } }
