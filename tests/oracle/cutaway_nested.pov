// Tests: [CSG] cutaway_textures through nested CSG: the textures come from the outermost CSG that judges the hit (an intersection holding a difference lends the difference's first member), an untextured member of a union inside a cutaway difference takes the default texture, and a textured union around a cutaway intersection gives every member its texture.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 3.6, -6.4> look_at <0, 0.45, 0> angle 56 }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
light_source { <4.1, 3.3, -3.2> rgb 0.35 }
background { rgb <0.15, 0.2, 0.3> }
plane { y, -0.47 pigment { checker rgb 0.8 rgb 0.45 scale 0.69 translate 0.17 } }
// intersection { difference { red sphere, cutter } box cutter }
intersection {
  difference {
    sphere { 0, 0.8 pigment { rgb <0.9, 0.15, 0.1> } }
    cylinder { <0, -2, -0.3>, <0, 2, -0.3>, 0.37 }
  }
  box { <-2, -2, -2>, <2, 0.29, 2> }
  cutaway_textures
  translate <-1.6, 0.35, 0.2>
}
// a union inside a cutaway difference: its untextured sphere is default black
difference {
  union {
    sphere { <-0.25, 0, 0>, 0.5 pigment { rgb <0.2, 0.85, 0.3> } }
    sphere { <0.25, 0, 0>, 0.5 }
  }
  box { <-2, 0.09, -2>, <2, 2, 0.13> }
  cutaway_textures
  translate <1.9, 0.1, -0.4>
}
// a textured union around a cutaway intersection: the cutter is orange
union {
  intersection {
    sphere { 0, 0.5 pigment { rgb <0.9, 0.9, 0.9> } }
    box { <-2, -2, -2>, <2, 0.17, 2> }
    cutaway_textures
  }
  pigment { rgb <0.95, 0.5, 0.1> }
  translate <-0.4, 0.1, -1.9>
}
