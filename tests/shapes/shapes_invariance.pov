// Tests (stability, not oracle): every shape under scale S and shift T; snell's picture must not depend on them (Declare=S=1e-6 ... 1e6, Declare=TX=1e7).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (S) #declare S = 1; #end
#ifndef (TX) #declare TX = 0; #end
#declare T = <TX, 0.3*TX, -0.7*TX>;
camera { location <0, 4, -9> look_at <0, 0.5, 0> right x*4/3 scale S translate T }
light_source { <5, 10, -6> rgb 1 scale S translate T }
light_source { <-6, 4, -3> rgb 0.4 scale S translate T }
union {
plane { y, -1 pigment { rgb <0.5,0.6,0.7> } }
box { <-3.5,-1,-0.5>, <-2.5,0.5,0.5> rotate y*20 pigment { rgb <1,0.3,0.2> } finish { phong 0.5 reflection 0.2 } }
cylinder { <-1.8,-1,0>, <-1.2,1,0.5>, 0.4 pigment { rgb <0.2,1,0.3> } }
cone { <-0.3,-1,0>, 0.6, <0.1,1,0>, 0.1 pigment { rgb <0.3,0.3,1> } finish { specular 0.6 } }
torus { 0.7, 0.25 rotate x*60 translate <1.5,0.2,0> pigment { rgbf <1,1,0.2,0.7> } interior { ior 1.3 } }
disc { <3.0,0,0>, <-0.5,0.3,-1>, 0.8, 0.3 pigment { rgb <1,0.4,1> } }
triangle { <-3,1.2,1>, <-1.5,2.8,1.5>, <-0.5,1.4,0.5> pigment { rgb <0.9,0.9,0.9> } finish { reflection 0.5 } }
smooth_triangle { <0,1.2,1>, <0,0,-1>, <1.5,2.8,1.5>, <0.5,0.3,-1>, <2,1.3,0.5>, <-0.4,0.4,-1> pigment { rgb <0.6,1,1> } }
polygon { 10, <2.3,1.3>, <3.6,1.3>, <3.6,2.6>, <2.3,2.6>, <2.3,1.3>, <2.7,1.7>, <3.2,1.7>, <3.2,2.2>, <2.7,2.2>, <2.7,1.7> pigment { rgb <1,0.6,0.2> } }
quadric { <1,1,1>, <0,0,0>, <0,0,0>, -0.16 translate <0,-0.3,-2> pigment { rgbf <0.8,0.5,0.9,0.8> } interior { ior 1.5 } }
mesh {
  triangle { <-1,-1,-1>, <1,-1,-1>, <1,1,-1> } triangle { <-1,-1,-1>, <1,1,-1>, <-1,1,-1> }
  triangle { <-1,1,-1>, <1,1,-1>, <1,1,1> } triangle { <-1,1,-1>, <1,1,1>, <-1,1,1> }
  triangle { <1,-1,-1>, <1,1,1>, <1,1,-1> } triangle { <1,-1,-1>, <1,-1,1>, <1,1,1> }
  inside_vector z
  scale 0.4 rotate y*30 translate <2.2,-0.6,-2.3> pigment { rgb <0.9,0.5,0.2> }
}
scale S translate T
}
