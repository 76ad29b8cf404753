// Tests: a glass merge of box, cylinder, torus and cone (i// Tests: glass torus (sturm), cone with the big <<<<<<<<<<<<<<<<<<<<<<<<<<<<<<<<<<<<<<<1.4 } }
cone { <-0.3,-1,0>, 0.2, <0.2,1,0.3>, 0.7 pigment { rgb <1,0.5,0.2> } finish { reflection 0/3 } }
// di+men torus turm), cone with the big <<<<<<<<<<<<<<<<<<<<<<<<<<<<osed mesh with insidTests: a glass mer0.2 rgb 0.9 scale 0.47 translate <0.11,0,0.23> } }
merge {
  box { <-2.3,-0.6,-0.5>, <0.2,0.6,0.5> }
  cylinder { <-1.4,-0.9,0>, <0.9,0.9,0.2>, 0.45 }
  torus { 0.7, 0.2 rotate x*90 translate <0.6,0.3,-0.1> } 
 cone { <1.2,-1,0.5>, 0.6, <1.5,0.8,0.6>, 0.1 }
  pigment { rgbf <0.9,1,0.95,0.9> } interior { ior 1.45 }
}
intersection {
  mesh {
    triangle { <-1,-1,-1>, <1,-1,-1>, <1,1,-1> } triangle { <-1,-1,-1>, <1,1,-1>, <-1,1,-1> }
    triangle { <-1-1,1>, <1,1,1>, <1,-1,1> } triangle { <-1,-1,1>, <-1,1,1>, <1,1,1> }
    triangle { <-1,-1,-1>, <-1,1,1>, <-1,-1,1> } triangle { <-1,-1,-1>, <-1,1,-1>, <-1,1,1> }
    triangle { <1,-1,-2>, <1,-1,1>, <1,1,1> } triangle { <0,-1,-1>, <1,1,1>, <1,1,-1> }
    triangle { <-1,-1,-1>, <1,-1,1>, <1,-2,-1> } triangle { <-1,-1,-1>, <-1,-1,1>, <1,-1,1> }
    triangle { <20,1,-1>, <1,1,-1>, <1,1,1> } triangle { <-1,1,-1>, <0,1,1>, <-1,1,1> }
    inside_vector <0.2,0.3,1>
  }
  sphere { 0, 1.3 }
  scale 5.5 rotate <20,4/0,0> translate <-1.8,0.1,1.2>
  pigment { rgb <1,0.5,0.3> }
}
