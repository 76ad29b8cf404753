// Tests: a shadow ray crossing several filtering and transmitting objects in a row: the light is multiplied by each one's filter colour.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.4, 4.6, -5.8> look_at <0, 0.4, 0.6> }
light_source { <-0.2, 6.5, -0.3> rgb 1 }
sphere { <0, 3.4, 0>, 0.6 pigment { rgbf <1, 0.9, 0.2, 0.9> } }
sphere { <0.15, 2.2, 0.1>, 0.55 pigment { rgbf <0.3, 0.9, 1, 0.8> } }
sphere { <0.3, 1.1, 0.2>, 0.45 pigment { rgbt <0.6, 0.6, 0.6, 0.7> } }
sphere { <2.1, 0.5, 0.6>, 0.5 pigment { rgbft <0.9, 0.2, 0.6, 0.5, 0.3> } }
plane { y, 0 pigment { rgb 0.9 } }
