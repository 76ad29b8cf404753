// Tests: material { texture interior }: a declared glass material and a material with a transformed texture.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 2.6, -6.6> look_at <0, 0.8, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
background { rgb <0.3, 0.5, 0.8> }
#declare M_Glass = material { texture { pigment { rgbf <0.9, 1, 0.95, 0.9> } finish { ambient 0 diffuse 0.05 phong 0.6 reflection 0.08 } } interior { ior 1.5 } }
sphere { <-1.2, 1, 0>, 1 material { M_Glass } }
sphere { < 1.2, 1, 0>, 1 material { texture { pigment { checker rgb <0.8, 0.2, 0.2> rgb 0.9 scale 0.5 } finish { phong 0.4 } } interior { ior 1.2 } scale 0.9 rotate y*30 } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.25 scale 0.73 translate <0.11, 0, 0.23> } }
