// Tests: texture { pigment finish } blocks, a declared texture, and a texture inherited by the children of a union.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 2.6, -6.6> look_at <0, 0.8, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
#declare T_Shiny = texture { pigment { rgb <0.2, 0.4, 0.9> } finish { phong 0.7 phong_size 30 ambient 0.05 } }
sphere { <-2.1, 0.9, 0>, 0.9 texture { pigment { rgb <0.9, 0.5, 0.1> } finish { specular 0.5 roughness 0.02 diffuse 0.8 } } }
sphere { < 0.0, 0.9, 0>, 0.9 texture { T_Shiny } }
union {
  sphere { <1.8, 0.5, 0.3>, 0.5 }
  sphere { <2.5, 1.2, 0>, 0.45 }
  texture { pigment { checker rgb <0.2, 0.8, 0.3> rgb 0.95 scale 0.3 } finish { diffuse 0.9 } }
}
plane { y, 0 texture { pigment { rgb 0.75 } finish { ambient 0.2 diffuse 0.5 } } }
