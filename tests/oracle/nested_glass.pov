// Tests: nested interiors: a glass sphere (ior 1.5) holding water (ior 1.33), so rays use ratios 1/1.5, 1.5/1.33, 1.33/1.5, 1.5/1.
#version 3.7;
global_settings { assumed_gamma 1.0 }
global_settings { max_trace_level 10 }
camera { location <0.2, 2.1, -5.4> look_at <0, 1.0, 0> }
background { rgb <0.3, 0.5, 0.8> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <0, 1.1, 0>, 1.1 pigment { rgbf <0.95, 0.97, 1, 0.95> } finish { ambient 0 diffuse 0 phong 0.5 } interior { ior 1.5 } }
sphere { <0, 1.1, 0>, 0.93 pigment { rgbf <0.7, 0.85, 1, 0.9> } finish { ambient 0 diffuse 0 } interior { ior 1.33 } }
plane { y, 0 pigment { checker rgb <0.9, 0.8, 0.2> rgb <0.1, 0.2, 0.5> scale 0.47 translate <0.21, 0, 0.37> } }
