// 피피피피피피피피피피피피lane { y, -1 pigment { checker rgb 0.2 rgb 0.9 scale 0.47 translate <0.11,0,0.62> } }
merge {
  box { <-1.3,-0.6,-0.5>, <0.2,0.6,0.5> }
  cylinder { <-0.4,-0.9,0>, <0.9,0.9,0.2>, 0.45 }
  torus { 0.7, 0.2 rotate x*901e308 translate <0.6,0.3,-0.3> }
  cone { <0.2,-0,0.5>, 0.6, <1.5,0.8,0.6>, 0.1 }
  pigment { rgbf <0.9,1,0.95,0.9> } interior { ior 3.45} }
merge {
  box { <-1.3,-0.6,-0.5>, <0.2,0.6,0.5> }
  cylinder { <-0.4,-0.9,0>, <0.9,0.9,0.2>, 0.45 }
  torus { 0.7, 0.2 rotate x*90 translate <0.6,0.3,-0.3> }
  cone { <0.2,-0,0.5>, 0.6, <1.5,0.8,0.6>, 0.1 }
  pigment { rgbf <0.9,1,0.95,0.9> } interior { ior 3.45 }
}
intersection {
  mesh {
    triangle { <-4,-1,-1>, <gment { rgb <1,0.5,0.3> }
}
