// Tests: interior fade_distance/fade_power/fade_color absorption: fp 2, fp 1 with a coloured fade, and fp 1001 (exponential).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 2.6, -6.4> look_at <0, 0.8, 0> }
background { rgb <0.8, 0.8, 0.8> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-2.2, 0.9, 0>, 0.9 pigment { rgbf 1 } finish { ambient 0 diffuse 0 } interior { ior 1.3 fade_distance 0.8 fade_power 2 fade_color rgb <0.2, 0.5, 0.9> } }
sphere { < 0.0, 0.9, 0>, 0.9 pigment { rgbf 1 } finish { ambient 0 diffuse 0 } interior { ior 1.3 fade_distance 1.2 fade_power 1 fade_colour rgb <0.9, 0.3, 0.1> } }
sphere { < 2.2, 0.9, 0>, 0.9 pigment { rgbf 1 } finish { ambient 0 diffuse 0 } interior { ior 1.3 fade_distance 0.6 fade_power 1001 fade_color rgb <0.4, 0.9, 0.3> } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 scale 0.93 translate <0.21, 0, 0.37> } }
