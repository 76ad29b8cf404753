// Hard case: grazing rays. The camera sits 0.2 above a checkered plane and looks along it, so rays
// meet the floor at ever flatter angles out to the horizon; a low bright sun behind the camera throws a long shadow toward the horizon.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.13, 0.2, -5> look_at <0.13, 0.17, 0> angle 60 }
background { rgb <0.5, 0.65, 0.9> }
light_source { <6, 3, -40> rgb 4 }
sphere { <0.8, 0.3, 2>, 0.3 pigment { rgb <0.9, 0.3, 0.1> } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 scale 0.5 } finish { reflection 0.2 } }
