// Tests: a finish that only a shape's own textures carry (a mesh2 texture_list, a mesh triangle's texture, a blob component's texture) switches its effect on: the reflections are traced although no object-level texture reflects.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> }
light_source { <5, 10, -10> rgb 1 }
plane { y, -0.01 pigment { checker rgb 1 rgb <0.2, 0.3, 0.8> } }
mesh2 {
  vertex_vectors { 4, <-2.5, 0, -1>, <-0.5, 0, -1>, <-0.5, 2, 0>, <-2.5, 2, 0> }
  texture_list { 2,
    texture { pigment { rgb 0.1 } finish { reflection 0.8 } }
    texture { pigment { rgb <0.8, 0.2, 0.1> } } }
  face_indices { 2, <0, 1, 2>, 0, 1, 1, <0, 2, 3>, 0 }
}
#declare Mirror = texture { pigment { rgb 0.1 } finish { reflection 0.8 } }
mesh { triangle { <0, 0, -1>, <1.2, 0, -1>, <0.6, 1.5, 0> texture { Mirror } } }
blob { threshold 0.5
  sphere { <2, 0.6, 0>, 0.8, 1 texture { pigment { rgb 0.1 } finish { reflection 0.8 } } }
  sphere { <2, 1.2, 0>, 0.6, 1 texture { pigment { rgb <0.2, 0.8, 0.2> } } } }
