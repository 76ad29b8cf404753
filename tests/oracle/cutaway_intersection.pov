// Tests: [CSG] cutaway_textures on intersections: an untextured cutter shows the mean of the lit textures of the textured members holding the point (two members: half each), a textured cutter keeps its own, a cutaway intersection with no textured member takes the default texture, and without the keyword the untextured member is the default black.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.4, 3.1, -6.3> look_at <0, 0.55, 0> angle 52 }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
light_source { <4.1, 3.3, -3.2> rgb 0.4 }
background { rgb <0.15, 0.2, 0.3> }
plane { y, -0.31 pigment { checker rgb 0.8 rgb 0.45 scale 0.73 translate 0.11 } }
// red sphere and blue box, cut by an untextured box: the top is purple
intersection {
  sphere { 0, 1 pigment { rgb <0.9, 0.1, 0.1> } }
  box { -0.83, 0.83 pigment { rgb <0.1, 0.2, 0.9> } finish { phong 0.6 } }
  box { <-2, -2, -2>, <2, 0.37, 0.23> }
  cutaway_textures
  translate <-1.4, 0.7, 0.3>
}
// one textured member only: the cut shows its pigment; a second cutter
// with a texture of its own keeps it
intersection {
  sphere { 0, 1 pigment { gradient y colour_map { [0 rgb <0.2, 0.8, 0.3>] [1 rgb <0.9, 0.9, 0.2>] } scale 0.71 } }
  box { <-2, -2, -2>, <2, 0.41, 2> }
  cylinder { -2*x, 2*x, 0.87 pigment { rgb <0.7, 0.3, 0.8> } }
  cutaway_textures
  rotate 23*y
  translate <1.1, 0.7, 0.1>
}
// no member textured: the intersection takes the default texture whole
intersection {
  sphere { 0, 0.6 }
  box { <-1, -1, -1>, <1, 0.19, 1> }
  cutaway_textures
  translate <0.1, 0.31, -1.6>
}
// without the keyword the untextured member is the default black
intersection {
  sphere { 0, 0.6 pigment { rgb <0.9, 0.5, 0.1> } }
  box { <-1, -1, -1>, <1, 0.19, 1> }
  translate <-2.3, 0.31, -1.3>
}
