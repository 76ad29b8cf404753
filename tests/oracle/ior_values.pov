// Tests: refraction through clear spheres of ior 1.33 (water), 1.5 (glass) and 2.42 (diamond) over a checker floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 2.6, -6.4> look_at <0, 0.8, 0> }
background { rgb <0.3, 0.5, 0.8> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-2.2, 0.9, 0>, 0.9 pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 phong 0.6 } interior { ior 1.33 } }
sphere { < 0.0, 0.9, 0>, 0.9 pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 phong 0.6 } interior { ior 1.5 } }
sphere { < 2.2, 0.9, 0>, 0.9 pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 phong 0.6 } interior { ior 2.42 } }
plane { y, 0 pigment { checker rgb <0.9, 0.8, 0.2> rgb <0.1, 0.2, 0.5> scale 0.93 translate <0.21, 0, 0.37> } }
