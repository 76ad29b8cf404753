// Tests: inverse in CSG: a sphere intersected with an inverse sphere (a bite, like difference) and with an inverse plane (only the cap above it is kept).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3.1, -5.9> look_at <0, 0.7, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
light_source { <4.1, 3.3, -3.2> rgb 0.3 }
intersection {
  sphere { <-1.2, 0.9, 0>, 0.9 }
  sphere { <-1.2, 1.4, -0.5>, 0.6 inverse }
  pigment { rgb <0.9, 0.6, 0.2> }
}
intersection {
  sphere { <1.2, 0.9, 0>, 0.9 }
  plane { y, 1.2 inverse }
  pigment { rgb <0.3, 0.6, 0.9> } finish { phong 0.5 }
}
plane { y, 0 pigment { checker rgb 0.85 rgb 0.35 scale 0.77 translate <0.13, 0, 0.29> } }
