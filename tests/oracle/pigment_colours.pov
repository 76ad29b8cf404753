// Tests: colour expressions: rgb, rgbf, rgbt, rgbft, color red/green/blue/filter/transmit keywords, override of a channel, bare 3-vector.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.3, -7.2> look_at <0, 0.8, 0> }
background { rgb <0.9, 0.9, 0.9> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-3.0, 0.7, 0>, 0.65 pigment { rgb <0.8, 0.3, 0.1> } }
sphere { <-1.5, 0.7, 0>, 0.65 pigment { rgbf <0.8, 0.3, 0.1, 0.6> } }
sphere { < 0.0, 0.7, 0>, 0.65 pigment { rgbt <0.8, 0.3, 0.1, 0.6> } }
sphere { < 1.5, 0.7, 0>, 0.65 pigment { rgbft <0.8, 0.3, 0.1, 0.3, 0.3> } }
sphere { < 3.0, 0.7, 0>, 0.65 pigment { color red 0.2 green 0.6 blue 0.9 filter 0.2 } }
sphere { <-2.25, 2.0, 0.5>, 0.6 pigment { color <0.2, 0.7, 0.3> } }
sphere { <-0.75, 2.0, 0.5>, 0.6 pigment { rgb <0.1, 0.2, 0.3> green 0.9 } }
sphere { < 0.75, 2.0, 0.5>, 0.6 pigment { color blue 0.8 transmit 0.5 } }
sphere { < 2.25, 2.0, 0.5>, 0.6 pigment { rgb 0.5 } }
plane { y, 0 pigment { checker rgb <0.1, 0.3, 0.8> rgb 0.9 scale 0.59 translate <0.11, 0, 0.23> } }
