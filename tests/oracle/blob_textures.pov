// Tests: blob components with their own transforms (an uneven scale makes an ellipsoid) and textures, blended by field weight where components meet; a blob transformed as a whole (its component textures move with it); a glass blob (inside test); a blob in a CSG difference.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.13, 4.1, -7.3> look_at <0.07, 0.11, 0> angle 55 }
light_source { <-6.3, 9.1, -7.7> rgb 1 }
light_source { <5.1, 4.3, -3.9> rgb 0.4 }
plane { y, -1.03 pigment { checker rgb 0.8 rgb 0.35 scale 0.71 } }
blob { threshold 0.5
  sphere { 0, 1, 1 scale <1.5, 0.7, 1> rotate 30*z pigment { rgb <0.3, 0.8, 0.35> } }
  sphere { <0.8, 0.3, 0>, 0.9, 1 texture { pigment { checker rgb <0.35, 0.4, 1> rgb 1 scale 0.23 } finish { phong 0.6 } } }
  sphere { <-0.6, 0.4, -0.3>, 0.8, 1 }
  cylinder { <-0.2, -0.3, -0.4>, <0.6, 0.5, -0.9>, 0.4, 1 pigment { rgb <0.9, 0.3, 0.8> } translate 0.1*x }
  pigment { rgb <0.9, 0.8, 0.3> } rotate <0, -25, 10> scale 0.9 translate <1.6, 0, 0.8> }
blob { threshold 0.4
  sphere { <-0.4, 0, 0>, 0.9, 1 }
  sphere { <0.4, 0.1, 0>, 0.9, 1 }
  sphere { <0, 0.5, 0>, 0.7, 1 }
  pigment { rgbf <0.9, 1, 0.9, 0.8> } finish { phong 0.8 reflection 0.1 } interior { ior 1.4 }
  translate <-1.6, 0, 0.9> }
difference {
  blob { threshold 0.5 sphere { <-0.35, 0, 0>, 0.9, 1 } sphere { <0.35, 0, 0>, 0.9, 1 } }
  box { <-2, 0.05, -2>, <2, 2, 2> rotate 20*x }
  pigment { rgb <1, 0.45, 0.2> } translate <0.2, -0.4, -1.6> }
