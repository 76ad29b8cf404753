// Tests: camera inside a large sphere (interior pigment seen from inside, inside-test of the camera position).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.1, 0.2, -1.3> look_at <0.3, -0.1, 1> }
light_source { <0.5, 1.2, 0.3> rgb 1 }
sphere { <0, 0, 0>, 3 pigment { gradient y colour_map { [0 rgb <0.2, 0.3, 0.8>] [1 rgb <0.9, 0.8, 0.3>] } scale 2.3 } }
sphere { <0.4, -0.6, 1.1>, 0.5 pigment { rgb <0.9, 0.2, 0.2> } }
