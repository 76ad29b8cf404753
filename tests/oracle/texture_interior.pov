// Tests: interior_texture: a sphere cut open by clipped_by shows its interior_texture inside (lit, with its own normal), a CSG child inherits its parent's interior texture, a plane seen from below, and shadows through a transparent interior texture.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 2.4, -4.6> look_at <0, 0.1, 0> angle 55 }
light_source { <-5.3, 8.1, -6.7> rgb 1 }
light_source { <6.1, 3.3, -2.9> rgb 0.4 }
plane { y, -1.01 pigment { checker rgb <0.8, 0.7, 0.6> rgb <0.5, 0.45, 0.4> scale 0.5 translate 0.013 } }
sphere { <-1.2, 0.02, 0.2>, 0.9
  texture { pigment { rgb <0.2, 0.4, 0.9> } finish { phong 0.5 } }
  interior_texture { pigment { rgb <1, 0.7, 0> } normal { bumps 0.7 scale 0.15 } }
  clipped_by { plane { -z, 0.2 rotate <-40, 30, 0> } } }
union {
  sphere { <0.9, 0.02, 0.4>, 0.8 clipped_by { plane { y, 0.3 } } }
  cylinder { <0.9, -1, 0.4>, <0.9, 0.02, 0.4>, 0.3 open }
  texture { pigment { rgb <0.3, 0.8, 0.3> } }
  interior_texture { pigment { rgb <0.9, 0.2, 0.2> } finish { specular 0.6 } } }
sphere { <0.1, -0.55, -1.5>, 0.45
  texture { pigment { rgbf <1, 1, 1, 0.8> } finish { reflection 0.1 } }
  interior_texture { pigment { rgbt <0.9, 0.9, 0.2, 0.5> } }
  interior { ior 1.2 } }
