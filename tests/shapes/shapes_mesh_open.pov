// Tests: a mesh with flat and smooth triangles and per-triangle textures, open cylinder and open cone, box/cylinder intersection, torus/box difference.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.3, 0> right x*4/3 }
light_source { <5, 10, -6> rgb 1 }
plane { y, -1 pigment { checker rgb 0.2 rgb 0.8 scale 0.73 translate <0.13,0,0.29> } }
#declare T1 = texture { pigment { rgb <1,0,0> } }
#declare T2 = texture { pigment { rgb <0,1,0> } }
mesh {
  triangle { <-1,-1,-1>, <1,-1,-1>, <1,1,-1> texture { T1 } }
  triangle { <-1,-1,-1>, <1,1,-1>, <-1,1,-1> texture { T2 } }
  triangle { <-1,1,-1>, <1,1,-1>, <1,1,1> }
  triangle { <-1,1,-1>, <1,1,1>, <-1,1,1> }
  triangle { <1,-1,-1>, <1,1,1>, <1,1,-1> }
  triangle { <1,-1,-1>, <1,-1,1>, <1,1,1> }
  smooth_triangle { <-1,-1,-1>, <-1,0,-0.3>, <-1,1,-1>, <-1,0.3,0>, <-1,1,1>, <-1,0,0.3> }
  pigment { rgb <0.3,0.5,1> }
  rotate y*30 translate <-1.2,0,0>
}
cylinder { <1,-1,0>, <1.5,1,0.5>, 0.5 open pigment { rgb <1,0.8,0.3> } }
cone { <2.5,-1,0>, 0, <2.5,0.8,0>, 0.6 open pigment { rgb <0.8,0.3,1> } }
intersection { box { -0.5, 0.5 } cylinder { -x, x, 0.6 } rotate <20,30,0> translate <0,-0.2,-1.5> pigment { rgb <0.2,1,0.6> } }
difference { torus { 0.8, 0.3 } box { <0,-1,-2>, <2,1,2> } rotate x*-70 translate <-0.3,1.7,1> pigment { rgb <1,1,1> } }
