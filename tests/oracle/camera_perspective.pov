// Tests: perspective camera with location and look_at (default right 1.33, up, direction lengths kept).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { perspective location <1.3, 2.1, -4.7> look_at <0.1, 0.6, 0.2> }
light_source { <-4, 8, -6> rgb 1 }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.4, 0.2> } }
sphere { <1.8, 0.5, 1.2>, 0.5 pigment { rgb <0.2, 0.5, 0.9> } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 } }
