// Tests: [CSG] unions split into the scene's bounding hierarchy keep what they carry: a texture and a glass interior inherited from the union, a nested union, no_shadow and no_image on a union, split_union off.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.13, 2.1, -6.7> look_at <0.07, 0.4, 0> }
light_source { <-4.3, 7.9, -5.1> rgb 1 }
light_source { <5.2, 3.1, -2.7> rgb 0.4 }
plane { y, -1.03 pigment { checker rgb 0.9 rgb 0.3 scale 0.71 } }
// glass: each sphere inherits the union's interior and texture
union {
  sphere { <-1.61, 0, 0>, 0.8 }
  union {
    sphere { <-1.61, 0, 1.53>, 0.6 }
    cylinder { <-2.4, -1, 2.2>, <-2.4, 1.3, 2.2>, 0.2 texture { pigment { rgb <0.2, 0.9, 0.3> } } }
  }
  texture { pigment { rgbf <0.9, 0.95, 1, 0.9> } finish { phong 0.8 reflection 0.1 } }
  interior { ior 1.45 }
}
// casts no shadow: neither do its members
union {
  sphere { <0.03, 0.4, 0.5>, 0.7 }
  box { <-0.49, -1.03, -0.31>, <0.51, -0.2, 0.69> }
  pigment { rgb <1, 0.4, 0.2> }
  no_shadow
}
// not seen by the camera, but in shadows and reflections
union {
  sphere { <1.21, 1.9, -1.3>, 0.4 }
  sphere { <2.01, 1.9, -1.3>, 0.4 }
  pigment { rgb <0.2, 0.3, 1> }
  no_image
}
// a mirror that stays whole
union {
  sphere { <1.71, 0, 0.3>, 0.7 }
  sphere { <2.31, 0.4, 1.1>, 0.5 }
  translate <0.1, 0, 0>
  pigment { rgb 0.2 } finish { reflection 0.7 }
  split_union off
}
