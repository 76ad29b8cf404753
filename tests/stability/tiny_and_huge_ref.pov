// The picture tiny_and_huge.pov should show, at a scale POV-Ray handles:
// every length times 1e5 (the ball has radius 1, the camera is 4 away) and
// the ground, whose curvature cannot be seen from that close, as a plane.
// check.py analytic compares snell's tiny_and_huge.pov with POV-Ray's
// rendering of this scene.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.6, -4> look_at <0, 0.8, 0> angle 60 }
background { rgb <0.5, 0.65, 0.9> }
light_source { <-4e5, 7e5, -5e5> rgb 1 }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.1> } }
plane { y, -1e-6 pigment { checker rgb 0.9 rgb 0.3 scale 0.5 } }
