// Tests: cylinder 2 camera (horizontal axis, angle 150): latitude up the height, right scaled by |right|.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { cylinder 2 location <0.1, 1.3, -0.2> right x*2 up y angle 150 look_at <0.2, 1.1, 3> }
light_source { <-4, 9, -6> rgb 1 }
light_source { <5, 6, 3> rgb 0.4 }
background { rgb <0.3, 0.4, 0.6> }
plane { y, -0.013 pigment { checker rgb 0.85 rgb 0.25 scale 1.37 translate <0.31, 0, 0.17> } }
sphere { <0, 1, 3.1>, 1 pigment { rgb <0.9, 0.3, 0.2> } }
sphere { <2.9, 0.7, 0.4>, 0.7 pigment { rgb <0.2, 0.8, 0.3> } }
sphere { <-3.1, 0.9, -0.3>, 0.9 pigment { rgb <0.3, 0.4, 0.9> } }
sphere { <0.4, 0.8, -3.3>, 0.8 pigment { rgb <0.9, 0.8, 0.2> } }
box { <-0.7, 2.9, -0.6>, <0.8, 3.3, 0.9> pigment { rgb <0.8, 0.3, 0.8> } }
