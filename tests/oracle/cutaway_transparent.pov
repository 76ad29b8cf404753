// Tests: [CSG] cutaway_textures with transparent members: the cut shows the lit mean of a filtering and an opaque member (the transmitted ray is traced for the transparent share), light passes through the cut surface in the members' mean filter (a tinted shadow), a member with transmit lends it through a difference (a rgbt sphere: its cut shows the objects behind it).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3.3, -6.2> look_at <0, 0.5, 0> angle 54 }
light_source { <-2.7, 6.3, -3.9> rgb 1 }
light_source { <4.1, 3.3, -3.2> rgb 0.35 }
background { rgb <0.15, 0.2, 0.3> }
plane { y, -0.39 pigment { checker rgb 0.85 rgb 0.5 scale 0.61 translate 0.19 } }
intersection {
  sphere { 0, 1 pigment { rgbf <0.3, 0.9, 0.4, 0.8> } }
  box { -0.83, 0.83 pigment { rgb <0.9, 0.2, 0.1> } }
  box { <-2, -2, -2>, <2, 0.31, 0.29> }
  cutaway_textures
  rotate 19*y
  translate <-1.4, 0.45, 0.2>
}
difference {
  sphere { 0, 0.85 pigment { rgbt <0.3, 0.5, 0.95, 0.6> } }
  box { <-2, 0.23, -2>, <2, 2, 0.07> }
  sphere { <0.4, -0.3, -0.6>, 0.37 pigment { rgb <0.9, 0.8, 0.2> } }
  cutaway_textures
  translate <1.3, 0.47, 0>
}
