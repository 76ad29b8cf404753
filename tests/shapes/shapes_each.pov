// Tests: every shape of issue 5 once, lit and shadowed: box, cylinder, cone, torus, disc with a hole, triangle, smooth_triangle, polygon with a hole (two outlines), quadric sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.5, 0> right x*4/3 }
light_source { <5, 10, -6> rgb 1 }
light_source { <-6, 4, -3> rgb 0.4 }
plane { y, -1 pigment { rgb <0.5,0.6,0.7> } }
box { <-3.5,-1,-0.5>, <-2.5,0.5,0.5> rotate y*20 pigment { rgb <1,0.3,0.2> } finish { phong 0.5 } }
cylinder { <-1.8,-1,0>, <-1.2,1,0.5>, 0.4 pigment { rgb <0.2,1,0.3> } }
cone { <-0.3,-1,0>, 0.6, <0.1,1,0>, 0.1 pigment { rgb <0.3,0.3,1> } finish { specular 0.6 } }
torus { 0.7, 0.25 rotate x*60 translate <1.5,0.2,0> pigment { rgb <1,1,0.2> } }
disc { <3.0,0,0>, <-0.5,0.3,-1>, 0.8, 0.3 pigment { rgb <1,0.4,1> } }
triangle { <-3,1.2,1>, <-1.5,2.8,1.5>, <-0.5,1.4,0.5> pigment { rgb <0.9,0.9,0.9> } }
smooth_triangle { <0,1.2,1>, <0,0,-1>, <1.5,2.8,1.5>, <0.5,0.3,-1>, <2,1.3,0.5>, <-0.4,0.4,-1> pigment { rgb <0.6,1,1> } }
polygon { 10, <2.3,1.3>, <3.6,1.3>, <3.6,2.6>, <2.3,2.6>, <2.3,1.3>, <2.7,1.7>, <3.2,1.7>, <3.2,2.2>, <2.7,2.2>, <2.7,1.7> pigment { rgb <1,0.6,0.2> } }
quadric { <1,1,1>, <0,0,0>, <0,0,0>, -0.16 translate <0,-0.3,-2> pigment { rgb <0.8,0.2,0.6> } }
