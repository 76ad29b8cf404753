// Tests: refraction through CSG: a glass lens (intersection), a hollow glass shell (difference), and a merged glass body.
#version 3.7;
global_settings { assumed_gamma 1.0 }
global_settings { max_trace_level 10 }
camera { location <0.3, 2.2, -6.3> look_at <0, 0.9, 0> }
background { rgb <0.3, 0.5, 0.8> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
intersection {
  sphere { <0, 0, -1.2>, 1.45 }
  sphere { <0, 0, 1.2>, 1.45 }
  rotate y*20 translate <-2.1, 0.95, 0>
  pigment { rgbf <0.95, 1, 0.95, 0.95> } finish { ambient 0 diffuse 0 phong 0.5 } interior { ior 1.5 }
}
difference {
  sphere { <0, 0.9, 0>, 0.9 }
  sphere { <0, 0.9, 0>, 0.75 }
  pigment { rgbf <1, 0.95, 0.9, 0.9> } finish { ambient 0 diffuse 0 } interior { ior 1.4 }
}
merge {
  sphere { <2.0, 0.7, 0>, 0.7 }
  sphere { <2.0, 1.4, 0>, 0.45 }
  pigment { rgbf <0.9, 0.95, 1, 0.9> } finish { ambient 0 diffuse 0 } interior { ior 1.33 }
}
plane { y, 0 pigment { checker rgb <0.9, 0.8, 0.2> rgb <0.1, 0.2, 0.5> scale 0.47 translate <0.21, 0, 0.37> } }
