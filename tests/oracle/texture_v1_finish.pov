// Tests: POV-Ray 1's texture syntax (#version 1.0): ambient, diffuse, brilliance, phong, phong_size, specular, roughness, metallic and reflection written in the texture itself, outside a finish block, each changing the layer's finish (from #default's, from a declared texture's, before and after a finish block, in both layers of a layered texture).
#version 1.0;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -6> look_at <0, 0.6, 0> }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.5 }
#declare T = texture { pigment { color rgb <0.2, 0.5, 0.9> } ambient 0.05 specular 0.8 roughness 0.02 }
plane { y, 0 texture { pigment { checker color rgb <0.8, 0.7, 0.5> color rgb <0.3, 0.4, 0.6> translate 0.013 } reflection 0.3 ambient 0.2 } }
sphere { <-2.2, 1, 0.5>, 1 texture { pigment { color rgb <0.9, 0.3, 0.2> } ambient 0.3 diffuse 0.5 phong 1 phong_size 12 } }
sphere { <0, 1, 0.2>, 0.9 texture { T diffuse 0.9 brilliance 3 } }
sphere { <2.1, 0.8, -0.3>, 0.8 texture { pigment { color rgb <0.9, 0.8, 0.3> } finish { phong 0.5 } metallic specular 0.6 roughness 0.05 } }
sphere { <1.0, 0.35, -1.6>, 0.35 texture { pigment { color rgb <0.3, 0.9, 0.4> } ambient 0.4 finish { diffuse 0.3 } }
  texture { pigment { color rgbf <1, 1, 1, 0.8> } phong 0.9 } }
