// Tests: filter vs transmit on the same colours: rgbf tints what is behind, rgbt lets it through untinted; rgbft mixes both.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.4, -6.1> look_at <0, 1.1, 0> }
background { rgb <0.9, 0.9, 0.9> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-2.2, 1.1, 0>, 0.9 pigment { rgbf <1, 0.3, 0.1, 0.8> } }
sphere { < 0.0, 1.1, 0>, 0.9 pigment { rgbt <1, 0.3, 0.1, 0.8> } }
sphere { < 2.2, 1.1, 0>, 0.9 pigment { rgbft <1, 0.3, 0.1, 0.4, 0.4> } }
plane { z, 2.5 pigment { checker rgb <0.1, 0.4, 0.9> rgb 0.95 scale 0.71 translate <0.17, 0.23, 0> } }
plane { y, 0 pigment { rgb 0.6 } }
