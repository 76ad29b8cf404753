// Tests: a closed mesh2 with inside_vector is a solid: cut by a sphere in a difference, cutting a box in an intersection, and as glass (refraction through its inside); hierarchy off changes nothing; a mesh2 declared once and placed twice.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.37, 3.9, -6.7> look_at <0.09, 0.41, 0> angle 54 }
light_source { <-5.7, 9.3, -6.1> rgb 1 }
light_source { <5.9, 3.7, -5.3> rgb 0.35 }
plane { y, -0.03 pigment { checker rgb 0.8 rgb 0.35 scale 0.61 } }
// a unit cube, two triangles a side, winding mixed on purpose
#declare Cube = mesh2 {
  vertex_vectors { 8, <-1, -1, -1>, <1, -1, -1>, <1, 1, -1>, <-1, 1, -1>,
                      <-1, -1, 1>, <1, -1, 1>, <1, 1, 1>, <-1, 1, 1> }
  face_indices { 12,
    <0, 1, 2>, <0, 2, 3>, <4, 6, 5>, <4, 7, 6>,
    <0, 4, 5>, <0, 5, 1>, <3, 2, 6>, <3, 6, 7>,
    <0, 3, 7>, <0, 7, 4>, <1, 5, 6>, <1, 6, 2> }
  inside_vector <0.31, 0.77, 0.55>
  hierarchy off }
difference {
  object { Cube }
  sphere { <0.6, 0.7, -0.8>, 1.05 }
  pigment { rgb <0.9, 0.45, 0.2> } finish { phong 0.4 }
  scale 0.6 rotate 27*y translate <-1.7, 0.6, 0.6> }
intersection {
  box { <-0.8, -0.8, -0.8>, <0.8, 0.8, 0.8> rotate <35, 20, 0> }
  object { Cube rotate 45*y }
  pigment { rgb <0.35, 0.7, 0.95> }
  scale 0.55 translate <1.8, 0.55, 0.9> }
object { Cube
  pigment { rgbf <0.95, 1, 0.95, 0.85> } finish { phong 0.8 reflection 0.05 } interior { ior 1.45 }
  scale <0.55, 0.4, 0.55> rotate 20*y translate <0.15, 0.41, -1.3> }
