// Tests: a large adc_bailout (0.1) cuts low-weight rays early: mirrors of reflection 0.6 (the 5th bounce weighs 0.08), two nested rgbt 0.3 shells, and a filter of 0.08 that counts as opaque.
#version 3.7;
global_settings { assumed_gamma 1.0 adc_bailout 0.1 max_trace_level 30 }
camera { location <1.1, 1.6, -2.9> look_at <-0.2, 1.1, 2.5> angle 62 }
light_source { <0.4, 4.3, -1.1> rgb 1 }
plane { z, 2.5 pigment { rgb <0.9, 0.95, 1> } finish { ambient 0.05 diffuse 0.3 reflection 0.6 } }
plane { z, -3.5 pigment { rgb <0.9, 0.95, 1> } finish { ambient 0.05 diffuse 0.3 reflection 0.6 } }
sphere { <-0.5, 1.1, 0.3>, 0.5 pigment { rgbt <0.9, 0.3, 0.1, 0.3> } }
sphere { <-0.5, 1.1, 0.3>, 0.4 pigment { rgbt <0.9, 0.9, 0.1, 0.3> } }
sphere { < 0.6, 0.8, 0.6>, 0.4 pigment { rgbf <0.2, 0.9, 0.4, 0.08> } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 scale 0.7 translate <0.13, 0, 0.11> } }
