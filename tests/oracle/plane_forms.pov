// Tests: plane forms: non-unit normal (d is not divided by |N|), tilted planes, and a ceiling plane whose inside (the side away from its normal) holds the camera and light.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 1.1, -4.7> look_at <0, 1.0, 0> }
light_source { <-3, 2.5, -4> rgb 1 }
plane { <0, 2, 0>, 0.4 pigment { checker rgb 0.9 rgb 0.3 scale 0.67 translate <0.11, 0, 0.07> } }
plane { <1, 0, -0.35>, 2.6 pigment { rgb <0.8, 0.4, 0.2> } }
plane { y, 2.8 pigment { rgb <0.3, 0.5, 0.8> } }
sphere { <-0.6, 1.0, 0.4>, 0.6 pigment { rgb <0.3, 0.8, 0.3> } }
