// Tests: pigment, normal and finish identifiers standing in a texture (texture { P }, texture { T F N }), which POV-Ray 3.7 allows over a plain texture, replacing the layer's own, before pigment and finish blocks and transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -6> look_at <0, 0.7, 0> }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.5 }
#declare P = pigment { checker rgb <0.9, 0.3, 0.2> rgb <0.9, 0.9, 0.8> scale 0.3 }
#declare N = normal { bumps 0.7 scale 0.2 }
#declare F = finish { phong 0.9 phong_size 30 ambient 0.05 }
#declare T = texture { pigment { rgb <0.2, 0.5, 0.9> } finish { specular 0.5 } }
plane { y, 0 texture { P scale 2 translate 0.013 } }
sphere { <-2.2, 1, 0.5>, 1 texture { P } }
sphere { <0, 1, 0.2>, 0.9 texture { T F N } }
sphere { <2.1, 0.8, -0.3>, 0.8 texture { F P finish { diffuse 0.9 } } }
sphere { <1.0, 0.35, -1.6>, 0.35 texture { N pigment { rgb <0.3, 0.9, 0.4> } } }
