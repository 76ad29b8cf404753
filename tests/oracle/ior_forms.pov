// Tests: the ways to give an ior: interior{ior}, material{interior{ior}}, a declared interior, and ior 1.0 (straight pass-through).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Glass_Int = interior { ior 1.45 }
camera { location <0.2, 2.6, -7.6> look_at <0, 0.8, 0> }
background { rgb <0.3, 0.5, 0.8> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-3.0, 0.8, 0>, 0.8 pigment { rgbt <1, 0.9, 0.9, 0.9> } finish { ambient 0 diffuse 0.1 } interior { ior 1.7 } }
sphere { <-1.0, 0.8, 0>, 0.8 material { texture { pigment { rgbt <0.9, 1, 0.9, 0.9> } finish { ambient 0 diffuse 0.1 } } interior { ior 1.3 } } }
sphere { < 1.0, 0.8, 0>, 0.8 pigment { rgbt <0.9, 0.9, 1, 0.9> } finish { ambient 0 diffuse 0.1 } interior { Glass_Int } }
sphere { < 3.0, 0.8, 0>, 0.8 pigment { rgbt <1, 1, 0.8, 0.9> } finish { ambient 0 diffuse 0.1 } interior { ior 1.0 } }
plane { y, 0 pigment { checker rgb <0.9, 0.8, 0.2> rgb <0.1, 0.2, 0.5> scale 0.93 translate <0.21, 0, 0.37> } }
