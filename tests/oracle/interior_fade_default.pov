// Tests: interior fade_distance with the default fade_power 0 and default black fade colour (constant factor 1/2), plus fade_power only.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 2.6, -6.4> look_at <0, 0.8, 0> }
background { rgb <0.8, 0.8, 0.8> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-1.2, 0.9, 0>, 0.9 pigment { rgbf 1 } finish { ambient 0 diffuse 0 } interior { ior 1.2 fade_distance 1.0 } }
sphere { < 1.2, 0.9, 0>, 0.9 pigment { rgbf 1 } finish { ambient 0 diffuse 0 } interior { ior 1.2 fade_distance 0.7 fade_power 3 } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 scale 0.93 translate <0.21, 0, 0.37> } }
