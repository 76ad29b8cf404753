// Tests: radiosity outdoors with no light source: an emission sky sphere (no_shadow, hollow) is the only source, rad_def.inc-like settings (count 500, error_bound 0.4, low_error_factor 0.9, pretrace to 0.02, adc_bailout 0.005). The off-pixel allowance is the sampling noise measured between two snell renders with other jitter and direction streams (same PSNR as against POV-Ray).
// snell-test: --max-off 1
#version 3.7;
global_settings { assumed_gamma 1.0
  radiosity { pretrace_start 0.08 pretrace_end 0.02 count 500 nearest_count 5 error_bound 0.4
              recursion_limit 1 low_error_factor 0.9 gray_threshold 0 minimum_reuse 0.025
              brightness 1.0 adc_bailout 0.01/2 } }
camera { location <0.02, 2.51, -6.03> look_at <0, 0.6, 0> }
sphere { 0, 1 pigment { gradient y color_map { [0 rgb <0.9, 0.95, 1>] [0.3 rgb <0.3, 0.45, 0.95>] } }
  finish { diffuse 0 emission 1 } hollow no_shadow scale 1000 }
plane { y, 0 pigment { rgb 0.7 } }
sphere { <-1.01, 1, 0.02>, 1 pigment { rgb <1, 0.5, 0.3> } }
box { <0.5, 0, -0.5>, <1.7, 1.5, 0.7> rotate -15*y pigment { rgb <0.5, 0.8, 0.5> } }
