// Tests: look_at with `up z` (up along the default direction): POV-Ray's handedness test gives 0, which it takes as left-handed, so the picture is mirrored (objects/prism3a.pov does this).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <-10, 10, -10> right x*4/3 up z look_at <0, 0, 0> angle 20 }
light_source { <-30, 20, -50> rgb 1 }
plane { y, -1 pigment { checker rgb 0.8 rgb 0.3 } }
sphere { <1.5, 0, 0>, 1 pigment { rgb <0.9, 0.2, 0.1> } }
box { <-2, -1, -0.5>, <-1, 1, 0.5> pigment { rgb <0.2, 0.4, 0.9> } }
