// Tests: coloured shadows: light through filtering glass is tinted by the filter colour, transmit lets white light through, opaque blocks.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 4.4, -6.2> look_at <0, 0.5, 0.6> }
light_source { <0.5, 7.5, -2.1> rgb 1 }
sphere { <-2.0, 1.1, 0>, 0.8 pigment { rgbf <1, 0.2, 0.1, 0.9> } interior { ior 1.5 } }
sphere { < 0.0, 1.1, 0>, 0.8 pigment { rgbf <0.2, 1, 0.3, 0.7> } }
sphere { < 2.0, 1.1, 0>, 0.8 pigment { rgbt <0.2, 0.3, 1, 0.6> } }
plane { y, 0 pigment { rgb 0.9 } }
