// Tests: fog with adc_bailout 0.1: ray weights are not changed by fog, so the same bounces are cut, and a cut ray is black without fog.
#version 3.7;
global_settings { assumed_gamma 1.0 adc_bailout 0.1 max_trace_level 20 }
camera { location <0.3, 1.7, -6.2> look_at <0, 0.9, 0> right x*4/3 }
light_source { <-5, 9, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.7> }
fog { distance 11.3 rgb <0.85, 0.8, 0.75> }
plane { y, -0.013 pigment { checker rgb 0.9 rgb 0.2 scale 1.37 translate <0.31, 0, 0.17> } }
sphere { <-1.05, 1, 0.3>, 1 pigment { rgb 0.1 } finish { reflection 0.6 } }
sphere { <1.05, 1, 0.3>, 1 pigment { rgb 0.1 } finish { reflection 0.6 } }
sphere { <0, 0.5, -1.4>, 0.5 pigment { rgbt <0.9, 0.9, 0.9, 0.3> } }
