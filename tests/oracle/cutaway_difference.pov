// Tests: [CSG] cutaway_textures on differences: the cut surface shows the first member's texture (the subtracted ones' never count), a first member that is a union lends the mean of its members holding the point (half and half where two spheres overlap, one's alone elsewhere), a textured cutter keeps its own, and an inverse member in an intersection counts where it holds the point.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3.4, -6.1> look_at <0, 0.5, 0> angle 55 }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
light_source { <4.1, 3.3, -3.2> rgb 0.35 }
background { rgb <0.15, 0.2, 0.3> }
plane { y, -0.43 pigment { checker rgb 0.8 rgb 0.45 scale 0.67 translate 0.13 } }
difference {
  box { -0.8, 0.8 pigment { checker rgb <0.9, 0.6, 0.1> rgb <0.2, 0.5, 0.9> scale 0.37 translate 0.07 } }
  sphere { <0.5, 0.6, -0.5>, 0.71 }
  cylinder { <-2, 0.1, -0.4>, <2, 0.1, -0.4>, 0.33 pigment { rgb <0.1, 0.8, 0.2> } }
  cutaway_textures
  rotate -17*y
  translate <-1.5, 0.4, 0>
}
difference {
  union {
    sphere { <-0.3, 0, 0>, 0.8 pigment { rgb <0.9, 0.1, 0.1> } }
    sphere { <0.3, 0, 0>, 0.8 pigment { rgb <0.9, 0.9, 0.1> } }
  }
  box { <-2, 0.13, -2>, <2, 2, 0.21> }
  cutaway_textures
  translate <1.3, 0.45, 0.2>
}
intersection {
  sphere { 0, 0.7 pigment { rgb <0.2, 0.7, 0.9> } }
  sphere { <0.4, 0.5, -0.4>, 0.55 inverse pigment { rgb <0.9, 0.3, 0.6> } }
  box { <-1, -1, -1>, <1, 1, 0.13> }
  cutaway_textures
  translate <0, 0.3, -1.7>
}
