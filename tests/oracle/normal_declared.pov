// Tests: declared normals (#declare N = normal {}, normal { N 0.9 scale }), a declared texture with a normal moved by the object's transform, #default { normal }, a normal written on the object, and faked caustics through a bumped glass.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 1.2, -4.1> look_at <0, 0.1, 0> angle 50 }
light_source { <-5.3, 8.1, -6.7> rgb 1 }
light_source { <6.1, 3.3, -2.9> rgb 0.4 }
#declare N = normal { bumps 0.6 scale 0.2 }
#declare T = texture { pigment { rgb <0.9, 0.3, 0.2> } normal { wrinkles 0.8 scale 0.3 } finish { phong 0.6 } }
#default { normal { dents 0.9 scale 0.13 } }
plane { y, -1.01 pigment { rgb <0.8, 0.7, 0.6> } }
sphere { <-0.9, 0.02, 0.1>, 0.95 texture { T } scale 0.8 rotate 30*y translate <0.1, -0.1, 0> }
sphere { <1.05, 0.02, 0.3>, 0.9 pigment { rgb <0.2, 0.5, 0.9> } normal { N 0.9 scale 1.7 } finish { specular 0.5 } }
sphere { <0.2, -0.55, -1.3>, 0.45 pigment { rgbf <0.9, 1, 0.9, 0.95> } normal { N } interior { ior 1.4 caustics 0.8 } }
