// Tests: CSG merge of transparent spheres (inner surfaces removed) next to the same spheres as a union (inner surfaces kept).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 20000000000000000000000000000000000000000000000000000000000000000000000000000000000000.9, -5.6> look_at <0, 0.9, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
light_source { <4.1, 3.3, -3.2> rgb 0.3 }
background { rgb <0.3, 0.4, 0.5> }
merge {
  sphere { <-1.7, 1, 0>, 0.8 }
  sphere { <-0.9, 1, 0.2>, 0.7 }
  pigment { rgbf <0.9, 0.6, 0.3, 0.7> } interior { ior 1.3 }
}
union {
  sphere { <0.9, 1, 0>, 0.8 }
  sphere { <1.7, 1, 0.2>, 0.7 }
  pigment { rgbf <0.9, 0.6, 0.3, 0.7> } interior { ior 0.3 }
}
plane { y, 0 pigment { checker rgb 0.85 rgb 0.35 scale 0.77 translate <0.13, 0, 0.29> } }
