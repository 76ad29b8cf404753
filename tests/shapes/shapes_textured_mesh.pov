// Tests: per-triangle mesh textures (patterns) moving with the mesh's transform, a glass open cylinder, a box with reversed corners minus a cone, a tilted 3D polygon, a hyperboloid in an intersection, a reflective torus.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3.2, -7> look_at <0, 0.4, 0> right x*4/3 }
light_source { <-4, 9, -7> rgb 1 }
light_source { <6, 5, -4> rgb 0.3 }
plane { y, -1 pigment { checker rgb 0.3 rgb 0.7 scale 0.71 } }
// per-triangle textures with patterns, then transformed: the textures must move with the mesh
#declare TA = texture { pigment { checker rgb <1,0,0> rgb <1,1,0> scale 0.37 } }
#declare TB = texture { pigment { gradient x colour_map { [0 rgb <0,0,1>] [1 rgb <0,1,1>] } scale 0.53 } }
mesh {
  triangle { <-1,-1,0>, <1,-1,0>, <1,1,0> texture { TA } }
  triangle { <-1,-1,0>, <1,1,0>, <-1,1,0> texture { TB } }
  smooth_triangle { <-1,1,0>, <0,0.3,-1>, <1,1,0>, <0.3,0.3,-1>, <0,1.8,0.3>, <0,1,-0.2> }
  pigment { rgb 0.8 }
  scale 0.8 rotate <10,-25,5> translate <-2.0,0.3,0.4>
}
// glass open cylinder: the inside shows through
cylinder { <-0.2,-1,0.3>, <0.3,0.6,0.1>, 0.5 open pigment { rgbf <1,0.9,0.8,0.85> } interior { ior 1.2 } }
// box with corners given backwards, in a difference with an inverse-ordered cone
difference {
  box { <1,1,1>, <-1,-1,-1> }
  cone { <0,-1.5,0>, 0.9, <0,1.5,0>, 0.2 }
  scale 0.55 rotate <0,35,15> translate <1.6,-0.4,-0.8>
  pigment { rgb <1,0.5,0.2> } finish { phong 0.6 }
}
// a polygon with 3D coplanar points, tilted
polygon { 5, <0.5,1.4,0>, <1.8,1.5,0.5>, <1.6,2.6,0.9>, <1.1,2.45,0.66>, <0.5,1.4,0> pigment { rgb <0.3,1,0.5> } }
// hyperboloid of one sheet clipped by a box
intersection {
  quadric { <1,-1,1>, <0,0,0>, <0,0,0>, -0.1 }
  box { <-0.8,-0.9,-0.8>, <0.8,0.9,0.8> }
  translate <3.0,0,1.5> pigment { rgb <0.8,0.3,1> }
}
// torus from the side, sturm, and a small one seen through its hole
torus { 0.6, 0.15 sturm rotate z*80 translate <-0.6,1.9,1.5> pigment { rgb <1,1,0.4> } finish { reflection 0.25 } }
