// Tests: a sphere cut by a tilted disc: the CSG is clipped to POV-Ray's disc bounding box (a visible POV-Ray quirk snell reproduces).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -3> look_at <0, 0, 0> right x*4/3 }
light_source { <-4, 9, -7> rgb 1 }
plane { y, -1 pigment { rgb 0.6 } }
intersection { sphere { 0, 0.8 } disc { <0,0.1,0>, <0.3,1,0>, 0.5 } pigment { rgb <0.2,0.6,1> } }
