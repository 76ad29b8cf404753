// Tests: nested CSG: the difference of a union and an intersection, inside a union with a transformed merge; textures per child.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3.1, -5.9> look_at <0, 0.8, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
light_source { <4.1, 3.3, -3.2> rgb 0.3 }
union {
  difference {
    union {
      sphere { <-1.4, 1, 0>, 0.9 pigment { rgb <0.9, 0.6, 0.2> } }
      sphere { <-0.6, 1, 0.2>, 0.7 pigment { rgb <0.7, 0.8, 0.2> } }
    }
    intersection {
      sphere { <-1.0, 1.6, -0.6>, 0.8 }
      plane { x, -0.7 }
      pigment { rgb <0.2, 0.3, 0.9> }
    }
  }
  merge {
    sphere { 0, 0.6 }
    sphere { <0.6, 0, 0>, 0.5 }
    pigment { rgbt <0.3, 0.9, 0.6, 0.5> }
    rotate <0, 30, 40> translate <1.4, 0.7, 0>
  }
  rotate y*-10
}
plane { y, 0 pigment { checker rgb 0.85 rgb 0.35 scale 0.77 translate <0.13, 0, 0.29> } }
