// Tests: a glass merge of box, cylinder, torus and cone (inner surfaces removed by the inside tests), and a closed mesh with inside_vector intersected with a sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0.4, 2.5, -5> look_at <0, 0.2, 0> right x*4/3 }
light_source { <-3, 8, -6> rgb 1 }
plane { y, -1 pigment { checker rgb 0.2 rgb 0.9 scale 0.47 translate <0.11,0,0.23> } }
merge {
  box { <-1.3,-0.6,-0.5>, <0.2,0.6,0.5> }
  cylinder { <-0.4,-0.9,0>, <0.9,0.9,0.2>, 0.45 }
  torus { 0.7, 0.2 rotate x*90 translate <0.6,0.3,-0.3> }
  cone { <1.2,-1,0.5>, 0.6, <1.5,0.8,0.6>, 0.1 }
  pigment { rgbf <0.9,1,0.95,0.9> } interior { ior 1.45 }
}
intersection {
  mesh {
    triangle { <-1,-1,-1>, <1,-1,-1>, <1,1,-1> } triangle { <-1,-1,-1>, <1,1,-1>, <-1,1,-1> }
    triangle { <-1,-1,1>, <1,1,1>, <1,-1,1> } triangle { <-1,-1,1>, <-1,1,1>, <1,1,1> }
    triangle { <-1,-1,-1>, <-1,1,1>, <-1,-1,1> } triangle { <-1,-1,-1>, <-1,1,-1>, <-1,1,1> }
    triangle { <1,-1,-1>, <1,-1,1>, <1,1,1> } triangle { <1,-1,-1>, <1,1,1>, <1,1,-1> }
    triangle { <-1,-1,-1>, <1,-1,1>, <1,-1,-1> } triangle { <-1,-1,-1>, <-1,-1,1>, <1,-1,1> }
    triangle { <-1,1,-1>, <1,1,-1>, <1,1,1> } triangle { <-1,1,-1>, <1,1,1>, <-1,1,1> }
    inside_vector <0.2,0.3,1>
  }
  sphere { 0, 1.3 }
  scale 0.5 rotate <20,40,0> translate <-1.8,0.1,1.2>
  pigment { rgb <1,0.5,0.3> }
}
