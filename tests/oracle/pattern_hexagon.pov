// Tests: hexagon pattern on the floor (default colours and explicit ones) and on a sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 5.1, -5.6> look_at <0, 0.2, 0.3> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <1.6, 1, 0.6>, 1 pigment { hexagon rgb <0.9, 0.8, 0.2> rgb <0.2, 0.5, 0.8> rgb <0.8, 0.3, 0.2> scale 0.23 rotate x*50 } }
plane { y, 0 pigment { hexagon scale 0.47 translate <0.11, 0, 0.07> } }
